#include "CommandLine.hpp"

#include "OptionParsing.hpp"
#include "nbv/io/WorldFormats.hpp"

#include <stdexcept>

namespace nbv_apps
{
namespace
{
/// `NAME=VALUE` into `parameters`.
void addParameter(const std::string &assignment, std::map<std::string, std::string> &parameters)
{
    const auto equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
        throw std::invalid_argument("--param expects NAME=VALUE, got '" + assignment + "'");
    parameters[assignment.substr(0, equals)] = assignment.substr(equals + 1);
}

/// The options of nbv_explore, written into `options`; their defaults are the values `options` holds.
std::unique_ptr<CLI::App> exploreCommandLine(ExploreOptions &options)
{
    auto app = makeCommandLine("nbv_explore",
                               "Explores a map with a simulated robot and writes map.png, coverage.png, coverage.csv,"
                               " map.bt and summary.json.");
    app->add_option("--map", options.map_path, "world map: " + nbv::supportedWorldFormats())
        ->type_name("FILE")
        ->capture_default_str();
    addOption(*app, "--cell-size", "M", options.load.cell_size_m, parsePositive,
              "cell size (m) of a MovingAI or HouseExpo map; default the sidecar's, or 0.05");
    addOption(*app, "--slice-z", "MIN,MAX", options.load.height_band, parseHeightBand,
              "height band (m) of an OctoMap world; default the sidecar's, or 0.2,0.5");
    app->add_option("--planner", options.planner, "exploration planner (--list-planners)")
        ->type_name("NAME")
        ->capture_default_str();
    addOption(*app, "--seed", "N", options.seed, countAtLeast(0), "seed of the episode");
    addEpisodeOptions(*app, options.episode,
                      {"; default the map's start_pose, or one drawn from the seed",
                       "; default the map's time_limit_s, or 900", "; default the map's, or 50%,70%,90%"});
    app->add_option("--out", options.out_dir, "output directory")->type_name("DIR")->capture_default_str();
    addRepeatableOption(
        *app, "--param", "NAME=VALUE", [&options](const std::string &text) { addParameter(text, options.parameters); },
        "planner parameter (OMPL parameter names), repeatable");
    app->add_option("--initial-map", options.initial_map,
                    "start from this partial map (.bt or .ot, as written by nbv_explore)")
        ->type_name("FILE");
    app->add_flag("--charge-planning-time", options.charge_planning_time,
                  "planning wall time passes on the simulated clock");
    addOption(*app, "--planner-time-limit", "S", options.planner_time_limit_s, parsePositive,
              "wall-time budget (s) of one decision");
    app->add_flag("--list-planners", options.list_planners, "list the planners and their parameters");
    app->add_flag("--quiet", options.quiet, "no progress line");
    app->footer("Exit status: 0 on a finished episode, 1 on bad input, 2 when the robot touched a wall.");
    return app;
}

}  // namespace

std::string exploreUsage(const std::string &default_map)
{
    ExploreOptions options;
    options.map_path = default_map;
    return exploreCommandLine(options)->help();
}

ExploreOptions parseExploreOptions(int argc, const char *const *argv, const std::string &default_map)
{
    ExploreOptions options;
    options.map_path = default_map;
    options.help = parseCommandLine(*exploreCommandLine(options), argc, argv) == CommandLineRequest::Help;
    if (!options.help)
        requireTeamOptionsFit(options.episode);
    return options;
}

}  // namespace nbv_apps
