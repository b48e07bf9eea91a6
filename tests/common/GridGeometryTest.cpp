#include <gtest/gtest.h>

#include <stdexcept>

#include "nbv/common/GridGeometry.hpp"

using nbv::GridGeometry;
using nbv::Index;
using nbv::Position;

TEST(GridGeometry, MapsPositionsToCellsAndBack)
{
    const GridGeometry grid(Position(-1.0, 2.0), 0.5, 4, 3);
    EXPECT_EQ(grid.indexOf(Position(-1.0, 2.0)), Index(0, 0));
    EXPECT_EQ(grid.indexOf(Position(-0.51, 2.49)), Index(0, 0));
    EXPECT_EQ(grid.indexOf(Position(0.9, 3.4)), Index(3, 2));
    EXPECT_EQ(grid.indexOf(Position(-1.1, 2.0)), Index(-1, 0));
    EXPECT_TRUE(grid.centerOf(Index(1, 2)).isApprox(Position(-0.25, 3.25)));
    EXPECT_TRUE(grid.contains(Index(3, 2)));
    EXPECT_FALSE(grid.contains(Index(4, 0)));
    EXPECT_EQ(grid.linear(Index(1, 2)), 9u);
    EXPECT_EQ(grid.indexOfLinear(9), Index(1, 2));
    EXPECT_DOUBLE_EQ(grid.cellArea(), 0.25);
}

TEST(GridGeometry, CoveringAlignsToMultiplesOfTheResolution)
{
    const GridGeometry grid = GridGeometry::covering(Position(-0.12, 0.07), Position(1.01, 0.5), 0.05);
    EXPECT_NEAR(grid.origin().x(), -0.15, 1e-12);
    EXPECT_NEAR(grid.origin().y(), 0.05, 1e-12);
    EXPECT_GE(grid.maxCorner().x(), 1.01);
    EXPECT_GE(grid.maxCorner().y(), 0.5);
}

TEST(GridGeometry, RejectsBadSizes)
{
    EXPECT_THROW(GridGeometry(Position(0, 0), 0.0, 3, 3), std::invalid_argument);
    EXPECT_THROW(GridGeometry(Position(0, 0), -0.05, 3, 3), std::invalid_argument);
    EXPECT_THROW(GridGeometry(Position(0, 0), 0.05, 0, 3), std::invalid_argument);
}

TEST(WrapAngle, WrapsIntoHalfOpenInterval)
{
    EXPECT_NEAR(nbv::wrapAngle(3.0 * nbv::kPi), -nbv::kPi, 1e-12);
    EXPECT_NEAR(nbv::wrapAngle(-nbv::kPi), -nbv::kPi, 1e-12);
    EXPECT_NEAR(nbv::wrapAngle(0.5), 0.5, 1e-12);
    EXPECT_NEAR(nbv::wrapAngle(-7.0), -7.0 + 2.0 * nbv::kPi, 1e-12);
}
