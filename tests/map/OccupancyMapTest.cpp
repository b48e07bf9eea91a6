#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "TestMaps.hpp"
#include "nbv/map/OccupancyMap.hpp"

using nbv::CellState;
using nbv::GridGeometry;
using nbv::Index;
using nbv::LaserScan;
using nbv::OccupancyMap;
using nbv::Pose2;
using nbv::Position;

namespace
{
GridGeometry smallGrid()
{
    return GridGeometry(Position(0.0, 0.0), 0.05, 40, 40);
}

LaserScan singleBeam(double range_m, double range_max_m = 8.0)
{
    LaserScan scan;
    scan.range_max_m = range_max_m;
    scan.ranges_m = {range_m};
    return scan;
}

/// Every slice cell must hold exactly the octree's value, and every inner node the maximum of its children.
void expectSliceEqualsOctree(const OccupancyMap &map)
{
    const octomap::OcTree &tree = *map.octree();
    const GridGeometry &grid = map.geometry();
    std::size_t known = 0;
    for (int row = 0; row < grid.height(); ++row)
        for (int column = 0; column < grid.width(); ++column)
        {
            const Index cell(column, row);
            const Position center = grid.centerOf(cell);
            const octomap::OcTreeNode *node = tree.search(center.x(), center.y(), 0.5 * grid.resolution());
            if (node == nullptr)
            {
                ASSERT_EQ(map.state(cell), CellState::Unknown) << "cell " << cell.transpose();
                continue;
            }
            ++known;
            ASSERT_EQ(node->getLogOdds(), map.logOdds(cell)) << "cell " << cell.transpose();
            ASSERT_EQ(tree.isNodeOccupied(node), map.state(cell) == CellState::Occupied);
        }
    EXPECT_EQ(known, map.knownCellCount());
    for (auto it = tree.begin_tree(), end = tree.end_tree(); it != end; ++it)
    {
        if (tree.nodeHasChildren(&*it))
        {
            ASSERT_EQ(it->getLogOdds(), it->getMaxChildLogOdds()) << "inner node at depth " << it.getDepth();
        }
    }
}

}  // namespace

TEST(OccupancyMap, StartsUnknownWithThePrior)
{
    const OccupancyMap map(smallGrid());
    EXPECT_EQ(map.state(Index(3, 3)), CellState::Unknown);
    EXPECT_DOUBLE_EQ(map.probability(Index(3, 3)), 0.5);
    EXPECT_DOUBLE_EQ(map.probability(Index(-1, 3)), 0.5);
    EXPECT_EQ(map.knownCellCount(), 0u);
    EXPECT_TRUE(map.frontierCells().empty());
}

TEST(OccupancyMap, RefusesBoundsBeyondTheOctreesKeyRange)
{
    // At 0.05 m OctoMap's 16-bit keys reach +-1638.4 m; a cell beyond would share a key with one near the far edge.
    EXPECT_NO_THROW(OccupancyMap(GridGeometry(Position(-1638.4, 0.0), 0.05, 10, 10)));
    EXPECT_NO_THROW(OccupancyMap(GridGeometry(Position(1637.9, 0.0), 0.05, 10, 10)));  // its last cell is the last key
    EXPECT_THROW(OccupancyMap(GridGeometry(Position(1638.0, 0.0), 0.05, 10, 10)), std::invalid_argument);
    EXPECT_THROW(OccupancyMap(GridGeometry(Position(0.0, -1638.45), 0.05, 10, 10)), std::invalid_argument);
}

TEST(OccupancyMap, BeamClearsTheCellsItPassesAndMarksItsEnd)
{
    OccupancyMap map(smallGrid());
    // From the centre of cell (2, 10) along +x for 0.5 m: cells 2..11 of row 10, the hit in cell 12.
    map.insertScan(Pose2{0.125, 0.525, 0.0}, singleBeam(0.5));
    for (int column = 2; column <= 11; ++column)
    {
        EXPECT_EQ(map.state(Index(column, 10)), CellState::Free) << column;
        EXPECT_NEAR(map.probability(Index(column, 10)), 0.4, 1e-6);
    }
    EXPECT_EQ(map.state(Index(12, 10)), CellState::Occupied);
    EXPECT_NEAR(map.probability(Index(12, 10)), 0.7, 1e-6);
    EXPECT_EQ(map.state(Index(13, 10)), CellState::Unknown);
    EXPECT_EQ(map.state(Index(5, 11)), CellState::Unknown);
    EXPECT_EQ(map.knownCellCount(), 11u);
    EXPECT_NEAR(map.knownArea(), 11 * 0.0025, 1e-12);
}

