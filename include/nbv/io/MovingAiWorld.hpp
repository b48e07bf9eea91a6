#pragma once

#include <string>

#include "nbv/io/WorldFile.hpp"

namespace nbv
{
/// Reads a MovingAI benchmark grid (`type`, `height`, `width`, `map`, then one text row per line, the first row the
/// top of the map): `.`, `G` and `S` are passable, `@`, `O`, `T` and `W` blocked. Throws std::runtime_error naming
/// the file and the reason for a file it cannot read (bad header, absurd size, short or long rows, an unknown
/// character) and std::invalid_argument for a cell size that is not positive.
WorldFile loadMovingAiWorld(const std::string &path, double cell_size_m);

}  // namespace nbv
