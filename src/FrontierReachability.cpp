#include "nbv/FrontierReachability.hpp"

#include <vector>

#include "nbv/GridDisk.hpp"

namespace nbv
{
namespace
{
/// Cells within `radius_m` of a frontier cell.
std::vector<std::uint8_t> nearFrontierMask(const OccupancyMap &map, double radius_m)
{
    const GridGeometry &grid = map.geometry();
    std::vector<std::uint8_t> near(grid.cellCount(), 0);
    for (const Index &frontier : map.frontierCells())
        forEachCellInDisk(grid, grid.centerOf(frontier), radius_m + 0.5 * grid.resolution(), [&](const Index &cell) {
            if (grid.contains(cell))
                near[grid.linear(cell)] = 1;
            return true;
        });
    return near;
}

}  // namespace

bool isFrontierReachable(const FootprintChecker &footprint, const Position &start_m, double frontier_radius_m)
{
    const OccupancyMap &map = footprint.map();
    const GridGeometry &grid = map.geometry();
    const Index start = grid.indexOf(start_m);
    if (!grid.contains(start))
        return false;
    const std::vector<std::uint8_t> near_frontier = nearFrontierMask(map, frontier_radius_m);
    std::vector<std::uint8_t> visited(grid.cellCount(), 0);
    std::vector<Index> open{start};
    visited[grid.linear(start)] = 1;
    static const Index kSteps[4] = {Index(1, 0), Index(-1, 0), Index(0, 1), Index(0, -1)};
    while (!open.empty())
    {
        const Index cell = open.back();
        open.pop_back();
        if (near_frontier[grid.linear(cell)])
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
