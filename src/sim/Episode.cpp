#include "nbv/sim/Episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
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
    if (!sameResolution(source.resolution(), target.resolution()))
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
    GridGeometry bounds =  // not const: returned by move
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

/// The state of one running episode: its agents on one clock, the map they build, and what it measures.
struct Episode::Loop
{
    const World &world;
    const EpisodeConfig &config;
    OccupancyMap &map;
    std::vector<Agent> agents;
    ObservableArea observable;
    ExploredAreaCounter explored;
    EpisodeResult result;

    double time_s{0.0};
    double next_scan_s{0.0};
    double next_record_s{0.0};
    double wall_time_s{0.0};        // spent in begin() and advance()
    std::optional<EpisodeEnd> end;  // set when an agent's planner or a collision ended the episode
    bool finished{false};           // finish() has filled the result

    Loop(const World &world_in, GoalPlanner &planner, const EpisodeConfig &config_in, OccupancyMap &map_in)
      : world(world_in)
      , config(config_in)
      , map(map_in)
      , observable(world_in, map_in.geometry(), config_in.start.position(), observabilityModelFor(config_in))
      , explored(observable, map_in.geometry())
    {
        agents.emplace_back(config, config.start, planner, map, config.seed);
        result.observable_area_m2 = observable.area();
        const std::vector<Index> known = knownCells(map);
        if (!known.empty())
        {
            for (Agent &agent : agents)
                agent.onMapUpdate(known);
            explored.update(map, known);
        }
        const std::vector<double> areas = config.thresholds.areas(result.observable_area_m2);
        for (std::size_t i = 0; i < areas.size(); ++i)
            result.thresholds.push_back(ThresholdResult{config.thresholds.label(i), areas[i]});
    }

    /// The team's distance driven and planner time so far.
    double pathLength() const
    {
        double sum_m = 0.0;
        for (const Agent &agent : agents)
            sum_m += agent.record().path_length_m;
        return sum_m;
    }
    double computation() const
    {
        double sum_s = 0.0;
        for (const Agent &agent : agents)
            sum_s += agent.record().computation_s;
        return sum_s;
    }

    /// Every agent scans; every navigator hears of every change, since the robots share the map.
    void scanAndIntegrate()
    {
        for (Agent &scanning : agents)
        {
            const LaserScan scan = scanning.scan(world);
            scanning.localize(map, scan);
            const std::vector<Index> &changed = map.insertScan(scanning.pose(), scan);
            for (Agent &agent : agents)
                agent.onMapUpdate(changed);
            explored.update(map, changed);
        }
        result.explored_area_m2 = explored.exploredArea();
        for (ThresholdResult &threshold : result.thresholds)
            if (!threshold.reached && result.explored_area_m2 >= threshold.area_m2)
                threshold =
                    ThresholdResult{threshold.label, threshold.area_m2, true, time_s, pathLength(), computation()};
    }

    CoverageSample sample() const
    {
        return CoverageSample{time_s, result.explored_area_m2, result.explored_area_m2 / result.observable_area_m2,
                              pathLength(), computation()};
    }

    void record(const Episode::ProgressCallback &progress)
    {
        const CoverageSample sample = this->sample();
        result.coverage_log.push_back(sample);
        if (progress)
            progress(sample);
    }

    /// One control period of every agent: the planner's work, a decision where one is due, the drive. Returns the
    /// end of the episode when an agent's planner or a collision ends it.
    std::optional<EpisodeEnd> step()
    {
        for (Agent &agent : agents)
        {
            agent.observe();
            if (agent.wantsDecision(time_s))
                if (std::optional<EpisodeEnd> end = agent.decide(time_s))
                    return end;
            if (std::optional<EpisodeEnd> end = agent.drive(agent.command(time_s), world, time_s))
                return end;
        }
        return std::nullopt;
    }

