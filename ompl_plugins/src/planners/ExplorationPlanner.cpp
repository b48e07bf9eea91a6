#include "nbv_ompl/planners/ExplorationPlanner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <stdexcept>

#include "nbv_ompl/base/FrontierGoal.hpp"

namespace nbv_ompl
{
ExplorationPlanner::ExplorationPlanner(const ompl::base::SpaceInformationPtr &si,
                                       std::shared_ptr<const nbv::OccupancyMap> map, const std::string &name)
  : ompl::base::Planner(si, name), map_(std::move(map)), statePosition_(si->getStateSpace())
{
    if (!map_)
        throw std::invalid_argument(name + ": the map must not be null");
}

ompl::base::GoalPtr ExplorationPlanner::prepareQuery()
{
    if (pdef_ && !pdef_->getGoal())
        pdef_->setGoal(std::make_shared<FrontierGoal>(si_, map_));
    checkValidity();
    return pdef_->getGoal();
}

}  // namespace nbv_ompl
