#pragma once

#include <string>

#include "nbv/sim/ReferenceRoute.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The reference routes as one JSON object (what nbv_reference_route prints and writes): the map, the start, the
/// observable area, the computation time, and per share whether and when it is seen, the whole route's length and
/// time, its viewpoints and its path.
std::string referenceRoutesJson(const std::string &map_path, const Pose2 &start, const ReferenceRoutes &reference,
                                double computation_s);

/// Writes `json` to OUT/reference.json and each route's picture to OUT/route_<share>.png, titled with `name`.
/// Throws std::runtime_error naming the file that cannot be written.
void writeReferenceRouteOutputs(const std::string &out_dir, const World &world, const std::string &name,
                                const std::string &json, const ReferenceRoutes &reference);

}  // namespace nbv
