#include <gtest/gtest.h>

#include "BenchmarkOptions.hpp"
#include "CommandLineSupport.hpp"

namespace
{
using Benchmark = nbv_test::CommandLine<nbv_apps::parseBenchmarkOptions>;
}  // namespace

TEST(BenchmarkOptions, DefaultsWithoutArguments)
{
    const nbv_apps::BenchmarkOptions options = Benchmark::parse({});
    EXPECT_EQ(options.maps, std::vector<std::string>{"default.yaml"});
    EXPECT_EQ(options.planners.size(), 4u);
    EXPECT_EQ(options.trials, 20u);
    EXPECT_EQ(options.jobs, 0u);
    EXPECT_EQ(options.shard_count, 1u);
}

TEST(BenchmarkOptions, ShortOptionTakesAnAttachedOrSeparateValue)
{
    EXPECT_EQ(Benchmark::parse({"-j0"}).jobs, 0u);
    EXPECT_EQ(Benchmark::parse({"-j", "2"}).jobs, 2u);
    EXPECT_EQ(Benchmark::parse({"-j3"}).jobs, 3u);
}

TEST(BenchmarkOptions, TakesValuesAfterEquals)
{
    const nbv_apps::BenchmarkOptions options =
        Benchmark::parse({"--seed=3", "--trials=2", "--maps=a.yaml,b.bt", "--planners", "rh_nbv", "--shard=2/4"});
    EXPECT_EQ(options.base_seed, 3u);
    EXPECT_EQ(options.trials, 2u);
    EXPECT_EQ(options.maps, (std::vector<std::string>{"a.yaml", "b.bt"}));
    EXPECT_EQ(options.planners, std::vector<std::string>{"rh_nbv"});
    EXPECT_EQ(options.shard_index, 2u);
    EXPECT_EQ(options.shard_count, 4u);
}

TEST(BenchmarkOptions, ParamIsRepeatablePerPlanner)
{
    const nbv_apps::BenchmarkOptions options = Benchmark::parse(
        {"--param", "overshoot_rrt.range=2", "--param=rh_nbv.range=3", "--param", "overshoot_rrt.goal_bias=0"});
    EXPECT_EQ(options.parameters.at("overshoot_rrt").size(), 2u);
    EXPECT_EQ(options.parameters.at("rh_nbv").at("range"), "3");
}

TEST(BenchmarkOptions, RefusesBadNumbersNamingTheOption)
{
    Benchmark::expectRefused({"-j", "x"}, "-j expects a whole number of at least 0, got 'x'");
    Benchmark::expectRefused({"--time-limit=abc"}, "--time-limit expects a number, got 'abc'");
}

TEST(BenchmarkOptions, RefusesValuesOutOfRange)
{
    Benchmark::expectRefused({"--trials", "0"}, "--trials expects a whole number of at least 1, got '0'");
    Benchmark::expectRefused({"-j-1"}, "-j expects a whole number of at least 0, got '-1'");
    Benchmark::expectRefused({"--shard", "3/2"}, "--shard K/N needs K <= N, got '3/2'");
    Benchmark::expectRefused({"--planners", ","}, "--planners expects A,B,... with at least one item");
}

TEST(BenchmarkOptions, RefusesUnknownOptionsAndMalformedValues)
{
    Benchmark::expectRefused({"--jobs", "2"}, "unknown option '--jobs'");
    Benchmark::expectRefused({"--shard", "1"}, "--shard expects K/N, got '1'");
    Benchmark::expectRefused({"--param", "range=2"}, "--param expects PLANNER.NAME=VALUE");
}

TEST(BenchmarkOptions, HelpIsGeneratedWithUnitsAndDefaults)
{
    EXPECT_TRUE(Benchmark::parse({"--help"}).help);
    const std::string usage = nbv_apps::benchmarkUsage("default.yaml");
    EXPECT_NE(usage.find("-j N"), std::string::npos) << usage;
    EXPECT_NE(usage.find("--trials N"), std::string::npos) << usage;
    EXPECT_NE(usage.find("default 20"), std::string::npos) << usage;
}
