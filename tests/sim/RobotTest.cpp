#include <gtest/gtest.h>

#include <cmath>

#include "nbv/sim/Robot.hpp"

using nbv::DiffDriveRobot;
using nbv::Pose2;
using nbv::RobotConfig;
using nbv::Twist;

TEST(DiffDriveRobot, RespectsAccelerationAndSpeedLimits)
{
    DiffDriveRobot robot(RobotConfig{}, Pose2{});
    robot.step(Twist{1.0, 5.0}, 0.1);
    EXPECT_NEAR(robot.twist().linear_mps, 0.05, 1e-12);    // 0.5 m/s^2 for 0.1 s
    EXPECT_NEAR(robot.twist().angular_radps, 0.2, 1e-12);  // 2 rad/s^2 for 0.1 s
    for (int i = 0; i < 100; ++i)
        robot.step(Twist{1.0, 5.0}, 0.1);
    EXPECT_NEAR(robot.twist().linear_mps, 0.3, 1e-12);
    EXPECT_NEAR(robot.twist().angular_radps, 1.0, 1e-12);
}

TEST(DiffDriveRobot, MovesAlongExactArcs)
{
    // A quarter circle of radius 1 m: v = 1, w = 1 for pi / 2 s.
    const Pose2 end = nbv::integrateUnicycle(Pose2{0.0, 0.0, 0.0}, Twist{1.0, 1.0}, nbv::kPi / 2.0);
    EXPECT_NEAR(end.x_m, 1.0, 1e-12);
    EXPECT_NEAR(end.y_m, 1.0, 1e-12);
    EXPECT_NEAR(end.yaw_rad, nbv::kPi / 2.0, 1e-12);
    const Pose2 straight = nbv::integrateUnicycle(Pose2{1.0, 2.0, nbv::kPi}, Twist{0.5, 0.0}, 2.0);
    EXPECT_NEAR(straight.x_m, 0.0, 1e-12);
    EXPECT_NEAR(straight.y_m, 2.0, 1e-12);
}

TEST(DiffDriveRobot, ReportsTheDistanceTravelled)
{
    DiffDriveRobot robot(RobotConfig{}, Pose2{});
    double travelled = 0.0;
    for (int i = 0; i < 100; ++i)
        travelled += robot.step(Twist{0.3, 0.0}, 0.1);
    EXPECT_NEAR(travelled, robot.pose().x_m, 1e-9);
}

TEST(DiffDriveRobot, RejectsNonPositiveLimits)
{
    RobotConfig config;
    config.radius_m = 0.0;
    EXPECT_THROW(DiffDriveRobot(config, Pose2{}), std::invalid_argument);
}

TEST(DiffDriveRobot, SlipMovesTheRobotOtherThanItsWheels)
{
    nbv::DiffDriveRobot exact(nbv::RobotConfig{}, nbv::Pose2{});
    nbv::DiffDriveRobot slipping(nbv::RobotConfig{}, nbv::Pose2{});
    const nbv::Twist command{0.3, 0.5};
    double exact_m = 0.0, slipping_m = 0.0;
    for (int step = 0; step < 100; ++step)
    {
        exact_m += exact.step(command, 0.05);
        slipping_m += slipping.step(command, 0.05, nbv::Slip{0.9, 1.2});
    }
    // The wheels' speeds are the same (the slip acts on the ground), the robot went 10 % less far and turned 20 % more.
    EXPECT_DOUBLE_EQ(exact.twist().linear_mps, slipping.twist().linear_mps);
    EXPECT_NEAR(slipping_m, 0.9 * exact_m, 1e-9);
    EXPECT_NEAR(slipping.pose().yaw_rad, nbv::wrapAngle(1.2 * exact.pose().yaw_rad), 1e-9);
    EXPECT_TRUE(nbv::MotionNoise{}.isExact());
    EXPECT_FALSE(nbv::MotionNoise::wheelSlip().isExact());
}
