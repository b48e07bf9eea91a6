#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "TestMaps.hpp"
#include "nbv/sim/Episode.hpp"

using nbv::Episode;
using nbv::EpisodeConfig;
using nbv::GoalDecision;
using nbv::Position;

namespace
{
/// Sends the robot around a fixed list of goals, then says exploration is complete.
class WaypointPlanner : public nbv::GoalPlanner
{
public:
    explicit WaypointPlanner(std::vector<Position> goals) : goals_(std::move(goals)) {}
    std::string name() const override { return "waypoints"; }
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

/// Gives up `give_ups` times, then sends the robot to one goal, then gives up for good.
class GivingUpPlanner : public nbv::GoalPlanner
{
public:
    explicit GivingUpPlanner(unsigned int give_ups) : give_ups_(give_ups) {}
    std::string name() const override { return "giving_up"; }
    GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &) override
    {
        GoalDecision decision;
        ++decisions_;
        if (decisions_ == give_ups_ + 1)
        {
            decision.status = GoalDecision::Status::Goal;
            decision.goal_m = Position(2.0, 1.0);
            return decision;
        }
        decision.status = GoalDecision::Status::GaveUp;
        decision.message = "nothing it will go to";
        return decision;
    }
    unsigned int decisions() const { return decisions_; }

private:
    unsigned int give_ups_;
    unsigned int decisions_{0};
};

/// A 6 m x 4 m two-room world at 0.05 m with a doorway.
nbv::World twoRooms()
{
    std::vector<std::string> rows(80, std::string(120, '.'));
    for (int column = 0; column < 120; ++column)
        rows[0][column] = rows[79][column] = '#';
    for (auto &row : rows)
        row[0] = row[119] = '#';
    for (int row = 0; row < 50; ++row)
        rows[row][60] = rows[row][61] = '#';
    return nbv_test::worldFromRows(rows, 0.05);
}

EpisodeConfig config()
{
    EpisodeConfig episode;
    episode.start = nbv::Pose2{1.0, 1.0, 0.0};
    episode.time_limit_s = 120.0;
    episode.thresholds = nbv::CoverageThresholds::squareMetres({5.0, 20.0, 1000.0});
    return episode;
}

}  // namespace

TEST(Episode, DrivesThroughTheDoorAndStopsWhenThePlannerIsDone)
{
    const nbv::World world = twoRooms();
    WaypointPlanner planner({Position(2.0, 1.0), Position(3.0, 0.8), Position(4.5, 1.0)});
    Episode episode(world, planner, config());
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
    EXPECT_EQ(result.goals.size(), 3u);
    EXPECT_EQ(result.failed_goals, 0);
    EXPECT_NEAR(result.trajectory.back().x_m, 4.5, 0.3);
    EXPECT_GT(result.path_length_m, 2.8);
    ASSERT_EQ(result.thresholds.size(), 3u);
    EXPECT_TRUE(result.thresholds[0].reached);
    EXPECT_TRUE(result.thresholds[1].reached);
    EXPECT_FALSE(result.thresholds[2].reached);
    EXPECT_LE(result.thresholds[0].time_s, result.thresholds[1].time_s);
    EXPECT_GT(result.explored_area_m2, 20.0);
    EXPECT_LE(result.coverage, 1.0);
}

TEST(Episode, TheEdgeOfAnOpenWorldIsAWall)
{
    // No wall drawn on the border: the grid's edge is the end of the world, for the laser and for navigation.
    const nbv::World world = nbv_test::worldFromRows(nbv_test::filledRows(80, 60, '.'), 0.05);
    WaypointPlanner planner({Position(3.99, 1.5), Position(2.0, 2.99), Position(0.01, 0.01)});
    EpisodeConfig exact = config();
    exact.exact = true;  // the edge as navigation sees it, without the laser's errors moving it
    Episode episode(world, planner, exact);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
    for (const nbv::Pose2 &pose : result.trajectory)
        ASSERT_FALSE(world.diskCollides(Position(pose.x_m, pose.y_m), config().robot.radius_m))
            << "at " << pose.x_m << ", " << pose.y_m;
    EXPECT_GT(result.path_length_m, 3.0);  // it went towards the goals, as near the edge as its clearance allows
}

TEST(Episode, ReportsAnUnreachableGoalAndGoesOn)
{
    const nbv::World world = twoRooms();
    WaypointPlanner planner({Position(5.9, 3.9), Position(2.0, 1.0)});
    Episode episode(world, planner, config());
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete);
    EXPECT_EQ(result.failed_goals, 1);
    EXPECT_NEAR(result.trajectory.back().x_m, 2.0, 0.3);
}

