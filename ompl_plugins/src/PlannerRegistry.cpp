#include "nbv_ompl/PlannerRegistry.hpp"

#include <stdexcept>

#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/NearestFrontier.hpp"
#include "nbv_ompl/planners/OvershootRRT.hpp"
#include "nbv_ompl/planners/RhNbv.hpp"
#include "nbv_ompl/planners/RrtFrontier.hpp"

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
template <typename PlannerType>
PlannerEntry entry(const char *name, const char *description)
{
    return {name, description, [](const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map) {
                return std::make_shared<PlannerType>(si, std::move(map));
            }};
}

}  // namespace

const std::vector<PlannerEntry> &plannerRegistry()
{
    static const std::vector<PlannerEntry> registry = {
        entry<OvershootRRT>("overshoot_rrt",
                            "the paper's overshoot RRT: next-best view from a gain-scored tree in known space"),
        entry<RhNbv>("rh_nbv",
                     "receding-horizon next-best view (Bircher et al. 2016) in 2D: visibility gain, "
                     "first edge of the best branch"),
        entry<RrtFrontier>("rrt_frontier",
                           "RRT frontier detection (Umari and Mukhopadhyay 2017): global and local "
                           "detectors, mean-shift filter, revenue assigner"),
        entry<NearestFrontier>("nearest_frontier",
                               "classic frontier exploration (Yamauchi 1997, explore_lite): the cheapest frontier"),
    };
    return registry;
}

const PlannerEntry &findPlanner(const std::string &name)
{
    // ompl::tools::Benchmark names a geometric planner "geometric_" + getName() in its logs and database.
    const std::string benchmark_prefix = "geometric_";
    const std::string bare = name.rfind(benchmark_prefix, 0) == 0 ? name.substr(benchmark_prefix.size()) : name;
    std::string known;
    for (const PlannerEntry &planner : plannerRegistry())
    {
        if (planner.name == bare)
            return planner;
        known += (known.empty() ? "" : ", ") + planner.name;
    }
    throw std::invalid_argument("unknown planner '" + name + "' (available: " + known + ")");
}

ob::PlannerPtr createPlanner(const std::string &name, const ob::SpaceInformationPtr &si,
                             std::shared_ptr<const nbv::OccupancyMap> map)
{
    return findPlanner(name).create(si, std::move(map));
}

void applyParameters(ob::Planner &planner, const std::map<std::string, std::string> &parameters)
{
    ob::ParamSet &params = planner.params();
    for (const auto &[name, value] : parameters)
    {
        if (!params.hasParam(name))
        {
            std::vector<std::string> names;
            params.getParamNames(names);
            std::string known;
            for (const std::string &candidate : names)
                known += (known.empty() ? "" : ", ") + candidate;
            throw std::invalid_argument("planner " + planner.getName() + " has no parameter '" + name +
                                        "' (parameters: " + known + ")");
        }
        bool accepted = false;
        try
        {
            accepted = params.setParam(name, value);
        }
        catch (const std::exception &)
        {
            accepted = false;  // OMPL's own conversions throw for text that is not a number
        }
        if (!accepted)
            throw std::invalid_argument("invalid value '" + value + "' for parameter '" + name + "' of planner " +
                                        planner.getName() + " (range " + params[name].getRangeSuggestion() + ")");
    }
}

std::vector<PlannerParameter> plannerParameters(const std::string &name)
{
    // Parameters belong to planner instances: make one on a tiny map, read them, let it go.
    const auto map = std::make_shared<const nbv::OccupancyMap>(nbv::GridGeometry(nbv::Position(0, 0), 0.05, 8, 8));
    const ob::PlannerPtr planner = createPlanner(name, makeExplorationSpaceInformation(map, 0.1), map);
    std::vector<PlannerParameter> result;
    for (const auto &[parameter, value] : planner->params().getParams())
        result.push_back({parameter, value->getValue(), value->getRangeSuggestion()});
    return result;
}

std::map<std::string, std::string> parameterValues(const ob::Planner &planner)
{
    std::map<std::string, std::string> values;
    planner.params().getParams(values);
    return values;
}

}  // namespace nbv_ompl
