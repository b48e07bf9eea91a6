#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "TestMaps.hpp"
#include "nbv/common/FloodFill.hpp"
#include "nbv/common/GridNeighbours.hpp"
#include "nbv/exploration/FrontierReachability.hpp"
#include "nbv/map/FootprintChecker.hpp"

using nbv::FootprintChecker;
using nbv::Index;
using nbv::Position;

TEST(FootprintChecker, AcceptsOnlyKnownFreeFootprints)
{
    std::vector<std::string> rows = nbv_test::filledRows(40, 40, '.');
    rows[20][30] = '#';  // an occupied cell spanning x [1.5, 1.55), y [0.95, 1.0)
    for (int column = 0; column < 40; ++column)
        rows[0][column] = '?';  // the top row, y [1.95, 2.0), is unknown
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows);
    const FootprintChecker checker(map, 0.2);
    EXPECT_TRUE(checker.isFree(Position(0.5, 0.5)));
    EXPECT_FALSE(checker.isFree(Position(1.3, 0.97)));  // 0.2 m from the wall cell: touches it
    EXPECT_TRUE(checker.isFree(Position(1.25, 0.97)));  // 0.25 m away
    EXPECT_FALSE(checker.isFree(Position(1.0, 1.8)));   // reaches into the unknown row
    EXPECT_FALSE(checker.isFree(Position(0.1, 0.5)));   // sticks out of the map
}

TEST(FootprintChecker, FclSeesTheOccupiedVoxelsOfTheOctree)
{
    std::vector<std::string> rows = nbv_test::filledRows(40, 40, '.');
    rows[20][30] = '#';
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows);
    const FootprintChecker checker(map, 0.2);
    EXPECT_TRUE(checker.collidesWithOctree(Position(1.4, 0.97)));
    EXPECT_FALSE(checker.collidesWithOctree(Position(1.2, 0.97)));
    EXPECT_FALSE(checker.collidesWithOctree(Position(0.5, 0.5)));
}

TEST(FrontierReachability, FindsAFrontierOnlyThroughSpaceTheFootprintFits)
{
    // A 2 m x 1 m room; a wall with a 0.3 m gap (too narrow for a 0.4 m robot) separates the robot from unknown.
    std::vector<std::string> rows = nbv_test::filledRows(40, 20, '.');
    for (int row = 0; row < 20; ++row)
    {
        rows[row][20] = (row >= 8 && row < 14) ? '.' : '#';
        for (int column = 30; column < 40; ++column)
            rows[row][column] = '?';
    }
    const nbv::OccupancyMap narrow = nbv_test::mapFromRows(rows);
    EXPECT_FALSE(nbv::isFrontierReachable(FootprintChecker(narrow, 0.2), Position(0.4, 0.5), 0.3, 3));
    for (int row = 2; row < 18; ++row)
        rows[row][20] = '.';
    const nbv::OccupancyMap wide = nbv_test::mapFromRows(rows);
    EXPECT_TRUE(nbv::isFrontierReachable(FootprintChecker(wide, 0.2), Position(0.4, 0.5), 0.3, 3));
}

TEST(FrontierReachability, ReachableCellsJoinTheSidesOfEveryStartAndStopAtAGapTooNarrow)
{
    // Two rooms split by a wall at column 20 with a 0.3 m gap: too narrow for a 0.2 m radius.
    std::vector<std::string> rows = nbv_test::filledRows(40, 20, '.');
    for (int row = 0; row < 20; ++row)
        rows[row][20] = (row >= 8 && row < 14) ? '.' : '#';
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows);
    const FootprintChecker footprint(map, 0.2);
    const nbv::GridGeometry &grid = map.geometry();
    const auto reached = [&](const std::vector<std::uint8_t> &marks, const Position &position)
    { return marks[grid.linear(grid.indexOf(position))] == nbv::kReached; };
    const Position left(0.5, 0.5), right(1.5, 0.5);
    const std::vector<std::uint8_t> from_left = nbv::reachableCells(footprint, {left});
    EXPECT_TRUE(reached(from_left, Position(0.5, 0.7)));
    EXPECT_FALSE(reached(from_left, right));
    const std::vector<std::uint8_t> from_both = nbv::reachableCells(footprint, {left, right});
    EXPECT_TRUE(reached(from_both, Position(0.5, 0.7)));
    EXPECT_TRUE(reached(from_both, Position(1.5, 0.7)));
    EXPECT_FALSE(reached(from_both, Position(1.02, 0.45))) << "the gap itself is too narrow to stand in";
}

