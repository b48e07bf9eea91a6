#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/exploration/ClusterAssignment.hpp"

using nbv::ClusterAssignment;
using nbv::Position;

namespace
{
/// A corridor 12 m long and 0.25 m wide at 0.05 m cells, walled all round, with two openings 0.4 m wide into
/// unknown space above it: one at x 3.8 to 4.2 m, one at x 9.8 to 10.2 m (and, with `third`, a 0.1 m one at x 7 m).
nbv::OccupancyMap corridorWithTwoOpenings(bool third = false)
{
    std::vector<std::string> rows = {std::string(240, '?'), std::string(240, '#')};
    for (int row = 0; row < 5; ++row)
        rows.push_back('#' + std::string(238, '.') + '#');
    rows.push_back(std::string(240, '#'));
    for (int column = 76; column < 84; ++column)
        rows[1][column] = '.';
    for (int column = 196; column < 204; ++column)
        rows[1][column] = '.';
    if (third)
        rows[1][140] = rows[1][141] = '.';
    return nbv_test::mapFromRows(rows);
}
}  // namespace

TEST(ClusterAssignment, GivesEachRobotAClusterWithTheLeastSumOfPaths)
{
    // Robot 0 at 5 m is nearest to the opening at 4 m, but robot 1 at 3.9 m is nearer still: 0 goes to 10 m.
    const nbv::OccupancyMap map = corridorWithTwoOpenings();
    ClusterAssignment assignment;
    const auto targets = assignment.assign(map, {Position(5.0, 0.15), Position(3.9, 0.15)});
    ASSERT_EQ(targets.size(), 2u);
    ASSERT_TRUE(targets[0] && targets[1]);
    EXPECT_NEAR(targets[0]->x(), 10.0, 0.3);
    EXPECT_NEAR(targets[1]->x(), 4.0, 0.3);
}

TEST(ClusterAssignment, LeavesARobotWithoutAClusterWhenThereAreTooFew)
{
    const nbv::OccupancyMap map = corridorWithTwoOpenings(true);  // the third opening is too short to count
    ClusterAssignment assignment;
    const auto targets = assignment.assign(map, {Position(2.0, 0.15), Position(7.0, 0.15), Position(11.0, 0.15)});
    ASSERT_EQ(targets.size(), 3u);
    EXPECT_TRUE(targets[0] && targets[2]);
    EXPECT_FALSE(targets[1]);  // the robot between the two openings is dearer to send to either than its neighbours
    EXPECT_NEAR(targets[0]->x(), 4.0, 0.3);
    EXPECT_NEAR(targets[2]->x(), 10.0, 0.3);
}

TEST(ClusterAssignment, SendsNoRobotToAClusterNoPathReaches)
{
    const nbv::OccupancyMap map = corridorWithTwoOpenings();
    ClusterAssignment assignment;
    const auto targets = assignment.assign(map, {Position(5.0, 1.0)});  // in the unknown, off the corridor
    ASSERT_EQ(targets.size(), 1u);
    EXPECT_FALSE(targets[0]);
}
