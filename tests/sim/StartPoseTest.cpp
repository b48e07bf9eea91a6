#include <gtest/gtest.h>

#include <set>

#include "TestMaps.hpp"
#include "nbv/common/Footprint.hpp"
#include "nbv/sim/StartPose.hpp"

namespace
{
/// A 2 x 1 m room on the left and a sealed 1 x 0.5 m closet on the right, at 0.05 m.
nbv::World roomAndCloset()
{
    std::vector<std::string> rows = nbv_test::filledRows(64, 24, '#');
    for (int row = 2; row < 22; ++row)
        for (int column = 2; column < 42; ++column)
            rows[row][column] = '.';
    for (int row = 8; row < 18; ++row)
        for (int column = 44; column < 62; ++column)
            rows[row][column] = '.';
    return nbv_test::worldFromRows(rows);
}

}  // namespace

TEST(StartPose, TheSameSeedGivesTheSamePose)
{
    const nbv::World world = roomAndCloset();
    const nbv::Pose2 a = nbv::chooseStartPose(world, 0.2, 7);
    const nbv::Pose2 b = nbv::chooseStartPose(world, 0.2, 7);
    EXPECT_EQ(a.x_m, b.x_m);
    EXPECT_EQ(a.y_m, b.y_m);
    EXPECT_EQ(a.yaw_rad, b.yaw_rad);
}

TEST(StartPose, StartsWithClearanceInTheLargestRegion)
{
    const nbv::World world = roomAndCloset();
    std::set<std::pair<double, double>> distinct;
    for (unsigned seed = 0; seed < 50; ++seed)
    {
        const nbv::Pose2 pose = nbv::chooseStartPose(world, 0.2, seed);
        EXPECT_FALSE(world.diskCollides(pose.position(), 0.2)) << "seed " << seed;
        EXPECT_LT(pose.x_m, 2.1) << "seed " << seed << " started in the closet";
        EXPECT_GE(pose.yaw_rad, -nbv::kPi);
        EXPECT_LT(pose.yaw_rad, nbv::kPi);
        distinct.insert({pose.x_m, pose.y_m});
    }
    EXPECT_GT(distinct.size(), 40u);
}

TEST(StartPose, RefusesAMapWithoutRoom)
{
    EXPECT_THROW(nbv::chooseStartPose(roomAndCloset(), 1.0, 1), std::invalid_argument);
}

TEST(StartPose, FindsRoomInACorridorTwoCellsWideOnACoarseGrid)
{
    // 1 m cells: each corridor cell's centre lies 0.5 m from the nearest wall square, room for the 0.35 m a start
    // keeps, although the centres of the wall cells beside it are only 1 m away.
    const nbv::World maze = nbv_test::worldFromRows(
        {
            "########",
            "#......#",
            "#......#",
            "####..##",
            "#......#",
            "#......#",
            "########",
        },
        1.0);
    const double clearance = nbv::Footprint(0.2, 1.0).startClearance();
    for (unsigned seed = 0; seed < 10; ++seed)
    {
        const nbv::Pose2 pose = nbv::chooseStartPose(maze, clearance, seed);
        EXPECT_FALSE(maze.isWallAt(pose.position())) << "seed " << seed;
        EXPECT_FALSE(maze.diskCollides(pose.position(), clearance)) << "seed " << seed;
    }
    // The roomiest cells, at the passage between the two halves, lie 0.71 m from the nearest corner of a wall.
    EXPECT_THROW(nbv::chooseStartPose(maze, 0.75, 1), std::invalid_argument);
}

TEST(StartPose, SetsATeamDownTogetherInTheFirstRobotsRegion)
{
    const nbv::World world = roomAndCloset();
    const nbv::Pose2 first{0.5, 0.5, 0.3};
    const std::vector<nbv::Pose2> teammates = nbv::teammateStartPoses(world, first, 2, 0.25, 0.5);
    ASSERT_EQ(teammates.size(), 2u);
    std::vector<nbv::Position> all{first.position()};
    for (const nbv::Pose2 &start : teammates)
    {
        EXPECT_LT(start.x_m, 2.1) << "in the room, not the closet";
        EXPECT_FALSE(world.diskCollides(start.position(), 0.25));
        EXPECT_EQ(start.yaw_rad, first.yaw_rad);
        for (const nbv::Position &other : all)
            EXPECT_GE((other - start.position()).norm(), 0.5);
        all.push_back(start.position());
    }
    // The same call gives the same starts, and places already taken are kept apart from too.
    const std::vector<nbv::Pose2> again = nbv::teammateStartPoses(world, first, 2, 0.25, 0.5);
    EXPECT_EQ(again.front().x_m, teammates.front().x_m);
    const std::vector<nbv::Pose2> around =
        nbv::teammateStartPoses(world, first, 1, 0.25, 0.5, {teammates.front().position()});
    EXPECT_GE((around.front().position() - teammates.front().position()).norm(), 0.5);
    EXPECT_THROW(nbv::teammateStartPoses(world, first, 40, 0.25, 0.5), std::invalid_argument);
}
