#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nbv/common/Footprint.hpp"
#include "nbv/exploration/GoalPlanner.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv/navigation/Navigator.hpp"
#include "nbv/sim/CoverageThresholds.hpp"
#include "nbv/sim/ExplorationMetrics.hpp"
#include "nbv/sim/LaserScanner.hpp"
#include "nbv/sim/Robot.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// Everything that defines one exploration episode besides the world and the planner.
struct EpisodeConfig
{
    Pose2 start;                 ///< the robot's start pose in the world
    double time_limit_s{900.0};  ///< simulated seconds
    /// Coverage levels whose metrics are recorded; the paper's maze uses 120, 240 and 360 m^2.
    CoverageThresholds thresholds;
    double map_resolution_m{0.05};  ///< cell size of the robot's map (m)
    double control_period_s{0.1};   ///< the navigator computes a command this often (simulated s)
    /// The robot's motion is integrated, and checked against the walls, at this step.
    double physics_step_s{0.05};
    /// Coverage is recorded at this simulated period.
    double record_period_s{1.0};
    /// Off (the default): planning takes no simulated time, so a seed gives the same episode on any machine.
    /// On: the planner's measured wall time passes on the simulated clock, with the robot standing still.
    bool charge_planning_time{false};
    /// After navigation gives up on a goal, or when a goal lies where the robot already stands, the robot turns on
    /// the spot this long, scanning, before it asks again.
    double recovery_turn_s{1.0};
    /// The episode ends as PlannerGaveUp after this many decisions in a row in which the planner gave up (each
    /// followed by a recovery turn, which may show it something new).
    unsigned int max_planner_give_ups{3};
    /// The episode ends as PlannerGaveUp after this many goals in a row that lie where the robot already stands
    /// (each followed by a turn on the spot): a planner that answers so again and again makes no progress.
    unsigned int max_goals_underfoot{10};
    unsigned seed{1};  ///< seeds the laser noise and, through the adapter, the planner
    /// A partial map the robot starts with (for example a `.bt` from an earlier run), or none. Its known cells are
    /// copied into the episode's map, which must have the same resolution, and count as explored from the start.
    std::shared_ptr<const OccupancyMap> initial_map;
    RobotConfig robot;           ///< body and velocity limits
    LaserConfig laser;           ///< the scanner
    NavigatorConfig navigation;  ///< A*, DWA and how they are tied together
};

/// How an episode ended.
enum class EpisodeOutcome
{
    /// The simulated time ran out.
    TimeLimit,
    /// The planner said nothing reachable is left to explore.
    ExplorationComplete,
    /// The robot touched a wall of the world: a bug in navigation, reported loudly.
    Collision,
    /// Frontiers were within reach, but the planner would go to none of them, several decisions in a row (RH-NBV's
    /// cutoff, every frontier blacklisted, no frontier point detected), or its goals kept lying where the robot
    /// stood (no progress), or the robot's map boxed it in (a frontier is within reach of the episode's start but not
    /// of the robot): not complete.
    PlannerGaveUp
};

/// The bounds of the map an episode builds over `world` at `map_resolution_m`. Throws std::invalid_argument when
/// it would exceed the world-cell cap (checkWorldCells): cheap, so callers can check before costlier set-up.
GridGeometry episodeMapBounds(const World &world, double map_resolution_m);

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

/// Everything an episode measured.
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
    std::vector<ThresholdResult> thresholds;   ///< the metrics at each coverage threshold
    std::vector<CoverageSample> coverage_log;  ///< one sample per record period
    std::vector<Pose2> trajectory;             ///< the robot's pose every control period, the start first
    std::vector<Position> goals;               ///< every goal the planner chose, in order
};

/// The footprint of the episode's robot on its map, which gives every clearance: navigation's, the radius with
/// which exploration planners should check their states (Footprint::navigationRadius(), or they choose views A*
/// cannot reach), the start's and the observable area's.
Footprint footprintOf(const EpisodeConfig &config);

/// What the episode counts as observable: the navigation footprint (the robot cannot drive where A* will not) and
/// the laser's range.
ObservabilityModel observabilityModelFor(const EpisodeConfig &config);

/// The closed loop of the paper's system: scan, map, ask the planner for the next view when the last one is done,
/// drive there with A* and DWA, until the time limit or until the planner says nothing is left to explore.
class Episode
{
public:
    /// Called with each recorded sample while the episode runs.
    using ProgressCallback = std::function<void(const CoverageSample &)>;

    /// `world` and `planner` must outlive the episode. Throws std::invalid_argument naming the setting when the
    /// configuration cannot work (a start inside a wall, a non-positive period, ...).
    Episode(const World &world, GoalPlanner &planner, const EpisodeConfig &config);
    ~Episode();

    /// Runs to the end; `progress` (optional) is called at every recorded sample.
    EpisodeResult run(const ProgressCallback &progress = {});
    /// The robot's map, as the episode left it.
    const OccupancyMap &map() const { return *map_; }

private:
    struct Loop;
    const World &world_;
    GoalPlanner &planner_;
    EpisodeConfig config_;
    std::unique_ptr<OccupancyMap> map_;
};

}  // namespace nbv
