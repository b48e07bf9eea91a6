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
