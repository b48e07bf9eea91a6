#include "nbv_ompl/base/MapValidityChecker.hpp"

#include <ompl/base/SpaceInformation.h>

#include "nbv/common/GridDisk.hpp"

namespace ob = ompl::base;

namespace nbv_ompl
{
MapValidityChecker::MapValidityChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                                       double robot_radius_m)
  : ob::StateValidityChecker(si)
  , map_(std::move(map))
  , footprint_(*map_, robot_radius_m)
  , position_(si->getStateSpace())
{
}

bool MapValidityChecker::isValid(const ob::State *state) const
{
    return footprint_.isFree(position_.position(state));
}

bool MapValidityChecker::isKnownFree(const ob::State *state) const
{
    return footprint_.isKnownFree(position_.position(state));
}

bool MapValidityChecker::touchesKnownObstacle(const ob::State *state) const
{
    const nbv::Position center = position_.position(state);
    const nbv::GridGeometry &grid = map_->geometry();
    const nbv::Position margin = nbv::Position::Constant(footprint_.radius());
    if (!grid.containsPoint(center - margin) || !grid.containsPoint(center + margin))
        return true;
    const bool clear =
        nbv::forEachCellInDisk(grid, center, footprint_.radius(),
                               [&](const nbv::Index &cell) { return map_->state(cell) != nbv::CellState::Occupied; });
    return !clear || footprint_.collidesWithOctree(center);
}

bool MapValidityChecker::isBlockedByUnknownOnly(const ob::State *state) const
{
    const nbv::Position center = position_.position(state);
    const nbv::GridGeometry &grid = map_->geometry();
    const nbv::Position margin = nbv::Position::Constant(footprint_.radius());
    if (!grid.containsPoint(center - margin) || !grid.containsPoint(center + margin))
        return false;
    bool touches_unknown = false;
    const bool no_obstacle = nbv::forEachCellInDisk(grid, center, footprint_.radius(),
                                                    [&](const nbv::Index &cell)
                                                    {
                                                        const nbv::CellState state_of_cell = map_->state(cell);
                                                        touches_unknown =
                                                            touches_unknown || state_of_cell == nbv::CellState::Unknown;
                                                        return state_of_cell != nbv::CellState::Occupied;
                                                    });
    return no_obstacle && touches_unknown && !footprint_.collidesWithOctree(center);
}

}  // namespace nbv_ompl
