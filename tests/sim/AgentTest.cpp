#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv/common/FloodFill.hpp"
#include "nbv/exploration/FrontierReachability.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv/sim/Agent.hpp"

using nbv::GoalDecision;
using nbv::Index;
using nbv::Position;

namespace
{
constexpr double kCell_m = 0.05;
constexpr double kDoorY_m = 1.325;  // the middle of the door, and the line the robot drives along

/// Two rooms, 6 m x 4 m, and a wall at x = 3 m with a 0.7 m door from y = 1.0 m to 1.7 m.
std::vector<std::string> twoRoomsWithADoor()
{
    std::vector<std::string> rows(80, std::string(120, '.'));
    for (int column = 0; column < 120; ++column)
        rows[0][column] = rows[79][column] = '#';
    for (auto &row : rows)
        row[0] = row[119] = '#';
    for (int y = 0; y < 80; ++y)
        if (y < 20 || y >= 34)
            rows[79 - y][60] = rows[79 - y][61] = '#';
    return rows;
}

/// Sends the robot through the door; in the second room it says exploration is complete, though a frontier is
/// within its reach from the first room, where it sends the robot once more when the robot stands there.
class ThroughTheDoorPlanner : public nbv::GoalPlanner
{
public:
    std::string name() const override { return "through_the_door"; }
    GoalDecision nextGoal(const nbv::OccupancyMap &, const nbv::Pose2 &pose) override
    {
        GoalDecision decision;
        decision.status = GoalDecision::Status::ExplorationComplete;
        if (!went_through_)
        {
            went_through_ = true;
            decision.status = GoalDecision::Status::Goal;
            decision.goal_m = Position(4.5, kDoorY_m);
        }
        else if (frontierWithinReach(pose.position()))
        {
            frontier_seen_ = true;
            decision.status = GoalDecision::Status::Goal;
            decision.goal_m = Position(1.5, kDoorY_m);
        }
        return decision;
    }
    bool frontierReachableFrom(const nbv::OccupancyMap &, const Position &position_m) override
    {
        return frontierWithinReach(position_m);
    }

private:
    bool frontierWithinReach(const Position &position_m) const { return !frontier_seen_ && position_m.x() < 2.9; }

    bool went_through_{false};
    bool frontier_seen_{false};
};

/// The robot in the first room of twoRoomsWithADoor(), on a map known from the start, with exact sensing and
/// ThroughTheDoorPlanner.
struct TwoRoomsAgent
{
    const std::vector<std::string> rows = twoRoomsWithADoor();
    const nbv::World world = nbv_test::worldFromRows(rows, kCell_m);
    nbv::OccupancyMap map = nbv_test::mapFromRows(rows, kCell_m);
    const nbv::EpisodeConfig config = exactConfig();
    ThroughTheDoorPlanner planner;
    nbv::Agent agent{config, nbv::Pose2{1.0, kDoorY_m, 0.0}, planner, map, 1};

    TwoRoomsAgent()
    {
        std::vector<Index> known;
        for (std::size_t cell = 0; cell < map.geometry().cellCount(); ++cell)
            known.push_back(map.geometry().indexOfLinear(cell));
        agent.onMapUpdate(known);
    }

    static nbv::EpisodeConfig exactConfig()
    {
        nbv::EpisodeConfig config;
        config.exact = true;
        return config;
    }
};

/// The agent's loop of an episode without scans (its map is known from the start): returns how it ended.
std::optional<nbv::EpisodeEnd> runFor(nbv::Agent &agent, const nbv::World &world, double &time_s, double until_s,
                                      const std::function<bool()> &stop)
{
    for (; time_s < until_s && !stop(); time_s += 0.1)
    {
        agent.observe();
        if (agent.wantsDecision(time_s))
            if (std::optional<nbv::EpisodeEnd> end = agent.decide(time_s))
                return end;
        if (std::optional<nbv::EpisodeEnd> end = agent.drive(agent.command(time_s), world, time_s))
            return end;
        agent.recordPose();
    }
    return std::nullopt;
}

}  // namespace

TEST(Agent, DrivesBackThroughAGapItsMapNarrowedBehindIt)
{
    TwoRoomsAgent scene;
    nbv::Agent &agent = scene.agent;
    nbv::OccupancyMap &map = scene.map;
    const nbv::World &world = scene.world;

    double time_s = 0.0;
    ASSERT_FALSE(runFor(agent, world, time_s, 60.0, [&] { return agent.pose().x_m > 4.0; }));
    ASSERT_GT(agent.pose().x_m, 4.0) << "the robot went through the door";

    // A range error narrows the door in the map to 0.45 m around the robot's line: room enough for its body
    // (0.2 m), not for the clearance the planners and A* keep (0.24 m).
    std::vector<Index> narrowed;
    for (int column : {60, 61})
        for (int y : {20, 21, 31, 32, 33})
            narrowed.emplace_back(column, y);
    for (const Index &cell : narrowed)
        map.setCellState(cell, nbv::CellState::Occupied);
    agent.onMapUpdate(narrowed);
    const nbv::FootprintChecker footprint(map, nbv::Footprint(scene.config.robot.radius_m, kCell_m).navigationRadius());
    const std::vector<std::uint8_t> reached = nbv::reachableCells(footprint, {agent.pose().position()});
    ASSERT_NE(reached[map.geometry().linear(map.geometry().indexOf(Position(1.0, kDoorY_m)))], nbv::kReached)
        << "the map no longer connects the robot to the first room";

    const std::optional<nbv::EpisodeEnd> end = runFor(agent, world, time_s, 200.0, [] { return false; });
    ASSERT_TRUE(end);
    EXPECT_EQ(end->outcome, nbv::EpisodeOutcome::ExplorationComplete) << end->message;
    EXPECT_EQ(agent.record().retraces, 1);
    ASSERT_EQ(agent.record().goals.size(), 2u) << "asked again in the first room, the planner sent the robot on";
    EXPECT_LT((agent.pose().position() - agent.record().goals.back()).norm(), 0.3);
}

TEST(Agent, TrustsCompleteWhenNoPlaceOnItsTrailReachesAFrontier)
{
    // The same drive without the narrowed door: the whole trail is connected to the robot, so the planner's
    // "complete" in the second room stands, whatever its test says of the first.
    TwoRoomsAgent scene;
    nbv::Agent &agent = scene.agent;
    const nbv::World &world = scene.world;
    double time_s = 0.0;
    const std::optional<nbv::EpisodeEnd> end = runFor(agent, world, time_s, 200.0, [] { return false; });
    ASSERT_TRUE(end);
    EXPECT_EQ(end->outcome, nbv::EpisodeOutcome::ExplorationComplete) << end->message;
    EXPECT_EQ(agent.record().retraces, 0);
    EXPECT_GT(agent.pose().x_m, 4.0);
}
