#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <chrono>

#include "TestMaps.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/planners/OvershootRRT.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv::Position;
using nbv_ompl::OvershootRRT;
using Steer = OvershootRRT::Steer;

namespace
{
/// A 5 m x 3 m map at 0.05 m: free, with optional wall columns and unknown space from a column on.
struct Corridor
{
    std::shared_ptr<const nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
    std::shared_ptr<OvershootRRT> planner;
    ob::ProblemDefinitionPtr pdef;

    explicit Corridor(const std::vector<int> &wall_columns = {}, int unknown_from_column = 100)
    {
        std::vector<std::string> rows(60, std::string(100, '.'));
        for (auto &row : rows)
        {
            for (int column : wall_columns)
                row[column] = '#';
            for (int column = unknown_from_column; column < 100; ++column)
                row[column] = '?';
        }
        map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
        si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
        planner = std::make_shared<OvershootRRT>(si, map);
        pdef = std::make_shared<ob::ProblemDefinition>(si);
    }

    void setStart(const Position &start)
    {
        ob::ScopedState<ob::SE2StateSpace> state(si);
        state->setXY(start.x(), start.y());
        pdef->addStartState(state);
        pdef->setGoal(std::make_shared<nbv_ompl::FrontierGoal>(si, map));
        planner->setProblemDefinition(pdef);
        planner->setup();
    }

    /// Calls steerOvershoot from `near` towards `random`; returns the outcome and the new node's position.
    std::pair<Steer, Position> steer(const Position &near, const Position &random)
    {
        setStart(near);
        ob::ScopedState<ob::SE2StateSpace> from(si), to(si), out(si);
        from->setXY(near.x(), near.y());
        to->setXY(random.x(), random.y());
        const Steer outcome = planner->steerOvershoot(from.get(), to.get(), out.get());
        return {outcome, Position(out->getX(), out->getY())};
    }
};

std::vector<Position> treePositions(const OvershootRRT &planner)
{
    ob::PlannerData data(planner.getSpaceInformation());
    planner.getPlannerData(data);
    std::vector<Position> positions;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const auto *state = data.getVertex(i).getState()->as<ob::SE2StateSpace::StateType>();
        positions.emplace_back(state->getX(), state->getY());
    }
    return positions;
}

}  // namespace

TEST(OvershootRRT, DeclaresThePapersParametersWithTheirDefaults)
{
    Corridor corridor;
    ob::ParamSet &params = corridor.planner->params();
    EXPECT_DOUBLE_EQ(std::stod(params["range"].getValue()), 1.5);
    EXPECT_DOUBLE_EQ(std::stod(params["overshoot"].getValue()), 0.3);
    EXPECT_EQ(params["min_nodes"].getValue(), "15");
    EXPECT_DOUBLE_EQ(std::stod(params["lambda"].getValue()), 0.5);
    EXPECT_DOUBLE_EQ(std::stod(params["gamma"].getValue()), 4.0);
    EXPECT_DOUBLE_EQ(std::stod(params["gain_radius"].getValue()), 0.3);
    EXPECT_EQ(params["cell_weighting"].getValue(), "paper");
    for (const char *name : {"gain_samples", "max_iterations", "return_best_node"})
        EXPECT_TRUE(params.hasParam(name)) << name;
    EXPECT_FALSE(params["range"].getRangeSuggestion().empty());
}

TEST(OvershootRRT, SteerTakesTheSampleWhenItIsWithinEpsilon)
{
    Corridor corridor;
    const auto [outcome, node] = corridor.steer(Position(1.0, 1.5), Position(2.0, 1.6));
    EXPECT_EQ(outcome, Steer::Node);
    EXPECT_TRUE(node.isApprox(Position(2.0, 1.6)));
}

TEST(OvershootRRT, SteerStopsAtEpsilonAlongTheWayOtherwise)
{
    Corridor corridor;
    const auto [outcome, node] = corridor.steer(Position(1.0, 1.5), Position(4.0, 1.5));
    EXPECT_EQ(outcome, Steer::Node);
    EXPECT_TRUE(node.isApprox(Position(2.5, 1.5)));
}

TEST(OvershootRRT, SteerAddsNothingWhenTheCellAlphaAheadIsOccupied)
{
    Corridor corridor({26});  // a wall over x in [1.30, 1.35)
    const auto [outcome, node] = corridor.steer(Position(1.0, 1.5), Position(4.0, 1.5));
    EXPECT_EQ(outcome, Steer::Rejected);
}

TEST(OvershootRRT, SteerAddsNothingWhenTheWayToTheOvershootIsBlocked)
{
    Corridor corridor({49});  // a wall over x in [2.45, 2.50): x_new = 2.0 is clear, x_new + alpha = 2.3 is not
    const auto [outcome, node] = corridor.steer(Position(0.5, 1.5), Position(4.0, 1.5));
    EXPECT_EQ(outcome, Steer::Rejected);
    // Without the overshoot the same node is accepted.
    corridor.planner->setOvershoot(0.0);
    EXPECT_EQ(corridor.steer(Position(0.5, 1.5), Position(4.0, 1.5)).first, Steer::Node);
}

