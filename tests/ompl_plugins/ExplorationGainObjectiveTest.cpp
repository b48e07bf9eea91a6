#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "TestMaps.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/MotionCurve.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv::Position;
using nbv_ompl::CellWeighting;
using nbv_ompl::ExplorationGainObjective;
using nbv_ompl::ExplorationSpaceType;

namespace
{
/// Left third unknown, middle third free, right third occupied; each 1 m x 1 m at 0.05 m.
std::shared_ptr<const nbv::OccupancyMap> threePatches()
{
    std::vector<std::string> rows(20, std::string(20, '?') + std::string(20, '.') + std::string(20, '#'));
    return std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
}

/// A 3 m x 2 m free room at 0.05 m with a wall from the floor to y = 1 m at x = 1.5 m and an unknown corner at the
/// top right (x >= 2.25 m, y >= 1.5 m): the way from the left half to the right half goes over the wall.
std::shared_ptr<const nbv::OccupancyMap> roomWithWall()
{
    std::vector<std::string> rows(40, std::string(60, '.'));  // rows[0] is the top row
    for (int row = 20; row < 40; ++row)
        rows[row][29] = rows[row][30] = '#';
    for (int row = 0; row < 10; ++row)
        for (int column = 45; column < 60; ++column)
            rows[row][column] = '?';
    return std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
}

double weight(double gamma, double p)
{
    return std::exp(-gamma * (1.0 - 2.0 * p));
}

void setPose(ob::State *state, double x, double y, double yaw = 0.0)
{
    auto *se2 = state->as<ob::SE2StateSpace::StateType>();
    se2->setXY(x, y);
    se2->setYaw(yaw);
}

/// `a` and `b` agree to `relative` of their size.
void expectRelativelyNear(double a, double b, double relative = 1e-9)
{
    EXPECT_NEAR(a, b, relative * std::max(std::abs(a), std::abs(b)));
}

/// A path through the three patches: unknown, free, along the occupied edge and back.
og::PathGeometric pathThroughThePatches(const ob::SpaceInformationPtr &si)
{
    og::PathGeometric path(si);
    ob::ScopedState<ob::SE2StateSpace> state(si);
    const double corners[5][2] = {{0.3, 0.3}, {0.9, 0.62}, {1.55, 0.4}, {2.1, 0.77}, {1.2, 0.85}};
    for (const auto &corner : corners)
    {
        setPose(state.get(), corner[0], corner[1]);
        path.append(state.get());
    }
    return path;
}

/// The point `distance_m` along a sequence of curve pieces.
Position pointAlong(const std::vector<nbv_ompl::CurvePiece> &pieces, double distance_m)
{
    for (const nbv_ompl::CurvePiece &piece : pieces)
    {
        if (distance_m <= std::abs(piece.length_m))
            return piece.pointAt(distance_m);
        distance_m -= std::abs(piece.length_m);
    }
    return pieces.empty() ? Position::Zero() : pieces.back().end();
}

double lengthOf(const std::vector<nbv_ompl::CurvePiece> &pieces)
{
    double length = 0.0;
    for (const nbv_ompl::CurvePiece &piece : pieces)
        length += std::abs(piece.length_m);
    return length;
}

/// True when the curves from `from` to `middle` and on to `to` together are the curve from `from` to `to`.
bool halvesFollowTheWhole(const nbv_ompl::MotionCurve &curve, const ob::State *from, const ob::State *middle,
                          const ob::State *to)
{
    const auto whole = curve.pieces(from, to);
    const auto first = curve.pieces(from, middle);
    const auto second = curve.pieces(middle, to);
    const double split = lengthOf(first);
    if (std::abs(split + lengthOf(second) - lengthOf(whole)) > 1e-6)
        return false;
    for (double fraction : {0.1, 0.3, 0.5, 0.7, 0.9})
    {
        const double along = fraction * lengthOf(whole);
        const Position on_halves = along <= split ? pointAlong(first, along) : pointAlong(second, along - split);
        if ((on_halves - pointAlong(whole, along)).norm() > 1e-6)
            return false;
    }
    return true;
}

/// Sets OMPL's seed for the generators made from now on. OMPL warns when generators exist already, because the
/// order they are made in then matters; within one test that order is the same on every run, so runs repeat.
void seedOmpl(std::uint_fast32_t seed)
{
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(level);
}

/// A planning problem over roomWithWall(): from the left half to the right half, minimising the objective.
struct WallProblem
{
    std::shared_ptr<const nbv::OccupancyMap> map = roomWithWall();
    ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    std::shared_ptr<ExplorationGainObjective> objective;
    ob::ProblemDefinitionPtr pdef = std::make_shared<ob::ProblemDefinition>(si);

