#pragma once

#include <string>

#include "nbv/io/WorldFile.hpp"

namespace nbv
{
/// Reads a ROS map_server map (YAML naming a PGM, P5 or P2, or a PNG image) as ground truth, with the keys
/// `image` (a path relative to the YAML), `resolution`, `origin` with a yaw (the image is resampled into the world's
/// axes), `mode` (`trinary`, `scale`, `raw`), `negate`, `occupied_thresh` and `free_thresh`.
///
/// A cell is free when map_server would call it free: p = (255 - v) / 255 (v / 255 with `negate: 1` or `true`) below
/// `free_thresh`; in `raw` mode the pixel value v is the occupancy in percent, free when v / 100 < `free_thresh`.
/// Every other cell, occupied or unknown, is a wall. Image row 0 is the top of the map; `origin` is the world pose
/// of the bottom-left pixel. Sidecar keys in the YAML (MapDefaults) are read too. The YAML is read with yaml-cpp, as
/// map_server reads it: only top-level keys count, any YAML style; a key given twice is refused.
/// Throws std::runtime_error naming the file and the reason for any file it cannot read.
WorldFile loadMapServerWorld(const std::string &yaml_path);

}  // namespace nbv