TEST(OvershootRRT, SteerEndsABranchAtUnknownSpaceAsAFrontierLeaf)
{
    {
        Corridor corridor({}, 48);  // unknown from x = 2.4 on: x_new = 2.0 is valid, its overshoot is not
        const auto [outcome, node] = corridor.steer(Position(0.5, 1.5), Position(2.3, 1.5));
        EXPECT_EQ(outcome, Steer::FrontierLeaf);
        EXPECT_TRUE(node.isApprox(Position(2.0, 1.5)));
    }
    {
        Corridor corridor({}, 38);  // unknown from x = 1.9 on: the leaf is the last valid state before it
        const auto [outcome, node] = corridor.steer(Position(0.5, 1.5), Position(1.85, 1.5));
        EXPECT_EQ(outcome, Steer::FrontierLeaf);
        EXPECT_LE(node.x(), 1.7 + 1e-9);
        EXPECT_GE(node.x(), 1.6);
        EXPECT_NEAR(node.y(), 1.5, 1e-9);
    }
}

TEST(OvershootRRT, TheNextBestViewIsKnownFreeAndCollisionFree)
{
    for (const bool best_node : {true, false})
    {
        Corridor corridor({}, 80);
        corridor.setStart(Position(0.5, 1.5));
        corridor.planner->setSeed(3);
        corridor.planner->setReturnBestNode(best_node);
        const ob::PlannerStatus status = corridor.planner->solve(ob::timedPlannerTerminationCondition(1.0));
        ASSERT_TRUE(status) << status.asString();
        const auto &path = static_cast<const og::PathGeometric &>(*corridor.pdef->getSolutionPath());
        if (!best_node)
        {
            EXPECT_EQ(path.getStateCount(), 2u);  // the root and the first node of the best branch
        }
        ASSERT_GE(path.getStateCount(), 2u);
        const auto *view = path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
        const nbv::FootprintChecker footprint(*corridor.map, 0.2);
        EXPECT_TRUE(footprint.isKnownFree(Position(view->getX(), view->getY())));
        EXPECT_FALSE(footprint.collidesWithOctree(Position(view->getX(), view->getY())));
        EXPECT_TRUE(path.check());
    }
}

TEST(OvershootRRT, PicksTheBestNodeAmongFrontierNodes)
{
    Corridor corridor({}, 80);  // unknown from x = 4 m on
    corridor.setStart(Position(0.5, 1.5));
    corridor.planner->setSeed(4);
    ASSERT_TRUE(corridor.planner->solve(ob::timedPlannerTerminationCondition(1.0)));
    const auto &path = static_cast<const og::PathGeometric &>(*corridor.pdef->getSolutionPath());
    EXPECT_TRUE(corridor.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
    EXPECT_FALSE(corridor.pdef->hasApproximateSolution());
}

TEST(OvershootRRT, AccumulatesTheGainAlongEachBranch)
{
    Corridor corridor({}, 80);
    corridor.setStart(Position(0.5, 1.5));
    corridor.planner->setSeed(5);
    ASSERT_TRUE(corridor.planner->solve(ob::timedPlannerTerminationCondition(1.0)));
    ob::PlannerData data(corridor.si);
    corridor.planner->getPlannerData(data);
    const auto objective =
        std::dynamic_pointer_cast<nbv_ompl::ExplorationGainObjective>(corridor.pdef->getOptimizationObjective());
    ASSERT_NE(objective, nullptr);
    std::size_t checked = 0;
    for (unsigned int parent = 0; parent < data.numVertices(); ++parent)
    {
        std::vector<unsigned int> children;
        data.getEdges(parent, children);
        for (unsigned int child : children)
        {
            ob::Cost child_gain, parent_gain(0.0);
            data.getEdgeWeight(parent, child, &child_gain);
            std::vector<unsigned int> grandparents;
            if (data.getIncomingEdges(parent, grandparents) == 1)
                data.getEdgeWeight(grandparents[0], parent, &parent_gain);
            const double expected = parent_gain.value() + objective->nodeGain(data.getVertex(parent).getState(),
                                                                              data.getVertex(child).getState());
            EXPECT_NEAR(child_gain.value(), expected, 1e-9);
            ++checked;
        }
    }
    EXPECT_GE(checked, 15u);  // at least N_max nodes
}

TEST(OvershootRRT, ScoresWithThePapersGainWhateverTheHostsObjective)
{
    // With no objective the planner scores with its own ExplorationGainObjective; with a host's path length it
    // must grow and choose the same tree, and report the solution's cost under the host's objective.
    const auto solve = [](bool host_objective)
    {
        Corridor corridor({}, 80);
        if (host_objective)
            corridor.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(corridor.si));
        corridor.setStart(Position(0.5, 1.5));
        corridor.planner->setSeed(6);
        EXPECT_TRUE(corridor.planner->solve(ob::timedPlannerTerminationCondition(1.0)));
        const auto &path = static_cast<const og::PathGeometric &>(*corridor.pdef->getSolutionPath());
        const auto objective = corridor.pdef->getOptimizationObjective();
        EXPECT_EQ(corridor.pdef->getSolutions().front().cost_.value(), path.cost(objective).value());
        const auto *view = path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
        return std::make_pair(treePositions(*corridor.planner), Position(view->getX(), view->getY()));
    };
    const auto own = solve(false);
    const auto host = solve(true);
    EXPECT_EQ(own.first, host.first);
    EXPECT_EQ(own.second, host.second);
}

