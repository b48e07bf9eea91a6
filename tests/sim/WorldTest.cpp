#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "TestMaps.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/common/RayTraversal.hpp"
#include "nbv/io/MapServerLoader.hpp"
#include "nbv/sim/World.hpp"

using nbv::Index;
using nbv::Position;
using nbv::World;

namespace
{
/// Reference ray cast: walk every cell and intersect the first wall exactly.
double bruteForceRay(const World &world, const Position &origin, double angle, double max_range)
{
    const Position direction(std::cos(angle), std::sin(angle));
    const nbv::GridGeometry &grid = world.geometry();
    double range = std::numeric_limits<double>::infinity();
    nbv::traverseRay(grid, origin, origin + max_range * direction,
                     [&](const Index &cell)
                     {
                         if (!world.isWall(cell))
                             return true;
                         const Position low = grid.origin() + cell.cast<double>() * grid.resolution();
                         const Position high = low + Position::Constant(grid.resolution());
                         double t = 0.0;
                         for (int axis = 0; axis < 2; ++axis)
                             if (direction[axis] != 0.0)
                                 t = std::max(t, std::min((low[axis] - origin[axis]) / direction[axis],
                                                          (high[axis] - origin[axis]) / direction[axis]));
                         range = t;
                         return false;
                     });
    return range <= max_range ? range : std::numeric_limits<double>::infinity();
}

}  // namespace

TEST(World, CastsRaysExactlyAgainstSquareCells)
{
    const World world = nbv_test::worldFromRows(
        {
            "##########",
            "#........#",
            "#........#",
            "#........#",
            "##########",
        },
        1.0);
    EXPECT_NEAR(world.castRay(Position(2.5, 2.5), 0.0, 20.0), 6.5, 1e-12);
    EXPECT_NEAR(world.castRay(Position(2.5, 2.5), nbv::kPi / 2.0, 20.0), 1.5, 1e-12);
    EXPECT_NEAR(world.castRay(Position(2.5, 2.5), nbv::kPi, 20.0), 1.5, 1e-12);
    EXPECT_NEAR(world.castRay(Position(2.5, 2.5), nbv::kPi / 4.0, 20.0), 1.5 * nbv::kSqrt2, 1e-12);
    EXPECT_TRUE(std::isinf(world.castRay(Position(2.5, 2.5), 0.0, 6.0)));
}

TEST(World, SphereTracedRaysEqualTheCellByCellWalk)
{
    const nbv::WorldFile maze = nbv::loadMapServerWorld(std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml");
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coordinate(0.3, 19.7), angle(-nbv::kPi, nbv::kPi);
    int compared = 0;
    while (compared < 3000)
    {
        const Position origin(coordinate(rng), coordinate(rng));
        if (maze.world.isWallAt(origin))
            continue;
        const double a = angle(rng);
        const double expected = bruteForceRay(maze.world, origin, a, 8.0);
        const double actual = maze.world.castRay(origin, a, 8.0);
        if (std::isinf(expected))
            ASSERT_TRUE(std::isinf(actual));
        else
            ASSERT_NEAR(actual, expected, 1e-9) << "from " << origin.transpose() << " at " << a;
        ++compared;
    }
}

TEST(World, OutsideTheGridIsWall)
{
    const World world = nbv_test::worldFromRows(nbv_test::filledRows(4, 4, '.'), 1.0);
    EXPECT_TRUE(world.isWall(Index(-1, 0)));
    EXPECT_NEAR(world.castRay(Position(1.5, 1.5), 0.0, 10.0), 2.5, 1e-12);
}

TEST(World, DiskCollisionIsExactForSquareCells)
{
    const World world = nbv_test::worldFromRows(
        {
            ".....",
            ".....",
            "..#..",
            ".....",
            ".....",
        },
        1.0);
    // The wall cell spans [2, 3] x [2, 3].
    EXPECT_TRUE(world.diskCollides(Position(1.5, 2.5), 0.6));
    EXPECT_FALSE(world.diskCollides(Position(1.5, 2.5), 0.49));
    EXPECT_FALSE(world.diskCollides(Position(1.5, 1.5), 0.7));  // corner at distance sqrt(0.5) = 0.707
    EXPECT_TRUE(world.diskCollides(Position(1.5, 1.5), 0.71));
}

TEST(World, DiskCollisionAgreesWithTheCellByCellTestEverywhere)
{
    // diskCollides decides clear-cut cases from the distance field: it must give the exact test's answer anyway.
    const nbv::WorldFile maze = nbv::loadMapServerWorld(std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml");
    const nbv::GridGeometry &grid = maze.world.geometry();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coordinate(-0.5, 20.5), radius(0.05, 1.0);
    int collisions = 0;
    for (int i = 0; i < 20000; ++i)
    {
        const Position center(coordinate(rng), coordinate(rng));
        const double r = radius(rng);
        const bool exact =
            !nbv::forEachCellInDisk(grid, center, r, [&](const Index &cell) { return !maze.world.isWall(cell); });
        ASSERT_EQ(maze.world.diskCollides(center, r), exact) << center.transpose() << " radius " << r;
        collisions += exact ? 1 : 0;
    }
    EXPECT_GT(collisions, 2000);
    EXPECT_LT(collisions, 18000);
}

TEST(World, TranslatedMovesTheWallsAndNothingElse)
{
    const nbv::World world = nbv_test::worldFromRows({"#...", "....", "...."}, 1.0);
    const nbv::World moved = world.translated(Position(0.25, -0.5));
    // The wall cell spans x 0 .. 1, y 2 .. 3, and moved x 0.25 .. 1.25, y 1.5 .. 2.5.
    EXPECT_FALSE(world.isWallAt(Position(1.1, 2.0)));
    EXPECT_TRUE(moved.isWallAt(Position(1.1, 2.0)));
    EXPECT_DOUBLE_EQ(world.castRay(Position(3.0, 2.2), nbv::kPi, 5.0), 2.0);
    EXPECT_DOUBLE_EQ(moved.castRay(Position(3.0, 2.2), nbv::kPi, 5.0), 1.75);
    EXPECT_EQ(moved.freeCellCount(), world.freeCellCount());
}
