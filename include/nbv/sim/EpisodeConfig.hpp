#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv/navigation/Navigator.hpp"
#include "nbv/sim/CoverageThresholds.hpp"
#include "nbv/sim/LaserScanner.hpp"
#include "nbv/sim/Localization.hpp"
#include "nbv/sim/Robot.hpp"
#include "nbv/sim/TeamTraffic.hpp"

namespace nbv
{
/// How the robots of a team share the work.
enum class TeamCoordination
{
    /// Each robot's planner chooses alone, on the shared map: explore_lite's multi-robot use, the baseline.
    None,
    /// Each robot's planner is told where its teammates are headed, and values views near their goals less
    /// (GoalPlanner::setTeammateGoals: the utility reduction of Burgard et al., T-RO 2005).
    ReduceUtility,
    /// Before each decision the robot and the teammates it talks to are assigned to the frontier clusters of its map,
    /// each to its own, with the least sum of path lengths through known free cells (nbv::ClusterAssignment, the
    /// Hungarian method); its planner values views near the clusters given to its teammates less, as with
    /// ReduceUtility.
    Assignment
};

/// "none", "reduce_utility" or "assignment".
const char *toString(TeamCoordination coordination);
/// The coordination called `name` ("none", "reduce_utility", "assignment"); throws std::invalid_argument listing the
/// names.
TeamCoordination teamCoordinationNamed(const std::string &name);

/// The most robots an episode takes: each has its laser, navigation, planner and, with a communication range, map,
/// and the traffic rules and the assignment compare every pair.
constexpr std::size_t kMaxTeamSize = 64;

/// Everything that defines one exploration episode besides the world and the planner.
struct EpisodeConfig
{
    Pose2 start;  ///< the robot's start pose in the world (the first robot's, in a team)
    /// The start poses of the other robots of a team, which has 1 + teammate_starts.size() robots; empty (the
    /// default): one robot. Each start must leave its robot clear of the walls and of the others.
    std::vector<Pose2> teammate_starts;
    /// How the robots of a team keep out of each other's way.
    TrafficRules traffic;
    /// How the robots of a team share the work.
    TeamCoordination coordination{TeamCoordination::ReduceUtility};
    /// With TeamCoordination::ReduceUtility (or Assignment), the distance from a teammate's goal (or cluster) at which
    /// a view loses nothing
    /// (GoalPlanner::setTeammateGoals); 0: the laser's range, as Burgard et al. take it.
    double coordination_radius_m{0.0};
    /// How far the robots of a team talk (m). 0 (the default): they share one map, as if they talked without limit.
    /// A positive range: each robot builds its own map from its own scans and plans on it; two robots within this
    /// distance of each other (through walls: a radio's range, not a line of sight) merge what they know, news
    /// passing on from meeting to meeting, and hear each other's goals (coordination). Where the others are, for the
    /// traffic rules, every robot always knows.
    double comm_range_m{0.0};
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
    /// Decisions on the move. 0 (the default): the planner is asked only when the robot has reached its goal or
    /// navigation gave up on it, the paper's go-to-goal loop (Table II). A positive period (simulated s): while the
    /// robot drives to a goal the planner is asked again at this period, and at once when the goal has lost its
    /// reason (GoalPlanner::goalLostItsReason: its frontier seen). A new goal replaces the old without a stop: always
    /// when the old one lost its reason, else only when its path is at least 1 m shorter than the way left to the old
    /// one (so that a planner whose best goal
    /// changes as the robot moves does not swing it between two goals).
    double replan_period_s{0.0};
    /// After navigation gives up on a goal, or when a goal lies where the robot already stands, the robot turns on
    /// the spot this long, scanning, before it asks again.
    double recovery_turn_s{1.0};
    /// The episode ends as PlannerGaveUp after this many decisions in a row in which the planner gave up (each
    /// followed by a recovery turn, which may show it something new).
    unsigned int max_planner_give_ups{3};
    /// The episode ends as PlannerGaveUp after this many goals in a row that lie where the robot already stands
    /// (each followed by a turn on the spot): a planner that answers so again and again makes no progress.
    unsigned int max_goals_underfoot{10};
    /// Seeds the laser's errors, the wheel slip, the start's jitter (nbv::episodeConfigFor) and, through the adapter,
    /// the planner.
    unsigned seed{1};
    /// A partial map the robot starts with (for example a `.bt` from an earlier run), or none. Its known cells are
    /// copied into the episode's map, which must have the same resolution, and count as explored from the start.
    std::shared_ptr<const OccupancyMap> initial_map;
    RobotConfig robot;  ///< body and velocity limits
    /// The scanner: the paper's Hokuyo with its range noise and dropouts unless `exact`.
    LaserConfig laser{LaserConfig::hokuyoUst05lx()};
    /// Wheel slip, unless `exact`.
    MotionNoise motion_noise{MotionNoise::wheelSlip()};
    /// Off (the default): the laser's errors and wheel slip act, seeded; a start given by the map or the caller is
    /// moved by up to a few centimetres and degrees per seed (start_jitter_m, start_jitter_yaw_rad); and the world
    /// lies under the robot's map at an offset of a fraction of a map cell drawn from the seed, as a building's walls
    /// never line up with a map's cells (a wall on a cell boundary would be seen a cell thicker from wherever the
    /// robot looks at it, since half of its noisy returns fall in front of it). So trials with different seeds are
    /// different samples. On: exact sensing and motion from the exact start on the world as it is, as every episode
    /// ran before version 0.3.
    bool exact{false};
    /// Standard deviation of the start's offset from a given start, per axis (m).
    double start_jitter_m{0.05};
    /// Standard deviation of the start heading's offset from a given one (rad; 0.05 is about 3 degrees).
    double start_jitter_yaw_rad{0.05};
    NavigatorConfig navigation;  ///< A*, DWA and how they are tied together
    /// Where the robot believes it is, and so where its map is built and from where it plans and navigates: the true
    /// pose (the default), its wheel odometry, or the odometry corrected by scan matching. The world checks
    /// collisions at the true pose; EpisodeResult::pose_error and map_accuracy say what the belief cost.
    LocalizationMode localization{LocalizationMode::Exact};
    /// The odometry's errors, for LocalizationMode::Odometry and ScanMatching.
    OdometryNoise odometry_noise;
};

/// The least distance between the centres of two robots' starts: their radii and the traffic rules' stop margin.
double startSpacing(const EpisodeConfig &config);

/// The laser an episode with `config` simulates: config.laser, without its errors when config.exact.
LaserConfig laserInEffect(const EpisodeConfig &config);
/// The wheel slip an episode with `config` simulates: none when config.exact.
MotionNoise motionNoiseInEffect(const EpisodeConfig &config);

/// The settings that make an episode's sensing and motion realistic, by name with their unit (as summary.json and
/// the benchmark logs record them): the laser's errors, the wheel slip and the start's jitter; all 0 when
/// config.exact.
std::vector<std::pair<std::string, double>> sensingSettings(const EpisodeConfig &config);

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

}  // namespace nbv
