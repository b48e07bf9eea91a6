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
           "  --map FILE               world map: map_server .yaml or MovingAI .map; default " +
           default_map +
           "\n"
           "  --cell-size M            cell size of a MovingAI map; default 0.05\n"
           "  --planner NAME           exploration planner; default overshoot_rrt (--list-planners)\n"
           "  --seed N                 seed of the episode; default 1\n"
           "  --time-limit S           simulated seconds; default 900\n"
           "  --out DIR                output directory; default results/explore\n"
           "  --param NAME=VALUE       planner parameter, repeatable (OMPL parameter names)\n"
           "  --start X,Y,YAW          start pose; default the map's start_pose\n"
           "  --thresholds A,B,...     coverage thresholds in m^2; default the map's (maze: 120,240,360)\n"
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
        {
            options.cell_size_m = parseNumber(option, value());
            if (!(options.cell_size_m > 0.0))
                throw std::invalid_argument("--cell-size must be positive");
        }
        else if (option == "--planner")
            options.planner = value();
        else if (option == "--out")
            options.out_dir = value();
        else if (option == "--seed")
            options.seed = parseCount(option, value(), 0);
        else if (option == "--time-limit")
        {
            options.time_limit_s = parseNumber(option, value());
            if (options.time_limit_s <= 0.0)
                throw std::invalid_argument("--time-limit must be positive");
        }
        else if (option == "--planner-time-limit")
        {
            options.planner_time_limit_s = parseNumber(option, value());
            if (options.planner_time_limit_s <= 0.0)
                throw std::invalid_argument("--planner-time-limit must be positive");
        }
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
            options.start = nbv::Pose2{pose[0], pose[1], pose[2]};
        }
        else if (option == "--thresholds")
            options.thresholds_m2 = parseNumbers(option, value());
        else
            throw std::invalid_argument("unknown option '" + option + "' (see --help)");
    }
    return options;
}

}  // namespace nbv_apps
