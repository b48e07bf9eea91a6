#include <gtest/gtest.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/navigation/DwaController.hpp"

using nbv::ClearanceMap;
using nbv::DwaController;
using nbv::Pose2;
using nbv::Position;
using nbv::RobotConfig;
using nbv::Twist;

TEST(DwaController, DrivesTowardsATargetInOpenSpace)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(60, 60, '.'), 0.05);
    const ClearanceMap clearance(map, 1.0);
    const DwaController dwa(map, clearance, RobotConfig{});
    Pose2 pose{1.0, 1.5, 0.0};
    Twist twist;
    for (int step = 0; step < 60; ++step)
    {
        twist = dwa.computeCommand(pose, twist, Position(2.5, 1.5), 0.1);
        pose = nbv::integrateUnicycle(pose, twist, 0.1);
    }
    EXPECT_GT(pose.x_m, 2.0);
    EXPECT_NEAR(pose.y_m, 1.5, 0.1);
}

TEST(DwaController, TurnsOnTheSpotTowardsATargetBehind)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(60, 60, '.'), 0.05);
    const ClearanceMap clearance(map, 1.0);
    const DwaController dwa(map, clearance, RobotConfig{});
    const Twist command = dwa.computeCommand(Pose2{1.5, 1.5, 0.0}, Twist{}, Position(0.5, 1.6), 0.1);
    EXPECT_DOUBLE_EQ(command.linear_mps, 0.0);
    EXPECT_GT(command.angular_radps, 0.0);
}

namespace
{
/// A 3 m square room at 0.05 m cells with a wall across it from x = 1.8 m.
nbv::OccupancyMap roomWithAWallAcross()
{
    std::vector<std::string> rows = nbv_test::filledRows(60, 60, '.');
    for (auto &row : rows)
        row[36] = '#';
    return nbv_test::mapFromRows(rows, 0.05);
}

}  // namespace

TEST(DwaController, StopsRatherThanDriveIntoAWall)
{
    const nbv::OccupancyMap map = roomWithAWallAcross();
    const ClearanceMap clearance(map, 1.0);
    const DwaController dwa(map, clearance, RobotConfig{});
    Pose2 pose{1.0, 1.5, 0.0};
    Twist twist;
    for (int step = 0; step < 200; ++step)
    {
        twist = dwa.computeCommand(pose, twist, Position(2.5, 1.5), 0.1);
        pose = nbv::integrateUnicycle(pose, twist, 0.1);
        ASSERT_GE(clearance.clearanceAt(pose.position()), dwa.footprint().trackingClearance() - 0.02)
            << "step " << step;
    }
}

TEST(DwaController, BacksOutWhereEveryWayForwardComesTooClose)
{
    // Just outside the tracking clearance, facing a wall: every forward arc comes closer than the clearance, and
    // standing still would be the best admissible answer for ever. The controller backs out or turns instead.
    const nbv::OccupancyMap map = roomWithAWallAcross();
    const ClearanceMap clearance(map, 1.0);
    const DwaController dwa(map, clearance, RobotConfig{});
    const double pinned = dwa.footprint().trackingClearance() + 0.0007;
    Pose2 pose{1.8 - pinned, 1.5, 0.0};
    Twist twist;
    int standing_still = 0;
    for (int step = 0; step < 50; ++step)
    {
        twist = dwa.computeCommand(pose, twist, Position(2.5, 1.5), 0.1);
        standing_still += twist.linear_mps == 0.0 && twist.angular_radps == 0.0 ? 1 : 0;
        pose = nbv::integrateUnicycle(pose, twist, 0.1);
        ASSERT_TRUE(clearance.keepsClearance(pose.position(), dwa.footprint().radius())) << "step " << step;
    }
    EXPECT_EQ(standing_still, 0);
}