    /// The map's cells against the ground truth at their centres (MapAccuracy).
    MapAccuracy mapAccuracy() const
    {
        std::size_t occupied = 0, occupied_on_wall = 0, free = 0, free_on_ground = 0;
        std::size_t walls_seen = 0, walls_known = 0, ground_seen = 0, ground_known = 0;
        const GridGeometry &grid = map.geometry();
        for (std::size_t linear = 0; linear < grid.cellCount(); ++linear)
        {
            const Index cell = grid.indexOfLinear(linear);
            const bool wall = world.isWallAt(grid.centerOf(cell));
            const CellState state = map.stateOfLinear(linear);
            occupied += state == CellState::Occupied;
            occupied_on_wall += state == CellState::Occupied && wall;
            free += state == CellState::Free;
            free_on_ground += state == CellState::Free && !wall;
            if (!observable.isObservable(cell))
                continue;
            (wall ? walls_seen : ground_seen) += 1;
            if (wall)
                walls_known += state == CellState::Occupied;
            else
                ground_known += state == CellState::Free;
        }
        const auto share = [](std::size_t part, std::size_t whole)
        { return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole); };
        return MapAccuracy{share(occupied_on_wall, occupied), share(walls_known, walls_seen),
                           share(free_on_ground, free), share(ground_known, ground_seen)};
    }

    /// The team's totals and the robot's record, at the end.
    void finish()
    {
        finished = true;
        result.wall_time_s = wall_time_s;
        if (end)
        {
            result.outcome = end->outcome;
            result.message = end->message;
        }
        result.simulated_time_s = std::min(time_s, config.time_limit_s);
        result.coverage = result.explored_area_m2 / result.observable_area_m2;
        result.path_length_m = pathLength();
        result.computation_s = computation();
        result.map_accuracy = mapAccuracy();
        AgentRecord robot = agents.front().takeRecord();
        if (robot.pose_error_samples > 0)
            result.pose_error = PoseErrorSummary{
                std::sqrt(robot.pose_error_square_sum_m2 / static_cast<double>(robot.pose_error_samples)),
                robot.pose_error_max_m, robot.pose_error_last_m};
        result.decisions = robot.decisions;
        result.failed_goals = robot.failed_goals;
        result.retraces = robot.retraces;
        result.trajectory = std::move(robot.trajectory);
        result.goals = std::move(robot.goals);
    }
};

LaserConfig laserInEffect(const EpisodeConfig &config)
{
    return config.exact ? config.laser.exact() : config.laser;
}

MotionNoise motionNoiseInEffect(const EpisodeConfig &config)
{
    return config.exact ? MotionNoise{} : config.motion_noise;
}

std::vector<std::pair<std::string, double>> sensingSettings(const EpisodeConfig &config)
{
    const LaserConfig laser = laserInEffect(config);
    const MotionNoise motion = motionNoiseInEffect(config);
    const double jitter_m = config.exact ? 0.0 : config.start_jitter_m;
    const double jitter_rad = config.exact ? 0.0 : config.start_jitter_yaw_rad;
    return {{"range_noise_std_m", laser.range_noise_std_m},
            {"range_min_m", laser.range_min_m},
            {"dropout_probability", laser.dropout_probability},
            {"grazing_incidence_rad", laser.grazing_incidence_rad},
            {"grazing_dropout_probability", laser.grazing_dropout_probability},
            {"linear_slip_std", motion.linear_slip_std},
            {"angular_slip_std", motion.angular_slip_std},
            {"start_jitter_m", jitter_m},
            {"start_jitter_yaw_rad", jitter_rad}};
}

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

namespace
{
/// The world at an offset of less than a map cell along each axis, drawn from the seed: the first of 8 draws that
/// leaves the start clear of the walls (none: the world as it is).
std::optional<World> worldUnderTheMap(const World &world, const EpisodeConfig &config)
{
    if (config.exact || !(config.map_resolution_m > 0.0) || !std::isfinite(config.map_resolution_m))
        return std::nullopt;  // a bad cell size is refused with its name by the constructor
    std::mt19937 rng(config.seed * 3266489917u + 668265263u);  // a stream apart from the laser's, slip's and start's
    std::uniform_real_distribution<double> fraction(0.0, 1.0);
    for (int draw = 0; draw < 8; ++draw)
    {
        const double dx = fraction(rng), dy = fraction(rng);
        World moved = world.translated(config.map_resolution_m * Position(dx, dy));
        if (!moved.diskCollides(config.start.position(), config.robot.radius_m))
            return moved;
    }
    return std::nullopt;
}

}  // namespace

