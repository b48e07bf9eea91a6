#include <gtest/gtest.h>

#include <vector>

#include "nbv/common/FloodFill.hpp"
#include "nbv/common/GridNeighbours.hpp"

using nbv::GridGeometry;
using nbv::Index;

namespace
{
/// A 4 x 3 grid of 1 m cells; `open` marks the cells a fill may enter, row 0 first.
const GridGeometry kGrid(nbv::Position(0.0, 0.0), 1.0, 4, 3);

std::vector<Index> fill(const std::vector<int> &open, const Index &seed, bool eight_connected)
{
    std::vector<std::uint8_t> marks(kGrid.cellCount(), nbv::kUnvisited);
    std::vector<Index> reached;
    const auto enter = [&](const Index &cell) { return open[kGrid.linear(cell)] != 0; };
    const auto visit = [&](const Index &cell)
    {
        reached.push_back(cell);
        return true;
    };
    if (eight_connected)
        nbv::floodFill(kGrid, seed, nbv::kEightNeighbours, marks, enter, visit);
    else
        nbv::floodFill(kGrid, seed, nbv::kFourNeighbours, marks, enter, visit);
    return reached;
}

}  // namespace

TEST(FloodFill, ReachesTheFourConnectedRegionOfTheSeed)
{
    // Row 0: 1 1 0 1   row 1: 0 1 0 1   row 2: 1 0 0 1. From (0, 0): (0, 0), (1, 0), (1, 1).
    const std::vector<int> open{1, 1, 0, 1, 0, 1, 0, 1, 1, 0, 0, 1};
    const std::vector<Index> reached = fill(open, Index(0, 0), false);
    ASSERT_EQ(reached.size(), 3u);
    EXPECT_EQ(reached[0], Index(0, 0));
    EXPECT_EQ(reached[1], Index(1, 0));
    EXPECT_EQ(reached[2], Index(1, 1));
}

TEST(FloodFill, CrossesCornersWhenEightConnected)
{
    // (1, 1) touches (0, 2) at a corner only.
    const std::vector<int> open{1, 1, 0, 1, 0, 1, 0, 1, 1, 0, 0, 1};
    EXPECT_EQ(fill(open, Index(0, 0), false).size(), 3u);
    EXPECT_EQ(fill(open, Index(0, 0), true).size(), 4u);
}

TEST(FloodFill, StopsWhenTheVisitorSaysSoAndMarksWhatItRefused)
{
    const std::vector<int> open(kGrid.cellCount(), 1);
    std::vector<std::uint8_t> marks(kGrid.cellCount(), nbv::kUnvisited);
    int visits = 0;
    const bool finished = nbv::floodFill(
        kGrid, Index(0, 0), nbv::kFourNeighbours, marks, [](const Index &) { return true; },
        [&](const Index &) { return ++visits < 5; });
    EXPECT_FALSE(finished);
    EXPECT_EQ(visits, 5);

    std::vector<std::uint8_t> walls(kGrid.cellCount(), nbv::kUnvisited);
    nbv::floodFill(
        kGrid, Index(0, 0), nbv::kFourNeighbours, walls, [](const Index &cell) { return cell.x() == 0; },
        [](const Index &) { return true; });
    EXPECT_EQ(walls[kGrid.linear(Index(0, 2))], nbv::kReached);
    EXPECT_EQ(walls[kGrid.linear(Index(1, 0))], nbv::kRefused);
    EXPECT_EQ(walls[kGrid.linear(Index(3, 2))], nbv::kUnvisited);
}
