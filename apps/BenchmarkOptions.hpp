#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nbv/session/TrialSweep.hpp"

namespace nbv_apps
{
/// The options of nbv_benchmark: what its sweep runs, and where and how it reports.
struct BenchmarkOptions : nbv::SweepOptions
{
    std::string out_dir{"results/benchmark"};
    /// Start again over the journal of an unfinished sweep in out_dir (SweepOptions::resume goes on with it).
    bool overwrite{false};
    bool quiet{false};
    bool help{false};
};

/// Parses the command line (`--name value`, `--name=value`, `-j N` or `-jN`); `default_map` is --maps' default.
/// Throws std::invalid_argument naming the option and the reason on bad input; sets `help` (and checks nothing more)
/// for --help.
BenchmarkOptions parseBenchmarkOptions(int argc, const char *const *argv, const std::string &default_map);
/// The --help text, generated from the option definitions with their units and defaults.
std::string benchmarkUsage(const std::string &default_map);

/// nbv_benchmark's exit status when it ran, but skipped maps (--keep-going); 1 is bad input or a stop.
constexpr int kExitMapsSkipped = 3;

}  // namespace nbv_apps
