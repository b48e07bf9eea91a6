#include "nbv/session/EpisodeSetup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "nbv/sim/Episode.hpp"
#include "nbv/sim/StartPose.hpp"

namespace nbv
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
/// The first value given, the map's before the command line's, and where it came from.
template <typename T>
MapSetting<std::optional<T>> firstGiven(const std::optional<T> &map_value, const std::optional<T> &command_line)
{
    if (map_value)
        return {map_value, SettingSource::Sidecar};
    if (command_line)
        return {command_line, SettingSource::CommandLine};
    return {std::nullopt, SettingSource::Default};
}

/// firstGiven, or `fallback` when neither is given.
template <typename T>
MapSetting<T> firstGivenOr(const std::optional<T> &map_value, const std::optional<T> &command_line, const T &fallback)
{
    const MapSetting<std::optional<T>> given = firstGiven(map_value, command_line);
    return {given.value.value_or(fallback), given.source};
}

/// The command line's value when given, else the map's, else `fallback`: for the budget of a sweep, which whoever
/// runs it sets for all its maps.
template <typename T>
MapSetting<T> commandLineFirstOr(const std::optional<T> &map_value, const std::optional<T> &command_line,
                                 const T &fallback)
{
    if (command_line)
        return {*command_line, SettingSource::CommandLine};
    return firstGivenOr(map_value, std::optional<T>{}, fallback);
}

/// How far apart the robots of a team are set down when their starts are drawn (m).
constexpr double kTeammateSpacing_m = 1.0;

/// Throws std::runtime_error naming the map when a given start of a robot after the first leaves it touching a robot
/// before it: checked on the starts as given, so that whether they are refused does not depend on the seed's jitter.
void requireApart(const WorldFile &world, const Pose2 &first, const std::vector<Pose2> &teammates,
                  const EpisodeConfig &config)
{
    std::vector<Position> placed = {first.position()};
    for (std::size_t robot = 1; robot <= teammates.size(); ++robot)
    {
        const Position at = teammates[robot - 1].position();
        for (std::size_t other = 0; other < placed.size(); ++other)
        {
            const double apart_m = (at - placed[other]).norm();
            if (apart_m < startSpacing(config))
                throw std::runtime_error("the start of robot " + std::to_string(robot) + " (" + metres(at.x()) + ", " +
                                         metres(at.y()) + ") leaves robot " + std::to_string(robot) +
                                         " touching robot " + std::to_string(other) + " on map '" + world.path +
                                         "' (centres " + metres(apart_m) + " m apart, " + metres(startSpacing(config)) +
                                         " m needed)");
        }
        placed.push_back(at);
    }
}

}  // namespace

Pose2 startPoseFor(const WorldFile &world, const EpisodeConfig &config, const std::optional<Pose2> &start,
                   unsigned seed)
{
    if (start)
        return *start;
    if (world.defaults.start_pose)
        return *world.defaults.start_pose;
    try
    {
        return chooseStartPose(world.world, footprintOf(config).startClearance(), seed);
    }
    catch (const std::invalid_argument &error)
    {
        // The reason is the map's (too narrow everywhere, or too small): say which map.
        throw std::runtime_error("cannot start on map '" + world.path + "': " + error.what());
    }
}

double timeLimitFor(const WorldFile &world, const std::optional<double> &time_limit_s)
{
    return time_limit_s.value_or(world.defaults.time_limit_s.value_or(kDefaultEpisodeTimeLimit_s));
}

void requireStartOnMap(const WorldFile &world, const EpisodeConfig &config, const std::string &origin)
{
    const Position position = config.start.position();
    const Position low = world.world.geometry().minCorner(), high = world.world.geometry().maxCorner();
    const std::string where = origin + " (" + metres(position.x()) + ", " + metres(position.y()) + ")";
    // Compared in metres: a start far off the map would overflow the cast to a cell index.
    if (!((position.array() >= low.array()).all() && (position.array() < high.array()).all()))
        throw std::runtime_error(where + " lies outside map '" + world.path + "' (x " + metres(low.x()) + " .. " +
                                 metres(high.x()) + " m, y " + metres(low.y()) + " .. " + metres(high.y()) + " m)");
    if (world.world.diskCollides(position, config.robot.radius_m))
        throw std::runtime_error(where + " puts the robot inside or against a wall of map '" + world.path + "'");
    for (std::size_t robot = 1; robot <= config.teammate_starts.size(); ++robot)
    {
        EpisodeConfig teammate = config;
        teammate.start = config.teammate_starts[robot - 1];
        teammate.teammate_starts.clear();
        requireStartOnMap(world, teammate, "the start of robot " + std::to_string(robot));
    }
    requireApart(world, config.start, config.teammate_starts, config);
}

