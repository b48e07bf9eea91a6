#pragma once

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "nbv/map/FootprintChecker.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
/// A state is valid when the robot's round footprint at its position lies in known free space of the map and FCL
/// finds no contact with the map's octree (see nbv::FootprintChecker). Unknown space is never valid, and the edge of
/// the map is a wall.
///
/// It also reports clearance (OMPL's solution_clearance, clearance objectives): the distance from the footprint's
/// edge to the nearest cell that is not known free, a lower bound capped at kMaxClearance_m.
class MapValidityChecker : public ompl::base::StateValidityChecker
{
public:
    /// The largest clearance reported (m): the search for the nearest blocked cell stops this far from the
    /// footprint's edge, so a clearance costs at most a disk of this radius (about 10^4 cells at 0.05 m).
    static constexpr double kMaxClearance_m = 2.0;

    /// Checks states of `si` for a round robot of `robot_radius_m` against `map` and its octree.
    MapValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                       double robot_radius_m);

    /// Footprint on known-free cells and no FCL contact with the octree.
    bool isValid(const ompl::base::State *state) const override;

    /// The distance (m) from the footprint's edge to the nearest map cell that is not known free (occupied,
    /// unknown, or outside the map, whose edge is a wall), at most kMaxClearance_m. Zero when the footprint just
    /// touches such a cell or FCL finds contact with the octree, negative (minus the depth) when it overlaps one.
    /// Exact for the slice's cells, so a lower bound up to the cap (specs_ say BOUNDED_APPROXIMATE).
    double clearance(const ompl::base::State *state) const override;

    /// Why a state is invalid, part one: true when its footprint overlaps an occupied cell, leaves the map (the edge
    /// of the world is a wall), or FCL finds contact with the octree: the robot could not stand there whatever the
    /// unknown cells hold (a start there is INVALID_START). False when it touches unknown space only.
    bool touchesKnownObstacle(const ompl::base::State *state) const;
    /// Why a state is invalid, part two: true when its footprint is blocked by unknown cells only (it touches no
    /// known obstacle, see touchesKnownObstacle()), that is, the state lies at the edge of known space.
    bool isBlockedByUnknownOnly(const ompl::base::State *state) const;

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
