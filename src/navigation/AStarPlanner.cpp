#include "nbv/navigation/AStarPlanner.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace nbv
{
namespace
{
struct OpenEntry
{
    float priority;
    std::int32_t cell;
    bool operator>(const OpenEntry &other) const { return priority > other.priority; }
};

double octileDistance(const Index &a, const Index &b)
{
    const double dx = std::abs(a.x() - b.x());
    const double dy = std::abs(a.y() - b.y());
    return std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy);
}

}  // namespace

AStarPlanner::AStarPlanner(const OccupancyMap &map, const ClearanceMap &clearance, const AStarConfig &config)
  : map_(map), clearance_(clearance), config_(config)
{
    const std::size_t cells = map.geometry().cellCount();
    cost_to_come_.resize(cells);
    parent_.resize(cells);
    stamp_.assign(cells, 0);
    closed_.resize(cells);
}

bool AStarPlanner::isTraversable(const Index &cell) const
{
    return map_.state(cell) == CellState::Free && clearance_.clearance(cell) >= config_.lethal_clearance_m;
}

double AStarPlanner::stepPenalty(const Index &cell) const
{
    const double margin = config_.comfort_clearance_m - clearance_.clearance(cell);
    if (margin <= 0.0)
        return 1.0;
    return 1.0 + config_.clearance_cost_weight * margin / config_.comfort_clearance_m;
}

std::optional<std::vector<Position>> AStarPlanner::plan(const Position &start_m, const Position &goal_m) const
{
    const GridGeometry &grid = map_.geometry();
    const Index start = grid.indexOf(start_m);
    const Index goal = grid.indexOf(goal_m);
    if (!grid.contains(start) || !grid.contains(goal))
        return std::nullopt;
    if (++search_id_ == 0)
    {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        search_id_ = 1;
    }
    const double resolution = grid.resolution();
    // The goal's own cell when the robot may stand there; the nearest passable cell within the tolerance if not.
    const bool goal_passable = isTraversable(goal);
    const double tolerance_cells = goal_passable ? 0.0 : config_.goal_tolerance_m / resolution;
    const double escape_cells = config_.escape_radius_m / resolution;
    // A robot that already stands closer to a wall than the lethal clearance may leave through cells no closer to a
    // wall than it is (the local planner holds it to the same rule), never below the escape clearance.
    const double escape_clearance =
        std::min(config_.lethal_clearance_m, std::max(config_.escape_clearance_m, clearance_.clearance(start) - 1e-3));
    const auto heuristic = [&](const Index &cell)
    { return static_cast<float>(std::max(0.0, octileDistance(cell, goal) - tolerance_cells)); };
    const auto passable = [&](const Index &cell)
    {
        if (isTraversable(cell))
            return true;
        return map_.state(cell) == CellState::Free && (cell - start).cast<double>().norm() <= escape_cells &&
               clearance_.clearance(cell) >= escape_clearance;
    };

    std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
    const auto start_linear = static_cast<std::int32_t>(grid.linear(start));
    stamp_[start_linear] = search_id_;
    cost_to_come_[start_linear] = 0.f;
    parent_[start_linear] = -1;
    closed_[start_linear] = 0;
    open.push({heuristic(start), start_linear});

    static const Index kSteps[8] = {Index(1, 0), Index(-1, 0), Index(0, 1),  Index(0, -1),
                                    Index(1, 1), Index(1, -1), Index(-1, 1), Index(-1, -1)};
    std::int32_t reached = -1;
    while (!open.empty())
    {
        const OpenEntry entry = open.top();
        open.pop();
        if (closed_[entry.cell])
            continue;
        closed_[entry.cell] = 1;
        const Index cell = grid.indexOfLinear(static_cast<std::size_t>(entry.cell));
        if ((cell - goal).cast<double>().norm() <= tolerance_cells)
        {
            reached = entry.cell;
            break;
        }
        for (const Index &step : kSteps)
        {
            const Index next = cell + step;
            if (!grid.contains(next) || !passable(next))
                continue;
            // A diagonal step must not cut the corner of an impassable cell.
            if (step.x() != 0 && step.y() != 0 &&
                (!passable(Index(cell.x() + step.x(), cell.y())) || !passable(Index(cell.x(), cell.y() + step.y()))))
                continue;
            const auto next_linear = static_cast<std::int32_t>(grid.linear(next));
            const float step_cost =
                static_cast<float>((step.x() != 0 && step.y() != 0 ? M_SQRT2 : 1.0) * stepPenalty(next));
            const float candidate = cost_to_come_[entry.cell] + step_cost;
            if (stamp_[next_linear] == search_id_ && (closed_[next_linear] || candidate >= cost_to_come_[next_linear]))
                continue;
            stamp_[next_linear] = search_id_;
            closed_[next_linear] = 0;
            cost_to_come_[next_linear] = candidate;
            parent_[next_linear] = entry.cell;
            open.push({candidate + heuristic(next), next_linear});
        }
    }
    if (reached < 0)
        return std::nullopt;

    std::vector<Position> path;
    for (std::int32_t cell = reached; cell >= 0; cell = parent_[cell])
        path.push_back(grid.centerOf(grid.indexOfLinear(static_cast<std::size_t>(cell))));
    std::reverse(path.begin(), path.end());
    path.front() = start_m;
    if (goal_passable && path.size() > 1)
        path.back() = goal_m;
    return path;
}

}  // namespace nbv
