#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "nbv/map/OccupancyMap.hpp"

namespace nbv_ompl
{
/// One exploration planner that can be created by name.
struct PlannerEntry
{
    std::string name;         ///< the name createPlanner() takes, and the planner's getName()
    std::string description;  ///< one line
    /// Makes the planner for a SpaceInformation and a map.
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &,
                                         std::shared_ptr<const nbv::OccupancyMap>)>
        create;
};

/// Every exploration planner of the library, in a fixed order.
const std::vector<PlannerEntry> &plannerRegistry();
/// The planner called `name` (its getName(), or the "geometric_" + name that ompl::tools::Benchmark records); throws
/// std::invalid_argument listing the known names when there is none.
const PlannerEntry &findPlanner(const std::string &name);
ompl::base::PlannerPtr createPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si,
                                     std::shared_ptr<const nbv::OccupancyMap> map);

/// One OMPL parameter of a planner: its name, its default value and OMPL's range suggestion ("lo:step:hi" or
/// "0,1" for booleans).
struct PlannerParameter
{
    std::string name;           ///< OMPL parameter name
    std::string default_value;  ///< its value in a new planner
    std::string range;          ///< OMPL's range suggestion
};

/// The parameters of the planner called `name`, with their defaults and ranges, sorted by name.
std::vector<PlannerParameter> plannerParameters(const std::string &name);

/// Sets OMPL parameters by name; throws std::invalid_argument naming the parameter when it is unknown to the planner
/// or its value is rejected (with the parameter's range).
void applyParameters(ompl::base::Planner &planner, const std::map<std::string, std::string> &parameters);
/// The planner's parameters with their current values.
std::map<std::string, std::string> parameterValues(const ompl::base::Planner &planner);

}  // namespace nbv_ompl
