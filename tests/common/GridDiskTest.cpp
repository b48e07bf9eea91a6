#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "nbv/common/GridDisk.hpp"

using nbv::GridGeometry;
using nbv::Index;
using nbv::Position;

namespace
{
std::vector<Index> cellsOneByOne(const GridGeometry &grid, const Position &center_m, double radius_m)
{
    std::vector<Index> cells;
    nbv::forEachCellInDisk(grid, center_m, radius_m,
                           [&](const Index &cell)
                           {
                               cells.push_back(cell);
                               return true;
                           });
    return cells;
}

std::vector<Index> cellsRowByRow(const GridGeometry &grid, const Position &center_m, double radius_m)
{
    std::vector<Index> cells;
    nbv::forEachRowOfDisk(grid, center_m, radius_m,
                          [&](int row, int first_column, int last_column)
                          {
                              for (int column = first_column; column <= last_column; ++column)
                                  cells.emplace_back(column, row);
                              return true;
                          });
    return cells;
}

}  // namespace

TEST(GridDisk, RowsHoldExactlyTheCellsOfTheDisk)
{
    // Centres anywhere in cells (on their edges too), radii from a fraction of a cell to wider than the 64 columns
    // whose terms are kept, and radii that fall exactly on cell edges from a cell centre.
    const GridGeometry grid(Position(-1.3, 0.7), 0.05, 40, 30);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
    const double radii[] = {0.01, 0.05, 0.125, 0.24, 0.255, 0.3, 0.34, 1.0, 2.0};
    for (int trial = 0; trial < 200; ++trial)
    {
        Position center(coordinate(rng), coordinate(rng));
        if (trial % 4 == 0)
            center = grid.centerOf(grid.indexOf(center));
        if (trial % 4 == 1)
            center = grid.origin() + (grid.indexOf(center).cast<double>()) * grid.resolution();
        for (double radius : radii)
            EXPECT_EQ(cellsRowByRow(grid, center, radius), cellsOneByOne(grid, center, radius))
                << "centre (" << center.x() << ", " << center.y() << "), radius " << radius;
    }
}

TEST(GridDisk, AxisTermsAddUpToTheSquaredDistance)
{
    const GridGeometry grid(Position(0.1, -0.2), 0.05, 10, 10);
    const Position point(0.337, 0.0123);
    for (int x = -3; x < 13; ++x)
        for (int y = -3; y < 13; ++y)
            EXPECT_EQ(nbv::squaredAxisDistanceToCell(grid.origin().x(), grid.resolution(), x, point.x()) +
                          nbv::squaredAxisDistanceToCell(grid.origin().y(), grid.resolution(), y, point.y()),
                      nbv::squaredDistanceToCell(grid, Index(x, y), point));
}
