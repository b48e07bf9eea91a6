#pragma once

#include <string>

#include "nbv/MapServerLoader.hpp"

namespace nbv
{
/// Settings for map formats that do not carry their own scale.
struct WorldLoadOptions
{
    /// Size of one MovingAI grid cell (m).
    double cell_size_m{0.05};
};

/// Reads a MovingAI benchmark grid (`type`, `height`, `width`, `map`, then one text row per line, the first row the
/// top of the map): `.`, `G` and `S` are passable, `@`, `O`, `T` and `W` blocked. Throws std::runtime_error naming
/// the file and the reason for a file it cannot read (bad header, absurd size, short or long rows, an unknown
/// character) and std::invalid_argument for a cell size that is not positive.
WorldFile loadMovingAiWorld(const std::string &path, double cell_size_m);

/// One entry point for every supported world format, picked by the file's extension: `.yaml` / `.yml`
/// (map_server), `.map` (MovingAI). Throws std::runtime_error naming the file for any other.
WorldFile loadWorld(const std::string &path, const WorldLoadOptions &options = {});

}  // namespace nbv
