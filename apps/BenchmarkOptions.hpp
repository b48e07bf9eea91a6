#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "EpisodeSetup.hpp"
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
    /// Start and thresholds for the maps that do not set them themselves, and the time limit (resolveMapSettings).
    EpisodeOverrides episode;
    unsigned int base_seed{1};
    unsigned int jobs{0};  ///< parallel trials; 0: one per core
    unsigned int shard_index{1};
    unsigned int shard_count{1};
    std::string out_dir{"results/benchmark"};
    /// Skip a map that cannot be loaded or set up, instead of stopping the run there.
    bool keep_going{false};
    /// Compute the full-knowledge reference route of every trial's start (BenchmarkReference.hpp) and log it.
    bool reference{true};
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

/// Where one map's episode setting came from.
enum class SettingSource
{
    Sidecar,      ///< the map's own: its sidecar, or a map_server YAML's own keys
    CommandLine,  ///< --start, --time-limit or --thresholds
    Default       ///< the tool's: 900 s, 50 %,70 %,90 %, a start drawn from each trial's seed
};
/// "sidecar", "command line" or "default".
const char *toString(SettingSource source);

/// A map's value of one setting and where it came from.
template <typename T>
struct MapSetting
{
    T value;
    SettingSource source;
};

/// The start, time limit and thresholds of one map's trials.
struct MapEpisodeSettings
{
    MapSetting<std::optional<nbv::Pose2>> start;  ///< unset: drawn from each trial's seed
    MapSetting<double> time_limit_s;
    MapSetting<nbv::CoverageThresholds> thresholds;

    /// The settings in the form episodeConfigFor takes.
    EpisodeOverrides asOverrides() const;
};

/// nbv_benchmark's rule. For the start and the thresholds, which describe a map, the map's own value wins, so that a
/// sweep over the bundled maps keeps their curated values; the command line's applies to every map without one; the
/// default to the rest. The time limit is the sweep's budget: the command line's, if given, holds for every map.
MapEpisodeSettings resolveMapSettings(const nbv::MapDefaults &map, const EpisodeOverrides &command_line);

}  // namespace nbv_apps
