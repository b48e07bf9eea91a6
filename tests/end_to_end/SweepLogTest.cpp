#include <gtest/gtest.h>

#include <sstream>

#include "nbv/session/SweepLog.hpp"

namespace
{
/// A sweep of one planner with two trials on the maze, the second of which failed.
struct SweepWithAFailure
{
    nbv::SweepOptions options;
    std::vector<nbv::SweepMap> maps;
    nbv::SweepRecord record;

    SweepWithAFailure()
    {
        options.maps = {std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml"};
        options.planners = {"nearest_frontier"};
        options.trials = 2;
        options.reference = false;
        options.episode.time_limit_s = 10.0;
        maps.push_back(nbv::prepareSweepMap(options.maps.front(), options));
        record.parameter_values = nbv::checkPlanners(options, maps.front().config);
        record.trials = nbv::trialList(options, {0});
        record.trials[0].result = nbv::runTrial(maps.front(), "nearest_frontier", {}, record.trials[0].seed);
        record.trials[1].error = "std::bad_alloc: out of memory";
    }
};

}  // namespace

TEST(SweepLog, HoldsTheTrialsThatRanAndCountsTheOnesThatFailed)
{
    const SweepWithAFailure sweep;
    const std::vector<std::string> failures = nbv::failedTrials(sweep.options, sweep.maps, sweep.record.trials);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_NE(failures.front().find("nearest_frontier"), std::string::npos);
    EXPECT_NE(failures.front().find("seed 2"), std::string::npos);
    EXPECT_NE(failures.front().find("out of memory"), std::string::npos);

    const nbv::LogExperiment experiment = nbv::experimentFor(sweep.options, sweep.maps, 0, sweep.record);
    ASSERT_EQ(experiment.planners.size(), 1u);
    EXPECT_EQ(experiment.planners.front().runs.size(), 1u);
    EXPECT_EQ(experiment.run_count, 1);
    bool counted = false;
    for (const auto &[column, value] : experiment.properties)
        if (column.name == "failed_trials")
            counted = value == "1";
    EXPECT_TRUE(counted);
}

TEST(SweepLog, RefusesARecordWithATrialThatNeitherRanNorFailed)
{
    SweepWithAFailure sweep;
    sweep.record.trials[1].error.clear();
    EXPECT_THROW(nbv::experimentFor(sweep.options, sweep.maps, 0, sweep.record), std::invalid_argument);
}
