#include <gtest/gtest.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/sim/ReferenceRoute.hpp"

using nbv::Position;

namespace
{
/// The time of one look around at the default limits: 120 degrees (the 240-degree laser's blind sector) at 1 rad/s,
/// plus 0.5 s to reach that rate at 2 rad/s^2 and to stop from it.
const double kLookAround_s = 2.0 * nbv::kPi / 3.0 + 0.5;

/// A corridor 10 m long at 0.1 m whose free rows 3 to 7 leave room for the robot's centre (navigation radius
/// 0.24 m) on row 5 only, y = 0.55 m, the row of the viewpoint lattice (every fifth cell).
nbv::World corridor()
{
    std::vector<std::string> rows = nbv_test::filledRows(102, 11, '#');
    for (int row = 3; row <= 7; ++row)
        for (int column = 1; column <= 100; ++column)
            rows[10 - row][column] = '.';
    return nbv_test::worldFromRows(rows, 0.1);
}

nbv::ReferenceRouteConfig configWithRange(double range_m)
{
    nbv::EpisodeConfig episode;
    episode.map_resolution_m = 0.1;
    episode.laser.range_max_m = range_m;
    return nbv::referenceRouteConfigFor(episode);
}

}  // namespace

TEST(ReferenceRoute, StopToStopTimeIsTrapezoidalOrTriangular)
{
    // 3 m at 0.3 m/s and 0.5 m/s^2: 0.6 s to reach the speed over 0.09 m, the same to brake, 2.82 m at 0.3 m/s.
    EXPECT_NEAR(nbv::stopToStopTime(3.0, 0.3, 0.5), 10.6, 1e-12);
    // 0.08 m never reaches the speed: 0.04 m accelerating and 0.04 m braking, 0.4 s each.
    EXPECT_NEAR(nbv::stopToStopTime(0.08, 0.3, 0.5), 0.8, 1e-12);
    EXPECT_DOUBLE_EQ(nbv::stopToStopTime(0.0, 0.3, 0.5), 0.0);
}

TEST(ReferenceRoute, SmallRoomIsSeenFromTheStart)
{
    // A 3 x 3 m room: the 8 m laser sees it all from the middle, so the route is the start and one look around.
    std::vector<std::string> rows = nbv_test::filledRows(32, 32, '#');
    for (int row = 1; row <= 30; ++row)
        rows[row] = "#" + std::string(30, '.') + "#";
    const nbv::World room = nbv_test::worldFromRows(rows, 0.1);
    const nbv::ReferenceRoutes reference =
        nbv::computeReferenceRoutes(room, nbv::Pose2{1.55, 1.55, 0.0}, configWithRange(8.0));
    ASSERT_EQ(reference.routes.size(), 2u);
    const nbv::ReferenceRoute &route = reference.routes.front();
    EXPECT_TRUE(route.reached);
    EXPECT_EQ(route.viewpoints.size(), 1u);
    EXPECT_DOUBLE_EQ(route.path_length_m, 0.0);
    EXPECT_NEAR(route.time(), kLookAround_s, 1e-9);
}

