#include "BenchmarkOptions.hpp"

#include "OptionParsing.hpp"

#include <limits>
#include <stdexcept>

namespace nbv_apps
{
namespace
{
/// `K/N` with 1 <= K <= N.
std::pair<unsigned int, unsigned int> parseShard(const std::string &option, const std::string &text)
{
    const auto slash = text.find('/');
    if (slash == std::string::npos)
        throw std::invalid_argument(option + " expects K/N, got '" + text + "'");
    const unsigned int index = parseCount(option, text.substr(0, slash), 1);
    const unsigned int count = parseCount(option, text.substr(slash + 1), 1);
    if (index > count)
        throw std::invalid_argument(option + " K/N needs K <= N, got '" + text + "'");
    return {index, count};
}

/// `PLANNER.NAME=VALUE` into `parameters`.
void addParameter(const std::string &text, std::map<std::string, std::map<std::string, std::string>> &parameters)
{
    const auto dot = text.find('.');
    const auto equals = text.find('=');
    if (dot == std::string::npos || equals == std::string::npos || dot > equals || dot == 0 || equals == dot + 1)
        throw std::invalid_argument("--param expects PLANNER.NAME=VALUE, got '" + text + "'");
    parameters[text.substr(0, dot)][text.substr(dot + 1, equals - dot - 1)] = text.substr(equals + 1);
}

/// A comma-separated list that names at least one item (`--maps ""` is a mistake, not "the default").
std::vector<std::string> parseList(const std::string &option, const std::string &text)
{
    std::vector<std::string> items = splitList(text);
    if (items.empty())
        throw std::invalid_argument(option + " expects A,B,... with at least one item, got '" + text + "'");
    return items;
}

/// The options of nbv_benchmark, written into `options`; their defaults are the values `options` holds.
std::unique_ptr<CLI::App> benchmarkCommandLine(BenchmarkOptions &options, const std::string &default_map)
{
    auto app = makeCommandLine("nbv_benchmark",
                               "Runs exploration episodes for every planner and map, in parallel, and writes one OMPL "
                               "benchmark log per map (load them with ompl_benchmark_statistics).");
    addOption(*app, "--maps", "A.yaml,B.bt,...", options.maps, parseList,
              "maps (any format nbv_explore reads); default " + default_map);
    addOption(*app, "--planners", "P1,P2,...", options.planners, parseList, "planners");
    addRepeatableOption(
        *app, "--param", "PLANNER.NAME=VALUE",
        [&options](const std::string &text) { addParameter(text, options.parameters); },
        "planner parameter, repeatable");
    addOption(*app, "--trials", "N", options.trials, countAtLeast(1), "trials per planner and map");
    addEpisodeOptions(
        *app, options.episode,
        {" of maps without a start_pose of their own, checked on each; default one drawn from each trial's seed",
         " per trial on every map, over a map's own time_limit_s; default the map's, or 900",
         ", for maps without thresholds of their own; default 50%,70%,90%"});
    addOption(*app, "--cell-size", "M", options.load.cell_size_m, parsePositive,
              "cell size (m) of MovingAI and HouseExpo maps; default the sidecar's, or 0.05");
    addOption(*app, "--slice-z", "MIN,MAX", options.load.height_band, parseHeightBand,
              "height band (m) of OctoMap worlds; default the sidecar's, or 0.2,0.5");
    addOption(*app, "--seed", "N", options.base_seed, countAtLeast(0), "trial k uses seed N + k");
    addOption(*app, "-j", "N", options.jobs, countAtLeast(0), "parallel trials, 0: one per core");
    app->add_option_function<std::string>(
           "--shard",
           [&options](const std::string &text)
           { std::tie(options.shard_index, options.shard_count) = parseShard("--shard", text); },
           "run only the K-th of N slices of the trial list (K from 1)")
        ->type_name("K/N")
        ->default_str(std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count));
    app->add_option("--out", options.out_dir, "output directory")->type_name("DIR")->capture_default_str();
    app->add_flag("--keep-going", options.keep_going,
                  "skip a map that fails to load or whose start is refused, run the rest, and exit with " +
                      std::to_string(kExitMapsSkipped));
    app->add_flag("--resume", options.resume,
                  "go on with the unfinished sweep whose journal is in --out (sweep.journal, or "
                  "sweep.shardK-of-N.journal): run only the trials it lacks, with the same options; without a "
                  "journal, start the sweep");
    app->add_flag("--overwrite", options.overwrite,
                  "start the sweep again, dropping the journal of an unfinished one in --out");
    app->add_flag("--quiet", options.quiet, "no progress bar");
    app->add_flag_callback(
        "--no-reference", [&options] { options.reference = false; },
        "skip the full-knowledge reference route of each trial's start (a few seconds per start on a large map) and "
        "its log columns");
    app->footer(
        "A map's own start_pose and thresholds (its sidecar X.exploration.yaml, or a map_server YAML's own keys) win "
        "over --start and --thresholds, which apply to every other map; --time-limit, the sweep's budget, holds for "
        "every map.\n"
        "Exit status: 0 when every trial ran, 1 on bad input, a map that cannot be used (named, with the "
        "reason) or a failed trial, " +
        std::to_string(kExitMapsSkipped) +
        " when --keep-going skipped maps and the rest ran, 128 + the signal when SIGINT, SIGTERM or SIGHUP stopped "
        "the sweep (its logs hold the trials that finished; --resume runs the rest).");
    return app;
}

}  // namespace

std::string benchmarkUsage(const std::string &default_map)
{
    BenchmarkOptions options;
    return benchmarkCommandLine(options, default_map)->help();
}

BenchmarkOptions parseBenchmarkOptions(int argc, const char *const *argv, const std::string &default_map)
{
    BenchmarkOptions options;
    options.help =
        parseCommandLine(*benchmarkCommandLine(options, default_map), argc, argv) == CommandLineRequest::Help;
    if (options.help)
        return options;
    if (options.maps.empty())
        options.maps = {default_map};
    requireTeamOptionsFit(options.episode);
    if (options.resume && options.overwrite)
        throw std::invalid_argument("--resume and --overwrite: give one (go on with the sweep, or start it again)");
    // Trial k runs seed N + k: the last one must still be a seed, not wrap around to 0.
    if (options.base_seed > std::numeric_limits<unsigned int>::max() - (options.trials - 1))
        throw std::invalid_argument("--seed " + std::to_string(options.base_seed) + " with --trials " +
                                    std::to_string(options.trials) + " runs past the largest seed, " +
                                    std::to_string(std::numeric_limits<unsigned int>::max()));
    return options;
}

}  // namespace nbv_apps
