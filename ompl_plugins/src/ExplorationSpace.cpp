#include "nbv_ompl/ExplorationSpace.hpp"

#include <ompl/base/spaces/SE2StateSpace.h>

#include "nbv_ompl/MapMotionValidator.hpp"
#include "nbv_ompl/MapValidityChecker.hpp"

namespace ob = ompl::base;

namespace nbv_ompl
{
ob::SpaceInformationPtr makeExplorationSpaceInformation(std::shared_ptr<const nbv::OccupancyMap> map,
                                                        double robot_radius_m)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    const nbv::GridGeometry &grid = map->geometry();
    bounds.setLow(0, grid.minCorner().x());
    bounds.setLow(1, grid.minCorner().y());
    bounds.setHigh(0, grid.maxCorner().x());
    bounds.setHigh(1, grid.maxCorner().y());
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<MapValidityChecker>(si, map, robot_radius_m));
    si->setMotionValidator(std::make_shared<MapMotionValidator>(si));
    si->setStateValidityCheckingResolution(grid.resolution() / space->getMaximumExtent());
    si->setup();
    return si;
}

}  // namespace nbv_ompl
