#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nbv/Types.hpp"
#include "nbv/World.hpp"

namespace nbv
{
/// A world read from a map file, with the defaults that the file's sidecar keys carry.
struct WorldFile
{
    std::string path;
    World world;
    /// `start_pose: [x, y, yaw]` in the YAML, if present.
    std::optional<Pose2> start_pose;
    /// `coverage_thresholds_m2: [a, b, ...]` in the YAML, if present.
    std::vector<double> coverage_thresholds_m2;
};

/// Reads a ROS map_server map (YAML + PGM, P5 or P2) as ground truth: a cell is free when its occupancy
/// p = (255 - v) / 255 (v / 255 with `negate: 1`) lies below `free_thresh`; every other cell is a wall.
/// Image row 0 is the top of the map; `origin` is the world position of the bottom-left pixel.
/// Throws std::runtime_error naming the file and the reason for any file it cannot read.
WorldFile loadMapServerWorld(const std::string &yaml_path);

}  // namespace nbv
