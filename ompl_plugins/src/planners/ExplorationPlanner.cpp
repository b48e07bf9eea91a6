#include "nbv_ompl/planners/ExplorationPlanner.hpp"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "nbv/common/GridDisk.hpp"
#include "nbv/exploration/FrontierReachability.hpp"
#include "nbv/exploration/FrontierSearch.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"
#include "nbv_ompl/planners/LatticeRoute.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
}  // namespace

ExplorationPlanner::ExplorationPlanner(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                                       const std::string &name)
  : ob::Planner(si, name), map_(std::move(map)), statePosition_(si->getStateSpace())
{
    if (!map_)
        throw std::invalid_argument(name + ": the map must not be null");
    Planner::declareParam<bool>("keep_between_queries", this, &ExplorationPlanner::setKeepBetweenQueries,
                                &ExplorationPlanner::getKeepBetweenQueries, "0,1");
    addPlannerProgressProperty("best gain REAL", [this] { return std::to_string(best_score_.load()); });
    addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
    addPlannerProgressProperty("nodes INTEGER", [this] { return std::to_string(nodes_.load()); });
}

ExplorationPlanner::~ExplorationPlanner() = default;

void ExplorationPlanner::setTeammateGoals(std::vector<nbv::Position> goals_m, double radius_m)
{
    teammate_goals_m_ = std::move(goals_m);
    teammate_radius_m_ = radius_m > 0.0 && std::isfinite(radius_m) ? radius_m : 0.0;
    teammate_paths_revision_.reset();
}

double ExplorationPlanner::teammateOverlap(const nbv::Position &position_m) const
{
    if (teammate_goals_m_.empty() || teammate_radius_m_ <= 0.0)
        return 0.0;
    if (teammate_paths_revision_ != map_->revision())
    {
        teammate_paths_.measure(*map_, teammate_goals_m_, teammate_radius_m_);
        teammate_paths_revision_ = map_->revision();
    }
    return teammate_paths_.overlap(position_m);
}

double ExplorationPlanner::teammatePathLength(const nbv::Position &position_m) const
{
    const double overlap = teammateOverlap(position_m);
    return overlap > 0.0 ? teammate_radius_m_ * (1.0 - overlap) : std::numeric_limits<double>::infinity();
}

void ExplorationPlanner::clear()
{
    Planner::clear();
    start_ = nullptr;
    goal_ = nullptr;
    exploration_complete_ = false;
    used_lattice_fallback_ = false;
    give_up_reason_.clear();
    frontier_cells_.reset();
    count_frontier_cells_ = false;
    path_cost_.reset();
    reportProgress(0.0, 0, 0);
}

void ExplorationPlanner::reportProgress(double best_score, unsigned int iterations, std::size_t nodes)
{
    best_score_ = best_score;
    iterations_ = iterations;
    nodes_ = nodes;
}

void ExplorationPlanner::getPlannerData(ob::PlannerData &data) const
{
    Planner::getPlannerData(data);
    data.properties["best gain REAL"] = std::to_string(best_score_.load());
    data.properties["iterations INTEGER"] = std::to_string(iterations_.load());
    data.properties["nodes INTEGER"] = std::to_string(nodes_.load());
    // Counted when first asked for, not in solve(): a whole-map scan that no decision needs.
    if (count_frontier_cells_)
    {
        frontier_cells_ = map_->frontierCellCount();
        count_frontier_cells_ = false;
    }
    data.properties["frontier cells INTEGER"] = std::to_string(frontier_cells_.value_or(0));
    data.properties["exploration complete BOOLEAN"] = exploration_complete_ ? "1" : "0";
    data.properties["lattice fallback BOOLEAN"] = used_lattice_fallback_ ? "1" : "0";
    if (path_cost_)
        data.properties["path cost REAL"] = std::to_string(*path_cost_);
}

ob::PlannerStatus ExplorationPlanner::answerWithoutView(const std::string &reason)
{
    if (goal_->isSatisfied(start_))
    {
        OMPL_INFORM("%s: the start lies at a frontier and no valid motion leads to another view", getName().c_str());
        return publish(og::PathGeometric(si_, start_), 0.0);
    }
    return giveUp(reason);
}

ob::PlannerStatus ExplorationPlanner::giveUp(const std::string &reason)
{
    OMPL_INFORM("%s: %s", getName().c_str(), reason.c_str());
    give_up_reason_ = reason;
    return ob::PlannerStatus(kPlannerGaveUp);
}

