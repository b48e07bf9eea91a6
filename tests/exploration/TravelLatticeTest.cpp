#include <gtest/gtest.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/exploration/TravelLattice.hpp"

using nbv::Position;

namespace
{
const nbv::TravelLattice::CanStand kAnyFreeCell = [](const Position &) { return true; };

float distanceBetween(nbv::TravelLattice &lattice, const Position &from, const Position &to)
{
    const std::size_t target = *lattice.cellOf(to);
    lattice.search(from, {target});
    return lattice.distance(target);
}

}  // namespace

TEST(TravelLattice, DistancesInTheOpenAreNearTheStraightLine)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(100, 60, '.'), 0.05);
    nbv::TravelLattice lattice(0.25);
    lattice.update(map, 0.2, kAnyFreeCell);
    EXPECT_DOUBLE_EQ(lattice.geometry().resolution(), 0.25);
    const float distance_m = distanceBetween(lattice, Position(0.3, 0.3), Position(4.6, 2.6));
    const double straight_m = (Position(4.6, 2.6) - Position(0.3, 0.3)).norm();
    EXPECT_GE(distance_m, straight_m - 0.5);         // a lattice cell at each end
    EXPECT_LE(distance_m, 1.09 * straight_m + 0.5);  // 8-connected steps are at most 8 % longer
}

TEST(TravelLattice, GoesRoundAWallThroughItsGapAndKnowsWhenTheGapCloses)
{
    // 0.25 m cells, one lattice cell each: a wall across the middle with a gap at its right end.
    std::vector<std::string> rows = nbv_test::filledRows(12, 9, '.');
    rows[4] = "##########..";
    nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.25);
    nbv::TravelLattice lattice(0.25);
    lattice.update(map, 0.0, kAnyFreeCell);
    const Position below(0.375, 0.375), above(0.375, 1.875);
    const float around_m = distanceBetween(lattice, below, above);
    EXPECT_GT(around_m, 5.0);  // out to x = 2.6 m and back: about 2 x 2.4 m plus the rise
    EXPECT_LT(around_m, 7.0);

    map.setCellState(nbv::Index(10, 4), nbv::CellState::Occupied);
    map.setCellState(nbv::Index(11, 4), nbv::CellState::Occupied);
    lattice.update(map, 0.0, kAnyFreeCell);
    EXPECT_TRUE(std::isinf(distanceBetween(lattice, below, above)));

    nbv::TravelLattice fresh(0.25);
    fresh.update(map, 0.0, kAnyFreeCell);
    for (std::size_t cell = 0; cell < fresh.geometry().cellCount(); ++cell)
        EXPECT_EQ(fresh.passable(cell), lattice.passable(cell)) << "cell " << cell;
}

TEST(TravelLattice, RefusesACellSizeThatIsNoSize)
{
    EXPECT_THROW(nbv::TravelLattice(0.0), std::invalid_argument);
    EXPECT_THROW(nbv::TravelLattice(std::nan("")), std::invalid_argument);
}
