#pragma once

#include <memory>

#include <ompl/base/SpaceInformation.h>

#include "nbv/OccupancyMap.hpp"

namespace nbv_ompl
{
/// The SpaceInformation the exploration simulator uses: an SE2StateSpace bounded by the map, a
/// MapValidityChecker for a round robot of `robot_radius_m`, and motions checked at least once per map cell.
ompl::base::SpaceInformationPtr makeExplorationSpaceInformation(std::shared_ptr<const nbv::OccupancyMap> map,
                                                                double robot_radius_m);

}  // namespace nbv_ompl
