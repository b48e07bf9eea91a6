#pragma once

// Checks shared by the map builders that lay a source (an octree, a grid in memory) into bounds the host chooses:
// the source's cells must be the bounds' cells, or a cell of one would straddle two of the other.

#include <optional>
#include <string>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/Types.hpp"

namespace nbv::alignment
{
/// A number for a message, with enough digits to tell 0.05 from 0.0500001.
std::string format(double value);
/// "(x, y)", for messages.
std::string format(const Position &point);

/// Throws std::invalid_argument "<what> has cells of A m, <source> has cells of B m" unless the two resolutions are
/// equal up to rounding (a relative 1e-9).
void requireSameResolution(double resolution_m, const std::string &what, double source_resolution_m,
                           const std::string &source);

/// The whole number of cells of `resolution_m` that `offset_m` spans along each axis, or nothing when it is not a
/// whole number of cells (to 1e-6 of a cell) or not one an int holds.
std::optional<Index> wholeCells(const Position &offset_m, double resolution_m);

}  // namespace nbv::alignment
