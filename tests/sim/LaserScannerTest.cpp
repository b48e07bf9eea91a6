#include <gtest/gtest.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/sim/LaserScanner.hpp"

using nbv::LaserConfig;
using nbv::LaserScanner;
using nbv::Pose2;

TEST(LaserScanner, HasThePapersGeometry)
{
    const nbv::World world = nbv_test::worldFromRows(nbv_test::filledRows(20, 20, '.'), 1.0);
    LaserScanner laser;
    const nbv::LaserScan scan = laser.scan(world, Pose2{10.0, 10.0, 0.0});
    ASSERT_EQ(scan.ranges_m.size(), 720u);
    EXPECT_NEAR(scan.beamAngle(0), -2.0 * nbv::kPi / 3.0, 1e-12);
    EXPECT_NEAR(scan.beamAngle(719), 2.0 * nbv::kPi / 3.0, 1e-12);
    EXPECT_DOUBLE_EQ(scan.range_max_m, 8.0);
    for (std::size_t beam = 0; beam < scan.ranges_m.size(); ++beam)
        EXPECT_FALSE(scan.isReturn(beam));  // the world's edge is 10 m away
}

TEST(LaserScanner, MeasuresTheDistanceToAWallInTheSensorFrame)
{
    const nbv::World world = nbv_test::worldFromRows(
        {
            "#####",
            "#...#",
            "#...#",
            "#...#",
            "#####",
        },
        1.0);
    LaserConfig config;
    config.beam_count = 3;
    config.field_of_view_rad = nbv::kPi;
    LaserScanner laser(config);
    // Heading +y: beam 0 looks along -x, beam 1 along +y, beam 2 along +x.
    const nbv::LaserScan scan = laser.scan(world, Pose2{2.5, 2.5, nbv::kPi / 2.0});
    EXPECT_NEAR(scan.ranges_m[0], 1.5, 1e-9);
    EXPECT_NEAR(scan.ranges_m[1], 1.5, 1e-9);
    EXPECT_NEAR(scan.ranges_m[2], 1.5, 1e-9);
}

TEST(LaserScanner, AddsNoiseOnlyWhenAsked)
{
    const nbv::World world = nbv_test::worldFromRows({"#####", "#...#", "#####"}, 1.0);
    LaserConfig config;
    config.range_noise_std_m = 0.05;
    LaserScanner noisy(config, 5);
    const nbv::LaserScan scan = noisy.scan(world, Pose2{2.5, 1.5, 0.0});
    const std::size_t ahead = 360;
    EXPECT_NE(scan.ranges_m[ahead], 1.5);
    EXPECT_NEAR(scan.ranges_m[ahead], 1.5, 0.3);
}

TEST(LaserScanner, RejectsBadConfiguration)
{
    LaserConfig config;
    config.beam_count = 1;
    EXPECT_THROW(LaserScanner{config}, std::invalid_argument);
    config = LaserConfig{};
    config.range_max_m = 0.0;
    EXPECT_THROW(LaserScanner{config}, std::invalid_argument);
    config = LaserConfig{};
    config.scan_rate_hz = -1.0;
    EXPECT_THROW(LaserScanner{config}, std::invalid_argument);
}
