#include "nbv_ompl/Plugin.h"

#include <stdexcept>
#include <string>

#include "nbv/Version.hpp"
#include "nbv_ompl/PlannerFactory.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace nbv_ompl
{
namespace
{
class RegistryFactory final : public PlannerFactory
{
public:
    std::vector<std::pair<std::string, std::string>> planners() const override
    {
        std::vector<std::pair<std::string, std::string>> result;
        for (const PlannerEntry &entry : plannerRegistry())
            result.emplace_back(entry.name, entry.description);
        return result;
    }

    std::vector<PlannerParameter> parameters(const std::string &planner) const override
    {
        return plannerParameters(planner);
    }

    ompl::base::PlannerPtr create(const std::string &planner, const ompl::base::SpaceInformationPtr &si,
                                  std::shared_ptr<const nbv::OccupancyMap> map) const override
    {
        return createPlanner(planner, si, std::move(map));
    }

    void useMapForValidity(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                           double robot_radius_m) const override
    {
        nbv_ompl::useMapForValidity(si, std::move(map), robot_radius_m);
    }

    ompl::base::GoalPtr frontierGoal(const ompl::base::SpaceInformationPtr &si,
                                     std::shared_ptr<const nbv::OccupancyMap> map) const override
    {
        return std::make_shared<FrontierGoal>(si, std::move(map));
    }

    void seed(ompl::base::Planner &planner, std::uint_fast32_t seed) const override
    {
        auto *exploration = dynamic_cast<ExplorationPlanner *>(&planner);
        if (exploration == nullptr)
            throw std::invalid_argument("cannot seed planner '" + planner.getName() +
                                        "': it is not one of nbv_explore's exploration planners");
        exploration->setSeed(seed);
    }

    ompl::base::OptimizationObjectivePtr gainObjective(const ompl::base::SpaceInformationPtr &si,
                                                       std::shared_ptr<const nbv::OccupancyMap> map) const override
    {
        return std::make_shared<ExplorationGainObjective>(si, std::move(map));
    }
};

const char *entryField(unsigned int index, bool description)
{
    const std::vector<PlannerEntry> &registry = plannerRegistry();
    if (index >= registry.size())
        return nullptr;
    return description ? registry[index].description.c_str() : registry[index].name.c_str();
}

const char *plannerName(unsigned int index)
{
    return entryField(index, false);
}

const char *plannerDescription(unsigned int index)
{
    return entryField(index, true);
}

const void *opaqueFactory()
{
    return &plannerFactory();
}

}  // namespace

const PlannerFactory &plannerFactory()
{
    static const RegistryFactory factory;
    return factory;
}

}  // namespace nbv_ompl

extern "C" const nbv_plugin *nbv_explore_plugin(void)
{
    static const nbv_plugin plugin = {NBV_PLUGIN_ABI_VERSION,
                                      nbv::kVersion,
                                      static_cast<unsigned int>(nbv_ompl::plannerRegistry().size()),
                                      &nbv_ompl::plannerName,
                                      &nbv_ompl::plannerDescription,
                                      &nbv_ompl::opaqueFactory};
    return &plugin;
}
