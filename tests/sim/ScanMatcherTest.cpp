#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "TestMaps.hpp"
#include "nbv/map/ScanMatcher.hpp"
#include "nbv/map/ScanPointMap.hpp"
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

/// The room's returns from exact scans at a few poses.
nbv::ScanPointMap mappedRoom(const nbv::World &world)
{
    nbv::ScanPointMap map;
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    for (const nbv::Pose2 &pose : {nbv::Pose2{1.5, 1.5, 0.0}, nbv::Pose2{4.5, 1.0, 2.0}, nbv::Pose2{2.0, 3.0, -1.0}})
        for (int turn = 0; turn < 3; ++turn)
        {
            const nbv::Pose2 turned{pose.x_m, pose.y_m, pose.yaw_rad + turn * 2.1};
            map.insert(turned, laser.scan(world, turned));
        }
    return map;
}

/// The inverse covariance of a guess known to `position_m` and `heading_rad` (one standard deviation).
Eigen::Matrix3d knownTo(double position_m, double heading_rad)
{
    return Eigen::Vector3d(1.0 / (position_m * position_m), 1.0 / (position_m * position_m),
                           1.0 / (heading_rad * heading_rad))
        .asDiagonal();
}

}  // namespace

TEST(ScanMatcher, MovesAGuessTowardsThePoseTheScanWasTakenFrom)
{
    const nbv::World world = room();
    const nbv::ScanPointMap map = mappedRoom(world);
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    const nbv::Pose2 truth{2.6, 1.8, 0.4};
    const nbv::LaserScan scan = laser.scan(world, truth);
    // The errors a scan's odometry brings (a scan every 0.1 s): a centimetre or two, a degree.
    for (const nbv::Pose2 &offset : {nbv::Pose2{0.02, -0.015, 0.01}, nbv::Pose2{-0.02, 0.01, -0.015},
                                     nbv::Pose2{0.0, 0.02, 0.0}, nbv::Pose2{0.0, 0.0, 0.02}})
    {
        const nbv::Pose2 guess{truth.x_m + offset.x_m, truth.y_m + offset.y_m, truth.yaw_rad + offset.yaw_rad};
        const std::optional<nbv::ScanMatch> matched = nbv::matchScan(map, scan, guess, knownTo(0.03, 0.03));
        ASSERT_TRUE(matched) << "offset " << offset.x_m << ", " << offset.y_m << ", " << offset.yaw_rad;
        EXPECT_LT(std::hypot(matched->pose.x_m - truth.x_m, matched->pose.y_m - truth.y_m), 0.003);
        EXPECT_LT(std::abs(matched->pose.yaw_rad - truth.yaw_rad), 0.002);
        // The scan's hundreds of returns know the pose far better than the guess did.
        EXPECT_GT(matched->information.determinant(), 1e6 * knownTo(0.03, 0.03).determinant());
        EXPECT_GT(matched->returns_used, 300u);
    }
}

TEST(ScanMatcher, GivesNothingOnAnEmptyMap)
{
    const nbv::World world = room();
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    const nbv::Pose2 pose{2.0, 2.0, 0.0};
    EXPECT_FALSE(nbv::matchScan(nbv::ScanPointMap{}, laser.scan(world, pose), pose, knownTo(0.01, 0.01)));
}

TEST(ScanMatcher, RefusesAMatchFurtherFromTheGuessThanTheConfigAllows)
{
    const nbv::World world = room();
    const nbv::ScanPointMap map = mappedRoom(world);
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    const nbv::LaserScan scan = laser.scan(world, nbv::Pose2{2.6, 1.8, 0.4});
    const nbv::Pose2 guess{2.63, 1.8, 0.4};
    nbv::ScanMatchingConfig config;
    config.max_correction_m = 0.01;
    EXPECT_FALSE(nbv::matchScan(map, scan, guess, knownTo(0.1, 0.1), config));
    config.max_correction_m = 0.05;
    EXPECT_TRUE(nbv::matchScan(map, scan, guess, knownTo(0.1, 0.1), config));
}

