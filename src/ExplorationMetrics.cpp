#include "nbv/ExplorationMetrics.hpp"

#include <stdexcept>
#include <string>

namespace nbv
{
namespace
{
/// World cells reachable through free space from the start (4-connected), and the walls that touch them
/// (8-connected), as flags on the world grid.
std::vector<std::uint8_t> observableWorldCells(const World &world, const Index &start)
{
    const GridGeometry &grid = world.geometry();
    std::vector<std::uint8_t> observable(grid.cellCount(), 0);
    std::vector<Index> frontier{start};
    observable[grid.linear(start)] = 1;
    while (!frontier.empty())
    {
        const Index cell = frontier.back();
        frontier.pop_back();
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
                const Index next(cell.x() + dx, cell.y() + dy);
                if (!grid.contains(next) || observable[grid.linear(next)])
                    continue;
                if (world.isWall(next))
                    observable[grid.linear(next)] = 1;  // a wall touching free space is seen, never entered
                else if (dx == 0 || dy == 0)
                {
                    observable[grid.linear(next)] = 1;
                    frontier.push_back(next);
                }
            }
    }
    return observable;
}

}  // namespace

ObservableArea::ObservableArea(const World &world, const GridGeometry &map_grid, const Position &start_m)
  : map_grid_(map_grid), observable_(map_grid.cellCount(), 0)
{
    const Index start = world.geometry().indexOf(start_m);
    if (world.isWall(start))
        throw std::invalid_argument("start position (" + std::to_string(start_m.x()) + ", " +
                                    std::to_string(start_m.y()) + ") is not on a free cell of the world");
    const std::vector<std::uint8_t> world_observable = observableWorldCells(world, start);
    const GridGeometry &world_grid = world.geometry();
    for (std::size_t cell = 0; cell < map_grid.cellCount(); ++cell)
    {
        const Index world_cell = world_grid.indexOf(map_grid.centerOf(map_grid.indexOfLinear(cell)));
        if (world_grid.contains(world_cell) && world_observable[world_grid.linear(world_cell)])
        {
            observable_[cell] = 1;
            ++cell_count_;
        }
    }
}

bool ObservableArea::isObservable(const Index &map_cell) const
{
    return map_grid_.contains(map_cell) && observable_[map_grid_.linear(map_cell)] != 0;
}

ExploredAreaCounter::ExploredAreaCounter(const ObservableArea &observable, const GridGeometry &map_grid)
  : observable_(observable), map_grid_(map_grid), cell_area_m2_(map_grid.cellArea()), counted_(map_grid.cellCount(), 0)
{
}

void ExploredAreaCounter::update(const OccupancyMap &map, const std::vector<Index> &changed_cells)
{
    for (const Index &cell : changed_cells)
    {
        std::uint8_t &counted = counted_[map_grid_.linear(cell)];
        if (!counted && map.state(cell) != CellState::Unknown && observable_.isObservable(cell))
        {
            counted = 1;
            ++explored_cells_;
        }
    }
}

}  // namespace nbv