TEST(OvershootRRT, ReturnsWithinItsTerminationCondition)
{
    Corridor corridor;
    corridor.setStart(Position(0.5, 1.5));
    corridor.planner->setMinNodes(1000);
    corridor.planner->setMaxIterations(100000);
    const auto start = std::chrono::steady_clock::now();
    corridor.planner->solve(ob::timedPlannerTerminationCondition(0.05));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(elapsed, 1.0);
}

TEST(OvershootRRT, TheSameSeedGivesTheSameTree)
{
    const auto grow = [](unsigned int seed)
    {
        Corridor corridor({}, 80);
        corridor.setStart(Position(0.5, 1.5));
        corridor.planner->setSeed(seed);
        corridor.planner->solve(ob::timedPlannerTerminationCondition(1.0));
        return treePositions(*corridor.planner);
    };
    const std::vector<Position> first = grow(9);
    const std::vector<Position> second = grow(9);
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t i = 0; i < first.size(); ++i)
        EXPECT_EQ(first[i], second[i]);
    EXPECT_NE(grow(10), first);
}

TEST(OvershootRRT, SaysExplorationIsCompleteWhenNoFrontierIsLeft)
{
    Corridor corridor({0, 99});
    corridor.setStart(Position(1.0, 1.5));
    corridor.planner->setMaxIterations(300);
    const ob::PlannerStatus status = corridor.planner->solve(ob::timedPlannerTerminationCondition(5.0));
    EXPECT_TRUE(OvershootRRT::isExplorationComplete(status)) << status.asString();
}

TEST(OvershootRRT, DoesNotClaimCompletionWhileAFrontierIsReachable)
{
    Corridor corridor({}, 95);  // a frontier 4.5 m away, far more than a handful of iterations can reach
    corridor.setStart(Position(0.5, 1.5));
    corridor.planner->setMaxIterations(3);
    const ob::PlannerStatus status = corridor.planner->solve(ob::timedPlannerTerminationCondition(1.0));
    EXPECT_FALSE(OvershootRRT::isExplorationComplete(status)) << status.asString();
}

namespace
{
ob::PlannerStatus solveFromTheRoom(const std::shared_ptr<const nbv::OccupancyMap> &map, bool lattice_fallback,
                                   og::PathGeometric *path_out)
{
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.24);
    auto planner = std::make_shared<OvershootRRT>(si, map);
    planner->setRange(0.1);
    planner->setOvershoot(2.0);
    planner->setMaxIterations(500);
    planner->setLatticeFallback(lattice_fallback);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE2StateSpace> start(si);
    start->setXY(0.5, 0.5);
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<nbv_ompl::FrontierGoal>(si, map));
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(5.0));
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.properties["lattice fallback BOOLEAN"], lattice_fallback && status ? "1" : "0");
    if (status && path_out != nullptr)
        *path_out = *pdef->getSolutionPath()->as<og::PathGeometric>();
    return status;
}

}  // namespace

TEST(OvershootRRT, FallsBackToALatticeRouteWhenItsTreeCannotLeaveTheStart)
{
    const auto map = std::make_shared<const nbv::OccupancyMap>(nbv_test::roomThatNoStraightLineLeaves());
    og::PathGeometric path(nbv_ompl::makeExplorationSpaceInformation(map, 0.24));
    const ob::PlannerStatus status = solveFromTheRoom(map, true, &path);
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
    ASSERT_GE(path.getStateCount(), 2u);
    EXPECT_TRUE(path.check()) << "every state valid and every motion checked";
    const auto *view = path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
    EXPECT_GT(view->getY(), 1.5) << "the view lies up the corridor, near the frontier";

    const ob::PlannerStatus literal = solveFromTheRoom(map, false, nullptr);
    EXPECT_EQ(literal, OvershootRRT::kPlannerGaveUp) << "Algorithm 1 as written gives up: " << literal.asString();
}
