#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "nbv/common/Types.hpp"
#include "nbv/map/FootprintChecker.hpp"

namespace nbv
{
/// Number of frontier cells within `radius_m` of each cell's centre, for the whole map (row-major).
std::vector<std::uint16_t> frontierCellsWithin(const OccupancyMap &map, double radius_m);

/// Whether the robot can still reach a frontier: a flood fill from the start over the cells where its footprint is
/// known free (4-connected) that stops at the first cell with at least `min_frontier_cells` frontier cells within
/// `frontier_radius_m` (the FrontierGoal test). Linear in the cells it reaches; it is the exact test a sampling planner
/// lacks before it says that exploration is complete.
bool isFrontierReachable(const FootprintChecker &footprint, const Position &start_m, double frontier_radius_m,
                         unsigned int min_frontier_cells);
/// The cells the robot can reach from any of `starts_m` with its footprint on known free space: the flood fill of
/// isFrontierReachable() run to its end, as FloodMarks (kReached for a cell it can reach; each start's cell always).
std::vector<std::uint8_t> reachableCells(const FootprintChecker &footprint, const std::vector<Position> &starts_m);
/// The same flood fill with the caller's test of where the robot may stand (`can_stand` gets a cell centre).
bool isFrontierReachable(const OccupancyMap &map, const Position &start_m, double frontier_radius_m,
                         unsigned int min_frontier_cells, const std::function<bool(const Position &)> &can_stand);

}  // namespace nbv
