#pragma once

#include <cstddef>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/Types.hpp"

namespace nbv
{
/// The robot's own trail as a way back. In a static world every pose the robot stood at was free of walls, so the
/// trail leads back to any earlier place even where the robot's map has since closed a gap behind it (a range error
/// that marks the cell in front of a door frame occupied narrows a 0.55 m door below the planners' clearance).

/// Indices of `trajectory` to try as places to go back to, the most recent first: one every `spacing_m` of path,
/// none within `min_distance_m` of the robot's pose now (the last one), at most `max_count`, and always the
/// trajectory's first pose last (where the robot started, which the world lets it back to).
std::vector<std::size_t> trailCandidates(const std::vector<Pose2> &trajectory, double spacing_m, double min_distance_m,
                                         std::size_t max_count);

/// The path back along `trajectory` from its last pose to pose `to_index`, the robot's position first: one point
/// per cell of `grid` the trail enters, with the loops the robot drove on the way cut out (where the trail comes
/// back to a cell it left, the part in between is dropped).
std::vector<Position> trailBack(const std::vector<Pose2> &trajectory, std::size_t to_index, const GridGeometry &grid);

}  // namespace nbv