TEST(ReferenceRoute, CorridorIsDrivenStraightToTheFarEnd)
{
    // With a 3 m laser from x = 0.55 m the start sees to x = 3.55 m; any other view sees at most 6 m of the 10.2 m
    // from wall to wall, so 99 % takes at least two more views, all on the centre line, driven left to right.
    const nbv::World world = corridor();
    const nbv::ReferenceRoutes reference =
        nbv::computeReferenceRoutes(world, nbv::Pose2{0.55, 0.55, 0.0}, configWithRange(3.0));
    const nbv::ReferenceRoute &route = reference.routes.back();
    ASSERT_TRUE(route.reached);
    ASSERT_GE(route.viewpoints.size(), 3u);
    for (std::size_t k = 1; k < route.viewpoints.size(); ++k)
    {
        EXPECT_DOUBLE_EQ(route.viewpoints[k].y(), 0.55);
        EXPECT_GT(route.viewpoints[k].x(), route.viewpoints[k - 1].x());
    }
    for (const Position &point : route.path)
        EXPECT_DOUBLE_EQ(point.y(), 0.55);
    // The far end wall is at 10.1 m; the last view must be within the laser's 3 m of what is left of it to see.
    EXPECT_GT(route.viewpoints.back().x(), 6.5);
    const double length_m = route.viewpoints.back().x() - 0.55;
    EXPECT_NEAR(route.path_length_m, length_m, 1e-9);
    // By hand: each leg from standstill to standstill (0.6 s more than at full speed); looking around, a turn of
    // 120 degrees at every view and a turn back to the corridor's heading after each but the last; stopping only,
    // never a turn (the robot starts facing along the corridor).
    const double legs = static_cast<double>(route.viewpoints.size() - 1);
    EXPECT_NEAR(route.drive_time_s, length_m / 0.3 + 0.6 * legs, 1e-9);
    EXPECT_NEAR(route.turn_time_s, route.looks_around ? kLookAround_s * (2.0 * legs + 1.0) : 0.0, 1e-9);
    EXPECT_LE(route.time_to_share_s, route.time());
    // The 90 % route is a part of the way.
    EXPECT_LE(reference.routes.front().path_length_m, route.path_length_m);
}

TEST(ReferenceRoute, GreedyCoverReachesTheShareOfTheObservableArea)
{
    // Four 3 x 3 m rooms at 0.1 m, joined by 1 m doors, and a 4 m laser: no view sees everything.
    std::vector<std::string> rows = nbv_test::filledRows(62, 62, '#');
    for (int row = 1; row <= 60; ++row)
        for (int column = 1; column <= 60; ++column)
            if ((row != 31 && column != 31) || std::abs(row - 15) < 5 || std::abs(row - 46) < 5 ||
                std::abs(column - 15) < 5)
                rows[row][column] = '.';
    const nbv::World world = nbv_test::worldFromRows(rows, 0.1);
    const nbv::ReferenceRouteConfig config = configWithRange(4.0);
    const nbv::Pose2 start{1.05, 1.05, 0.0};
    const nbv::ReferenceRoutes reference = nbv::computeReferenceRoutes(world, start, config);
    const nbv::ObservableArea observable(world, world.geometry(), start.position(), config.observability);
    EXPECT_DOUBLE_EQ(reference.observable_area_m2, observable.area());
    for (const nbv::ReferenceRoute &route : reference.routes)
    {
        EXPECT_TRUE(route.reached) << route.share;
        EXPECT_GE(route.seen_share, route.share);
        EXPECT_GT(route.viewpoints.size(), 2u);
        EXPECT_GT(route.path_length_to_share_m, 0.0);
        EXPECT_LE(route.path_length_to_share_m, route.path_length_m);
        EXPECT_LE(route.time_to_share_s, route.time());
        // Every point of the path keeps the body clear of the walls (sampled every 2 cm), and every viewpoint has
        // room for the navigation footprint.
        for (std::size_t k = 1; k < route.path.size(); ++k)
        {
            const Position step = route.path[k] - route.path[k - 1];
            const int samples = std::max(1, static_cast<int>(std::ceil(step.norm() / 0.02)));
            for (int s = 0; s <= samples; ++s)
                ASSERT_FALSE(world.diskCollides(route.path[k - 1] + step * (s / double(samples)), 0.2));
        }
        for (const Position &viewpoint : route.viewpoints)
            EXPECT_FALSE(world.diskCollides(viewpoint, config.observability.robot_radius_m - 1e-9));
    }
    EXPECT_LT(reference.routes[0].path_length_to_share_m, reference.routes[1].path_length_to_share_m);
}

TEST(ReferenceRoute, RefusesAStartInAWallOrABadShare)
{
    const nbv::World world = corridor();
    EXPECT_THROW(nbv::computeReferenceRoutes(world, nbv::Pose2{0.05, 0.05, 0.0}, configWithRange(3.0)),
                 std::invalid_argument);
    nbv::ReferenceRouteConfig config = configWithRange(3.0);
    config.shares = {1.5};
    EXPECT_THROW(nbv::computeReferenceRoutes(world, nbv::Pose2{0.55, 0.55, 0.0}, config), std::invalid_argument);
}
