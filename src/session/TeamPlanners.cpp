#include "nbv/session/TeamPlanners.hpp"

#include <stdexcept>

#include "nbv/sim/Episode.hpp"

namespace nbv
{
TeamPlanners::TeamPlanners(const OmplPlannerConfig &config, std::size_t robots)
{
    if (robots == 0)
        throw std::invalid_argument("a team needs at least one robot");
    for (std::size_t robot = 0; robot < robots; ++robot)
    {
        OmplPlannerConfig own = config;
        own.seed = teamSeed(config.seed, robot);
        planners_.push_back(std::make_unique<OmplGoalPlanner>(own));
        pointers_.push_back(planners_.back().get());
    }
}

}  // namespace nbv
