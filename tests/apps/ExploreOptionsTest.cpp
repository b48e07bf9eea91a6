#include <gtest/gtest.h>

#include "CommandLine.hpp"
#include "CommandLineSupport.hpp"

namespace
{
using Explore = nbv_test::CommandLine<nbv_apps::parseExploreOptions>;
}  // namespace

TEST(ExploreOptions, DefaultsWithoutArguments)
{
    const nbv_apps::ExploreOptions options = Explore::parse({});
    EXPECT_EQ(options.map_path, "default.yaml");
    EXPECT_EQ(options.planner, "overshoot_rrt");
    EXPECT_EQ(options.seed, 1u);
    EXPECT_EQ(options.planner_time_limit_s, nbv::OmplPlannerConfig::kDefaultTimeLimit_s);
    EXPECT_FALSE(options.episode.time_limit_s);
    EXPECT_FALSE(options.help);
}

TEST(ExploreOptions, TakesValuesAfterEqualsOrAsTheNextArgument)
{
    const nbv_apps::ExploreOptions options =
        Explore::parse({"--seed=3", "--time-limit", "20", "--out=/tmp/x", "--quiet"});
    EXPECT_EQ(options.seed, 3u);
    EXPECT_EQ(options.episode.time_limit_s, 20.0);
    EXPECT_EQ(options.out_dir, "/tmp/x");
    EXPECT_TRUE(options.quiet);
}

TEST(ExploreOptions, TheLastOfARepeatedOptionWins)
{
    EXPECT_EQ(Explore::parse({"--seed", "1", "--seed", "2"}).seed, 2u);
}

TEST(ExploreOptions, ParamIsRepeatable)
{
    const nbv_apps::ExploreOptions options = Explore::parse({"--param", "range=2", "--param=goal_bias=0.1"});
    ASSERT_EQ(options.parameters.size(), 2u);
    EXPECT_EQ(options.parameters.at("range"), "2");
    EXPECT_EQ(options.parameters.at("goal_bias"), "0.1");
}

TEST(ExploreOptions, ParsesPoseThresholdsAndHeightBand)
{
    const nbv_apps::ExploreOptions options =
        Explore::parse({"--start", "1.5,2,-0.5", "--thresholds=50%,90%", "--slice-z", "0.1,0.4"});
    ASSERT_TRUE(options.episode.start);
    EXPECT_EQ(options.episode.start->yaw_rad, -0.5);
    ASSERT_TRUE(options.episode.thresholds);
    EXPECT_EQ(options.episode.thresholds->unit, nbv::CoverageThresholds::Unit::PercentOfObservable);
    ASSERT_TRUE(options.load.height_band);
    EXPECT_EQ(options.load.height_band->max_z_m, 0.4);
}

TEST(ExploreOptions, ATeamTakesAStartPerRobot)
{
    const nbv_apps::ExploreOptions options =
        Explore::parse({"--robots", "3", "--start", "1,2,0", "--start=3,4,0.5", "--coordination", "none"});
    EXPECT_EQ(options.episode.robots, 3u);
    ASSERT_TRUE(options.episode.start);
    EXPECT_EQ(options.episode.start->x_m, 1.0);
    ASSERT_EQ(options.episode.teammate_starts.size(), 1u);
    EXPECT_EQ(options.episode.teammate_starts[0].yaw_rad, 0.5);
    EXPECT_EQ(options.episode.coordination, nbv::TeamCoordination::None);
    EXPECT_EQ(Explore::parse({}).episode.coordination, nbv::TeamCoordination::ReduceUtility);
    Explore::expectRefused({"--robots", "0"}, "--robots expects a whole number of at least 1");
    Explore::expectRefused({"--robots", "65"}, "--robots expects at most 64 robots, got 65");
    Explore::expectRefused({"--coordination", "hungarian"}, "--coordination: unknown team coordination 'hungarian'");
    EXPECT_EQ(Explore::parse({}).episode.comm_range_m, 0.0);
    EXPECT_EQ(Explore::parse({"--robots", "2", "--comm-range", "10"}).episode.comm_range_m, 10.0);
    Explore::expectRefused({"--comm-range", "-1"}, "--comm-range");
    Explore::expectRefused({"--comm-range", "10"}, "--comm-range is for a team: give --robots 2 or more");
    Explore::expectRefused({"--robots", "2", "--start", "1,1,0", "--start", "1,2,0", "--start", "2,1,0"},
                           "--start is given 3 times for a team of 2 robots (--robots): once per robot at most");
}

TEST(ExploreOptions, RefusesBadNumbersNamingTheOption)
{
    Explore::expectRefused({"--seed", "abc"}, "--seed expects a whole number of at least 0, got 'abc'");
    Explore::expectRefused({"--time-limit=1s"}, "--time-limit expects a number, got '1s'");
    // Decimal only: std::stod alone would read these as 16, infinity and 5.
    Explore::expectRefused({"--robots", "2", "--comm-range", "0x10"}, "--comm-range expects a number, got '0x10'");
    Explore::expectRefused({"--time-limit", "inf"}, "--time-limit expects a number, got 'inf'");
    Explore::expectRefused({"--time-limit", " 5"}, "--time-limit expects a number, got ' 5'");
    EXPECT_EQ(Explore::parse({"--time-limit", "1.5e2"}).episode.time_limit_s, std::optional<double>(150.0));
}

TEST(ExploreOptions, RefusesValuesOutOfRange)
{
    Explore::expectRefused({"--seed=-1"}, "--seed expects a whole number of at least 0, got '-1'");
    Explore::expectRefused({"--planner-time-limit", "0"}, "--planner-time-limit must be positive, got '0'");
    Explore::expectRefused({"--thresholds", "50%,120%"}, "--thresholds percentages must not exceed 100");
    Explore::expectRefused({"--start", "1,2"}, "--start expects X,Y,YAW");
}

TEST(ExploreOptions, RefusesUnknownOptionsAndMissingValues)
{
    Explore::expectRefused({"--bogus", "3"}, "unknown option '--bogus'");
    Explore::expectRefused({"--bogus=3"}, "unknown option '--bogus'");
    Explore::expectRefused({"--seed"}, "--seed");
    Explore::expectRefused({"--coordination", "--robots", "2"},
                           "--coordination needs a value, got the option '--robots'");
    Explore::expectRefused({"--robots", "2", "--start", "--quiet"}, "--start needs a value, got the option '--quiet'");
    Explore::expectRefused({"--param", "range"}, "--param expects NAME=VALUE");
}

TEST(ExploreOptions, HelpIsGeneratedWithUnitsAndDefaults)
{
    EXPECT_TRUE(Explore::parse({"--help"}).help);
    const std::string usage = nbv_apps::exploreUsage("default.yaml");
    EXPECT_NE(usage.find("--planner-time-limit S"), std::string::npos) << usage;
    EXPECT_NE(usage.find("default 5"), std::string::npos) << usage;
    EXPECT_NE(usage.find("--map FILE"), std::string::npos) << usage;
    EXPECT_NE(usage.find("default default.yaml"), std::string::npos) << usage;
}