    WallProblem()
    {
        ExplorationGainObjective::Params params;
        params.samples = 8;  // a cheaper gain keeps the planners' many cost queries fast
        objective = std::make_shared<ExplorationGainObjective>(si, map, params);
        ob::ScopedState<ob::SE2StateSpace> start(si), goal(si);
        setPose(start.get(), 0.5, 0.5);
        setPose(goal.get(), 2.5, 0.5);
        pdef->setStartAndGoalStates(start, goal);
        pdef->setOptimizationObjective(objective);
    }
};

/// A bound on the iterations (deterministic for a single-threaded planner) with a time limit as a safety net.
ob::PlannerTerminationCondition iterationsOrSeconds(unsigned int iterations, double seconds)
{
    auto count = std::make_shared<unsigned int>(0);
    return ob::plannerOrTerminationCondition(
        ob::PlannerTerminationCondition([count, iterations] { return ++*count > iterations; }),
        ob::timedPlannerTerminationCondition(seconds));
}

/// Solves WallProblem with several seeds: an exact, valid solution each time whose cost is finite, positive,
/// within its bounds and unchanged by interpolation.
void expectSafeSolutions(const std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &)> &make_planner,
                         const std::function<ob::PlannerTerminationCondition()> &termination)
{
    for (std::uint_fast32_t seed : {1u, 2u, 3u})
    {
        seedOmpl(seed);
        WallProblem problem;
        const ob::PlannerPtr planner = make_planner(problem.si);
        planner->setProblemDefinition(problem.pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(termination()), ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
        auto &path = static_cast<og::PathGeometric &>(*problem.pdef->getSolutionPath());
        EXPECT_TRUE(path.check()) << "seed " << seed;
        const double cost = path.cost(problem.objective).value();
        EXPECT_TRUE(std::isfinite(cost));
        // Over the wall: the path is longer than the 2 m between start and goal, and a metre costs less than 1.
        EXPECT_GT(cost, problem.objective->minWeightPerMetre() * 2.0);
        EXPECT_LT(cost, path.length());
        path.interpolate(300);
        expectRelativelyNear(path.cost(problem.objective).value(), cost);
    }
}

}  // namespace

TEST(ExplorationGainObjective, GainOfUniformPatchesEqualsTheFormula)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    const unsigned int n = objective.params().samples;
    const double p_free = map->probability(nbv::Index(30, 10));
    const double p_occupied = map->probability(nbv::Index(50, 10));
    EXPECT_NEAR(p_free, 0.1192, 1e-4);
    EXPECT_NEAR(p_occupied, 0.971, 1e-4);
    EXPECT_NEAR(objective.cellGain(Position(0.5, 0.5)), n * 1.0, 1e-9);
    EXPECT_NEAR(objective.cellGain(Position(1.5, 0.5)), n * weight(4.0, p_free), 1e-9);
    EXPECT_NEAR(objective.cellGain(Position(2.5, 0.5)), n * weight(4.0, p_occupied), 1e-6);
    // As written, an occupied cell weighs about 43, an unknown one 1 and a free one about 0.05.
    EXPECT_NEAR(weight(4.0, p_occupied), 43.4, 0.2);
    EXPECT_NEAR(weight(4.0, p_free), 0.0476, 1e-3);
}

