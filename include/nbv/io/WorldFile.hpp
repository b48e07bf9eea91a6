#pragma once

#include <string>

#include "nbv/io/MapDefaults.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// A world read from a map file, with the exploration defaults that come with it.
struct WorldFile
{
    std::string path;      ///< the file it was read from
    World world;           ///< the ground truth
    MapDefaults defaults;  ///< the exploration defaults of its sidecar (and of a map_server YAML's own keys)
};

}  // namespace nbv
