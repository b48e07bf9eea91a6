#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "nbv/report/EpisodeOutput.hpp"

namespace
{
nbv::EpisodeResult twoThresholdResult()
{
    nbv::EpisodeResult result;
    result.outcome = nbv::EpisodeOutcome::ExplorationComplete;
    result.message = "said \"done\"\n";
    result.path_length_m = 1.0 / 3.0;
    result.coverage = std::nan("");
    nbv::ThresholdResult reached;
    reached.area_m2 = 10.0;
    reached.reached = true;
    reached.time_s = 4.0;
    reached.path_length_m = 2.0;
    result.thresholds = {reached, nbv::ThresholdResult{}};
    return result;
}

}  // namespace

TEST(EpisodeOutput, TheSummaryKeepsItsKeysInOrderAndNullsWhatWasNotReached)
{
    nbv::EpisodeInfo info;
    info.map = "maps/m\xe9.yaml";  // Latin-1, not UTF-8: replaced, not fatal
    info.planner = "overshoot_rrt";
    info.parameters = {{"range", "1.5"}, {"gamma", "4"}};
    const std::string path = testing::TempDir() + "/summary.json";
    nbv::writeSummaryJson(path, info, twoThresholdResult());

    std::ifstream file(path);
    const nlohmann::ordered_json summary = nlohmann::ordered_json::parse(file);
    std::vector<std::string> keys;
    for (const auto &item : summary.items())
        keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"map",
                                              "planner",
                                              "seed",
                                              "time_limit_s",
                                              "outcome",
                                              "message",
                                              "complete",
                                              "simulated_time_s",
                                              "explored_area_m2",
                                              "observable_area_m2",
                                              "coverage",
                                              "path_length_m",
                                              "computation_s",
                                              "wall_time_s",
                                              "decisions",
                                              "failed_goals",
                                              "retraces",
                                              "parameters",
                                              "exact",
                                              "replan_period_s",
                                              "sensing",
                                              "localization",
                                              "pose_error",
                                              "map_accuracy",
                                              "thresholds"}));
    EXPECT_EQ(summary["message"], "said \"done\"\n");
    EXPECT_TRUE(summary["complete"].get<bool>());
    EXPECT_TRUE(summary["coverage"].is_null());                       // not finite
    EXPECT_EQ(summary["path_length_m"].get<double>(), 0.3333333333);  // ten significant digits
    EXPECT_EQ(summary["parameters"].begin().key(), "gamma");
    ASSERT_EQ(summary["thresholds"].size(), 2u);
    EXPECT_DOUBLE_EQ(summary["thresholds"][0]["avg_speed_mps"].get<double>(), 0.5);
    EXPECT_FALSE(summary["thresholds"][1]["reached"].get<bool>());
    EXPECT_TRUE(summary["thresholds"][1]["time_s"].is_null());
    EXPECT_TRUE(summary["thresholds"][1]["avg_speed_mps"].is_null());
}

TEST(EpisodeOutput, ATeamsSummarySaysWhatEachRobotDid)
{
    nbv::EpisodeResult result = twoThresholdResult();
    EXPECT_EQ(nlohmann::json::parse(nbv::summaryJson({}, result)).count("team"), 0u);  // one robot: as before teams
    result.robots.resize(2);
    result.robots[0].record.trajectory = {nbv::Pose2{1.0, 2.0, 0.5}};
    result.robots[0].state = "exploration_complete";
    result.robots[1].record.yields = 2;
    result.robots[1].record.path_length_m = 7.5;
    result.robots[1].coverage = 0.25;
    result.robots[1].map_coverage = 0.5;
    result.overlap_rate = 0.125;
    result.coverage_spread = 0.05;
    nbv::EpisodeInfo info;
    info.coordination = nbv::TeamCoordination::None;
    const nlohmann::json team = nlohmann::json::parse(nbv::summaryJson(info, result))["team"];
    EXPECT_EQ(team["robots"], 2);
    EXPECT_EQ(team["coordination"], "none");
    EXPECT_EQ(team["map_sharing"], "shared");
    EXPECT_EQ(team["comm_range_m"], 0.0);
    EXPECT_EQ(team["overlap_rate"], 0.125);
    EXPECT_EQ(team["coverage_spread"], 0.05);
    ASSERT_EQ(team["per_robot"].size(), 2u);
    EXPECT_EQ(team["per_robot"][0]["start"], (std::vector<double>{1.0, 2.0, 0.5}));
    EXPECT_EQ(team["per_robot"][0]["state"], "exploration_complete");
    EXPECT_EQ(team["per_robot"][1]["yields"], 2);
    EXPECT_EQ(team["per_robot"][1]["path_length_m"], 7.5);
    EXPECT_EQ(team["per_robot"][1]["coverage"], 0.25);
    EXPECT_EQ(team["per_robot"][1]["map_coverage"], 0.5);
    info.comm_range_m = 10.0;
    const nlohmann::json own_maps = nlohmann::json::parse(nbv::summaryJson(info, result))["team"];
    EXPECT_EQ(own_maps["map_sharing"], "comm_range");
    EXPECT_EQ(own_maps["comm_range_m"], 10.0);
}

// summary.json seals the output set: when a later file cannot be written, no summary (old or new) is left beside files
// of two runs.
TEST(EpisodeOutput, AnOutputSetCutShortLeavesNoSummary)
{
    const std::string directory = testing::TempDir() + "/cut_short_outputs";
    std::filesystem::remove_all(directory);
    std::filesystem::create_directories(directory + "/map.bt");  // a folder where the map goes: its write fails
    std::ofstream(directory + "/summary.json") << "{\"from\": \"an earlier run\"}\n";
    const nbv::OccupancyMap map(nbv::GridGeometry(nbv::Position(0.0, 0.0), 0.1, 10, 10));
    nbv::EpisodeInfo info;
    info.map = "maps/room.yaml";
    info.planner = "nearest_frontier";
    EXPECT_THROW(nbv::writeEpisodeOutputs(directory, info, map, twoThresholdResult()), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(directory + "/summary.json"));
    EXPECT_TRUE(std::filesystem::exists(directory + "/coverage.csv"));  // written before the map

    std::filesystem::remove_all(directory + "/map.bt");
    nbv::writeEpisodeOutputs(directory, info, map, twoThresholdResult());
    EXPECT_TRUE(std::filesystem::exists(directory + "/summary.json"));
    EXPECT_TRUE(std::filesystem::exists(directory + "/map.bt"));
}