TEST(ExplorationGainObjective, UnknownPeakVariantFavoursUnknownCells)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    ExplorationGainObjective::Params params;
    params.weighting = CellWeighting::UnknownPeak;
    const ExplorationGainObjective objective(si, map, params);
    const double unknown = objective.cellGain(Position(0.5, 0.5));
    EXPECT_GT(unknown, 10.0 * objective.cellGain(Position(1.5, 0.5)));
    EXPECT_GT(unknown, 10.0 * objective.cellGain(Position(2.5, 0.5)));
    EXPECT_THROW(nbv_ompl::parseCellWeighting("entropy"), std::invalid_argument);
    EXPECT_DOUBLE_EQ(objective.minWeightPerMetre(), 0.5);  // the largest cell weight is 1, at unknown cells
}

TEST(ExplorationGainObjective, NodeGainIsEquationFourAndStateGainIsG)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    ob::ScopedState<ob::SE2StateSpace> from(si), to(si);
    setPose(from.get(), 0.3, 0.5);
    setPose(to.get(), 0.5, 0.8);
    const double distance = std::hypot(0.2, 0.3);
    EXPECT_EQ(objective.nodeGain(from.get(), to.get()),
              objective.cellGain(Position(0.5, 0.8)) * std::exp(-0.5 * distance));
    EXPECT_EQ(objective.stateGain(to.get()), objective.cellGain(Position(0.5, 0.8)));
}

TEST(ExplorationGainObjective, TheSameStateAlwaysHasTheSameGain)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    const Position border(1.02, 0.5);  // half unknown, half free: the samples matter
    const double first = objective.cellGain(border);
    EXPECT_EQ(objective.cellGain(border), first);
    EXPECT_GT(first, objective.cellGain(Position(1.5, 0.5)));
    EXPECT_LT(first, objective.cellGain(Position(0.5, 0.5)));
}

TEST(ExplorationGainObjective, WeightPerMetreIsSmallWhereTheGainIsLarge)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    const double p_free = map->probability(nbv::Index(30, 10));
    const double p_occupied = map->probability(nbv::Index(50, 10));
    EXPECT_NEAR(objective.weightPerMetre(nbv::Index(10, 10)), 0.5, 1e-12);  // unknown: a mean cell weight of 1
    EXPECT_NEAR(objective.weightPerMetre(nbv::Index(30, 10)), 1.0 / (1.0 + weight(4.0, p_free)), 1e-12);
    // Eq. 5 weighs occupied cells 43 each; the weight per metre stops falling at unknown's.
    EXPECT_GT(weight(4.0, p_occupied), 1.0);
    EXPECT_EQ(objective.weightPerMetre(nbv::Index(50, 10)), 0.5);
    EXPECT_EQ(objective.minWeightPerMetre(), 0.5);
    ob::ScopedState<ob::SE2StateSpace> state(si);
    setPose(state.get(), 1.52, 0.51);
    EXPECT_EQ(objective.stateCost(state.get()).value(), objective.weightPerMetre(nbv::Index(30, 10)));
    EXPECT_FALSE(objective.isSatisfied(ob::Cost(1e-6)));  // optimising planners refine until they are stopped
}

TEST(ExplorationGainObjective, MotionCostIsTheWeightedLengthInEachCell)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    ob::ScopedState<ob::SE2StateSpace> from(si), to(si);

    // Along a row of cells, from one cell edge to another: 0.05 m in each of the cells 10 to 29 of row 10.
    setPose(from.get(), 0.5, 0.525);
    setPose(to.get(), 1.5, 0.525);
    double by_hand = 0.0;
    for (int column = 10; column < 30; ++column)
        by_hand += 0.05 * objective.weightPerMetre(nbv::Index(column, 10));
    expectRelativelyNear(objective.motionCost(from.get(), to.get()).value(), by_hand, 1e-12);

    // Obliquely across all three patches: the midpoint rule over 200000 steps agrees.
    setPose(from.get(), 0.13, 0.21);
    setPose(to.get(), 2.87, 0.93);
    const Position a(0.13, 0.21), b(2.87, 0.93);
    const int steps = 200000;
    double quadrature = 0.0;
    for (int i = 0; i < steps; ++i)
        quadrature += objective.weightPerMetre(map->geometry().indexOf(a + (i + 0.5) / steps * (b - a)));
    quadrature *= (b - a).norm() / steps;
    expectRelativelyNear(objective.motionCost(from.get(), to.get()).value(), quadrature, 1e-4);
}

