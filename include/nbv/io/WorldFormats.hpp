#pragma once

#include <functional>
#include <string>
#include <vector>

#include "nbv/io/WorldFile.hpp"
#include "nbv/map/HeightBand.hpp"

namespace nbv
{
/// What a format's loader may need besides the file: the cell size of formats without their own (MovingAI,
/// HouseExpo) and the height band of 3D ones (OctoMap), each already resolved from the caller, the sidecar and the
/// default.
struct WorldFormatSettings
{
    double cell_size_m{0.05};  ///< cell size (m) of grid and floor-plan formats
    HeightBand height_band;    ///< the band a 3D map is cut at
};

/// One map format that loadWorld() reads: the registry of formats is the one place that names them, so the list of
/// extensions, the "unknown format" message and the fuzz harnesses (tests/fuzz/harnesses.txt) all come from it.
struct WorldFormat
{
    std::string name;                     ///< "map_server", "MovingAI", "OctoMap", "HouseExpo"
    std::vector<std::string> extensions;  ///< how a file's name ends, with the dot: ".yaml", ".yml"
    /// The libFuzzer harnesses (tests/fuzz/) that feed the loader hostile files.
    std::vector<std::string> fuzz_harnesses;
    /// Reads `path`; throws std::runtime_error naming it when it cannot.
    std::function<WorldFile(const std::string &path, const WorldFormatSettings &settings)> load;
};

/// Every format, in the order loadWorld() tries their extensions.
const std::vector<WorldFormat> &worldFormats();

/// The format whose extension `path` ends with, or nullptr.
const WorldFormat *worldFormatFor(const std::string &path);

/// "map_server .yaml / .yml, MovingAI .map, OctoMap .bt / .ot, HouseExpo .json": for messages and help.
std::string supportedWorldFormats();

}  // namespace nbv
