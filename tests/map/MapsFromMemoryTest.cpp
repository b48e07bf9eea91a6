#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "nbv/map/MapsFromMemory.hpp"

using nbv::CellState;
using nbv::Index;

TEST(MapsFromMemory, SlicesAnOctreeKeepingUnknownSpaceUnknown)
{
    octomap::OcTree tree(0.1);
    for (int i = 0; i < 5; ++i)
        tree.updateNode(octomap::point3d(0.05f + 0.1f * i, 0.05f, 0.35f), false);
    tree.updateNode(octomap::point3d(0.25f, 0.15f, 0.3f), true);
    tree.updateNode(octomap::point3d(0.05f, 0.15f, 0.35f), false);
    tree.updateNode(octomap::point3d(0.45f, 0.15f, 1.5f), true);  // above the band
    const nbv::OccupancyMap map = nbv::occupancyMapFromOctree(tree, nbv::HeightBand{0.2, 0.5});
    EXPECT_NEAR(map.resolution(), 0.1, 1e-9);
    EXPECT_EQ(map.stateAt(nbv::Position(0.05, 0.05)), CellState::Free);
    EXPECT_EQ(map.stateAt(nbv::Position(0.25, 0.15)), CellState::Occupied);
    EXPECT_EQ(map.stateAt(nbv::Position(0.45, 0.15)), CellState::Unknown);
    EXPECT_EQ(map.knownCellCount(), 7u);
    EXPECT_THROW(nbv::occupancyMapFromOctree(tree, nbv::HeightBand{3.0, 4.0}), std::invalid_argument);
}

TEST(MapsFromMemory, ReadsAnOccupancyGridInTheRosConvention)
{
    // 3 x 2 cells, row 0 at the bottom: free, unknown, occupied / 30 (unknown between thresholds), 0, 100.
    const nbv::GridGeometry geometry(nbv::Position(-1.0, 2.0), 0.5, 3, 2);
    const nbv::OccupancyMap map = nbv::occupancyMapFromGrid(geometry, {0, -1, 100, 30, 0, 100});
    EXPECT_EQ(map.state(Index(0, 0)), CellState::Free);
    EXPECT_EQ(map.state(Index(1, 0)), CellState::Unknown);
    EXPECT_EQ(map.state(Index(2, 0)), CellState::Occupied);
    EXPECT_EQ(map.state(Index(0, 1)), CellState::Unknown);
    EXPECT_EQ(map.stateAt(nbv::Position(-0.25, 2.75)), CellState::Free);
    EXPECT_EQ(nbv::occupancyMapFromGrid(geometry, {0, -1, 100, 30, 0, 100}, {40, 30}).state(Index(0, 1)),
              CellState::Free);
}

TEST(MapsFromMemory, RefusesGridsThatDoNotFit)
{
    const nbv::GridGeometry geometry(nbv::Position(0.0, 0.0), 0.5, 2, 2);
    EXPECT_THROW(nbv::occupancyMapFromGrid(geometry, {0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(nbv::occupancyMapFromGrid(geometry, {0, 0, 0, 101}), std::invalid_argument);
    EXPECT_THROW(nbv::occupancyMapFromGrid(geometry, {0, 0, 0, -2}), std::invalid_argument);
    EXPECT_THROW(nbv::occupancyMapFromGrid(geometry, {0, 0, 0, 0}, {20, 30}), std::invalid_argument);
}
