#include "EpisodeSetup.hpp"

#include <cstdio>
#include <stdexcept>

#include "nbv/sim/Episode.hpp"
#include "nbv/sim/StartPose.hpp"

namespace nbv_apps
{
nbv::Pose2 startPoseFor(const nbv::WorldFile &world, const nbv::EpisodeConfig &config,
                        const std::optional<nbv::Pose2> &start, unsigned seed)
{
    if (start)
        return *start;
    if (world.defaults.start_pose)
        return *world.defaults.start_pose;
    try
    {
        return nbv::chooseStartPose(world.world, nbv::footprintOf(config).startClearance(), seed);
    }
    catch (const std::invalid_argument &error)
    {
        // The reason is the map's (too narrow everywhere, or too small): say which map.
        throw std::runtime_error("cannot start on map '" + world.path + "': " + error.what());
    }
}

double timeLimitFor(const nbv::WorldFile &world, const std::optional<double> &time_limit_s)
{
    return time_limit_s.value_or(world.defaults.time_limit_s.value_or(kDefaultTimeLimit_s));
}

void requireStartOnMap(const nbv::WorldFile &world, const nbv::EpisodeConfig &config, const std::string &origin)
{
    const nbv::GridGeometry &grid = world.world.geometry();
    const nbv::Position position = config.start.position();
    char where[96];
    std::snprintf(where, sizeof where, "(%.2f, %.2f)", position.x(), position.y());
    if (!grid.containsPoint(position))
    {
        char extent[160];
        std::snprintf(extent, sizeof extent, "x %.2f .. %.2f m, y %.2f .. %.2f m", grid.minCorner().x(),
                      grid.maxCorner().x(), grid.minCorner().y(), grid.maxCorner().y());
        throw std::runtime_error(origin + " " + where + " lies outside map '" + world.path + "' (" + extent + ")");
    }
    if (world.world.diskCollides(position, config.robot.radius_m))
        throw std::runtime_error(origin + " " + where + " puts the robot inside or against a wall of map '" +
                                 world.path + "'");
}

nbv::EpisodeConfig episodeConfigFor(const nbv::WorldFile &world, unsigned seed, const EpisodeOverrides &overrides)
{
    nbv::EpisodeConfig config;
    config.seed = seed;
    nbv::episodeMapBounds(world.world, config.map_resolution_m);  // refuse an oversized map before the start search
    config.start = startPoseFor(world, config, overrides.start, seed);
    config.time_limit_s = timeLimitFor(world, overrides.time_limit_s);
    config.thresholds = overrides.thresholds.value_or(world.defaults.thresholds.value_or(nbv::CoverageThresholds{}));
    return config;
}

}  // namespace nbv_apps
