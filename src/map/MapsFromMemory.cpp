#include "nbv/map/MapsFromMemory.hpp"

#include <stdexcept>
#include <string>

#include "nbv/map/OctreeSlice.hpp"

namespace nbv
{
OccupancyMap occupancyMapFromOctree(const octomap::OcTree &tree, const HeightBand &band)
{
    const OctreeSlice slice = sliceOctree(tree, band);
    OccupancyMap map(slice.grid);
    for (std::size_t cell = 0; cell < slice.cells.size(); ++cell)
        if (slice.cells[cell] != CellState::Unknown)
            map.setCellState(slice.grid.indexOfLinear(cell), slice.cells[cell]);
    return map;
}

OccupancyMap occupancyMapFromGrid(const GridGeometry &geometry, const std::vector<std::int8_t> &occupancy,
                                  const GridThresholds &thresholds)
{
    if (occupancy.size() != geometry.cellCount())
        throw std::invalid_argument("occupancy grid holds " + std::to_string(occupancy.size()) + " values for " +
                                    std::to_string(geometry.width()) + " x " + std::to_string(geometry.height()) +
                                    " cells");
    if (!(0 <= thresholds.free && thresholds.free < thresholds.occupied && thresholds.occupied <= 100))
        throw std::invalid_argument("grid thresholds must satisfy 0 <= free < occupied <= 100, got free " +
                                    std::to_string(thresholds.free) + ", occupied " +
                                    std::to_string(thresholds.occupied));
    OccupancyMap map(geometry);
    for (std::size_t cell = 0; cell < occupancy.size(); ++cell)
    {
        const int value = occupancy[cell];  // NOLINT(bugprone-signed-char-misuse): OccupancyGrid's -1 is unknown
        if (value < -1 || value > 100)
            throw std::invalid_argument("occupancy grid value " + std::to_string(value) + " at cell " +
                                        std::to_string(cell) + " lies outside -1..100");
        if (value >= thresholds.occupied)
            map.setCellState(geometry.indexOfLinear(cell), CellState::Occupied);
        else if (value >= 0 && value <= thresholds.free)
            map.setCellState(geometry.indexOfLinear(cell), CellState::Free);
    }
    return map;
}

}  // namespace nbv
