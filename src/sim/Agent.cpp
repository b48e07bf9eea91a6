#include "nbv/sim/Agent.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace nbv
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

Agent::Agent(const EpisodeConfig &config, const Pose2 &start, GoalPlanner &planner, const OccupancyMap &map,
             unsigned seed)
  : config_(config)
  , planner_(planner)
  , map_(map)
  , laser_(laserInEffect(config), seed)
  , robot_(config.robot, start)
  , motion_noise_(motionNoiseInEffect(config))
  , slip_rng_(seed * 2654435761u + 40503u)  // a stream apart from the laser's
  , navigator_(map, config.robot, config.navigation)
{
    record_.trajectory.push_back(start);
}

void Agent::observe()
{
    // Its wall time never passes on the simulated clock: on a robot it runs beside the controller.
    const auto start = Clock::now();
    planner_.observe(map_, robot_.pose());
    record_.computation_s += secondsSince(start);
}

void Agent::startRecovery(const Position &failed_goal, double time_s)
{
    ++record_.failed_goals;
    planner_.onGoalFailed(failed_goal);
    needs_goal_ = true;
    turnOnTheSpot(time_s);
}

GoalDecision Agent::askPlanner()
{
    if (!first_decision_m_)
        first_decision_m_ = robot_.pose().position();
    GoalDecision decision = planner_.nextGoal(map_, robot_.pose());
    if (decision.status == GoalDecision::Status::ExplorationComplete &&
        planner_.frontierReachableFrom(map_, *first_decision_m_))
    {
        decision.status = GoalDecision::Status::GaveUp;
        decision.message =
            "the robot is boxed in by its map: no frontier is within reach of where it stands, though "
            "one is within reach of where it started";
    }
    return decision;
}

std::optional<EpisodeEnd> Agent::decide(double &time_s)
{
    const auto start = Clock::now();
    const GoalDecision decision = askPlanner();
    const double planning_s = secondsSince(start);
    record_.computation_s += planning_s;
    ++record_.decisions;
    if (config_.charge_planning_time)
        time_s += planning_s;
    if (decision.status == GoalDecision::Status::ExplorationComplete)
        return EpisodeEnd{EpisodeOutcome::ExplorationComplete, decision.message};
    give_ups_in_a_row_ = decision.status == GoalDecision::Status::GaveUp ? give_ups_in_a_row_ + 1 : 0;
    if (give_ups_in_a_row_ >= config_.max_planner_give_ups)
        return EpisodeEnd{EpisodeOutcome::PlannerGaveUp, decision.message};
    if (decision.status == GoalDecision::Status::NoGoal || decision.status == GoalDecision::Status::GaveUp)
    {
        turnOnTheSpot(time_s);
        return std::nullopt;
    }
    record_.goals.push_back(decision.goal_m);
    if ((decision.goal_m - robot_.pose().position()).norm() <= config_.navigation.goal_tolerance_m)
    {
        if (++goals_underfoot_in_a_row_ >= config_.max_goals_underfoot)
            return EpisodeEnd{EpisodeOutcome::PlannerGaveUp, "its last " + std::to_string(goals_underfoot_in_a_row_) +
                                                                 " goals lay where the robot stood: no progress"};
        // A goal under the robot's feet: what is left to see there lies behind the laser's blind sector.
        turnOnTheSpot(time_s);
        return std::nullopt;
    }
    goals_underfoot_in_a_row_ = 0;
    if (navigator_.setGoal(decision.goal_m, robot_.pose(), time_s) == NavigationStatus::Unreachable)
        startRecovery(decision.goal_m, time_s);
    else
        needs_goal_ = false;
    return std::nullopt;
}

Twist Agent::command(double time_s)
{
    if (time_s < recovery_until_s_)
        return {0.0, config_.robot.max_angular_speed_radps};
    if (needs_goal_)
        return {};
    const Twist twist = navigator_.computeCommand(robot_.pose(), robot_.twist(), time_s, config_.control_period_s);
    const NavigationStatus status = navigator_.status();
    if (status == NavigationStatus::Reached)
        needs_goal_ = true;
    else if (status == NavigationStatus::Unreachable || status == NavigationStatus::Stalled)
        startRecovery(record_.goals.back(), time_s);
    return twist;
}

Slip Agent::drawSlip()
{
    if (motion_noise_.isExact())
        return {};
    const auto draw = [&](double std)
    { return std > 0.0 ? 1.0 + std::normal_distribution<double>(0.0, std)(slip_rng_) : 1.0; };
    const double linear = draw(motion_noise_.linear_slip_std);
    return Slip{linear, draw(motion_noise_.angular_slip_std)};
}

std::optional<EpisodeEnd> Agent::drive(const Twist &twist, const World &world, double time_s)
{
    const int substeps = std::max(1, static_cast<int>(std::lround(config_.control_period_s / config_.physics_step_s)));
    const double dt = config_.control_period_s / substeps;
    const Slip slip = drawSlip();
    for (int i = 0; i < substeps; ++i)
    {
        record_.path_length_m += robot_.step(twist, dt, slip);
        if (world.diskCollides(robot_.pose().position(), config_.robot.radius_m))
        {
            std::ostringstream message;
            message << "robot collided with a wall at (" << robot_.pose().x_m << ", " << robot_.pose().y_m
                    << ") at t = " << time_s << " s";
            return EpisodeEnd{EpisodeOutcome::Collision, message.str()};
        }
    }
    return std::nullopt;
}

}  // namespace nbv
