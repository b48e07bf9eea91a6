#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/map/MapChangeTracker.hpp"

using nbv::CellBox;
using nbv::Index;

TEST(MapChangeTracker, FirstLookIsTheWholeMapThenOnlyWhatChanged)
{
    nbv::OccupancyMap map(nbv::GridGeometry(nbv::Position(0, 0), 0.05, 70, 40));
    nbv::MapChangeTracker tracker(32);
    const std::vector<CellBox> first = tracker.changes(map);
    EXPECT_TRUE(tracker.wholeMapChanged());
    EXPECT_EQ(first.size(), 3u * 2u);  // 70 x 40 cells in blocks of 32: 3 x 2 blocks, the last ones clipped
    EXPECT_EQ(first.back().high, Index(69, 39));

    EXPECT_TRUE(tracker.changes(map).empty());
    EXPECT_FALSE(tracker.wholeMapChanged());

    map.setCellState(Index(40, 5), nbv::CellState::Free);
    const std::vector<CellBox> one = tracker.changes(map);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].low, Index(32, 0));
    EXPECT_EQ(one[0].high, Index(63, 31));
    EXPECT_TRUE(tracker.changes(map).empty());  // the copy took the change
}

TEST(MapChangeTracker, AnotherGridOrForgetGivesTheWholeMapAgain)
{
    nbv::OccupancyMap map(nbv::GridGeometry(nbv::Position(0, 0), 0.05, 10, 10));
    nbv::OccupancyMap moved(nbv::GridGeometry(nbv::Position(1, 0), 0.05, 10, 10));
    nbv::MapChangeTracker tracker(4);
    tracker.changes(map);
    EXPECT_EQ(tracker.changes(moved).size(), 9u);
    EXPECT_TRUE(tracker.wholeMapChanged());
    tracker.forget();
    EXPECT_EQ(tracker.changes(moved).size(), 9u);
    EXPECT_THROW(nbv::MapChangeTracker(0), std::invalid_argument);
}
