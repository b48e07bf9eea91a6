#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nbv/io/WorldLoader.hpp"

namespace nbv_apps
{
/// The options of nbv_benchmark.
struct BenchmarkOptions
{
    std::vector<std::string> maps;
    std::vector<std::string> planners{"overshoot_rrt", "rh_nbv", "rrt_frontier", "nearest_frontier"};
    /// Per planner name, OMPL parameters by name.
    std::map<std::string, std::map<std::string, std::string>> parameters;
    /// Cell size and height band for formats without their own.
    nbv::WorldLoadOptions load;
    unsigned int trials{20};
    /// Simulated seconds per trial; unset: each map's own time_limit_s, or 900.
    std::optional<double> time_limit_s;
    unsigned int base_seed{1};
    unsigned int jobs{0};  ///< parallel trials; 0: one per core
    unsigned int shard_index{1};
    unsigned int shard_count{1};
    std::string out_dir{"results/benchmark"};
    bool quiet{false};
    bool help{false};
};

/// Parses the command line (`--name value`, `--name=value`, `-j N` or `-jN`); `default_map` is --maps' default.
/// Throws std::invalid_argument naming the option and the reason on bad input; sets `help` (and checks nothing more)
/// for --help.
BenchmarkOptions parseBenchmarkOptions(int argc, const char *const *argv, const std::string &default_map);
/// The --help text, generated from the option definitions with their units and defaults.
std::string benchmarkUsage(const std::string &default_map);

}  // namespace nbv_apps
