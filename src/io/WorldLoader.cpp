#include "nbv/io/WorldLoader.hpp"

#include "LoaderSupport.hpp"
#include "nbv/io/WorldFormats.hpp"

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
    if (endsWith(path, ".exploration.yaml"))
        loader::fail(path, "this is a map's sidecar of exploration defaults, not a map: pass the map beside it");
    const WorldFormat *format = worldFormatFor(path);
    if (format == nullptr)
        loader::fail(path, "unknown map format (supported: " + supportedWorldFormats() + ")");
    const double cell_size_m = options.cell_size_m.value_or(sidecar.cell_size_m.value_or(kDefaultCellSize_m));
    return format->load(path, WorldFormatSettings{cell_size_m, heightBand(options, sidecar)});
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