std::optional<ob::PlannerStatus> ExplorationPlanner::beginQuery()
{
    if (!pdef_)
        throw ompl::Exception(getName() + ": there is no problem definition");
    exploration_complete_ = false;
    used_lattice_fallback_ = false;
    give_up_reason_.clear();
    frontier_cells_.reset();
    count_frontier_cells_ = false;
    path_cost_.reset();
    reportProgress(0.0, 0, 0);
    if (!pdef_->getGoal())
        pdef_->setGoal(std::make_shared<FrontierGoal>(si_, map_));
    goal_ = dynamic_cast<const FrontierGoal *>(pdef_->getGoal().get());
    if (goal_ == nullptr)
    {
        OMPL_ERROR(
            "%s: the goal must be an nbv_ompl::FrontierGoal: an exploration planner looks for the edge of "
            "known space, not for a given state",
            getName().c_str());
        return ob::PlannerStatus(ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    }
    forgetWhatTheMapTaught();
    if (const std::optional<ob::PlannerStatus> refused = checkStart())
        return refused;
    checkValidity();

    count_frontier_cells_ = true;
    if (!frontierReachable())
    {
        exploration_complete_ = true;
        OMPL_INFORM("%s: no frontier within reach: exploration complete", getName().c_str());
        return ob::PlannerStatus(kExplorationComplete);
    }
    return std::nullopt;
}

void ExplorationPlanner::forgetWhatTheMapTaught()
{
    // What the footprint tests and the route searches kept from the query before holds while the map is the same,
    // but a query that found it would cost less than one from scratch: every query starts from scratch.
    if (const auto *checker = dynamic_cast<const MapValidityChecker *>(si_->getStateValidityChecker().get()))
        checker->footprint().forgetVerdicts();
    if (route_)
        route_->forgetMap();
}

std::optional<ob::PlannerStatus> ExplorationPlanner::checkStart()
{
    if (pdef_->getStartStateCount() == 0)
    {
        OMPL_ERROR("%s: there is no start state", getName().c_str());
        return ob::PlannerStatus(ob::PlannerStatus::INVALID_START);
    }
    start_ = pdef_->getStartState(0);
    const nbv::Position start = statePosition_.position(start_);
    if (!si_->satisfiesBounds(start_))
    {
        OMPL_ERROR("%s: the start (%g, %g) lies outside the state space's bounds", getName().c_str(), start.x(),
                   start.y());
        return ob::PlannerStatus(ob::PlannerStatus::INVALID_START);
    }
    if (touchesKnownObstacle(start_))
    {
        OMPL_ERROR("%s: the start (%g, %g) is in collision with a known obstacle (or the edge of the map)",
                   getName().c_str(), start.x(), start.y());
        return ob::PlannerStatus(ob::PlannerStatus::INVALID_START);
    }
    return std::nullopt;
}

bool ExplorationPlanner::touchesKnownObstacle(const ob::State *state) const
{
    if (si_->isValid(state))
        return false;
    if (const auto *checker = dynamic_cast<const MapValidityChecker *>(si_->getStateValidityChecker().get()))
        return checker->touchesKnownObstacle(state);
    return true;  // the host's checker refuses the start, and only it knows why
}

bool ExplorationPlanner::frontierReachable() const
{
    // A flood fill from the start over the cells where the footprint may stand (4-connected), stopping at the
    // first cell where a state would satisfy the goal: the exact answer a sampling planner cannot give. It is not
    // cut short by the termination condition, so that completion never depends on the budget. It is breadth first,
    // so it stops at the nearest frontier; only a map with no reachable frontier is flooded whole.
    return frontierReachableFrom(statePosition_.position(start_));
}

bool ExplorationPlanner::frontierReachableFrom(const nbv::Position &start_m) const
{
    const auto *checker = dynamic_cast<const MapValidityChecker *>(si_->getStateValidityChecker().get());
    if (checker != nullptr)
        return nbv::isFrontierReachable(checker->footprint(), start_m, goal_->radius(), goal_->minCells());
    ob::State *probe = si_->allocState();
    const bool reachable = nbv::isFrontierReachable(*map_, start_m, goal_->radius(), goal_->minCells(),
                                                    [&](const nbv::Position &center_m)
                                                    {
                                                        statePosition_.set(probe, center_m);
                                                        return si_->isValid(probe);
                                                    });
    si_->freeState(probe);
    return reachable;
}

std::optional<og::PathGeometric> ExplorationPlanner::routeToView(
    const std::vector<nbv::Index> &frontier_cells, const nbv::Position &aim_m,
    const std::function<bool(const nbv::Position &)> &allowed, const ob::PlannerTerminationCondition &ptc)
{
    const nbv::GridGeometry &grid = map_->geometry();
    if (!route_)
        route_ = std::make_unique<LatticeRoute>(si_, *map_);
    // Where the views may lie: within the goal's radius of the aim first (as a frontier explorer drives to the
    // middle of its frontier), then of any of the frontier's cells; roomy views before the others.
    const auto near = [&](const std::vector<nbv::Index> &cells)
    {
        std::unordered_set<std::size_t> near_cells;
        for (const nbv::Index &frontier : cells)
            nbv::forEachCellInDisk(grid, grid.centerOf(frontier), goal_->radius(),
                                   [&](const nbv::Index &cell)
                                   {
                                       if (grid.contains(cell))
                                           near_cells.insert(grid.linear(cell));
                                       return true;
                                   });
        return near_cells;
    };
    std::vector<std::unordered_set<std::size_t>> regions{near({grid.indexOf(aim_m)})};
    if (frontier_cells.size() > 1)
        regions.push_back(near(frontier_cells));

    ob::State *probe = si_->allocState();
    std::optional<og::PathGeometric> route = std::nullopt;
    for (const auto &region : regions)
        for (const bool roomy : {true, false})
        {
            const auto is_view = [&](const nbv::Index &cell)
            {
                if (region.count(grid.linear(cell)) == 0 || !allowed(grid.centerOf(cell)) ||
                    (roomy && !route_->isRoomy(cell)))
                    return false;
                statePosition_.set(probe, grid.centerOf(cell));
                return goal_->isSatisfied(probe);
            };
            if (!someViewReachable(region, is_view))
                continue;
            route = route_->route(startState(), aim_m, goal_->radius(), is_view, ptc);
            if (route || route_->stopped())
            {
                si_->freeState(probe);
                return route;
            }
        }
    si_->freeState(probe);
    return route;
}

std::optional<og::PathGeometric> ExplorationPlanner::routeToNearestFrontier(
    const std::function<bool(const nbv::Position &)> &allowed, const ob::PlannerTerminationCondition &ptc)
{
    for (const nbv::Frontier &frontier : nbv::searchFrontiers(*map_, statePosition_.position(start_)))
    {
        std::optional<og::PathGeometric> route = routeToView(frontier.cells, frontier.middle_m, allowed, ptc);
        if (route || routeStopped())
            return route;
    }
    return std::nullopt;
}

ob::PlannerStatus ExplorationPlanner::answerByLatticeFallback(const std::string &reason,
                                                              const std::function<bool(const nbv::Position &)> &allowed,
                                                              const ob::PlannerTerminationCondition &ptc)
{
    std::optional<og::PathGeometric> route = routeToNearestFrontier(allowed, ptc);
    if (routeStopped())
        return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
    if (!route)
        return answerWithoutView(reason + ", and no view of a frontier can be reached on the lattice of cell centres");
    OMPL_INFORM("%s: %s; the view of the nearest frontier by a lattice route instead", getName().c_str(),
                reason.c_str());
    used_lattice_fallback_ = true;
    return publish(*route, 0.0);
}

bool ExplorationPlanner::someViewReachable(const std::unordered_set<std::size_t> &region,
                                           const std::function<bool(const nbv::Index &)> &is_view) const
{
    // A search for a view no route reaches would settle every reachable cell again: on a large map that costs more
    // than the rest of the decision.
    if (!route_->knowsReach(startState()))
        return true;
    const nbv::GridGeometry &grid = map_->geometry();
    return std::any_of(region.begin(), region.end(),
                       [&](std::size_t cell) { return route_->reaches(cell) && is_view(grid.indexOfLinear(cell)); });
}

bool ExplorationPlanner::routeStopped() const
{
    return route_ && route_->stopped();
}

og::PathGeometric ExplorationPlanner::checkedPrefix(const og::PathGeometric &path) const
{
    og::PathGeometric prefix(si_, path.getState(0));
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
    {
        if (!si_->isValid(path.getState(i)) || !si_->checkMotion(path.getState(i - 1), path.getState(i)))
        {
            OMPL_WARN("%s: motion %zu of %zu of the answer is not valid; the path ends before it", getName().c_str(), i,
                      path.getStateCount() - 1);
            break;
        }
        prefix.append(path.getState(i));
    }
    return prefix;
}

ob::PlannerStatus ExplorationPlanner::publish(const og::PathGeometric &path, double score)
{
    auto checked = std::make_shared<og::PathGeometric>(checkedPrefix(path));
    const ob::State *last = checked->getState(checked->getStateCount() - 1);
    double difference = 0.0;
    const bool exact = pdef_->getGoal()->isSatisfied(last, &difference);
    ob::PlannerSolution solution(checked);
    solution.setPlannerName(getName());
    if (!exact)
        solution.setApproximate(difference);
    if (pdef_->hasOptimizationObjective())
    {
        const ob::OptimizationObjectivePtr &objective = pdef_->getOptimizationObjective();
        const ob::Cost cost = checked->cost(objective);
        solution.setOptimized(objective, cost, objective->isSatisfied(cost));
        path_cost_ = cost.value();
    }
    pdef_->addSolutionPath(solution);
    best_score_ = score;
    return ob::PlannerStatus(true, !exact);
}

}  // namespace nbv_ompl
