#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "TestMaps.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/LatticeRoute.hpp"

namespace ob = ompl::base;
using nbv::Index;
using nbv_ompl::LatticeRoute;

namespace
{
/// A 6 m x 3 m room at 0.1 m cells and, behind a wall at x = 3.5, a sealed pocket of free cells: a view there is
/// known free but no route reaches it.
struct RoomAndPocket
{
    std::shared_ptr<const nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;

    RoomAndPocket()
    {
        std::vector<std::string> rows(30, std::string(60, '.'));
        for (std::string &row : rows)
            row[35] = '#';
        rows.front() = rows.back() = std::string(60, '#');
        map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows, 0.1));
        si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    }

    ob::ScopedState<ob::SE2StateSpace> stateAt(double x_m, double y_m) const
    {
        ob::ScopedState<ob::SE2StateSpace> state(si);
        state->setXY(x_m, y_m);
        state->setYaw(0.0);
        return state;
    }

    static std::function<bool(const Index &)> cellIs(const Index &target)
    {
        return [target](const Index &cell) { return cell == target; };
    }
};

const Index kInRoom(25, 15);
const Index kInPocket(45, 15);

}  // namespace

TEST(LatticeRoute, RoutesThroughValidStatesAndMotions)
{
    RoomAndPocket world;
    LatticeRoute route(world.si, *world.map);
    const auto start = world.stateAt(1.05, 1.55);
    const auto path = route.route(start.get(), world.map->geometry().centerOf(kInRoom), 0.0,
                                  RoomAndPocket::cellIs(kInRoom), ob::plannerNonTerminatingCondition());
    ASSERT_TRUE(path.has_value());
    EXPECT_FALSE(route.stopped());
    EXPECT_TRUE(world.si->equalStates(path->getState(0), start.get()));
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
    {
        EXPECT_TRUE(world.si->isValid(path->getState(i)));
        EXPECT_TRUE(world.si->checkMotion(path->getState(i - 1), path->getState(i)));
    }
    EXPECT_FALSE(route.knowsReach(start.get()));  // a search that found its target did not see everything
}

TEST(LatticeRoute, AFailedSearchKnowsEveryCellTheStartReaches)
{
    RoomAndPocket world;
    LatticeRoute route(world.si, *world.map);
    const auto start = world.stateAt(1.05, 1.55);
    const nbv::GridGeometry &grid = world.map->geometry();
    EXPECT_FALSE(route.route(start.get(), grid.centerOf(kInPocket), 0.0, RoomAndPocket::cellIs(kInPocket),
                             ob::plannerNonTerminatingCondition()));
    EXPECT_FALSE(route.stopped());
    ASSERT_TRUE(route.knowsReach(start.get()));
    EXPECT_TRUE(route.reaches(grid.linear(kInRoom)));
    EXPECT_FALSE(route.reaches(grid.linear(kInPocket)));
    EXPECT_FALSE(route.reaches(grid.linear(Index(35, 15))));  // the wall
    EXPECT_FALSE(route.reaches(grid.linear(Index(33, 15))));  // free, but the robot's disk would touch the wall

    // What it knows belongs to that start and that map.
    EXPECT_FALSE(route.knowsReach(world.stateAt(2.05, 1.55).get()));
    route.forgetMap();
    EXPECT_FALSE(route.knowsReach(start.get()));
}

TEST(LatticeRoute, AStoppedSearchClaimsNothing)
{
    RoomAndPocket world;
    LatticeRoute route(world.si, *world.map);
    const auto start = world.stateAt(1.05, 1.55);
    EXPECT_FALSE(route.route(start.get(), world.map->geometry().centerOf(kInPocket), 0.0,
                             RoomAndPocket::cellIs(kInPocket), ob::PlannerTerminationCondition([] { return true; })));
    EXPECT_TRUE(route.stopped());
    EXPECT_FALSE(route.knowsReach(start.get()));
}
