#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nbv/Types.hpp"

namespace nbv_apps
{
/// The options of nbv_explore.
struct ExploreOptions
{
    std::string map_path;
    /// Cell size of formats without their own scale (MovingAI).
    double cell_size_m{0.05};
    std::string planner{"overshoot_rrt"};
    unsigned int seed{1};
    double time_limit_s{900.0};
    std::string out_dir{"results/explore"};
    std::map<std::string, std::string> parameters;
    std::optional<nbv::Pose2> start;
    std::vector<double> thresholds_m2;
    bool charge_planning_time{false};
    double planner_time_limit_s{5.0};
    bool quiet{false};
    bool help{false};
    bool list_planners{false};
};

/// Parses the command line; throws std::invalid_argument naming the option and the reason on bad input.
ExploreOptions parseExploreOptions(int argc, char **argv, const std::string &default_map);
std::string exploreUsage(const std::string &default_map);

}  // namespace nbv_apps
