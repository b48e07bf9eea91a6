#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/io/MapServerLoader.hpp"
#include "nbv/session/OmplGoalPlanner.hpp"
#include "nbv/sim/Episode.hpp"

namespace
{
nbv::EpisodeResult exploreMaze(unsigned int seed, double time_limit_s)
{
    const nbv::WorldFile maze = nbv::loadMapServerWorld(std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml");
    nbv::OmplGoalPlanner planner(nbv::OmplPlannerConfig{"overshoot_rrt", {}, 0.2, 5.0, seed, {}});
    nbv::EpisodeConfig config;
    config.start = *maze.defaults.start_pose;
    config.time_limit_s = time_limit_s;
    config.thresholds = *maze.defaults.thresholds;
    config.seed = seed;
    nbv::Episode episode(maze.world, planner, config);
    return episode.run();
}

}  // namespace

TEST(OmplGoalPlanner, ExploresTheMazeReproducibly)
{
    const nbv::EpisodeResult first = exploreMaze(1, 90.0);
    const nbv::EpisodeResult second = exploreMaze(1, 90.0);
    EXPECT_EQ(first.outcome, nbv::EpisodeOutcome::TimeLimit) << first.message;
    EXPECT_GT(first.decisions, 1);
    EXPECT_GT(first.explored_area_m2, 60.0);
    ASSERT_EQ(first.trajectory.size(), second.trajectory.size());
    for (std::size_t i = 0; i < first.trajectory.size(); ++i)
    {
        ASSERT_EQ(first.trajectory[i].x_m, second.trajectory[i].x_m) << "step " << i;
        ASSERT_EQ(first.trajectory[i].y_m, second.trajectory[i].y_m) << "step " << i;
    }
    EXPECT_EQ(first.goals, second.goals);
    EXPECT_EQ(first.explored_area_m2, second.explored_area_m2);
}

TEST(OmplGoalPlanner, RefusesABadConfigurationUpFront)
{
    EXPECT_THROW(nbv::OmplGoalPlanner(nbv::OmplPlannerConfig{"no_such_planner", {}, 0.2, 5.0, 1, {}}),
                 std::invalid_argument);
    EXPECT_THROW(nbv::OmplGoalPlanner(nbv::OmplPlannerConfig{"overshoot_rrt", {{"range", "0"}}, 0.2, 5.0, 1, {}}),
                 std::invalid_argument);
    EXPECT_THROW(nbv::OmplGoalPlanner(nbv::OmplPlannerConfig{"overshoot_rrt", {}, 0.2, 0.0, 1, {}}),
                 std::invalid_argument);
}

TEST(OmplGoalPlanner, GivesRhNbvTheEpisodesLaserUnlessTheUserSetsIt)
{
    nbv::OmplPlannerConfig config{"rh_nbv", {}, 0.2, 5.0, 1, {}};
    config.sensor.range_max_m = 5.0;
    config.sensor.field_of_view_rad = nbv::kPi;
    const auto values = nbv::OmplGoalPlanner(config).parameterValues();
    EXPECT_DOUBLE_EQ(std::stod(values.at("sensor_range")), 5.0);
    EXPECT_DOUBLE_EQ(std::stod(values.at("sensor_fov_deg")), 180.0);

    config.parameters["sensor_range"] = "3";
    EXPECT_DOUBLE_EQ(std::stod(nbv::OmplGoalPlanner(config).parameterValues().at("sensor_range")), 3.0);
}

TEST(OmplGoalPlanner, AsksThePlannersOwnTestWhetherAFrontierIsWithinReach)
{
    // A room with unknown space at its left end and, behind a wall, a sealed room: from the sealed room the planner
    // finds nothing within reach, but from the open room its completion test finds the frontier (the episode then
    // drives a robot whose trail leads back to the open room there, instead of calling it done: AgentTest).
    std::vector<std::string> rows(30, std::string(60, '.'));
    for (std::string &row : rows)
    {
        row.replace(0, 3, "???");
        row[30] = row[59] = '#';
    }
    rows.front() = rows.back() = std::string(60, '#');
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.1);
    const nbv::Position in_the_open{1.55, 1.55};
    const nbv::Pose2 boxed_in{4.55, 1.55, 0.0};