TEST(OccupancyMap, AReturnOnACellBoundaryMarksTheCellBehindIt)
{
    OccupancyMap map(smallGrid());
    // Looking along -x from x = 0.575, a return at 0.175 m lies exactly on the boundary x = 0.40 between cell 8
    // (in front, free) and cell 7 (behind: the obstacle's surface).
    map.insertScan(Pose2{0.575, 0.525, nbv::kPi}, singleBeam(0.175));
    EXPECT_EQ(map.state(Index(7, 10)), CellState::Occupied);
    EXPECT_EQ(map.state(Index(8, 10)), CellState::Free);
}

TEST(OccupancyMap, BeamWithoutReturnClearsToMaximumRangeAndMarksNothing)
{
    OccupancyMap map(smallGrid());
    map.insertScan(Pose2{0.125, 0.525, 0.0}, singleBeam(std::numeric_limits<double>::infinity(), 1.0));
    for (int column = 2; column <= 22; ++column)
        EXPECT_EQ(map.state(Index(column, 10)), CellState::Free) << column;
    EXPECT_EQ(map.state(Index(23, 10)), CellState::Unknown);
}

TEST(OccupancyMap, ADropoutNeitherClearsNorMarks)
{
    // NaN is no measurement (REP 117), unlike +infinity: the beam says nothing about the cells along it.
    OccupancyMap map(smallGrid());
    const std::vector<Index> &changed =
        map.insertScan(Pose2{0.125, 0.525, 0.0}, singleBeam(std::numeric_limits<double>::quiet_NaN(), 1.0));
    EXPECT_TRUE(changed.empty());
    EXPECT_EQ(map.knownCellCount(), 0u);
}

TEST(OccupancyMap, HitWinsOverMissWithinOneScanAndEachCellUpdatesOnce)
{
    OccupancyMap map(smallGrid());
    LaserScan scan;
    scan.range_max_m = 8.0;
    scan.angle_min_rad = 0.0;
    scan.angle_increment_rad = 0.0;  // three identical beams: the first two end at the same cell the third passes
    scan.ranges_m = {0.5, 0.5, 1.0};
    map.insertScan(Pose2{0.125, 0.525, 0.0}, scan);
    EXPECT_NEAR(map.probability(Index(12, 10)), 0.7, 1e-6);  // one hit, not a hit and a miss
    EXPECT_NEAR(map.probability(Index(5, 10)), 0.4, 1e-6);   // one miss, not three
}

TEST(OccupancyMap, ClampsAtTheSensorModelsBounds)
{
    OccupancyMap map(smallGrid());
    for (int i = 0; i < 20; ++i)
        map.insertScan(Pose2{0.125, 0.525, 0.0}, singleBeam(0.5));
    EXPECT_NEAR(map.probability(Index(5, 10)), 0.1192, 1e-4);
    EXPECT_NEAR(map.probability(Index(12, 10)), 0.971, 1e-4);
    // A saturated scan changes nothing.
    EXPECT_TRUE(map.insertScan(Pose2{0.125, 0.525, 0.0}, singleBeam(0.5)).empty());
}

TEST(OccupancyMap, ReportsTheCellsWhoseStateChanged)
{
    OccupancyMap map(smallGrid());
    const auto &changed = map.insertScan(Pose2{0.125, 0.525, 0.0}, singleBeam(0.5));
    EXPECT_EQ(changed.size(), 11u);
}

