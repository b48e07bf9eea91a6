#include "nbv/exploration/FrontierReachability.hpp"

#include <algorithm>
#include <cstdint>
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

namespace
{
/// Whether a cell has at least `min_cells` frontier cells within `radius_m` of its centre, measured as
/// frontierCellsWithin() measures (the distance from the centre to the frontier cell's square), asked only of the
/// cells a flood fill reaches: a fill that stops a few metres from the start then looks at a few thousand cells, not
/// at every cell of the map. Each cell's frontier test is made once and kept.
class NearFrontierTest
{
public:
    NearFrontierTest(const OccupancyMap &map, double radius_m, unsigned int min_cells)
      : map_(map), radius_m_(radius_m), min_cells_(min_cells), frontier_(map.geometry().cellCount(), kUntested)
    {
    }

    bool operator()(const Index &cell)
    {
        // frontierCellsWithin() counts up to UINT16_MAX: a larger minimum is never met.
        if (min_cells_ > UINT16_MAX)
            return false;
        const GridGeometry &grid = map_.geometry();
        unsigned int found = 0;
        // The frontier cells whose squares come within the radius of the centre, as frontierCellsWithin() counts.
        return !forEachRowOfDisk(grid, grid.centerOf(cell), radius_m_,
                                 [&](int row, int first_column, int last_column)
                                 {
                                     if (row < 0 || row >= grid.height())
                                         return true;
                                     for (int column = std::max(first_column, 0);
                                          column <= std::min(last_column, grid.width() - 1); ++column)
                                         if (isFrontier(Index(column, row)) && ++found >= min_cells_)
                                             return false;
                                     return true;
                                 });
    }

private:
    enum : std::uint8_t
    {
        kUntested = 0,
        kNotFrontier = 1,
        kFrontier = 2
    };

    bool isFrontier(const Index &cell)
    {
        std::uint8_t &known = frontier_[map_.geometry().linear(cell)];
        if (known == kUntested)
            known = map_.isFrontier(cell) ? kFrontier : kNotFrontier;
        return known == kFrontier;
    }

    const OccupancyMap &map_;
    double radius_m_;
    unsigned int min_cells_;
    std::vector<std::uint8_t> frontier_;
};

}  // namespace

bool isFrontierReachable(const OccupancyMap &map, const Position &start_m, double frontier_radius_m,
                         unsigned int min_frontier_cells, const std::function<bool(const Position &)> &can_stand)
{
    const GridGeometry &grid = map.geometry();
    const Index start = grid.indexOf(start_m);
    if (!grid.contains(start))
        return false;
    NearFrontierTest near_frontier(map, frontier_radius_m, min_frontier_cells);
    std::vector<std::uint8_t> marks(grid.cellCount(), kUnvisited);
    const bool exhausted = floodFill(
        grid, start, kFourNeighbours, marks, [&](const Index &cell) { return can_stand(grid.centerOf(cell)); },
        [&](const Index &cell) { return !near_frontier(cell); },
        FillOrder::BreadthFirst);  // the nearest frontier first: the fill usually stops within a few metres
    return !exhausted;
}

}  // namespace nbv