    nbv::OmplGoalPlanner planner(nbv::OmplPlannerConfig{"nearest_frontier", {}, 0.2, 5.0, 1, {}});
    EXPECT_FALSE(planner.frontierReachableFrom(map, in_the_open)) << "no decision yet: no goal to test with";
    EXPECT_EQ(planner.nextGoal(map, boxed_in).status, nbv::GoalDecision::Status::ExplorationComplete);
    EXPECT_TRUE(planner.frontierReachableFrom(map, in_the_open));
    EXPECT_FALSE(planner.frontierReachableFrom(map, boxed_in.position()));
}

TEST(OmplGoalPlanner, AnEpisodeInTheSealedRoomIsCompleteOnlyFromThere)
{
    // The same rooms as a world: a robot that starts in the sealed room has nothing within reach, and the episode
    // calls that complete.
    std::vector<std::string> rows(30, std::string(60, '.'));
    for (std::string &row : rows)
        row[0] = row[30] = row[59] = '#';
    rows.front() = rows.back() = std::string(60, '#');
    const nbv::World world = nbv_test::worldFromRows(rows, 0.1);
    nbv::OmplGoalPlanner planner(nbv::OmplPlannerConfig{"nearest_frontier", {}, 0.2, 5.0, 1, {}});
    nbv::EpisodeConfig config;
    config.start = nbv::Pose2{4.55, 1.55, 0.0};
    config.time_limit_s = 120.0;
    const nbv::EpisodeResult result = nbv::Episode(world, planner, config).run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
}

TEST(OmplGoalPlanner, GivesUpWhereTheRobotStandsCloserToAWallThanThePlannersClearance)
{
    // A corridor 0.44 m wide at 2 cm cells, open to unknown space at its right end: a 0.2 m robot fits, but no
    // place in it leaves the planner's 0.24 m, so the planner refuses every start there. That is a give-up (the
    // episode then drives the robot back along its trail), not a decision to ask again from the same place.
    std::vector<std::string> rows(30, std::string(100, '.'));
    for (int row = 0; row < 30; ++row)
        for (int column = 0; column < 100; ++column)
            rows[row][column] = row < 4 || row >= 26 ? '#' : (column >= 90 ? '?' : '.');
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.02);
    for (const char *name : {"overshoot_rrt", "nearest_frontier"})
    {
        nbv::OmplGoalPlanner planner(nbv::OmplPlannerConfig{name, {}, 0.2, 1.0, 1, {}});
        const nbv::GoalDecision decision = planner.nextGoal(map, nbv::Pose2{0.5, 0.3, 0.0});
        EXPECT_EQ(decision.status, nbv::GoalDecision::Status::GaveUp) << name << ": " << decision.message;
        EXPECT_NE(decision.message.find("closer to a wall than the planner's clearance"), std::string::npos)
            << decision.message;
        // The episode then looks for a way back along the trail, which asks the planner's own test.
        EXPECT_FALSE(planner.frontierReachableFrom(map, nbv::Position(0.5, 0.3))) << name;
    }
}

TEST(OmplGoalPlanner, AFrontierViewLosesItsReasonWhenItsFrontierIsSeen)
{
    // A room with unknown space along its right end: nearest_frontier's goal is a view of it, which holds until
    // the unknown cells become known.
    std::vector<std::string> rows(30, std::string(60, '.'));
    for (std::string &row : rows)
    {
        row.replace(50, 10, "??????????");
        row[0] = '#';
    }
    rows.front() = rows.back() = std::string(60, '#');
    nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.05);
    nbv::OmplGoalPlanner planner(nbv::OmplPlannerConfig{"nearest_frontier", {}, 0.2, 5.0, 1, {}});
    const nbv::GoalDecision decision = planner.nextGoal(map, nbv::Pose2{0.5, 0.75, 0.0});
    ASSERT_EQ(decision.status, nbv::GoalDecision::Status::Goal) << decision.message;
    EXPECT_FALSE(planner.goalLostItsReason(map, decision.goal_m));
    for (int column = 50; column < 60; ++column)
        for (int row = 1; row < 29; ++row)
            map.setCellState(nbv::Index(column, row), nbv::CellState::Free);
    EXPECT_TRUE(planner.goalLostItsReason(map, decision.goal_m));
}
