#pragma once

#include <vector>

#include "nbv/common/Types.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// A start pose drawn deterministically from `seed`: the centre of a cell at least `clearance_m` from every wall
/// cell's square and from the world's edge (Footprint::startClearance() for the episode's robot; an exact distance,
/// so a corridor two cells wide qualifies on a coarse grid),
/// in the largest 4-connected region of such cells (so the start lies inside the map's main observable area, not in
/// a sealed room or a scanning artefact), with a heading drawn from the same seed. The same seed gives the same
/// pose on any machine. Throws std::invalid_argument when no cell has that clearance.
Pose2 chooseStartPose(const World &world, double clearance_m, unsigned seed);

/// Starts for `count` teammates of a robot at `first`, as a team is set down together: the cell centres nearest to
/// `first` (in steps through cells `clearance_m` from every wall, so in its free region) that lie at least
/// `spacing_m` from `first`, from each other and from the places `taken`, all with its heading. Throws
/// std::invalid_argument when the region has no room for them.
std::vector<Pose2> teammateStartPoses(const World &world, const Pose2 &first, std::size_t count, double clearance_m,
                                      double spacing_m, const std::vector<Position> &taken = {});

}  // namespace nbv
