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

TEST(TeamStarts, TheMapsStartPosesGoWithItsStartPose)
{
    nbv::WorldFile world = roomWithPillar();
    world.defaults.start_poses = {nbv::Pose2{0.5, 1.5, 1.0}};
    nbv::EpisodeOverrides overrides;
    overrides.exact = true;
    overrides.robots = 2;
    // The first start drawn from the seed: the map's start_poses do not go with it, the teammate is set down near it.
    const nbv::EpisodeConfig drawn = nbv::episodeConfigFor(world, 3, overrides);
    ASSERT_EQ(drawn.teammate_starts.size(), 1u);
    EXPECT_NEAR((drawn.teammate_starts[0].position() - drawn.start.position()).norm(), 1.0, 0.1);
    // With the map's start_pose, robot 1 starts at the map's start_poses[0].
    world.defaults.start_pose = nbv::Pose2{0.5, 0.5, 0.0};
    const nbv::EpisodeConfig mapped = nbv::episodeConfigFor(world, 3, overrides);
    EXPECT_EQ(mapped.teammate_starts[0].y_m, 1.5);
    EXPECT_EQ(mapped.teammate_starts[0].yaw_rad, 1.0);
    // nbv_benchmark's settings for the map (its own start wins) give the same starts.
    const nbv::MapEpisodeSettings settings = nbv::resolveMapSettings(world.defaults, overrides);
    ASSERT_EQ(settings.start.source, nbv::SettingSource::Sidecar);
    const nbv::EpisodeConfig swept = nbv::episodeConfigFor(world, 3, settings.asOverrides());
    ASSERT_EQ(swept.teammate_starts.size(), 1u);
    EXPECT_EQ(swept.teammate_starts[0].y_m, 1.5);
    EXPECT_EQ(swept.start.x_m, 0.5);
}

TEST(TeamStarts, AFirstStartInAWallIsRefusedAsSuch)
{
    nbv::EpisodeOverrides overrides;
    overrides.robots = 2;
    overrides.start = nbv::Pose2{1.6, 1.0, 0.0};  // in the pillar
    const nbv::WorldFile world = roomWithPillar();
    const nbv::EpisodeConfig config = nbv::episodeConfigFor(world, 1, overrides);
    try
    {
        nbv::requireStartOnMap(world, config, "--start");
        FAIL() << "a start in the pillar was taken";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find("puts the robot inside or against a wall"), std::string::npos)
            << error.what();
    }
    overrides.start = nbv::Pose2{0.5, 0.5, 0.0};
    overrides.teammate_starts = {nbv::Pose2{0.5, 1.0, 0.0}, nbv::Pose2{0.5, 1.5, 0.0}};
    EXPECT_THROW(nbv::episodeConfigFor(world, 1, overrides), std::invalid_argument);  // 3 starts for a team of 2
}

TEST(TeamStarts, WhetherStartsTouchIsDecidedAsGivenNotAsJittered)
{
    const nbv::WorldFile world = roomWithPillar();
    nbv::EpisodeOverrides overrides;
    overrides.robots = 2;
    overrides.start = nbv::Pose2{0.5, 0.5, 0.0};
    for (unsigned seed = 1; seed <= 20; ++seed)
    {
        overrides.teammate_starts = {nbv::Pose2{0.5, 1.0, 0.0}};  // just the spacing apart: taken for every seed
        const nbv::EpisodeConfig config = nbv::episodeConfigFor(world, seed, overrides);
        EXPECT_NO_THROW(nbv::requireStartOnMap(world, config, "--start")) << "seed " << seed;
        EXPECT_GE((config.teammate_starts[0].position() - config.start.position()).norm(), nbv::startSpacing(config))
            << "seed " << seed;
        overrides.teammate_starts = {nbv::Pose2{0.5, 0.99, 0.0}};  // 1 cm short: refused for every seed
        EXPECT_THROW(nbv::episodeConfigFor(world, seed, overrides), std::runtime_error) << "seed " << seed;
    }
}
