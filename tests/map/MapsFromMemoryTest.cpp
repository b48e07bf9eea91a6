#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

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

namespace
{
/// What an octomap_server holds after seeing the west half (x < 5 m) of a 10 x 6 m room at 0.1 m: the walls of
/// that half, with a 1 m door in the west wall at y 2.5 .. 3.5 m, and the free floor space between them, in the
/// height band 0.2 .. 0.5 m. Nothing east of x = 5 m and nothing beyond the door is known.
octomap::OcTree observedHalfRoom()
{
    octomap::OcTree tree(0.1);
    for (int column = 0; column < 50; ++column)
        for (int row = 0; row < 60; ++row)
        {
            const double x = 0.05 + 0.1 * column, y = 0.05 + 0.1 * row;
            const bool in_door = column == 0 && y > 2.5 && y < 3.5;
            const bool wall = (column == 0 && !in_door) || row == 0 || row == 59;
            tree.updateNode(octomap::point3d(float(x), float(y), 0.35f), wall);
        }
    return tree;
}

/// The open border of the observed half: its east edge, the column at x 4.9 .. 5 m, and the door.
bool onOpenBorder(const nbv::Position &cell_center_m)
{
    const bool east_edge = std::abs(cell_center_m.x() - 4.95) < 1e-6;
    const bool door = std::abs(cell_center_m.x() - 0.05) < 1e-6 && cell_center_m.y() > 2.5 && cell_center_m.y() < 3.5;
    return east_edge || door;
}

std::string messageOf(const std::function<void()> &call)
{
    try
    {
        call();
    }
    catch (const std::invalid_argument &error)
    {
        return error.what();
    }
    return "(nothing thrown)";
}

}  // namespace

TEST(MapsFromMemory, AnObservedOnlyOctreeHasNoFrontierWithinItsOwnExtent)
{
    const nbv::OccupancyMap map = nbv::occupancyMapFromOctree(observedHalfRoom(), nbv::HeightBand{0.2, 0.5});
    EXPECT_TRUE(map.frontierCells().empty());  // why hosts need the bounded overload
}

TEST(MapsFromMemory, AnObservedOnlyOctreeInLargerBoundsHasFrontiersAtItsOpenBorder)
{
    const octomap::OcTree tree = observedHalfRoom();
    // The whole room and a margin round it, on the tree's voxel grid.
    const nbv::GridGeometry bounds =
        nbv::GridGeometry::covering(nbv::Position(-2.0, -1.0), nbv::Position(12.0, 7.0), tree.getResolution());
    const nbv::OccupancyMap map = nbv::occupancyMapFromOctree(tree, nbv::HeightBand{0.2, 0.5}, bounds);

    EXPECT_EQ(map.geometry().width(), 140);
    EXPECT_EQ(map.geometry().height(), 80);
    EXPECT_EQ(map.knownCellCount(), 50u * 60u);
    EXPECT_EQ(map.stateAt(nbv::Position(2.0, 3.0)), CellState::Free);
    EXPECT_EQ(map.stateAt(nbv::Position(2.0, 0.05)), CellState::Occupied);
    EXPECT_EQ(map.stateAt(nbv::Position(7.0, 3.0)), CellState::Unknown);   // the unobserved half
    EXPECT_EQ(map.stateAt(nbv::Position(-1.0, 3.0)), CellState::Unknown);  // beyond the door

    const std::vector<Index> frontier = map.frontierCells();
    std::size_t east_edge = 0, door = 0;
    for (const Index &cell : frontier)
    {
        const nbv::Position center = map.geometry().centerOf(cell);
        EXPECT_TRUE(onOpenBorder(center)) << "frontier at " << center.transpose();
        (center.x() > 1.0 ? east_edge : door) += 1;
    }
    EXPECT_EQ(east_edge, 58u);  // every free row of the east edge, between the two walls
    EXPECT_EQ(door, 10u);
}

TEST(MapsFromMemory, BoundsCropTheOctreeAndAnEmptyTreeIsAllUnknown)
{
    const octomap::OcTree tree = observedHalfRoom();
    const nbv::GridGeometry west_strip(nbv::Position(-1.0, 0.0), 0.1, 20, 60);  // x -1 .. 1 m
    const nbv::OccupancyMap cropped = nbv::occupancyMapFromOctree(tree, nbv::HeightBand{0.2, 0.5}, west_strip);
    EXPECT_EQ(cropped.knownCellCount(), 10u * 60u);

    const nbv::OccupancyMap empty =
        nbv::occupancyMapFromOctree(octomap::OcTree(0.1), nbv::HeightBand{0.2, 0.5}, west_strip);
    EXPECT_EQ(empty.knownCellCount(), 0u);
    EXPECT_EQ(empty.geometry().width(), 20);
}

