#pragma once

#include <optional>
#include <vector>

#include "nbv/exploration/GoalPlanner.hpp"
#include "nbv/sim/EpisodeConfig.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The world at an offset of less than a map cell along each axis, drawn from the seed: the first of 8 draws that
/// leaves every robot's start clear of the walls (none: the world as it is, and always with exact sensing).
std::optional<World> worldUnderTheMap(const World &world, const EpisodeConfig &config);

/// Throws std::invalid_argument unless there is one planner of its own per robot, and at most kMaxTeamSize robots.
void requireTeam(const std::vector<GoalPlanner *> &planners, const EpisodeConfig &config);

/// Throws std::invalid_argument, naming the robot, unless every start leaves its robot clear of the walls, and of the
/// robots before it by the traffic rules' margin.
void requireStarts(const World &world, const EpisodeConfig &config);

}  // namespace nbv