TEST(ScanMatcher, HoldsTheGuessAlongACorridorWhoseWallsDoNotPinIt)
{
    // Two long parallel walls and nothing else in the laser's range: across the corridor the walls fix the pose,
    // along it nothing does, and the guess (the odometry) must stand there rather than the match sliding away.
    std::vector<std::string> rows(30, std::string(600, '.'));
    for (int column = 0; column < 600; ++column)
        rows[0][column] = rows[29][column] = '#';
    const nbv::World corridor = nbv_test::worldFromRows(rows, 0.05).translated(nbv::Position(0.013, 0.021));
    nbv::ScanPointMap map;
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    for (double x = 8.0; x <= 22.0; x += 1.0)
        map.insert(nbv::Pose2{x, 0.75, 0.0}, laser.scan(corridor, nbv::Pose2{x, 0.75, 0.0}));
    const nbv::Pose2 truth{15.0, 0.74, 0.01};
    const std::optional<nbv::ScanMatch> matched =
        nbv::matchScan(map, laser.scan(corridor, truth), nbv::Pose2{15.03, 0.76, 0.01}, knownTo(0.03, 0.03));
    ASSERT_TRUE(matched);
    EXPECT_NEAR(matched->pose.y_m, truth.y_m, 0.002);  // across: the walls
    EXPECT_NEAR(matched->pose.x_m, 15.03, 0.002);      // along: the guess
    // What the match knows along the corridor is what the guess knew; across it, much more.
    EXPECT_NEAR(matched->information(0, 0), knownTo(0.03, 0.03)(0, 0), 0.01 * knownTo(0.03, 0.03)(0, 0));
    EXPECT_GT(matched->information(1, 1), 100.0 * knownTo(0.03, 0.03)(1, 1));
}

TEST(ScanMatcher, DoesNotMatchAReturnToTheOtherFaceOfAThinWall)
{
    // A room split by a wall one cell (0.05 m) thick, as a door or a partition is. The map holds what a robot saw
    // from below the wall; a scan from above it sees the wall's other face, 0.05 m from the face the map holds, in
    // the same block of voxels, and must not be pulled onto it.
    std::vector<std::string> rows(60, std::string(80, '.'));
    for (int column = 0; column < 80; ++column)
        rows[0][column] = rows[59][column] = rows[30][column] = '#';
    for (auto &row : rows)
        row[0] = row[79] = '#';
    const nbv::World world = nbv_test::worldFromRows(rows, 0.05).translated(nbv::Position(0.011, 0.017));
    nbv::ScanPointMap map;
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    for (const nbv::Pose2 &pose : {nbv::Pose2{1.0, 0.7, 0.5}, nbv::Pose2{3.0, 0.7, 2.6}, nbv::Pose2{2.0, 0.4, 1.57}})
        map.insert(pose, laser.scan(world, pose));
    const nbv::Pose2 above{2.0, 1.7, -1.57};  // looking down at the wall's upper face, 0.15 m above it
    const std::optional<nbv::ScanMatch> matched =
        nbv::matchScan(map, laser.scan(world, above), above, knownTo(0.05, 0.05));
    // No match (the map holds nothing this scan sees), or one that stays where the robot is: not 0.1 m off.
    const double moved_m = matched ? std::hypot(matched->pose.x_m - above.x_m, matched->pose.y_m - above.y_m) : 0.0;
    EXPECT_LT(moved_m, 0.01);
}

