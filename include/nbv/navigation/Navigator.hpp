#pragma once

#include <optional>
#include <vector>

#include "nbv/common/RobotModel.hpp"
#include "nbv/map/ClearanceMap.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv/navigation/AStarPlanner.hpp"
#include "nbv/navigation/DwaController.hpp"

namespace nbv
{
/// Settings of the navigation stack: the global planner, the local planner and how the two are tied together.
struct NavigatorConfig
{
    AStarConfig global;  ///< the global path planner
    DwaConfig local;     ///< the local controller
    /// The local planner steers towards the path point this far ahead of the robot, or the farthest one before it
    /// that the robot can drive to straight with its tracking clearance (so never across a wall's end).
    double lookahead_m{0.6};
    /// The goal counts as reached when the robot's centre is this close to the end of the path.
    double goal_tolerance_m{0.25};
    /// A goal is given up when the path left to drive has not shrunk by `progress_distance_m` for this long.
    double progress_timeout_s{20.0};
    double progress_distance_m{0.2};  ///< (see progress_timeout_s)
    /// Distances in the clearance field are exact up to this value (m); it must exceed the footprint's path
    /// clearance (the robot radius plus 4 cm).
    double clearance_range_m{1.0};
};

enum class NavigationStatus
{
    Idle,
    Driving,
    Reached,
    /// No path through known free space (at the start or after the path became blocked).
    Unreachable,
    /// The robot made no progress for the progress timeout.
    Stalled
};

const char *toString(NavigationStatus status);

/// Drives the robot to a goal as the paper's system does: an A* path on the slice, followed by DWA, replanned when
/// newly seen obstacles block it. A goal that cannot be reached is reported, never chased forever.
class Navigator
{
public:
    /// `map` must outlive the navigator. Every clearance comes from Footprint(robot.radius_m, map.resolution()).
    /// Throws std::invalid_argument naming the setting when the settings cannot work together.
    Navigator(const OccupancyMap &map, const RobotConfig &robot, const NavigatorConfig &config = {});

    /// Plans to a new goal; returns Driving or Unreachable.
    NavigationStatus setGoal(const Position &goal_m, const Pose2 &pose, double time_s);
    /// Drives back along the robot's own trail (its position first, as nbv::trailBack gives it) to the trail's
    /// end: by an A* path when there is one, else along the trail itself, which counts as blocked only where the
    /// map leaves less than the robot's radius around it (a gap the robot drove through, narrowed in the map by a
    /// range error, still lets it back). Returns Driving or Unreachable.
    NavigationStatus retrace(const std::vector<Position> &trail, const Pose2 &pose, double time_s);
    /// Folds in the cells a scan changed, and replans if they block the current path.
    void onMapUpdate(const std::vector<Index> &changed_cells, const Pose2 &pose);
    /// The command for the next control period; updates status().
    Twist computeCommand(const Pose2 &pose, const Twist &twist, double time_s, double control_period_s);

    /// Where navigation to the current goal stands.
    NavigationStatus status() const { return status_; }
    /// The current A* path, start first.
    const std::vector<Position> &path() const { return path_; }
    /// The clearance field both planners use.
    const ClearanceMap &clearance() const { return clearance_; }
    /// The length of the way still ahead on the current path, from `robot_m` (0 without a path).
    double pathLengthLeft(const Position &robot_m) const { return path_.empty() ? 0.0 : remainingPathLength(robot_m); }
    /// The length of the path A* finds from `robot_m` to `goal_m`, without driving it (nothing when there is none).
    std::optional<double> pathLengthTo(const Position &goal_m, const Position &robot_m) const;

private:
    bool replan(const Pose2 &pose);
    void followPath(std::vector<Position> path, const Pose2 &pose);
    bool pathBlocked(const Pose2 &pose) const;
    void advanceAlongPath(const Position &robot_m);
    Position lookaheadTarget(const Position &robot_m) const;
    /// True when the straight segment keeps the tracking clearance all along (checked every half cell).
    bool inClearSight(const Position &from_m, const Position &to_m) const;
    /// From the robot to the path point it is at, then along the rest of the path.
    double remainingPathLength(const Position &robot_m) const;

    const OccupancyMap &map_;
    NavigatorConfig config_;
    Footprint footprint_;
    ClearanceMap clearance_;
    AStarPlanner global_planner_;
    DwaController local_planner_;

    NavigationStatus status_{NavigationStatus::Idle};
    Position goal_m_{0.0, 0.0};
    std::vector<Position> path_;
    bool on_trail_{false};  // path_ is the robot's own trail (retrace), not an A* path
    std::size_t path_index_{0};
    std::vector<double> length_after_;  // path length from each path point to the end
    double best_remaining_m_{0.0};
    double last_progress_time_s_{0.0};
};

}  // namespace nbv
