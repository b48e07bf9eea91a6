#pragma once

#include <vector>

#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// One frontier: a connected group of frontier cells (8-connected), as explore_lite builds them.
struct Frontier
{
    std::vector<Index> cells;       ///< its frontier cells
    Position centroid_m{0.0, 0.0};  ///< their mean position
    /// The frontier cell nearest to the centroid: a known-free place on the frontier to drive to.
    Position middle_m{0.0, 0.0};
    /// Euclidean distance from the robot to the frontier's nearest cell.
    double min_distance_m{0.0};
    /// Length of the frontier: number of cells times the cell size.
    double size_m() const { return static_cast<double>(cells.size()) * resolution_m; }
    double resolution_m{0.05};  ///< cell size of the map it was found in
};

/// Breadth-first frontier search (Yamauchi 1997, as in explore_lite): from the robot's cell through known-free
/// cells (4-connected), every frontier cell met starts a frontier that grows over the 8-connected frontier cells
/// around it. Frontier cells are known-free cells with an unknown 4-neighbour (OccupancyMap::isFrontier); only
/// frontiers reachable through free space from the robot are found. Frontiers come in the order the search met them.
std::vector<Frontier> searchFrontiers(const OccupancyMap &map, const Position &robot_m);

}  // namespace nbv
