#include "nbv/io/WorldLoader.hpp"

#include "LoaderSupport.hpp"

namespace nbv
{
namespace
{
using loader::endsWith;

constexpr double kDefaultCellSize_m = 0.05;

HeightBand heightBand(const WorldLoadOptions &options, const MapDefaults &sidecar)
{
    if (options.height_band)
        return *options.height_band;
    HeightBand band;
    band.min_z_m = sidecar.slice_min_z_m.value_or(band.min_z_m);
    band.max_z_m = sidecar.slice_max_z_m.value_or(band.max_z_m);
    return band;
}

WorldFile loadByFormat(const std::string &path, const WorldLoadOptions &options, const MapDefaults &sidecar)
{
    const double cell_size_m = options.cell_size_m.value_or(sidecar.cell_size_m.value_or(kDefaultCellSize_m));
    if (endsWith(path, ".exploration.yaml"))
        loader::fail(path, "this is a map's sidecar of exploration defaults, not a map: pass the map beside it");
    if (endsWith(path, ".yaml") || endsWith(path, ".yml"))
        return loadMapServerWorld(path);
    if (endsWith(path, ".map"))
        return loadMovingAiWorld(path, cell_size_m);
    if (endsWith(path, ".bt") || endsWith(path, ".ot"))
        return loadOctoMapWorld(path, heightBand(options, sidecar));
    if (endsWith(path, ".json"))
        return loadHouseExpoWorld(path, cell_size_m);
    loader::fail(path,
                 "unknown map format (supported: map_server .yaml, MovingAI .map, OctoMap .bt / .ot, HouseExpo .json)");
}

}  // namespace

WorldFile loadWorld(const std::string &path, const WorldLoadOptions &options)
{
    const MapDefaults sidecar = loadMapDefaultsFor(path);
    WorldFile file = loadByFormat(path, options, sidecar);
    file.defaults.update(sidecar);
    return file;
}

}  // namespace nbv
