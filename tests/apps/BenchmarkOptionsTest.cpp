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

TEST(BenchmarkOptions, TakesTheEpisodeSettingsAsNbvExploreDoes)
{
    const nbv_apps::BenchmarkOptions options =
        Benchmark::parse({"--start", "1.5,2,-0.5", "--thresholds=50%,90%", "--time-limit", "20", "--keep-going"});
    ASSERT_TRUE(options.episode.start);
    EXPECT_EQ(options.episode.start->x_m, 1.5);
    EXPECT_EQ(options.episode.start->yaw_rad, -0.5);
    ASSERT_TRUE(options.episode.thresholds);
    EXPECT_EQ(options.episode.thresholds->values, (std::vector<double>{50.0, 90.0}));
    EXPECT_EQ(options.episode.time_limit_s, 20.0);
    EXPECT_TRUE(options.keep_going);
}

TEST(BenchmarkOptions, EpisodeSettingsAndKeepGoingAreUnsetByDefault)
{
    const nbv_apps::BenchmarkOptions options = Benchmark::parse({});
    EXPECT_FALSE(options.episode.start);
    EXPECT_FALSE(options.episode.time_limit_s);
    EXPECT_FALSE(options.episode.thresholds);
    EXPECT_FALSE(options.keep_going);
    EXPECT_TRUE(options.reference);
    EXPECT_FALSE(Benchmark::parse({"--no-reference"}).reference);
}

TEST(BenchmarkOptions, RefusesBadEpisodeSettingsNamingTheOption)
{
    Benchmark::expectRefused({"--start", "1,2"}, "--start expects X,Y,YAW, got '1,2'");
    Benchmark::expectRefused({"--thresholds", "10%,20"}, "--thresholds expects A,B,... (m^2) or A%,B%,...");
    Benchmark::expectRefused({"--thresholds", "150%"}, "--thresholds percentages must not exceed 100");
    Benchmark::expectRefused({"--time-limit", "0"}, "--time-limit must be positive, got '0'");
}

TEST(BenchmarkOptions, HelpSaysThatAMapsOwnSettingsWinAndWhatTheExitCodesAre)
{
    const std::string usage = nbv_apps::benchmarkUsage("default.yaml");
    EXPECT_NE(usage.find("--start X,Y,YAW"), std::string::npos) << usage;
    EXPECT_NE(usage.find("--thresholds A,B,...|A%,B%,..."), std::string::npos) << usage;
    EXPECT_NE(usage.find("--keep-going"), std::string::npos) << usage;
    EXPECT_NE(usage.find("win over --start and --thresholds"), std::string::npos) << usage;
    EXPECT_NE(usage.find("3 when --keep-going skipped maps"), std::string::npos) << usage;
}

namespace
{
nbv::EpisodeOverrides commandLineSettings()
{
    nbv::EpisodeOverrides settings;
    settings.start = nbv::Pose2{1.0, 2.0, 0.5};
    settings.time_limit_s = 20.0;
    settings.thresholds = nbv::CoverageThresholds::squareMetres({10.0});
    return settings;
}

nbv::MapDefaults sidecarWithEverything()
{
    nbv::MapDefaults sidecar;
    sidecar.start_pose = nbv::Pose2{3.0, 4.0, 0.0};
    sidecar.time_limit_s = 600.0;
    sidecar.thresholds = nbv::CoverageThresholds::percent({80.0});
    return sidecar;
}
}  // namespace

TEST(MapSettings, TheMapsOwnStartAndThresholdsWinOverTheCommandLine)
{
    const nbv::MapEpisodeSettings settings = nbv::resolveMapSettings(sidecarWithEverything(), commandLineSettings());
    ASSERT_TRUE(settings.start.value);
    EXPECT_EQ(settings.start.value->x_m, 3.0);
    EXPECT_EQ(settings.thresholds.value.values, std::vector<double>{80.0});
    EXPECT_EQ(settings.start.source, nbv::SettingSource::Sidecar);
    EXPECT_EQ(settings.thresholds.source, nbv::SettingSource::Sidecar);
}

TEST(MapSettings, TheCommandLinesTimeLimitHoldsForEveryMap)
{
    // The time limit is the sweep's budget: given on the command line, it holds over the map's own.
    const nbv::MapEpisodeSettings given = nbv::resolveMapSettings(sidecarWithEverything(), commandLineSettings());
    EXPECT_EQ(given.time_limit_s.value, 20.0);
    EXPECT_EQ(given.time_limit_s.source, nbv::SettingSource::CommandLine);
    nbv::EpisodeOverrides without_time_limit = commandLineSettings();
    without_time_limit.time_limit_s.reset();
    const nbv::MapEpisodeSettings own = nbv::resolveMapSettings(sidecarWithEverything(), without_time_limit);
    EXPECT_EQ(own.time_limit_s.value, 600.0);
    EXPECT_EQ(own.time_limit_s.source, nbv::SettingSource::Sidecar);
}

TEST(MapSettings, TheCommandLineFillsInWhatTheMapLeavesOpen)
{
    nbv::MapDefaults sidecar = sidecarWithEverything();
    sidecar.start_pose.reset();
    sidecar.thresholds.reset();
    const nbv::MapEpisodeSettings settings = nbv::resolveMapSettings(sidecar, commandLineSettings());
    ASSERT_TRUE(settings.start.value);
    EXPECT_EQ(settings.start.value->y_m, 2.0);
    EXPECT_EQ(settings.start.source, nbv::SettingSource::CommandLine);
    EXPECT_EQ(settings.thresholds.value.unit, nbv::CoverageThresholds::Unit::SquareMetres);
    EXPECT_EQ(settings.thresholds.source, nbv::SettingSource::CommandLine);
}

TEST(MapSettings, DefaultsWhereNeitherSetsAValue)
{
    const nbv::MapEpisodeSettings settings = nbv::resolveMapSettings({}, {});
    EXPECT_FALSE(settings.start.value);  // drawn from each trial's seed
    EXPECT_EQ(settings.time_limit_s.value, nbv::kDefaultEpisodeTimeLimit_s);
    EXPECT_EQ(settings.thresholds.value.values, (std::vector<double>{50.0, 70.0, 90.0}));
    EXPECT_EQ(settings.start.source, nbv::SettingSource::Default);
    EXPECT_EQ(settings.time_limit_s.source, nbv::SettingSource::Default);
    EXPECT_EQ(settings.thresholds.source, nbv::SettingSource::Default);
}

TEST(MapSettings, SourcesAreNamedForTheLog)
{
    EXPECT_STREQ(nbv::toString(nbv::SettingSource::Sidecar), "sidecar");
    EXPECT_STREQ(nbv::toString(nbv::SettingSource::CommandLine), "command line");
    EXPECT_STREQ(nbv::toString(nbv::SettingSource::Default), "default");
}
