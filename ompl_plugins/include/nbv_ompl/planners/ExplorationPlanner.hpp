#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/StatePosition.hpp"
#include "nbv_ompl/planners/ParameterRange.hpp"

namespace nbv_ompl
{
/// What the exploration planners share: the map they explore, a generator that can be seeded for reproducible
/// decisions, and how they say that exploration is over.
///
/// An exploration query is an ordinary OMPL query: the start state is the robot's pose, the goal a FrontierGoal,
/// and the solution path runs from the start to the chosen next-best view (the path's last state). When nothing
/// reachable is left to explore, solve() returns kExplorationComplete.
class ExplorationPlanner : public ompl::base::Planner
{
public:
    /// No state satisfies the goal: OMPL's INVALID_GOAL, read by the episode as "exploration complete".
    static constexpr ompl::base::PlannerStatus::StatusType kExplorationComplete =
        ompl::base::PlannerStatus::INVALID_GOAL;
    /// True when `status` says exploration is complete.
    static bool isExplorationComplete(const ompl::base::PlannerStatus &status)
    {
        return status == kExplorationComplete;
    }

    /// A planner called `name` over `si` that explores `map` (the map `si`'s validity checker uses). Throws
    /// std::invalid_argument when `si`'s state space is not one StatePosition reads.
    ExplorationPlanner(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                       const std::string &name);

    /// Told when the robot could not reach a goal this planner chose (navigation found no path, or made no progress),
    /// so that a planner may avoid it; the default ignores it.
    virtual void reportFailedGoal(const nbv::Position & /*goal_m*/) {}

    /// Called between queries (every control step of an episode) with the robot's position, for planners that work
    /// in the background while the robot moves; the default does nothing.
    virtual void update(const nbv::Position & /*robot_m*/) {}

    /// Seeds this planner's random number generator; the same seed, map and start give the same answer.
    void setSeed(std::uint_fast32_t seed) { rng_.setLocalSeed(seed); }
    /// The map being explored.
    const nbv::OccupancyMap &map() const { return *map_; }

protected:
    /// Gives the problem a FrontierGoal when it has no goal (an exploration query needs none from the user), then
    /// runs OMPL's checkValidity(). Returns the goal.
    ompl::base::GoalPtr prepareQuery();
    using ompl::base::Planner::declareParam;
    /// Declares the numeric OMPL parameter `range.name` with `range.text()` as its range suggestion, so the range is
    /// written once; `setter` must check its value with `range.require()`, which also guards direct C++ calls.
    template <typename T, typename PlannerType, typename SetterType, typename GetterType>
    void declareParam(const ParameterRange<T> &range, PlannerType *planner, const SetterType &setter,
                      const GetterType &getter)
    {
        Planner::declareParam<T>(range.name, planner, setter, getter, range.text());
    }

    std::shared_ptr<const nbv::OccupancyMap> map_;  ///< the map being explored
    StatePosition statePosition_;                   ///< reads positions from states of the space
    ompl::RNG rng_;                                 ///< this planner's generator (setSeed())
};

}  // namespace nbv_ompl