TEST(Episode, EndsWhenThePlannerGivesUpSeveralTimesInARow)
{
    const nbv::World world = twoRooms();
    EpisodeConfig episode_config = config();
    episode_config.max_planner_give_ups = 3;
    // Two give-ups, a goal (which resets the count), then three more: the episode ends there, not complete.
    GivingUpPlanner planner(2);
    Episode episode(world, planner, episode_config);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::PlannerGaveUp);
    EXPECT_STREQ(nbv::toString(result.outcome), "planner_gave_up");
    EXPECT_EQ(result.message, "nothing it will go to");
    EXPECT_EQ(planner.decisions(), 6u);
    EXPECT_LT(result.simulated_time_s, episode_config.time_limit_s);
}

TEST(Episode, EndsWhenThePlannersGoalsKeepLyingWhereTheRobotStands)
{
    // A planner whose answers never move the robot makes no progress: the episode says so instead of running on.
    class StandStill : public nbv::GoalPlanner
    {
    public:
        std::string name() const override { return "stand_still"; }
        GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &pose) override
        {
            GoalDecision decision;
            decision.status = GoalDecision::Status::Goal;
            decision.goal_m = pose.position();
            return decision;
        }
    };
    const nbv::World world = twoRooms();
    StandStill planner;
    const EpisodeConfig episode_config = config();
    Episode episode(world, planner, episode_config);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::PlannerGaveUp);
    EXPECT_EQ(result.decisions, static_cast<int>(episode_config.max_goals_underfoot));
    EXPECT_NE(result.message.find("no progress"), std::string::npos) << result.message;
}

TEST(Episode, DoesNotCallExplorationCompleteWhileThePlannersOwnTestFindsAFrontier)
{
    // A planner that says "complete" from the start, but whose own test finds a frontier within reach of the robot:
    // the episode takes that as a give-up, never as complete (agents drive back along their trail when the map
    // closed the way to a frontier: AgentTest).
    class SaysCompleteAndSeesAFrontier : public nbv::GoalPlanner
    {
    public:
        std::string name() const override { return "says_complete"; }
        GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &) override
        {
            GoalDecision decision;
            decision.status = GoalDecision::Status::ExplorationComplete;
            return decision;
        }
        bool frontierReachableFrom(const nbv::OccupancyMap &, const Position &position_m) override
        {
            asked_from.push_back(position_m);
            return true;
        }
        std::vector<Position> asked_from;
    };
    const nbv::World world = twoRooms();
    SaysCompleteAndSeesAFrontier planner;
    const EpisodeConfig episode_config = config();
    Episode episode(world, planner, episode_config);
    const nbv::EpisodeResult result = episode.run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::PlannerGaveUp);
    EXPECT_NE(result.message.find("its own test finds a frontier"), std::string::npos) << result.message;
    EXPECT_EQ(result.decisions, static_cast<int>(episode_config.max_planner_give_ups));
    EXPECT_EQ(result.retraces, 0) << "the robot never left its start: no trail to go back along";
    ASSERT_FALSE(planner.asked_from.empty());
    for (const Position &position_m : planner.asked_from)
        EXPECT_LT((position_m - episode_config.start.position()).norm(), 0.05) << "asked where the robot stands";

    // A planner without the test (the default answer) keeps its "complete".
    WaypointPlanner done({});
    EXPECT_EQ(Episode(world, done, episode_config).run().outcome, nbv::EpisodeOutcome::ExplorationComplete);
}

TEST(Episode, IsReproducibleBitForBit)
{
    const nbv::World world = twoRooms();
    const auto run = [&]
    {
        WaypointPlanner planner({Position(2.0, 1.0), Position(3.0, 0.8), Position(4.5, 3.0), Position(1.0, 3.0)});
        Episode episode(world, planner, config());
        return episode.run();
    };
    const nbv::EpisodeResult first = run();
    const nbv::EpisodeResult second = run();
    ASSERT_EQ(first.trajectory.size(), second.trajectory.size());
    for (std::size_t i = 0; i < first.trajectory.size(); ++i)
    {
        ASSERT_EQ(first.trajectory[i].x_m, second.trajectory[i].x_m);
        ASSERT_EQ(first.trajectory[i].y_m, second.trajectory[i].y_m);
        ASSERT_EQ(first.trajectory[i].yaw_rad, second.trajectory[i].yaw_rad);
    }
    EXPECT_EQ(first.explored_area_m2, second.explored_area_m2);
    EXPECT_EQ(first.path_length_m, second.path_length_m);
}

