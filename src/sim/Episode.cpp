#include "nbv/sim/Episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nbv
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void requirePositive(double value, const char *name)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string("episode setting ") + name + " must be a positive number, got " +
                                    std::to_string(value));
}

std::vector<Index> knownCells(const OccupancyMap &map)
{
    std::vector<Index> cells;
    for (std::size_t cell = 0; cell < map.geometry().cellCount(); ++cell)
        if (map.stateOfLinear(cell) != CellState::Unknown)
            cells.push_back(map.geometry().indexOfLinear(cell));
    return cells;
}

/// Copies the known cells of `source` that lie inside `target`; the grids must share their cell size.
void copyKnownCells(const OccupancyMap &source, OccupancyMap &target)
{
    if (std::abs(source.resolution() - target.resolution()) > 1e-9)
        throw std::invalid_argument("initial_map has cells of " + std::to_string(source.resolution()) +
                                    " m, the episode's map " + std::to_string(target.resolution()) + " m");
    for (const Index &cell : knownCells(source))
    {
        const Index into = target.geometry().indexOf(source.geometry().centerOf(cell));
        if (target.geometry().contains(into))
            target.setCellState(into, source.state(cell));
    }
}

}  // namespace

GridGeometry episodeMapBounds(const World &world, double map_resolution_m)
{
    const GridGeometry bounds =
        GridGeometry::covering(world.geometry().minCorner(), world.geometry().maxCorner(), map_resolution_m);
    // The map is laid over the world at its own cell size: a fine one multiplies the world's cells.
    checkWorldCells(bounds.width(), bounds.height(),
                    "the episode's map at map_resolution_m " + std::to_string(map_resolution_m) + " m");
    return bounds;
}

const char *toString(EpisodeOutcome outcome)
{
    switch (outcome)
    {
        case EpisodeOutcome::TimeLimit:
            return "time_limit";
        case EpisodeOutcome::ExplorationComplete:
            return "exploration_complete";
        case EpisodeOutcome::Collision:
            return "collision";
        case EpisodeOutcome::PlannerGaveUp:
            return "planner_gave_up";
    }
    return "unknown";
}

/// The state of one running episode.
struct Episode::Loop
{
    const World &world;
    GoalPlanner &planner;
    const EpisodeConfig &config;
    OccupancyMap &map;
    LaserScanner laser;
    DiffDriveRobot robot;
    Navigator navigator;
    ObservableArea observable;
    ExploredAreaCounter explored;
    EpisodeResult result;

    double time_s{0.0};
    double next_scan_s{0.0};
    double next_record_s{0.0};
    bool needs_goal{true};
    unsigned int give_ups_in_a_row{0};
    unsigned int goals_underfoot_in_a_row{0};
    double recovery_until_s{-1.0};

    Loop(const World &world_in, GoalPlanner &planner_in, const EpisodeConfig &config_in, OccupancyMap &map_in)
      : world(world_in)
      , planner(planner_in)
      , config(config_in)
      , map(map_in)
      , laser(config_in.laser, config_in.seed)
      , robot(config_in.robot, config_in.start)
      , navigator(map_in, config_in.robot, config_in.navigation)
      , observable(world_in, map_in.geometry(), config_in.start.position(), observabilityModelFor(config_in))
      , explored(observable, map_in.geometry())
    {
        result.observable_area_m2 = observable.area();
        const std::vector<Index> known = knownCells(map);
        if (!known.empty())
        {
            navigator.onMapUpdate(known, robot.pose());
            explored.update(map, known);
        }
        const std::vector<double> areas = config.thresholds.areas(result.observable_area_m2);
        for (std::size_t i = 0; i < areas.size(); ++i)
            result.thresholds.push_back(ThresholdResult{config.thresholds.label(i), areas[i]});
    }

    void scanAndIntegrate()
    {
        const std::vector<Index> &changed = map.insertScan(robot.pose(), laser.scan(world, robot.pose()));
        navigator.onMapUpdate(changed, robot.pose());
        explored.update(map, changed);
        result.explored_area_m2 = explored.exploredArea();
        for (ThresholdResult &threshold : result.thresholds)
            if (!threshold.reached && result.explored_area_m2 >= threshold.area_m2)
                threshold = ThresholdResult{threshold.label, threshold.area_m2,    true,
                                            time_s,          result.path_length_m, result.computation_s};
    }

    void record(const Episode::ProgressCallback &progress)
    {
        const CoverageSample sample{time_s, result.explored_area_m2,
                                    result.explored_area_m2 / result.observable_area_m2, result.path_length_m,
                                    result.computation_s};
        result.coverage_log.push_back(sample);
        if (progress)
            progress(sample);
    }

    /// The robot turns on the spot for a while, scanning, before the next decision.
    void turnOnTheSpot() { recovery_until_s = time_s + config.recovery_turn_s; }

    void startRecovery(const Position &failed_goal)
    {
        ++result.failed_goals;
        planner.onGoalFailed(failed_goal);
        needs_goal = true;
        turnOnTheSpot();
    }

    /// Lets the planner work while the robot moves. Its wall time counts as computation; it never passes on the
    /// simulated clock, since on a robot it runs beside the controller.
    void observe()
    {
        const auto start = Clock::now();
        planner.observe(map, robot.pose());
        result.computation_s += secondsSince(start);
    }

