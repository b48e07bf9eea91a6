#pragma once

#include "YamlFile.hpp"
#include "nbv/io/MapDefaults.hpp"

namespace nbv::loader
{
/// True for the keys a sidecar may hold (a map_server YAML may hold them too, beside its own).
bool isMapDefaultsKey(const std::string &key);

/// The sidecar keys of `file`, checked; other keys are ignored.
MapDefaults parseMapDefaults(const YamlFile &file);

}  // namespace nbv::loader
