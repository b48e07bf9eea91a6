#include "nbv_ompl/base/MapValidityChecker.hpp"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>

#include "nbv/common/GridDisk.hpp"

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
/// True when the footprint's bounding square reaches beyond the map (as nbv::FootprintChecker::isKnownFree asks).
bool leavesMap(const nbv::GridGeometry &grid, const nbv::Position &center_m, double radius_m)
{
    const nbv::Position margin = nbv::Position::Constant(radius_m);
    return !grid.containsPoint(center_m - margin) || !grid.containsPoint(center_m + margin);
}

/// Calls visit(cell) for each cell of the square ring `ring` cells (Chebyshev) about `middle`.
template <typename Visitor>
void forEachCellOfRing(const nbv::Index &middle, int ring, Visitor &&visit)
{
    if (ring == 0)
    {
        visit(middle);
        return;
    }
    for (int dx = -ring; dx <= ring; ++dx)
    {
        visit(nbv::Index(middle.x() + dx, middle.y() - ring));
        visit(nbv::Index(middle.x() + dx, middle.y() + ring));
    }
    for (int dy = -ring + 1; dy <= ring - 1; ++dy)
    {
        visit(nbv::Index(middle.x() - ring, middle.y() + dy));
        visit(nbv::Index(middle.x() + ring, middle.y() + dy));
    }
}

/// The distance (m) from `center_m` to the nearest cell that is not known free (cells outside the map count), at
/// most `max_distance_m`. Ring by ring outwards, so that a state near a wall costs a few rings, not the whole disk.
double distanceToNearestBlockedCell(const nbv::OccupancyMap &map, const nbv::Position &center_m, double max_distance_m)
{
    const nbv::GridGeometry &grid = map.geometry();
    const nbv::Index middle = grid.indexOf(center_m);
    double nearest_m = max_distance_m;
    for (int ring = 0;; ++ring)
    {
        // The centre lies in the middle cell, so every cell of ring k lies at least k - 1 cells away from it.
        if ((ring - 1) * grid.resolution() >= nearest_m)
            return nearest_m;
        forEachCellOfRing(middle, ring,
                          [&](const nbv::Index &cell)
                          {
                              if (grid.contains(cell) && map.state(cell) == nbv::CellState::Free)
                                  return;
                              nearest_m =
                                  std::min(nearest_m, std::sqrt(nbv::squaredDistanceToCell(grid, cell, center_m)));
                          });
    }
}

}  // namespace

MapValidityChecker::MapValidityChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                                       double robot_radius_m)
  : ob::StateValidityChecker(si)
  , map_(std::move(map))
  , footprint_(*map_, robot_radius_m)
  , position_(si->getStateSpace())
{
    // Exact distances to the slice's cells, capped: never more clearance than there is.
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
}

bool MapValidityChecker::isValid(const ob::State *state) const
{
    return footprint_.isFree(position_.position(state));
}

bool MapValidityChecker::isKnownFree(const ob::State *state) const
{
    return footprint_.isKnownFree(position_.position(state));
}

double MapValidityChecker::clearance(const ob::State *state) const
{
    const nbv::Position center = position_.position(state);
    const double radius = footprint_.radius();
    const double clearance_m = distanceToNearestBlockedCell(*map_, center, radius + kMaxClearance_m) - radius;
    // FCL's contact has no depth to report; it is at least a touch.
    if (clearance_m > 0.0 && footprint_.collidesWithOctree(center))
        return 0.0;
    return std::min(clearance_m, kMaxClearance_m);
}

bool MapValidityChecker::touchesKnownObstacle(const ob::State *state) const
{
    const nbv::Position center = position_.position(state);
    if (leavesMap(map_->geometry(), center, footprint_.radius()))
        return true;
    const bool overlaps_occupied =
        !nbv::forEachCellInDisk(map_->geometry(), center, footprint_.radius(),
                                [&](const nbv::Index &cell) { return map_->state(cell) != nbv::CellState::Occupied; });
    return overlaps_occupied || footprint_.collidesWithOctree(center);
}

bool MapValidityChecker::isBlockedByUnknownOnly(const ob::State *state) const
{
    if (touchesKnownObstacle(state))
        return false;
    return !nbv::forEachCellInDisk(map_->geometry(), position_.position(state), footprint_.radius(),
                                   [&](const nbv::Index &cell)
                                   { return map_->state(cell) != nbv::CellState::Unknown; });
}

}  // namespace nbv_ompl