TEST(OccupancyMap, SliceEqualsOctreeAfterRandomScans)
{
    OccupancyMap map(GridGeometry(Position(-1.0, -1.0), 0.05, 80, 60));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(-0.9, 2.9), y(-0.9, 1.9), angle(-nbv::kPi, nbv::kPi), range(0.05, 3.0);
    for (int scan_index = 0; scan_index < 40; ++scan_index)
    {
        LaserScan scan;
        scan.range_max_m = 2.5;
        scan.angle_min_rad = -nbv::kPi;
        scan.angle_increment_rad = 2.0 * nbv::kPi / 90.0;
        for (int beam = 0; beam < 90; ++beam)
            scan.ranges_m.push_back(range(rng));
        map.insertScan(Pose2{x(rng), y(rng), angle(rng)}, scan);
        if (scan_index % 10 == 9)
            expectSliceEqualsOctree(map);
    }
    map.setCellState(Index(10, 10), CellState::Unknown);
    map.setCellState(Index(11, 10), CellState::Occupied);
    expectSliceEqualsOctree(map);
}

TEST(OccupancyMap, FrontierIsAKnownFreeCellWithAnUnknownNeighbour)
{
    const OccupancyMap map = nbv_test::mapFromRows({
        "?????",
        "?...#",
        "?...#",
        "?####",
    });
    EXPECT_TRUE(map.isFrontier(Index(1, 2)));   // unknown to the west and north
    EXPECT_TRUE(map.isFrontier(Index(2, 2)));   // unknown to the north
    EXPECT_FALSE(map.isFrontier(Index(2, 1)));  // all neighbours known
    EXPECT_FALSE(map.isFrontier(Index(0, 1)));  // unknown itself
    EXPECT_FALSE(map.isFrontier(Index(4, 2)));  // occupied
    EXPECT_EQ(map.frontierCells().size(), 4u);  // (1,1), (1,2), (2,2), (3,2)
}

TEST(OccupancyMap, ListsAndCountsTheCellsIsFrontierAccepts)
{
    // The whole-map scans test a row at a time; they must find what isFrontier() finds, at the edges too.
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> pick(0, 2);
    for (int trial = 0; trial < 20; ++trial)
    {
        std::vector<std::string> rows = nbv_test::filledRows(1 + trial % 7, 1 + trial % 5, '.');
        for (auto &row : rows)
            for (char &cell : row)
                cell = ".?#"[pick(rng)];
        const OccupancyMap map = nbv_test::mapFromRows(rows);
        std::vector<Index> expected;
        for (int row = 0; row < map.geometry().height(); ++row)
            for (int column = 0; column < map.geometry().width(); ++column)
                if (map.isFrontier(Index(column, row)))
                    expected.emplace_back(column, row);
        EXPECT_EQ(map.frontierCells(), expected) << "trial " << trial;
        EXPECT_EQ(map.frontierCellCount(), expected.size()) << "trial " << trial;
    }
}

TEST(OccupancyMap, SavesAndLoadsBothOctomapFormats)
{
    OccupancyMap map(smallGrid());
    map.insertScan(Pose2{0.125, 0.525, 0.3}, singleBeam(0.8));
    for (const char *extension : {".bt", ".ot"})
    {
        const std::string path = testing::TempDir() + "/occupancy_map_roundtrip" + extension;
        map.save(path);
        const OccupancyMap loaded = OccupancyMap::load(path);
        EXPECT_EQ(loaded.knownCellCount(), map.knownCellCount()) << extension;
        const GridGeometry &grid = map.geometry();
        for (int row = 0; row < grid.height(); ++row)
            for (int column = 0; column < grid.width(); ++column)
            {
                const Position center = grid.centerOf(Index(column, row));
                ASSERT_EQ(loaded.stateAt(center), map.stateAt(center)) << extension << " at " << center.transpose();
            }
        std::remove(path.c_str());
    }
}

TEST(OccupancyMap, RefusesFilesItCannotRead)
{
    EXPECT_THROW(OccupancyMap::load("/nonexistent/map.bt"), std::runtime_error);
    EXPECT_THROW(OccupancyMap::load("map.png"), std::runtime_error);
    const std::string garbage = testing::TempDir() + "/garbage.bt";
    std::FILE *file = std::fopen(garbage.c_str(), "w");
    std::fputs("not an octree\n", file);
    std::fclose(file);
    EXPECT_THROW(OccupancyMap::load(garbage), std::runtime_error);
    std::remove(garbage.c_str());
    const OccupancyMap map(smallGrid());
    EXPECT_THROW(map.save("map.txt"), std::runtime_error);
}

