#pragma once

// nbv_benchmark's OMPL benchmark logs: one per map, with a block per planner and a run per trial.

#include <string>
#include <vector>

#include "BenchmarkOptions.hpp"
#include "BenchmarkSweep.hpp"
#include "nbv/report/OmplBenchmarkLog.hpp"

namespace nbv_apps
{
/// A number as the logs write it: ten significant digits, "nan" for one that is not finite.
std::string logNumber(double value);

/// The log of map number `map`: its properties, and one block per planner that ran on it in this shard.
nbv::LogExperiment experimentFor(const BenchmarkOptions &options, const std::vector<BenchmarkMap> &maps,
                                 std::size_t map, const SweepRecord &sweep);

/// OUT/<map>.log, or OUT/<map>.shardK-of-N.log for a shard.
std::string logPath(const BenchmarkOptions &options, const std::string &experiment_name);

/// Writes `experiment` to `path`; throws std::runtime_error naming the file when it cannot.
void writeLog(const nbv::LogExperiment &experiment, const std::string &path);

}  // namespace nbv_apps
