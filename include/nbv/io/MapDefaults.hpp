#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nbv/common/Types.hpp"
#include "nbv/sim/CoverageThresholds.hpp"

namespace nbv
{
/// What a map's sidecar says about exploring it. Every field is optional; the tools fall back to their defaults.
struct MapDefaults
{
    std::optional<Pose2> start_pose;  ///< where episodes start
    /// Where the other robots of a team start (robot 1, 2, ...; the first starts at start_pose): a team of N takes
    /// the first N - 1, and draws the rest near the first. Empty: not given.
    std::vector<Pose2> start_poses;
    std::optional<CoverageThresholds> thresholds;  ///< where metrics are recorded
    std::optional<double> time_limit_s;            ///< simulated seconds of an episode
    /// Cell size of formats without a scale of their own (MovingAI, HouseExpo).
    std::optional<double> cell_size_m;
    /// Height band of an OctoMap world.
    std::optional<double> slice_min_z_m;
    std::optional<double> slice_max_z_m;  ///< (see slice_min_z_m)

    /// Fields set in `other` replace ours.
    void update(const MapDefaults &other);
};

/// The sidecar of a map file: the same path with its extension replaced by `.exploration.yaml`
/// (`maps/geb079.bt` -> `maps/geb079.exploration.yaml`).
std::string sidecarPathFor(const std::string &map_path);

/// Reads a sidecar: a YAML mapping with the top-level keys `start_pose: [x, y, yaw]`,
/// `start_poses: [[x, y, yaw], ...]`, `coverage_thresholds_m2: [..]`
/// or `coverage_thresholds_percent: [..]`, `time_limit_s`, `cell_size_m`, `slice_min_z_m`, `slice_max_z_m` (lists
/// in flow or block style). Throws std::runtime_error naming the file and the key for an unknown key or a bad value.
MapDefaults loadMapDefaults(const std::string &sidecar_path);

/// The sidecar of `map_path` if it exists, else no defaults.
MapDefaults loadMapDefaultsFor(const std::string &map_path);

}  // namespace nbv
