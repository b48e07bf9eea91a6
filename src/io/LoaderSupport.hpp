#pragma once

// Small pieces shared by the map loaders, besides nbv/common/LoadError.hpp (YamlFile.hpp reads their YAML).

#include <string>

#include "nbv/common/LoadError.hpp"

namespace nbv::loader
{
/// `relative` resolved against the directory of `reference_file` (unchanged when absolute).
std::string resolveRelative(const std::string &reference_file, const std::string &relative);

}  // namespace nbv::loader