TEST(MapsFromMemory, RefusesOctreeBoundsThatDoNotFitTheTree)
{
    const octomap::OcTree tree = observedHalfRoom();
    const nbv::HeightBand band{0.2, 0.5};
    const auto refusal = [&](const nbv::GridGeometry &bounds)
    { return messageOf([&] { nbv::occupancyMapFromOctree(tree, band, bounds); }); };

    const std::string finer = refusal(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.05, 200, 120));
    EXPECT_NE(finer.find("the bounds has cells of 0.05 m, the octree has cells of 0.1 m"), std::string::npos) << finer;
    const std::string off_grid = refusal(nbv::GridGeometry(nbv::Position(0.05, 0.0), 0.1, 100, 60));
    EXPECT_NE(off_grid.find("origin (0.05, 0) m does not lie on the octree's grid of 0.1 m voxels"), std::string::npos)
        << off_grid;
    const std::string too_large = refusal(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.1, 6000, 6000));
    EXPECT_NE(too_large.find("the bounds of 6000 x 6000 cells is larger than the cap"), std::string::npos) << too_large;
    // 4000 m lies beyond the octree's 16-bit keys at 0.1 m (+-3276.8 m).
    const std::string far_away = refusal(nbv::GridGeometry(nbv::Position(4000.0, 0.0), 0.1, 10, 10));
    EXPECT_NE(far_away.find("leave the octree's key range of +-3276.8 m"), std::string::npos) << far_away;
    EXPECT_NE(refusal(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.1, 10, 10)).find("nothing thrown"),
              std::string::npos);
    EXPECT_THROW(nbv::occupancyMapFromOctree(tree, nbv::HeightBand{3.0, 4.0},
                                             nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.1, 10, 10)),
                 std::invalid_argument);
}

TEST(MapsFromMemory, EmbedsAGridInLargerBounds)
{
    // The 3 x 2 grid of ReadsAnOccupancyGridInTheRosConvention, two cells in from the bounds' corner.
    const nbv::GridGeometry geometry(nbv::Position(-1.0, 2.0), 0.5, 3, 2);
    const nbv::GridGeometry bounds(nbv::Position(-2.0, 1.0), 0.5, 8, 6);
    const nbv::OccupancyMap map = nbv::occupancyMapFromGrid(geometry, {0, -1, 100, 30, 0, 100}, bounds);
    EXPECT_EQ(map.geometry().width(), 8);
    EXPECT_EQ(map.state(Index(2, 2)), CellState::Free);
    EXPECT_EQ(map.state(Index(4, 2)), CellState::Occupied);
    EXPECT_EQ(map.state(Index(3, 3)), CellState::Free);
    EXPECT_EQ(map.knownCellCount(), 4u);
    EXPECT_EQ(map.stateAt(nbv::Position(-1.75, 1.25)), CellState::Unknown);
    EXPECT_TRUE(map.isFrontier(Index(2, 2)));  // unknown to its west and south now

    // A grid that reaches past the bounds keeps only the part inside.
    const nbv::GridGeometry two_cells(nbv::Position(-1.0, 2.0), 0.5, 2, 2);
    EXPECT_EQ(nbv::occupancyMapFromGrid(geometry, {0, 0, 0, 0, 0, 0}, two_cells).knownCellCount(), 4u);
}

TEST(MapsFromMemory, RefusesGridBoundsThatDoNotFitTheGrid)
{
    const nbv::GridGeometry geometry(nbv::Position(0.0, 0.0), 0.5, 2, 2);
    const std::vector<std::int8_t> values{0, 0, 0, 0};
    const auto refusal = [&](const nbv::GridGeometry &bounds)
    { return messageOf([&] { nbv::occupancyMapFromGrid(geometry, values, bounds); }); };
    const std::string finer = refusal(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.25, 8, 8));
    EXPECT_NE(finer.find("the bounds has cells of 0.25 m, the grid has cells of 0.5 m"), std::string::npos) << finer;
    const std::string shifted = refusal(nbv::GridGeometry(nbv::Position(-0.25, 0.0), 0.5, 8, 8));
    EXPECT_NE(shifted.find("origin (0, 0) m lies off the cells of the bounds from (-0.25, 0) m"), std::string::npos)
        << shifted;
    const std::string too_large = refusal(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.5, 6000, 6000));
    EXPECT_NE(too_large.find("larger than the cap"), std::string::npos) << too_large;
    EXPECT_THROW(nbv::occupancyMapFromGrid(geometry, {0, 0, 0, 101}, geometry), std::invalid_argument);
}