TEST(ScanMatcher, KeepsARobotStandingStillWhereItStands)
{
    // Noisy scans from one pose, the map growing from them: the belief must stay put. A map whose voxels kept their
    // own first 4 returns kept those the noise threw across a wall's edge as readily as those on the wall, and the
    // lines, and the robot with them, drifted off the walls by a good part of the noise (1.5 cm, measured by hand).
    const nbv::World world = room();
    nbv::LaserScanner laser(nbv::LaserConfig::hokuyoUst05lx(), 7);
    const nbv::Pose2 standing{1.0, 2.0, -1.57};
    nbv::Localization believed(nbv::LocalizationMode::ScanMatching, nbv::OdometryNoise{}, standing, 5);
    double worst_m = 0.0;
    for (int scan = 0; scan < 100; ++scan)
    {
        believed.onScan(laser.scan(world, standing));
        worst_m = std::max(worst_m, std::hypot(believed.pose().x_m - standing.x_m, believed.pose().y_m - standing.y_m));
    }
    EXPECT_LT(worst_m, 0.004);
}

TEST(ScanPointMap, KeepsTheFirstReturnsOfAVoxelAndFitsNoLineAtACorner)
{
    nbv::ScanPointMap map;
    // A corner at (1.52, 1.52) seen from the origin along its diagonal: walls along x = 1.52 and y = 1.52.
    nbv::LaserScan scan;
    scan.angle_min_rad = 0.0;
    scan.angle_increment_rad = nbv::LaserModel{}.field_of_view_rad / (nbv::LaserModel{}.beam_count - 1);
    scan.range_max_m = 8.0;
    for (double angle = 0.0; angle < nbv::kPi / 2.0; angle += scan.angle_increment_rad)
        scan.ranges_m.push_back(
            std::min(1.52 / std::max(std::cos(angle), 1e-9), 1.52 / std::max(std::sin(angle), 1e-9)));
    for (int scan_count = 0; scan_count < nbv::ScanPointMapConfig{}.scans_per_voxel; ++scan_count)
        map.insert(nbv::Pose2{0.0, 0.0, 0.0}, scan);
    const std::size_t before = map.pointCount();
    map.insert(nbv::Pose2{0.0, 0.0, 0.0}, scan);
    EXPECT_EQ(map.pointCount(), before);  // every voxel the scan reaches has taken its scans: the first ones stay
    const std::optional<nbv::WallLine> wall = map.lineAt(Eigen::Vector2d(1.52, 0.8));
    ASSERT_TRUE(wall);
    EXPECT_NEAR(std::abs(wall->normal.x()), 1.0, 1e-3);
    EXPECT_NEAR(wall->normal.dot(Eigen::Vector2d(1.52, 0.8) - wall->point), 0.0, 1e-3);
    EXPECT_LT(wall->normal.x(), 0.0);                       // it faces the origin, where it was seen from
    EXPECT_FALSE(map.lineAt(Eigen::Vector2d(1.52, 1.52)));  // the corner
    EXPECT_FALSE(map.lineAt(Eigen::Vector2d(1.0, 0.5)));    // open space, no return near
}

TEST(ScanMatcher, RefusesAConfigurationOrAGuessItCannotUse)
{
    const nbv::World world = room();
    const nbv::ScanPointMap map = mappedRoom(world);
    nbv::LaserScanner laser(nbv::LaserConfig{}.exact());
    const nbv::Pose2 pose{2.6, 1.8, 0.4};
    const nbv::LaserScan scan = laser.scan(world, pose);
    const auto refused = [&](const nbv::ScanMatchingConfig &config, const nbv::Pose2 &guess,
                             const Eigen::Matrix3d &information, const std::string &named)
    {
        try
        {
            nbv::matchScan(map, scan, guess, information, config);
            ADD_FAILURE() << "accepted; expected a refusal naming " << named;
        }
        catch (const std::invalid_argument &error)
        {
            EXPECT_NE(std::string(error.what()).find(named), std::string::npos) << error.what();
        }
    };
    nbv::ScanMatchingConfig config;
    config.iterations = 0;
    refused(config, pose, knownTo(0.01, 0.01), "iterations");
    config = {};
    config.beam_stride = 0;
    refused(config, pose, knownTo(0.01, 0.01), "beam_stride");
    config = {};
    config.outlier_distance_m = std::nan("");
    refused(config, pose, knownTo(0.01, 0.01), "outlier_distance_m");
    refused({}, nbv::Pose2{std::nan(""), 1.8, 0.4}, knownTo(0.01, 0.01), "guess");
    Eigen::Matrix3d lopsided = knownTo(0.01, 0.01);
    lopsided(0, 1) = 5.0;
    refused({}, pose, lopsided, "symmetric");
    refused({}, pose, -knownTo(0.01, 0.01), "positive semi-definite");
}

