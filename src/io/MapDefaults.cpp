#include "nbv/io/MapDefaults.hpp"

#include <filesystem>

#include "MapDefaultsParsing.hpp"
#include "nbv/common/LoadError.hpp"

namespace nbv
{
void MapDefaults::update(const MapDefaults &other)
{
    const auto take = [](auto &mine, const auto &theirs)
    {
        if (theirs)
            mine = theirs;
    };
    take(start_pose, other.start_pose);
    if (!other.start_poses.empty())
        start_poses = other.start_poses;
    take(thresholds, other.thresholds);
    take(time_limit_s, other.time_limit_s);
    take(cell_size_m, other.cell_size_m);
    take(slice_min_z_m, other.slice_min_z_m);
    take(slice_max_z_m, other.slice_max_z_m);
}

std::string sidecarPathFor(const std::string &map_path)
{
    return std::filesystem::path(map_path).replace_extension(".exploration.yaml").string();
}

MapDefaults loadMapDefaults(const std::string &sidecar_path)
{
    const loader::YamlFile file(sidecar_path);
    for (const std::string &key : file.keys())
        if (!loader::isMapDefaultsKey(key))
            loader::fail(sidecar_path, "unknown key '" + key + "'");
    return loader::parseMapDefaults(file);
}

MapDefaults loadMapDefaultsFor(const std::string &map_path)
{
    const std::string sidecar = sidecarPathFor(map_path);
    return std::filesystem::exists(sidecar) ? loadMapDefaults(sidecar) : MapDefaults{};
}

}  // namespace nbv
