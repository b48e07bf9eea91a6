#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/navigation/AStarPlanner.hpp"

using nbv::AStarConfig;
using nbv::AStarPlanner;
using nbv::ClearanceMap;
using nbv::Position;

namespace
{
/// The default robot on 0.1 m cells.
const nbv::Footprint kFootprint(0.2, 0.1);

/// A 3 m x 2 m room (0.1 m cells) split by a wall, with a 0.8 m door between its top end and the map's edge (y 1.2
/// to 2 m), and an unknown pocket on the right.
std::vector<std::string> roomWithDoor()
{
    std::vector<std::string> rows(20, std::string(30, '.'));
    for (int row = 8; row < 20; ++row)
        rows[row][14] = '#';
    for (int row = 0; row < 20; ++row)
        for (int column = 25; column < 30; ++column)
            rows[row][column] = '?';
    return rows;
}

double pathLength(const std::vector<Position> &path)
{
    double length = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
        length += (path[i] - path[i - 1]).norm();
    return length;
}

}  // namespace

TEST(AStarPlanner, GoesThroughTheDoorKeepingClearOfTheWall)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(roomWithDoor(), 0.1);
    const ClearanceMap clearance(map, 1.0);
    const AStarPlanner planner(map, clearance, kFootprint);
    const auto path = planner.plan(Position(0.5, 0.5), Position(2.0, 0.5));
    ASSERT_TRUE(path.has_value());
    EXPECT_LE((path->back() - Position(2.0, 0.5)).norm(), AStarConfig{}.goal_tolerance_m + 1e-9);
    double lowest_y = 10.0;
    for (const Position &point : *path)
    {
        EXPECT_GE(clearance.clearanceAt(point), kFootprint.pathClearance() - 1e-6) << point.transpose();
        lowest_y = std::min(lowest_y, point.y());
    }
    // The wall stands from y = 0 to 1.2 m: the path goes round its top end, through the door.
    EXPECT_GT(pathLength(*path), 1.5);
}

TEST(AStarPlanner, NeverEntersUnknownSpace)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(roomWithDoor(), 0.1);
    const ClearanceMap clearance(map, 1.0);
    const AStarPlanner planner(map, clearance, kFootprint);
    EXPECT_FALSE(planner.plan(Position(0.5, 0.5), Position(2.8, 1.0)).has_value());
}

TEST(AStarPlanner, ReportsAnUnreachableGoal)
{
    std::vector<std::string> rows = roomWithDoor();
    for (int row = 0; row < 8; ++row)
        rows[row][14] = '#';  // close the door
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.1);
    const ClearanceMap clearance(map, 1.0);
    const AStarPlanner planner(map, clearance, kFootprint);
    EXPECT_FALSE(planner.plan(Position(0.5, 0.5), Position(2.0, 0.5)).has_value());
    EXPECT_FALSE(planner.plan(Position(0.5, 0.5), Position(50.0, 0.5)).has_value());
}

TEST(AStarPlanner, LeavesAGapItsMapNowShowsNarrowerThanThePathClearanceAllRound)
{
    // A corridor of 0.05 m cells whose walls leave 0.225 m to the centres of its two middle rows: under the path
    // clearance (0.24 m), over the escape clearance (0.21 m). The robot stands where a notch in the upper wall leaves
    // 0.257 m, so its own cell is traversable and none around it is: it drove in when its map showed the gap wider.
    // It leaves along the corridor, within the escape radius, into the room 0.45 m on.
    constexpr int kWidth = 40, kHeight = 24;
    std::vector<std::string> rows(kHeight, std::string(kWidth, '.'));
    const auto wall = [&](int x, int y) { rows[kHeight - 1 - y][x] = '#'; };
    for (int x = 0; x <= 12; ++x)
        for (int y = 0; y < kHeight; ++y)
            if (y <= 1 || y >= (x >= 4 && x <= 8 ? 13 : 12))
                wall(x, y);
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.05);
    const ClearanceMap clearance(map, 1.0);
    const nbv::Footprint footprint(0.2, 0.05);
    const nbv::Index start(6, 7);
    ASSERT_GE(clearance.clearance(start), footprint.pathClearance());
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx != 0 || dy != 0)
            {
                ASSERT_LT(clearance.clearance(start + nbv::Index(dx, dy)), footprint.pathClearance()) << dx << dy;
            }

    const AStarPlanner planner(map, clearance, footprint);
    const Position start_m = map.geometry().centerOf(start);
    const auto path = planner.plan(start_m, Position(1.525, 0.625));
    ASSERT_TRUE(path.has_value());
    for (const Position &point : *path)
    {
        EXPECT_GE(clearance.clearanceAt(point), footprint.escapeClearance() - 1e-6) << point.transpose();
        if ((point - start_m).norm() > AStarConfig{}.escape_radius_m + 0.05)
        {
            EXPECT_GE(clearance.clearanceAt(point), footprint.pathClearance() - 1e-6) << point.transpose();
        }
    }
}

TEST(AStarPlanner, RefusesSettingsThatCannotWorkTogether)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(roomWithDoor(), 0.1);
    // A field that stops at 0.2 m cannot tell a cell 0.24 m from the walls (0.2 m + 4 cm).
    const ClearanceMap short_field(map, 0.2);
    EXPECT_THROW(AStarPlanner(map, short_field, kFootprint), std::invalid_argument);
    const ClearanceMap clearance(map, 1.0);
    EXPECT_THROW(AStarPlanner(map, clearance, nbv::Footprint(0.2, 0.05)), std::invalid_argument);
}
