#include "nbv/session/ExplorationSession.hpp"

#include <stdexcept>
#include <utility>

namespace nbv
{
namespace
{
/// Where the episode's start came from, as the message refusing it says.
std::string startOrigin(const WorldFile &world, const EpisodeSpec &spec)
{
    if (spec.episode.start)
        return spec.start_name;
    if (world.defaults.start_pose)
        return "start_pose";
    return "the start drawn from seed " + std::to_string(spec.seed);
}

}  // namespace

ExplorationSession::ExplorationSession(const EpisodeSpec &spec)
  : ExplorationSession(spec, loadWorld(spec.map_path, spec.load))
{
}

ExplorationSession::ExplorationSession(const EpisodeSpec &spec, WorldFile world)
  : spec_(spec), world_(std::move(world)), config_(episodeConfigFor(world_, spec.seed, spec.episode))
{
    requireStartOnMap(world_, config_, startOrigin(world_, spec));
    config_.charge_planning_time = spec.charge_planning_time;
    if (!spec.initial_map.empty())
        config_.initial_map = std::make_shared<OccupancyMap>(OccupancyMap::load(spec.initial_map));
    planners_ = std::make_unique<TeamPlanners>(OmplPlannerConfig{spec.planner, spec.parameters, config_.robot.radius_m,
                                                                 spec.planner_time_limit_s, spec.seed, config_.laser},
                                               config_.teammate_starts.size() + 1);
    try
    {
        episode_ = std::make_unique<Episode>(world_.world, planners_->forEpisode(), config_);
    }
    catch (const std::invalid_argument &error)
    {
        // The episode checks the initial map against its own cell size; only the session knows which file it was.
        if (spec.initial_map.empty() || std::string(error.what()).rfind("initial_map", 0) != 0)
            throw;
        throw std::invalid_argument("initial map " + spec.initial_map + ": " + error.what());
    }
}

ExplorationSession::~ExplorationSession() = default;

EpisodeResult ExplorationSession::run(const Episode::ProgressCallback &progress)
{
    if (ran_)
        throw std::logic_error("ExplorationSession::run: the episode ran already; a session runs one episode");
    ran_ = true;
    return episode_->run(progress);
}

EpisodeInfo ExplorationSession::info() const
{
    return EpisodeInfo{spec_.map_path,           spec_.planner,           spec_.seed,
                       config_.time_limit_s,     parameterValues(),       config_.exact,
                       sensingSettings(config_), config_.replan_period_s, config_.localization,
                       config_.coordination,     config_.comm_range_m};
}

}  // namespace nbv
