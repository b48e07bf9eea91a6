#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "nbv/exploration/TeammateGoals.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/StatePosition.hpp"
#include "nbv_ompl/planners/ParameterRange.hpp"

namespace nbv_ompl
{
class FrontierGoal;
class LatticeRoute;

/// What the exploration planners share: the map they explore, a generator that can be seeded for reproducible
/// decisions, and one contract with the host.
///
/// An exploration query is an ordinary OMPL query: the start state is the robot's pose, the goal a FrontierGoal
/// (one is made when the problem has no goal), and the solution path runs from the start to the chosen next-best
/// view (the path's last state). Whatever the planner, solve() answers:
/// - `INVALID_START` when there is no start, it lies outside the space's bounds, or its footprint touches a known
///   obstacle (a start whose footprint only touches unknown space is allowed: it is where a robot at the edge of
///   its map stands);
/// - `UNRECOGNIZED_GOAL_TYPE` when the goal is not a FrontierGoal;
/// - kExplorationComplete (`INVALID_GOAL`) when no frontier can be reached from the start. This is decided first,
///   by a flood fill over the map, whatever the budget; explorationComplete() and the planner data property
///   `exploration complete BOOLEAN` say the same;
/// - `EXACT_SOLUTION` when the path's last state satisfies the goal (a one-state path when the start already does
///   and no valid motion leads away from it), `APPROXIMATE_SOLUTION` (with the distance to the goal as the
///   solution's difference) when the planner's answer stops short of it, as RH-NBV's receding horizon step does;
/// - kPlannerGaveUp (`ABORT`, which OMPL 1.5's PlannerStatus::asString() prints as "Unknown status") when
///   frontiers are within reach but the planner's own rules leave none it will go to;
/// - `TIMEOUT` when the termination condition stopped the planner before it had an answer.
///
/// Every state of a returned path after the start is valid and every motion passes SpaceInformation::checkMotion:
/// the path is checked before it is published and cut at the first motion that fails.
class ExplorationPlanner : public ompl::base::Planner
{
public:
    /// No reachable state satisfies the goal: OMPL's INVALID_GOAL, read as "exploration complete".
    static constexpr ompl::base::PlannerStatus::StatusType kExplorationComplete =
        ompl::base::PlannerStatus::INVALID_GOAL;
    /// Frontiers are within reach, but the planner's own rules leave none it will go to (every one blacklisted or too
    /// small, RH-NBV's cutoff without gain, the iteration cap without a view): OMPL's ABORT, "no solution for some
    /// other reason". It does not mean that exploration is complete.
    static constexpr ompl::base::PlannerStatus::StatusType kPlannerGaveUp = ompl::base::PlannerStatus::ABORT;
    /// True when `status` says exploration is complete.
    static bool isExplorationComplete(const ompl::base::PlannerStatus &status)
    {
        return status == kExplorationComplete;
    }

    /// A planner called `name` over `si` that explores `map` (the map `si`'s validity checker uses). Throws
    /// std::invalid_argument when `si`'s state space is not one StatePosition reads.
    ExplorationPlanner(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                       const std::string &name);
    ~ExplorationPlanner() override;

    /// Told when the robot could not reach a goal this planner chose (navigation found no path, or made no progress),
    /// so that a planner may avoid it; the default ignores it.
    virtual void reportFailedGoal(const nbv::Position & /*goal_m*/) {}

    /// The completion test of the last query (a frontier within reach: see the class description) asked from
    /// `start_m` instead of the query's start; valid once a query got past its start and goal checks.
    bool frontierReachableFrom(const nbv::Position &start_m) const;
    /// Why the last query ended with kPlannerGaveUp, in the planner's words; empty when it ended otherwise.
    const std::string &giveUpReason() const { return give_up_reason_; }

    /// Called between queries (every control step of an episode) with the robot's position, for planners that work
    /// in the background while the robot moves; the default does nothing.
    virtual void update(const nbv::Position & /*robot_m*/) {}

