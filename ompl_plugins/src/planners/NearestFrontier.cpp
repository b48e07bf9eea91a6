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
  : ExplorationPlanner(si, std::move(map), "NearestFrontier"), candidates_(si)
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
