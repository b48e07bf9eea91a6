#include "CommandLine.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nbv_apps
{
namespace
{
double parseDouble(const std::string &option, const std::string &text)
{
    std::size_t used = 0;
    double value = 0.0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception &)
    {
        used = 0;
    }
    if (used != text.size() || text.empty() || !std::isfinite(value))
        throw std::invalid_argument(option + " expects a number, got '" + text + "'");
    return value;
}

std::vector<double> parseList(const std::string &option, const std::string &text)
{
    std::vector<double> values;
    std::stringstream items(text);
    std::string item;
    while (std::getline(items, item, ','))
        values.push_back(parseDouble(option, item));
    return values;
}

}  // namespace

std::string exploreUsage(const std::string &default_map)
{
    return "usage: nbv_explore [options]\n"
           "Explores a map with a simulated robot and writes map.png, coverage.png, coverage.csv, map.bt and\n"
           "summary.json.\n\n"
           "  --map FILE               world map (map_server YAML); default " +
           default_map +
           "\n"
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
    for (int i = 1; i < argc; ++i)
    {
        const std::string option = argv[i];
        const auto value = [&]() -> std::string
        {
            if (i + 1 >= argc)
                throw std::invalid_argument(option + " needs a value");
            return argv[++i];
        };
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
        else if (option == "--planner")
            options.planner = value();
        else if (option == "--out")
            options.out_dir = value();
        else if (option == "--seed")
        {
            const double seed = parseDouble(option, value());
            if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed))
                throw std::invalid_argument("--seed expects a whole number in 0..4294967295");
            options.seed = static_cast<unsigned int>(seed);
        }
        else if (option == "--time-limit")
        {
            options.time_limit_s = parseDouble(option, value());
            if (options.time_limit_s <= 0.0)
                throw std::invalid_argument("--time-limit must be positive");
        }
        else if (option == "--planner-time-limit")
        {
            options.planner_time_limit_s = parseDouble(option, value());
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
            const std::vector<double> pose = parseList(option, value());
            if (pose.size() != 3)
                throw std::invalid_argument("--start expects X,Y,YAW");
            options.start = nbv::Pose2{pose[0], pose[1], pose[2]};
        }
        else if (option == "--thresholds")
            options.thresholds_m2 = parseList(option, value());
        else
            throw std::invalid_argument("unknown option '" + option + "' (see --help)");
    }
    return options;
}

}  // namespace nbv_apps
