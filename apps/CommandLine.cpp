#include "CommandLine.hpp"

#include "OptionParsing.hpp"

#include <stdexcept>

namespace nbv_apps
{
std::string exploreUsage(const std::string &default_map)
{
    return "usage: nbv_explore [options]\n"
           "Explores a map with a simulated robot and writes map.png, coverage.png, coverage.csv, map.bt and\n"
           "summary.json.\n\n"
           "  --map FILE               world map: map_server .yaml, OctoMap .bt/.ot, HouseExpo .json, MovingAI\n"
           "                           .map; default " +
           default_map +
           "\n"
           "  --cell-size M            cell size of a MovingAI or HouseExpo map; default the sidecar's, or 0.05\n"
           "  --slice-z MIN,MAX        height band of an OctoMap world; default the sidecar's, or 0.2,0.5\n"
           "  --planner NAME           exploration planner; default overshoot_rrt (--list-planners)\n"
           "  --seed N                 seed of the episode; default 1\n"
           "  --time-limit S           simulated seconds; default the map's time_limit_s, or 900\n"
           "  --out DIR                output directory; default results/explore\n"
           "  --param NAME=VALUE       planner parameter, repeatable (OMPL parameter names)\n"
           "  --start X,Y,YAW          start pose; default the map's start_pose, or one drawn from the seed\n"
           "  --thresholds A,B,...     coverage thresholds in m^2, or A%,B%,... of the observable area;\n"
           "                           default the map's (maze: 120,240,360), or 50%,70%,90%\n"
           "  --initial-map FILE       start from this partial map (.bt or .ot, as written by nbv_explore)\n"
           "  --charge-planning-time   planning wall time passes on the simulated clock\n"
           "  --planner-time-limit S   wall-time budget of one decision; default 5\n"
           "  --list-planners          list the planners and their parameters\n"
           "  --quiet                  no progress line\n"
           "  --help                   this text\n";
}

ExploreOptions parseExploreOptions(int argc, char **argv, const std::string &default_map)
{
    ExploreOptions options;
    options.map_path = default_map;
    ArgumentCursor arguments(argc, argv);
    while (arguments.advance())
    {
        const std::string option = arguments.option();
        const auto value = [&] { return arguments.value(); };
        if (option == "--help" || option == "-h")
            options.help = true;
        else if (option == "--list-planners")
            options.list_planners = true;
        else if (option == "--quiet")
            options.quiet = true;
        else if (option == "--charge-planning-time")
            options.charge_planning_time = true;
        else if (option == "--map")
            options.map_path = value();
        else if (option == "--cell-size")
            options.load.cell_size_m = parsePositive(option, value());
        else if (option == "--slice-z")
            options.load.height_band = parseHeightBand(option, value());
        else if (option == "--initial-map")
            options.initial_map = value();
        else if (option == "--planner")
            options.planner = value();
        else if (option == "--out")
            options.out_dir = value();
        else if (option == "--seed")
            options.seed = parseCount(option, value(), 0);
        else if (option == "--time-limit")
            options.episode.time_limit_s = parsePositive(option, value());
        else if (option == "--planner-time-limit")
            options.planner_time_limit_s = parsePositive(option, value());
        else if (option == "--param")
        {
            const std::string assignment = value();
            const auto equals = assignment.find('=');
            if (equals == std::string::npos || equals == 0)
                throw std::invalid_argument("--param expects NAME=VALUE, got '" + assignment + "'");
            options.parameters[assignment.substr(0, equals)] = assignment.substr(equals + 1);
        }
        else if (option == "--start")
        {
            const std::vector<double> pose = parseNumbers(option, value());
            if (pose.size() != 3)
                throw std::invalid_argument("--start expects X,Y,YAW");
            options.episode.start = nbv::Pose2{pose[0], pose[1], pose[2]};
        }
        else if (option == "--thresholds")
            options.episode.thresholds = parseThresholds(option, value());
        else
            throw std::invalid_argument("unknown option '" + option + "' (see --help)");
    }
    return options;
}

}  // namespace nbv_apps
