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
/// The robot's map from a 3D OctoMap the caller already holds (an octomap_server's tree, say), cut at a height
/// band: a cell is occupied if any occupied voxel of the band lies over it, free if only free voxels do, unknown
/// otherwise. The map has the tree's resolution and horizontal extent; the tree is read, not kept.
/// Throws std::invalid_argument for an empty band, an empty tree, or a band outside the tree's heights.
OccupancyMap occupancyMapFromOctree(const octomap::OcTree &tree, const HeightBand &band);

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

}  // namespace nbv
