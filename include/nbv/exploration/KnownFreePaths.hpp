#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "nbv/common/GridSearch.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// The shortest 8-connected paths (m) from the nearest of `sources_m` through the known free cells of `map`, up to
/// `radius_m` of path: a Dijkstra search whose costs `search` holds afterwards (GridSearch::cost; +infinity where no
/// path within the radius reaches). A source's own cell counts whatever its state, so a robot standing on a cell
/// its map does not hold free still has paths. `search` is resized to the map when needed. The search stops early
/// when `settled`, called with each cell (linear index) as its path becomes final, returns true.
void measureKnownFreePaths(const OccupancyMap &map, const std::vector<Position> &sources_m, GridSearch &search,
                           double radius_m = std::numeric_limits<double>::infinity(),
                           const std::function<bool(std::size_t)> &settled = {});

}  // namespace nbv
