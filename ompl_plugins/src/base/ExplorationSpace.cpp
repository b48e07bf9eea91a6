#include "nbv_ompl/base/ExplorationSpace.hpp"

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "nbv_ompl/base/MapMotionValidator.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
ob::RealVectorBounds boundsOf(const nbv::GridGeometry &grid)
{
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, grid.minCorner().x());
    bounds.setLow(1, grid.minCorner().y());
    bounds.setHigh(0, grid.maxCorner().x());
    bounds.setHigh(1, grid.maxCorner().y());
    return bounds;
}

template <typename Space, typename... Arguments>
ob::StateSpacePtr boundedSpace(const nbv::GridGeometry &grid, Arguments... arguments)
{
    auto space = std::make_shared<Space>(arguments...);
    space->setBounds(boundsOf(grid));
    return space;
}

}  // namespace

ob::StateSpacePtr makeExplorationStateSpace(ExplorationSpaceType type, const nbv::GridGeometry &bounds,
                                            double turning_radius_m)
{
    if ((type == ExplorationSpaceType::Dubins || type == ExplorationSpaceType::ReedsShepp) &&
        !(turning_radius_m > 0.0 && std::isfinite(turning_radius_m)))
        throw std::invalid_argument("turning radius must be a positive number of metres, got " +
                                    std::to_string(turning_radius_m));
    switch (type)
    {
        case ExplorationSpaceType::RealVector2:
            return boundedSpace<ob::RealVectorStateSpace>(bounds, 2u);
        case ExplorationSpaceType::SE2:
            return boundedSpace<ob::SE2StateSpace>(bounds);
        case ExplorationSpaceType::Dubins:
            return boundedSpace<ob::DubinsStateSpace>(bounds, turning_radius_m, false);
        case ExplorationSpaceType::ReedsShepp:
            return boundedSpace<ob::ReedsSheppStateSpace>(bounds, turning_radius_m);
    }
    throw std::invalid_argument("unknown exploration space type");
}

bool hasStraightMotions(const ob::StateSpacePtr &space)
{
    return !std::dynamic_pointer_cast<ob::DubinsStateSpace>(space) &&
           !std::dynamic_pointer_cast<ob::ReedsSheppStateSpace>(space);
}

void useMapForValidity(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                       double robot_radius_m)
{
    const double resolution = map->resolution();
    si->setStateValidityChecker(std::make_shared<MapValidityChecker>(si, std::move(map), robot_radius_m));
    si->setMotionValidator(std::make_shared<MapMotionValidator>(si));
    si->setStateValidityCheckingResolution(resolution / si->getStateSpace()->getMaximumExtent());
    si->setup();
}

ob::SpaceInformationPtr makeExplorationSpaceInformation(const ob::StateSpacePtr &space,
                                                        std::shared_ptr<const nbv::OccupancyMap> map,
                                                        double robot_radius_m)
{
    auto si = std::make_shared<ob::SpaceInformation>(space);
    useMapForValidity(si, std::move(map), robot_radius_m);
    return si;
}

ob::SpaceInformationPtr makeExplorationSpaceInformation(std::shared_ptr<const nbv::OccupancyMap> map,
                                                        double robot_radius_m)
{
    const ob::StateSpacePtr space = makeExplorationStateSpace(ExplorationSpaceType::SE2, map->geometry());
    return makeExplorationSpaceInformation(space, std::move(map), robot_radius_m);
}

}  // namespace nbv_ompl
