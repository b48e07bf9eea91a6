#pragma once

// A sweep's OMPL benchmark logs (what nbv_benchmark writes): one per map, with a block per planner and a run per
// trial, which ompl_benchmark_statistics loads into its SQLite database.

#include <optional>
#include <string>
#include <vector>

#include "nbv/report/OmplBenchmarkLog.hpp"
#include "nbv/session/TrialSweep.hpp"

namespace nbv
{
/// A number as the logs write it: ten significant digits, "nan" for one that is not finite.
std::string logNumber(double value);

/// The log of map number `map`: its properties, and one block per planner that ran on it in this shard, with the
/// reference-route columns when sweep.references were computed. Throws std::invalid_argument when the record lacks
/// what a log needs (the planners' parameter values, a result per trial): runSweep() gives a complete one.
LogExperiment experimentFor(const SweepOptions &options, const std::vector<SweepMap> &maps, std::size_t map,
                            const SweepRecord &sweep);

/// ".shardK-of-N" for a shard of a sweep, "" for a whole sweep: what a shard's output names carry.
std::string shardSuffix(const SweepOptions &options);
/// A map's experiment name in the logs: its file's name without folder and extension (`maps/maze_20x20.yaml` ->
/// `maze_20x20`).
std::string experimentNameOf(const std::string &map_path);
/// OUT/.nbv_benchmark.lock, or OUT/.nbv_benchmark.shardK-of-N.lock for a shard: the lock a sweep holds on its
/// output folder (the shards of one sweep write side by side).
std::string sweepLockPath(const std::string &out_dir, const SweepOptions &options);
/// OUT/<map>.log, or OUT/<map>.shardK-of-N.log for a shard, in `out_dir`.
std::string logPath(const std::string &out_dir, const SweepOptions &options, const std::string &experiment_name);

/// The logs a sweep with `options` writes into `out_dir` (logPath() of each map file's name) that are there
/// already: what a new sweep into the folder would replace.
std::vector<std::string> existingLogs(const std::string &out_dir, const SweepOptions &options);

/// Sets up `options` to write into `out_dir` as nbv_benchmark does: the journal OUT/sweep[.shardK-of-N].journal
/// (dropped first with `overwrite`). A folder holding logs this sweep would write but no journal holds a finished
/// sweep: with options.resume there is nothing to do (the log found is returned) when every such log is of this sweep
/// (its experiment property `sweep`, a hash of sweepFingerprint(), matches), and it is refused when one is not;
/// without resume and without `overwrite` it is refused (std::runtime_error naming the log: results are not replaced
/// unasked). Returns empty when the sweep is to run.
std::optional<std::string> prepareSweepOutput(const std::string &out_dir, SweepOptions &options, bool overwrite);
/// Writes `experiment` to `path`; throws std::runtime_error naming the file when it cannot.
void writeLog(const LogExperiment &experiment, const std::string &path);

}  // namespace nbv