    /// Seeds this planner's random number generator; the same seed, map and start give the same answer.
    void setSeed(std::uint_fast32_t seed) { rng_.setLocalSeed(seed); }
    /// The map being explored.
    const nbv::OccupancyMap &map() const { return *map_; }

    /// Where the robot's teammates are headed, for the queries from now on: each planner values a view within
    /// `radius_m` of path of one of `goals_m` less, by teammateOverlap() (the utility reduction of Burgard et al.,
    /// T-RO 2005; nbv::TeammateGoals). None (the default): a robot alone, or an uncoordinated one. Kept across
    /// clear(): it is the host's setting.
    void setTeammateGoals(std::vector<nbv::Position> goals_m, double radius_m);
    /// The share of a view from `position_m` that a teammate at its goal would see too, on the map as it is: 1 at a
    /// teammate's goal, falling linearly with the path to 0 at the radius (0 with no teammate goal).
    double teammateOverlap(const nbv::Position &position_m) const;
    /// The path (m) from the nearest teammate's goal to `position_m`: +infinity beyond the radius or with no goal.
    double teammatePathLength(const nbv::Position &position_m) const;
    /// teammateOverlap() as a detour (m): the radius at a teammate's goal, for planners that rank views by distance.
    double teammateDetour(const nbv::Position &position_m) const
    {
        return teammate_radius_m_ * teammateOverlap(position_m);
    }

    /// True when the last solve() found no frontier within reach of its start.
    bool explorationComplete() const { return exploration_complete_; }

    ///@{
    /// When set, clear() keeps what a planner learns across the decisions of one exploration run (RH-NBV's kept
    /// branch, the RRT frontier detectors and their points, the goals navigation gave up on); the episode sets it.
    /// Cleared (the default), clear() returns the planner to its fresh state, so that runs of
    /// ompl::tools::Benchmark are independent samples.
    void setKeepBetweenQueries(bool keep) { keep_between_queries_ = keep; }
    bool getKeepBetweenQueries() const { return keep_between_queries_; }
    ///@}

