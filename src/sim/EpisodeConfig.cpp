#include "nbv/sim/EpisodeConfig.hpp"

#include <stdexcept>

#include "nbv/sim/Episode.hpp"

namespace nbv
{
const char *toString(EpisodeOutcome outcome)
{
    switch (outcome)
    {
        case EpisodeOutcome::TimeLimit:
            return "time_limit";
        case EpisodeOutcome::ExplorationComplete:
            return "exploration_complete";
        case EpisodeOutcome::Collision:
            return "collision";
        case EpisodeOutcome::PlannerGaveUp:
            return "planner_gave_up";
    }
    return "unknown";
}

const char *toString(TeamCoordination coordination)
{
    switch (coordination)
    {
        case TeamCoordination::None:
            return "none";
        case TeamCoordination::ReduceUtility:
            return "reduce_utility";
        case TeamCoordination::Assignment:
            return "assignment";
    }
    return "unknown";
}

TeamCoordination teamCoordinationNamed(const std::string &name)
{
    for (TeamCoordination coordination :
         {TeamCoordination::None, TeamCoordination::ReduceUtility, TeamCoordination::Assignment})
        if (name == toString(coordination))
            return coordination;
    throw std::invalid_argument("unknown team coordination '" + name + "' (none, reduce_utility, assignment)");
}

double startSpacing(const EpisodeConfig &config)
{
    return 2.0 * config.robot.radius_m + config.traffic.stop_margin_m;
}

LaserConfig laserInEffect(const EpisodeConfig &config)
{
    return config.exact ? config.laser.exact() : config.laser;
}

MotionNoise motionNoiseInEffect(const EpisodeConfig &config)
{
    return config.exact ? MotionNoise{} : config.motion_noise;
}

std::vector<std::pair<std::string, double>> sensingSettings(const EpisodeConfig &config)
{
    const LaserConfig laser = laserInEffect(config);
    const MotionNoise motion = motionNoiseInEffect(config);
    const double jitter_m = config.exact ? 0.0 : config.start_jitter_m;
    const double jitter_rad = config.exact ? 0.0 : config.start_jitter_yaw_rad;
    return {{"range_noise_std_m", laser.range_noise_std_m},
            {"range_min_m", laser.range_min_m},
            {"dropout_probability", laser.dropout_probability},
            {"grazing_incidence_rad", laser.grazing_incidence_rad},
            {"grazing_dropout_probability", laser.grazing_dropout_probability},
            {"linear_slip_std", motion.linear_slip_std},
            {"angular_slip_std", motion.angular_slip_std},
            {"start_jitter_m", jitter_m},
            {"start_jitter_yaw_rad", jitter_rad}};
}

}  // namespace nbv
