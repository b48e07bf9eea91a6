#pragma once

#include <vector>

#include "nbv/common/Types.hpp"

namespace nbv
{
/// Goals that navigation gave up on, and the places near them that a planner should not choose again.
class GoalBlacklist
{
public:
    /// An empty blacklist that keeps planners `radius_m` away from each failed goal.
    explicit GoalBlacklist(double radius_m = 0.5) : radius_m_(radius_m) {}

    /// Adds a goal navigation gave up on.
    void add(const Position &goal_m) { goals_.push_back(goal_m); }
    /// True when `position_m` lies within the radius of a blacklisted goal.
    bool contains(const Position &position_m) const
    {
        for (const Position &goal : goals_)
            if ((goal - position_m).norm() <= radius_m_)
                return true;
        return false;
    }
    /// Forgets every goal.
    void clear() { goals_.clear(); }
    ///@{
    /// The radius (m) around each goal.
    double radius() const { return radius_m_; }
    void setRadius(double radius_m) { radius_m_ = radius_m; }
    ///@}
    /// The blacklisted goals, oldest first.
    const std::vector<Position> &goals() const { return goals_; }

private:
    double radius_m_;
    std::vector<Position> goals_;
};

}  // namespace nbv