    /// Forgets the last query's results; derived planners forget their own state too.
    void clear() override;
    /// The results of the last solve() as planner data properties, which ompl::tools::Benchmark stores with each run:
    /// `best gain REAL` (the score of the chosen view in the planner's own terms), `iterations INTEGER`,
    /// `nodes INTEGER`, `frontier cells INTEGER` (of the map when first asked after the query: the map of the query
    /// unless the host changed it in between), `exploration complete BOOLEAN`, `lattice fallback BOOLEAN` (the answer
    /// came from answerByLatticeFallback()), and
    /// `path cost REAL` (the answer's cost under the problem's optimization objective, when it has one).
    void getPlannerData(ompl::base::PlannerData &data) const override;

protected:
    /// What every query starts with: the default goal, the start and goal checks, and the reachability test (see
    /// the class description). Returns the status to end the query with, or nothing when the planner should plan.
    std::optional<ompl::base::PlannerStatus> beginQuery();
    /// The query's start state (valid after beginQuery() let the planner plan).
    const ompl::base::State *startState() const { return start_; }
    /// The query's goal (valid after beginQuery() let the planner plan).
    const FrontierGoal &frontierGoal() const { return *goal_; }
    /// Publishes `path` as the query's solution after checking it (see the class description) and returns the
    /// status it earns; `score` becomes the `best gain` property.
    ompl::base::PlannerStatus publish(const ompl::geometric::PathGeometric &path, double score);
    /// The route through the space's valid states (LatticeRoute) from the start to a view of a frontier: a cell
    /// centre where a state satisfies the goal and `allowed` accepts the position, within the goal's radius of
    /// `aim_m` if one can be reached, else of one of `frontier_cells`. A roomy view (LatticeRoute::isRoomy), which a
    /// navigator that keeps a margin from walls can reach, is preferred. Nothing when no view can be reached or `ptc`
    /// stopped the search (routeStopped() says which).
    std::optional<ompl::geometric::PathGeometric> routeToView(const std::vector<nbv::Index> &frontier_cells,
                                                              const nbv::Position &aim_m,
                                                              const std::function<bool(const nbv::Position &)> &allowed,
                                                              const ompl::base::PlannerTerminationCondition &ptc);
    /// The route (routeToView()) to a view `allowed` accepts of the first frontier that has one, in the order
    /// nbv::searchFrontiers meets them from the start: the nearest through known free space first. Nothing when no
    /// frontier has such a view or `ptc` stopped the search (routeStopped() says which).
    std::optional<ompl::geometric::PathGeometric> routeToNearestFrontier(
        const std::function<bool(const nbv::Position &)> &allowed, const ompl::base::PlannerTerminationCondition &ptc);
    /// The lattice fallback of a planner whose own search found no view though a frontier is within reach: the
    /// route to the nearest frontier's view (routeToNearestFrontier()), published, and marked in the planner data
    /// (`lattice fallback BOOLEAN`); `TIMEOUT` when `ptc` stopped it; else answerWithoutView(reason).
    ompl::base::PlannerStatus answerByLatticeFallback(const std::string &reason,
                                                      const std::function<bool(const nbv::Position &)> &allowed,
                                                      const ompl::base::PlannerTerminationCondition &ptc);
    /// True when the termination condition stopped the last routeToView().
    bool routeStopped() const;
    /// What a planner that found no view answers: when the start itself satisfies the goal, the one-state exact
    /// solution (the robot already stands at a frontier, typically with its footprint on unknown space it cannot
    /// leave by a valid motion, and looking around is the answer); otherwise kPlannerGaveUp, with `reason` logged.
    ompl::base::PlannerStatus answerWithoutView(const std::string &reason);
    /// Ends the query with kPlannerGaveUp: logs `reason` and keeps it for giveUpReason().
    ompl::base::PlannerStatus giveUp(const std::string &reason);
    /// Progress, read by ompl::tools::Benchmark while the planner runs.
    void reportProgress(double best_score, unsigned int iterations, std::size_t nodes);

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

private:
    void forgetWhatTheMapTaught();
    std::optional<ompl::base::PlannerStatus> checkStart();
    bool touchesKnownObstacle(const ompl::base::State *state) const;
    bool frontierReachable() const;
    bool someViewReachable(const std::unordered_set<std::size_t> &region,
                           const std::function<bool(const nbv::Index &)> &is_view) const;
    ompl::geometric::PathGeometric checkedPrefix(const ompl::geometric::PathGeometric &path) const;

    std::unique_ptr<LatticeRoute> route_;
    std::vector<nbv::Position> teammate_goals_m_;
    double teammate_radius_m_{0.0};
    // The paths from the teammates' goals, measured on the map of `teammate_paths_revision_`.
    mutable nbv::TeammateGoals teammate_paths_;
    mutable std::optional<std::uint64_t> teammate_paths_revision_;
    const ompl::base::State *start_{nullptr};
    const FrontierGoal *goal_{nullptr};
    bool keep_between_queries_{false};
    bool exploration_complete_{false};
    bool used_lattice_fallback_{false};  // the last answer came from answerByLatticeFallback()
    std::string give_up_reason_;         // of the last query, when it gave up
    // The frontier cells of the map, counted by the first getPlannerData() after a query that got past its checks.
    mutable std::optional<std::size_t> frontier_cells_;
    mutable bool count_frontier_cells_{false};
    std::optional<double> path_cost_;  // of the last answer, under the problem's objective
    std::atomic<double> best_score_{0.0};
    std::atomic<unsigned int> iterations_{0};
    std::atomic<std::size_t> nodes_{0};
};

}  // namespace nbv_ompl
