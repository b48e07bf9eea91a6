#include <gtest/gtest.h>

#include "CommandLine.hpp"
#include "CommandLineSupport.hpp"

namespace
{
nbv_apps::ExploreOptions parse(const std::vector<std::string> &arguments)
{
    return nbv_test::parseArguments(nbv_apps::parseExploreOptions, arguments);
}

void expectRefused(const std::vector<std::string> &arguments, const std::string &fragment)
{
    nbv_test::expectRefused(nbv_apps::parseExploreOptions, arguments, fragment);
}

}  // namespace

TEST(ExploreOptions, DefaultsWithoutArguments)
{
    const nbv_apps::ExploreOptions options = parse({});
    EXPECT_EQ(options.map_path, "default.yaml");
    EXPECT_EQ(options.planner, "overshoot_rrt");
    EXPECT_EQ(options.seed, 1u);
    EXPECT_EQ(options.planner_time_limit_s, nbv_ompl::OmplPlannerConfig::kDefaultTimeLimit_s);
    EXPECT_FALSE(options.episode.time_limit_s);
    EXPECT_FALSE(options.help);
}

TEST(ExploreOptions, TakesValuesAfterEqualsOrAsTheNextArgument)
{
    const nbv_apps::ExploreOptions options = parse({"--seed=3", "--time-limit", "20", "--out=/tmp/x", "--quiet"});
    EXPECT_EQ(options.seed, 3u);
    EXPECT_EQ(options.episode.time_limit_s, 20.0);
    EXPECT_EQ(options.out_dir, "/tmp/x");
    EXPECT_TRUE(options.quiet);
}

TEST(ExploreOptions, TheLastOfARepeatedOptionWins)
{
    EXPECT_EQ(parse({"--seed", "1", "--seed", "2"}).seed, 2u);
}

TEST(ExploreOptions, ParamIsRepeatable)
{
    const nbv_apps::ExploreOptions options = parse({"--param", "range=2", "--param=goal_bias=0.1"});
    ASSERT_EQ(options.parameters.size(), 2u);
    EXPECT_EQ(options.parameters.at("range"), "2");
    EXPECT_EQ(options.parameters.at("goal_bias"), "0.1");
}

TEST(ExploreOptions, ParsesPoseThresholdsAndHeightBand)
{
    const nbv_apps::ExploreOptions options =
        parse({"--start", "1.5,2,-0.5", "--thresholds=50%,90%", "--slice-z", "0.1,0.4"});
    ASSERT_TRUE(options.episode.start);
    EXPECT_EQ(options.episode.start->yaw_rad, -0.5);
    ASSERT_TRUE(options.episode.thresholds);
    EXPECT_EQ(options.episode.thresholds->unit, nbv::CoverageThresholds::Unit::PercentOfObservable);
    ASSERT_TRUE(options.load.height_band);
    EXPECT_EQ(options.load.height_band->max_z_m, 0.4);
}

TEST(ExploreOptions, RefusesBadNumbersNamingTheOption)
{
    expectRefused({"--seed", "abc"}, "--seed expects a whole number of at least 0, got 'abc'");
    expectRefused({"--time-limit=1s"}, "--time-limit expects a number, got '1s'");
}

TEST(ExploreOptions, RefusesValuesOutOfRange)
{
    expectRefused({"--seed=-1"}, "--seed expects a whole number of at least 0, got '-1'");
    expectRefused({"--planner-time-limit", "0"}, "--planner-time-limit must be positive, got '0'");
    expectRefused({"--thresholds", "50%,120%"}, "--thresholds percentages must not exceed 100");
    expectRefused({"--start", "1,2"}, "--start expects X,Y,YAW");
}

TEST(ExploreOptions, RefusesUnknownOptionsAndMissingValues)
{
    expectRefused({"--bogus", "3"}, "unknown option '--bogus'");
    expectRefused({"--bogus=3"}, "unknown option '--bogus'");
    expectRefused({"--seed"}, "--seed");
    expectRefused({"--param", "range"}, "--param expects NAME=VALUE");
}

TEST(ExploreOptions, HelpIsGeneratedWithUnitsAndDefaults)
{
    EXPECT_TRUE(parse({"--help"}).help);
    const std::string usage = nbv_apps::exploreUsage("default.yaml");
    EXPECT_NE(usage.find("--planner-time-limit S"), std::string::npos) << usage;
    EXPECT_NE(usage.find("default 5"), std::string::npos) << usage;
    EXPECT_NE(usage.find("--map FILE"), std::string::npos) << usage;
    EXPECT_NE(usage.find("default default.yaml"), std::string::npos) << usage;
}
