#pragma once

#include <string>

#include "nbv/session/ExplorationSession.hpp"

namespace nbv_apps
{
/// The options of nbv_explore: the episode to run, and where and how it reports.
struct ExploreOptions : nbv::EpisodeSpec
{
    ExploreOptions() { start_name = "--start"; }

    std::string out_dir{"results/explore"};
    bool quiet{false};
    bool help{false};
    bool list_planners{false};
};

/// Parses the command line (`--name value` or `--name=value`); `default_map` is --map's default. Throws
/// std::invalid_argument naming the option and the reason on bad input; sets `help` (and checks nothing more) for
/// --help.
ExploreOptions parseExploreOptions(int argc, const char *const *argv, const std::string &default_map);
/// The --help text, generated from the option definitions with their units and defaults.
std::string exploreUsage(const std::string &default_map);

}  // namespace nbv_apps
