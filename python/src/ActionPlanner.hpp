#pragma once

#include <memory>
#include <optional>
#include <string>

#include "nbv/exploration/GoalPlanner.hpp"

namespace nbv_python
{
/// The environment's planner: it answers the robot's next question with the step's action (a goal), or, given a
/// planner of the library, with that planner's answer, once per step. taken() tells the episode that the step's one
/// decision was made, so that it stops before the next.
class ActionPlanner : public nbv::GoalPlanner
{
public:
    /// `delegate` (optional) chooses the goals instead of the actions.
    explicit ActionPlanner(std::unique_ptr<nbv::GoalPlanner> delegate) : delegate_(std::move(delegate)) {}

    std::string name() const override { return delegate_ ? delegate_->name() : "action"; }

    /// The step's goal; without a delegate and without an action, no goal.
    nbv::GoalDecision nextGoal(const nbv::OccupancyMap &map, const nbv::Pose2 &robot) override
    {
        taken_ = true;
        if (delegate_)
            return delegate_->nextGoal(map, robot);
        nbv::GoalDecision decision;
        if (!action_)
        {
            decision.message = "the step gave no goal";
            return decision;
        }
        decision.status = nbv::GoalDecision::Status::Goal;
        decision.goal_m = *action_;
        return decision;
    }
    void observe(const nbv::OccupancyMap &map, const nbv::Pose2 &robot) override
    {
        if (delegate_)
            delegate_->observe(map, robot);
    }
    void onGoalFailed(const nbv::Position &goal_m) override
    {
        if (delegate_)
            delegate_->onGoalFailed(goal_m);
    }
    bool frontierReachableFrom(const nbv::OccupancyMap &map, const nbv::Position &position_m) override
    {
        return delegate_ && delegate_->frontierReachableFrom(map, position_m);
    }

    /// Starts a step with its action (ignored with a delegate).
    void startStep(const std::optional<nbv::Position> &action)
    {
        action_ = action;
        taken_ = false;
    }
    /// Whether this step's decision was made.
    bool taken() const { return taken_; }
    /// Whether a library planner chooses the goals.
    bool delegates() const { return delegate_ != nullptr; }

private:
    std::unique_ptr<nbv::GoalPlanner> delegate_;
    std::optional<nbv::Position> action_;
    bool taken_{false};
};

}  // namespace nbv_python
