#include <gtest/gtest.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/map/ScanMatcher.hpp"
#include "nbv/sim/LaserScanner.hpp"
#include "nbv/sim/Localization.hpp"

namespace
{
/// A 6 m x 4 m room at 0.05 m with a pillar and a wall stub, so that no direction is featureless, lying off the
/// map's cells by a fraction of a cell, as an episode's world does (a wall on a cell boundary is seen a cell thick).
nbv::World room()
{
    std::vector<std::string> rows(80, std::string(120, '.'));
    for (int column = 0; column < 120; ++column)
        rows[0][column] = rows[79][column] = '#';
    for (auto &row : rows)
        row[0] = row[119] = '#';
    for (int row = 30; row < 40; ++row)
        for (int column = 70; column < 78; ++column)
            rows[row][column] = '#';
    for (int row = 62; row < 79; ++row)
        rows[row][100] = '#';
    return nbv_test::worldFromRows(rows, 0.05).translated(nbv::Position(0.0185, 0.0305));
}

/// The room mapped by exact scans from a few poses.
nbv::OccupancyMap mappedRoom(const nbv::World &world)
{
    nbv::OccupancyMap map(
        nbv::GridGeometry::covering(world.geometry().minCorner(), world.geometry().maxCorner(), 0.05));
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    for (const nbv::Pose2 &pose : {nbv::Pose2{1.5, 1.5, 0.0}, nbv::Pose2{4.5, 1.0, 2.0}, nbv::Pose2{2.0, 3.0, -1.0}})
        for (int turn = 0; turn < 3; ++turn)
        {
            const nbv::Pose2 turned{pose.x_m, pose.y_m, pose.yaw_rad + turn * 2.1};
            map.insertScan(turned, laser.scan(world, turned));
        }
    return map;
}

}  // namespace

TEST(ScanMatcher, MovesAGuessTowardsThePoseTheScanWasTakenFrom)
{
    const nbv::World world = room();
    const nbv::OccupancyMap map = mappedRoom(world);
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    const nbv::Pose2 truth{2.6, 1.8, 0.4};
    const nbv::LaserScan scan = laser.scan(world, truth);
    // The errors a scan's odometry brings (a scan every 0.1 s): a centimetre or two, a degree.
    for (const nbv::Pose2 &offset : {nbv::Pose2{0.02, -0.015, 0.01}, nbv::Pose2{-0.02, 0.01, -0.015},
                                     nbv::Pose2{0.0, 0.02, 0.0}, nbv::Pose2{0.0, 0.0, 0.02}})
    {
        const nbv::Pose2 guess{truth.x_m + offset.x_m, truth.y_m + offset.y_m, truth.yaw_rad + offset.yaw_rad};
        const std::optional<nbv::Pose2> matched = nbv::matchScan(map, scan, guess);
        ASSERT_TRUE(matched) << "offset " << offset.x_m << ", " << offset.y_m << ", " << offset.yaw_rad;
        // The guess is a prior too: a match moves most of the way, not all of it, in one scan.
        const double guess_off_m = std::hypot(offset.x_m, offset.y_m);
        const double matched_off_m = std::hypot(matched->x_m - truth.x_m, matched->y_m - truth.y_m);
        EXPECT_LT(matched_off_m, 0.6 * guess_off_m + 0.01);  // within a fifth of a cell
        EXPECT_LT(std::abs(matched->yaw_rad - truth.yaw_rad), 0.6 * std::abs(offset.yaw_rad) + 0.005);
    }
}

TEST(ScanMatcher, GivesNothingOnAnUnknownMap)
{
    const nbv::World world = room();
    const nbv::OccupancyMap empty(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.05, 130, 90));
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    EXPECT_FALSE(nbv::matchScan(empty, laser.scan(world, nbv::Pose2{2.0, 2.0, 0.0}), nbv::Pose2{2.0, 2.0, 0.0}));
}

TEST(ScanMatcher, KeepsTheOdometryOfARobotDrivingRoundTheRoomOnTrack)
{
    const nbv::World world = room();
    nbv::OccupancyMap map(
        nbv::GridGeometry::covering(world.geometry().minCorner(), world.geometry().maxCorner(), 0.05));
    nbv::LaserScanner laser(nbv::LaserConfig::hokuyoUst05lx(), 3);
    nbv::Localization believed(nbv::LocalizationMode::ScanMatching, nbv::OdometryNoise{}, nbv::Pose2{1.0, 1.0, 0.0}, 5);
    nbv::Localization odometry(nbv::LocalizationMode::Odometry, nbv::OdometryNoise{}, nbv::Pose2{1.0, 1.0, 0.0}, 5);
    nbv::Pose2 truth{1.0, 1.0, 0.0};
    double worst_m = 0.0;
    for (int step = 0; step < 600; ++step)  // 60 s at 0.3 m/s round an ellipse
    {
        const double t = step * 0.1;
        const nbv::Pose2 next{3.0 - 2.0 * std::cos(0.1 * t), 2.0 - 1.0 * std::sin(0.1 * t) - 0.0,
                              std::atan2(-0.1 * std::cos(0.1 * t), 0.2 * std::sin(0.1 * t))};
        believed.onMotion(truth, next);
        odometry.onMotion(truth, next);
        truth = next;
        const nbv::LaserScan scan = laser.scan(world, truth);
        believed.onScan(map, scan);
        map.insertScan(believed.pose(), scan);
        worst_m = std::max(worst_m, std::hypot(believed.pose().x_m - truth.x_m, believed.pose().y_m - truth.y_m));
    }
    const double odometry_error_m = std::hypot(odometry.pose().x_m - truth.x_m, odometry.pose().y_m - truth.y_m);
    EXPECT_LT(worst_m, 0.05) << "odometry alone ends " << odometry_error_m << " m off";
}
