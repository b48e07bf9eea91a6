#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "EpisodeSetup.hpp"
#include "OmplGoalPlanner.hpp"
#include "nbv/io/WorldLoader.hpp"

namespace nbv_apps
{
/// The options of nbv_explore.
struct ExploreOptions
{
    std::string map_path;
    /// Cell size and height band for formats without their own (MovingAI, HouseExpo, OctoMap).
    nbv::WorldLoadOptions load;
    std::string planner{"overshoot_rrt"};
    unsigned int seed{1};

    std::string out_dir{"results/explore"};
    std::map<std::string, std::string> parameters;
    /// Start, time limit and thresholds when given; otherwise the map's.
    EpisodeOverrides episode;
    /// A .bt / .ot partial map to start from.
    std::string initial_map;
    bool charge_planning_time{false};
    double planner_time_limit_s{nbv_ompl::OmplPlannerConfig::kDefaultTimeLimit_s};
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
