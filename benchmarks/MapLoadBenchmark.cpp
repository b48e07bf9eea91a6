// Times what a tool does before an episode can start, for each map given: reading the file into its ground truth
// (loadWorld, with the sidecar), drawing a start pose (chooseStartPose) and building the observable area from it;
// then, with --episode S, runs one overshoot-RRT episode of S simulated seconds and reports its speed against real
// time. Target (issue "Real environments"): well under a second for the Willow Garage map, and episodes at least
// 100x faster than real time.
//
//   map_load_benchmark [--repeat N] [--episode S] MAP...     (--help for the details)

#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "OptionParsing.hpp"
#include "nbv/io/WorldLoader.hpp"
#include "nbv/session/OmplGoalPlanner.hpp"
#include "nbv/sim/Episode.hpp"
#include "nbv/sim/StartPose.hpp"

namespace
{
using Clock = std::chrono::steady_clock;

template <typename Work>
double medianSeconds(unsigned int repeat, Work &&work)
{
    std::vector<double> seconds;
    for (unsigned int i = 0; i < repeat; ++i)
    {
        const auto start = Clock::now();
        work();
        seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    return seconds[seconds.size() / 2];
}

void measureMap(const std::string &path, unsigned int repeat, double episode_s)
{
    nbv::WorldFile file;
    const double load_s = medianSeconds(repeat, [&] { file = nbv::loadWorld(path); });
    const nbv::EpisodeConfig defaults;
    const double clearance_m = nbv::footprintOf(defaults).startClearance();
    nbv::Pose2 start;
    const double start_s = medianSeconds(repeat, [&] { start = nbv::chooseStartPose(file.world, clearance_m, 1); });
    const nbv::GridGeometry map_grid = nbv::GridGeometry::covering(
        file.world.geometry().minCorner(), file.world.geometry().maxCorner(), defaults.map_resolution_m);
    double observable_m2 = 0.0;
    const double observable_s = medianSeconds(repeat,
                                              [&]
                                              {
                                                  observable_m2 =
                                                      nbv::ObservableArea(file.world, map_grid, start.position(),
                                                                          nbv::observabilityModelFor(defaults))
                                                          .area();
                                              });
    const nbv::GridGeometry &grid = file.world.geometry();
    std::printf("%s\n  world %d x %d cells of %.3f m (%.1f x %.1f m), %.1f m^2 free, observable %.1f m^2\n",
                path.c_str(), grid.width(), grid.height(), grid.resolution(), grid.width() * grid.resolution(),
                grid.height() * grid.resolution(), file.world.freeCellCount() * grid.cellArea(), observable_m2);
    std::printf("  load %.1f ms, start pose %.1f ms, observable area %.1f ms: total %.1f ms (median of %u)\n",
                1e3 * load_s, 1e3 * start_s, 1e3 * observable_s, 1e3 * (load_s + start_s + observable_s), repeat);
    if (episode_s <= 0.0)
        return;
    nbv::EpisodeConfig config;
    config.start = start;
    config.time_limit_s = episode_s;
    nbv::OmplGoalPlanner planner(nbv::OmplPlannerConfig{
        "overshoot_rrt", {}, config.robot.radius_m, nbv::OmplPlannerConfig::kDefaultTimeLimit_s, 1, config.laser});
    nbv::Episode episode(file.world, planner, config);
    const nbv::EpisodeResult result = episode.run();
    std::printf("  episode: %.0f s simulated in %.2f s of wall time = %.0fx real time (%s, %.1f %% explored)\n",
                result.simulated_time_s, result.wall_time_s, result.simulated_time_s / result.wall_time_s,
                nbv::toString(result.outcome), 100.0 * result.coverage);
}

/// What to measure: the maps, how often, and how long an episode on each (0: none).
struct MapLoadOptions
{
    std::vector<std::string> maps;
    unsigned int repeat{5};
    double episode_s{0.0};
};

/// The options, or nothing when --help printed them; throws std::invalid_argument naming what is wrong.
std::optional<MapLoadOptions> parseMapLoadOptions(int argc, const char *const *argv)
{
    MapLoadOptions options;
    const auto app = nbv_apps::makeCommandLine(
        "map_load_benchmark",
        "Times loading each map, drawing a start pose and building the observable area (median of --repeat runs); "
        "with --episode, also runs one overshoot-RRT episode and reports its speed against real time.");
    nbv_apps::addOption(*app, "--repeat", "N", options.repeat, nbv_apps::countAtLeast(1), "timed runs per step");
    nbv_apps::addOption(*app, "--episode", "S", options.episode_s, nbv_apps::parseNonNegative,
                        "simulated seconds of the episode on each map, 0: none");
    app->add_option("MAP", options.maps, "maps, in any format nbv_explore reads")->type_name("FILE");
    if (!nbv_apps::parseOrPrintHelp(*app, argc, argv))
        return std::nullopt;
    if (options.maps.empty())
        throw std::invalid_argument("expects at least one MAP (see --help)");
    return options;
}

}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const std::optional<MapLoadOptions> options = parseMapLoadOptions(argc, argv);
        if (!options)
            return 0;
        for (const std::string &map : options->maps)
            measureMap(map, options->repeat, options->episode_s);
        return 0;
    }
    catch (const std::exception &error)
    {
        std::cerr << "map_load_benchmark: " << error.what() << "\n";
        return 1;
    }
}
