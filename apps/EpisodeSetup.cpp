#include "EpisodeSetup.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "nbv/sim/Episode.hpp"
#include "nbv/sim/StartPose.hpp"

namespace nbv_apps
{
namespace
{
/// "1.25", or "1e+300" for a number too long to print in full.
std::string metres(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, std::abs(value) < 1e9 ? "%.2f" : "%.3g", value);
    return text;
}
}  // namespace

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
    const nbv::Position position = config.start.position();
    const nbv::Position low = world.world.geometry().minCorner(), high = world.world.geometry().maxCorner();
    const std::string where = origin + " (" + metres(position.x()) + ", " + metres(position.y()) + ")";
    // Compared in metres: a start far off the map would overflow the cast to a cell index.
    if (!((position.array() >= low.array()).all() && (position.array() < high.array()).all()))
        throw std::runtime_error(where + " lies outside map '" + world.path + "' (x " + metres(low.x()) + " .. " +
                                 metres(high.x()) + " m, y " + metres(low.y()) + " .. " + metres(high.y()) + " m)");
    if (world.world.diskCollides(position, config.robot.radius_m))
        throw std::runtime_error(where + " puts the robot inside or against a wall of map '" + world.path + "'");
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
