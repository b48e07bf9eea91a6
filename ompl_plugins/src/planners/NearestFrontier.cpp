#include "nbv_ompl/planners/NearestFrontier.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <limits>

#include "nbv/exploration/FrontierSearch.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
NearestFrontier::NearestFrontier(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationPlanner(si, std::move(map), "NearestFrontier"), candidates_(si)
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    Planner::declareParam<double>("potential_scale", this, &NearestFrontier::setPotentialScale,
                                  &NearestFrontier::getPotentialScale, "0.:0.5:100.");
    Planner::declareParam<double>("gain_scale", this, &NearestFrontier::setGainScale, &NearestFrontier::getGainScale,
                                  "0.:0.5:100.");
    Planner::declareParam<double>("min_frontier_size", this, &NearestFrontier::setMinFrontierSize,
                                  &NearestFrontier::getMinFrontierSize, "0.:0.05:10.");
    Planner::declareParam<double>("blacklist_radius", this, &NearestFrontier::setBlacklistRadius,
                                  &NearestFrontier::getBlacklistRadius, "0.:0.1:10.");
}

void NearestFrontier::setPotentialScale(double scale)
{
    requireInRange("potential_scale", scale, 0.0, 100.0);
    potential_scale_ = scale;
}

void NearestFrontier::setGainScale(double scale)
{
    requireInRange("gain_scale", scale, 0.0, 100.0);
    gain_scale_ = scale;
}

void NearestFrontier::setMinFrontierSize(double size_m)
{
    requireInRange("min_frontier_size", size_m, 0.0, 10.0);
    min_frontier_size_m_ = size_m;
}

void NearestFrontier::setBlacklistRadius(double radius_m)
{
    requireInRange("blacklist_radius", radius_m, 0.0, 10.0);
    blacklist_.setRadius(radius_m);
}

void NearestFrontier::clear()
{
    Planner::clear();
    candidates_.clear();
}

void NearestFrontier::reportFailedGoal(const nbv::Position &goal_m)
{
    blacklist_.add(goal_m);
}

ob::PlannerStatus NearestFrontier::solve(const ob::PlannerTerminationCondition &ptc)
{
    prepareQuery();
    if (pdef_->getStartStateCount() == 0)
        return ob::PlannerStatus::INVALID_START;
    clear();
    const nbv::Position robot = statePosition_.position(pdef_->getStartState(0));

    double best_cost = std::numeric_limits<double>::infinity();
    for (const nbv::Frontier &frontier : nbv::searchFrontiers(*map_, robot))
    {
        if (ptc)
            return ob::PlannerStatus::TIMEOUT;
        if (frontier.size_m() < min_frontier_size_m_ || blacklist_.contains(frontier.middle_m))
            continue;
        const std::size_t candidate =
            candidates_.add(frontier.middle_m, robot, static_cast<int>(frontier.cells.size()));
        const double cost = potential_scale_ * frontier.min_distance_m - gain_scale_ * frontier.size_m();
        if (cost < best_cost)
        {
            best_cost = cost;
            candidates_.choose(candidate);
        }
    }
    if (!candidates_.hasChoice())
        return kExplorationComplete;
    candidates_.publish(pdef_, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void NearestFrontier::getPlannerData(ob::PlannerData &data) const
{
    Planner::getPlannerData(data);
    candidates_.exportTo(data, pdef_);
}

}  // namespace nbv_ompl
