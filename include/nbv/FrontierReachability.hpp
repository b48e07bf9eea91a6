#pragma once

#include "nbv/FootprintChecker.hpp"
#include "nbv/Types.hpp"

namespace nbv
{
/// Whether the robot can still reach a frontier: a flood fill from the start over the cells where its footprint is
/// known free (4-connected) that stops at the first cell within `frontier_radius_m` of a frontier cell. Linear in
/// the map's size; it is the exact test a sampling planner lacks before it says that exploration is complete.
bool isFrontierReachable(const FootprintChecker &footprint, const Position &start_m, double frontier_radius_m);

}  // namespace nbv
