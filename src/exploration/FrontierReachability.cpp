#include "nbv/exploration/FrontierReachability.hpp"

#include <vector>

#include "nbv/common/GridDisk.hpp"

namespace nbv
{
std::vector<std::uint16_t> frontierCellsWithin(const OccupancyMap &map, double radius_m)
{
    const GridGeometry &grid = map.geometry();
    std::vector<std::uint16_t> count(grid.cellCount(), 0);
    const double radius_squared = radius_m * radius_m;
    for (const Index &frontier : map.frontierCells())
    {
        // Cell centres within the radius of this frontier cell's square, as FrontierGoal measures.
        forEachCellInDisk(grid, grid.centerOf(frontier), radius_m + grid.resolution(),
                          [&](const Index &cell)
                          {
                              if (grid.contains(cell) &&
                                  squaredDistanceToCell(grid, frontier, grid.centerOf(cell)) < radius_squared &&
                                  count[grid.linear(cell)] < UINT16_MAX)
                                  ++count[grid.linear(cell)];
                              return true;
                          });
    }
    return count;
}

bool isFrontierReachable(const FootprintChecker &footprint, const Position &start_m, double frontier_radius_m,
                         unsigned int min_frontier_cells)
{
    const OccupancyMap &map = footprint.map();
    const GridGeometry &grid = map.geometry();
    const Index start = grid.indexOf(start_m);
    if (!grid.contains(start))
        return false;
    const std::vector<std::uint16_t> near_frontier = frontierCellsWithin(map, frontier_radius_m);
    std::vector<std::uint8_t> visited(grid.cellCount(), 0);
    std::vector<Index> open{start};
    visited[grid.linear(start)] = 1;
    static const Index kSteps[4] = {Index(1, 0), Index(-1, 0), Index(0, 1), Index(0, -1)};
    while (!open.empty())
    {
        const Index cell = open.back();
        open.pop_back();
        if (near_frontier[grid.linear(cell)] >= min_frontier_cells)
            return true;
        for (const Index &step : kSteps)
        {
            const Index next = cell + step;
            if (!grid.contains(next) || visited[grid.linear(next)])
                continue;
            visited[grid.linear(next)] = 1;
            if (footprint.isKnownFree(grid.centerOf(next)))
                open.push_back(next);
        }
    }
    return false;
}

}  // namespace nbv
