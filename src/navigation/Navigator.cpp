#include "nbv/navigation/Navigator.hpp"

#include <algorithm>
#include <cmath>

namespace nbv
{
namespace
{
/// How many path points past the current one the robot may have overtaken in one control period.
constexpr std::size_t kPathSearchWindow = 20;

}  // namespace

const char *toString(NavigationStatus status)
{
    switch (status)
    {
        case NavigationStatus::Idle:
            return "idle";
        case NavigationStatus::Driving:
            return "driving";
        case NavigationStatus::Reached:
            return "reached";
        case NavigationStatus::Unreachable:
            return "unreachable";
        case NavigationStatus::Stalled:
            return "stalled";
    }
    return "unknown";
}

Navigator::Navigator(const OccupancyMap &map, const RobotConfig &robot, const NavigatorConfig &config)
  : map_(map)
  , config_(config)
  , footprint_(robot.radius_m, map.resolution())
  , clearance_(map, config.clearance_range_m)
  , global_planner_(map, clearance_, footprint_, config.global)
  , local_planner_(map, clearance_, robot, config.local)
{
}

NavigationStatus Navigator::setGoal(const Position &goal_m, const Pose2 &pose, double time_s)
{
    goal_m_ = goal_m;
    last_progress_time_s_ = time_s;
    clearance_.rebuildIfStale();
    status_ = replan(pose) ? NavigationStatus::Driving : NavigationStatus::Unreachable;
    return status_;
}

NavigationStatus Navigator::retrace(const std::vector<Position> &trail, const Pose2 &pose, double time_s)
{
    if (trail.empty())
        return status_ = NavigationStatus::Unreachable;
    if (setGoal(trail.back(), pose, time_s) == NavigationStatus::Driving)
        return status_;
    followPath(trail, pose);
    on_trail_ = true;
    status_ = pathBlocked(pose) ? NavigationStatus::Unreachable : NavigationStatus::Driving;
    return status_;
}

bool Navigator::replan(const Pose2 &pose)
{
    on_trail_ = false;
    auto path = global_planner_.plan(pose.position(), goal_m_);
    if (!path)
    {
        path_.clear();
        return false;
    }
    followPath(std::move(*path), pose);
    return true;
}

void Navigator::followPath(std::vector<Position> path, const Pose2 &pose)
{
    path_ = std::move(path);
    path_index_ = 0;
    length_after_.assign(path_.size(), 0.0);
    for (std::size_t i = path_.size(); i-- > 1;)
        length_after_[i - 1] = length_after_[i] + (path_[i] - path_[i - 1]).norm();
    best_remaining_m_ = remainingPathLength(pose.position());
}

void Navigator::onMapUpdate(const std::vector<Index> &changed_cells, const Pose2 &pose)
{
    clearance_.update(changed_cells);
    if (status_ != NavigationStatus::Driving || changed_cells.empty() || !pathBlocked(pose))
        return;
    clearance_.rebuildIfStale();
    if (!replan(pose))
        status_ = NavigationStatus::Unreachable;
}

bool Navigator::pathBlocked(const Pose2 &pose) const
{
    const GridGeometry &grid = map_.geometry();
    const double escape_radius = config_.global.escape_radius_m;
    for (std::size_t i = path_index_; i < path_.size(); ++i)
    {
        if (on_trail_)
        {
            // The robot stood there: only a wall the map puts inside its body blocks the way back.
            if (map_.state(grid.indexOf(path_[i])) != CellState::Free ||
                !clearance_.keepsClearance(path_[i], footprint_.radius()))
                return true;
            continue;
        }
        const Index cell = grid.indexOf(path_[i]);
        if (map_.state(cell) != CellState::Free || clearance_.clearance(cell) < footprint_.escapeClearance())
            return true;
        if ((path_[i] - pose.position()).norm() > escape_radius && !global_planner_.isTraversable(cell))
            return true;
    }
    return false;
}

void Navigator::advanceAlongPath(const Position &robot_m)
{
    const std::size_t last = std::min(path_.size(), path_index_ + kPathSearchWindow);
    double best = (path_[path_index_] - robot_m).squaredNorm();
    for (std::size_t i = path_index_ + 1; i < last; ++i)
    {
        const double distance = (path_[i] - robot_m).squaredNorm();
        if (distance <= best)
        {
            best = distance;
            path_index_ = i;
        }
    }
}

std::optional<double> Navigator::pathLengthTo(const Position &goal_m, const Position &robot_m) const
{
    const std::optional<std::vector<Position>> path = global_planner_.plan(robot_m, goal_m);
    if (!path)
        return std::nullopt;
    double length_m = 0.0;
    for (std::size_t i = 1; i < path->size(); ++i)
        length_m += ((*path)[i] - (*path)[i - 1]).norm();
    return length_m;
}

double Navigator::remainingPathLength(const Position &robot_m) const
{
    return (path_[path_index_] - robot_m).norm() + length_after_[path_index_];
}

bool Navigator::inClearSight(const Position &from_m, const Position &to_m) const
{
    const double step = 0.5 * map_.resolution();
    const int steps = static_cast<int>(std::ceil((to_m - from_m).norm() / step));
    for (int k = 1; k <= steps; ++k)
        if (!clearance_.keepsClearance(from_m + (to_m - from_m) * (static_cast<double>(k) / steps),
                                       footprint_.trackingClearance()))
            return false;
    return true;
}

Position Navigator::lookaheadTarget(const Position &robot_m) const
{
    // The farthest path point within the lookahead that the robot can drive to straight: a target across a wall's
    // end would turn the robot into the wall instead of round it.
    Position target = path_[path_index_];
    for (std::size_t i = path_index_; i < path_.size(); ++i)
    {
        if (i > path_index_ && !inClearSight(robot_m, path_[i]))
            break;
        target = path_[i];
        if ((path_[i] - robot_m).norm() >= config_.lookahead_m)
            break;
    }
    return target;
}

Twist Navigator::computeCommand(const Pose2 &pose, const Twist &twist, double time_s, double control_period_s)
{
    if (status_ != NavigationStatus::Driving)
        return {};
    const Position robot = pose.position();
    if ((path_.back() - robot).norm() <= config_.goal_tolerance_m)
    {
        status_ = NavigationStatus::Reached;
        return {};
    }
    advanceAlongPath(robot);
    // Progress is measured along the path, not as the crow flies: a detour around a wall is progress.
    const double remaining = remainingPathLength(robot);
    if (remaining < best_remaining_m_ - config_.progress_distance_m)
    {
        best_remaining_m_ = remaining;
        last_progress_time_s_ = time_s;
    }
    else if (time_s - last_progress_time_s_ > config_.progress_timeout_s)
    {
        status_ = NavigationStatus::Stalled;
        return {};
    }
    return local_planner_.computeCommand(pose, twist, lookaheadTarget(robot), control_period_s);
}

}  // namespace nbv
