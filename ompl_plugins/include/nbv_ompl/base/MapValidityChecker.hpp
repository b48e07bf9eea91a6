#pragma once

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "nbv/map/FootprintChecker.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
/// A state is valid when the robot's round footprint at its position lies in known free space of the map and FCL
/// finds no contact with the map's octree (see nbv::FootprintChecker). Unknown space is never valid.
class MapValidityChecker : public ompl::base::StateValidityChecker
{
public:
    /// Checks states of `si` for a round robot of `robot_radius_m` against `map` and its octree.
    MapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                       double robot_radius_m);

    /// Footprint on known-free cells and no FCL contact with the octree.
    bool isValid(const ompl::base::State *state) const override;
    /// Why a state is invalid: true when its footprint is blocked by unknown cells only (it touches no occupied
    /// cell, stays inside the map and FCL finds no contact), that is, the state lies at the edge of known space.
    bool isBlockedByUnknownOnly(const ompl::base::State *state) const;

    /// True when the footprint overlaps an occupied cell, leaves the map (the edge of the world is a wall) or FCL
    /// finds contact with the octree; false when it only touches unknown space.
    bool touchesKnownObstacle(const ompl::base::State *state) const;

    /// The slice part of isValid() only: footprint inside the map and on known-free cells.
    bool isKnownFree(const ompl::base::State *state) const;

    /// The map states are checked against.
    const nbv::OccupancyMap &map() const { return *map_; }
    /// The footprint tests (slice and FCL) behind isValid().
    const nbv::FootprintChecker &footprint() const { return footprint_; }
    /// The robot's radius (m).
    double robotRadius() const { return footprint_.radius(); }
    /// Reads positions from states of the space.
    const StatePosition &statePosition() const { return position_; }

private:
    std::shared_ptr<const nbv::OccupancyMap> map_;
    nbv::FootprintChecker footprint_;
    StatePosition position_;
};

}  // namespace nbv_ompl
