#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/navigation/Navigator.hpp"

using nbv::Position;

namespace
{
/// A 3 m x 2 m room (0.05 m cells) split by a wall from its bottom to 1.2 m, the way round it over the top.
nbv::OccupancyMap roomWithAWall()
{
    std::vector<std::string> rows(40, std::string(60, '.'));
    for (int row = 16; row < 40; ++row)
        rows[row][30] = '#';
    return nbv_test::mapFromRows(rows);
}

}  // namespace

TEST(Navigator, MeasuresAPathWithoutDrivingIt)
{
    const nbv::OccupancyMap map = roomWithAWall();
    nbv::Navigator navigator(map, nbv::RobotConfig{});
    std::vector<nbv::Index> known;
    for (std::size_t cell = 0; cell < map.geometry().cellCount(); ++cell)
        known.push_back(map.geometry().indexOfLinear(cell));
    const nbv::Pose2 robot{0.5, 0.4, 0.0};
    navigator.onMapUpdate(known, robot);
    EXPECT_DOUBLE_EQ(navigator.pathLengthLeft(robot.position()), 0.0) << "no goal yet";

    const Position beyond_the_wall(2.5, 0.4);
    const std::optional<double> around = navigator.pathLengthTo(beyond_the_wall, robot.position());
    ASSERT_TRUE(around);
    EXPECT_GT(*around, 2.8) << "over the wall's top end (2.88 m at least), not through it (2 m)";
    EXPECT_EQ(navigator.status(), nbv::NavigationStatus::Idle) << "measuring is not driving";
    EXPECT_FALSE(navigator.pathLengthTo(Position(1.5, 0.4), robot.position())) << "inside the wall";

    ASSERT_EQ(navigator.setGoal(beyond_the_wall, robot, 0.0), nbv::NavigationStatus::Driving);
    EXPECT_NEAR(navigator.pathLengthLeft(robot.position()), *around, 0.05);
}