TEST(OccupancyMap, ForgetsCellsOfAPrunedOctree)
{
    // A uniform map prunes its octree into large leaves; forgetting cells in it must expand them, and emptying a
    // whole block must remove its inner nodes cleanly (liboctomap's own deleteNode() asserts there).
    nbv::OccupancyMap map(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.05, 40, 40));
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x)
            map.setCellState(nbv::Index(x, y), nbv::CellState::Free);
    for (int y = 8; y < 16; ++y)
        for (int x = 8; x < 16; ++x)
            map.setCellState(nbv::Index(x, y), nbv::CellState::Unknown);
    EXPECT_EQ(map.knownCellCount(), 40u * 40u - 64u);
    std::size_t unknown_in_tree = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x)
        {
            const nbv::Position center = map.geometry().centerOf(nbv::Index(x, y));
            const bool erased = x >= 8 && x < 16 && y >= 8 && y < 16;
            EXPECT_EQ(map.state(nbv::Index(x, y)), erased ? nbv::CellState::Unknown : nbv::CellState::Free);
            const octomap::OcTreeNode *node = map.octree()->search(center.x(), center.y(), 0.0);
            unknown_in_tree += node == nullptr ? 1 : 0;
        }
    EXPECT_EQ(unknown_in_tree, 64u);
    // Forgetting every cell leaves an empty tree.
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x)
            map.setCellState(nbv::Index(x, y), nbv::CellState::Unknown);
    EXPECT_EQ(map.knownCellCount(), 0u);
    EXPECT_EQ(map.octree()->getNumLeafNodes(), 0u);
}

TEST(OccupancyMap, MergeTakesTheCellsTheOtherKnowsMoreSurely)
{
    OccupancyMap mine(smallGrid());
    OccupancyMap theirs(smallGrid());
    const Index both(3, 4), only_theirs(5, 6), only_mine(7, 8);
    mine.setCellState(both, CellState::Free);  // log-odds -2.0: less sure than an occupied clamp, 3.5
    theirs.setCellState(both, CellState::Occupied);
    theirs.setCellState(only_theirs, CellState::Free);
    mine.setCellState(only_mine, CellState::Occupied);
    const GridGeometry &grid = mine.geometry();
    std::vector<std::uint32_t> cells;
    for (const Index &cell : {both, only_theirs, only_mine})
        cells.push_back(static_cast<std::uint32_t>(grid.linear(cell)));

    const std::uint64_t revision = mine.revision();
    EXPECT_EQ(mine.mergeCells(theirs, cells).size(), 2u);
    EXPECT_EQ(mine.state(both), CellState::Occupied);
    EXPECT_EQ(mine.state(only_theirs), CellState::Free);
    EXPECT_EQ(mine.state(only_mine), CellState::Occupied);
    EXPECT_EQ(mine.knownCellCount(), 3u);
    EXPECT_GT(mine.revision(), revision);
    EXPECT_EQ(mine.octree()->search(0.05 * 3.5, 0.05 * 4.5, 0.025)->getLogOdds(), mine.logOdds(both));

    const std::uint64_t merged = mine.revision();
    EXPECT_TRUE(mine.mergeCells(theirs, cells).empty());  // again: nothing more
    EXPECT_EQ(mine.revision(), merged);
    EXPECT_EQ(theirs.mergeCells(mine, cells).size(), 1u);  // the other way: only the cell it did not know
    EXPECT_EQ(theirs.state(only_mine), CellState::Occupied);
}

TEST(OccupancyMap, MergeRefusesAMapOverAnotherGrid)
{
    OccupancyMap mine(smallGrid());
    const OccupancyMap shifted(GridGeometry(Position(0.05, 0.0), 0.05, 40, 40));
    EXPECT_THROW(mine.mergeCells(shifted, {0u}), std::invalid_argument);
}
