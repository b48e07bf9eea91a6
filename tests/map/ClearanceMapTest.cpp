#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "TestMaps.hpp"
#include "nbv/map/ClearanceMap.hpp"

using nbv::CellState;
using nbv::ClearanceMap;
using nbv::Index;

namespace
{
double bruteForceClearance(const nbv::OccupancyMap &map, const Index &cell, double cap)
{
    double best = cap;
    const nbv::GridGeometry &grid = map.geometry();
    // The cells just outside the map count as occupied: from -1 to width, and from -1 to height.
    for (int row = -1; row <= grid.height(); ++row)
        for (int column = -1; column <= grid.width(); ++column)
            if (!grid.contains(Index(column, row)) || map.state(Index(column, row)) == CellState::Occupied)
                best = std::min(best, (Index(column, row) - cell).cast<double>().norm() * grid.resolution());
    return best;
}

}  // namespace

TEST(ClearanceMap, EqualsTheBruteForceDistanceToOccupiedCells)
{
    nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(30, 25, '.'));
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> column(0, 29), row(0, 24);
    for (int i = 0; i < 12; ++i)
        map.setCellState(Index(column(rng), row(rng)), CellState::Occupied);
    const ClearanceMap clearance(map, 0.6);
    for (int r = 0; r < 25; ++r)
        for (int c = 0; c < 30; ++c)
            ASSERT_NEAR(clearance.clearance(Index(c, r)), bruteForceClearance(map, Index(c, r), 0.6), 1e-5)
                << c << ", " << r;
}

TEST(ClearanceMap, NewObstaclesLowerItAtOnceAndRemovedOnesAfterARebuild)
{
    nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(50, 50, '.'));
    ClearanceMap clearance(map, 1.0);
    EXPECT_DOUBLE_EQ(clearance.clearance(Index(25, 25)), 1.0);
    map.setCellState(Index(27, 25), CellState::Occupied);
    clearance.update({Index(27, 25)});
    EXPECT_NEAR(clearance.clearance(Index(25, 25)), 0.1, 1e-6);
    map.setCellState(Index(27, 25), CellState::Free);
    clearance.update({Index(27, 25)});
    EXPECT_NEAR(clearance.clearance(Index(25, 25)), 0.1, 1e-6);  // conservative until rebuilt
    clearance.rebuildIfStale();
    EXPECT_DOUBLE_EQ(clearance.clearance(Index(25, 25)), 1.0);
}

TEST(ClearanceMap, TheMapEdgeIsAWall)
{
    // An open map with nothing occupied: the clearance grows by one cell per cell away from the nearest edge.
    const nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(40, 30, '.'));
    const ClearanceMap clearance(map, 1.0);
    const double cell = map.resolution();
    EXPECT_NEAR(clearance.clearance(Index(0, 15)), cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(39, 15)), cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(20, 29)), cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(4, 2)), 3.0 * cell, 1e-6);
    EXPECT_NEAR(clearance.clearance(Index(20, 15)), 15.0 * cell, 1e-6);
}
