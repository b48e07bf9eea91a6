#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "nbv/session/TrialJournal.hpp"

namespace
{
std::string freshPath(const std::string &name)
{
    const std::filesystem::path path = std::filesystem::temp_directory_path() / ("nbv_journal_test_" + name);
    std::filesystem::remove(path);
    return path.string();
}

nbv::EpisodeResult someResult(double scale)
{
    nbv::EpisodeResult result;
    result.outcome = nbv::EpisodeOutcome::PlannerGaveUp;
    result.message = "no view \"of\" a frontier";
    result.simulated_time_s = 123.4 * scale;
    result.explored_area_m2 = 0.1 + 0.2;  // a double with no short decimal form
    result.observable_area_m2 = 403.9125000000001;
    result.coverage = 1.0 / 3.0;
    result.path_length_m = std::nextafter(25.0, 30.0);
    result.computation_s = 0.0123456789012345;
    result.wall_time_s = 3.5;
    result.decisions = 34;
    result.failed_goals = 2;
    result.retraces = 1;
    result.trajectory = {nbv::Pose2{1.241393437, 1.039782372, -0.06461696271}, nbv::Pose2{9.0, 9.0, 0.0}};
    result.thresholds = {nbv::ThresholdResult{"90 %", 363.5, true, 270.2, 70.1, 0.05},
                         nbv::ThresholdResult{"99 %", 399.9, false, 0.0, 0.0, 0.0}};
    result.coverage_log = {nbv::CoverageSample{0.0, 16.69, 0.04, 0.0, 0.0},
                           nbv::CoverageSample{1.0, 18.3, 0.045, 0.0, std::numeric_limits<double>::quiet_NaN()}};
    return result;
}

nbv::SweepOptions someSweep()
{
    nbv::SweepOptions options;
    options.maps = {"maps/maze_20x20.yaml"};
    options.planners = {"nearest_frontier"};
    options.trials = 3;
    return options;
}

}  // namespace

TEST(TrialJournal, GivesBackEveryFigureExactly)
{
    const std::string path = freshPath("exact");
    const std::string sweep = nbv::sweepFingerprint(someSweep());
    const nbv::EpisodeResult written = someResult(1.0);
    {
        nbv::TrialJournal journal(path, sweep, false);
        journal.record(0, "nearest_frontier", 2, written);
    }
    const nbv::TrialJournal journal(path, sweep, true);
    ASSERT_EQ(journal.resumedCount(), 1u);
    EXPECT_EQ(journal.find(0, "nearest_frontier", 1), nullptr);
    EXPECT_EQ(journal.find(0, "rrt_frontier", 2), nullptr);
    const nbv::EpisodeResult *read = journal.find(0, "nearest_frontier", 2);
    ASSERT_NE(read, nullptr);
    EXPECT_EQ(read->outcome, written.outcome);
    EXPECT_EQ(read->message, written.message);
    EXPECT_EQ(read->explored_area_m2, written.explored_area_m2);
    EXPECT_EQ(read->coverage, written.coverage);
    EXPECT_EQ(read->path_length_m, written.path_length_m);
    EXPECT_EQ(read->computation_s, written.computation_s);
    EXPECT_EQ(read->retraces, written.retraces);
    ASSERT_EQ(read->trajectory.size(), 1u);  // the start only
    EXPECT_EQ(read->trajectory.front().yaw_rad, written.trajectory.front().yaw_rad);
    ASSERT_EQ(read->thresholds.size(), 2u);
    EXPECT_EQ(read->thresholds[0].label, "90 %");
    EXPECT_TRUE(read->thresholds[0].reached);
    EXPECT_FALSE(read->thresholds[1].reached);
    ASSERT_EQ(read->coverage_log.size(), 2u);
    EXPECT_EQ(read->coverage_log[1].explored_m2, 18.3);
    EXPECT_TRUE(std::isnan(read->coverage_log[1].computation_s));
    std::filesystem::remove(path);
}

