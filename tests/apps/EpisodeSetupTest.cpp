#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "TestMaps.hpp"
#include "nbv/session/EpisodeSetup.hpp"

namespace
{
/// A 2 m x 2 m room at the origin with a pillar in the middle of its right half.
nbv::WorldFile roomWithPillar()
{
    std::vector<std::string> rows = nbv_test::filledRows(40, 40, '.');
    for (int row = 16; row < 24; ++row)
        rows[row].replace(28, 8, 8, '#');
    return nbv::WorldFile{"room.yaml", nbv_test::worldFromRows(rows), {}};
}

nbv::EpisodeConfig startingAt(double x_m, double y_m)
{
    nbv::EpisodeConfig config;
    config.start = nbv::Pose2{x_m, y_m, 0.0};
    return config;
}

/// The message requireStartOnMap refuses the start with, or "" when it takes it.
std::string refusal(double x_m, double y_m)
{
    try
    {
        nbv::requireStartOnMap(roomWithPillar(), startingAt(x_m, y_m), "--start");
    }
    catch (const std::runtime_error &error)
    {
        return error.what();
    }
    return "";
}
}  // namespace

TEST(StartOnMap, TakesAStartWithRoomForTheRobot)
{
    EXPECT_EQ(refusal(0.6, 1.0), "");
}

TEST(StartOnMap, RefusesAStartInAWallNamingTheMap)
{
    EXPECT_EQ(refusal(1.6, 1.0), "--start (1.60, 1.00) puts the robot inside or against a wall of map 'room.yaml'");
}

TEST(StartOnMap, RefusesAStartOutsideTheMapWithItsExtent)
{
    EXPECT_EQ(refusal(5.0, -1.0),
              "--start (5.00, -1.00) lies outside map 'room.yaml' (x 0.00 .. 2.00 m, y 0.00 .. 2.00 m)");
}

TEST(StartOnMap, RefusesAStartFarOffTheMap)
{
    EXPECT_NE(refusal(1e300, 1.0).find("lies outside map 'room.yaml'"), std::string::npos);
}

TEST(JitteredStart, MovesAGivenStartALittleForEachSeed)
{
    const nbv::WorldFile room = roomWithPillar();
    const nbv::EpisodeConfig config = startingAt(0.5, 0.5);
    const nbv::Pose2 first = nbv::jitteredStart(room.world, config.start, config, 1);
    const nbv::Pose2 again = nbv::jitteredStart(room.world, config.start, config, 1);
    const nbv::Pose2 other = nbv::jitteredStart(room.world, config.start, config, 2);
    EXPECT_EQ(first.x_m, again.x_m);
    EXPECT_EQ(first.yaw_rad, again.yaw_rad);
    EXPECT_NE(first.x_m, other.x_m);
    for (const nbv::Pose2 &start : {first, other})
    {
        EXPECT_LT((start.position() - config.start.position()).norm(), 5.0 * config.start_jitter_m);
        EXPECT_LT(std::abs(start.yaw_rad), 5.0 * config.start_jitter_yaw_rad);
        EXPECT_FALSE(room.world.diskCollides(start.position(), config.robot.radius_m));
    }
}

TEST(JitteredStart, LeavesAStartWithoutRoomForTheCheckToRefuse)
{
    // A start in the pillar stays where it was given, so that requireStartOnMap names it as given.
    const nbv::WorldFile room = roomWithPillar();
    const nbv::EpisodeConfig config = startingAt(1.6, 1.0);
    const nbv::Pose2 start = nbv::jitteredStart(room.world, config.start, config, 1);
    EXPECT_EQ(start.x_m, 1.6);
    EXPECT_EQ(start.y_m, 1.0);
}

TEST(EpisodeConfigFor, JittersAGivenStartUnlessExact)
{
    const nbv::WorldFile room = roomWithPillar();
    nbv::EpisodeOverrides overrides;
    overrides.start = nbv::Pose2{0.5, 0.5, 0.0};
    const nbv::EpisodeConfig realistic = nbv::episodeConfigFor(room, 4, overrides);
    EXPECT_FALSE(realistic.exact);
    EXPECT_NE(realistic.start.x_m, 0.5);
    overrides.exact = true;
    const nbv::EpisodeConfig exact = nbv::episodeConfigFor(room, 4, overrides);
    EXPECT_TRUE(exact.exact);
    EXPECT_EQ(exact.start.x_m, 0.5);
    EXPECT_EQ(exact.start.yaw_rad, 0.0);
}
