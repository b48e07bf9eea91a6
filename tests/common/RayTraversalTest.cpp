#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "nbv/common/RayTraversal.hpp"

using nbv::GridGeometry;
using nbv::Index;
using nbv::Position;

namespace
{
std::vector<Index> cellsOnRay(const GridGeometry &grid, const Position &from, const Position &to)
{
    std::vector<Index> cells;
    nbv::traverseRay(grid, from, to,
                     [&](const Index &cell)
                     {
                         cells.push_back(cell);
                         return true;
                     });
    return cells;
}

}  // namespace

TEST(RayTraversal, VisitsEveryCellAlongAnAxis)
{
    const GridGeometry grid(Position(0, 0), 1.0, 10, 10);
    const std::vector<Index> cells = cellsOnRay(grid, Position(0.5, 2.5), Position(4.5, 2.5));
    ASSERT_EQ(cells.size(), 5u);
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(cells[i], Index(i, 2));
}

TEST(RayTraversal, VisitsTheSupercoverOfADiagonal)
{
    const GridGeometry grid(Position(0, 0), 1.0, 10, 10);
    const std::vector<Index> cells = cellsOnRay(grid, Position(0.5, 0.2), Position(2.5, 1.2));
    // Slope 1/2 from (0.5, 0.2): crosses x = 1 at y = 0.45, y = 1 at x = 2.1, x = 2 at y = 0.95.
    const std::vector<Index> expected = {Index(0, 0), Index(1, 0), Index(2, 0), Index(2, 1)};
    EXPECT_EQ(cells, expected);
}

TEST(RayTraversal, StopsWhenTheVisitorSaysSo)
{
    const GridGeometry grid(Position(0, 0), 1.0, 10, 10);
    int visited = 0;
    const bool finished =
        nbv::traverseRay(grid, Position(0.5, 0.5), Position(8.5, 0.5), [&](const Index &) { return ++visited < 3; });
    EXPECT_FALSE(finished);
    EXPECT_EQ(visited, 3);
}

TEST(RayTraversal, InGridWalkEqualsTheGeneralWalkClippedToTheGrid)
{
    const GridGeometry grid(Position(-1.0, -2.0), 0.05, 60, 40);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(-2.0, 3.0), y(-3.0, 1.0);
    for (int trial = 0; trial < 2000; ++trial)
    {
        const Position from(x(rng), y(rng)), to(x(rng), y(rng));
        std::vector<std::size_t> expected;
        bool left_grid = false;
        // The general walk, cut to the cells it visits inside the grid before it first leaves it.
        nbv::traverseRay(grid, from, to,
                         [&](const Index &cell)
                         {
                             if (grid.contains(cell))
                             {
                                 if (left_grid)
                                     return false;
                                 expected.push_back(grid.linear(cell));
                             }
                             else if (!expected.empty())
                                 left_grid = true;
                             return true;
                         });
        std::vector<std::size_t> actual;
        const bool reached = nbv::traverseRayInGrid(grid, from, to,
                                                    [&](std::size_t cell)
                                                    {
                                                        actual.push_back(cell);
                                                        return true;
                                                    });
        ASSERT_EQ(actual, expected) << "ray " << from.transpose() << " -> " << to.transpose();
        EXPECT_EQ(reached, grid.containsPoint(to) && !left_grid && !expected.empty());
    }
}
