#pragma once

#include <cstdint>
#include <vector>

#include "nbv/map/HeightBand.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace octomap
{
class OcTree;
}  // namespace octomap

namespace nbv
{
/// The robot's map from a 3D OctoMap the caller already holds, cut at a height band: a cell is occupied if any
/// occupied voxel of the band lies over it, free if only free voxels do, unknown otherwise. The tree is read, not
/// kept.
///
/// The map covers only the tree's own horizontal extent, at its resolution. That suits a tree of a whole world (a
/// saved map); a tree that holds only what was observed (what an octomap_server publishes) then has no unknown cell
/// beyond its border, so no frontier there, and exploration looks complete at once: give such a tree bounds with
/// the overload below. Throws std::invalid_argument for an empty band, an empty tree, or a band outside the tree's
/// heights.
OccupancyMap occupancyMapFromOctree(const octomap::OcTree &tree, const HeightBand &band);

/// The same over `bounds` the host chooses (the area to explore): cells the tree holds nothing for are unknown, so
/// the observed region's open border has frontiers, and voxels outside the bounds are left out. An empty tree gives
/// an all-unknown map. The bounds must have the tree's resolution and an origin on its voxel grid (a multiple of the
/// resolution): `GridGeometry::covering(min_m, max_m, tree.getResolution())` gives such bounds for any box. Throws
/// std::invalid_argument naming the values when they do not, when the bounds hold more than kMaxWorldCells cells or
/// leave the octree's key range, for an empty band, or for a band outside the heights of a non-empty tree.
OccupancyMap occupancyMapFromOctree(const octomap::OcTree &tree, const HeightBand &band, const GridGeometry &bounds);

/// Thresholds for reading an occupancy grid in the nav_msgs/OccupancyGrid convention.
struct GridThresholds
{
    /// Values at or above this (0..100) are occupied.
    int occupied{65};
    /// Values at or below this are free; values in between, and negative ones, are unknown.
    int free{25};
};

/// The robot's map from a 2D grid in memory, in the nav_msgs/OccupancyGrid convention: one value per cell,
/// row-major from the cell at `geometry`'s origin (row 0 is the bottom row), -1 unknown, 0..100 the occupancy in
/// percent. Throws std::invalid_argument when `occupancy` does not hold one value per cell or a value lies outside
/// -1..100, or when the thresholds are not 0 <= free < occupied <= 100.
OccupancyMap occupancyMapFromGrid(const GridGeometry &geometry, const std::vector<std::int8_t> &occupancy,
                                  const GridThresholds &thresholds = {});

/// The same grid laid into larger `bounds` the host chooses: cells of the bounds the grid does not cover are
/// unknown (so a grid of what was observed has frontiers at its open border), and cells of the grid outside the
/// bounds are left out. The bounds must have the grid's resolution, and the grid's origin must lie a whole number of
/// cells from theirs. Throws std::invalid_argument naming the values when they do not, when the bounds hold more
/// than kMaxWorldCells cells, and as the overload above for the grid's values and the thresholds.
OccupancyMap occupancyMapFromGrid(const GridGeometry &geometry, const std::vector<std::int8_t> &occupancy,
                                  const GridGeometry &bounds, const GridThresholds &thresholds = {});

}  // namespace nbv
