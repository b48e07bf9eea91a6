#include "nbv_ompl/PlannerRegistry.hpp"

#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/NearestFrontier.hpp"
#include "nbv_ompl/planners/OvershootRRT.hpp"
#include "nbv_ompl/planners/RhNbv.hpp"
#include "nbv_ompl/planners/RrtFrontier.hpp"
#include "nbv_ompl/planners/TourNbv.hpp"

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
/// The number `text` holds, all of it, or nothing.
std::optional<double> numberIn(const std::string &text)
{
    std::istringstream stream(text);
    double value = 0.0;
    if (!(stream >> value) || !(stream >> std::ws).eof())
        return std::nullopt;
    return value;
}

template <typename PlannerType>
PlannerEntry entry(const char *name, const char *description)
{
    return {name, description, [](const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map) {
                return std::make_shared<PlannerType>(si, std::move(map));
            }};
}

/// The interval of OMPL's range suggestion "low:high" or "low:step:high", when it is one.
std::optional<std::pair<double, double>> rangeOf(const std::string &suggestion)
{
    const std::size_t first = suggestion.find(':');
    const std::size_t last = suggestion.rfind(':');
    if (first == std::string::npos)
        return std::nullopt;
    const std::optional<double> low = numberIn(suggestion.substr(0, first));
    const std::optional<double> high = numberIn(suggestion.substr(last + 1));
    if (!low || !high)
        return std::nullopt;
    return std::make_pair(*low, *high);
}

/// Whether `value` is one of the choices a suggestion such as "0,1" or "paper,unknown_peak" lists (any value when
/// the suggestion lists none). A boolean's "0,1" also takes "true" and "false", as OMPL reads them.
bool isOneOfTheChoices(const std::string &suggestion, const std::string &value)
{
    if (suggestion.find(',') == std::string::npos || suggestion.find(':') != std::string::npos)
        return true;
    std::stringstream choices(suggestion);
    for (std::string choice; std::getline(choices, choice, ',');)
        if (choice == value)
            return true;
    return suggestion == "0,1" && (value == "true" || value == "false");
}

/// Whether a numeric range suggestion is one of whole numbers: ParameterRange writes doubles with a decimal point
/// ("0.:0.05:10.") and integers without one ("1:1:1000").
bool isWholeNumberRange(const std::string &suggestion)
{
    return rangeOf(suggestion) && suggestion.find_first_of(".eE") == std::string::npos;
}

/// Whether `text` is a whole number as written ("12", not "1e2" or "2.5", which OMPL's conversion would cut to 1
/// and 2 without a word).
bool isWholeNumberText(const std::string &text)
{
    std::size_t digits = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
    return digits < text.size() && text.find_first_not_of("0123456789", digits) == std::string::npos;
}

/// "[low, high]" for a message, or OMPL's suggestion as it is ("one of 0,1").
std::string rangeText(const std::string &suggestion)
{
    const auto range = rangeOf(suggestion);
    if (!range)
        return suggestion.find(',') != std::string::npos ? "one of " + suggestion : "in the range " + suggestion;
    std::ostringstream text;
    text << "in [" << range->first << ", " << range->second << "]";
    return text.str();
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
        entry<TourNbv>("tour_nbv",
                       "a tour over incrementally kept frontier clusters (after FUEL and TARE): the first cluster "
                       "of the order that sees the most unknown area soonest"),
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
        const std::string suggestion = params[name].getRangeSuggestion();
        const auto range = rangeOf(suggestion);
        const std::optional<double> number = numberIn(value);
        // Refused here, OMPL would print a warning of its own before the error.
        bool accepted = !(range && number && (*number < range->first || *number > range->second)) &&
                        isOneOfTheChoices(suggestion, value) &&
                        (!isWholeNumberRange(suggestion) || isWholeNumberText(value));
        try
        {
            accepted = accepted && params.setParam(name, value);
        }
        catch (const std::exception &)
        {
            accepted = false;  // OMPL's own conversions throw for text that is not a number
        }
        if (!accepted)
            throw std::invalid_argument("invalid value '" + value + "' for parameter '" + name + "' of planner " +
                                        planner.getName() + ": it must be " +
                                        (isWholeNumberRange(suggestion) ? "a whole number written in digits, " : "") +
                                        rangeText(suggestion));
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
