#pragma once

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "nbv/FootprintChecker.hpp"
#include "nbv/OccupancyMap.hpp"
#include "nbv_ompl/StatePosition.hpp"

namespace nbv_ompl
{
/// A state is valid when the robot's round footprint at its position lies in known free space of the map and FCL
/// finds no contact with the map's octree (see nbv::FootprintChecker). Unknown space is never valid.
class MapValidityChecker : public ompl::base::StateValidityChecker
{
public:
    MapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                       double robot_radius_m);

    bool isValid(const ompl::base::State *state) const override;
    /// Why a state is invalid: true when its footprint is blocked by unknown cells only (it touches no occupied
    /// cell, stays inside the map and FCL finds no contact), that is, the state lies at the edge of known space.
    bool isBlockedByUnknownOnly(const ompl::base::State *state) const;

    /// The slice part of isValid() only: footprint inside the map and on known-free cells.
    bool isKnownFree(const ompl::base::State *state) const;

    const nbv::OccupancyMap &map() const { return *map_; }
    const nbv::FootprintChecker &footprint() const { return footprint_; }
    double robotRadius() const { return footprint_.radius(); }
    const StatePosition &statePosition() const { return position_; }

private:
    std::shared_ptr<const nbv::OccupancyMap> map_;
    nbv::FootprintChecker footprint_;
    StatePosition position_;
};

}  // namespace nbv_ompl
