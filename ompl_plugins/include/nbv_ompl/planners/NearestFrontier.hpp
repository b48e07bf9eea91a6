#pragma once

#include <memory>
#include <vector>

#include "nbv/exploration/GoalBlacklist.hpp"
#include "nbv_ompl/planners/CandidateGoals.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace nbv_ompl
{
/**
   @anchor gNearestFrontier
   @par Short description
   Classic frontier exploration as most users run it today (explore_lite): a breadth-first search from the robot
   through known free space finds the frontiers (8-connected groups of frontier cells), drops those shorter than
   `min_frontier_size`, and sends the robot to the frontier of lowest cost
   `potential_scale * distance - gain_scale * size` (distance from the robot to the frontier's nearest cell, size the
   frontier's length, both in metres). Goals that navigation gave up on (no path, or no progress for the
   navigator's progress timeout) are blacklisted, with every frontier whose goal lies within `blacklist_radius` of
   them. The solution path is the shortest route through known space (LatticeRoute) to the frontier's view: the valid
   state within the goal's radius of the frontier nearest to its middle cell. A frontier without a reachable view is
   passed over for the next cheapest.
   @par External documentation
   B. Yamauchi, A frontier-based approach for autonomous exploration, CIRA 1997; explore_lite (hrnr/m-explore),
   whose defaults these are: potential_scale 3, gain_scale 1, min_frontier_size 0.5 m.
*/
class NearestFrontier : public ExplorationPlanner
{
public:
    /// A planner over `si` that explores `map`; the map must be the one `si`'s validity checker uses.
    NearestFrontier(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map);

    /// One decision: searches the frontiers of the map and returns the path to the cheapest one's goal point.
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    /// Forgets the last query's frontiers, and the blacklist unless keep_between_queries is set.
    void clear() override;
    /// The frontiers of the last solve(): one vertex at the middle of each (tag: its cell count), the start vertex
    /// the robot, the goal vertex the chosen view.
    void getPlannerData(ompl::base::PlannerData &data) const override;
    void reportFailedGoal(const nbv::Position &goal_m) override;

    ///@{
    /// Weight of the distance to a frontier in its cost. explore_lite uses 3.
    void setPotentialScale(double scale);
    double getPotentialScale() const { return potential_scale_; }
    ///@}
    ///@{
    /// Weight of a frontier's size in its cost. explore_lite uses 1.
    void setGainScale(double scale);
    double getGainScale() const { return gain_scale_; }
    ///@}
    ///@{
    /// Frontiers shorter than this (m) are ignored. explore_lite uses 0.5.
    void setMinFrontierSize(double size_m);
    double getMinFrontierSize() const { return min_frontier_size_m_; }
    ///@}
    ///@{
    /// A frontier whose goal lies this close (m) to a failed goal is skipped. Typical: 0.5.
    void setBlacklistRadius(double radius_m);
    double getBlacklistRadius() const { return blacklist_.radius(); }
    ///@}
    /// Forgets the blacklist.
    void clearBlacklist() { blacklist_.clear(); }
    /// The goals navigation gave up on.
    const nbv::GoalBlacklist &blacklist() const { return blacklist_; }

private:
    /// @cond IMPLEMENTATION
    double potential_scale_{3.0};
    double gain_scale_{1.0};
    double min_frontier_size_m_{0.5};
    nbv::GoalBlacklist blacklist_{0.5};
    // The last query's frontier goals, tagged with their cell counts.
    CandidateGoals candidates_;
    /// @endcond
};

}  // namespace nbv_ompl