TEST(Episode, RealisticSensingMakesEachSeedASampleAndExactSensingMakesNone)
{
    const nbv::World world = twoRooms();
    const auto run = [&](unsigned seed, bool exact)
    {
        WaypointPlanner planner({Position(2.0, 1.0), Position(4.5, 3.0)});
        EpisodeConfig episode_config = config();
        episode_config.seed = seed;
        episode_config.exact = exact;
        return Episode(world, planner, episode_config).run();
    };
    // The same start and goals: the laser's errors and the wheel slip alone tell the seeds apart.
    const nbv::EpisodeResult one = run(1, false), two = run(2, false);
    EXPECT_NE(one.path_length_m, two.path_length_m);
    EXPECT_NE(one.explored_area_m2, two.explored_area_m2);
    // The world lies under the map at a sub-cell offset per seed, unless exact.
    WaypointPlanner none({});
    EpisodeConfig realistic = config();
    const Position offset = Episode(world, none, realistic).worldOffset();
    EXPECT_GT(offset.norm(), 0.0);
    EXPECT_TRUE((offset.array() >= 0.0).all() && (offset.array() < realistic.map_resolution_m).all());
    realistic.seed = 2;
    EXPECT_NE(Episode(world, none, realistic).worldOffset(), offset);
    realistic.exact = true;
    EXPECT_EQ(Episode(world, none, realistic).worldOffset(), Position(0.0, 0.0));
    const nbv::EpisodeResult exact_one = run(1, true), exact_two = run(2, true);
    EXPECT_EQ(exact_one.path_length_m, exact_two.path_length_m);
    EXPECT_EQ(exact_one.explored_area_m2, exact_two.explored_area_m2);
    EXPECT_EQ(exact_one.trajectory.size(), exact_two.trajectory.size());
}

TEST(Episode, ChargesPlanningTimeOnlyWhenAsked)
{
    /// Thinks for 50 ms, then finds nothing to explore.
    class SlowPlanner : public nbv::GoalPlanner
    {
    public:
        std::string name() const override { return "slow"; }
        GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &) override
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            GoalDecision decision;
            decision.status = GoalDecision::Status::ExplorationComplete;
            return decision;
        }
    };
    const nbv::World world = twoRooms();
    const auto run = [&](bool charge)
    {
        SlowPlanner planner;
        EpisodeConfig with = config();
        with.charge_planning_time = charge;
        Episode episode(world, planner, with);
        return episode.run();
    };
    const nbv::EpisodeResult free_planning = run(false);
    const nbv::EpisodeResult charged = run(true);
    EXPECT_EQ(free_planning.simulated_time_s, 0.0);  // planning takes no simulated time by default
    EXPECT_GE(free_planning.computation_s, 0.05);    // but it is measured
    EXPECT_GE(charged.simulated_time_s, 0.05);
    EXPECT_NEAR(charged.simulated_time_s, charged.computation_s, 1e-3);
}

TEST(Episode, RefusesAStartInsideAWall)
{
    const nbv::World world = twoRooms();
    WaypointPlanner planner({});
    EpisodeConfig bad = config();
    bad.start = nbv::Pose2{3.05, 3.0, 0.0};
    EXPECT_THROW(Episode(world, planner, bad), std::invalid_argument);
    bad = config();
    bad.control_period_s = 0.0;
    EXPECT_THROW(Episode(world, planner, bad), std::invalid_argument);
}

TEST(Episode, AnInitialMapCountsAsExploredFromTheStart)
{
    const nbv::World world = twoRooms();
    auto initial = std::make_shared<nbv::OccupancyMap>(
        nbv::GridGeometry::covering(world.geometry().minCorner(), world.geometry().maxCorner(), 0.05));
    for (int column = 10; column < 50; ++column)  // a 2 x 2 m known-free patch of the left room
        for (int row = 10; row < 50; ++row)
            initial->setCellState(nbv::Index(column, row), nbv::CellState::Free);
    EpisodeConfig with_map = config();
    with_map.time_limit_s = 1.0;
    with_map.initial_map = initial;
    WaypointPlanner planner({});
    const nbv::EpisodeResult result = Episode(world, planner, with_map).run();
    ASSERT_FALSE(result.coverage_log.empty());
    EXPECT_GE(result.coverage_log.front().explored_m2, 4.0);

    EpisodeConfig coarse = with_map;
    coarse.initial_map = std::make_shared<nbv::OccupancyMap>(nbv::GridGeometry(Position(0, 0), 0.1, 10, 10));
    EXPECT_THROW(Episode(world, planner, coarse), std::invalid_argument);
}