TEST(ScanPointMap, TakesNoReturnFromARangeThatIsNotPositiveOrABeamPastAShorterClearsOnly)
{
    nbv::ScanPointMap map;
    nbv::LaserScan scan;
    scan.angle_min_rad = -1.0;
    scan.angle_increment_rad = 0.01;
    scan.ranges_m.assign(200, -1.0);
    map.insert(nbv::Pose2{}, scan);
    EXPECT_EQ(map.pointCount(), 0u);
    scan.ranges_m.assign(200, 2.0);
    scan.clears_only.assign(50, 1);  // shorter than the ranges: the beams past its end are returns
    map.insert(nbv::Pose2{}, scan);
    EXPECT_EQ(map.pointCount(), 150u);
}

TEST(ScanPointMap, RefusesAConfigurationThatCannotWork)
{
    nbv::ScanPointMapConfig config;
    config.voxel_size_m = 0.0;
    EXPECT_THROW(nbv::ScanPointMap{config}, std::invalid_argument);
    config.voxel_size_m = 1e-12;  // its voxels' coordinates would overflow within metres
    EXPECT_THROW(nbv::ScanPointMap{config}, std::invalid_argument);
    config = {};
    config.scans_per_voxel = 0;
    EXPECT_THROW(nbv::ScanPointMap{config}, std::invalid_argument);
    config = {};
    config.max_flatness = std::nan("");
    EXPECT_THROW(nbv::ScanPointMap{config}, std::invalid_argument);
}

TEST(ScanMatcher, KeepsTheOdometryOfARobotDrivingRoundTheRoomOnTrack)
{
    const nbv::World world = room();
    nbv::LaserScanner laser(nbv::LaserConfig::hokuyoUst05lx(), 3);
    // 60 s at up to 0.2 m/s round an ellipse, a scan every 0.1 s, the first at the start.
    const auto ellipse = [](double t)
    {
        return nbv::Pose2{3.0 - 2.0 * std::cos(0.1 * t), 2.0 - 1.0 * std::sin(0.1 * t),
                          std::atan2(-0.1 * std::cos(0.1 * t), 0.2 * std::sin(0.1 * t))};
    };
    nbv::Pose2 truth = ellipse(0.0);
    nbv::Localization believed(nbv::LocalizationMode::ScanMatching, nbv::OdometryNoise{}, truth, 5);
    nbv::Localization odometry(nbv::LocalizationMode::Odometry, nbv::OdometryNoise{}, truth, 5);
    const auto offOf = [&truth](const nbv::Localization &localization)
    { return std::hypot(localization.pose().x_m - truth.x_m, localization.pose().y_m - truth.y_m); };
    double worst_m = 0.0, odometry_worst_m = 0.0;
    believed.onScan(laser.scan(world, truth));
    for (int step = 1; step <= 600; ++step)
    {
        const nbv::Pose2 next = ellipse(step * 0.1);
        believed.onMotion(truth, next);
        odometry.onMotion(truth, next);
        truth = next;
        believed.onScan(laser.scan(world, truth));
        worst_m = std::max(worst_m, offOf(believed));
        odometry_worst_m = std::max(odometry_worst_m, offOf(odometry));
    }
    EXPECT_LT(worst_m, 0.01) << "odometry alone comes " << odometry_worst_m << " m off";
    EXPECT_GT(odometry_worst_m, 2.0 * worst_m);
    // The belief knows it is known to a few millimetres; odometry alone keeps no covariance.
    EXPECT_LT((believed.covariance().topLeftCorner<2, 2>().trace()), 0.005 * 0.005);
    EXPECT_EQ(odometry.covariance(), Eigen::Matrix3d::Zero());
}
