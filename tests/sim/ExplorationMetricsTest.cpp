#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "TestMaps.hpp"
#include "nbv/common/Footprint.hpp"
#include "nbv/sim/ExplorationMetrics.hpp"

using nbv::Index;
using nbv::Position;

namespace
{
/// Two 2 x 1 m rooms at 0.1 m side by side, the wall between them open over `gap_cells` rows in its middle.
nbv::World twoRooms(int gap_cells)
{
    std::vector<std::string> rows = nbv_test::filledRows(43, 12, '#');
    for (int row = 1; row <= 10; ++row)
        for (int column = 1; column <= 41; ++column)
            if (column != 21 || std::abs(2 * row - 11) < gap_cells)
                rows[row][column] = '.';
    return nbv_test::worldFromRows(rows, 0.1);
}

}  // namespace

TEST(ObservableArea, IsWhatTheRobotCanSeeFromWhereItCanDrive)
{
    // Through a 0.6 m door the robot drives into the other room: it sees all the free space and the outer walls.
    const nbv::World wide = twoRooms(6);
    const nbv::ObservableArea everything(wide, wide.geometry(), Position(0.5, 0.6));
    for (int column = 0; column < 43; ++column)
        for (int row = 0; row < 12; ++row)
        {
            const bool outer_wall = row == 0 || row == 11 || column == 0 || column == 42;
            // Corners, and the outer wall cells under the dividing wall's ends, touch free space only diagonally:
            // no ray reaches them.
            const bool corner = (row == 0 || row == 11) && (column == 0 || column == 21 || column == 42);
            if (!wide.isWall(Index(column, row)) || (outer_wall && !corner))
            {
                EXPECT_TRUE(everything.isObservable(Index(column, row))) << column << ", " << row;
            }
        }

    // Through a 0.2 m gap the robot cannot pass: it sees into the other room along lines through the gap only.
    const nbv::World narrow = twoRooms(2);
    const nbv::ObservableArea through_gap(narrow, narrow.geometry(), Position(0.5, 0.6));
    EXPECT_TRUE(through_gap.isObservable(Index(1, 1)));    // its own room
    EXPECT_TRUE(through_gap.isObservable(Index(30, 5)));   // in line with the gap
    EXPECT_FALSE(through_gap.isObservable(Index(23, 1)));  // behind the wall, out of sight from the left room
    EXPECT_LT(through_gap.cellCount(), everything.cellCount());
}

TEST(ReachableWorldCells, LeaveAStartCloserToAWallThanTheClearanceBy)
{
    // A 3 x 1 m room at 5 cm whose left wall ends at x = 0.15 m, and a clearance of 0.3 m. A robot of 0.2 m that
    // stands 0.21 m from the wall, and every cell beside it, have less room than that: it still reaches the whole room
    // (as from its middle), and beyond it only cells near its start.
    std::vector<std::string> rows = nbv_test::filledRows(66, 24, '#');
    for (int row = 2; row < 22; ++row)
        for (int column = 3; column < 63; ++column)
            rows[row][column] = '.';
    const nbv::World world = nbv_test::worldFromRows(rows, 0.05);
    const auto count = [&](const Position &start)
    {
        const std::vector<std::uint8_t> cells = nbv::reachableWorldCells(world, world.geometry().indexOf(start), 0.3);
        return std::count(cells.begin(), cells.end(), 1);
    };
    const Position against_the_wall(0.36, 0.6);
    ASSERT_FALSE(world.diskCollides(against_the_wall, 0.2));
    const auto from_the_middle = count(Position(1.5, 0.6));
    EXPECT_GE(count(against_the_wall), from_the_middle);
    EXPECT_LE(count(against_the_wall), from_the_middle + 120);  // a disk of 0.3 m holds about 113 cells
}

TEST(ObservableArea, RefusesABadStartOrModel)
{
    const nbv::World world = twoRooms(6);
    EXPECT_THROW(nbv::ObservableArea(world, world.geometry(), Position(0.05, 0.05)), std::invalid_argument);
    nbv::ObservabilityModel blind;
    blind.sensor_range_m = 0.0;
    EXPECT_THROW(nbv::ObservableArea(world, world.geometry(), Position(0.5, 0.6), blind), std::invalid_argument);
}

TEST(ExploredAreaCounter, CountsObservableCellsOnceWhenTheyBecomeKnown)
{
    const nbv::World world = nbv_test::worldFromRows({"#####", "#...#", "#####"}, 1.0);
    const nbv::ObservableArea observable(world, world.geometry(), Position(1.5, 1.5));
    nbv::OccupancyMap map(world.geometry());
    nbv::ExploredAreaCounter counter(observable, map.geometry());
    map.setCellState(Index(1, 1), nbv::CellState::Free);
    map.setCellState(Index(0, 1), nbv::CellState::Occupied);
    counter.update(map, {Index(1, 1), Index(0, 1)});
    counter.update(map, {Index(1, 1)});
    EXPECT_DOUBLE_EQ(counter.exploredArea(), 2.0);
}

TEST(ObservableArea, CountsEveryFreeCellOfACoarseMaze)
{
    // 1 m cells, corridors two cells wide, and a sealed room: the robot (0.24 m navigation radius) fits in every
    // corridor cell, so it sees all 30 of them, and neither of the room's 2.
    const nbv::World maze = nbv_test::worldFromRows(
        {
            "##########",
            "#......#.#",
            "#......#.#",
            "####..####",
            "#........#",
            "#........#",
            "##########",
        },
        1.0);
    nbv::ObservabilityModel model;
    model.robot_radius_m = nbv::Footprint(0.2, 1.0).navigationRadius();
    const nbv::ObservableArea observable(maze, maze.geometry(), Position(1.5, 1.5), model);
    int free_seen = 0;
    for (int row = 0; row < 7; ++row)
        for (int column = 0; column < 10; ++column)
            if (!maze.isWall(Index(column, row)) && observable.isObservable(Index(column, row)))
                ++free_seen;
    EXPECT_EQ(free_seen, 6 + 6 + 2 + 8 + 8);
    EXPECT_FALSE(observable.isObservable(Index(8, 5)));
    EXPECT_FALSE(observable.isObservable(Index(8, 4)));
}

TEST(ObservableArea, CountsOnlyTheSurfaceOfAWallCellOnAFinerMap)
{
    // A 3 x 1 m room of 1 m cells, seen on a map of 0.5 m cells: each free world cell is four map cells, and each of
    // the 8 wall cells that face the room is two, the half facing it; a laser never sees the half behind.
    const nbv::World room = nbv_test::worldFromRows({"#####", "#...#", "#####"}, 1.0);
    nbv::ObservabilityModel model;
    model.robot_radius_m = 0.2;
    const nbv::GridGeometry map_grid(room.geometry().origin(), 0.5, 10, 6);
    const nbv::ObservableArea observable(room, map_grid, Position(2.5, 1.5), model);
    EXPECT_EQ(observable.cellCount(), 3u * 4u + 8u * 2u);
    EXPECT_TRUE(observable.isObservable(Index(1, 2)));   // the left wall's half facing the room
    EXPECT_FALSE(observable.isObservable(Index(0, 2)));  // its half behind
    EXPECT_TRUE(observable.isObservable(Index(4, 1)));   // the floor wall's half facing the room
    EXPECT_FALSE(observable.isObservable(Index(4, 0)));
}
