#include "nbv/session/OmplGoalPlanner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <stdexcept>

#include "nbv/common/Types.hpp"

#include "nbv/common/Footprint.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv_ompl::ExplorationPlanner;
using nbv_ompl::FrontierGoal;
using nbv_ompl::MapValidityChecker;

namespace nbv
{
namespace
{
/// A tiny all-unknown map to validate a configuration before the first real decision.
std::shared_ptr<const OccupancyMap> probeMap()
{
    return std::make_shared<OccupancyMap>(GridGeometry(Position(0.0, 0.0), 0.05, 20, 20));
}

/// The parameters to apply: the episode's sensor for a planner that models one, then the user's, which win.
std::map<std::string, std::string> parametersFor(const ob::Planner &planner, const OmplPlannerConfig &config)
{
    std::map<std::string, std::string> parameters;
    // An episode is one exploration run: what a planner learns across its decisions is kept (see
    // ExplorationPlanner::setKeepBetweenQueries).
    parameters["keep_between_queries"] = "1";
    if (planner.params().hasParam("sensor_range"))
        parameters["sensor_range"] = std::to_string(config.sensor.range_max_m);
    if (planner.params().hasParam("sensor_fov_deg"))
        parameters["sensor_fov_deg"] = std::to_string(config.sensor.field_of_view_rad * 180.0 / kPi);
    for (const auto &[name, value] : config.parameters)
        parameters[name] = value;
    return parameters;
}

}  // namespace

OmplGoalPlanner::OmplGoalPlanner(const OmplPlannerConfig &config) : config_(config)
{
    if (!(config.time_limit_s > 0.0))
        throw std::invalid_argument("planner time limit must be positive, got " + std::to_string(config.time_limit_s));
    const auto map = probeMap();
    const Footprint footprint(config.robot_radius_m, map->resolution());
    ob::PlannerPtr probe = nbv_ompl::createPlanner(
        config.planner, nbv_ompl::makeExplorationSpaceInformation(map, footprint.navigationRadius()), map);
    nbv_ompl::applyParameters(*probe, parametersFor(*probe, config));
    parameter_values_ = nbv_ompl::parameterValues(*probe);
}

OmplGoalPlanner::~OmplGoalPlanner() = default;

void OmplGoalPlanner::setUpFor(const OccupancyMap &map)
{
    if (map_.get() == &map)
        return;
    // The episode owns the map and outlives this decision: share it without taking ownership.
    const std::shared_ptr<const OccupancyMap> shared(std::shared_ptr<const OccupancyMap>(), &map);
    const Footprint footprint(config_.robot_radius_m, map.resolution());
    si_ = nbv_ompl::makeExplorationSpaceInformation(shared, footprint.navigationRadius());
    frontier_reach_m_ = footprint.frontierReach();
    planner_ = nbv_ompl::createPlanner(config_.planner, si_, shared);
    nbv_ompl::applyParameters(*planner_, parametersFor(*planner_, config_));
    planner_->setup();
    last_goal_.reset();  // a goal chosen on another map has no reason on this one
    goal_at_frontier_ = false;
    // Work between decisions (update()) draws random numbers too: seed the planner before any of it happens.
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
        exploration->setSeed(config_.seed * 1000003u + 999983u);
    map_ = shared;  // only once everything above succeeded
}

Position OmplGoalPlanner::plannerStart(const Position &robot_m) const
{
    // The planner checks states with the navigation radius, which is larger than the body, so a robot that brushed
    // past a wall may stand where the planner would refuse the start. Start from the nearest valid cell centre within
    // the difference instead: the episode uses only the view the path leads to, and navigation plans from the robot.
    if (!touchesObstacle(robot_m))
        return robot_m;  // valid, or touching unknown space only: the planner takes it as it is
    const auto &checker = static_cast<const MapValidityChecker &>(*si_->getStateValidityChecker());
    const GridGeometry &grid = map_->geometry();
    const double search_m = checker.robotRadius() - config_.robot_radius_m + grid.resolution();
    std::optional<Position> nearest;
    forEachCellInDisk(grid, robot_m, search_m,
                      [&](const Index &cell)
                      {
                          const Position center = grid.centerOf(cell);
                          if ((!nearest || (center - robot_m).norm() < (*nearest - robot_m).norm()) &&
                              grid.contains(cell) && checker.footprint().isFree(center))
                              nearest = center;
                          return true;
                      });
    return nearest.value_or(robot_m);
}

bool OmplGoalPlanner::touchesObstacle(const Position &position_m) const
{
    ob::ScopedState<ob::SE2StateSpace> state(si_);
    state->setXY(position_m.x(), position_m.y());
    return static_cast<const MapValidityChecker &>(*si_->getStateValidityChecker()).touchesKnownObstacle(state.get());
}

void OmplGoalPlanner::setTeammateGoals(const std::vector<Position> &goals_m, double radius_m)
{
    teammate_goals_m_ = goals_m;
    teammate_radius_m_ = radius_m;
}

GoalDecision OmplGoalPlanner::nextGoal(const OccupancyMap &map, const Pose2 &robot)
{
    setUpFor(map);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    ob::ScopedState<ob::SE2StateSpace> start(si_);
    const Position start_m = plannerStart(robot.position());
    start->setXY(start_m.x(), start_m.y());
    start->setYaw(wrapYaw(robot.yaw_rad));  // SO(2) asserts on [-pi, pi); any GoalPlanner caller may pass more
    pdef->addStartState(start);
    last_goal_ = std::make_shared<FrontierGoal>(si_, map_, frontier_reach_m_);
    goal_at_frontier_ = false;
    pdef->setGoal(last_goal_);

    planner_->clear();
    planner_->setProblemDefinition(pdef);
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
    {
        exploration->setSeed(config_.seed * 1000003u + decisions_);
        exploration->setTeammateGoals(teammate_goals_m_, teammate_radius_m_);
    }
    ++decisions_;
    const ob::PlannerStatus status = planner_->solve(ob::timedPlannerTerminationCondition(config_.time_limit_s));

    GoalDecision decision;
    decision.message = status.asString();
    if (ExplorationPlanner::isExplorationComplete(status))
    {
        decision.status = GoalDecision::Status::ExplorationComplete;
        decision.message = "no frontier within reach";
        return decision;
    }
    if (status == ExplorationPlanner::kPlannerGaveUp)
    {
        decision.status = GoalDecision::Status::GaveUp;
        const auto *exploration = dynamic_cast<const ExplorationPlanner *>(planner_.get());
        decision.message = "the planner gave up: frontiers are within reach, but none it will go to";
        if (exploration != nullptr && !exploration->giveUpReason().empty())
            decision.message += " (" + exploration->giveUpReason() + ")";
        return decision;
    }
    if (status == ob::PlannerStatus::INVALID_START)
    {
        // plannerStart() found no place for the planner's footprint next to the robot: it stands in a gap its map
        // narrowed below the planner's clearance. Asking again from there gives the same answer.
        decision.status = GoalDecision::Status::GaveUp;
        decision.message =
            "the planner refused the robot's position as a start: the robot stands closer to a wall "
            "than the planner's clearance";
        return decision;
    }
    const ob::PathPtr path = pdef->getSolutionPath();
    if (!status || !path)
        return decision;
    const auto &geometric = static_cast<const og::PathGeometric &>(*path);
    const auto *view = geometric.getState(geometric.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
    decision.status = GoalDecision::Status::Goal;
    decision.goal_m = Position(view->getX(), view->getY());
    goal_at_frontier_ = status == ob::PlannerStatus::EXACT_SOLUTION;
    return decision;
}

void OmplGoalPlanner::observe(const OccupancyMap &map, const Pose2 &robot)
{
    setUpFor(map);
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
        exploration->update(robot.position());
}

void OmplGoalPlanner::onGoalFailed(const Position &goal_m)
{
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
        exploration->reportFailedGoal(goal_m);
}

bool OmplGoalPlanner::goalLostItsReason(const OccupancyMap &map, const Position &goal_m)
{
    // Only a view that lay on a frontier when chosen has a reason the map can take away; an approximate answer
    // (RH-NBV's receding-horizon step, a budget cut short) is kept until it is reached or the period is up.
    if (!goal_at_frontier_ || !last_goal_)
        return false;
    setUpFor(map);
    ob::ScopedState<ob::SE2StateSpace> state(si_);
    state->setXY(goal_m.x(), goal_m.y());
    return !last_goal_->isSatisfied(state.get());
}

bool OmplGoalPlanner::frontierReachableFrom(const OccupancyMap &map, const Position &position_m)
{
    setUpFor(map);
    // The test needs the goal of a query (its frontier radius and size): before the first decision there is none.
    const auto *exploration = dynamic_cast<const ExplorationPlanner *>(planner_.get());
    return decisions_ > 0 && exploration != nullptr && exploration->frontierReachableFrom(plannerStart(position_m));
}

}  // namespace nbv
