#include "nbv/session/BundledMaps.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

// Set by the build: the maze in the source tree, and the installed maps' folder relative to the installed library's.
#ifndef NBV_SOURCE_DEFAULT_MAP
#define NBV_SOURCE_DEFAULT_MAP "maps/maze_20x20.yaml"
#endif
#ifndef NBV_MAPS_FROM_LIBDIR
#define NBV_MAPS_FROM_LIBDIR "../share/nbv_explore/maps"
#endif

namespace nbv
{
std::string defaultMapPath()
{
    // Found from this library's own file, not the executable's: a host anywhere (a Python interpreter, a user's
    // program) that links the installed library finds the installed maps.
    Dl_info library{};
    if (dladdr(reinterpret_cast<void *>(&defaultMapPath), &library) != 0 && library.dli_fname != nullptr)
    {
        std::error_code error;
        const std::filesystem::path installed =
            std::filesystem::path(library.dli_fname).parent_path() / NBV_MAPS_FROM_LIBDIR / "maze_20x20.yaml";
        if (std::filesystem::exists(installed, error))
            return installed.lexically_normal().string();
    }
    return NBV_SOURCE_DEFAULT_MAP;
}

}  // namespace nbv
