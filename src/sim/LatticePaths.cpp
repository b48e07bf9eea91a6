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
    return static_cast<float>(std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
}

}  // namespace

LatticePaths::LatticePaths(const GridGeometry &grid, const std::vector<std::uint8_t> &passable)
  : grid_(grid), passable_(passable), row_(grid.width()), search_(grid.cellCount())
{
    for (int x = 0; x < grid.width(); ++x)
        passable_[grid.linear(Index(x, 0))] = passable_[grid.linear(Index(x, grid.height() - 1))] = 0;
    for (int y = 0; y < grid.height(); ++y)
        passable_[grid.linear(Index(0, y))] = passable_[grid.linear(Index(grid.width() - 1, y))] = 0;
}

void LatticePaths::beginSearch(std::size_t source) const
{
    search_.begin();
    search_.reach(source, 0.f, GridSearch::kNoParent);
}

template <typename Reached>
void LatticePaths::forEachStep(std::size_t current, Reached &&reached) const
{
    // The eight steps as linear offsets: the four straight ones, then the diagonals with the straight steps beside
    // them, which must be passable too (a diagonal step must not cut the corner of an impassable cell). Passable
    // cells are never on the grid's edge, so every neighbour is inside it.
    const std::ptrdiff_t straight[4] = {1, -1, row_, -row_};
    const std::ptrdiff_t diagonal[4][3] = {
        {row_ + 1, 1, row_}, {row_ - 1, -1, row_}, {-row_ + 1, 1, -row_}, {-row_ - 1, -1, -row_}};
    for (const std::ptrdiff_t step : straight)
        if (passable(current + step))
            reached(current + step, 1.f);
    for (const auto &step : diagonal)
        if (passable(current + step[0]) && passable(current + step[1]) && passable(current + step[2]))
            reached(current + step[0], static_cast<float>(kSqrt2));
}

inline bool LatticePaths::improve(std::size_t current, std::size_t next, float step_cells) const
{
    return search_.improve(next, search_.cost(current) + step_cells, static_cast<std::int64_t>(current));
}

std::int64_t LatticePaths::searchTowards(std::size_t source, std::size_t goal) const
{
    beginSearch(source);
    const Index goal_index = grid_.indexOfLinear(goal);
    const auto heuristic = [&](std::size_t cell) { return octileCells(grid_.indexOfLinear(cell), goal_index); };
    std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
    open.push({heuristic(source), static_cast<std::uint32_t>(source)});
    while (!open.empty())
    {
        const std::size_t current = open.top().cell;
        open.pop();
        if (!search_.settle(current))
            continue;
        if (current == goal)
            return static_cast<std::int64_t>(current);
        forEachStep(current,
                    [&](std::size_t next, float step_cells)
                    {
                        if (improve(current, next, step_cells))
                            open.push({search_.cost(next) + heuristic(next), static_cast<std::uint32_t>(next)});
                    });
    }
    return -1;
}

void LatticePaths::settleUntil(std::size_t source, std::size_t targets) const
{
    // Dijkstra with buckets one cell wide: no step is shorter than a cell, so every cell in the lowest bucket has its
    // final cost (exact, as with a heap, and without one). A step reaches at most two buckets on: three in a ring.
    std::vector<std::uint32_t> buckets[3];
    buckets[0].push_back(static_cast<std::uint32_t>(source));
    std::size_t pending = 1;
    for (std::size_t bucket = 0; pending > 0 && targets > 0; ++bucket)
    {
        std::vector<std::uint32_t> &cells = buckets[bucket % 3];
        for (std::size_t k = 0; k < cells.size() && targets > 0; ++k)
        {
            const std::size_t current = cells[k];
            if (search_.settled(current) || static_cast<std::size_t>(search_.cost(current)) != bucket)
                continue;  // settled already, or a stale entry of a cell that got cheaper since
            search_.settle(current);
            if (search_.marked(current))
                --targets;
            forEachStep(current,
                        [&](std::size_t next, float step_cells)
                        {
                            if (!improve(current, next, step_cells))
                                return;
                            buckets[static_cast<std::size_t>(search_.cost(next)) % 3].push_back(
                                static_cast<std::uint32_t>(next));
                            ++pending;
                        });
        }
        pending -= cells.size();
        cells.clear();
    }
}

std::vector<double> LatticePaths::distancesTo(std::size_t source, const std::vector<std::size_t> &targets) const
{
    beginSearch(source);
    std::size_t distinct = 0;
    for (const std::size_t target : targets)
        if ((passable(target) || target == source) && search_.mark(target))
            ++distinct;
    settleUntil(source, distinct);
    std::vector<double> distances;
    distances.reserve(targets.size());
    for (const std::size_t target : targets)
        distances.push_back(search_.settled(target) ? search_.cost(target) * grid_.resolution()
                                                    : std::numeric_limits<double>::infinity());
    return distances;
}

std::vector<std::size_t> LatticePaths::path(std::size_t source, std::size_t target) const
{
    const std::int64_t reached = searchTowards(source, target);
    if (reached < 0)
        return {};
    return search_.pathTo(static_cast<std::size_t>(reached));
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
