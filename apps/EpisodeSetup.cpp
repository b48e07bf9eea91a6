#include "EpisodeSetup.hpp"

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
    return nbv::chooseStartPose(world.world, nbv::footprintOf(config).startClearance(), seed);
}

double timeLimitFor(const nbv::WorldFile &world, const std::optional<double> &time_limit_s)
{
    return time_limit_s.value_or(world.defaults.time_limit_s.value_or(kDefaultTimeLimit_s));
}

nbv::EpisodeConfig episodeConfigFor(const nbv::WorldFile &world, unsigned seed, const EpisodeOverrides &overrides)
{
    nbv::EpisodeConfig config;
    config.seed = seed;
    config.start = startPoseFor(world, config, overrides.start, seed);
    config.time_limit_s = timeLimitFor(world, overrides.time_limit_s);
    config.thresholds = overrides.thresholds.value_or(world.defaults.thresholds.value_or(nbv::CoverageThresholds{}));
    return config;
}

}  // namespace nbv_apps
