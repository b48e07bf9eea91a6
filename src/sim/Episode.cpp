#include "nbv/sim/Episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "EpisodeChecks.hpp"
#include "TeamMaps.hpp"
#include "TeamScanRound.hpp"
#include "nbv/exploration/ClusterAssignment.hpp"
#include "nbv/sim/SeenCells.hpp"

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

/// The pose errors of one or more robots, summed (AgentRecord), and their summary.
struct PoseErrorSums
{
    double square_sum_m2{0.0};
    double max_m{0.0};
    double last_m{0.0};
    std::size_t samples{0};

    void add(const AgentRecord &record)
    {
        square_sum_m2 += record.pose_error_square_sum_m2;
        max_m = std::max(max_m, record.pose_error_max_m);
        last_m = std::max(last_m, record.pose_error_last_m);
        samples += record.pose_error_samples;
    }
    PoseErrorSummary summary() const
    {
        if (samples == 0)
            return {};
        return PoseErrorSummary{std::sqrt(square_sum_m2 / static_cast<double>(samples)), max_m, last_m};
    }
};

}  // namespace

unsigned teamSeed(unsigned seed, std::size_t robot)
{
    return seed + static_cast<unsigned>(robot) * 7919u;
}

GridGeometry episodeMapBounds(const World &world, double map_resolution_m)
{
    GridGeometry bounds =  // not const: returned by move
        GridGeometry::covering(world.geometry().minCorner(), world.geometry().maxCorner(), map_resolution_m);
    // The map is laid over the world at its own cell size: a fine one multiplies the world's cells.
    checkWorldCells(bounds.width(), bounds.height(),
                    "the episode's map at map_resolution_m " + std::to_string(map_resolution_m) + " m");
    return bounds;
}

/// The state of one running episode: its agents on one clock, the map they share (or each its own, merged when they
/// meet), and what it measures.
///
/// In a team, an agent whose planner ends its part (exploration complete, or a give-up) rests where it stands, and is
/// woken every kWakePeriod_s to ask again while its map changes (its teammates may have opened new ground); the
/// episode ends when every agent rests at once: complete when every one of them said so, else as the first give-up.
/// A collision, with a wall or a teammate, ends it at once. With one agent the first end is the episode's.
struct Episode::Loop
{
    /// How often a resting agent of a team asks its planner again while the map changes (simulated s).
    static constexpr double kWakePeriod_s = 5.0;
    /// Each robot's own coverage counts every this many scans of it (and the first): it walks every beam again, as
    /// much as the map's update, and a robot moves a few centimetres between scans, under a tenth of its sight.
    static constexpr unsigned kSeenEveryScans = 5;

    const World &world;
    const EpisodeConfig &config;
    OccupancyMap &map;  // the team's pooled map: the one map of all with a shared map, else every robot's scans
    std::unique_ptr<TeamMaps> own_maps;  // with a communication range: each robot's own map
    std::vector<Agent> agents;
    std::vector<std::optional<EpisodeEnd>> resting;  // per agent: why it rests, if it does
    std::vector<std::uint64_t> rested_at_revision;   // per agent: its map's revision when it last came to rest
    std::vector<double> wake_at_s;                   // per agent: when it may be woken
    std::vector<SeenCells> seen;                     // per agent of a team: what its own laser saw
    std::vector<ClusterAssignment> assigners;        // per agent of a team coordinated by assignment, on its map
    ObservableArea observable;
    ExploredAreaCounter explored;
    EpisodeResult result;

    double time_s{0.0};
    double next_scan_s{0.0};
    double next_record_s{0.0};
    double wall_time_s{0.0};        // spent in begin() and advance()
    unsigned scans_integrated{0};   // rounds of scans of every agent so far
    std::optional<EpisodeEnd> end;  // set when the agents' planners or a collision ended the episode
    bool finished{false};           // finish() has filled the result

