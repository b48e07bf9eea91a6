#include "nbv_ompl/NearestFrontier.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <limits>

#include "nbv/FrontierSearch.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
NearestFrontier::NearestFrontier(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationPlanner(si, std::move(map), "NearestFrontier")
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

NearestFrontier::~NearestFrontier()
{
    for (ob::State *state : frontier_states_)
        si_->freeState(state);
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
    for (ob::State *state : frontier_states_)
        si_->freeState(state);
    frontier_states_.clear();
    frontier_cells_.clear();
    chosen_ = -1;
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
    const ob::State *start = pdef_->getStartState(0);
    const nbv::Position robot = statePosition_.position(start);

    double best_cost = std::numeric_limits<double>::infinity();
    for (const nbv::Frontier &frontier : nbv::searchFrontiers(*map_, robot))
    {
        if (ptc)
            return ob::PlannerStatus::TIMEOUT;
        if (frontier.size_m() < min_frontier_size_m_ || blacklist_.contains(frontier.middle_m))
            continue;
        const nbv::Position heading = frontier.middle_m - robot;
        ob::State *goal = si_->allocState();
        statePosition_.set(goal, frontier.middle_m, std::atan2(heading.y(), heading.x()));
        frontier_states_.push_back(goal);
        frontier_cells_.push_back(static_cast<int>(frontier.cells.size()));
        const double cost = potential_scale_ * frontier.min_distance_m - gain_scale_ * frontier.size_m();
        if (cost < best_cost)
        {
            best_cost = cost;
            chosen_ = static_cast<int>(frontier_states_.size()) - 1;
        }
    }
    if (chosen_ < 0)
        return kExplorationComplete;

    auto path = std::make_shared<og::PathGeometric>(si_, start, frontier_states_[chosen_]);
    ob::PlannerSolution solution(path);
    solution.setPlannerName(getName());
    pdef_->addSolutionPath(solution);
    return ob::PlannerStatus::EXACT_SOLUTION;
}

void NearestFrontier::getPlannerData(ob::PlannerData &data) const
{
    Planner::getPlannerData(data);
    if (pdef_ && pdef_->getStartStateCount() > 0)
        data.addStartVertex(ob::PlannerDataVertex(pdef_->getStartState(0)));
    for (std::size_t i = 0; i < frontier_states_.size(); ++i)
    {
        const ob::PlannerDataVertex vertex(frontier_states_[i], frontier_cells_[i]);
        if (static_cast<int>(i) == chosen_)
            data.addGoalVertex(vertex);
        else
            data.addVertex(vertex);
    }
}

}  // namespace nbv_ompl
