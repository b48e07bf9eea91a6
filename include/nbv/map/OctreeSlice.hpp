#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/HeightBand.hpp"

namespace octomap
{
class OcTree;
}  // namespace octomap

namespace nbv
{
/// A height band of a 3D OctoMap seen from above, at the tree's resolution over its horizontal extent.
struct OctreeSlice
{
    GridGeometry grid;  ///< the cells seen from above, at the tree's resolution
    /// Per cell, row-major: Occupied if any occupied voxel of the band lies over it, Free if only free voxels do,
    /// Unknown if none is known.
    std::vector<CellState> cells;
};

/// "z 0.2 .. 0.5 m", for messages.
std::string describe(const HeightBand &band);

/// The band over the tree's own horizontal extent: covers only what the tree holds.
/// Throws std::invalid_argument for an empty band, an empty tree, a band outside the tree's heights, or an extent of
/// more than `max_cells` cells (at most kMaxWorldCells; see checkWorldCells()), before the slice is allocated.
OctreeSlice sliceOctree(const octomap::OcTree &tree, const HeightBand &band, std::size_t max_cells = kMaxWorldCells);

/// The band over `bounds`, which the caller chooses: cells the tree holds nothing for are Unknown, and voxels
/// outside the bounds are left out. An empty tree gives an all-unknown slice. `bounds` must have the tree's
/// resolution and lie on its voxel grid (an origin at a multiple of the resolution, as GridGeometry::covering() at
/// the tree's resolution gives). Throws std::invalid_argument naming the values for bounds that do not, for bounds
/// larger than kMaxWorldCells, for an empty band, or for a band outside the heights of a non-empty tree.
OctreeSlice sliceOctree(const octomap::OcTree &tree, const HeightBand &band, const GridGeometry &bounds);

}  // namespace nbv
