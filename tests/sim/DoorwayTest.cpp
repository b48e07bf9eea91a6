// Navigation through the doors and corridors real buildings have: the 0.2 m robot drives through a 0.6 m door and
// along a 0.7 m corridor, straight or diagonal, at world cells of 0.03 to 0.1 m, and never touches a wall.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "nbv/sim/Episode.hpp"

using nbv::Index;
using nbv::Position;

namespace
{
/// Cells of `metres`, rounded up: a passage drawn this many cells wide is never narrower than asked.
int cellsFor(double metres, double resolution)
{
    return static_cast<int>(std::ceil(metres / resolution - 1e-9));
}

/// A width x height world whose wall cells are those `is_wall` picks (by cell index), inside a one-cell outer wall.
nbv::World worldOf(double width_m, double height_m, double resolution,
                   const std::function<bool(const Index &)> &is_wall)
{
    const nbv::GridGeometry grid(Position(0.0, 0.0), resolution, cellsFor(width_m, resolution),
                                 cellsFor(height_m, resolution));
    std::vector<std::uint8_t> walls(grid.cellCount(), 0);
    for (int row = 0; row < grid.height(); ++row)
        for (int column = 0; column < grid.width(); ++column)
        {
            const Index cell(column, row);
            const bool border = column == 0 || row == 0 || column == grid.width() - 1 || row == grid.height() - 1;
            walls[grid.linear(cell)] = border || is_wall(cell) ? 1 : 0;
        }
    return nbv::World(grid, std::move(walls));
}

/// A 3 m room, a 0.1 m wall with a 0.6 m door at y 1.2 m, and behind it a 0.7 m corridor at y 1.15 m to x 5.9 m.
nbv::World doorAndCorridor(double resolution)
{
    const int wall_from = static_cast<int>(std::round(3.0 / resolution));
    const int wall_to = wall_from + cellsFor(0.1, resolution);
    const int door_from = static_cast<int>(std::round(1.2 / resolution));
    const int door_to = door_from + cellsFor(0.6, resolution);
    const int corridor_from = static_cast<int>(std::round(1.15 / resolution));
    const int corridor_to = corridor_from + cellsFor(0.7, resolution);
    return worldOf(6.0, 3.0, resolution,
                   [=](const Index &cell)
                   {
                       if (cell.x() >= wall_from && cell.x() < wall_to)
                           return cell.y() < door_from || cell.y() >= door_to;
                       return cell.x() >= wall_to && (cell.y() < corridor_from || cell.y() >= corridor_to);
                   });
}

/// Two 2.5 m rooms at opposite corners of a 6 m square, joined by a corridor along y = x whose wall squares stay
/// 0.3 m from its centre line: at least 0.6 m wide everywhere, with the steps a grid gives a diagonal wall.
nbv::World diagonalCorridor(double resolution)
{
    const double half_diagonal = 0.5 * std::sqrt(2.0) * resolution;  // how far a square reaches towards the line
    return worldOf(6.0, 6.0, resolution,
                   [=](const Index &cell)
                   {
                       const Position centre = (cell.cast<double>() + Position(0.5, 0.5)) * resolution;
                       const bool in_room = centre.maxCoeff() < 2.5 || centre.minCoeff() > 3.5;
                       const double from_line = std::abs(centre.x() - centre.y()) / std::sqrt(2.0);
                       return !in_room && from_line >= 0.3 + half_diagonal;
                   });
}

/// Two 0.9 m corridors side by side, split by a 0.1 m wall that ends 0.8 m short of the far wall: the way from one
/// to the other is a U-turn round the wall's end.
nbv::World uTurnRoundAWallsEnd(double resolution)
{
    const int wall_from = static_cast<int>(std::round(1.0 / resolution));
    const int wall_to = wall_from + cellsFor(0.1, resolution);
    const int wall_top = static_cast<int>(std::round(3.1 / resolution));
    return worldOf(2.1, 4.0, resolution,
                   [=](const Index &cell)
                   { return cell.x() >= wall_from && cell.x() < wall_to && cell.y() < wall_top; });
}

/// A 3 m room split by a 0.1 m wall from the west wall to x = 1.6 m, at y = 1.5 m.
nbv::World wallEndingInARoom(double resolution)
{
    const int wall_end = static_cast<int>(std::round(1.6 / resolution));
    const int wall_from = static_cast<int>(std::round(1.5 / resolution));
    const int wall_to = wall_from + cellsFor(0.1, resolution);
    return worldOf(3.0, 3.0, resolution,
                   [=](const Index &cell)
                   { return cell.x() < wall_end && cell.y() >= wall_from && cell.y() < wall_to; });
}

/// Sends the robot to each goal in turn, then says exploration is complete.
class GoalsInTurn : public nbv::GoalPlanner
{
public:
    explicit GoalsInTurn(std::vector<Position> goals) : goals_(std::move(goals)) {}
    std::string name() const override { return "goals_in_turn"; }
    nbv::GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &) override
    {
        nbv::GoalDecision decision;
        decision.status =
            next_ < goals_.size() ? nbv::GoalDecision::Status::Goal : nbv::GoalDecision::Status::ExplorationComplete;
        if (next_ < goals_.size())
            decision.goal_m = goals_[next_++];
        return decision;
    }

private:
    std::vector<Position> goals_;
    std::size_t next_{0};
};

