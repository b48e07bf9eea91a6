#include <gtest/gtest.h>

#include <algorithm>

#include "TestMaps.hpp"
#include "nbv/exploration/FrontierSearch.hpp"

using nbv::Position;

TEST(FrontierSearch, GroupsFrontierCellsAndMeasuresThem)
{
    // 1 m cells. A free room; unknown beyond its left and right edges; a wall row in the middle of the right edge
    // splits the right frontier in two.
    const nbv::OccupancyMap map = nbv_test::mapFromRows(
        {
            "##########",
            "?........?",
            "?........?",
            "?........#",
            "?........?",
            "##########",
        },
        1.0);
    std::vector<nbv::Frontier> frontiers = nbv::searchFrontiers(map, Position(4.5, 2.5));
    ASSERT_EQ(frontiers.size(), 3u);
    std::sort(frontiers.begin(), frontiers.end(),
              [](const nbv::Frontier &a, const nbv::Frontier &b) { return a.cells.size() > b.cells.size(); });
    EXPECT_EQ(frontiers[0].cells.size(), 4u);  // the left column, x = 1
    EXPECT_TRUE(frontiers[0].centroid_m.isApprox(Position(1.5, 3.0)));
    EXPECT_DOUBLE_EQ(frontiers[0].size_m(), 4.0);
    EXPECT_NEAR(frontiers[0].min_distance_m, 3.0, 1e-12);
    EXPECT_EQ(frontiers[1].cells.size(), 2u);  // right column, the two cells above the wall
    EXPECT_EQ(frontiers[2].cells.size(), 1u);  // right column, the cell below it
    EXPECT_TRUE(frontiers[2].middle_m.isApprox(Position(8.5, 1.5)));
}

TEST(FrontierSearch, FindsOnlyFrontiersReachableThroughFreeSpace)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(
        {
            "#########",
            "?...#...?",
            "?...#...?",
            "#########",
        },
        1.0);
    const std::vector<nbv::Frontier> frontiers = nbv::searchFrontiers(map, Position(2.5, 1.5));
    ASSERT_EQ(frontiers.size(), 1u);
    EXPECT_LT(frontiers[0].centroid_m.x(), 4.0);
    EXPECT_TRUE(nbv::searchFrontiers(nbv_test::mapFromRows(nbv_test::filledRows(5, 5, '?')), Position(2, 2)).empty());
}
