#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "TestMaps.hpp"
#include "nbv/sim/Episode.hpp"

using nbv::Episode;
using nbv::EpisodeConfig;
using nbv::GoalDecision;
using nbv::Position;

namespace
{
/// Sends its robot to a fixed list of goals, then says exploration is complete.
class GoalsInOrder : public nbv::GoalPlanner
{
public:
    explicit GoalsInOrder(std::vector<Position> goals) : goals_(std::move(goals)) {}
    std::string name() const override { return "goals_in_order"; }
    GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &) override
    {
        GoalDecision decision;
        if (next_ == goals_.size())
        {
            decision.status = GoalDecision::Status::ExplorationComplete;
            return decision;
        }
        decision.status = GoalDecision::Status::Goal;
        decision.goal_m = goals_[next_++];
        return decision;
    }

private:
    std::vector<Position> goals_;
    std::size_t next_{0};
};

/// Two 2.5 m x 2.5 m rooms at 0.05 m cells joined by a corridor 3 m long and `corridor_cells` wide, centred at
/// y = 1.25 m; the left room spans x 0..2.5 m, the right one x 5.5..8 m.
nbv::World twoRoomsAndACorridor(int corridor_cells)
{
    std::vector<std::string> rows(50, std::string(160, '.'));
    for (int row = 0; row < 50; ++row)
        for (int column = 50; column < 110; ++column)
        {
            const bool in_corridor = std::abs(2 * row - 49) < corridor_cells;
            if (!in_corridor)
                rows[row][column] = '#';
        }
    for (int column = 0; column < 160; ++column)
        rows[0][column] = rows[49][column] = '#';
    for (auto &row : rows)
        row[0] = row[159] = '#';
    return nbv_test::worldFromRows(rows, 0.05);
}

/// The world as a fully known map, so that navigation plans across it from the start.
std::shared_ptr<const nbv::OccupancyMap> knownMapOf(const nbv::World &world)
{
    auto map = std::make_shared<nbv::OccupancyMap>(world.geometry());
    for (std::size_t cell = 0; cell < world.geometry().cellCount(); ++cell)
    {
        const nbv::Index index = world.geometry().indexOfLinear(cell);
        map->setCellState(
            index, world.isWallAt(world.geometry().centerOf(index)) ? nbv::CellState::Occupied : nbv::CellState::Free);
    }
    return map;
}

EpisodeConfig exactTeam(const nbv::Pose2 &first, const nbv::Pose2 &second)
{
    EpisodeConfig config;
    config.exact = true;
    config.start = first;
    config.teammate_starts = {second};
    config.time_limit_s = 120.0;
    config.thresholds = nbv::CoverageThresholds::squareMetres({5.0});
    return config;
}

void expectNoContact(const nbv::EpisodeResult &result, double radius_m)
{
    ASSERT_EQ(result.robots.size(), 2u);
    const auto &first = result.robots[0].record.trajectory;
    const auto &second = result.robots[1].record.trajectory;
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t i = 0; i < first.size(); ++i)
        ASSERT_GE((first[i].position() - second[i].position()).norm(), 2.0 * radius_m) << "at sample " << i;
}

}  // namespace

TEST(Team, TwoRobotsShareOneMapAndEachCountsWhatItSaw)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    GoalsInOrder left({Position(1.2, 2.0), Position(0.6, 0.6)});
    GoalsInOrder right({Position(6.8, 2.0), Position(7.4, 0.6)});
    EpisodeConfig config = exactTeam(nbv::Pose2{1.2, 1.25, 0.0}, nbv::Pose2{6.8, 1.25, 3.14159});
    Episode episode(world, {&left, &right}, config);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
    ASSERT_EQ(result.robots.size(), 2u);
    for (const nbv::RobotResult &robot : result.robots)
    {
        EXPECT_EQ(robot.state, "exploration_complete");
        EXPECT_EQ(robot.record.goals.size(), 2u);
        EXPECT_GT(robot.coverage, 0.2);
        EXPECT_LT(robot.coverage, result.coverage);  // each saw its room and the corridor, not the other room
    }
    // The team's share as the robots' own are counted (every fifth scan) lies a little under its coverage.
    EXPECT_GE(result.overlap_rate, result.robots[0].coverage + result.robots[1].coverage - result.coverage - 1e-12);
    EXPECT_LT(result.overlap_rate, result.robots[0].coverage + result.robots[1].coverage - result.coverage + 0.05);
    EXPECT_GT(result.overlap_rate, 0.0);  // both saw the corridor
    EXPECT_EQ(result.decisions, result.robots[0].record.decisions + result.robots[1].record.decisions);
    EXPECT_DOUBLE_EQ(result.path_length_m,
                     result.robots[0].record.path_length_m + result.robots[1].record.path_length_m);
    expectNoContact(result, config.robot.radius_m);
}

