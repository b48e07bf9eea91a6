#include "nbv_ompl/planners/ExplorationTreePlanner.hpp"

namespace nbv_ompl
{
namespace
{
/// The numeric parameters, each range written only here (see ParameterRange); what a value does is said with
/// its setter in the header.
constexpr ParameterRange<double> kRangeParam{"range", 0.1, 0.1, 10.0};
constexpr ParameterRange<double> kOvershootParam{"overshoot", 0.0, 0.05, 2.0};
constexpr ParameterRange<unsigned int> kMinNodesParam{"min_nodes", 1, 1, 1000};
constexpr ParameterRange<unsigned int> kMaxIterationsParam{"max_iterations", 1, 100, 100000};

}  // namespace

ExplorationTreePlanner::ExplorationTreePlanner(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const nbv::OccupancyMap> map, const std::string &name)
  : ExplorationPlanner(si, std::move(map), name)
{
    declareParam(kRangeParam, this, &ExplorationTreePlanner::setRange, &ExplorationTreePlanner::getRange);
    declareParam(kOvershootParam, this, &ExplorationTreePlanner::setOvershoot, &ExplorationTreePlanner::getOvershoot);
    declareParam(kMinNodesParam, this, &ExplorationTreePlanner::setMinNodes, &ExplorationTreePlanner::getMinNodes);
    declareParam(kMaxIterationsParam, this, &ExplorationTreePlanner::setMaxIterations,
                 &ExplorationTreePlanner::getMaxIterations);
}

ExplorationTreePlanner::~ExplorationTreePlanner()
{
    for (ompl::base::State *state : scratch_)
        if (state != nullptr)
            si_->freeState(state);
}

ompl::base::State *ExplorationTreePlanner::scratchState(Scratch slot)
{
    ompl::base::State *&state = scratch_[static_cast<std::size_t>(slot)];
    if (state == nullptr)
        state = si_->allocState();
    return state;
}

void ExplorationTreePlanner::setRange(double range_m)
{
    kRangeParam.require(range_m);
    range_m_ = range_m;
}

void ExplorationTreePlanner::setOvershoot(double overshoot_m)
{
    kOvershootParam.require(overshoot_m);
    overshoot_m_ = overshoot_m;
}

void ExplorationTreePlanner::setMinNodes(unsigned int nodes)
{
    kMinNodesParam.require(nodes);
    min_nodes_ = nodes;
}

void ExplorationTreePlanner::setMaxIterations(unsigned int iterations)
{
    kMaxIterationsParam.require(iterations);
    max_iterations_ = iterations;
}

double ExplorationTreePlanner::positionDistance(const ompl::base::State *a, const ompl::base::State *b) const
{
    return (statePosition_.position(a) - statePosition_.position(b)).norm();
}

}  // namespace nbv_ompl
