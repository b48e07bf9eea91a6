#include "EpisodeSetup.hpp"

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