TEST(Team, TwoRobotsMeetingInACorridorOneRobotWideBothGetThrough)
{
    // 0.7 m: one robot of 0.2 m radius passes with its clearance, two side by side cannot.
    const nbv::World world = twoRoomsAndACorridor(14);
    GoalsInOrder left_to_right({Position(7.0, 1.25)});
    GoalsInOrder right_to_left({Position(1.0, 1.25)});
    EpisodeConfig config = exactTeam(nbv::Pose2{1.0, 1.25, 0.0}, nbv::Pose2{7.0, 1.25, 3.14159});
    config.initial_map = knownMapOf(world);
    Episode episode(world, {&left_to_right, &right_to_left}, config);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
    expectNoContact(result, config.robot.radius_m);
    EXPECT_NEAR(result.robots[0].record.trajectory.back().x_m, 7.0, 0.3);
    EXPECT_NEAR(result.robots[1].record.trajectory.back().x_m, 1.0, 0.3);
    EXPECT_GE(result.robots[0].record.yields + result.robots[1].record.yields, 1);
    EXPECT_EQ(result.robots[0].record.yields, 0);  // the first robot has the right of way
}

TEST(Team, EachLaserSeesTheOtherRobotAndTheMapDoesNotHoldIt)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    GoalsInOrder stays({});
    GoalsInOrder stays_too({});
    EpisodeConfig config = exactTeam(nbv::Pose2{0.8, 1.25, 0.0}, nbv::Pose2{1.8, 1.25, 3.14159});
    config.time_limit_s = 1.0;
    Episode episode(world, {&stays, &stays_too}, config);
    episode.run();
    // The second robot stands between the first and the corridor: its body is no wall on the map ...
    const nbv::GridGeometry &grid = episode.map().geometry();
    EXPECT_NE(episode.map().state(grid.indexOf(Position(1.8, 1.25))), nbv::CellState::Occupied);
    EXPECT_NE(episode.map().state(grid.indexOf(Position(1.62, 1.25))), nbv::CellState::Occupied);
    // ... and what it hides from the first robot stays unknown: the second robot's laser looks the other way.
    EXPECT_EQ(episode.map().state(grid.indexOf(Position(2.2, 1.25))), nbv::CellState::Unknown);
    EXPECT_EQ(episode.map().state(grid.indexOf(Position(2.2, 2.0))), nbv::CellState::Free);
}

TEST(Team, RefusesPlannersThatDoNotMatchTheStarts)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    GoalsInOrder one({});
    GoalsInOrder two({});
    EpisodeConfig config = exactTeam(nbv::Pose2{1.0, 1.25, 0.0}, nbv::Pose2{2.0, 1.25, 0.0});
    EXPECT_THROW(Episode(world, {&one}, config), std::invalid_argument);
    EXPECT_THROW(Episode(world, {&one, &one}, config), std::invalid_argument);
    EXPECT_THROW(Episode(world, {&one, nullptr}, config), std::invalid_argument);
    config.teammate_starts = {nbv::Pose2{1.3, 1.25, 0.0}};
    try
    {
        Episode episode(world, {&one, &two}, config);
        FAIL() << "two robots 0.3 m apart were accepted";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find("robot 1 touching robot 0"), std::string::npos) << error.what();
    }
}

