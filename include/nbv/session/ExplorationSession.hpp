#pragma once

#include <map>
#include <memory>
#include <string>

#include "nbv/io/WorldLoader.hpp"
#include "nbv/report/EpisodeOutput.hpp"
#include "nbv/session/EpisodeSetup.hpp"
#include "nbv/session/OmplGoalPlanner.hpp"
#include "nbv/session/TeamPlanners.hpp"
#include "nbv/sim/Episode.hpp"

namespace nbv
{
/// One exploration episode as nbv_explore runs it: a map file with its sidecar, a planner by name, a seed, and what
/// the caller sets over the map's defaults.
struct EpisodeSpec
{
    std::string map_path;  ///< the map, in any format loadWorld() reads
    /// Cell size and height band for formats without their own (MovingAI, HouseExpo, OctoMap).
    WorldLoadOptions load;
    std::string planner{"overshoot_rrt"};  ///< a name from the planner registry
    /// OMPL parameters of the planner, by name.
    std::map<std::string, std::string> parameters;
    unsigned int seed{1};  ///< seeds the start (when drawn), the laser and the planner
    /// Start, time limit and thresholds when given; otherwise the map's.
    EpisodeOverrides episode;
    /// A .bt / .ot partial map to start from, or empty.
    std::string initial_map;
    /// The planner's wall time passes on the simulated clock (EpisodeConfig::charge_planning_time).
    bool charge_planning_time{false};
    /// Wall-time budget of one decision (s).
    double planner_time_limit_s{OmplPlannerConfig::kDefaultTimeLimit_s};
    /// What messages call a start given in `episode.start` ("--start" for the tools).
    std::string start_name{"the given start"};
};

/// Builds the episode of an EpisodeSpec the way the tools do (the world loaded, the sidecar's defaults under the
/// spec's settings, the start checked, the planner made through the OMPL adapter) and runs it.
///
/// OMPL's messages go to its log as the host sets it: the tools call ompl::msg::setLogLevel(ompl::msg::LOG_WARN)
/// first, so that the planners' informational lines and OMPL's parameter echoes stay quiet.
class ExplorationSession
{
public:
    /// Throws std::runtime_error or std::invalid_argument naming the file, option or parameter when the spec cannot
    /// be used: a map that does not load, a start inside a wall or off the map, an unknown planner or parameter.
    explicit ExplorationSession(const EpisodeSpec &spec);
    /// The same on a world the caller made or loaded already (spec.map_path and spec.load are then only the name
    /// the outputs give it).
    ExplorationSession(const EpisodeSpec &spec, WorldFile world);
    ~ExplorationSession();

    /// Runs the episode to its end, once; `progress` (optional) is called at every recorded sample. Throws
    /// std::logic_error when called again: a session is one episode (make a new one to run another).
    EpisodeResult run(const Episode::ProgressCallback &progress = {});

    /// What the session was built from.
    const EpisodeSpec &spec() const { return spec_; }
    /// The world, as loaded, with its sidecar's defaults.
    const WorldFile &world() const { return world_; }
    /// The episode's configuration: the start, time limit and thresholds it runs with.
    const EpisodeConfig &config() const { return config_; }
    /// The robot's map, as the episode left it.
    const OccupancyMap &map() const { return episode_->map(); }
    /// The planner's parameters with their values (defaults and the spec's).
    const std::map<std::string, std::string> &parameterValues() const { return planners_->front().parameterValues(); }
    /// What the episode's outputs name (writeEpisodeOutputs).
    EpisodeInfo info() const;

private:
    EpisodeSpec spec_;
    WorldFile world_;
    EpisodeConfig config_;
    std::unique_ptr<TeamPlanners> planners_;
    std::unique_ptr<Episode> episode_;
    bool ran_{false};
};

}  // namespace nbv