TEST(ExplorationGainObjective, InterpolatingAPathLeavesItsCostUnchanged)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const auto objective = std::make_shared<ExplorationGainObjective>(si, map);
    og::PathGeometric path = pathThroughThePatches(si);
    const double cost = path.cost(objective).value();
    double branch_gain = 0.0;
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        branch_gain += objective->nodeGain(path.getState(i - 1), path.getState(i));
    for (unsigned int states : {50u, 500u, 5000u})
    {
        og::PathGeometric finer = path;
        finer.interpolate(states);
        ASSERT_EQ(finer.getStateCount(), states);
        expectRelativelyNear(finer.cost(objective).value(), cost);
    }
    og::PathGeometric subdivided = path;
    subdivided.subdivide();
    subdivided.subdivide();
    expectRelativelyNear(subdivided.cost(objective).value(), cost);

    // Why eq. 4's sum is not the cost: it grows with every state added to the same path.
    og::PathGeometric finer = path;
    finer.interpolate(50);
    double finer_gain = 0.0;
    for (std::size_t i = 1; i < finer.getStateCount(); ++i)
        finer_gain += objective->nodeGain(finer.getState(i - 1), finer.getState(i));
    EXPECT_GT(finer_gain, 5.0 * branch_gain);
}

TEST(ExplorationGainObjective, SplittingAStraightMotionAnywhereLeavesItsCostUnchanged)
{
    const auto map = threePatches();
    ompl::RNG rng;
    rng.setLocalSeed(11);
    for (ExplorationSpaceType type : {ExplorationSpaceType::RealVector2, ExplorationSpaceType::SE2})
    {
        const ob::StateSpacePtr space = nbv_ompl::makeExplorationStateSpace(type, map->geometry());
        SCOPED_TRACE(space->getName());
        const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(space, map, 0.2);
        const ExplorationGainObjective objective(si, map);
        const ob::StateSamplerPtr sampler = si->allocStateSampler();
        ob::State *from = si->allocState(), *to = si->allocState(), *middle = si->allocState();
        for (int motion = 0; motion < 100; ++motion)
        {
            sampler->sampleUniform(from);
            sampler->sampleUniform(to);
            space->interpolate(from, to, rng.uniformReal(0.0, 1.0), middle);
            expectRelativelyNear(objective.motionCost(from, middle).value() + objective.motionCost(middle, to).value(),
                                 objective.motionCost(from, to).value(), 1e-12);
        }
        for (ob::State *state : {from, to, middle})
            si->freeState(state);
    }
}

TEST(ExplorationGainObjective, SplittingACarMotionOnItsCurveLeavesItsCostUnchanged)
{
    const auto map = threePatches();
    ompl::RNG rng;
    rng.setLocalSeed(12);
    for (ExplorationSpaceType type : {ExplorationSpaceType::Dubins, ExplorationSpaceType::ReedsShepp})
    {
        const ob::StateSpacePtr space = nbv_ompl::makeExplorationStateSpace(type, map->geometry(), 0.4);
        SCOPED_TRACE(space->getName());
        const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(space, map, 0.2);
        const ExplorationGainObjective objective(si, map);
        const nbv_ompl::MotionCurve curve(space);
        const ob::StateSamplerPtr sampler = si->allocStateSampler();
        ob::State *from = si->allocState(), *to = si->allocState(), *middle = si->allocState();
        int on_the_curve = 0;
        for (int motion = 0; motion < 40; ++motion)
        {
            sampler->sampleUniform(from);
            sampler->sampleUniform(to);
            space->interpolate(from, to, rng.uniformReal(0.01, 0.99), middle);
            // Where OMPL's shortest words tie, the word from the inserted state is another curve: the path changed.
            if (!halvesFollowTheWhole(curve, from, middle, to))
                continue;
            ++on_the_curve;
            // Up to the precision of OMPL's word solver, which places the inserted state to about 1e-8 m.
            expectRelativelyNear(objective.motionCost(from, middle).value() + objective.motionCost(middle, to).value(),
                                 objective.motionCost(from, to).value(), 1e-6);
        }
        EXPECT_GE(on_the_curve, 30);
        for (ob::State *state : {from, to, middle})
            si->freeState(state);
    }
}