/// Drives the robot from `start` to each goal in `world`, at the world's own cell size, and checks that it got to
/// the last one without giving up a goal or touching a wall.
void expectDrivesThrough(const nbv::World &world, const nbv::Pose2 &start, const std::vector<Position> &goals)
{
    GoalsInTurn planner(goals);
    nbv::EpisodeConfig config;
    config.start = start;
    config.time_limit_s = 300.0;
    config.map_resolution_m = world.geometry().resolution();
    config.thresholds = nbv::CoverageThresholds::squareMetres({1.0});
    config.exact = true;  // navigation's geometry at each cell size, not the sensor's errors
    nbv::Episode episode(world, planner, config);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
    EXPECT_EQ(result.failed_goals, 0);
    const Position end(result.trajectory.back().x_m, result.trajectory.back().y_m);
    EXPECT_LT((end - goals.back()).norm(), 0.35) << "ended at " << end.transpose();
    for (const nbv::Pose2 &pose : result.trajectory)
        ASSERT_FALSE(world.diskCollides(pose.position(), config.robot.radius_m))
            << "touched a wall at " << pose.x_m << ", " << pose.y_m;
}

class Doorways : public ::testing::TestWithParam<double>
{
};

}  // namespace

TEST_P(Doorways, ThroughADoorAndAlongACorridor)
{
    const double resolution = GetParam();
    expectDrivesThrough(doorAndCorridor(resolution), nbv::Pose2{1.0, 1.5, 0.0},
                        {Position(2.5, 1.5), Position(5.5, 1.5)});
}

TEST_P(Doorways, AlongADiagonalCorridor)
{
    const double resolution = GetParam();
    expectDrivesThrough(diagonalCorridor(resolution), nbv::Pose2{1.0, 1.0, nbv::kPi / 4.0},
                        {Position(2.0, 2.0), Position(5.0, 5.0)});
}

TEST_P(Doorways, RoundAWallsEnd)
{
    const double resolution = GetParam();
    expectDrivesThrough(uTurnRoundAWallsEnd(resolution), nbv::Pose2{0.55, 1.0, nbv::kPi / 2.0},
                        {Position(0.55, 3.5), Position(1.55, 3.5), Position(1.55, 1.0)});
}

// Found by the soak (maze_016_100mm): the robot stood 0.22 m below a wall's end, facing north, and its path rounded
// the end to the east. A target 0.6 m along the path lay across the wall: the robot crept and turned until the
// navigator gave up, goal after goal.
TEST_P(Doorways, RoundAWallsEndItStandsBelow)
{
    const double resolution = GetParam();
    // 0.07 m west of the wall's end and 0.22 m below its face, wherever the grid puts them.
    const double end_x = std::round(1.6 / resolution) * resolution;
    const double face_y = std::round(1.5 / resolution) * resolution;
    expectDrivesThrough(wallEndingInARoom(resolution), nbv::Pose2{end_x - 0.07, face_y - 0.22, 1.17},
                        {Position(1.9, 2.2), Position(1.0, 2.3)});
}

INSTANTIATE_TEST_SUITE_P(AtEveryCellSize, Doorways, ::testing::Values(0.03, 0.05, 0.07, 0.1),
                         [](const ::testing::TestParamInfo<double> &info)
                         { return std::to_string(static_cast<int>(std::round(info.param * 1000))) + "mm"; });
