#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>

#include "TestMaps.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/RrtFrontier.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv::Position;
using nbv_ompl::RrtFrontier;

namespace
{
/// A 10 m x 3 m map at 0.05 m, walls round it; free between two columns, unknown outside them.
struct Hall
{
    std::shared_ptr<nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
    std::shared_ptr<RrtFrontier> planner;

    Hall(int free_from_column, int free_to_column)
    {
        std::vector<std::string> rows(60, std::string(200, '?'));
        for (int row = 0; row < 60; ++row)
            for (int column = 0; column < 200; ++column)
                if (row == 0 || row == 59)
                    rows[row][column] = '#';
                else if (column >= free_from_column && column < free_to_column)
                    rows[row][column] = '.';
        map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
        si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
        planner = std::make_shared<RrtFrontier>(si, map);
        planner->setKeepBetweenQueries(true);  // the points added by hand live across queries, as in an episode
        planner->setSeed(1);
    }

    std::pair<ob::PlannerStatus, Position> solveFrom(const Position &robot)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<ob::SE2StateSpace> start(si);
        start->setXY(robot.x(), robot.y());
        start->setYaw(0.0);
        pdef->addStartState(start);
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(2.0));
        if (!pdef->hasSolution())
            return {status, Position(-1.0, -1.0)};
        auto &path = static_cast<og::PathGeometric &>(*pdef->getSolutionPath());
        EXPECT_TRUE(path.check());
        EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        const auto *goal = path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
        return {status, Position(goal->getX(), goal->getY())};
    }
};

}  // namespace

TEST(RrtFrontier, FindsFrontierPointsWhereEdgesMeetUnknownSpace)
{
    Hall hall(0, 60);  // free for x < 3 m
    for (int step = 0; step < 200; ++step)
        hall.planner->update(Position(1.0, 1.5));
    const std::vector<Position> &points = hall.planner->frontierPoints();
    ASSERT_FALSE(points.empty());
    for (const Position &point : points)
    {
        EXPECT_NEAR(point.x(), 2.975, 1e-9) << point.transpose();  // the last free cell before x = 3 m
        EXPECT_EQ(hall.map->stateAt(point), nbv::CellState::Free);
    }
}

TEST(RrtFrontier, ClustersPointsByMeanShift)
{
    Hall hall(0, 200);
    for (const Position &point :
         {Position(2.0, 1.0), Position(2.1, 1.05), Position(2.05, 1.1), Position(6.0, 2.0), Position(6.1, 2.0)})
        hall.planner->addFrontierPoint(point);
    std::vector<RrtFrontier::Cluster> clusters = hall.planner->clusterFrontierPoints();
    ASSERT_EQ(clusters.size(), 2u);
    std::sort(clusters.begin(), clusters.end(),
              [](const auto &a, const auto &b) { return a.center_m.x() < b.center_m.x(); });
    EXPECT_EQ(clusters[0].points.size(), 3u);
    EXPECT_TRUE(clusters[0].center_m.isApprox(Position(2.05, 1.05), 1e-6));
    EXPECT_EQ(clusters[1].points.size(), 2u);
    EXPECT_TRUE(clusters[1].center_m.isApprox(Position(6.05, 2.0), 1e-6));
}

TEST(RrtFrontier, DropsPointsThatAreNoLongerFrontiers)
{
    Hall hall(20, 180);                                    // unknown at both ends: frontiers at x = 1 m and x = 9 m
    hall.planner->addFrontierPoint(Position(1.025, 1.5));  // on the left frontier: kept
    hall.planner->addFrontierPoint(Position(5.0, 1.5));    // in the middle of known space: dropped
    hall.planner->addFrontierPoint(Position(8.975, 0.1));  // at the frontier but against the wall: dropped
    hall.map->setCellState(hall.map->geometry().indexOf(Position(8.975, 2.0)), nbv::CellState::Occupied);
    hall.planner->addFrontierPoint(Position(8.975, 2.0));  // now in an occupied cell: dropped
    hall.planner->filterFrontierPoints();
    ASSERT_EQ(hall.planner->frontierPoints().size(), 1u);
    EXPECT_TRUE(hall.planner->frontierPoints()[0].isApprox(Position(1.025, 1.5)));
}

TEST(RrtFrontier, AssignsTheFrontierOfHighestRevenue)
{
    Hall hall(20, 180);                       // frontiers at x = 1 m and x = 9 m, the same unknown area behind each
    hall.planner->setIterationsPerUpdate(0);  // only the two points below, no detector output
    const Position left(1.025, 1.5), right(8.975, 1.5);
    hall.planner->addFrontierPoint(left);
    hall.planner->addFrontierPoint(right);
    const double gain = hall.planner->informationGain(left);
    ASSERT_NEAR(hall.planner->informationGain(right), gain, 1e-9);
    ASSERT_GT(gain, 1.0);
    // The path ends at the view of the chosen point: the valid state nearest to it, within the goal's reach.
    const double reach = 0.5;
    // From x = 3: left 3 * G * 2 (within 3 m) - 1.975, right 3 * G - 5.975: left.
    EXPECT_LT((hall.solveFrom(Position(3.0, 1.5)).second - left).norm(), reach);
    // From x = 7: left 3 * G - 5.975, right 3 * G * 2 - 1.975: right.
    EXPECT_LT((hall.solveFrom(Position(7.0, 1.5)).second - right).norm(), reach);
    // A goal navigation gave up on is dropped: from x = 3 only the right one is left.
    hall.planner->reportFailedGoal(left);
    EXPECT_LT((hall.solveFrom(Position(3.0, 1.5)).second - right).norm(), reach);
}

TEST(RrtFrontier, SaysExplorationIsCompleteWhenNoFrontierIsLeft)
{
    Hall hall(0, 200);
    hall.planner->setQueryIterations(300);
    EXPECT_TRUE(RrtFrontier::isExplorationComplete(hall.solveFrom(Position(1.0, 1.5)).first));
}

TEST(RrtFrontier, FallsBackToTheNearestFrontierWhenItsDetectorsHoldNoPoint)
{
    // One detector iteration cannot reach round the corridor's corner: no point, though a frontier is in reach.
    const auto map = std::make_shared<const nbv::OccupancyMap>(nbv_test::roomThatNoStraightLineLeaves());
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.24);
    for (const bool fallback : {true, false})
    {
        auto planner = std::make_shared<RrtFrontier>(si, map);
        planner->setIterationsPerUpdate(1);
        planner->setQueryIterations(1);
        planner->setLatticeFallback(fallback);
        planner->setSeed(1);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<ob::SE2StateSpace> start(si);
        start->setXY(0.5, 0.5);
        pdef->addStartState(start);
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(2.0));
        ASSERT_TRUE(planner->frontierPoints().empty()) << "the test needs detectors without a point";
        ob::PlannerData data(si);
        planner->getPlannerData(data);
        if (!fallback)
        {
            EXPECT_EQ(status, RrtFrontier::kPlannerGaveUp) << status.asString();
            EXPECT_EQ(data.properties["lattice fallback BOOLEAN"], "0");
            continue;
        }
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
        EXPECT_EQ(data.properties["lattice fallback BOOLEAN"], "1");
        auto &path = static_cast<og::PathGeometric &>(*pdef->getSolutionPath());
        EXPECT_TRUE(path.check());
        EXPECT_GT(path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>()->getY(), 1.5);
    }
}
