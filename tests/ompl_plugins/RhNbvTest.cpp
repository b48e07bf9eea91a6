#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/RhNbv.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv::Position;
using nbv_ompl::RhNbv;

namespace
{
/// An 8 m x 3 m map at 0.05 m: known free up to `unknown_from_column`, unknown beyond; walls all round.
struct Room
{
    std::shared_ptr<nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
    std::shared_ptr<RhNbv> planner;
    ob::ProblemDefinitionPtr pdef;

    explicit Room(int unknown_from_column)
    {
        std::vector<std::string> rows(60, std::string(160, '.'));
        for (int row = 0; row < 60; ++row)
            for (int column = 0; column < 160; ++column)
                if (row == 0 || row == 59 || column == 0 || column == 159)
                    rows[row][column] = '#';
                else if (column >= unknown_from_column)
                    rows[row][column] = '?';
        map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
        si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
        planner = std::make_shared<RhNbv>(si, map);
        planner->setKeepBetweenQueries(true);  // the receding horizon keeps its branch, as in an episode
        planner->setup();
    }

    ob::PlannerStatus solveFrom(const Position &start_m, unsigned int seed)
    {
        pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<ob::SE2StateSpace> start(si);
        start->setXY(start_m.x(), start_m.y());
        start->setYaw(0.0);
        pdef->addStartState(start);
        planner->clear();
        planner->setProblemDefinition(pdef);
        planner->setSeed(seed);
        return planner->solve(ob::timedPlannerTerminationCondition(2.0));
    }

    Position goal() const
    {
        const auto &path = static_cast<const og::PathGeometric &>(*pdef->getSolutionPath());
        const auto *state = path.getState(path.getStateCount() - 1)->as<ob::SE2StateSpace::StateType>();
        return Position(state->getX(), state->getY());
    }
};

}  // namespace

TEST(RhNbv, DrivesTheFirstEdgeOfTheBestBranchAndKeepsTheRest)
{
    Room room(100);  // unknown from x = 5 m
    room.planner->setMinNodes(40);
    ASSERT_TRUE(room.solveFrom(Position(1.0, 1.5), 3));
    const Position goal = room.goal();
    EXPECT_LE((goal - Position(1.0, 1.5)).norm(), room.planner->getRange() + 1e-9);
    EXPECT_TRUE(nbv::FootprintChecker(*room.map, 0.2).isKnownFree(goal));
    const std::size_t kept = room.planner->keptBranch().size();
    ASSERT_GT(kept, 0u);

    // Next query from where the robot arrived: the kept branch is re-inserted first, with fresh gains.
    ASSERT_TRUE(room.solveFrom(goal, 4));
    ob::PlannerData data(room.si);
    room.planner->getPlannerData(data);
    std::size_t reinserted = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        reinserted += data.getVertex(i).getTag() == 1 ? 1 : 0;
    EXPECT_EQ(reinserted, kept);
}

TEST(RhNbv, TheBranchGainDiscountsEachNodesGainByItsPathLength)
{
    Room room(100);
    ASSERT_TRUE(room.solveFrom(Position(1.0, 1.5), 5));
    ob::PlannerData data(room.si);
    room.planner->getPlannerData(data);
    const nbv::VisibilityGain visibility(*room.map, nbv::VisibilityGain::Params{});
    const auto position = [&](unsigned int vertex)
    {
        const auto *state = data.getVertex(vertex).getState()->as<ob::SE2StateSpace::StateType>();
        return Position(state->getX(), state->getY());
    };
    std::size_t checked = 0;
    for (unsigned int child = 1; child < data.numVertices(); ++child)
    {
        // Walk up to the root for the path length c and the parent's g.
        std::vector<unsigned int> parents;
        ASSERT_EQ(data.getIncomingEdges(child, parents), 1u);
        const unsigned int parent = parents[0];
        double length = (position(child) - position(parent)).norm();
        for (unsigned int up = parent; data.getIncomingEdges(up, parents) == 1; up = parents[0])
            length += (position(up) - position(parents[0])).norm();
        ob::Cost child_gain, parent_gain(0.0);
        data.getEdgeWeight(parent, child, &child_gain);
        std::vector<unsigned int> grandparents;
        if (data.getIncomingEdges(parent, grandparents) == 1)
            data.getEdgeWeight(grandparents[0], parent, &parent_gain);
        const auto *state = data.getVertex(child).getState()->as<ob::SE2StateSpace::StateType>();
        const double gain = visibility.gain(nbv::Pose2{state->getX(), state->getY(), state->getYaw()});
        EXPECT_NEAR(child_gain.value(), parent_gain.value() + gain * std::exp(-0.5 * length), 1e-9);
        ++checked;
    }
    EXPECT_GE(checked, 15u);
}

TEST(RhNbv, SaysExplorationIsCompleteWhenNothingIsLeftToSee)
{
    Room room(1000);  // all known
    const ob::PlannerStatus status = room.solveFrom(Position(1.0, 1.5), 6);
    EXPECT_TRUE(RhNbv::isExplorationComplete(status)) << status.asString();
}

TEST(RhNbv, NeverGrowsIntoUnknownSpace)
{
    Room room(60);  // unknown from x = 3 m
    room.planner->setMinNodes(60);
    ASSERT_TRUE(room.solveFrom(Position(1.0, 1.5), 7));
    ob::PlannerData data(room.si);
    room.planner->getPlannerData(data);
    const nbv::FootprintChecker footprint(*room.map, 0.2);
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        const auto *state = data.getVertex(i).getState()->as<ob::SE2StateSpace::StateType>();
        EXPECT_LT(state->getX(), 3.0 - 0.2 + 1e-9);
        if (i > 0)
        {
            EXPECT_TRUE(footprint.isKnownFree(Position(state->getX(), state->getY())));
        }
    }
}
