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

TEST(LaserScanner, TheHokuyoModelBlursRangesAsItsDataSheetSays)
{
    // A wall 3 m ahead, seen 20 times: the ranges spread by the model's 10 mm around the truth.
    const nbv::World world = nbv_test::worldFromRows(nbv_test::filledRows(200, 100, '.'), 0.05);
    LaserConfig config = LaserConfig::hokuyoUst05lx();
    config.dropout_probability = 0.0;
    config.grazing_dropout_probability = 0.0;
    LaserScanner laser(config, 3);
    double sum = 0.0, sum_of_squares = 0.0;
    int count = 0;
    for (int scan_index = 0; scan_index < 20; ++scan_index)
    {
        const nbv::LaserScan scan = laser.scan(world, Pose2{7.0, 2.5, 0.0});
        const double truth = LaserScanner(config.exact()).scan(world, Pose2{7.0, 2.5, 0.0}).ranges_m[360];
        const double error = scan.ranges_m[360] - truth;
        sum += error;
        sum_of_squares += error * error;
        ++count;
    }
    const double mean = sum / count;
    EXPECT_NEAR(mean, 0.0, 0.008);
    EXPECT_NEAR(std::sqrt(sum_of_squares / count - mean * mean), 0.01, 0.005);
}

TEST(LaserScanner, LosesBeamsAtGrazingIncidenceMoreThanHeadOn)
{
    // A 10 m x 2 m hall, the robot 0.3 m above its south wall looking north: the beam straight ahead hits the north
    // wall head-on, beams 60 to 84 hit the south wall 80 to 88 degrees off its normal (2 to 10 degrees from it).
    std::vector<std::string> rows(40, "#" + std::string(198, '.') + "#");
    rows.front() = rows.back() = std::string(200, '#');
    const nbv::World world = nbv_test::worldFromRows(rows, 0.05);
    LaserConfig config = LaserConfig::hokuyoUst05lx();
    config.dropout_probability = 0.0;
    LaserScanner laser(config, 7);
    int head_on_lost = 0, grazing_lost = 0, grazing_beams = 0;
    for (int scan_index = 0; scan_index < 50; ++scan_index)
    {
        const nbv::LaserScan scan = laser.scan(world, Pose2{5.0, 0.3, nbv::kPi / 2.0});
        head_on_lost += scan.isDropout(360) ? 1 : 0;
        for (std::size_t beam = 60; beam <= 84; ++beam)
        {
            ++grazing_beams;
            grazing_lost += scan.isDropout(beam) ? 1 : 0;
        }
    }
    // Beyond 70 degrees the loss grows linearly to 50 % at 90: 25 to 45 % here, none head-on.
    EXPECT_EQ(head_on_lost, 0);
    EXPECT_GT(grazing_lost, grazing_beams / 5);
    EXPECT_LT(grazing_lost, grazing_beams / 2);
}

TEST(LaserScanner, MeasuresNothingCloserThanItsMinimumRange)
{
    const nbv::World world = nbv_test::worldFromRows({"#####", "#...#", "#####"}, 0.02);
    LaserConfig config = LaserConfig{}.exact();
    config.range_min_m = 0.06;
    LaserScanner laser(config);
    // 0.03 m from the wall ahead: no measurement there, but the beams along the corridor still see its far walls.
    const nbv::LaserScan scan = laser.scan(world, Pose2{0.05, 0.03, -nbv::kPi / 2.0});
    EXPECT_TRUE(scan.isDropout(360));
    EXPECT_FALSE(scan.isReturn(360));
}

TEST(LaserScanner, TheExactSensorHasNoErrors)
{
    EXPECT_TRUE(LaserConfig{}.isExact());
    EXPECT_FALSE(LaserConfig::hokuyoUst05lx().isExact());
    EXPECT_TRUE(LaserConfig::hokuyoUst05lx().exact().isExact());
    LaserConfig bad = LaserConfig::hokuyoUst05lx();
    bad.dropout_probability = 1.5;
    EXPECT_THROW(LaserScanner{bad}, std::invalid_argument);
    bad = LaserConfig::hokuyoUst05lx();
    bad.range_min_m = bad.range_max_m;
    EXPECT_THROW(LaserScanner{bad}, std::invalid_argument);
}