TEST(TrialJournal, GivesBackWhatATeamsLogHolds)
{
    const std::string path = freshPath("team");
    nbv::SweepOptions options = someSweep();
    const std::string one_robot = nbv::sweepFingerprint(options);
    options.episode.robots = 2;
    const std::string sweep = nbv::sweepFingerprint(options);
    EXPECT_NE(sweep, one_robot);  // a resumed team sweep never takes a one-robot sweep's trials
    options.episode.comm_range_m = 10.0;
    EXPECT_NE(nbv::sweepFingerprint(options), sweep);  // nor one on a shared map a sweep's with own maps
    nbv::EpisodeResult written = someResult(1.0);
    written.overlap_rate = 0.1 + 0.2;
    written.coverage_spread = 1.0 / 7.0;
    written.robots.resize(2);
    written.robots[1].coverage = 2.0 / 3.0;
    written.robots[1].record.path_length_m = 12.5;
    written.robots[1].record.yields = 3;
    written.robots[1].map_coverage = 0.875;
    {
        nbv::TrialJournal journal(path, sweep, false);
        journal.record(0, "nearest_frontier", 1, written);
    }
    const nbv::TrialJournal journal(path, sweep, true);
    const nbv::EpisodeResult *read = journal.find(0, "nearest_frontier", 1);
    ASSERT_NE(read, nullptr);
    EXPECT_EQ(read->overlap_rate, written.overlap_rate);
    EXPECT_EQ(read->coverage_spread, written.coverage_spread);
    ASSERT_EQ(read->robots.size(), 2u);
    EXPECT_EQ(read->robots[1].coverage, written.robots[1].coverage);
    EXPECT_EQ(read->robots[1].record.path_length_m, 12.5);
    EXPECT_EQ(read->robots[1].record.yields, 3);
    EXPECT_EQ(read->robots[1].map_coverage, 0.875);
    std::filesystem::remove(path);
}

TEST(TrialJournal, DropsALineAKillCutShortAndGoesOnAfterTheLastWholeOne)
{
    const std::string path = freshPath("cut");
    const std::string sweep = nbv::sweepFingerprint(someSweep());
    {
        nbv::TrialJournal journal(path, sweep, false);
        journal.record(0, "nearest_frontier", 1, someResult(1.0));
    }
    const std::string whole_line = nbv::journalLineOf(0, "nearest_frontier", 2, someResult(2.0));
    std::ofstream(path, std::ios::app) << whole_line.substr(0, whole_line.size() / 2);  // a kill mid-write
    {
        nbv::TrialJournal journal(path, sweep, true);
        EXPECT_EQ(journal.resumedCount(), 1u);
        journal.record(0, "nearest_frontier", 3, someResult(3.0));
    }
    const nbv::TrialJournal journal(path, sweep, true);
    EXPECT_EQ(journal.resumedCount(), 2u);
    ASSERT_NE(journal.find(0, "nearest_frontier", 3), nullptr);
    EXPECT_EQ(journal.find(0, "nearest_frontier", 3)->simulated_time_s, 123.4 * 3.0);
    std::filesystem::remove(path);
}

TEST(TrialJournal, RefusesAnotherSweepsJournalAndOneThereWithoutResume)
{
    const std::string path = freshPath("refuse");
    const std::string sweep = nbv::sweepFingerprint(someSweep());
    {
        nbv::TrialJournal journal(path, sweep, false);
    }
    try
    {
        nbv::TrialJournal journal(path, sweep, false);
        FAIL() << "an unfinished sweep's journal was taken over without resume";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find("--resume"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    }
    nbv::SweepOptions other = someSweep();
    other.trials = 4;
    EXPECT_NE(nbv::sweepFingerprint(other), sweep);
    try
    {
        nbv::TrialJournal journal(path, nbv::sweepFingerprint(other), true);
        FAIL() << "another sweep's journal was resumed";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find("another sweep"), std::string::npos) << error.what();
    }
    std::filesystem::remove(path);
}

TEST(TrialJournal, ResumeWithoutAJournalStartsOne)
{
    const std::string path = freshPath("new");
    {
        const nbv::TrialJournal journal(path, nbv::sweepFingerprint(someSweep()), true);
        EXPECT_EQ(journal.resumedCount(), 0u);
    }
    EXPECT_TRUE(std::filesystem::exists(path));
    std::filesystem::remove(path);
}
