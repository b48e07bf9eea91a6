#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/exploration/TeammateGoals.hpp"

using nbv::Position;

TEST(TeammateGoals, AViewSharesWhatATeammateSeesByThePathBetweenThemNotTheStraightLine)
{
    // Two rooms of 2 m x 1 m at 0.1 m cells, a wall between them with a door at the top.
    std::vector<std::string> rows(10, std::string(41, '.'));
    for (int row = 3; row < 10; ++row)
        rows[row][20] = '#';
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.1);
    nbv::TeammateGoals goals;
    EXPECT_EQ(goals.overlap(Position(1.0, 0.5)), 0.0);  // nothing measured: no teammate
    goals.measure(map, {Position(1.85, 0.15)}, 2.0);
    EXPECT_DOUBLE_EQ(goals.overlap(Position(1.85, 0.15)), 1.0);
    EXPECT_NEAR(goals.overlap(Position(1.35, 0.15)), 0.75, 1e-6);  // 0.5 m of the 2 m away
    EXPECT_NEAR(goals.detour(Position(1.35, 0.15)), 1.5, 1e-6);
    // Behind the wall, 0.4 m away in a straight line (0.8 shared) but about 1.4 m of path round its end.
    EXPECT_LT(goals.overlap(Position(2.25, 0.15)), 0.35);
    EXPECT_EQ(goals.overlap(Position(3.95, 0.15)), 0.0);  // beyond the radius
    EXPECT_EQ(goals.overlap(Position(-5.0, 0.0)), 0.0);   // off the map
    goals.measure(map, {}, 2.0);
    EXPECT_EQ(goals.overlap(Position(1.85, 0.15)), 0.0);
}