namespace
{
/// Answers with its goals in turn, one per question, then with the last one again until the robot stands there,
/// then says exploration is complete; its first goal loses its reason once `reason_lost_after` questions of
/// goalLostItsReason() have been answered.
class ReplanningPlanner : public nbv::GoalPlanner
{
public:
    explicit ReplanningPlanner(std::vector<Position> goals, int reason_lost_after = -1)
      : goals_(std::move(goals)), reason_lost_after_(reason_lost_after)
    {
    }
    std::string name() const override { return "replanning"; }
    GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &pose) override
    {
        GoalDecision decision;
        decision.status = GoalDecision::Status::Goal;
        if (next_ < goals_.size())
            decision.goal_m = goals_[next_++];
        else if ((pose.position() - goals_.back()).norm() > 0.3)
            decision.goal_m = goals_.back();
        else
            decision.status = GoalDecision::Status::ExplorationComplete;
        return decision;
    }
    bool goalLostItsReason(const nbv::OccupancyMap &, const Position &) override
    {
        return reason_lost_after_ >= 0 && next_ == 1 && ++reason_questions_ > reason_lost_after_;
    }

private:
    std::vector<Position> goals_;
    std::size_t next_{0};
    int reason_lost_after_;
    int reason_questions_{0};
};

}  // namespace

TEST(Episode, DecisionsOnTheMoveReplaceTheGoalWithoutAStop)
{
    const nbv::World world = twoRooms();
    const std::vector<Position> goals{Position(5.0, 1.0), Position(1.0, 3.0)};
    EpisodeConfig at_goal = config();
    at_goal.exact = true;
    ReplanningPlanner patient(goals);
    const nbv::EpisodeResult paper_loop = Episode(world, patient, at_goal).run();
    ASSERT_EQ(paper_loop.goals.size(), 2u);
    const auto reached = [](const nbv::EpisodeResult &result, const Position &goal)
    {
        return std::any_of(result.trajectory.begin(), result.trajectory.end(),
                           [&](const nbv::Pose2 &pose) { return (pose.position() - goal).norm() < 0.3; });
    };
    EXPECT_TRUE(reached(paper_loop, goals[0])) << "at the goal only: the first goal is reached first";

    EpisodeConfig on_the_move = at_goal;
    on_the_move.replan_period_s = 2.0;
    ReplanningPlanner eager(goals);
    const nbv::EpisodeResult moving = Episode(world, eager, on_the_move).run();
    EXPECT_EQ(moving.outcome, nbv::EpisodeOutcome::ExplorationComplete) << moving.message;
    ASSERT_EQ(moving.goals.size(), 2u);
    EXPECT_FALSE(reached(moving, goals[0])) << "asked again after 2 s, the robot turned to the second goal";
    EXPECT_TRUE(reached(moving, goals[1]));
    EXPECT_LT(moving.simulated_time_s, paper_loop.simulated_time_s);
}

TEST(Episode, DecisionsOnTheMoveKeepTheGoalUnlessTheNewOneIsClearlyNearer)
{
    // Asked again after 2 s, the planner offers a goal farther than the one the robot drives to: the robot keeps
    // its goal (a planner whose best goal changes as the robot moves would otherwise swing it between the two).
    const nbv::World world = twoRooms();
    const std::vector<Position> goals{Position(3.5, 1.0), Position(1.0, 3.5)};
    EpisodeConfig on_the_move = config();
    on_the_move.exact = true;
    on_the_move.replan_period_s = 2.0;
    ReplanningPlanner planner(goals);
    const nbv::EpisodeResult result = Episode(world, planner, on_the_move).run();
    EXPECT_EQ(result.outcome, nbv::EpisodeOutcome::ExplorationComplete) << result.message;
    EXPECT_TRUE(std::any_of(result.trajectory.begin(), result.trajectory.end(),
                            [&](const nbv::Pose2 &pose) { return (pose.position() - goals[0]).norm() < 0.3; }))
        << "the first goal is reached before the second";
}

