#include "LatticePaths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "nbv/common/RayTraversal.hpp"

namespace nbv
{
namespace
{
struct OpenEntry
{
    float priority;
    std::uint32_t cell;
    bool operator>(const OpenEntry &other) const
    {
        return priority > other.priority || (priority == other.priority && cell > other.cell);
    }
};

float octileCells(const Index &a, const Index &b)
{
    const int dx = std::abs(a.x() - b.x());
    const int dy = std::abs(a.y() - b.y());
    return static_cast<float>(std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy));
}

}  // namespace

LatticePaths::LatticePaths(const GridGeometry &grid, const std::vector<std::uint8_t> &passable)
  : grid_(grid)
  , passable_(passable)
  , cost_cells_(grid.cellCount())
  , parent_(grid.cellCount())
  , row_(grid.width())
  , stamp_(grid.cellCount(), 0)
  , closed_(grid.cellCount())
{
    for (int x = 0; x < grid.width(); ++x)
        passable_[grid.linear(Index(x, 0))] = passable_[grid.linear(Index(x, grid.height() - 1))] = 0;
    for (int y = 0; y < grid.height(); ++y)
        passable_[grid.linear(Index(0, y))] = passable_[grid.linear(Index(grid.width() - 1, y))] = 0;
}

template <typename Done>
std::int64_t LatticePaths::search(std::size_t source, std::int64_t goal, Done &&done) const
{
    if (++search_id_ == 0)
    {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        search_id_ = 1;
    }
    const Index goal_index = goal >= 0 ? grid_.indexOfLinear(static_cast<std::size_t>(goal)) : Index(0, 0);
    const auto heuristic = [&](std::size_t cell)
    { return goal >= 0 ? octileCells(grid_.indexOfLinear(cell), goal_index) : 0.f; };
    // The eight steps as linear offsets: the four straight ones first, then the diagonals with the straight steps
    // beside them, which must be passable too (a diagonal step must not cut the corner of an impassable cell).
    const std::ptrdiff_t straight[4] = {1, -1, row_, -row_};
    const std::ptrdiff_t diagonal[4][3] = {
        {row_ + 1, 1, row_}, {row_ - 1, -1, row_}, {-row_ + 1, 1, -row_}, {-row_ - 1, -1, -row_}};
    std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
    stamp_[source] = search_id_;
    cost_cells_[source] = 0.f;
    parent_[source] = -1;
    closed_[source] = 0;
    open.push({heuristic(source), static_cast<std::uint32_t>(source)});
    const auto relax = [&](std::size_t current, std::size_t next, float step_cells)
    {
        const float candidate = cost_cells_[current] + step_cells;
        if (stamp_[next] == search_id_ && (closed_[next] || candidate >= cost_cells_[next]))
            return;
        stamp_[next] = search_id_;
        closed_[next] = 0;
        cost_cells_[next] = candidate;
        parent_[next] = static_cast<std::int64_t>(current);
        open.push({candidate + heuristic(next), static_cast<std::uint32_t>(next)});
    };
    while (!open.empty())
    {
        const std::size_t current = open.top().cell;
        open.pop();
        if (closed_[current])
            continue;
        closed_[current] = 1;
        if (done(current))
            return static_cast<std::int64_t>(current);
        // Passable cells are never on the grid's edge, so every neighbour is inside it.
        for (const std::ptrdiff_t step : straight)
            if (passable(current + step))
                relax(current, current + step, 1.f);
        for (const auto &step : diagonal)
            if (passable(current + step[0]) && passable(current + step[1]) && passable(current + step[2]))
                relax(current, current + step[0], static_cast<float>(M_SQRT2));
    }
    return -1;
}

std::vector<double> LatticePaths::distancesTo(std::size_t source, const std::vector<std::size_t> &targets) const
{
    std::vector<std::size_t> remaining = targets;
    std::sort(remaining.begin(), remaining.end());
    remaining.erase(std::unique(remaining.begin(), remaining.end()), remaining.end());
    std::size_t unsettled = remaining.size();
    search(source, -1,
           [&](std::size_t cell)
           { return std::binary_search(remaining.begin(), remaining.end(), cell) && --unsettled == 0; });
    std::vector<double> distances;
    for (const std::size_t target : targets)
        distances.push_back(stamp_[target] == search_id_ && closed_[target]
                                ? cost_cells_[target] * grid_.resolution()
                                : std::numeric_limits<double>::infinity());
    return distances;
}

std::vector<std::size_t> LatticePaths::path(std::size_t source, std::size_t target) const
{
    const std::int64_t reached =
        search(source, static_cast<std::int64_t>(target), [&](std::size_t cell) { return cell == target; });
    std::vector<std::size_t> cells;
    for (std::int64_t cell = reached; cell >= 0; cell = parent_[cell])
        cells.push_back(static_cast<std::size_t>(cell));
    std::reverse(cells.begin(), cells.end());
    return cells;
}

bool LatticePaths::segmentIsPassable(const Position &from_m, const Position &to_m) const
{
    return traverseRay(grid_, from_m, to_m,
                       [&](const Index &cell) { return grid_.contains(cell) && passable_[grid_.linear(cell)] != 0; });
}

std::vector<Position> LatticePaths::straightened(const std::vector<std::size_t> &cells) const
{
    std::vector<Position> corners;
    if (cells.empty())
        return corners;
    const auto centre = [&](std::size_t k) { return grid_.centerOf(grid_.indexOfLinear(cells[k])); };
    corners.push_back(centre(0));
    std::size_t anchor = 0;
    while (anchor + 1 < cells.size())
    {
        // The furthest cell in sight of the anchor; the next cell always is (a step of the path).
        std::size_t reach = anchor + 1;
        for (std::size_t k = reach + 1; k < cells.size() && segmentIsPassable(corners.back(), centre(k)); ++k)
            reach = k;
        corners.push_back(centre(reach));
        anchor = reach;
    }
    return corners;
}

}  // namespace nbv