    Loop(const World &world_in, const std::vector<GoalPlanner *> &planners, const EpisodeConfig &config_in,
         OccupancyMap &map_in)
      : world(world_in)
      , config(config_in)
      , map(map_in)
      , observable(world_in, map_in.geometry(), config_in.start.position(), observabilityModelFor(config_in))
      , explored(observable, map_in.geometry())
    {
        if (planners.size() > 1 && config.comm_range_m > 0.0)
        {
            own_maps = std::make_unique<TeamMaps>(map.geometry(), planners.size(), config.comm_range_m);
            for (std::size_t robot = 0; robot < planners.size(); ++robot)
                copyKnownCells(map, own_maps->of(robot));
        }
        agents.reserve(planners.size());
        for (std::size_t robot = 0; robot < planners.size(); ++robot)
            agents.emplace_back(config, robot == 0 ? config.start : config.teammate_starts[robot - 1], *planners[robot],
                                mapOf(robot), teamSeed(config.seed, robot));
        resting.resize(agents.size());
        rested_at_revision.resize(agents.size(), 0);
        wake_at_s.resize(agents.size(), 0.0);
        if (isTeam())
            for (std::size_t robot = 0; robot < agents.size(); ++robot)
                seen.emplace_back(map.geometry());
        if (isTeam() && config.coordination == TeamCoordination::Assignment)
            assigners.resize(agents.size());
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

    bool isTeam() const { return agents.size() > 1; }

    /// The map agent `robot` builds and plans on.
    OccupancyMap &mapOf(std::size_t robot) { return own_maps ? own_maps->of(robot) : map; }
    const OccupancyMap &mapOf(std::size_t robot) const { return own_maps ? own_maps->of(robot) : map; }

    /// Whether agents `robot` and `other` can tell each other their maps and goals.
    bool talk(std::size_t robot, std::size_t other) const
    {
        return !own_maps || own_maps->talk(agents[robot].truePose().position(), agents[other].truePose().position());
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

    /// The other agents as agent `robot` sees them: at their believed poses (what a team tells each other, for the
    /// traffic rules) or at their true ones (for what its laser and its body meet).
    std::vector<Teammate> teammatesOf(std::size_t robot, bool true_poses) const
    {
        std::vector<Teammate> teammates;
        for (std::size_t other = 0; other < agents.size(); ++other)
            if (other != robot)
            {
                const Agent &agent = agents[other];
                teammates.push_back(Teammate{other, true_poses ? agent.truePose().position() : agent.pose().position(),
                                             true_poses ? std::vector<Position>{} : agent.routeAhead()});
            }
        return teammates;
    }

    /// Where the agents other than `robot` that it talks to are headed.
    std::vector<Position> teammateGoals(std::size_t robot) const
    {
        std::vector<Position> goals;
        for (std::size_t other = 0; other < agents.size(); ++other)
            if (other != robot && talk(robot, other))
                if (const std::optional<Position> goal = agents[other].headedFor())
                    goals.push_back(*goal);
        return goals;
    }

    /// The middles of the frontier clusters that the optimal assignment of agent `robot` and the teammates it talks
    /// to, on its map, gives its teammates. A teammate on its way to a goal counts from there: it will be there when
    /// it next chooses, and what lies around its goal is its part already.
    std::vector<Position> assignedToTeammates(std::size_t robot)
    {
        std::vector<Position> positions = {agents[robot].pose().position()};
        for (std::size_t other = 0; other < agents.size(); ++other)
            if (other != robot && talk(robot, other))
                positions.push_back(agents[other].headedFor().value_or(agents[other].pose().position()));
        const std::vector<std::optional<Position>> targets = assigners[robot].assign(mapOf(robot), positions);
        std::vector<Position> theirs;
        for (std::size_t k = 1; k < targets.size(); ++k)
            if (targets[k])
                theirs.push_back(*targets[k]);
        return theirs;
    }

    double coordinationRadius() const
    {
        return config.coordination_radius_m > 0.0 ? config.coordination_radius_m : config.laser.range_max_m;
    }

    /// Every agent scans. With a shared map every agent hears of every change; with their own maps each hears of its
    /// own, the pooled map takes every scan, and the agents within range exchange their news.
    void scanAndIntegrate()
    {
        if (isTeam())
        {
            std::vector<std::vector<Teammate>> teammates;
            for (std::size_t robot = 0; robot < agents.size(); ++robot)
                teammates.push_back(teammatesOf(robot, true));
            TeamScanRound round(agents, world, teammates);
            for (std::size_t robot = 0; robot < agents.size(); ++robot)
                integrate(robot, round.take(robot));
        }
        else
            integrate(0, agents.front().scan(world));
        if (own_maps)
            exchangeMaps();
        ++scans_integrated;
        result.explored_area_m2 = explored.exploredArea();
        for (ThresholdResult &threshold : result.thresholds)
            if (!threshold.reached && result.explored_area_m2 >= threshold.area_m2)
                threshold =
                    ThresholdResult{threshold.label, threshold.area_m2, true, time_s, pathLength(), computation()};
    }

    /// Agent `robot`'s scan goes into its map (and, with maps of their own, into the pooled one).
    void integrate(std::size_t robot, const LaserScan &scan)
    {
        Agent &scanning = agents[robot];
        OccupancyMap &own = mapOf(robot);
        scanning.localize(scan);
        const std::vector<Index> &changed = own.insertScan(scanning.pose(), scan);
        if (own_maps)
        {
            scanning.onMapUpdate(changed);
            own_maps->noteChanges(robot, changed);
            explored.update(map, map.insertScan(scanning.pose(), scan));
        }
        else
        {
            for (Agent &agent : agents)
                agent.onMapUpdate(changed);
            explored.update(map, changed);
        }
        if (isTeam() && scans_integrated % kSeenEveryScans == 0)
            seen[robot].add(scanning.pose(), scan);
    }

    /// The agents within range of each other merge their maps.
    void exchangeMaps()
    {
        std::vector<Position> positions;
        for (const Agent &agent : agents)
            positions.push_back(agent.truePose().position());
        const std::vector<std::vector<Index>> changed = own_maps->exchange(positions);
        for (std::size_t robot = 0; robot < agents.size(); ++robot)
            if (!changed[robot].empty())
                agents[robot].onMapUpdate(changed[robot]);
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

    /// Agent `robot` comes to rest for `why`; returns the episode's end when every agent now rests.
    std::optional<EpisodeEnd> rest(std::size_t robot, EpisodeEnd why)
    {
        resting[robot] = std::move(why);
        rested_at_revision[robot] = mapOf(robot).revision();
        wake_at_s[robot] = time_s + kWakePeriod_s;
        std::optional<EpisodeEnd> gave_up;
        for (const std::optional<EpisodeEnd> &reason : resting)
        {
            if (!reason)
                return std::nullopt;
            if (reason->outcome != EpisodeOutcome::ExplorationComplete && !gave_up)
                gave_up = reason;
        }
        return gave_up ? gave_up : resting[robot];
    }

    /// Wakes a resting agent of a team when its wait is over and the map changed since it came to rest.
    void wakeIfDue(std::size_t robot)
    {
        if (!resting[robot] || time_s < wake_at_s[robot])
            return;
        if (mapOf(robot).revision() == rested_at_revision[robot])
        {
            wake_at_s[robot] = time_s + kWakePeriod_s;
            return;
        }
        resting[robot].reset();
        agents[robot].dropGoal();
    }

    /// One control period of agent `robot`: the planner's work, a decision where one is due, the drive. Returns the
    /// end of the episode when the agents' planners or a collision end it.
    std::optional<EpisodeEnd> stepAgent(std::size_t robot)
    {
        Agent &agent = agents[robot];
        wakeIfDue(robot);
        if (!resting[robot])
        {
            agent.observe();
            if (agent.wantsDecision(time_s))
            {
                if (isTeam() && config.coordination == TeamCoordination::ReduceUtility)
                    agent.hearTeammateGoals([&] { return teammateGoals(robot); }, coordinationRadius());
                else if (isTeam() && config.coordination == TeamCoordination::Assignment)
                    agent.hearTeammateGoals([&] { return assignedToTeammates(robot); }, coordinationRadius());
                if (std::optional<EpisodeEnd> why = agent.decide(time_s))
                    if (std::optional<EpisodeEnd> end = rest(robot, std::move(*why)))
                        return end;
            }
        }
        Twist twist = resting[robot] && !agent.makingWay() ? Twist{} : agent.command(time_s);
        if (!isTeam())
            return agent.drive(twist, world, time_s);
        twist = agent.giveWay(twist, teammatesOf(robot, false), time_s);
        return agent.drive(twist, world, time_s, teammatesOf(robot, true));
    }

    /// A robot that keeps a teammate with the right of way stopped drives aside, and drives on when it has passed:
    /// the lower index has the right of way, and a resting robot, or one making way, gives way to everyone.
    void makeWay()
    {
        for (Agent &agent : agents)
            if (const std::optional<std::size_t> other = agent.makingWayFor())
                agent.watchTeammate(agents[*other].pose().position(), time_s);
        for (std::size_t robot = 0; robot < agents.size(); ++robot)
        {
            // A robot that only moves to clear the way (resting, or driving aside) asks no one to make way for it:
            // two robots making way for each other would swing back and forth for ever.
            const std::optional<std::size_t> blocker = agents[robot].stoppedBy(time_s);
            if (!blocker || resting[robot] || agents[robot].makingWay())
                continue;
            if (*blocker > robot || resting[*blocker])
            {
                std::vector<Teammate> bystanders = teammatesOf(*blocker, false);
                const auto other = std::find_if(bystanders.begin(), bystanders.end(),
                                                [&](const Teammate &teammate) { return teammate.robot == robot; });
                const Teammate stopped = *other;
                bystanders.erase(other);
                agents[*blocker].makeWayFor(stopped, bystanders, time_s);
            }
        }
    }

    /// One control period of every agent. Returns the end of the episode when the agents' planners or a collision
    /// end it.
    std::optional<EpisodeEnd> step()
    {
        for (std::size_t robot = 0; robot < agents.size(); ++robot)
            if (std::optional<EpisodeEnd> end = stepAgent(robot))
                return end;
        if (isTeam())
            makeWay();
        return std::nullopt;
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
        result.map_accuracy = mapAccuracyOf(map, world, observable);
        PoseErrorSums pooled;
        for (std::size_t robot = 0; robot < agents.size(); ++robot)
            result.robots.push_back(robotResult(robot, pooled));
        result.pose_error = pooled.summary();
        double coverage_sum = 0.0;
        for (const RobotResult &robot : result.robots)
        {
            result.decisions += robot.record.decisions;
            result.failed_goals += robot.record.failed_goals;
            result.retraces += robot.record.retraces;
            coverage_sum += robot.coverage;
        }
        const double mean_coverage = coverage_sum / static_cast<double>(result.robots.size());
        double square_sum = 0.0;
        for (const RobotResult &robot : result.robots)
            square_sum += (robot.coverage - mean_coverage) * (robot.coverage - mean_coverage);
        result.overlap_rate = isTeam() ? coverage_sum - seenByAnyShare() : 0.0;
        result.coverage_spread = std::sqrt(square_sum / static_cast<double>(result.robots.size()));
        result.trajectory = result.robots.front().record.trajectory;
        result.goals = result.robots.front().record.goals;
    }

    /// What agent `robot` did, handed over at the end; its pose errors are added to `pooled`.
    RobotResult robotResult(std::size_t robot, PoseErrorSums &pooled)
    {
        RobotResult out;
        out.record = agents[robot].takeRecord();
        PoseErrorSums own;
        own.add(out.record);
        pooled.add(out.record);
        out.pose_error = own.summary();
        out.coverage = isTeam() ? seenShare(robot) : result.coverage;
        out.map_coverage = own_maps ? knownShare(robot) : result.coverage;
        out.state = resting[robot] ? toString(resting[robot]->outcome) : "active";
        return out;
    }

    /// The share of the observable area agent `robot`'s own laser saw.
    double seenShare(std::size_t robot) const
    {
        return observableShare([&](std::size_t linear) { return seen[robot].seen(linear); });
    }

    /// The share of the observable area some agent's own laser saw: the team's coverage counted as the robots' own
    /// are (every kSeenEveryScans scans), so that the overlap rate never goes below 0.
    double seenByAnyShare() const
    {
        return observableShare(
            [&](std::size_t linear) {
                return std::any_of(seen.begin(), seen.end(),
                                   [linear](const SeenCells &cells) { return cells.seen(linear); });
            });
    }

    /// The share of the observable area known in agent `robot`'s own map.
    double knownShare(std::size_t robot) const
    {
        const OccupancyMap &own = mapOf(robot);
        return observableShare([&](std::size_t linear) { return own.stateOfLinear(linear) != CellState::Unknown; });
    }

    /// The share of the observable cells for which `counts(linear index)` holds.
    template <typename Predicate>
    double observableShare(Predicate &&counts) const
    {
        const GridGeometry &grid = map.geometry();
        std::size_t cells = 0;
        for (std::size_t linear = 0; linear < grid.cellCount(); ++linear)
            cells += counts(linear) && observable.isObservable(grid.indexOfLinear(linear));
        return observable.cellCount() == 0 ? 0.0
                                           : static_cast<double>(cells) / static_cast<double>(observable.cellCount());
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
  : Episode(world, std::vector<GoalPlanner *>{&planner}, config)
{
}

Episode::Episode(const World &world, std::vector<GoalPlanner *> team, const EpisodeConfig &config)
  : translated_world_(worldUnderTheMap(world, config))
  , world_(translated_world_ ? *translated_world_ : world)
  , planners_(std::move(team))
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
    if (!(config.comm_range_m >= 0.0) || !std::isfinite(config.comm_range_m))
        throw std::invalid_argument(
            "episode setting comm_range_m must be 0 (one shared map) or a positive number, got " +
            std::to_string(config.comm_range_m));
    if (!(config.coordination_radius_m >= 0.0) || !std::isfinite(config.coordination_radius_m))
        throw std::invalid_argument(
            "episode setting coordination_radius_m must be 0 (the laser's range) or a positive "
            "number, got " +
            std::to_string(config.coordination_radius_m));
    requireTeam(planners_, config);
    requireStarts(world_, config);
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
    loop_ = std::make_unique<Loop>(world_, planners_, config_, *map_);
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
