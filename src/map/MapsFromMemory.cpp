#include "nbv/map/MapsFromMemory.hpp"

#include <optional>
#include <stdexcept>
#include <string>

#include "GridAlignment.hpp"
#include "nbv/map/OctreeSlice.hpp"

namespace nbv
{
namespace
{
using WideIndex = Eigen::Matrix<std::int64_t, 2, 1>;

bool contains(const GridGeometry &grid, const WideIndex &cell)
{
    return cell.x() >= 0 && cell.y() >= 0 && cell.x() < grid.width() && cell.y() < grid.height();
}

OccupancyMap mapOfSlice(const OctreeSlice &slice)
{
    OccupancyMap map(slice.grid);
    for (std::size_t cell = 0; cell < slice.cells.size(); ++cell)
        if (slice.cells[cell] != CellState::Unknown)
            map.setCellState(slice.grid.indexOfLinear(cell), slice.cells[cell]);
    return map;
}

void requireGridAndThresholds(const GridGeometry &geometry, const std::vector<std::int8_t> &occupancy,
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
}

/// Writes the grid's known cells into `map`, where grid cell (0, 0) is map cell `offset`; cells that fall outside
/// the map are left out, but every value is checked.
void writeGrid(const GridGeometry &geometry, const std::vector<std::int8_t> &occupancy, const Index &offset,
               const GridThresholds &thresholds, OccupancyMap &map)
{
    for (std::size_t cell = 0; cell < occupancy.size(); ++cell)
    {
        const int value = occupancy[cell];  // NOLINT(bugprone-signed-char-misuse): OccupancyGrid's -1 is unknown
        if (value < -1 || value > 100)
            throw std::invalid_argument("occupancy grid value " + std::to_string(value) + " at cell " +
                                        std::to_string(cell) + " lies outside -1..100");
        const bool occupied = value >= thresholds.occupied;
        const bool free = value >= 0 && value <= thresholds.free;
        // In 64 bits: a grid far outside the bounds may lie 2^31 cells from them.
        const WideIndex map_cell = geometry.indexOfLinear(cell).cast<std::int64_t>() + offset.cast<std::int64_t>();
        if ((occupied || free) && contains(map.geometry(), map_cell))
            map.setCellState(map_cell.cast<int>(), occupied ? CellState::Occupied : CellState::Free);
    }
}

}  // namespace

OccupancyMap occupancyMapFromOctree(const octomap::OcTree &tree, const HeightBand &band)
{
    return mapOfSlice(sliceOctree(tree, band));
}

OccupancyMap occupancyMapFromOctree(const octomap::OcTree &tree, const HeightBand &band, const GridGeometry &bounds)
{
    return mapOfSlice(sliceOctree(tree, band, bounds));
}

OccupancyMap occupancyMapFromGrid(const GridGeometry &geometry, const std::vector<std::int8_t> &occupancy,
                                  const GridThresholds &thresholds)
{
    requireGridAndThresholds(geometry, occupancy, thresholds);
    OccupancyMap map(geometry);
    writeGrid(geometry, occupancy, Index(0, 0), thresholds, map);
    return map;
}

OccupancyMap occupancyMapFromGrid(const GridGeometry &geometry, const std::vector<std::int8_t> &occupancy,
                                  const GridGeometry &bounds, const GridThresholds &thresholds)
{
    requireGridAndThresholds(geometry, occupancy, thresholds);
    alignment::requireSameResolution(bounds.resolution(), "the bounds", geometry.resolution(), "the grid");
    const std::optional<Index> offset = alignment::wholeCells(geometry.origin() - bounds.origin(), bounds.resolution());
    if (!offset)
        throw std::invalid_argument("the grid's origin " + alignment::format(geometry.origin()) +
                                    " m lies off the cells of the bounds from " + alignment::format(bounds.origin()) +
                                    " m: the two must differ by a whole number of " +
                                    alignment::format(bounds.resolution()) + " m cells");
    checkWorldCells(bounds.width(), bounds.height(), "the bounds");
    OccupancyMap map(bounds);
    writeGrid(geometry, occupancy, *offset, thresholds, map);
    return map;
}

}  // namespace nbv