TEST(FrontierReachability, AgreesWithAFloodOverTheWholeMapsFrontierCounts)
{
    // The fill asks about frontier cells near the cells it reaches only; the answer must be that of the definition:
    // a flood fill that stops where frontierCellsWithin() counts enough. Random rooms of free, wall and unknown cells.
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> pick(0, 9);
    for (int trial = 0; trial < 40; ++trial)
    {
        // Narrow maps and maps over a few 64-cell words of frontier bits per row.
        std::vector<std::string> rows = nbv_test::filledRows(trial % 2 == 0 ? 30 : 150, 24, '.');
        for (auto &row : rows)
            for (char &cell : row)
                cell = pick(rng) == 0 ? '#' : (pick(rng) == 0 ? '?' : '.');
        const nbv::OccupancyMap map = nbv_test::mapFromRows(rows);
        const FootprintChecker footprint(map, 0.1);
        const nbv::GridGeometry &grid = map.geometry();
        const Position start = grid.centerOf(Index(15, 12));
        for (const unsigned int min_cells : {1u, 3u, 8u})
        {
            const std::vector<std::uint16_t> near = nbv::frontierCellsWithin(map, 0.2);
            std::vector<std::uint8_t> marks(grid.cellCount(), nbv::kUnvisited);
            const bool exhausted = nbv::floodFill(
                grid, grid.indexOf(start), nbv::kFourNeighbours, marks,
                [&](const Index &cell) { return footprint.isKnownFree(grid.centerOf(cell)); },
                [&](const Index &cell) { return near[grid.linear(cell)] < min_cells; }, nbv::FillOrder::BreadthFirst);
            EXPECT_EQ(nbv::isFrontierReachable(footprint, start, 0.2, min_cells), !exhausted)
                << "trial " << trial << ", at least " << min_cells << " frontier cells";
        }
    }
}

namespace
{
/// FCL asked directly, as nbv::FootprintChecker asks it: a cylinder of the footprint, or a box swept between two
/// centres, 0.8 cells tall in the middle of the slice layer, against the map's octree.
bool fclCollides(const nbv::OccupancyMap &map, const std::shared_ptr<fcl::CollisionGeometryd> &shape,
                 const fcl::Transform3d &pose)
{
    const fcl::CollisionObjectd octree(std::make_shared<fcl::OcTreed>(map.octree()));
    const fcl::CollisionObjectd object(shape, pose);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&object, &octree, request, result);
    return result.isCollision();
}

bool fclDiskCollides(const nbv::OccupancyMap &map, const Position &center, double radius)
{
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translate(fcl::Vector3d(center.x(), center.y(), 0.5 * map.resolution()));
    return fclCollides(map, std::make_shared<fcl::Cylinderd>(radius, 0.8 * map.resolution()), pose);
}

bool fclSweepCollides(const nbv::OccupancyMap &map, const Position &from, const Position &to, double radius)
{
    const Position delta = to - from;
    const Position middle = 0.5 * (from + to);
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translate(fcl::Vector3d(middle.x(), middle.y(), 0.5 * map.resolution()));
    pose.rotate(Eigen::AngleAxisd(std::atan2(delta.y(), delta.x()), fcl::Vector3d::UnitZ()));
    return fclCollides(map, std::make_shared<fcl::Boxd>(delta.norm(), 2.0 * radius, 0.8 * map.resolution()), pose);
}

}  // namespace

TEST(FootprintChecker, AnswersAsFclWhereverItSparesFclTheQuery)
{
    // The checker leaves FCL out where no occupied voxel comes near; where one does, FCL decides. Random rooms, with
    // disks and sweeps both near walls and far from them, against FCL asked every time.
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> pick(0, 99);
    std::uniform_real_distribution<double> coordinate(0.3, 1.7);
    std::uniform_real_distribution<double> step(-0.6, 0.6);
    for (int trial = 0; trial < 10; ++trial)
    {
        std::vector<std::string> rows = nbv_test::filledRows(40, 40, '.');
        for (auto &row : rows)
            for (char &cell : row)
                cell = pick(rng) < 1 ? '#' : (pick(rng) < 5 ? '?' : '.');
        const nbv::OccupancyMap map = nbv_test::mapFromRows(rows);
        const double radius = trial % 2 == 0 ? 0.2 : 0.24;
        const FootprintChecker checker(map, radius);
        int collisions = 0;
        for (int probe = 0; probe < 300; ++probe)
        {
            const Position from(coordinate(rng), coordinate(rng));
            const Position to = from + Position(step(rng), step(rng));
            const bool disk = fclDiskCollides(map, from, radius);
            ASSERT_EQ(checker.collidesWithOctree(from), disk) << "trial " << trial << ", centre " << from.transpose();
            ASSERT_EQ(checker.sweepCollidesWithOctree(from, to), fclSweepCollides(map, from, to, radius))
                << "trial " << trial << ", from " << from.transpose() << " to " << to.transpose();
            collisions += disk ? 1 : 0;
        }
        EXPECT_GT(collisions, 0) << "trial " << trial << ": the walls should be hit sometimes";
        EXPECT_LT(collisions, 300) << "trial " << trial << ": and missed sometimes";
    }
}
