// nbv_reference_route: the full-knowledge reference route of a map, the yardstick for exploration (see
// nbv/sim/ReferenceRoute.hpp): its length and time to 90 % and 99 % of the observable area, and its pictures.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "OptionParsing.hpp"
#include "nbv/io/WorldLoader.hpp"
#include "nbv/report/ReferenceRouteOutput.hpp"
#include "nbv/session/BundledMaps.hpp"
#include "nbv/session/EpisodeSetup.hpp"
#include "nbv/sim/ReferenceRoute.hpp"

namespace
{
struct ReferenceOptions
{
    std::string map_path;
    std::optional<nbv::Pose2> start;
    unsigned int seed{1};
    nbv::WorldLoadOptions load;
    std::string out_dir;
    bool json{false};
    bool exact{false};
};

int run(const ReferenceOptions &options)
{
    const nbv::WorldFile world = nbv::loadWorld(options.map_path, options.load);
    nbv::EpisodeOverrides overrides;
    overrides.start = options.start;
    overrides.exact = options.exact;
    const nbv::EpisodeConfig config = nbv::episodeConfigFor(world, options.seed, overrides);
    nbv::requireStartOnMap(world, config, options.start ? "--start" : "the map's start");
    const auto begin = std::chrono::steady_clock::now();
    const nbv::ReferenceRoutes reference =
        nbv::computeReferenceRoutes(world.world, config.start, nbv::referenceRouteConfigFor(config));
    const double computation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const std::string json = nbv::referenceRoutesJson(options.map_path, config.start, reference, computation_s);
    if (!options.out_dir.empty())
    {
        nbv_apps::requireWritableDirectory("--out", options.out_dir);
        nbv::writeReferenceRouteOutputs(options.out_dir, world.world,
                                        std::filesystem::path(options.map_path).stem().string(), json, reference);
    }
    if (options.json)
    {
        std::cout << json << "\n";
        return 0;
    }
    std::printf("%s from (%.2f, %.2f, %.2f): observable area %.1f m^2, computed in %.2f s\n", options.map_path.c_str(),
                config.start.x_m, config.start.y_m, config.start.yaw_rad, reference.observable_area_m2, computation_s);
    for (const nbv::ReferenceRoute &route : reference.routes)
        std::printf(
            "  %g %%: %s after %.1f m and %.1f s; the route to its last viewpoint %.1f m, %.1f s (%.1f s "
            "driving, %.1f s turning), %zu viewpoints, %s, %s\n",
            route.share * 100.0, route.reached ? "seen" : "NOT seen", route.path_length_to_share_m,
            route.time_to_share_s, route.path_length_m, route.time(), route.drive_time_s, route.turn_time_s,
            route.viewpoints.size(), route.next_best_view ? "next best view" : "tour",
            route.looks_around ? "looking around" : "stopping");
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    try
    {
        ReferenceOptions options;
        options.map_path = nbv::defaultMapPath();
        auto app = nbv_apps::makeCommandLine(
            "nbv_reference_route",
            "The route a robot with the ground-truth map would drive to see 90 % and 99 % of the observable area: an "
            "upper bound on the optimum, not the optimum.");
        nbv_apps::addOption(
            *app, "--map", "FILE", options.map_path, [](const std::string &, const std::string &text) { return text; },
            "map (any format)");
        nbv_apps::addOption(*app, "--start", "X,Y,YAW", options.start, nbv_apps::parsePose,
                            "start pose (m, m, rad); default the map's start_pose, or one drawn from --seed");
        nbv_apps::addOption(*app, "--seed", "N", options.seed, nbv_apps::countAtLeast(0),
                            "seed of a drawn start, as nbv_explore draws it");
        nbv_apps::addOption(*app, "--cell-size", "M", options.load.cell_size_m, nbv_apps::parsePositive,
                            "cell size (m) of MovingAI and HouseExpo maps; default the sidecar's, or 0.05");
        nbv_apps::addOption(*app, "--slice-z", "MIN,MAX", options.load.height_band, nbv_apps::parseHeightBand,
                            "height band (m) of OctoMap worlds; default the sidecar's, or 0.2,0.5");
        app->add_option("--out", options.out_dir, "write reference.json and route_90.png, route_99.png here")
            ->type_name("DIR");
        app->add_flag("--json", options.json, "print the result as one JSON object");
        app->add_flag("--exact", options.exact,
                      "the exact laser, and the start as given instead of moved a little for the seed (as "
                      "nbv_explore --exact)");
        if (!nbv_apps::parseOrPrintHelp(*app, argc, argv))
            return 0;
        return run(options);
    }
    catch (const std::exception &error)
    {
        std::cerr << "nbv_reference_route: " << error.what() << "\n";
        return 1;
    }
}
