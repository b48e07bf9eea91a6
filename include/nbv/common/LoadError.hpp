#pragma once

// The one way every reader of files (the map layer's octree files, the io layer's loaders) reports a file it cannot
// use, so that a user always sees the file's name and the reason.

#include <string>

namespace nbv::loader
{
/// Throws std::runtime_error "cannot load map 'path': reason".
[[noreturn]] void fail(const std::string &path, const std::string &reason);

/// Fails naming `path` unless it is a file (not a directory) that can be opened for reading.
void requireReadableFile(const std::string &path);

/// Fails naming the file when `what` (a header's image, a grid's extent) of width x height cells is larger than
/// nbv::kMaxWorldCells; call it before allocating anything of that size (see nbv::checkWorldCells()).
void requireWorldCells(const std::string &path, double width_cells, double height_cells, const std::string &what);

/// True when `text` ends with `suffix` (file extensions are matched this way, case-sensitively).
bool endsWith(const std::string &text, const std::string &suffix);

}  // namespace nbv::loader
