#include "EpisodeChecks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

namespace nbv
{
namespace
{
std::string describe(const Pose2 &pose)
{
    char text[64];
    std::snprintf(text, sizeof text, "(%.2f, %.2f)", pose.x_m, pose.y_m);
    return text;
}
}  // namespace

std::optional<World> worldUnderTheMap(const World &world, const EpisodeConfig &config)
{
    if (config.exact || !(config.map_resolution_m > 0.0) || !std::isfinite(config.map_resolution_m))
        return std::nullopt;  // a bad cell size is refused with its name by the constructor
    std::mt19937 rng(config.seed * 3266489917u + 668265263u);  // a stream apart from the laser's, slip's and start's
    std::uniform_real_distribution<double> fraction(0.0, 1.0);
    for (int draw = 0; draw < 8; ++draw)
    {
        const double dx = fraction(rng), dy = fraction(rng);
        World moved = world.translated(config.map_resolution_m * Position(dx, dy));
        const auto clear = [&](const Pose2 &start)
        { return !moved.diskCollides(start.position(), config.robot.radius_m); };
        if (clear(config.start) && std::all_of(config.teammate_starts.begin(), config.teammate_starts.end(), clear))
            return moved;
    }
    return std::nullopt;
}

void requireTeam(const std::vector<GoalPlanner *> &planners, const EpisodeConfig &config)
{
    if (planners.size() != config.teammate_starts.size() + 1)
        throw std::invalid_argument("a team of " + std::to_string(planners.size()) + " planners for " +
                                    std::to_string(config.teammate_starts.size() + 1) +
                                    " robots (the start and teammate_starts): one planner per robot");
    if (planners.size() > kMaxTeamSize)
        throw std::invalid_argument("a team of " + std::to_string(planners.size()) + " robots: at most " +
                                    std::to_string(kMaxTeamSize));
    for (std::size_t robot = 0; robot < planners.size(); ++robot)
    {
        if (planners[robot] == nullptr)
            throw std::invalid_argument("robot " + std::to_string(robot) + " has no planner");
        for (std::size_t other = 0; other < robot; ++other)
            if (planners[other] == planners[robot])
                throw std::invalid_argument("robots " + std::to_string(other) + " and " + std::to_string(robot) +
                                            " share one planner: each robot needs its own (it keeps per-robot state)");
    }
}

void requireStarts(const World &world, const EpisodeConfig &config)
{
    std::vector<Pose2> starts{config.start};
    starts.insert(starts.end(), config.teammate_starts.begin(), config.teammate_starts.end());
    const double radius_m = config.robot.radius_m;
    for (std::size_t robot = 0; robot < starts.size(); ++robot)
    {
        const std::string name = robot == 0 ? "start pose " : "start pose of robot " + std::to_string(robot) + " ";
        if (!std::isfinite(starts[robot].x_m) || !std::isfinite(starts[robot].y_m) ||
            !std::isfinite(starts[robot].yaw_rad))
            throw std::invalid_argument(name + "is not a finite pose");
        if (world.diskCollides(starts[robot].position(), radius_m))
            throw std::invalid_argument(name + describe(starts[robot]) + " puts the robot inside or against a wall");
        const double needed_m = startSpacing(config);
        for (std::size_t other = 0; other < robot; ++other)
        {
            const double apart_m = (starts[robot].position() - starts[other].position()).norm();
            if (apart_m < needed_m)
            {
                char distances[96];
                std::snprintf(distances, sizeof distances, " (centres %.2f m apart, %.2f m needed)", apart_m, needed_m);
                throw std::invalid_argument(name + describe(starts[robot]) + " leaves robot " + std::to_string(robot) +
                                            " touching robot " + std::to_string(other) + distances);
            }
        }
    }
}

}  // namespace nbv
