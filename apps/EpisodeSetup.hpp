#pragma once

#include <optional>
#include <string>

#include "nbv/io/WorldLoader.hpp"
#include "nbv/sim/Episode.hpp"

namespace nbv_apps
{
/// Used where neither the command line nor the map's sidecar sets a time limit.
constexpr double kDefaultTimeLimit_s = 900.0;

/// What the command line may set for an episode; anything unset comes from the map's defaults. (nbv_explore's values
/// win over the map's; nbv_benchmark's start and thresholds apply to the maps without their own, its time limit to
/// every map, see resolveMapSettings.)
struct EpisodeOverrides
{
    std::optional<nbv::Pose2> start;
    std::optional<double> time_limit_s;
    std::optional<nbv::CoverageThresholds> thresholds;
};

/// The start pose: the override, else the map's `start_pose`, else one drawn from the seed
/// (nbv::chooseStartPose with the footprint's start clearance).
nbv::Pose2 startPoseFor(const nbv::WorldFile &world, const nbv::EpisodeConfig &config,
                        const std::optional<nbv::Pose2> &start, unsigned seed);
double timeLimitFor(const nbv::WorldFile &world, const std::optional<double> &time_limit_s);

/// Throws std::runtime_error naming the map when `config.start` lies outside `world` or puts the robot inside or
/// against a wall; `origin` says where the start came from ("--start", "start_pose"), for the message.
void requireStartOnMap(const nbv::WorldFile &world, const nbv::EpisodeConfig &config, const std::string &origin);

/// An episode's configuration on `world` with `seed`, the overrides applied.
nbv::EpisodeConfig episodeConfigFor(const nbv::WorldFile &world, unsigned seed, const EpisodeOverrides &overrides);

}  // namespace nbv_apps
