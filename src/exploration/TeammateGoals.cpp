#include "nbv/exploration/TeammateGoals.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
void TeammateGoals::measure(const OccupancyMap &map, const std::vector<Position> &goals_m, double radius_m)
{
    grid_ = &map.geometry();
    radius_m_ = radius_m;
    if (search_.cellCount() != grid_->cellCount())
        search_.resize(grid_->cellCount());
    search_.begin();
    const GridGeometry &grid = *grid_;
    using Entry = std::pair<float, std::size_t>;  // path length (m), cell
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (const Position &goal_m : goals_m)
    {
        const Index cell = grid.indexOf(goal_m);
        if (grid.contains(cell) && search_.improve(grid.linear(cell), 0.0f, GridSearch::kNoParent))
            open.emplace(0.0f, grid.linear(cell));
    }
    const auto radius = static_cast<float>(radius_m);
    while (!open.empty())
    {
        const auto [cost, cell] = open.top();
        open.pop();
        if (!search_.settle(cell))
            continue;
        const Index index = grid.indexOfLinear(cell);
        for (const Index &step : kEightNeighbours)
        {
            const Index next = index + step;
            if (!grid.contains(next) || map.state(next) != CellState::Free)
                continue;
            const float next_cost =
                cost + static_cast<float>(grid.resolution() * (isDiagonal(step) ? std::sqrt(2.0) : 1.0));
            if (next_cost <= radius && search_.improve(grid.linear(next), next_cost, static_cast<std::int64_t>(cell)))
                open.emplace(next_cost, grid.linear(next));
        }
    }
}

double TeammateGoals::overlap(const Position &position_m) const
{
    if (grid_ == nullptr || radius_m_ <= 0.0)
        return 0.0;
    const Index cell = grid_->indexOf(position_m);
    if (!grid_->contains(cell))
        return 0.0;
    const float path_m = search_.cost(grid_->linear(cell));
    return std::isfinite(path_m) ? std::max(0.0, 1.0 - static_cast<double>(path_m) / radius_m_) : 0.0;
}

}  // namespace nbv
