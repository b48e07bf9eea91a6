#pragma once

// Small pieces shared by the map loaders, besides nbv/common/LoadError.hpp (YamlFile.hpp reads their YAML).

#include <cstdint>
#include <fstream>
#include <string>

#include "nbv/common/LoadError.hpp"

namespace nbv::loader
{
/// `relative` resolved against the directory of `reference_file` (unchanged when absolute).
std::string resolveRelative(const std::string &reference_file, const std::string &relative);

/// `path` opened for reading; fails "file not found or not readable" when it cannot be.
std::ifstream openForReading(const std::string &path);

/// The bytes from `file`'s read position to its end, leaving the position where it was: what a header's promise of
/// rows or samples is checked against before anything of that size is allocated.
std::uintmax_t bytesLeft(std::istream &file);

}  // namespace nbv::loader
