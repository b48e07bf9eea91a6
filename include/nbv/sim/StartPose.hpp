#pragma once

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

}  // namespace nbv
