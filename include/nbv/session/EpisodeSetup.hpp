#pragma once

#include <optional>
#include <string>

#include "nbv/io/MapDefaults.hpp"
#include "nbv/io/WorldLoader.hpp"
#include "nbv/sim/Episode.hpp"

namespace nbv
{
/// Used where neither the command line nor the map's sidecar sets a time limit.
constexpr double kDefaultEpisodeTimeLimit_s = 900.0;

/// What the command line may set for an episode; anything unset comes from the map's defaults. (nbv_explore's values
/// win over the map's; nbv_benchmark's start and thresholds apply to the maps without their own, its time limit to
/// every map, see resolveMapSettings.)
struct EpisodeOverrides
{
    std::optional<Pose2> start;                    ///< the robot's start pose
    std::optional<double> time_limit_s;            ///< simulated seconds
    std::optional<CoverageThresholds> thresholds;  ///< the coverage levels whose metrics are recorded
    /// Exact sensing and motion from the exact start (EpisodeConfig::exact), instead of the realistic default.
    bool exact{false};
    /// Decisions on the move at this period (EpisodeConfig::replan_period_s); 0 asks at the goal only.
    double replan_period_s{0.0};
    /// Where the robot believes it is (EpisodeConfig::localization).
    LocalizationMode localization{LocalizationMode::Exact};
    /// The robots of the team (1: one robot).
    std::size_t robots{1};
    /// How the robots of a team share the work (EpisodeConfig::coordination).
    TeamCoordination coordination{TeamCoordination::ReduceUtility};
    /// How far the robots of a team talk (EpisodeConfig::comm_range_m); 0: one shared map.
    double comm_range_m{0.0};
    /// The starts of robots 1, 2, ... when given with `start` (the command line's --start given more than once); the
    /// others' are the map's `start_poses` when the first start is the map's, else drawn (teammateStartsFor).
    std::vector<Pose2> teammate_starts;
};

/// The start pose: the override, else the map's `start_pose`, else one drawn from the seed
/// (chooseStartPose with the footprint's start clearance).
Pose2 startPoseFor(const WorldFile &world, const EpisodeConfig &config, const std::optional<Pose2> &start,
                   unsigned seed);
double timeLimitFor(const WorldFile &world, const std::optional<double> &time_limit_s);

/// Throws std::runtime_error naming the map when `config.start`, or a teammate's start, lies outside `world`, puts
/// the robot inside or against a wall, or leaves it touching a robot before it (startSpacing); `origin` says where the
/// first start came from ("--start", "start_pose"), for the message.
void requireStartOnMap(const WorldFile &world, const EpisodeConfig &config, const std::string &origin);

/// A start near `nominal` for `seed`: offsets drawn from Gaussians of config.start_jitter_m and
/// config.start_jitter_yaw_rad, the first of 32 draws with room for the robot, at least startSpacing() from each of
/// `keep_clear_of` (`nominal` if none has, or if `nominal` itself has none: requireStartOnMap() then refuses it as
/// given).
Pose2 jitteredStart(const World &world, const Pose2 &nominal, const EpisodeConfig &config, unsigned seed,
                    const std::vector<Position> &keep_clear_of = {});

/// An episode's configuration on `world` with `seed`, the overrides applied. Unless `overrides.exact`, a start that
/// is given (by the overrides or the map) is jittered for the seed (jitteredStart), as a trial would start a little
/// elsewhere each time; a start drawn from the seed is random already.
EpisodeConfig episodeConfigFor(const WorldFile &world, unsigned seed, const EpisodeOverrides &overrides);
/// The starts of robots 1 .. overrides.robots - 1 of a team whose first robot starts at `config.start`: the given ones
/// (`overrides.teammate_starts` with a start of the overrides, else the map's `start_poses`), jittered like the first
/// unless exact, then as many as are missing drawn near the first (teammateStartPoses, 1 m apart). Throws
/// std::invalid_argument when more are given than the team has robots, or the region has no room.
std::vector<Pose2> teammateStartsFor(const WorldFile &world, const EpisodeConfig &config,
                                     const EpisodeOverrides &overrides, unsigned seed);

/// Where one map's episode setting came from.
enum class SettingSource
{
    Sidecar,      ///< the map's own: its sidecar, or a map_server YAML's own keys
    CommandLine,  ///< --start, --time-limit or --thresholds
    Default       ///< the tool's: 900 s, 50 %,70 %,90 %, a start drawn from each trial's seed
};
/// "sidecar", "command line" or "default".
const char *toString(SettingSource source);

/// A map's value of one setting and where it came from.
template <typename T>
struct MapSetting
{
    T value;               ///< the value the trials use
    SettingSource source;  ///< where it came from
};

/// The start, time limit and thresholds of one map's trials.
struct MapEpisodeSettings
{
    MapSetting<std::optional<Pose2>> start;     ///< unset: drawn from each trial's seed
    MapSetting<double> time_limit_s;            ///< simulated seconds per trial
    MapSetting<CoverageThresholds> thresholds;  ///< the coverage levels whose metrics are recorded
    bool exact{false};                          ///< exact sensing and motion (the command line's)
    double replan_period_s{0.0};                ///< decisions on the move (the command line's); 0: at the goal
    LocalizationMode localization{LocalizationMode::Exact};          ///< the robot's localization (the command line's)
    std::size_t robots{1};                                           ///< the robots of the team (the command line's)
    TeamCoordination coordination{TeamCoordination::ReduceUtility};  ///< how they share the work (the command line's)
    double comm_range_m{0.0};  ///< how far they talk (the command line's); 0: one shared map
    /// The command line's starts of the robots after the first (used when `start` is the command line's).
    std::vector<Pose2> teammate_starts;

    /// The settings in the form episodeConfigFor takes.
    EpisodeOverrides asOverrides() const;
};

/// nbv_benchmark's rule. For the start and the thresholds, which describe a map, the map's own value wins, so that a
/// sweep over the bundled maps keeps their curated values; the command line's applies to every map without one; the
/// default to the rest. The time limit is the sweep's budget: the command line's, if given, holds for every map.
MapEpisodeSettings resolveMapSettings(const MapDefaults &map, const EpisodeOverrides &command_line);

}  // namespace nbv
