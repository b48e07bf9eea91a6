#include "BenchmarkOptions.hpp"

#include "OptionParsing.hpp"

#include <stdexcept>

namespace nbv_apps
{
std::string benchmarkUsage(const std::string &default_map)
{
    return "usage: nbv_benchmark [options]\n"
           "Runs exploration episodes for every planner and map, in parallel, and writes one OMPL benchmark log per\n"
           "map (load them with ompl_benchmark_statistics).\n\n"
           "  --maps A.yaml,B.bt,...     maps (any format nbv_explore reads); default " +
           default_map +
           "\n"
           "  --planners P1,P2           planners; default overshoot_rrt,rh_nbv,rrt_frontier,nearest_frontier\n"
           "  --param PLANNER.NAME=VALUE planner parameter, repeatable\n"
           "  --trials N                 trials per planner and map; default 20\n"
           "  --time-limit S             simulated seconds per trial; default each map's time_limit_s, or 900\n"
           "  --cell-size M              cell size of MovingAI and HouseExpo maps; default the sidecar's, or 0.05\n"
           "  --slice-z MIN,MAX          height band of OctoMap worlds; default the sidecar's, or 0.2,0.5\n"
           "  --seed N                   trial k uses seed N + k; default 1\n"
           "  -j N                       parallel trials; default all cores\n"
           "  --shard K/N                run only the K-th of N slices of the trial list (K from 1)\n"
           "  --out DIR                  output directory; default results/benchmark\n"
           "  --quiet                    no progress bar\n"
           "  --help                     this text\n";
}

BenchmarkOptions parseBenchmarkOptions(int argc, char **argv, const std::string &default_map)
{
    BenchmarkOptions options;
    ArgumentCursor arguments(argc, argv);
    while (arguments.advance())
    {
        const std::string option = arguments.option();
        const auto value = [&] { return arguments.value(); };
        if (option == "--help" || option == "-h")
            options.help = true;
        else if (option == "--quiet")
            options.quiet = true;
        else if (option == "--maps")
            options.maps = splitList(value());
        else if (option == "--planners")
            options.planners = splitList(value());
        else if (option == "--trials")
            options.trials = parseCount(option, value(), 1);
        else if (option == "--seed")
            options.base_seed = parseCount(option, value(), 0);
        else if (option == "-j")
            options.jobs = parseCount(option, value(), 1);
        else if (option == "--out")
            options.out_dir = value();
        else if (option == "--time-limit")
            options.time_limit_s = parsePositive(option, value());
        else if (option == "--cell-size")
            options.load.cell_size_m = parsePositive(option, value());
        else if (option == "--slice-z")
            options.load.height_band = parseHeightBand(option, value());
        else if (option == "--shard")
        {
            const std::string text = value();
            const auto slash = text.find('/');
            if (slash == std::string::npos)
                throw std::invalid_argument("--shard expects K/N, got '" + text + "'");
            options.shard_index = parseCount(option, text.substr(0, slash), 1);
            options.shard_count = parseCount(option, text.substr(slash + 1), 1);
            if (options.shard_index > options.shard_count)
                throw std::invalid_argument("--shard K/N needs K <= N, got '" + text + "'");
        }
        else if (option == "--param")
        {
            const std::string text = value();
            const auto dot = text.find('.');
            const auto equals = text.find('=');
            if (dot == std::string::npos || equals == std::string::npos || dot > equals || dot == 0 ||
                equals == dot + 1)
                throw std::invalid_argument("--param expects PLANNER.NAME=VALUE, got '" + text + "'");
            options.parameters[text.substr(0, dot)][text.substr(dot + 1, equals - dot - 1)] = text.substr(equals + 1);
        }
        else
            throw std::invalid_argument("unknown option '" + option + "' (see --help)");
    }
    if (options.maps.empty())
        options.maps = {default_map};
    if (options.planners.empty())
        throw std::invalid_argument("--planners needs at least one planner");
    return options;
}

}  // namespace nbv_apps
