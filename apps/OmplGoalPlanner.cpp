#include "OmplGoalPlanner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <optional>
#include <stdexcept>

#include "nbv/common/Footprint.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// A tiny all-unknown map to validate a configuration before the first real decision.
std::shared_ptr<const nbv::OccupancyMap> probeMap()
{
    return std::make_shared<nbv::OccupancyMap>(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.05, 20, 20));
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
        parameters["sensor_fov_deg"] = std::to_string(config.sensor.field_of_view_rad * 180.0 / M_PI);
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
    const nbv::Footprint footprint(config.robot_radius_m, map->resolution());
    ob::PlannerPtr probe =
        createPlanner(config.planner, makeExplorationSpaceInformation(map, footprint.navigationRadius()), map);
    applyParameters(*probe, parametersFor(*probe, config));
    parameter_values_ = nbv_ompl::parameterValues(*probe);
}

OmplGoalPlanner::~OmplGoalPlanner() = default;

void OmplGoalPlanner::setUpFor(const nbv::OccupancyMap &map)
{
    if (map_.get() == &map)
        return;
    // The episode owns the map and outlives this decision: share it without taking ownership.
    const std::shared_ptr<const nbv::OccupancyMap> shared(std::shared_ptr<const nbv::OccupancyMap>(), &map);
    const nbv::Footprint footprint(config_.robot_radius_m, map.resolution());
    si_ = makeExplorationSpaceInformation(shared, footprint.navigationRadius());
    frontier_reach_m_ = footprint.frontierReach();
    planner_ = createPlanner(config_.planner, si_, shared);
    applyParameters(*planner_, parametersFor(*planner_, config_));
    planner_->setup();
    // Work between decisions (update()) draws random numbers too: seed the planner before any of it happens.
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
        exploration->setSeed(config_.seed * 1000003u + 999983u);
    map_ = shared;           // only once everything above succeeded
    first_start_m_.reset();  // a new map is a new episode
}

nbv::Position OmplGoalPlanner::plannerStart(const nbv::Position &robot_m) const
{
    // The planner checks states with the navigation radius, which is larger than the body, so a robot that brushed
    // past a wall may stand where the planner would refuse the start. Start from the nearest valid cell centre within
    // the difference instead: the episode uses only the view the path leads to, and navigation plans from the robot.
    if (!touchesObstacle(robot_m))
        return robot_m;  // valid, or touching unknown space only: the planner takes it as it is
    const auto &checker = static_cast<const MapValidityChecker &>(*si_->getStateValidityChecker());
    const nbv::GridGeometry &grid = map_->geometry();
    const double search_m = checker.robotRadius() - config_.robot_radius_m + grid.resolution();
    std::optional<nbv::Position> nearest;
    nbv::forEachCellInDisk(grid, robot_m, search_m,
                           [&](const nbv::Index &cell)
                           {
                               const nbv::Position center = grid.centerOf(cell);
                               if ((!nearest || (center - robot_m).norm() < (*nearest - robot_m).norm()) &&
                                   grid.contains(cell) && checker.footprint().isFree(center))
                                   nearest = center;
                               return true;
                           });
    return nearest.value_or(robot_m);
}

bool OmplGoalPlanner::touchesObstacle(const nbv::Position &position_m) const
{
    ob::ScopedState<ob::SE2StateSpace> state(si_);
    state->setXY(position_m.x(), position_m.y());
    return static_cast<const MapValidityChecker &>(*si_->getStateValidityChecker()).touchesKnownObstacle(state.get());
}

nbv::GoalDecision OmplGoalPlanner::nextGoal(const nbv::OccupancyMap &map, const nbv::Pose2 &robot)
{
    setUpFor(map);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    ob::ScopedState<ob::SE2StateSpace> start(si_);
    const nbv::Position start_m = plannerStart(robot.position());
    if (!first_start_m_)
        first_start_m_ = start_m;
    start->setXY(start_m.x(), start_m.y());
    start->setYaw(nbv::wrapYaw(robot.yaw_rad));  // SO(2) asserts on [-pi, pi); any GoalPlanner caller may pass more
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<FrontierGoal>(si_, map_, frontier_reach_m_));

    planner_->clear();
    planner_->setProblemDefinition(pdef);
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
        exploration->setSeed(config_.seed * 1000003u + decisions_);
    ++decisions_;
    const ob::PlannerStatus status = planner_->solve(ob::timedPlannerTerminationCondition(config_.time_limit_s));

    nbv::GoalDecision decision;
    decision.message = status.asString();
    if (ExplorationPlanner::isExplorationComplete(status))
    {
        const auto *exploration = dynamic_cast<const ExplorationPlanner *>(planner_.get());
        if (exploration != nullptr && exploration->frontierReachableFrom(*first_start_m_))
        {
            decision.status = nbv::GoalDecision::Status::GaveUp;
            decision.message =
                "the robot is boxed in by its map: no frontier is within reach of where it stands, though one is "
                "within reach of where it started";
            return decision;
        }
        decision.status = nbv::GoalDecision::Status::ExplorationComplete;
        decision.message = "no frontier within reach";
        return decision;
    }
    if (status == ExplorationPlanner::kPlannerGaveUp)
    {
        decision.status = nbv::GoalDecision::Status::GaveUp;
        const auto *exploration = dynamic_cast<const ExplorationPlanner *>(planner_.get());
        decision.message = "the planner gave up: frontiers are within reach, but none it will go to";
        if (exploration != nullptr && !exploration->giveUpReason().empty())
            decision.message += " (" + exploration->giveUpReason() + ")";
        return decision;
    }
    const ob::PathPtr path = pdef->getSolutionPath();
    if (!status || !path)
        return decision;
    const auto &geometric = static_cast<const og::PathGeometric &>(*path);
    const auto *view = geometric.getState(geometric.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
    decision.status = nbv::GoalDecision::Status::Goal;
    decision.goal_m = nbv::Position(view->getX(), view->getY());
    return decision;
}

void OmplGoalPlanner::observe(const nbv::OccupancyMap &map, const nbv::Pose2 &robot)
{
    setUpFor(map);
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
        exploration->update(robot.position());
}

void OmplGoalPlanner::onGoalFailed(const nbv::Position &goal_m)
{
    if (auto *exploration = dynamic_cast<ExplorationPlanner *>(planner_.get()))
        exploration->reportFailedGoal(goal_m);
}

}  // namespace nbv_ompl
