#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nbv/common/Footprint.hpp"
#include "nbv/exploration/GoalPlanner.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv/navigation/Navigator.hpp"
#include "nbv/sim/Agent.hpp"
#include "nbv/sim/CoverageThresholds.hpp"
#include "nbv/sim/EpisodeConfig.hpp"
#include "nbv/sim/ExplorationMetrics.hpp"
#include "nbv/sim/LaserScanner.hpp"
#include "nbv/sim/Robot.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The bounds of the map an episode builds over `world` at `map_resolution_m`. Throws std::invalid_argument when
/// it would exceed the world-cell cap (checkWorldCells): cheap, so callers can check before costlier set-up.
GridGeometry episodeMapBounds(const World &world, double map_resolution_m);

/// The seed of robot `robot` of a team whose episode has `seed`: the first robot's is the episode's, so that a team of
/// one is the one-robot episode; its laser, slip, start jitter and planner are seeded with it.
unsigned teamSeed(unsigned seed, std::size_t robot);

/// "time_limit", "exploration_complete", "collision" or "planner_gave_up".
const char *toString(EpisodeOutcome outcome);

/// One row of the coverage log.
struct CoverageSample
{
    double time_s{0.0};         ///< simulated time (s)
    double explored_m2{0.0};    ///< explored area (m^2)
    double coverage{0.0};       ///< explored over observable area
    double path_length_m{0.0};  ///< distance driven so far (m)
    double computation_s{0.0};  ///< planner wall time so far (s)
};

/// How far the believed pose was from the true one over an episode (EpisodeConfig::localization): the absolute
/// trajectory error, every control period, in the map's frame (both start at the start: no alignment).
struct PoseErrorSummary
{
    double rmse_m{0.0};   ///< root mean square of the position error (m)
    double max_m{0.0};    ///< its largest (m)
    double final_m{0.0};  ///< at the end (m)
};

/// What one robot of an episode did.
struct RobotResult
{
    AgentRecord record;           ///< its path, computation, decisions, goals and trajectory
    PoseErrorSummary pose_error;  ///< its believed pose against its true one
    /// The share of the observable area its own laser saw (in a team of one, the team's coverage).
    double coverage{0.0};
    /// The share of the observable area known in its own map (EpisodeConfig::comm_range_m): what it saw and what it
    /// heard from the others. With a shared map, the team's coverage.
    double map_coverage{0.0};
    /// "active", or how it came to rest when the episode ended ("exploration_complete", "planner_gave_up").
    std::string state;
};

/// Everything an episode measured. In a team the totals (path, computation, decisions, failed goals, retraces) are
/// the team's sums; `trajectory` and `goals` are the first robot's, `robots` has each one's.
struct EpisodeResult
{
    EpisodeOutcome outcome{EpisodeOutcome::TimeLimit};  ///< how it ended
    std::string message;                                ///< why, in words (the planner's or the collision's)
    double simulated_time_s{0.0};                       ///< simulated time at the end (s)
    double explored_area_m2{0.0};                       ///< explored area at the end (m^2)
    double observable_area_m2{0.0};                     ///< what could ever be seen from the start (m^2)
    double coverage{0.0};                               ///< explored over observable area
    double path_length_m{0.0};                          ///< distance driven (m)
    /// Wall time spent inside the planner: its decisions and its work between them.
    double computation_s{0.0};
    /// Wall time of the whole episode.
    double wall_time_s{0.0};
    int decisions{0};                          ///< planner queries
    int failed_goals{0};                       ///< goals navigation gave up on
    int retraces{0};                           ///< drives back along the trail (Agent)
    std::vector<ThresholdResult> thresholds;   ///< the metrics at each coverage threshold
    std::vector<CoverageSample> coverage_log;  ///< one sample per record period
    /// The robot's believed pose every control period, the start first (the true one with exact localization).
    std::vector<Pose2> trajectory;
    std::vector<Position> goals;  ///< every goal the planner chose, in order
    /// The believed pose against the true one (all 0 with exact localization); in a team over every robot's
    /// samples, the largest of their final errors.
    PoseErrorSummary pose_error;
    MapAccuracy map_accuracy;         ///< the final map against the ground truth
    std::vector<RobotResult> robots;  ///< each robot, in team order (one for a one-robot episode)
    /// Explore-Bench's overlap rate: the sum of the robots' own coverages less the share any of them saw, counted as
    /// theirs are (every fifth scan), so never below 0 (0 for one robot).
    double overlap_rate{0.0};
    /// The standard deviation of the robots' own coverages (0 for one robot).
    double coverage_spread{0.0};
};

