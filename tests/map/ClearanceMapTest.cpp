#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "TestMaps.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/map/ClearanceMap.hpp"

using nbv::CellState;
using nbv::ClearanceMap;
using nbv::Index;
using nbv::Position;

namespace
{
/// Distance from a point to the nearest occupied square, the cells just outside the map counting as occupied (from
/// -1 to width, and from -1 to height), capped.
double bruteForceClearance(const nbv::OccupancyMap &map, const Position &point_m, double cap)
{
    double best = cap;
    const nbv::GridGeometry &grid = map.geometry();
    for (int row = -1; row <= grid.height(); ++row)
        for (int column = -1; column <= grid.width(); ++column)
            if (!grid.contains(Index(column, row)) || map.state(Index(column, row)) == CellState::Occupied)
                best = std::min(best, std::sqrt(nbv::squaredDistanceToCell(grid, Index(column, row), point_m)));
    return best;
}

}  // namespace

TEST(ClearanceMap, EqualsTheBruteForceDistanceToOccupiedSquares)
{
    nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(30, 25, '.'));
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> column(0, 29), row(0, 24);
    for (int i = 0; i < 12; ++i)
        map.setCellState(Index(column(rng), row(rng)), CellState::Occupied);
    const ClearanceMap clearance(map, 0.6);
    for (int r = 0; r < 25; ++r)
        for (int c = 0; c < 30; ++c)
        {
            const Position centre = map.geometry().centerOf(Index(c, r));
            ASSERT_NEAR(clearance.clearance(Index(c, r)), bruteForceClearance(map, centre, 0.6), 1e-5)
                << c << ", " << r;
        }
}

TEST(ClearanceMap, IsExactFarFromTheWallsToo)
{
    // Far from the walls the nearest centre need not be the nearest square ((14, 0) cells away lies nearer than
    // (10, 10) by centre, farther by square): the field measures to the squares.
    nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(90, 90, '.'), 0.1);
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> cell(0, 89);
    for (int i = 0; i < 6; ++i)
        map.setCellState(Index(cell(rng), cell(rng)), CellState::Occupied);
    const ClearanceMap clearance(map, 5.0);
    for (int r = 0; r < 90; ++r)
        for (int c = 0; c < 90; ++c)
            ASSERT_NEAR(clearance.clearance(Index(c, r)),
                        bruteForceClearance(map, map.geometry().centerOf(Index(c, r)), 5.0), 1e-5)
                << c << ", " << r;
}

TEST(ClearanceMap, KeepsClearanceAndMeasuresItAtAPointExactly)
{
    nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(30, 25, '.'), 0.1);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> column(0, 29), row(0, 24);
    for (int i = 0; i < 15; ++i)
        map.setCellState(Index(column(rng), row(rng)), CellState::Occupied);
    const ClearanceMap clearance(map, 1.0);
    std::uniform_real_distribution<double> x(0.0, 3.0), y(0.0, 2.5), radius(0.05, 0.4);
    for (int i = 0; i < 20000; ++i)
    {
        const Position point(x(rng), y(rng));
        const double r = radius(rng);
        const double exact = bruteForceClearance(map, point, 1.0);
        if (std::abs(exact - r) < 1e-9)
            continue;  // on the boundary: either answer is a rounding
        ASSERT_EQ(clearance.keepsClearance(point, r), exact >= r) << point.transpose() << " radius " << r;
        ASSERT_LE(clearance.clearanceBoundAt(point), exact + 1e-6) << point.transpose();
        ASSERT_NEAR(clearance.distanceAt(point), exact, 1e-6) << point.transpose();
    }
}

TEST(ClearanceMap, NewObstaclesLowerItAtOnceAndRemovedOnesAfterARebuild)
{
    nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(50, 50, '.'));
    ClearanceMap clearance(map, 1.0);
    EXPECT_DOUBLE_EQ(clearance.clearance(Index(25, 25)), 1.0);
    map.setCellState(Index(27, 25), CellState::Occupied);
    clearance.update({Index(27, 25)});
    EXPECT_NEAR(clearance.clearance(Index(25, 25)), 0.075, 1e-6);  // 1.5 cells to the obstacle's square
    map.setCellState(Index(27, 25), CellState::Free);
    clearance.update({Index(27, 25)});
    EXPECT_NEAR(clearance.clearance(Index(25, 25)), 0.075, 1e-6);  // conservative until rebuilt
    clearance.rebuildIfStale();
    EXPECT_DOUBLE_EQ(clearance.clearance(Index(25, 25)), 1.0);
}

TEST(ClearanceMap, TheMapEdgeIsAWall)
{
    // An open map with nothing occupied: the clearance is the distance from the cell's centre to the map's edge.
    const nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(40, 30, '.'));
    const ClearanceMap clearance(map, 1.0);
    const double cell = map.resolution();
    EXPECT_NEAR(clearance.clearance(Index(0, 15)), 0.5 * cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(39, 15)), 0.5 * cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(20, 29)), 0.5 * cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(4, 2)), 2.5 * cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(20, 15)), 14.5 * cell, 1e-6);
    EXPECT_FALSE(clearance.keepsClearance(Position(0.01, 0.75), 0.02));
    EXPECT_TRUE(clearance.keepsClearance(Position(0.03, 0.75), 0.02));
}
