#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nbv/ExplorationMetrics.hpp"
#include "nbv/GoalPlanner.hpp"
#include "nbv/LaserScanner.hpp"
#include "nbv/MapDefaults.hpp"
#include "nbv/Navigator.hpp"
#include "nbv/OccupancyMap.hpp"
#include "nbv/Robot.hpp"
#include "nbv/World.hpp"

namespace nbv
{
/// Everything that defines one exploration episode besides the world and the planner.
struct EpisodeConfig
{
    Pose2 start;
    double time_limit_s{900.0};
    /// Coverage levels whose metrics are recorded; the paper's maze uses 120, 240 and 360 m^2.
    CoverageThresholds thresholds;
    double map_resolution_m{0.05};
    double control_period_s{0.1};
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
    unsigned seed{1};
    /// A partial map the robot starts with (for example a `.bt` from an earlier run), or none. Its known cells are
    /// copied into the episode's map, which must have the same resolution, and count as explored from the start.
    std::shared_ptr<const OccupancyMap> initial_map;
    RobotConfig robot;
    LaserConfig laser;
    NavigatorConfig navigation;
};

enum class EpisodeOutcome
{
    TimeLimit,
    ExplorationComplete,
    /// The robot touched a wall of the world: a bug in navigation, reported loudly.
    Collision
};

const char *toString(EpisodeOutcome outcome);

/// One row of the coverage log.
struct CoverageSample
{
    double time_s{0.0};
    double explored_m2{0.0};
    double coverage{0.0};
    double path_length_m{0.0};
    double computation_s{0.0};
};

struct EpisodeResult
{
    EpisodeOutcome outcome{EpisodeOutcome::TimeLimit};
    std::string message;
    double simulated_time_s{0.0};
    double explored_area_m2{0.0};
    double observable_area_m2{0.0};
    double coverage{0.0};
    double path_length_m{0.0};
    /// Wall time spent inside the planner: its decisions and its work between them.
    double computation_s{0.0};
    /// Wall time of the whole episode.
    double wall_time_s{0.0};
    int decisions{0};
    int failed_goals{0};
    std::vector<ThresholdResult> thresholds;
    std::vector<CoverageSample> coverage_log;
    std::vector<Pose2> trajectory;
    std::vector<Position> goals;
};

/// The closed loop of the paper's system: scan, map, ask the planner for the next view when the last one is done,
/// drive there with A* and DWA, until the time limit or until the planner says nothing is left to explore.
class Episode
{
public:
    using ProgressCallback = std::function<void(const CoverageSample &)>;

    /// `world` and `planner` must outlive the episode. Throws std::invalid_argument naming the setting when the
    /// configuration cannot work (a start inside a wall, a non-positive period, ...).
    Episode(const World &world, GoalPlanner &planner, const EpisodeConfig &config);
    ~Episode();

    /// Runs to the end; `progress` (optional) is called at every recorded sample.
    EpisodeResult run(const ProgressCallback &progress = {});
    const OccupancyMap &map() const { return *map_; }

private:
    struct Loop;
    const World &world_;
    GoalPlanner &planner_;
    EpisodeConfig config_;
    std::unique_ptr<OccupancyMap> map_;
};

}  // namespace nbv
