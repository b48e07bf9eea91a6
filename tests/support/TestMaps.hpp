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
/// A rows x columns block of one character.
std::vector<std::string> filledRows(int columns, int rows, char cell);

}  // namespace nbv_test
