#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "nbv/common/Footprint.hpp"

using nbv::Footprint;

TEST(Footprint, DerivesEveryClearanceFromTheRadiusAndTheCellSize)
{
    const Footprint footprint(0.2, 0.05);
    // Exact distances to the walls' squares: 1 cm of room for DWA's points, 4 cm at A*'s cell centres.
    EXPECT_NEAR(footprint.trackingClearance(), 0.21, 1e-12);
    EXPECT_NEAR(footprint.pathClearance(), 0.24, 1e-12);
    EXPECT_NEAR(footprint.navigationRadius(), 0.24, 1e-12);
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
    // The same at every cell size: a 0.6 m door is as wide on 0.1 m cells as on 0.03 m cells.
    for (const double cell_size : {0.03, 0.1, 1.0})
    {
        EXPECT_DOUBLE_EQ(Footprint(0.2, cell_size).pathClearance(), small.pathClearance());
        EXPECT_DOUBLE_EQ(Footprint(0.2, cell_size).trackingClearance(), small.trackingClearance());
    }
}

TEST(Footprint, NeverGivesARadiusSmallerThanTheBody)
{
    const Footprint fine(0.2, 0.001);
    EXPECT_GE(fine.navigationRadius(), 0.2);
    EXPECT_GT(fine.trackingClearance(), 0.2);
    EXPECT_GT(fine.pathClearance(), fine.trackingClearance());
}

TEST(Footprint, RefusesNonPositiveOrNonFiniteValues)
{
    EXPECT_THROW(Footprint(0.0, 0.05), std::invalid_argument);
    EXPECT_THROW(Footprint(-0.2, 0.05), std::invalid_argument);
    EXPECT_THROW(Footprint(0.2, 0.0), std::invalid_argument);
    EXPECT_THROW(Footprint(0.2, std::nan("")), std::invalid_argument);
    EXPECT_THROW(Footprint(INFINITY, 0.05), std::invalid_argument);
}
