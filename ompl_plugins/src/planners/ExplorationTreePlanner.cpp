#include "nbv_ompl/planners/ExplorationTreePlanner.hpp"

namespace nbv_ompl
{
ExplorationTreePlanner::ExplorationTreePlanner(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const nbv::OccupancyMap> map, const std::string &name)
  : ExplorationPlanner(si, std::move(map), name)
{
    Planner::declareParam<double>("range", this, &ExplorationTreePlanner::setRange, &ExplorationTreePlanner::getRange,
                                  "0.1:0.1:10.");
    Planner::declareParam<double>("overshoot", this, &ExplorationTreePlanner::setOvershoot,
                                  &ExplorationTreePlanner::getOvershoot, "0.:0.05:2.");
    Planner::declareParam<unsigned int>("min_nodes", this, &ExplorationTreePlanner::setMinNodes,
                                        &ExplorationTreePlanner::getMinNodes, "1:1:1000");
    Planner::declareParam<unsigned int>("max_iterations", this, &ExplorationTreePlanner::setMaxIterations,
                                        &ExplorationTreePlanner::getMaxIterations, "1:100:100000");
}

void ExplorationTreePlanner::setRange(double range_m)
{
    requireInRange("range", range_m, 0.1, 10.0);
    range_m_ = range_m;
}

void ExplorationTreePlanner::setOvershoot(double overshoot_m)
{
    requireInRange("overshoot", overshoot_m, 0.0, 2.0);
    overshoot_m_ = overshoot_m;
}

void ExplorationTreePlanner::setMinNodes(unsigned int nodes)
{
    requireInRange("min_nodes", nodes, 1, 1000);
    min_nodes_ = nodes;
}

void ExplorationTreePlanner::setMaxIterations(unsigned int iterations)
{
    requireInRange("max_iterations", iterations, 1, 100000);
    max_iterations_ = iterations;
}

double ExplorationTreePlanner::positionDistance(const ompl::base::State *a, const ompl::base::State *b) const
{
    return (statePosition_.position(a) - statePosition_.position(b)).norm();
}

}  // namespace nbv_ompl
