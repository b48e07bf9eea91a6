#pragma once

#include <optional>

#include "nbv/io/WorldLoader.hpp"
#include "nbv/sim/Episode.hpp"

namespace nbv_apps
{
/// Used where neither the command line nor the map's sidecar sets a time limit.
constexpr double kDefaultTimeLimit_s = 900.0;

/// What the command line may set for an episode; anything unset comes from the map's defaults.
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

/// An episode's configuration on `world` with `seed`, the overrides applied.
nbv::EpisodeConfig episodeConfigFor(const nbv::WorldFile &world, unsigned seed, const EpisodeOverrides &overrides);

}  // namespace nbv_apps
