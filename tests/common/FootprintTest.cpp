#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "nbv/common/Footprint.hpp"

using nbv::Footprint;

TEST(Footprint, DerivesEveryClearanceFromTheRadiusAndTheCellSize)
{
    const Footprint footprint(0.2, 0.05);
    // 0.2 m + a 0.0707 m diagonal, rounded up to 5 mm; A* one grain more; less half a cell for the disk.
    EXPECT_NEAR(footprint.trackingClearance(), 0.275, 1e-12);
    EXPECT_NEAR(footprint.pathClearance(), 0.28, 1e-12);
    EXPECT_NEAR(footprint.navigationRadius(), 0.255, 1e-12);
    EXPECT_DOUBLE_EQ(footprint.escapeClearance(), 0.21);
    EXPECT_DOUBLE_EQ(footprint.startClearance(), 0.35);
    EXPECT_DOUBLE_EQ(footprint.frontierReach(), footprint.navigationRadius() + 0.1);
}

TEST(Footprint, FollowsALargerRobot)
{
    // The point of one model: a 0.3 m robot moves every clearance with it.
    const Footprint small(0.2, 0.05);
    const Footprint large(0.3, 0.05);
    EXPECT_NEAR(large.pathClearance() - small.pathClearance(), 0.1, 1e-12);
    EXPECT_NEAR(large.navigationRadius() - small.navigationRadius(), 0.1, 1e-12);
    EXPECT_NEAR(large.startClearance() - small.startClearance(), 0.1, 1e-12);
    // Coarser cells need more room: the robot's centre can be farther from its cell's centre.
    EXPECT_GT(Footprint(0.2, 0.1).pathClearance(), small.pathClearance() + 0.05);
}

TEST(Footprint, NeverGivesARadiusSmallerThanTheBody)
{
    const Footprint fine(0.2, 0.001);
    EXPECT_GE(fine.navigationRadius(), 0.2);
    EXPECT_GE(fine.trackingClearance(), 0.2 + 0.001 * std::sqrt(2.0));
}

TEST(Footprint, RefusesNonPositiveOrNonFiniteValues)
{
    EXPECT_THROW(Footprint(0.0, 0.05), std::invalid_argument);
    EXPECT_THROW(Footprint(-0.2, 0.05), std::invalid_argument);
    EXPECT_THROW(Footprint(0.2, 0.0), std::invalid_argument);
    EXPECT_THROW(Footprint(0.2, std::nan("")), std::invalid_argument);
    EXPECT_THROW(Footprint(INFINITY, 0.05), std::invalid_argument);
}
