#include "nbv_ompl/planners/NearestFrontier.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "nbv/exploration/FrontierSearch.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// The numeric parameters, each range written only here (see ParameterRange); what a value does is said with
/// its setter in the header.
constexpr ParameterRange<double> kPotentialScaleParam{"potential_scale", 0.0, 0.5, 100.0};
constexpr ParameterRange<double> kGainScaleParam{"gain_scale", 0.0, 0.5, 100.0};
constexpr ParameterRange<double> kMinFrontierSizeParam{"min_frontier_size", 0.0, 0.05, 10.0};
constexpr ParameterRange<double> kBlacklistRadiusParam{"blacklist_radius", 0.0, 0.1, 10.0};

}  // namespace

NearestFrontier::NearestFrontier(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationPlanner(si, std::move(map), "nearest_frontier"), candidates_(si)
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    declareParam(kPotentialScaleParam, this, &NearestFrontier::setPotentialScale, &NearestFrontier::getPotentialScale);
    declareParam(kGainScaleParam, this, &NearestFrontier::setGainScale, &NearestFrontier::getGainScale);
    declareParam(kMinFrontierSizeParam, this, &NearestFrontier::setMinFrontierSize,
                 &NearestFrontier::getMinFrontierSize);
    declareParam(kBlacklistRadiusParam, this, &NearestFrontier::setBlacklistRadius,
                 &NearestFrontier::getBlacklistRadius);
}

void NearestFrontier::setPotentialScale(double scale)
{
    kPotentialScaleParam.require(scale);
    potential_scale_ = scale;
}

void NearestFrontier::setGainScale(double scale)
{
    kGainScaleParam.require(scale);
    gain_scale_ = scale;
}

void NearestFrontier::setMinFrontierSize(double size_m)
{
    kMinFrontierSizeParam.require(size_m);
    min_frontier_size_m_ = size_m;
}

void NearestFrontier::setBlacklistRadius(double radius_m)
{
    kBlacklistRadiusParam.require(radius_m);
    blacklist_.setRadius(radius_m);
}

void NearestFrontier::clear()
{
    ExplorationPlanner::clear();
    candidates_.clear();
    if (!getKeepBetweenQueries())
        blacklist_.clear();
}

void NearestFrontier::reportFailedGoal(const nbv::Position &goal_m)
{
    blacklist_.add(goal_m);
}

ob::PlannerStatus NearestFrontier::solve(const ob::PlannerTerminationCondition &ptc)
{
    if (const std::optional<ob::PlannerStatus> answered = beginQuery())
        return *answered;
    candidates_.clear();
    const nbv::Position robot = statePosition_.position(startState());

    // explore_lite's choice: the cheapest frontier that is large enough and not blacklisted.
    std::vector<std::pair<double, nbv::Frontier>> ranked;
    for (nbv::Frontier &frontier : nbv::searchFrontiers(*map_, robot))
    {
        if (frontier.size_m() < min_frontier_size_m_ || blacklist_.contains(frontier.middle_m))
            continue;
        // A frontier a teammate heads for counts as further away.
        const double cost = potential_scale_ * (frontier.min_distance_m + teammateDetour(frontier.middle_m)) -
                            gain_scale_ * frontier.size_m();
        ranked.emplace_back(cost, std::move(frontier));
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    if (ranked.empty())
        return giveUp("every reachable frontier is too small or blacklisted");

    for (const auto &[cost, frontier] : ranked)
        candidates_.add(frontier.middle_m, robot, static_cast<int>(frontier.cells.size()));
    const auto notBlacklisted = [&](const nbv::Position &view_m) { return !blacklist_.contains(view_m); };
    // The route through known space to a view of the cheapest frontier that has one.
    for (const auto &[cost, frontier] : ranked)
    {
        std::optional<og::PathGeometric> route = routeToView(frontier.cells, frontier.middle_m, notBlacklisted, ptc);
        if (routeStopped())
            return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
        if (!route)
            continue;
        const ob::State *view = route->getState(route->getStateCount() - 1);
        candidates_.choose(
            candidates_.add(statePosition_.position(view), robot, static_cast<int>(frontier.cells.size())));
        reportProgress(-cost, 0, ranked.size());
        return publish(*route, -cost);
    }
    return answerWithoutView("no view of a frontier can be reached on the lattice of cell centres");
}

void NearestFrontier::getPlannerData(ob::PlannerData &data) const
{
    ExplorationPlanner::getPlannerData(data);
    candidates_.exportTo(data, pdef_);
}

}  // namespace nbv_ompl