TEST(Episode, AGoalThatLostItsReasonIsReplacedAtOnce)
{
    const nbv::World world = twoRooms();
    const std::vector<Position> goals{Position(5.0, 1.0), Position(1.0, 3.0)};
    EpisodeConfig on_the_move = config();
    on_the_move.exact = true;
    on_the_move.replan_period_s = 1000.0;  // never by the period
    ReplanningPlanner planner(goals, 5);   // its first goal's reason is gone after half a second
    const nbv::EpisodeResult result = Episode(world, planner, on_the_move).run();
    ASSERT_EQ(result.goals.size(), 2u);
    ASSERT_GE(result.trajectory.size(), 10u);
    EXPECT_LT((result.trajectory[10].position() - on_the_move.start.position()).norm(), 0.3)
        << "the robot had hardly left when it turned to the second goal";
    EXPECT_LT(result.decisions, 6) << "asked again when the reason was lost, not at every control period";
}

TEST(Episode, RefusesANegativeReplanPeriod)
{
    const nbv::World world = twoRooms();
    EpisodeConfig bad = config();
    bad.replan_period_s = -1.0;
    WaypointPlanner planner({});
    EXPECT_THROW(Episode(world, planner, bad), std::invalid_argument);
}

TEST(Episode, AdvancedInPiecesGivesWhatRunGives)
{
    const nbv::World world = twoRooms();
    const std::vector<Position> goals{Position(2.0, 1.0), Position(3.0, 0.8), Position(4.5, 3.0), Position(1.0, 3.0)};
    WaypointPlanner whole_planner(goals);
    Episode whole(world, whole_planner, config());
    const nbv::EpisodeResult expected = whole.run();

    WaypointPlanner piece_planner(goals);
    Episode pieces(world, piece_planner, config());
    EXPECT_EQ(pieces.current().time_s, 0.0);
    EXPECT_EQ(pieces.robotPose().x_m, config().start.x_m);
    for (double until_s = 7.3; pieces.advance(until_s); until_s += 7.3)
        EXPECT_NEAR(pieces.current().time_s, until_s, config().control_period_s + 1e-9);
    ASSERT_TRUE(pieces.ended());
    ASSERT_TRUE(pieces.endedBy());
    EXPECT_EQ(pieces.endedBy()->outcome, nbv::EpisodeOutcome::ExplorationComplete);
    const nbv::EpisodeResult result = pieces.finish();
    EXPECT_EQ(result.outcome, expected.outcome);
    ASSERT_EQ(result.trajectory.size(), expected.trajectory.size());
    EXPECT_EQ(result.trajectory.back().x_m, expected.trajectory.back().x_m);
    EXPECT_EQ(result.explored_area_m2, expected.explored_area_m2);
    EXPECT_EQ(result.coverage_log.size(), expected.coverage_log.size());
    EXPECT_FALSE(pieces.advance(1e9));  // nothing more after finish()
}

TEST(Episode, StopsBeforeADecisionWhenTheHostSaysSo)
{
    const nbv::World world = twoRooms();
    WaypointPlanner planner({Position(2.0, 1.0), Position(3.0, 0.8)});
    Episode episode(world, planner, config());
    episode.advance(0.0);  // the first scan only
    EXPECT_GT(episode.current().explored_m2, 0.0);
    EXPECT_EQ(episode.robotRecord().decisions, 0);
    int asked = 0;
    // The first period asks for the first goal; the episode then stops before the second question.
    episode.advance(1e9, [&] { return ++asked > 1; });
    EXPECT_EQ(episode.robotRecord().decisions, 1);
    EXPECT_FALSE(episode.ended());
    EXPECT_NEAR(episode.robotPose().x_m, 2.0, config().navigation.goal_tolerance_m + 0.05);
    EXPECT_DOUBLE_EQ(episode.observableArea(), episode.finish().observable_area_m2);
}

TEST(Episode, ADroppedGoalIsAskedForAgainAtOnce)
{
    const nbv::World world = twoRooms();
    WaypointPlanner planner({Position(4.5, 1.0), Position(1.0, 3.0)});
    Episode episode(world, planner, config());
    episode.advance(2.0);  // on its way to the first goal
    EXPECT_EQ(episode.robotRecord().decisions, 1);
    episode.dropGoal();
    episode.advance(episode.current().time_s + config().control_period_s);
    EXPECT_EQ(episode.robotRecord().decisions, 2);
    EXPECT_EQ(episode.robotRecord().goals.back().y(), 3.0);
}
