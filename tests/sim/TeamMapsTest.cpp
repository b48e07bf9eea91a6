#include <gtest/gtest.h>

#include "TeamMaps.hpp"

using nbv::CellState;
using nbv::Index;
using nbv::Position;

namespace
{
nbv::GridGeometry grid()
{
    return nbv::GridGeometry(Position(0.0, 0.0), 0.1, 100, 10);
}

/// Robot `robot` learns that `cell` is free, as a scan would tell it.
void learn(nbv::TeamMaps &maps, std::size_t robot, const Index &cell)
{
    maps.of(robot).setCellState(cell, CellState::Free);
    maps.noteChanges(robot, {cell});
}
}  // namespace

TEST(TeamMaps, RobotsOutOfRangeKeepTheirMapsToThemselves)
{
    nbv::TeamMaps maps(grid(), 2, 3.0);
    learn(maps, 0, Index(1, 1));
    const auto changed = maps.exchange({Position(0.5, 0.5), Position(3.6, 0.5)});
    EXPECT_TRUE(changed[0].empty());
    EXPECT_TRUE(changed[1].empty());
    EXPECT_EQ(maps.of(1).state(Index(1, 1)), CellState::Unknown);
}

TEST(TeamMaps, RobotsWithinRangeHearWhatTheyMissedOnceAndPassItOn)
{
    nbv::TeamMaps maps(grid(), 3, 3.0);
    learn(maps, 0, Index(1, 1));
    learn(maps, 2, Index(90, 1));
    // 0 and 2 are 5 m apart, 1 is within 3 m of both: 1 hears both, and passes on what it heard at the next exchange
    // (a scan later in an episode).
    const std::vector<Position> chain = {Position(0.5, 0.5), Position(3.0, 0.5), Position(5.5, 0.5)};
    EXPECT_EQ(maps.exchange(chain)[1].size(), 2u);
    maps.exchange(chain);
    for (std::size_t robot = 0; robot < 3; ++robot)
    {
        EXPECT_EQ(maps.of(robot).state(Index(1, 1)), CellState::Free) << "robot " << robot;
        EXPECT_EQ(maps.of(robot).state(Index(90, 1)), CellState::Free) << "robot " << robot;
    }
    for (const auto &cells : maps.exchange(chain))
        EXPECT_TRUE(cells.empty());  // nothing new: nothing heard again
}

TEST(TeamMaps, TalkIsARadiosRange)
{
    const nbv::TeamMaps maps(grid(), 2, 3.0);
    EXPECT_TRUE(maps.talk(Position(0.0, 0.0), Position(3.0, 0.0)));
    EXPECT_FALSE(maps.talk(Position(0.0, 0.0), Position(3.0, 0.1)));
}
