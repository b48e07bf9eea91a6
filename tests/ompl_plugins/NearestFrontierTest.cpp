#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "TestMaps.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/NearestFrontier.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv::Position;
using nbv_ompl::NearestFrontier;

namespace
{
/// A 10 m x 3 m corridor at 0.1 m with the robot at x = 3: a 1 m frontier at the left end (3 m away) and a 3 m wide
/// opening at the right end (7 m away).
struct Corridor
{
    std::shared_ptr<const nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
    std::shared_ptr<NearestFrontier> planner;

    Corridor()
    {
        std::vector<std::string> rows(30, std::string(100, '.'));
        for (int row = 0; row < 30; ++row)
        {
            rows[row][0] = (row >= 10 && row < 20) ? '?' : '#';  // 1 m of frontier at x = 0.1
            rows[row][99] = '?';                                 // 3 m of frontier at x = 9.8
        }
        map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows, 0.1));
        si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
        planner = std::make_shared<NearestFrontier>(si, map);
    }

    /// Solves from x = 3 m; returns the status and the x of the view the path leads to (checking the path).
    std::pair<ob::PlannerStatus, double> solve()
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<ob::SE2StateSpace> start(si);
        start->setXY(3.0, 1.5);
        start->setYaw(0.0);
        pdef->addStartState(start);
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(1.0));
        if (!pdef->hasSolution())
            return {status, -1.0};
        auto &path = static_cast<og::PathGeometric &>(*pdef->getSolutionPath());
        EXPECT_TRUE(path.check());
        EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
        return {status, path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>()->getX()};
    }
};

}  // namespace

TEST(NearestFrontier, WeighsDistanceAgainstSize)
{
    Corridor corridor;
    // Left: 3 * 2.9 - 1 * 1 = 7.7. Right: 3 * 6.8 - 1 * 3 = 17.4. The left one wins. Its view is the first cell
    // centre on the way there within the goal's reach (0.3 m) of the frontier cells at x = 0.1 to 0.2: x = 0.45.
    EXPECT_NEAR(corridor.solve().second, 0.45, 1e-9);
    // With the size weighing 7: left 8.7 - 7 = 1.7, right 20.4 - 21 = -0.6. The right one wins (frontier at 9.8).
    corridor.planner->setGainScale(7.0);
    EXPECT_NEAR(corridor.solve().second, 9.55, 1e-9);
}

TEST(NearestFrontier, SkipsSmallFrontiersAndBlacklistedGoals)
{
    Corridor corridor;
    corridor.planner->setMinFrontierSize(1.5);
    EXPECT_NEAR(corridor.solve().second, 9.55, 1e-9);
    corridor.planner->setMinFrontierSize(0.5);
    corridor.planner->setKeepBetweenQueries(true);  // the blacklist outlives one query, as in an episode
    corridor.planner->reportFailedGoal(Position(0.15, 1.45));
    EXPECT_NEAR(corridor.solve().second, 9.55, 1e-9);
    corridor.planner->reportFailedGoal(Position(9.85, 1.55));
    const auto [status, goal] = corridor.solve();
    // Both frontiers are still within reach: the planner gives up, it does not claim completion.
    EXPECT_EQ(status, NearestFrontier::kPlannerGaveUp) << status.asString();
    EXPECT_FALSE(corridor.planner->explorationComplete());
    EXPECT_EQ(corridor.planner->giveUpReason(), "every reachable frontier is too small or blacklisted");
    corridor.planner->clearBlacklist();
    EXPECT_NEAR(corridor.solve().second, 0.45, 1e-9);
    EXPECT_EQ(corridor.planner->giveUpReason(), "");  // the reason belongs to the query that gave up
}

TEST(NearestFrontier, LeavesTheFrontierATeammateHeadsForToIt)
{
    Corridor corridor;
    EXPECT_NEAR(corridor.solve().second, 0.5, 0.5);  // alone: the near frontier on the left
    // A teammate heads for the left end: its frontier counts 8 m further away, so the right one is nearer.
    corridor.planner->setTeammateGoals({Position(0.5, 1.5)}, 8.0);
    EXPECT_NEAR(corridor.planner->teammateOverlap(Position(0.5, 1.5)), 1.0, 1e-9);
    EXPECT_EQ(corridor.planner->teammateOverlap(Position(9.5, 1.5)), 0.0);  // 9 m of path away
    EXPECT_GT(corridor.solve().second, 9.0);
    // Without teammate goals the planner is alone again.
    corridor.planner->setTeammateGoals({}, 8.0);
    EXPECT_LT(corridor.solve().second, 1.0);
}
