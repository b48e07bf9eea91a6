#pragma once

#include <optional>
#include <string>

#include "nbv/io/HouseExpoWorld.hpp"
#include "nbv/io/MapDefaults.hpp"
#include "nbv/io/MapServerLoader.hpp"
#include "nbv/io/MovingAiWorld.hpp"
#include "nbv/io/OctoMapWorld.hpp"

namespace nbv
{
/// Settings for formats that do not carry them; each falls back to the map's sidecar, then to the default here.
struct WorldLoadOptions
{
    /// Cell size of MovingAI and HouseExpo maps (m); default 0.05.
    std::optional<double> cell_size_m;
    /// Height band of OctoMap worlds; default z 0.2 .. 0.5 m.
    std::optional<HeightBand> height_band;
};

/// One entry point for every supported world format (worldFormats()), picked by the file's extension: `.yaml` /
/// `.yml` (map_server), `.map` (MovingAI), `.bt` / `.ot` (OctoMap, sliced), `.json` (HouseExpo). The map's sidecar
/// (sidecarPathFor) is read when it exists; its keys override those in a map_server YAML.
/// Throws std::runtime_error naming the file for an unknown format or a file that cannot be read.
WorldFile loadWorld(const std::string &path, const WorldLoadOptions &options = {});

}  // namespace nbv
