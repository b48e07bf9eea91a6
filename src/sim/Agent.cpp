#include "nbv/sim/Agent.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "nbv/common/FloodFill.hpp"
#include "nbv/common/Footprint.hpp"
#include "nbv/exploration/FrontierReachability.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv/sim/TrailBack.hpp"

namespace nbv
{
namespace
{
using Clock = std::chrono::steady_clock;

/// The places on the trail tried as a way back: one every half metre of the trail, none closer than a metre to the
/// robot, at most 80 (and the start): a pocket the map closed is left within 40 m of trail.
constexpr double kTrailSpacing_m = 0.5;
constexpr double kTrailMinDistance_m = 1.0;
constexpr std::size_t kTrailPlacesTried = 80;
/// The way back goes this much further along the trail than the place found, so that navigation, which stops
/// within its goal tolerance, stops past the place rather than short of it, in the gap that closed.
constexpr double kTrailOvershoot_m = 0.5;
/// With decisions on the move, how much shorter than the way left to the current goal the path to a goal found by
/// the period must be to replace it.
constexpr double kSwitchMargin_m = 1.0;

/// The index of `trajectory` at least `distance_m` of path before `index` (or the first).
std::size_t beyond(const std::vector<Pose2> &trajectory, std::size_t index, double distance_m)
{
    double driven_m = 0.0;
    while (index > 0 && driven_m < distance_m)
    {
        driven_m += (trajectory[index].position() - trajectory[index - 1].position()).norm();
        --index;
    }
    return index;
}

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
  , localization_(config.localization, config.odometry_noise, start, seed)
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
    planner_.observe(map_, pose());
    record_.computation_s += secondsSince(start);
}

void Agent::hearTeammateGoals(const std::function<std::vector<Position>()> &teammate_goals, double radius_m)
{
    const auto start = Clock::now();
    planner_.setTeammateGoals(teammate_goals(), radius_m);
    record_.computation_s += secondsSince(start);
}

void Agent::startRecovery(const Position &failed_goal, double time_s)
{
    ++record_.failed_goals;
    planner_.onGoalFailed(failed_goal);
    needs_goal_ = true;
    turnOnTheSpot(time_s);
}

std::optional<std::vector<Position>> Agent::wayBackToAFrontier()
{
    const std::vector<Pose2> &trail = record_.trajectory;
    const GridGeometry &grid = map_.geometry();
    const FootprintChecker footprint(map_, Footprint(config_.robot.radius_m, map_.resolution()).navigationRadius());
    // From a place the map still connects to where the robot stands, or to where its planner gave up since its last
    // goal, the planner reaches what it reached there.
    std::vector<Position> tried = give_up_places_;
    tried.push_back(pose().position());
    const std::vector<std::uint8_t> tried_cells = reachableCells(footprint, tried);
    for (std::size_t index : trailCandidates(trail, kTrailSpacing_m, kTrailMinDistance_m, kTrailPlacesTried))
    {
        const Index cell = grid.indexOf(trail[index].position());
        if (!grid.contains(cell) || tried_cells[grid.linear(cell)] == kReached)
            continue;
        if (planner_.frontierReachableFrom(map_, trail[index].position()))
            return trailBack(trail, beyond(trail, index, kTrailOvershoot_m), grid);
    }
    return std::nullopt;
}

std::optional<EpisodeEnd> Agent::giveUp(const std::string &message, std::optional<std::vector<Position>> way_back,
                                        double time_s)
{
    if (++give_ups_in_a_row_ >= config_.max_planner_give_ups)
        return EpisodeEnd{EpisodeOutcome::PlannerGaveUp, message};
    give_up_places_.push_back(pose().position());
    if (!way_back)
        way_back = wayBackToAFrontier();
    if (way_back && navigator_.retrace(*way_back, pose(), time_s) == NavigationStatus::Driving)
    {
        ++record_.retraces;
        retracing_ = true;
        making_way_ = false;
        waiting_aside_ = false;
        needs_goal_ = false;
        return std::nullopt;
    }
    turnOnTheSpot(time_s);
    return std::nullopt;
}

void Agent::dropGoal()
{
    needs_goal_ = true;
    retracing_ = false;
    making_way_ = false;
    waiting_aside_ = false;
    goal_left_.reset();
    recovery_until_s_ = -1.0;
}

void Agent::recordPose()
{
    record_.trajectory.push_back(pose());
    const double error_m = (pose().position() - truePose().position()).norm();
    record_.pose_error_square_sum_m2 += error_m * error_m;
    record_.pose_error_max_m = std::max(record_.pose_error_max_m, error_m);
    record_.pose_error_last_m = error_m;
    ++record_.pose_error_samples;
}

bool Agent::wantsDecision(double time_s) const
{
    if (time_s < recovery_until_s_)
        return false;
    if (needs_goal_)
        return true;
    return onTheMove() && !record_.goals.empty() &&
           (time_s >= next_decision_s_ || planner_.goalLostItsReason(map_, record_.goals.back()));
}

std::optional<EpisodeEnd> Agent::decide(double &time_s)
{
    const bool driving = !needs_goal_;
    const bool reason_lost =
        driving && !record_.goals.empty() && planner_.goalLostItsReason(map_, record_.goals.back());
    const auto start = Clock::now();
    const GoalDecision decision = planner_.nextGoal(map_, pose());
    const double planning_s = secondsSince(start);
    record_.computation_s += planning_s;
    ++record_.decisions;
    if (config_.charge_planning_time)
        time_s += planning_s;
    next_decision_s_ = time_s + config_.replan_period_s;
    if (decision.status == GoalDecision::Status::ExplorationComplete)
        return checkComplete(decision, time_s);
    if (!driving)
        return actAtRest(decision, time_s);
    actOnTheMove(decision, reason_lost, time_s);
    return std::nullopt;
}

std::optional<EpisodeEnd> Agent::checkComplete(const GoalDecision &decision, double time_s)
{
    if (planner_.frontierReachableFrom(map_, pose().position()))
        return giveUp(
            "the planner says exploration is complete, though its own test finds a frontier within "
            "reach of the robot",
            std::nullopt, time_s);
    std::optional<std::vector<Position>> way_back = wayBackToAFrontier();
    if (!way_back)
        return EpisodeEnd{EpisodeOutcome::ExplorationComplete, decision.message};
    return giveUp(
        "the robot is boxed in by its map: no frontier is within reach of where it stands, nor of "
        "where its trail leads back to",
        std::move(way_back), time_s);
}

std::optional<EpisodeEnd> Agent::actAtRest(const GoalDecision &decision, double time_s)
{
    if (decision.status == GoalDecision::Status::GaveUp)
        return giveUp(decision.message, std::nullopt, time_s);
    give_ups_in_a_row_ = 0;
    give_up_places_.clear();
    if (decision.status == GoalDecision::Status::NoGoal)
    {
        turnOnTheSpot(time_s);
        return std::nullopt;
    }
    record_.goals.push_back(decision.goal_m);
    retracing_ = false;
    making_way_ = false;
    waiting_aside_ = false;
    if ((decision.goal_m - pose().position()).norm() <= config_.navigation.goal_tolerance_m)
    {
        if (++goals_underfoot_in_a_row_ >= config_.max_goals_underfoot)
            return EpisodeEnd{EpisodeOutcome::PlannerGaveUp, "its last " + std::to_string(goals_underfoot_in_a_row_) +
                                                                 " goals lay where the robot stood: no progress"};
        // A goal under the robot's feet: what is left to see there lies behind the laser's blind sector.
        turnOnTheSpot(time_s);
        return std::nullopt;
    }
    goals_underfoot_in_a_row_ = 0;
    if (navigator_.setGoal(decision.goal_m, pose(), time_s) == NavigationStatus::Unreachable)
        startRecovery(decision.goal_m, time_s);
    else
        needs_goal_ = false;
    return std::nullopt;
}

void Agent::actOnTheMove(const GoalDecision &decision, bool reason_lost, double time_s)
{
    // A give-up or no answer while a goal is being driven to leaves that goal: it still had a reason when chosen.
    if (decision.status != GoalDecision::Status::Goal || record_.goals.empty())
        return;
    give_ups_in_a_row_ = 0;
    give_up_places_.clear();
    const Position current = record_.goals.back();
    const double tolerance_m = config_.navigation.goal_tolerance_m;
    if ((decision.goal_m - current).norm() <= tolerance_m ||
        (decision.goal_m - pose().position()).norm() <= tolerance_m)
        return;  // the same goal, or one the robot stands at: driving on loses nothing
    // Asked by the period only, the planner's new goal must be clearly nearer, by A*'s path, than the one the robot
    // drives to: otherwise a planner whose best goal changes as the robot moves (a revenue that falls with
    // distance, a new random tree) swings it between two goals and it reaches neither.
    const Position robot = pose().position();
    if (!reason_lost)
    {
        const std::optional<double> new_path_m = navigator_.pathLengthTo(decision.goal_m, robot);
        if (!new_path_m || *new_path_m + kSwitchMargin_m > navigator_.pathLengthLeft(robot))
            return;
    }
    if (navigator_.setGoal(decision.goal_m, pose(), time_s) == NavigationStatus::Driving)
    {
        record_.goals.push_back(decision.goal_m);
        return;
    }
    ++record_.failed_goals;
    planner_.onGoalFailed(decision.goal_m);
    if (navigator_.setGoal(current, pose(), time_s) == NavigationStatus::Unreachable)
        startRecovery(current, time_s);
}

Twist Agent::command(double time_s)
{
    if (time_s < recovery_until_s_)
        return {0.0, config_.robot.max_angular_speed_radps};
    if (needs_goal_ || waiting_aside_)
        return {};
    const Twist twist = navigator_.computeCommand(pose(), robot_.twist(), time_s, config_.control_period_s);
    const NavigationStatus status = navigator_.status();
    if (status == NavigationStatus::Reached && making_way_)
    {
        making_way_ = false;  // aside: the robot waits there for its teammate to pass (watchTeammate)
        waiting_aside_ = true;
        waiting_since_s_ = time_s;
    }
    else if (status == NavigationStatus::Reached)
        needs_goal_ = true;
    else if ((status == NavigationStatus::Unreachable || status == NavigationStatus::Stalled) &&
             (retracing_ || making_way_))
    {
        // The way back or aside is no goal of the planner's: nothing to report to it.
        if (making_way_)
            driveOn(time_s);
        else
        {
            needs_goal_ = true;
            turnOnTheSpot(time_s);
        }
    }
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

LaserScan Agent::scan(const World &world, const std::vector<Teammate> &teammates)
{
    LaserScan scan = laser_.scan(world, robot_.pose());
    hideTeammates(scan, robot_.pose(), teammates, config_.robot.radius_m);
    return scan;
}

Twist Agent::giveWay(const Twist &command, const std::vector<Teammate> &teammates, double time_s)
{
    const std::optional<std::size_t> in_the_way = teammateInTheWay(pose(), command, robot_.twist().linear_mps,
                                                                   teammates, config_.robot.radius_m, config_.traffic);
    if (in_the_way != stopped_by_)
        stopped_since_s_ = time_s;
    stopped_by_ = in_the_way;
    return in_the_way ? Twist{0.0, command.angular_radps} : command;
}

std::optional<std::size_t> Agent::stoppedBy(double time_s) const
{
    if (stopped_by_ && time_s - stopped_since_s_ >= config_.traffic.patience_s)
        return stopped_by_;
    return std::nullopt;
}

void Agent::makeWayFor(const Teammate &other, const std::vector<Teammate> &bystanders, double time_s)
{
    // The search for a place aside walks many cells: once a patience, not every period a teammate stays stopped.
    if (making_way_ || time_s < next_way_search_s_)
        return;
    next_way_search_s_ = time_s + config_.traffic.patience_s;
    const FootprintChecker footprint(map_, Footprint(config_.robot.radius_m, map_.resolution()).navigationRadius());
    // Navigation stops within its goal tolerance of the place aside: the place is that much further aside.
    TrafficRules rules = config_.traffic;
    rules.aside_margin_m += config_.navigation.goal_tolerance_m;
    const std::optional<std::vector<Position>> way =
        wayAside(footprint, pose().position(), other, bystanders, config_.robot.radius_m, rules);
    const bool driving_to_a_goal = !needs_goal_ && !retracing_ && !waiting_aside_ && !record_.goals.empty();
    if (!way || navigator_.retrace(*way, pose(), time_s) != NavigationStatus::Driving)
        return;
    ++record_.yields;
    if (!waiting_aside_)  // else a place further aside: the goal left is the one left the first time
        goal_left_ = driving_to_a_goal ? std::optional<Position>(record_.goals.back()) : std::nullopt;
    waiting_aside_ = false;
    making_way_for_ = other.robot;
    teammate_distance_m_ = (other.position_m - pose().position()).norm();
    teammate_seen_m_ = other.position_m;
    teammate_moved_s_ = time_s;
    making_way_ = true;
    retracing_ = false;
    needs_goal_ = false;
    recovery_until_s_ = -1.0;
}

void Agent::watchTeammate(const Position &teammate_m, double time_s)
{
    const double distance_m = (teammate_m - pose().position()).norm();
    const bool drew_away = distance_m > teammate_distance_m_ &&
                           distance_m >= 2.0 * config_.robot.radius_m + config_.traffic.aside_margin_m;
    teammate_distance_m_ = distance_m;
    if ((teammate_m - teammate_seen_m_).norm() > 0.01)
    {
        teammate_seen_m_ = teammate_m;
        teammate_moved_s_ = time_s;
    }
    const bool still = time_s - std::max(teammate_moved_s_, waiting_since_s_) >= config_.traffic.still_s;
    if (waiting_aside_ && (drew_away || still || time_s - waiting_since_s_ >= config_.traffic.max_wait_s))
        driveOn(time_s);
}

void Agent::driveOn(double time_s)
{
    waiting_aside_ = false;
    making_way_ = false;
    needs_goal_ = true;
    if (goal_left_ && navigator_.setGoal(*goal_left_, pose(), time_s) == NavigationStatus::Driving)
        needs_goal_ = false;
    goal_left_.reset();
}

std::optional<Position> Agent::headedFor() const
{
    if (makingWay())
        return goal_left_;
    if (needs_goal_ || retracing_ || record_.goals.empty())
        return std::nullopt;
    return record_.goals.back();
}

std::vector<Position> Agent::routeAhead() const
{
    if (needs_goal_)
        return {};
    const std::vector<Position> &path = navigator_.path();
    const Position robot = pose().position();
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < path.size(); ++i)
        if ((path[i] - robot).squaredNorm() < (path[nearest] - robot).squaredNorm())
            nearest = i;
    return {path.begin() + static_cast<std::ptrdiff_t>(std::min(nearest, path.size())), path.end()};
}

std::optional<EpisodeEnd> Agent::drive(const Twist &twist, const World &world, double time_s,
                                       const std::vector<Teammate> &teammates)
{
    const int substeps = std::max(1, static_cast<int>(std::lround(config_.control_period_s / config_.physics_step_s)));
    const double dt = config_.control_period_s / substeps;
    const Slip slip = drawSlip();
    for (int i = 0; i < substeps; ++i)
    {
        const Pose2 before = robot_.pose();
        record_.path_length_m += robot_.step(twist, dt, slip);
        localization_.onMotion(before, robot_.pose());
        if (world.diskCollides(robot_.pose().position(), config_.robot.radius_m))
        {
            std::ostringstream message;
            message << "robot collided with a wall at (" << robot_.pose().x_m << ", " << robot_.pose().y_m
                    << ") at t = " << time_s << " s";
            return EpisodeEnd{EpisodeOutcome::Collision, message.str()};
        }
        if (const std::optional<std::size_t> touched =
                touchedTeammate(robot_.pose().position(), teammates, config_.robot.radius_m))
        {
            std::ostringstream message;
            message << "robot collided with robot " << *touched << " at (" << robot_.pose().x_m << ", "
                    << robot_.pose().y_m << ") at t = " << time_s << " s";
            return EpisodeEnd{EpisodeOutcome::Collision, message.str()};
        }
    }
    return std::nullopt;
}

}  // namespace nbv
