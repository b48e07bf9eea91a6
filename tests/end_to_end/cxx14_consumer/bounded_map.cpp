// A host's grid of what it has observed so far, laid into the bounds of the area to explore: the grid's open
// border has frontiers. Prints their number.

#include <cstdint>
#include <iostream>
#include <vector>

#include "nbv/map/MapsFromMemory.hpp"

int main()
{
    // 20 x 10 cells of 0.1 m observed free, in bounds of 4 x 2 m round them.
    const nbv::GridGeometry observed(nbv::Position(1.0, 0.5), 0.1, 20, 10);
    const std::vector<std::int8_t> free_cells(observed.cellCount(), 0);
    const nbv::GridGeometry bounds(nbv::Position(0.0, 0.0), 0.1, 40, 20);
    const nbv::OccupancyMap map = nbv::occupancyMapFromGrid(observed, free_cells, bounds);
    std::cout << "frontier cells: " << map.frontierCells().size() << "\n";
    return map.frontierCells().empty() ? 1 : 0;
}
