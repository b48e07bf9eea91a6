#include "nbv/exploration/KnownFreePaths.hpp"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
void measureKnownFreePaths(const OccupancyMap &map, const std::vector<Position> &sources_m, GridSearch &search,
                           double radius_m, const std::function<bool(std::size_t)> &settled)
{
    const GridGeometry &grid = map.geometry();
    if (search.cellCount() != grid.cellCount())
        search.resize(grid.cellCount());
    search.begin();
    using Entry = std::pair<float, std::size_t>;  // path length (m), cell
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (const Position &source_m : sources_m)
    {
        const Index cell = grid.indexOf(source_m);
        if (grid.contains(cell) && search.improve(grid.linear(cell), 0.0f, GridSearch::kNoParent))
            open.emplace(0.0f, grid.linear(cell));
    }
    const auto radius = static_cast<float>(radius_m);
    const auto straight = static_cast<float>(grid.resolution());
    const auto diagonal = static_cast<float>(grid.resolution() * std::sqrt(2.0));
    while (!open.empty())
    {
        const auto [cost, cell] = open.top();
        open.pop();
        if (!search.settle(cell))
            continue;
        if (settled && settled(cell))
            return;
        const Index index = grid.indexOfLinear(cell);
        for (const Index &step : kEightNeighbours)
        {
            const Index next = index + step;
            if (!grid.contains(next) || map.state(next) != CellState::Free)
                continue;
            const float next_cost = cost + (isDiagonal(step) ? diagonal : straight);
            if (next_cost <= radius && search.improve(grid.linear(next), next_cost, static_cast<std::int64_t>(cell)))
                open.emplace(next_cost, grid.linear(next));
        }
    }
}

}  // namespace nbv
