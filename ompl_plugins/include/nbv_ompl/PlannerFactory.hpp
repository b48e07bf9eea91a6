#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"

namespace nbv_ompl
{
/// Everything a host needs to plan with the library's planners, behind virtual functions, so that a host that
/// loaded the plugin with dlopen() reaches it through the plugin's C entry point alone (nbv_ompl/Plugin.h), never
/// through our C++ symbols. A host that links the library may use it too (plannerFactory()). Its layout is part of
/// the plugin's ABI: a change to it raises NBV_PLUGIN_ABI_VERSION.
class PlannerFactory
{
public:
    virtual ~PlannerFactory() = default;

    /// Names and one-line descriptions of every planner.
    virtual std::vector<std::pair<std::string, std::string>> planners() const = 0;
    /// A planner's parameters with defaults and ranges; throws std::invalid_argument for an unknown name.
    virtual std::vector<PlannerParameter> parameters(const std::string &planner) const = 0;
    /// A planner by name for the caller's SpaceInformation and map; throws std::invalid_argument for an unknown
    /// name or a state space the planners do not accept.
    virtual ompl::base::PlannerPtr create(const std::string &planner, const ompl::base::SpaceInformationPtr &si,
                                          std::shared_ptr<const nbv::OccupancyMap> map) const = 0;
    /// Makes `si` check states and motions against `map` (nbv_ompl::useMapForValidity).
    virtual void useMapForValidity(const ompl::base::SpaceInformationPtr &si,
                                   std::shared_ptr<const nbv::OccupancyMap> map, double robot_radius_m) const = 0;
    /// The goal every exploration planner expects: a state at the edge of known space (nbv_ompl::FrontierGoal).
    virtual ompl::base::GoalPtr frontierGoal(const ompl::base::SpaceInformationPtr &si,
                                             std::shared_ptr<const nbv::OccupancyMap> map) const = 0;
    /// Seeds the random number generator of a planner that create() made (ExplorationPlanner::setSeed): the same
    /// seed, map and start give the same answer. Throws std::invalid_argument naming the planner when it is not one
    /// of the library's exploration planners (an OMPL planner is seeded through ompl::RNG::setSeed instead).
    virtual void seed(ompl::base::Planner &planner, std::uint_fast32_t seed) const = 0;
    /// The paper's exploration gain (nbv_ompl::ExplorationGainObjective, maximised) over `map` with its default
    /// parameters: the objective the planners score with, for a host that scores any planner's answer alike.
    virtual ompl::base::OptimizationObjectivePtr gainObjective(const ompl::base::SpaceInformationPtr &si,
                                                               std::shared_ptr<const nbv::OccupancyMap> map) const = 0;
};

/// The library's factory, for hosts that link it.
const PlannerFactory &plannerFactory();

}  // namespace nbv_ompl