TEST(Team, WithACommunicationRangeEachRobotKnowsOnlyWhatItSawUntilTheyMeet)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    GoalsInOrder left({Position(1.2, 2.0), Position(0.6, 0.6)});
    GoalsInOrder right({Position(6.8, 2.0), Position(7.4, 0.6)});
    EpisodeConfig config = exactTeam(nbv::Pose2{1.2, 1.25, 0.0}, nbv::Pose2{6.8, 1.25, 3.14159});
    config.comm_range_m = 3.0;  // the rooms' robots stay more than 4 m apart
    Episode episode(world, {&left, &right}, config);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
    for (const nbv::RobotResult &robot : result.robots)
    {
        EXPECT_GE(robot.map_coverage, robot.coverage - 1e-9);  // its map holds at least what its laser saw
        EXPECT_LT(robot.map_coverage, result.coverage - 0.1);  // and not the other room
    }
}

TEST(Team, RobotsThatAlwaysTalkEndWithTheTeamsWholeMap)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    GoalsInOrder left({Position(1.2, 2.0), Position(0.6, 0.6)});
    GoalsInOrder right({Position(6.8, 2.0), Position(7.4, 0.6)});
    EpisodeConfig config = exactTeam(nbv::Pose2{1.2, 1.25, 0.0}, nbv::Pose2{6.8, 1.25, 3.14159});
    config.comm_range_m = 20.0;
    Episode episode(world, {&left, &right}, config);
    const nbv::EpisodeResult result = episode.run();
    for (const nbv::RobotResult &robot : result.robots)
        EXPECT_NEAR(robot.map_coverage, result.coverage, 1e-12);
}

TEST(Team, RefusesACommunicationRangeThatIsNoDistance)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    GoalsInOrder one({});
    GoalsInOrder two({});
    EpisodeConfig config = exactTeam(nbv::Pose2{1.0, 1.25, 0.0}, nbv::Pose2{2.0, 1.25, 0.0});
    for (const double range_m : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        config.comm_range_m = range_m;
        EXPECT_THROW(Episode(world, {&one, &two}, config), std::invalid_argument) << range_m;
    }
}

namespace
{
/// Says exploration is complete at once, and keeps what it heard of its teammates.
class ListensToTeammates : public GoalsInOrder
{
public:
    ListensToTeammates() : GoalsInOrder({}) {}
    void setTeammateGoals(const std::vector<Position> &goals_m, double radius_m) override
    {
        heard.push_back(goals_m);
        radius = radius_m;
    }
    std::vector<std::vector<Position>> heard;
    double radius{0.0};
};
}  // namespace

TEST(Team, AssignmentTellsEachPlannerTheClustersGivenToItsTeammates)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    ListensToTeammates left, right;
    EpisodeConfig config = exactTeam(nbv::Pose2{1.2, 2.0, 3.14159}, nbv::Pose2{6.8, 2.0, 0.0});
    config.coordination = nbv::TeamCoordination::Assignment;
    Episode episode(world, {&left, &right}, config);
    episode.run();
    ASSERT_EQ(left.heard.size(), 1u);
    ASSERT_EQ(right.heard.size(), 1u);
    ASSERT_EQ(left.heard[0].size(), 1u);  // one teammate, one cluster for it
    ASSERT_EQ(right.heard[0].size(), 1u);
    EXPECT_GT(left.heard[0][0].x(), 4.0);  // each teammate's cluster is on its own side
    EXPECT_LT(right.heard[0][0].x(), 4.0);
    EXPECT_EQ(left.radius, config.laser.range_max_m);

    ListensToTeammates alone, on_its_own;
    config.coordination = nbv::TeamCoordination::None;
    Episode uncoordinated(world, {&alone, &on_its_own}, config);
    uncoordinated.run();
    EXPECT_TRUE(alone.heard.empty());
}

TEST(Team, RefusesMoreRobotsThanItTakes)
{
    const nbv::World world = twoRoomsAndACorridor(14);
    std::vector<std::unique_ptr<GoalsInOrder>> planners;
    std::vector<nbv::GoalPlanner *> team;
    for (std::size_t robot = 0; robot <= nbv::kMaxTeamSize; ++robot)
    {
        planners.push_back(std::make_unique<GoalsInOrder>(std::vector<Position>{}));
        team.push_back(planners.back().get());
    }
    EpisodeConfig config = exactTeam(nbv::Pose2{1.0, 1.25, 0.0}, nbv::Pose2{2.0, 1.25, 0.0});
    config.teammate_starts.resize(nbv::kMaxTeamSize);
    EXPECT_THROW(Episode(world, team, config), std::invalid_argument);
}
