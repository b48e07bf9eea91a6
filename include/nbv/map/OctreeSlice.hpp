#pragma once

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

/// Throws std::invalid_argument for an empty band, an empty tree, or a band outside the tree's heights.
OctreeSlice sliceOctree(const octomap::OcTree &tree, const HeightBand &band);

}  // namespace nbv
