#pragma once

#include <string>
#include <vector>

#include "nbv/io/WorldFile.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The grid of `cell_size_m` covering [min_m, max_m] plus a wall border one cell wide, in which a cell is free
/// exactly when its centre lies inside the closed polygon `outline_m` (even-odd rule).
World rasterisePolygon(const std::vector<Position> &outline_m, const Position &min_m, const Position &max_m,
                       double cell_size_m);

/// Reads a HouseExpo floor plan (JSON: `verts`, the closed outline of the free space in metres, and `bbox` with
/// `min` and `max`) rasterised at `cell_size_m`. Throws std::runtime_error naming the file and the reason (malformed
/// JSON, missing or non-numeric fields, fewer than three vertices, vertices outside the box, an absurd grid) and
/// std::invalid_argument for a cell size that is not positive.
WorldFile loadHouseExpoWorld(const std::string &path, double cell_size_m);

}  // namespace nbv
