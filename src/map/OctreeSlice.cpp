#include "nbv/map/OctreeSlice.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "GridAlignment.hpp"

namespace nbv
{
namespace
{
/// The order in which a cell's voxels override each other: any occupied one wins, then any free one.
int rank(CellState state)
{
    return state == CellState::Occupied ? 2 : state == CellState::Free ? 1 : 0;
}

/// Marks every cell whose centre lies under the leaf (a pruned leaf spans several cells).
void markLeaf(const GridGeometry &grid, const Position &center, double size, CellState state,
              std::vector<CellState> &cells)
{
    const double half = 0.5 * size - 0.25 * grid.resolution();
    const Index first = grid.indexOf(center - Position(half, half));
    const Index last = grid.indexOf(center + Position(half, half));
    for (int y = std::max(first.y(), 0); y <= std::min(last.y(), grid.height() - 1); ++y)
        for (int x = std::max(first.x(), 0); x <= std::min(last.x(), grid.width() - 1); ++x)
        {
            CellState &cell = cells[grid.linear(Index(x, y))];
            if (rank(state) > rank(cell))
                cell = state;
        }
}

/// The key of a coordinate, clamped to the tree's key range. OctoMap's leaf_bbx_iterator, given a corner outside
/// that range, keeps its stack but drops its tree and then walks a null tree; a height band such as -3000 .. 0.5 m
/// or a leaf at the key space's edge (whose far side lies on the range's boundary) gives such a corner. Clamping
/// changes no slice, since no voxel lies outside the key range.
octomap::key_type clampedKey(const octomap::OcTree &tree, double coordinate_m)
{
    constexpr octomap::key_type kLastKey = std::numeric_limits<octomap::key_type>::max();
    // OctoMap casts coordinate / resolution to int unchecked: keep it far inside int's range (the key range spans
    // +-32768 cells).
    const double far_m = 65536.0 * tree.getResolution();
    octomap::key_type key = 0;
    if (std::abs(coordinate_m) < far_m && tree.coordToKeyChecked(coordinate_m, key))
        return key;
    return coordinate_m < 0.0 ? octomap::key_type(0) : kLastKey;
}

}  // namespace

std::string describe(const HeightBand &band)
{
    return "z " + std::to_string(band.min_z_m) + " .. " + std::to_string(band.max_z_m) + " m";
}

namespace
{
void requireNonEmptyBand(const HeightBand &band)
{
    if (!std::isfinite(band.min_z_m) || !std::isfinite(band.max_z_m) || !(band.min_z_m < band.max_z_m))
        throw std::invalid_argument("height band " + describe(band) + " is empty: min_z must lie below max_z");
}

/// A band that misses every voxel of the tree is a mistake (metres for millimetres, a band above the ceiling).
void requireBandWithinTreeHeights(const octomap::OcTree &tree, const HeightBand &band)
{
    double min_x, min_y, min_z, max_x, max_y, max_z;
    tree.getMetricMin(min_x, min_y, min_z);
    tree.getMetricMax(max_x, max_y, max_z);
    if (band.max_z_m < min_z || band.min_z_m > max_z)
        throw std::invalid_argument("height band " + describe(band) + " lies outside the octree's heights z " +
                                    std::to_string(min_z) + " .. " + std::to_string(max_z) + " m");
}

/// Marks the slice's cells from the band's leaves that lie over the corners `min_m` .. `max_m`.
void markBandLeaves(const octomap::OcTree &tree, const HeightBand &band, const Position &min_m, const Position &max_m,
                    OctreeSlice &slice)
{
    // The corners as floats, as OctoMap's point3d would hold them, so that a band inside the key range is sliced
    // exactly as before the clamping.
    const auto keyOf = [&tree](double x, double y, double z)
    {
        return octomap::OcTreeKey(clampedKey(tree, static_cast<float>(x)), clampedKey(tree, static_cast<float>(y)),
                                  clampedKey(tree, static_cast<float>(z)));
    };
    const octomap::OcTreeKey band_min = keyOf(min_m.x(), min_m.y(), band.min_z_m);
    const octomap::OcTreeKey band_max = keyOf(max_m.x(), max_m.y(), band.max_z_m);
    for (auto leaf = tree.begin_leafs_bbx(band_min, band_max), end = tree.end_leafs_bbx(); leaf != end; ++leaf)
        markLeaf(slice.grid, Position(leaf.getX(), leaf.getY()), leaf.getSize(),
                 tree.isNodeOccupied(*leaf) ? CellState::Occupied : CellState::Free, slice.cells);
}

}  // namespace

OctreeSlice sliceOctree(const octomap::OcTree &tree, const HeightBand &band, std::size_t max_cells)
{
    requireNonEmptyBand(band);
    if (tree.size() == 0)
        throw std::invalid_argument("cannot slice an empty octree");
    requireBandWithinTreeHeights(tree, band);
    double min_x, min_y, min_z, max_x, max_y, max_z;
    tree.getMetricMin(min_x, min_y, min_z);
    tree.getMetricMax(max_x, max_y, max_z);

    OctreeSlice slice;
    slice.grid = GridGeometry::covering(Position(min_x, min_y), Position(max_x, max_y), tree.getResolution());
    // A 200-byte file may hold two leaves at opposite ends of the key space: 65536 x 65536 cells.
    checkWorldCells(slice.grid.width(), slice.grid.height(), "the slice", max_cells);
    slice.cells.assign(slice.grid.cellCount(), CellState::Unknown);
    markBandLeaves(tree, band, Position(min_x, min_y), Position(max_x, max_y), slice);
    return slice;
}

OctreeSlice sliceOctree(const octomap::OcTree &tree, const HeightBand &band, const GridGeometry &bounds)
{
    requireNonEmptyBand(band);
    const double resolution = tree.getResolution();
    alignment::requireSameResolution(bounds.resolution(), "the bounds", resolution, "the octree");
    const std::optional<Index> origin_cells = alignment::wholeCells(bounds.origin(), resolution);
    if (!origin_cells)
        throw std::invalid_argument("the bounds' origin " + alignment::format(bounds.origin()) +
                                    " m does not lie on the octree's grid of " + alignment::format(resolution) +
                                    " m voxels (take the bounds from GridGeometry::covering at that resolution)");
    checkWorldCells(bounds.width(), bounds.height(), "the bounds");

    OctreeSlice slice;
    // Snapped onto the tree's voxels, so that a cell of the slice is exactly a column of voxels.
    slice.grid = GridGeometry(origin_cells->cast<double>() * resolution, resolution, bounds.width(), bounds.height());
    slice.cells.assign(slice.grid.cellCount(), CellState::Unknown);
    if (tree.size() == 0)
        return slice;  // nothing observed yet: all unknown
    requireBandWithinTreeHeights(tree, band);
    // Cell centres rather than corners: a corner on a voxel boundary may round to either side of it.
    const Index last_cell(slice.grid.width() - 1, slice.grid.height() - 1);
    markBandLeaves(tree, band, slice.grid.centerOf(Index(0, 0)), slice.grid.centerOf(last_cell), slice);
    return slice;
}

}  // namespace nbv
