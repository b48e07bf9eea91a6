#include <gtest/gtest.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv/sim/TeamTraffic.hpp"

using nbv::Position;
using nbv::Teammate;

TEST(TeamTraffic, ABeamMeetsTheNearestBodyOnItsWay)
{
    const std::vector<Teammate> teammates{{1, Position(2.0, 0.0), {}}, {2, Position(1.0, 0.1), {}}};
    const std::optional<double> meet = nbv::beamMeetsTeammate(Position(0, 0), Position(1, 0), teammates, 0.2, 8.0);
    ASSERT_TRUE(meet);
    EXPECT_NEAR(*meet, 1.0 - std::sqrt(0.2 * 0.2 - 0.1 * 0.1), 1e-12);
    EXPECT_FALSE(nbv::beamMeetsTeammate(Position(0, 0), Position(1, 0), teammates, 0.2, 0.5));   // short of both
    EXPECT_FALSE(nbv::beamMeetsTeammate(Position(0, 0), Position(-1, 0), teammates, 0.2, 8.0));  // behind
    EXPECT_FALSE(nbv::beamMeetsTeammate(Position(0, 0), Position(0, 1), teammates, 0.2, 8.0));   // beside
}

TEST(TeamTraffic, BeamsThatMeetATeammateClearUpToItAndMarkNothing)
{
    nbv::LaserScan scan;
    scan.angle_min_rad = -0.2;
    scan.angle_increment_rad = 0.2;
    scan.ranges_m = {5.0, 5.0, std::nan("")};  // the last a dropout
    nbv::hideTeammates(scan, nbv::Pose2{0, 0, 0}, {{1, Position(2.0, 0.0), {}}}, 0.2);
    EXPECT_TRUE(scan.isReturn(0));  // -0.2 rad passes 0.4 m beside the teammate's centre: clear of its body
    EXPECT_FALSE(scan.isReturn(1));
    EXPECT_TRUE(scan.clearsOnly(1));
    EXPECT_DOUBLE_EQ(scan.freeRange(1), 1.8);
    EXPECT_TRUE(scan.isDropout(2));
    EXPECT_FALSE(scan.clearsOnly(2));
}

TEST(TeamTraffic, ARobotStopsOnlyWhenItWouldComeTooCloseWhileDrawingNearer)
{
    // A second at 0.5 m/s ends 0.4 m from the teammate: within the two radii and the 0.1 m margin.
    const std::vector<Teammate> ahead{{3, Position(0.9, 0.0), {}}};
    const nbv::TrafficRules rules;
    EXPECT_EQ(nbv::teammateInTheWay(nbv::Pose2{0, 0, 0}, nbv::Twist{0.5, 0.0}, 0.5, ahead, 0.2, rules),
              std::optional<std::size_t>(3));
    EXPECT_FALSE(nbv::teammateInTheWay(nbv::Pose2{0, 0, nbv::kPi}, nbv::Twist{0.5, 0.0}, 0.5, ahead, 0.2, rules));
    EXPECT_FALSE(nbv::teammateInTheWay(nbv::Pose2{0, 0, 0}, nbv::Twist{0.0, 1.0}, 0.0, ahead, 0.2, rules));
    EXPECT_FALSE(nbv::teammateInTheWay(nbv::Pose2{0, 0, 0}, nbv::Twist{0.1, 0.0}, 0.1, ahead, 0.2, rules));
    EXPECT_EQ(nbv::touchedTeammate(Position(0.55, 0.0), ahead, 0.2), std::optional<std::size_t>(3));
    EXPECT_FALSE(nbv::touchedTeammate(Position(0.45, 0.0), ahead, 0.2));
}

TEST(TeamTraffic, TheWayAsidePassesNoTeammateAndLeavesTheOthersRouteFree)
{
    // A corridor 1 m wide and 6 m long, open to a side room 1 m deep at x = 2 .. 3 m.
    std::vector<std::string> rows = nbv_test::filledRows(60, 20, '#');
    for (int row = 1; row < 9; ++row)
        for (int column = 1; column < 59; ++column)
            rows[19 - row][column] = '.';
    for (int row = 9; row < 19; ++row)
        for (int column = 20; column < 30; ++column)
            rows[19 - row][column] = '.';
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.1);
    const nbv::FootprintChecker footprint(map, 0.24);
    const nbv::TrafficRules rules;
    // The other comes from the right along the corridor to x = 0.5; the way aside is the side room.
    const Teammate other{0, Position(4.5, 0.5), {Position(0.5, 0.5)}};
    const std::optional<std::vector<Position>> way =
        nbv::wayAside(footprint, Position(3.0, 0.5), other, {}, 0.2, rules);
    ASSERT_TRUE(way);
    EXPECT_GT(way->back().y(), 0.5 + 0.4 + 0.3 - 1e-9);
    EXPECT_NEAR(way->back().x(), 2.5, 0.5);
    // A bystander in the door of the side room bars it: there is no place aside on this side of the other.
    const std::vector<Teammate> bystanders{{2, Position(2.5, 1.1), {}}};
    EXPECT_FALSE(nbv::wayAside(footprint, Position(3.0, 0.5), other, bystanders, 0.2, rules));
}
