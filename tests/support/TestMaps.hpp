#pragma once

#include <string>
#include <vector>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv/sim/World.hpp"

namespace nbv_test
{
/// Hand-drawn maps for tests: one string per row, the first string the top row (largest y); '.' free, '#' occupied
/// (a wall), '?' unknown. Cell (0, 0) is the bottom-left character, at the origin.
nbv::GridGeometry geometryOf(const std::vector<std::string> &rows, double resolution_m = 0.05);
nbv::OccupancyMap mapFromRows(const std::vector<std::string> &rows, double resolution_m = 0.05);
nbv::World worldFromRows(const std::vector<std::string> &rows, double resolution_m = 0.05);
/// A 1 m x 1 m room at 0.05 m cells with a 0.6 m door into a corridor 0.65 m wide that turns at once and leads to
/// unknown space 1.5 m up: no straight line from the room runs 2.1 m through free space, though a lattice route
/// leads from the room's centre (0.5, 0.5) to the frontier.
nbv::OccupancyMap roomThatNoStraightLineLeaves();
/// A rows x columns block of one character.
std::vector<std::string> filledRows(int columns, int rows, char cell);

}  // namespace nbv_test
