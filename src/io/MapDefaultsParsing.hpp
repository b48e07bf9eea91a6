#pragma once

#include "LoaderSupport.hpp"
#include "nbv/io/MapDefaults.hpp"

namespace nbv::loader
{
/// True for the keys a sidecar may hold (a map_server YAML may hold them too, beside its own).
bool isMapDefaultsKey(const std::string &key);

/// The sidecar keys among `keys`, checked; other keys are ignored.
MapDefaults parseMapDefaults(const FlatYaml &keys, const std::string &path);

}  // namespace nbv::loader
