#pragma once

#include <string>
#include <vector>

#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// What an exploration planner answers when asked where to go next.
struct GoalDecision
{
    /// What kind of answer it is.
    enum class Status
    {
        /// `goal` holds the next view to drive to.
        Goal,
        /// Nothing reachable is left to explore.
        ExplorationComplete,
        /// No goal this time (for example the time budget ran out); the episode may ask again.
        NoGoal,
        /// Frontiers are within reach, but the planner's own rules leave none it will go to (`message` says why).
        GaveUp
    };
    Status status{Status::NoGoal};  ///< what kind of answer it is
    Position goal_m{0.0, 0.0};      ///< the goal, when status is Goal
    /// Free-form, for logs: why there is no goal, or what the planner found.
    std::string message;
};

/// The episode's view of an exploration planner; the OMPL planners sit behind it through nbv::OmplGoalPlanner, the
/// adapter of the session layer (nbv/session/OmplGoalPlanner.hpp).
class GoalPlanner
{
public:
    virtual ~GoalPlanner() = default;
    /// The planner's name, for logs and outputs.
    virtual std::string name() const = 0;
    /// Chooses the next goal from the current map and robot pose. The robot stands still meanwhile.
    virtual GoalDecision nextGoal(const OccupancyMap &map, const Pose2 &robot) = 0;
    /// Called at every control step with the current map and pose, for planners that work while the robot moves
    /// (its wall time counts as computation time, but never passes on the simulated clock).
    virtual void observe(const OccupancyMap & /*map*/, const Pose2 & /*robot*/) {}
    /// Told when navigation gave up on a goal, so that a planner may avoid it next time.
    virtual void onGoalFailed(const Position & /*goal_m*/) {}
    /// Whether `goal_m`, the last goal nextGoal() gave, has lost the reason it was chosen for on `map` (a view of a
    /// frontier whose frontier has since been seen): with decisions on the move (EpisodeConfig::replan_period_s)
    /// the episode then asks for a new goal at once. The default never says so.
    virtual bool goalLostItsReason(const OccupancyMap & /*map*/, const Position & /*goal_m*/) { return false; }
    /// Whether, by the planner's own completion test, a frontier is within reach of `position_m` on `map`. Asked
    /// after nextGoal() answered ExplorationComplete or GaveUp, of where the robot stands and of places on its
    /// trail: when one reaches a frontier the robot drives back there (its map closed a gap it came through, see
    /// nbv::Agent) and the episode does not call exploration complete. The default, for planners without such a
    /// test, lets every answer stand.
    virtual bool frontierReachableFrom(const OccupancyMap & /*map*/, const Position & /*position_m*/) { return false; }
    /// Told, before each decision of a robot in a coordinated team, where its teammates are headed: a goal within
    /// `radius_m` of one of `goals_m` is worth less, by the share of its view the teammate would see too (the utility
    /// reduction of Burgard et al., T-RO 2005, with a visibility that falls linearly from 1 at the teammate's goal to
    /// 0 at `radius_m`). The default ignores it: an uncoordinated robot.
    virtual void setTeammateGoals(const std::vector<Position> & /*goals_m*/, double /*radius_m*/) {}
};

}  // namespace nbv
