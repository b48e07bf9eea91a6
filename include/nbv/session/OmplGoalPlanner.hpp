#pragma once

#include <map>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/RobotModel.hpp"
#include "nbv/exploration/GoalPlanner.hpp"

namespace nbv_ompl
{
class FrontierGoal;
}

namespace nbv
{
/// How the episode runs an OMPL exploration planner.
struct OmplPlannerConfig
{
    /// The wall-time budget of one decision when a tool is not told otherwise (s).
    static constexpr double kDefaultTimeLimit_s = 5.0;

    /// A name from the planner registry.
    std::string planner{"overshoot_rrt"};
    /// OMPL parameters of the planner, by name.
    std::map<std::string, std::string> parameters;
    /// The robot's body radius (m). On each map the planner checks states with the footprint's navigation radius
    /// and counts frontier cells within its frontier reach (Footprint), as navigation sees the robot.
    double robot_radius_m{RobotConfig{}.radius_m};
    /// Wall-time budget of one decision; the planner returns within it.
    double time_limit_s{kDefaultTimeLimit_s};
    /// Decision k of an episode is seeded with a value derived from (seed, k).
    unsigned int seed{1};
    /// The episode's laser: planners that model a sensor (rh_nbv's sensor_range and sensor_fov_deg) get it, unless
    /// `parameters` sets them.
    LaserModel sensor;
};

/// The episode's GoalPlanner, answered by an ompl::base::Planner (the adapter between the core's episode and OMPL):
/// each decision is one OMPL query over an SE2StateSpace bounded by the map, with the robot's pose as start, a
/// FrontierGoal, and a MapValidityChecker; the next-best view is the last state of the solution path.
class OmplGoalPlanner : public GoalPlanner
{
public:
    /// Throws std::invalid_argument naming the planner or parameter when the configuration is not usable.
    explicit OmplGoalPlanner(const OmplPlannerConfig &config);
    ~OmplGoalPlanner() override;

    /// The planner's registry name.
    std::string name() const override { return config_.planner; }
    /// ExplorationComplete for the planner's exact "no frontier within reach", GaveUp for its give-up and for a start
    /// it refuses (the robot closer to a wall than the planner's clearance, with no place for it within the
    /// difference), Goal with the view, else NoGoal with OMPL's status as the message.
    GoalDecision nextGoal(const OccupancyMap &map, const Pose2 &robot) override;
    void observe(const OccupancyMap &map, const Pose2 &robot) override;
    void onGoalFailed(const Position &goal_m) override;
    /// True when the last goal was a view of a frontier (an exact solution) and the query's FrontierGoal no longer
    /// holds at `goal_m`: its frontier has been seen.
    bool goalLostItsReason(const OccupancyMap &map, const Position &goal_m) override;
    /// By the planner's own completion test (nbv_ompl::ExplorationPlanner::frontierReachableFrom), from the nearest
    /// place to `position_m` where the planner would start; false before the first decision on `map`.
    bool frontierReachableFrom(const OccupancyMap &map, const Position &position_m) override;
    /// Passed on to the planner's next queries (nbv_ompl::ExplorationPlanner::setTeammateGoals).
    void setTeammateGoals(const std::vector<Position> &goals_m, double radius_m) override;
    /// The planner's parameters with their values (defaults and the configured ones).
    const std::map<std::string, std::string> &parameterValues() const { return parameter_values_; }
    /// The planner of the last decision (for its tree, through getPlannerData).
    const ompl::base::PlannerPtr &planner() const { return planner_; }

private:
    void setUpFor(const OccupancyMap &map);
    /// Where the planner starts from for a robot at `robot_m`: there, or the nearest place it accepts next to it.
    Position plannerStart(const Position &robot_m) const;
    bool touchesObstacle(const Position &position_m) const;

    OmplPlannerConfig config_;
    std::map<std::string, std::string> parameter_values_;
    // The episode's map, shared without ownership: the episode outlives its decisions.
    std::shared_ptr<const OccupancyMap> map_;
    ompl::base::SpaceInformationPtr si_;
    double frontier_reach_m_{0.0};                       // FrontierGoal radius on the current map
    std::shared_ptr<nbv_ompl::FrontierGoal> last_goal_;  // the goal of the last query
    bool goal_at_frontier_{false};                       // its answer's view satisfied it
    ompl::base::PlannerPtr planner_;
    unsigned int decisions_{0};
    std::vector<Position> teammate_goals_m_;
    double teammate_radius_m_{0.0};
};

}  // namespace nbv
