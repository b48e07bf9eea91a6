#pragma once

#include "nbv/common/Types.hpp"
#include "nbv/sim/Robot.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// A start pose drawn deterministically from `seed`: the centre of a cell at least `clearance_m` from every wall,
/// in the largest 4-connected region of such cells (so the start lies inside the map's main observable area, not in
/// a sealed room or a scanning artefact), with a heading drawn from the same seed. The same seed gives the same
/// pose on any machine. Throws std::invalid_argument when no cell has that clearance.
Pose2 chooseStartPose(const World &world, double clearance_m, unsigned seed);

/// The clearance a drawn start keeps: the robot's radius plus 0.15 m of room between its body and the nearest wall.
inline double startClearance(const RobotConfig &robot)
{
    return robot.radius_m + 0.15;
}

}  // namespace nbv
