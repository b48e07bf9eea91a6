#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/ExplorationMetrics.hpp"

using nbv::Index;
using nbv::Position;

TEST(ObservableArea, IsTheConnectedFreeSpaceAndTheWallsTouchingIt)
{
    const nbv::World world = nbv_test::worldFromRows(
        {
            "#######",
            "#..#..#",
            "#..#..#",
            "#######",
        },
        1.0);
    const nbv::ObservableArea observable(world, world.geometry(), Position(1.5, 1.5));
    // Left room: 4 free cells; walls touching them (8-connected): the 4 x 4 block around, 12 cells.
    EXPECT_EQ(observable.cellCount(), 16u);
    EXPECT_TRUE(observable.isObservable(Index(3, 1)));
    EXPECT_FALSE(observable.isObservable(Index(4, 1)));
    EXPECT_FALSE(observable.isObservable(Index(6, 0)));
    EXPECT_THROW(nbv::ObservableArea(world, world.geometry(), Position(0.5, 0.5)), std::invalid_argument);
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