Pose2 jitteredStart(const World &world, const Pose2 &nominal, const EpisodeConfig &config, unsigned seed,
                    const std::vector<Position> &keep_clear_of)
{
    const GridGeometry &grid = world.geometry();
    const auto has_room = [&](const Pose2 &start)
    { return grid.containsPoint(start.position()) && !world.diskCollides(start.position(), config.robot.radius_m); };
    const auto keeps_clear = [&](const Pose2 &start)
    {
        return std::all_of(keep_clear_of.begin(), keep_clear_of.end(),
                           [&](const Position &other)
                           { return (start.position() - other).norm() >= startSpacing(config); });
    };
    // A start without room stays as it is, for requireStartOnMap() to refuse with the coordinates it was given.
    if (!has_room(nominal) || (!(config.start_jitter_m > 0.0) && !(config.start_jitter_yaw_rad > 0.0)))
        return nominal;
    std::mt19937 rng(seed * 2246822519u + 3266489917u);  // a stream apart from the laser's and the slip's
    const auto offset = [&](double std) { return std > 0.0 ? std::normal_distribution<double>(0.0, std)(rng) : 0.0; };
    for (int draw = 0; draw < 32; ++draw)
    {
        const double dx = offset(config.start_jitter_m), dy = offset(config.start_jitter_m);
        const Pose2 start{nominal.x_m + dx, nominal.y_m + dy,
                          wrapAngle(nominal.yaw_rad + offset(config.start_jitter_yaw_rad))};
        if (has_room(start) && keeps_clear(start))
            return start;
    }
    return nominal;
}

EpisodeConfig episodeConfigFor(const WorldFile &world, unsigned seed, const EpisodeOverrides &overrides)
{
    EpisodeConfig config;
    config.seed = seed;
    config.exact = overrides.exact;
    config.replan_period_s = overrides.replan_period_s;
    config.localization = overrides.localization;
    config.coordination = overrides.coordination;
    config.comm_range_m = overrides.comm_range_m;
    episodeMapBounds(world.world, config.map_resolution_m);  // refuse an oversized map before the start search
    config.start = startPoseFor(world, config, overrides.start, seed);
    if (!config.exact && (overrides.start || world.defaults.start_pose))
        config.start = jitteredStart(world.world, config.start, config, seed);
    config.teammate_starts = teammateStartsFor(world, config, overrides, seed);
    config.time_limit_s = timeLimitFor(world, overrides.time_limit_s);
    config.thresholds = overrides.thresholds.value_or(world.defaults.thresholds.value_or(CoverageThresholds{}));
    return config;
}

std::vector<Pose2> teammateStartsFor(const WorldFile &world, const EpisodeConfig &config,
                                     const EpisodeOverrides &overrides, unsigned seed)
{
    const std::size_t teammates = overrides.robots > 0 ? overrides.robots - 1 : 0;
    // The map's start_poses go with its start_pose: for a start given or drawn, the teammates are given or drawn.
    static const std::vector<Pose2> kNone;
    const std::vector<Pose2> &given =
        overrides.start ? overrides.teammate_starts : (world.defaults.start_pose ? world.defaults.start_poses : kNone);
    if (overrides.start && given.size() > teammates)
        throw std::invalid_argument(std::to_string(given.size() + 1) + " starts are given for a team of " +
                                    std::to_string(teammates + 1) + (teammates == 0 ? " robot" : " robots") +
                                    " (one start per robot at most)");
    std::vector<Pose2> starts;
    if (!given.empty())
        requireApart(world, overrides.start ? *overrides.start : *world.defaults.start_pose, given, config);
    std::vector<Position> placed = {config.start.position()};  // a jittered start keeps clear of those before it
    for (std::size_t robot = 1; robot <= std::min(teammates, given.size()); ++robot)
    {
        starts.push_back(config.exact
                             ? given[robot - 1]
                             : jitteredStart(world.world, given[robot - 1], config, teamSeed(seed, robot), placed));
        placed.push_back(starts.back().position());
    }
    // A first start without room is for requireStartOnMap() to refuse as given, not for a search around it.
    if (starts.size() == teammates || world.world.diskCollides(config.start.position(), config.robot.radius_m))
        return starts;
    std::vector<Position> taken;
    taken.reserve(starts.size());
    for (const Pose2 &start : starts)
        taken.push_back(start.position());
    try
    {
        for (const Pose2 &drawn : teammateStartPoses(world.world, config.start, teammates - starts.size(),
                                                     footprintOf(config).startClearance(), kTeammateSpacing_m, taken))
            starts.push_back(drawn);
    }
    catch (const std::invalid_argument &error)
    {
        throw std::runtime_error("cannot start a team of " + std::to_string(teammates + 1) + " on map '" + world.path +
                                 "': " + error.what());
    }
    return starts;
}

const char *toString(SettingSource source)
{
    // In the order of the enumerators.
    static const char *const kNames[] = {"sidecar", "command line", "default"};
    return kNames[static_cast<int>(source)];
}

EpisodeOverrides MapEpisodeSettings::asOverrides() const
{
    // The map's own start is left to episodeConfigFor, which takes it with the map's start_poses for the team.
    const bool given = start.source == SettingSource::CommandLine;
    return EpisodeOverrides{given ? start.value : std::nullopt,
                            time_limit_s.value,
                            thresholds.value,
                            exact,
                            replan_period_s,
                            localization,
                            robots,
                            coordination,
                            comm_range_m,
                            given ? teammate_starts : std::vector<Pose2>{}};
}

MapEpisodeSettings resolveMapSettings(const MapDefaults &map, const EpisodeOverrides &command_line)
{
    return MapEpisodeSettings{
        firstGiven(map.start_pose, command_line.start),
        commandLineFirstOr(map.time_limit_s, command_line.time_limit_s, kDefaultEpisodeTimeLimit_s),
        firstGivenOr(map.thresholds, command_line.thresholds, CoverageThresholds{}),
        command_line.exact,
        command_line.replan_period_s,
        command_line.localization,
        command_line.robots,
        command_line.coordination,
        command_line.comm_range_m,
        command_line.teammate_starts,
    };
}

}  // namespace nbv
