#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "nbv/session/OmplGoalPlanner.hpp"

namespace nbv
{
/// The planners of a team, one per robot, each with its own state (its tree, its blacklist): robot k's is made from
/// `config` with the seed teamSeed(config.seed, k), so that robot 0's is the one-robot episode's planner.
class TeamPlanners
{
public:
    /// Throws std::invalid_argument as OmplGoalPlanner does, or for a team of no robot.
    TeamPlanners(const OmplPlannerConfig &config, std::size_t robots);

    /// For Episode's team constructor: the planners in team order (valid while this lives).
    const std::vector<GoalPlanner *> &forEpisode() const { return pointers_; }
    /// The first robot's planner (the parameters and planner data of all of them are alike).
    const OmplGoalPlanner &front() const { return *planners_.front(); }

private:
    std::vector<std::unique_ptr<OmplGoalPlanner>> planners_;
    std::vector<GoalPlanner *> pointers_;
};

}  // namespace nbv