Episode::Episode(const World &world, GoalPlanner &planner, const EpisodeConfig &config)
  : translated_world_(worldUnderTheMap(world, config))
  , world_(translated_world_ ? *translated_world_ : world)
  , planner_(planner)
  , config_(config)
{
    if (translated_world_)
        world_offset_m_ = translated_world_->geometry().origin() - world.geometry().origin();
    requirePositive(config.time_limit_s, "time_limit_s");
    requirePositive(config.control_period_s, "control_period_s");
    requirePositive(config.physics_step_s, "physics_step_s");
    requirePositive(config.record_period_s, "record_period_s");
    requirePositive(config.map_resolution_m, "map_resolution_m");
    if (!(config.replan_period_s >= 0.0) || !std::isfinite(config.replan_period_s))
        throw std::invalid_argument(
            "episode setting replan_period_s must be 0 (decisions at the goal) or a positive "
            "number, got " +
            std::to_string(config.replan_period_s));
    if (world_.diskCollides(config.start.position(), config.robot.radius_m))
        throw std::invalid_argument("start pose (" + std::to_string(config.start.x_m) + ", " +
                                    std::to_string(config.start.y_m) + ") puts the robot inside or against a wall");
    map_ = std::make_unique<OccupancyMap>(episodeMapBounds(world_, config.map_resolution_m));
    if (config.initial_map)
        copyKnownCells(*config.initial_map, *map_);
}

Episode::~Episode() = default;

void Episode::begin(const ProgressCallback &progress)
{
    if (loop_)
        return;
    const auto wall_start = Clock::now();
    loop_ = std::make_unique<Loop>(world_, planner_, config_, *map_);
    loop_->scanAndIntegrate();
    loop_->next_scan_s = scanPeriod();
    loop_->record(progress);
    loop_->next_record_s = config_.record_period_s;
    loop_->wall_time_s += secondsSince(wall_start);
}

double Episode::scanPeriod() const
{
    return 1.0 / config_.laser.scan_rate_hz;
}

bool Episode::advance(double until_s, const std::function<bool()> &stop_before_decision,
                      const ProgressCallback &progress)
{
    begin(progress);
    Loop &loop = *loop_;
    const auto wall_start = Clock::now();
    // The clock sums control periods in floating point: a period that would end within a hair of `until_s` ends it.
    while (!ended() && loop.time_s < until_s - 1e-9)
    {
        if (stop_before_decision && loop.agents.front().wantsDecision(loop.time_s) && stop_before_decision())
            break;
        loop.end = loop.step();
        if (loop.end)
            break;
        loop.time_s += config_.control_period_s;
        for (Agent &agent : loop.agents)
            agent.recordPose();
        while (loop.time_s + 1e-9 >= loop.next_scan_s)
        {
            loop.scanAndIntegrate();
            loop.next_scan_s += scanPeriod();
        }
        while (loop.time_s + 1e-9 >= loop.next_record_s)
        {
            loop.record(progress);
            loop.next_record_s += config_.record_period_s;
        }
    }
    loop.wall_time_s += secondsSince(wall_start);
    return !ended();
}

void Episode::dropGoal()
{
    begin();
    loop_->agents.front().dropGoal();
}

bool Episode::ended() const
{
    return loop_ && (loop_->finished || loop_->end || loop_->time_s >= config_.time_limit_s);
}

std::optional<EpisodeEnd> Episode::endedBy() const
{
    return loop_ ? loop_->end : std::nullopt;
}

CoverageSample Episode::current() const
{
    return loop_ ? loop_->sample() : CoverageSample{};
}

double Episode::observableArea() const
{
    return loop_ ? loop_->result.observable_area_m2 : 0.0;
}

Pose2 Episode::robotPose() const
{
    return loop_ ? loop_->agents.front().pose() : config_.start;
}

const AgentRecord &Episode::robotRecord() const
{
    static const AgentRecord nothing_yet;
    return loop_ && !loop_->finished ? loop_->agents.front().record() : nothing_yet;
}

EpisodeResult Episode::finish()
{
    begin();
    if (!loop_->finished)
        loop_->finish();
    return loop_->result;
}

EpisodeResult Episode::run(const ProgressCallback &progress)
{
    advance(std::numeric_limits<double>::infinity(), {}, progress);
    return finish();
}

}  // namespace nbv