/// The footprint of the episode's robot on its map, which gives every clearance: navigation's, the radius with
/// which exploration planners should check their states (Footprint::navigationRadius(), or they choose views A*
/// cannot reach), the start's and the observable area's.
Footprint footprintOf(const EpisodeConfig &config);

/// What the episode counts as observable: the navigation footprint (the robot cannot drive where A* will not) and
/// the laser's range.
ObservabilityModel observabilityModelFor(const EpisodeConfig &config);

/// The closed loop of the paper's system: scan, map, ask the planner for the next view when the last one is done,
/// drive there with A* and DWA, until the time limit or until the planner says nothing is left to explore. A team
/// runs the loop for each robot on one clock and one shared map; the robots are bodies to each other's lasers and
/// keep out of each other's way (TrafficRules).
class Episode
{
public:
    /// Called with each recorded sample while the episode runs.
    using ProgressCallback = std::function<void(const CoverageSample &)>;

    /// `world` and `planner` must outlive the episode. Throws std::invalid_argument naming the setting when the
    /// configuration cannot work (a start inside a wall, a non-positive period, ...).
    Episode(const World &world, GoalPlanner &planner, const EpisodeConfig &config);
    /// A team: robot k is driven by `team[k]` from config.start (k = 0) or config.teammate_starts[k - 1]; the robots
    /// share one map. Each planner must be its own and outlive the episode. Throws std::invalid_argument as above,
    /// and when the planners do not match the starts, or two starts leave robots touching.
    Episode(const World &world, std::vector<GoalPlanner *> team, const EpisodeConfig &config);
    ~Episode();

    /// Runs to the end; `progress` (optional) is called at every recorded sample.
    EpisodeResult run(const ProgressCallback &progress = {});

    // The same a piece at a time, for hosts that step the episode (the Python environment); run() is
    // advance(infinity) and finish().

    /// Runs control periods until the simulated clock reaches `until_s` or the episode ends, and, when
    /// `stop_before_decision` is given and returns true, before a period in which the robot would ask its planner.
    /// The first call scans from the start and records the first sample. Returns false once the episode has ended.
    bool advance(double until_s, const std::function<bool()> &stop_before_decision = {},
                 const ProgressCallback &progress = {});
    /// The robot stops driving to its goal (or turning) and asks its planner at the next period: for a host that
    /// gives goals of its own at times of its own (an environment's step).
    void dropGoal();
    /// Whether the episode has ended: its time limit reached, or ended by the planner or a collision.
    bool ended() const;
    /// How and why an agent's planner or a collision ended the episode, if one did.
    std::optional<EpisodeEnd> endedBy() const;
    /// The episode's figures now (all zero before the first advance()).
    CoverageSample current() const;
    /// What the episode counts as observable (m^2; 0 before the first advance()).
    double observableArea() const;
    /// The robot's pose now (the start before the first advance()).
    Pose2 robotPose() const;
    /// What the robot did so far (nothing before the first advance() and after finish()).
    const AgentRecord &robotRecord() const;
    /// What the episode measured up to now; the episode is over after it (advance() does nothing more).
    EpisodeResult finish();
    /// The robot's map, as the episode left it; a team's shared map, or with a communication range every robot's
    /// scans pooled (what the team would know if it met).
    const OccupancyMap &map() const { return *map_; }
    /// Where the world lies under the robot's map: (0, 0) when exact, else the offset drawn from the seed (at most
    /// a map cell along each axis); the robot's poses and map are in the map's frame.
    const Position &worldOffset() const { return world_offset_m_; }

private:
    struct Loop;
    void begin(const ProgressCallback &progress = {});
    double scanPeriod() const;
    std::optional<World> translated_world_;  // the world at its offset, unless exact
    const World &world_;
    std::vector<GoalPlanner *> planners_;
    EpisodeConfig config_;
    Position world_offset_m_{0.0, 0.0};
    std::unique_ptr<OccupancyMap> map_;
    std::unique_ptr<Loop> loop_;  // the running episode, from the first advance()
};

}  // namespace nbv
