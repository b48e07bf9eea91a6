#include "nbv/navigation/AStarPlanner.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>

#include "nbv/common/GridNeighbours.hpp"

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
    return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

}  // namespace

/// The ends of one search and the allowances around them.
struct AStarPlanner::Search
{
    Index start;
    Index goal;
    Position start_m;
    Position goal_m;
    bool goal_passable;       // the goal's own cell may be the end
    double tolerance_cells;   // otherwise the search ends this close to it
    double escape_cells;      // how far from the start the escape allowance holds
    double escape_clearance;  // the clearance cells within it must keep

    /// A robot that already stands closer to a wall than the path clearance may leave through cells that are
    /// no closer to a wall than it is (the local planner holds it to the same rule), never below the escape clearance.
    bool passable(const AStarPlanner &planner, const Index &cell) const
    {
        if (planner.isTraversable(cell))
            return true;
        return planner.map_.state(cell) == CellState::Free && (cell - start).cast<double>().norm() <= escape_cells &&
               planner.clearance_.clearance(cell) >= escape_clearance;
    }
    float heuristic(const Index &cell) const
    {
        return static_cast<float>(std::max(0.0, octileDistance(cell, goal) - tolerance_cells));
    }
};

AStarPlanner::AStarPlanner(const OccupancyMap &map, const ClearanceMap &clearance, const Footprint &footprint,
                           const AStarConfig &config)
  : map_(map), clearance_(clearance), footprint_(footprint), config_(config)
{
    if (!sameResolution(footprint.cellSize(), map.resolution()))
        throw std::invalid_argument("A* footprint is for " + std::to_string(footprint.cellSize()) +
                                    " m cells, the map has " + std::to_string(map.resolution()) + " m cells");
    if (clearance.maxDistance() <= footprint.pathClearance())
        throw std::invalid_argument("the clearance field's range (" + std::to_string(clearance.maxDistance()) +
                                    " m) must exceed the footprint's path clearance (" +
                                    std::to_string(footprint.pathClearance()) + " m: the robot radius plus 4 cm)");
    search_.resize(map.geometry().cellCount());
}

bool AStarPlanner::isTraversable(const Index &cell) const
{
    return map_.state(cell) == CellState::Free && clearance_.clearance(cell) >= footprint_.pathClearance();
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
    Search search;
    search.start = grid.indexOf(start_m);
    search.goal = grid.indexOf(goal_m);
    if (!grid.contains(search.start) || !grid.contains(search.goal))
        return std::nullopt;
    search.start_m = start_m;
    search.goal_m = goal_m;
    // The goal's own cell when the robot may stand there; the nearest passable cell within the tolerance if not.
    search.goal_passable = isTraversable(search.goal);
    search.tolerance_cells = search.goal_passable ? 0.0 : config_.goal_tolerance_m / grid.resolution();
    search.escape_cells = config_.escape_radius_m / grid.resolution();
    search.escape_clearance = std::min(
        footprint_.pathClearance(), std::max(footprint_.escapeClearance(), clearance_.clearance(search.start) - 1e-3));
    search_.begin();
    std::int32_t reached = expand(search);
    if (reached < 0 && search.escape_clearance > footprint_.escapeClearance() && boxedIn(search))
    {
        // Boxed in by the path clearance: the robot stands in a gap that is narrower on its map than when it drove
        // in (a range error, clutter seen closer, or a teammate's map merged in). It may leave through any cell
        // near it that keeps the escape clearance, as a robot already closer to a wall than the path clearance may.
        search.escape_clearance = footprint_.escapeClearance();
        search_.begin();
        reached = expand(search);
    }
    if (reached < 0)
        return std::nullopt;
    return tracePath(search, reached);
}

bool AStarPlanner::boxedIn(const Search &search) const
{
    return std::none_of(kEightNeighbours.begin(), kEightNeighbours.end(),
                        [&](const Index &step)
                        {
                            const Index next = search.start + step;
                            return map_.geometry().contains(next) && search.passable(*this, next);
                        });
}

std::int32_t AStarPlanner::expand(const Search &search) const
{
    const GridGeometry &grid = map_.geometry();
    std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
    const auto start_linear = static_cast<std::int32_t>(grid.linear(search.start));
    search_.reach(static_cast<std::size_t>(start_linear), 0.f, GridSearch::kNoParent);
    open.push({search.heuristic(search.start), start_linear});
    while (!open.empty())
    {
        const OpenEntry entry = open.top();
        open.pop();
        if (!search_.settle(static_cast<std::size_t>(entry.cell)))
            continue;
        const Index cell = grid.indexOfLinear(static_cast<std::size_t>(entry.cell));
        if ((cell - search.goal).cast<double>().norm() <= search.tolerance_cells)
            return entry.cell;
        for (const Index &step : kEightNeighbours)
            relax(search, cell, entry.cell, step, open);
    }
    return -1;
}

template <typename OpenList>
void AStarPlanner::relax(const Search &search, const Index &cell, std::int32_t cell_linear, const Index &step,
                         OpenList &open) const
{
    const GridGeometry &grid = map_.geometry();
    const Index next = cell + step;
    if (!grid.contains(next) || !search.passable(*this, next))
        return;
    // A diagonal step must not cut the corner of an impassable cell.
    if (isDiagonal(step) && (!search.passable(*this, Index(cell.x() + step.x(), cell.y())) ||
                             !search.passable(*this, Index(cell.x(), cell.y() + step.y()))))
        return;
    const auto next_linear = static_cast<std::int32_t>(grid.linear(next));
    const float step_cost = static_cast<float>((isDiagonal(step) ? kSqrt2 : 1.0) * stepPenalty(next));
    const float candidate = search_.cost(static_cast<std::size_t>(cell_linear)) + step_cost;
    if (search_.improve(static_cast<std::size_t>(next_linear), candidate, cell_linear))
        open.push({candidate + search.heuristic(next), next_linear});
}

std::vector<Position> AStarPlanner::tracePath(const Search &search, std::int32_t reached) const
{
    const GridGeometry &grid = map_.geometry();
    std::vector<Position> path;
    for (const std::size_t cell : search_.pathTo(static_cast<std::size_t>(reached)))
        path.push_back(grid.centerOf(grid.indexOfLinear(cell)));
    path.front() = search.start_m;
    if (search.goal_passable && path.size() > 1)
        path.back() = search.goal_m;
    return path;
}

}  // namespace nbv