TEST(ExplorationGainObjective, RemovingACollinearStateLeavesTheCostUnchanged)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const auto objective = std::make_shared<ExplorationGainObjective>(si, map);
    og::PathGeometric path(si);
    ob::ScopedState<ob::SE2StateSpace> state(si);
    setPose(state.get(), 1.25, 0.3);
    path.append(state.get());
    setPose(state.get(), 1.75, 0.7);
    path.append(state.get());
    const double cost = path.cost(objective).value();
    path.interpolate(20);
    ASSERT_TRUE(path.check());
    og::PathSimplifier simplifier(si, ob::GoalPtr(), objective);
    simplifier.reduceVertices(path);
    EXPECT_EQ(path.getStateCount(), 2u);  // a straight path has nothing to shortcut: only its vertices go
    expectRelativelyNear(path.cost(objective).value(), cost);
}

TEST(ExplorationGainObjective, AppendingAMotionNeverImprovesAPath)
{
    const auto map = threePatches();
    for (ExplorationSpaceType type : {ExplorationSpaceType::SE2, ExplorationSpaceType::Dubins})
    {
        const ob::StateSpacePtr space = nbv_ompl::makeExplorationStateSpace(type, map->geometry(), 0.4);
        const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(space, map, 0.2);
        const ExplorationGainObjective objective(si, map);
        const ob::StateSamplerPtr sampler = si->allocStateSampler();
        ob::State *from = si->allocState(), *to = si->allocState();
        sampler->sampleUniform(from);
        ob::Cost path_cost = objective.identityCost();
        for (int motion = 0; motion < 200; ++motion)
        {
            sampler->sampleUniform(to);
            const ob::Cost cost = objective.motionCost(from, to);
            ASSERT_TRUE(objective.isFinite(cost));
            EXPECT_GT(cost.value(), 0.0);
            EXPECT_LE(objective.motionCostHeuristic(from, to).value(), cost.value());  // admissible
            const ob::Cost longer = objective.combineCosts(path_cost, cost);
            EXPECT_FALSE(objective.isCostBetterThan(longer, path_cost));
            path_cost = longer;
            si->copyState(from, to);
        }
        EXPECT_TRUE(objective.isCostBetterThan(path_cost, objective.infiniteCost()));
        si->freeState(from);
        si->freeState(to);
    }
}

TEST(ExplorationGainObjective, CostToGoIsTheHeuristicToTheNearestGoalState)
{
    WallProblem problem;
    ob::ScopedState<ob::SE2StateSpace> state(problem.si);
    setPose(state.get(), 1.0, 1.5, 2.0);
    const ob::Goal *goal = problem.pdef->getGoal().get();
    EXPECT_NEAR(problem.objective->costToGo(state.get(), goal).value(), 0.5 * std::hypot(1.5, 1.0), 1e-9);
    ompl::base::GoalStates two(problem.si);
    ob::ScopedState<ob::SE2StateSpace> near(problem.si), far(problem.si);
    setPose(near.get(), 1.0, 1.0);
    setPose(far.get(), 2.5, 0.5);
    two.addState(far);
    two.addState(near);
    EXPECT_NEAR(problem.objective->costToGo(state.get(), &two).value(), 0.25, 1e-9);
}

TEST(ExplorationGainObjective, RRTstarSolvesWithIt)
{
    expectSafeSolutions([](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTstar>(si); },
                        [] { return iterationsOrSeconds(1500, 10.0); });
}

TEST(ExplorationGainObjective, PRMstarSolvesWithIt)
{
    // PRM* grows its roadmap and searches it in two threads, so a time limit is its only bound.
    expectSafeSolutions([](const ob::SpaceInformationPtr &si) { return std::make_shared<og::PRMstar>(si); },
                        [] { return ob::timedPlannerTerminationCondition(0.3); });
}

TEST(ExplorationGainObjective, BITstarSolvesWithIt)
{
    // OMPL 1.5's BIT* is the k-nearest variant by default, which it wants named so.
    expectSafeSolutions([](const ob::SpaceInformationPtr &si) { return std::make_shared<og::BITstar>(si, "kBITstar"); },
                        [] { return iterationsOrSeconds(3000, 10.0); });
}
