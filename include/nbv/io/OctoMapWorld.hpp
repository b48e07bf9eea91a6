#pragma once

#include <cstddef>
#include <string>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/io/WorldFile.hpp"
#include "nbv/map/HeightBand.hpp"
#include "nbv/sim/World.hpp"

namespace octomap
{
class OcTree;
}  // namespace octomap

namespace nbv
{
/// Cuts a 3D OctoMap into a 2D ground truth at its own resolution, over its horizontal extent: a cell is a wall if
/// any occupied voxel of the band lies over it, free if only free voxels do, and a wall when no voxel of the band
/// is known there (unknown space is never driven into). Throws std::invalid_argument for an empty band, one outside
/// the tree's heights, a slice of more than `max_cells` cells (at most kMaxWorldCells, see checkWorldCells()), or a
/// slice without a free cell.
World sliceOctreeWorld(const octomap::OcTree &tree, const HeightBand &band, std::size_t max_cells = kMaxWorldCells);

/// Reads a `.bt` or `.ot` OctoMap and slices it, refusing a slice of more than `max_cells` cells before it is
/// allocated: kMaxWorldCells, or less where the caller lowers it (the fuzz harnesses do, so that each input is fast).
/// Throws std::runtime_error naming the file and the reason.
WorldFile loadOctoMapWorld(const std::string &path, const HeightBand &band, std::size_t max_cells = kMaxWorldCells);

}  // namespace nbv