    /// Asks the planner for the next goal; returns false when the episode is over.
    bool decide()
    {
        const auto start = Clock::now();
        const GoalDecision decision = planner.nextGoal(map, robot.pose());
        const double planning_s = secondsSince(start);
        result.computation_s += planning_s;
        ++result.decisions;
        if (config.charge_planning_time)
            time_s += planning_s;
        if (decision.status == GoalDecision::Status::ExplorationComplete)
        {
            result.outcome = EpisodeOutcome::ExplorationComplete;
            result.message = decision.message;
            return false;
        }
        give_ups_in_a_row = decision.status == GoalDecision::Status::GaveUp ? give_ups_in_a_row + 1 : 0;
        if (give_ups_in_a_row >= config.max_planner_give_ups)
        {
            result.outcome = EpisodeOutcome::PlannerGaveUp;
            result.message = decision.message;
            return false;
        }
        if (decision.status == GoalDecision::Status::NoGoal || decision.status == GoalDecision::Status::GaveUp)
        {
            turnOnTheSpot();
            return true;
        }
        result.goals.push_back(decision.goal_m);
        if ((decision.goal_m - robot.pose().position()).norm() <= config.navigation.goal_tolerance_m)
        {
            if (++goals_underfoot_in_a_row >= config.max_goals_underfoot)
            {
                result.outcome = EpisodeOutcome::PlannerGaveUp;
                result.message = "its last " + std::to_string(goals_underfoot_in_a_row) +
                                 " goals lay where the robot stood: no progress";
                return false;
            }
            // A goal under the robot's feet: what is left to see there lies behind the laser's blind sector.
            turnOnTheSpot();
            return true;
        }
        goals_underfoot_in_a_row = 0;
        if (navigator.setGoal(decision.goal_m, robot.pose(), time_s) == NavigationStatus::Unreachable)
            startRecovery(decision.goal_m);
        else
            needs_goal = false;
        return true;
    }

    Twist command()
    {
        if (time_s < recovery_until_s)
            return {0.0, config.robot.max_angular_speed_radps};
        if (needs_goal)
            return {};
        const Twist twist = navigator.computeCommand(robot.pose(), robot.twist(), time_s, config.control_period_s);
        const NavigationStatus status = navigator.status();
        if (status == NavigationStatus::Reached)
            needs_goal = true;
        else if (status == NavigationStatus::Unreachable || status == NavigationStatus::Stalled)
            startRecovery(result.goals.back());
        return twist;
    }

    /// Moves the robot for one control period; returns false on a collision with the world.
    bool drive(const Twist &twist)
    {
        const int substeps =
            std::max(1, static_cast<int>(std::lround(config.control_period_s / config.physics_step_s)));
        const double dt = config.control_period_s / substeps;
        for (int i = 0; i < substeps; ++i)
        {
            result.path_length_m += robot.step(twist, dt);
            if (world.diskCollides(robot.pose().position(), config.robot.radius_m))
            {
                std::ostringstream message;
                message << "robot collided with a wall at (" << robot.pose().x_m << ", " << robot.pose().y_m
                        << ") at t = " << time_s << " s";
                result.outcome = EpisodeOutcome::Collision;
                result.message = message.str();
                return false;
            }
        }
        return true;
    }
};

Footprint footprintOf(const EpisodeConfig &config)
{
    return Footprint(config.robot.radius_m, config.map_resolution_m);
}

ObservabilityModel observabilityModelFor(const EpisodeConfig &config)
{
    ObservabilityModel model;
    model.robot_radius_m = footprintOf(config).navigationRadius();
    model.sensor_range_m = config.laser.range_max_m;
    return model;
}

Episode::Episode(const World &world, GoalPlanner &planner, const EpisodeConfig &config)
  : world_(world), planner_(planner), config_(config)
{
    requirePositive(config.time_limit_s, "time_limit_s");
    requirePositive(config.control_period_s, "control_period_s");
    requirePositive(config.physics_step_s, "physics_step_s");
    requirePositive(config.record_period_s, "record_period_s");
    requirePositive(config.map_resolution_m, "map_resolution_m");
    if (world.diskCollides(config.start.position(), config.robot.radius_m))
        throw std::invalid_argument("start pose (" + std::to_string(config.start.x_m) + ", " +
                                    std::to_string(config.start.y_m) + ") puts the robot inside or against a wall");
    map_ = std::make_unique<OccupancyMap>(episodeMapBounds(world, config.map_resolution_m));
    if (config.initial_map)
        copyKnownCells(*config.initial_map, *map_);
}

Episode::~Episode() = default;

EpisodeResult Episode::run(const ProgressCallback &progress)
{
    const auto wall_start = Clock::now();
    Loop loop(world_, planner_, config_, *map_);
    const double scan_period_s = 1.0 / config_.laser.scan_rate_hz;
    loop.result.trajectory.push_back(loop.robot.pose());
    loop.scanAndIntegrate();
    loop.next_scan_s = scan_period_s;
    loop.record(progress);
    loop.next_record_s = config_.record_period_s;

    while (loop.time_s < config_.time_limit_s)
    {
        loop.observe();
        if (loop.needs_goal && loop.time_s >= loop.recovery_until_s && !loop.decide())
            break;
        if (!loop.drive(loop.command()))
            break;
        loop.time_s += config_.control_period_s;
        loop.result.trajectory.push_back(loop.robot.pose());
        while (loop.time_s + 1e-9 >= loop.next_scan_s)
        {
            loop.scanAndIntegrate();
            loop.next_scan_s += scan_period_s;
        }
        while (loop.time_s + 1e-9 >= loop.next_record_s)
        {
            loop.record(progress);
            loop.next_record_s += config_.record_period_s;
        }
    }
    loop.result.simulated_time_s = std::min(loop.time_s, config_.time_limit_s);
    loop.result.coverage = loop.result.explored_area_m2 / loop.result.observable_area_m2;
    loop.result.wall_time_s = secondsSince(wall_start);
    return loop.result;
}

}  // namespace nbv
