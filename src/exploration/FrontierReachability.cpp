#include "nbv/exploration/FrontierReachability.hpp"

#include <vector>

#include "nbv/common/FloodFill.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/common/GridNeighbours.hpp"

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
    return isFrontierReachable(footprint.map(), start_m, frontier_radius_m, min_frontier_cells,
                               [&](const Position &center_m) { return footprint.isKnownFree(center_m); });
}

bool isFrontierReachable(const OccupancyMap &map, const Position &start_m, double frontier_radius_m,
                         unsigned int min_frontier_cells, const std::function<bool(const Position &)> &can_stand)
{
    const GridGeometry &grid = map.geometry();
    const Index start = grid.indexOf(start_m);
    if (!grid.contains(start))
        return false;
    const std::vector<std::uint16_t> near_frontier = frontierCellsWithin(map, frontier_radius_m);
    std::vector<std::uint8_t> marks(grid.cellCount(), kUnvisited);
    const bool exhausted = floodFill(
        grid, start, kFourNeighbours, marks, [&](const Index &cell) { return can_stand(grid.centerOf(cell)); },
        [&](const Index &cell) { return near_frontier[grid.linear(cell)] < min_frontier_cells; },
        FillOrder::BreadthFirst);  // the nearest frontier first: the fill usually stops within a few metres
    return !exhausted;
}

}  // namespace nbv
