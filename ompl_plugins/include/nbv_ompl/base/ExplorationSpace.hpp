#pragma once

#include <memory>

#include <ompl/base/SpaceInformation.h>

#include "nbv/map/OccupancyMap.hpp"

namespace nbv_ompl
{
/// The state spaces the exploration planners accept.
enum class ExplorationSpaceType
{
    /// RealVectorStateSpace(2): a holonomic point robot.
    RealVector2,
    /// SE2StateSpace: position and heading, straight motions (what the simulator uses).
    SE2,
    /// OMPL's DubinsStateSpace: forward-only car-like motion with a minimum turning radius.
    Dubins,
    /// OMPL's ReedsSheppStateSpace: car-like motion forwards and backwards.
    ReedsShepp
};

/// A state space of `type` whose x and y bounds are the map's extent. `turning_radius_m` is used by the Dubins and
/// Reeds-Shepp spaces only. Throws std::invalid_argument for a turning radius that is not positive.
ompl::base::StateSpacePtr makeExplorationStateSpace(ExplorationSpaceType type, const nbv::GridGeometry &bounds,
                                                    double turning_radius_m = 0.5);

/// True when the space's motions are straight lines in the plane (RealVectorStateSpace, SE2StateSpace), false for
/// the curved motions of Dubins and Reeds-Shepp spaces.
bool hasStraightMotions(const ompl::base::StateSpacePtr &space);

/// Makes an existing SpaceInformation (with the caller's own state space: any of ExplorationSpaceType's) check
/// states and motions against `map`: a MapValidityChecker for a round robot of `robot_radius_m` (FCL against the
/// map's octree, known-free slice) and a MapMotionValidator (motions follow the space's own interpolation, checked
/// at least once per map cell). Calls si->setup().
void useMapForValidity(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                       double robot_radius_m);

/// A SpaceInformation over `space` checked against `map` (useMapForValidity).
ompl::base::SpaceInformationPtr makeExplorationSpaceInformation(const ompl::base::StateSpacePtr &space,
                                                                std::shared_ptr<const nbv::OccupancyMap> map,
                                                                double robot_radius_m);

/// The SpaceInformation the exploration simulator uses: an SE2StateSpace bounded by the map.
ompl::base::SpaceInformationPtr makeExplorationSpaceInformation(std::shared_ptr<const nbv::OccupancyMap> map,
                                                                double robot_radius_m);

}  // namespace nbv_ompl
