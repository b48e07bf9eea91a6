#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#ifndef NBV_DEFAULT_MAP
#define NBV_DEFAULT_MAP "maps/maze_20x20.yaml"
#endif
#ifndef NBV_INSTALLED_MAPS
#define NBV_INSTALLED_MAPS "share/nbv_explore/maps"
#endif

namespace nbv_apps
{
/// The bundled maze: beside an installed tool (PREFIX/share/nbv_explore/maps), else in the source tree it was
/// built from.
inline std::string defaultMapPath()
{
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error)
    {
        const std::filesystem::path installed =
            executable.parent_path().parent_path() / NBV_INSTALLED_MAPS / "maze_20x20.yaml";
        if (std::filesystem::exists(installed, error))
            return installed.string();
    }
    return NBV_DEFAULT_MAP;
}

}  // namespace nbv_apps
