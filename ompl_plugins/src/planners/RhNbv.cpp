#include "nbv_ompl/planners/RhNbv.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <cmath>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// The numeric parameters, each range written only here (see ParameterRange); what a value does is said with
/// its setter in the header.
constexpr ParameterRange<double> kLambdaParam{"lambda", 0.0, 0.05, 10.0};
constexpr ParameterRange<unsigned int> kCutoffIterationsParam{"cutoff_iterations", 1, 10, 100000};
constexpr ParameterRange<double> kSampleBoxSizeParam{"sample_box_size", 0.0, 1.0, 1000.0};
constexpr ParameterRange<double> kSensorRangeParam{"sensor_range", 0.1, 0.5, 100.0};
constexpr ParameterRange<double> kSensorFovDegParam{"sensor_fov_deg", 1.0, 1.0, 360.0};
constexpr ParameterRange<double> kUnknownWeightParam{"unknown_weight", 0.0, 0.1, 100.0};
constexpr ParameterRange<double> kFreeWeightParam{"free_weight", 0.0, 0.1, 100.0};
constexpr ParameterRange<double> kOccupiedWeightParam{"occupied_weight", 0.0, 0.1, 100.0};

}  // namespace

RhNbv::RhNbv(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationTreePlanner(si, std::move(map), "rh_nbv")
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    declareParam(kLambdaParam, this, &RhNbv::setLambda, &RhNbv::getLambda);
    declareParam(kCutoffIterationsParam, this, &RhNbv::setCutoffIterations, &RhNbv::getCutoffIterations);
    declareParam(kSampleBoxSizeParam, this, &RhNbv::setSampleBoxSize, &RhNbv::getSampleBoxSize);
    declareParam(kSensorRangeParam, this, &RhNbv::setSensorRange, &RhNbv::getSensorRange);
    declareParam(kSensorFovDegParam, this, &RhNbv::setSensorFieldOfView, &RhNbv::getSensorFieldOfView);
    declareParam(kUnknownWeightParam, this, &RhNbv::setUnknownWeight, &RhNbv::getUnknownWeight);
    declareParam(kFreeWeightParam, this, &RhNbv::setFreeWeight, &RhNbv::getFreeWeight);
    declareParam(kOccupiedWeightParam, this, &RhNbv::setOccupiedWeight, &RhNbv::getOccupiedWeight);
}

RhNbv::~RhNbv()
{
    freeTree();
    clearHistory();
}

void RhNbv::setLambda(double lambda)
{
    kLambdaParam.require(lambda);
    lambda_ = lambda;
}

void RhNbv::setCutoffIterations(unsigned int iterations)
{
    kCutoffIterationsParam.require(iterations);
    cutoff_iterations_ = iterations;
}

void RhNbv::setSampleBoxSize(double size_m)
{
    kSampleBoxSizeParam.require(size_m);
    sample_box_m_ = size_m;
}

void RhNbv::setSensorRange(double range_m)
{
    kSensorRangeParam.require(range_m);
    gain_params_.range_m = range_m;
}

void RhNbv::setSensorFieldOfView(double degrees)
{
    kSensorFovDegParam.require(degrees);
    gain_params_.field_of_view_rad = degrees * nbv::kPi / 180.0;
}

void RhNbv::setUnknownWeight(double weight)
{
    kUnknownWeightParam.require(weight);
    gain_params_.unknown_weight = weight;
}

void RhNbv::setFreeWeight(double weight)
{
    kFreeWeightParam.require(weight);
    gain_params_.free_weight = weight;
}

void RhNbv::setOccupiedWeight(double weight)
{
    kOccupiedWeightParam.require(weight);
    gain_params_.occupied_weight = weight;
}

void RhNbv::setup()
{
    Planner::setup();
    if (!nn_)
        nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(this));
    nn_->setDistanceFunction([this](const Motion *a, const Motion *b) { return positionDistance(a->state, b->state); });
}

void RhNbv::freeTree()
{
    for (auto &motion : motions_)
        si_->freeState(motion->state);
    motions_.clear();
    if (nn_)
        nn_->clear();
}

void RhNbv::clear()
{
    ExplorationPlanner::clear();
    freeTree();
    if (!getKeepBetweenQueries())
        clearHistory();
}

void RhNbv::clearHistory()
{
    for (ob::State *state : kept_branch_)
        si_->freeState(state);
    kept_branch_.clear();
}

RhNbv::Motion *RhNbv::addMotion(Motion *parent, const ob::State *state, bool reinserted)
{
    auto motion = std::make_unique<Motion>();
    motion->state = si_->cloneState(state);
    motion->parent = parent;
    motion->reinserted = reinserted;
    if (parent != nullptr)
    {
        motion->path_length =
            parent->path_length + (statePosition_.position(state) - statePosition_.position(parent->state)).norm();
        const nbv::Position position = statePosition_.position(state);
        // In a coordinated team the view loses the share a teammate at its goal would see too.
        motion->gain = gain_->gain(nbv::Pose2{position.x(), position.y(), statePosition_.yaw(state)}) *
                       (1.0 - teammateOverlap(position));
        // Bircher et al.: g = g_parent + gain exp(-lambda c), c the path length from the root.
        motion->branch_gain = parent->branch_gain + motion->gain * std::exp(-lambda_ * motion->path_length);
    }
    Motion *raw = motion.get();
    motions_.push_back(std::move(motion));
    nn_->add(raw);
    return raw;
}

void RhNbv::reinsertKeptBranch(Motion *root)
{
    Motion *parent = root;
    for (const ob::State *state : kept_branch_)
    {
        if (!si_->checkMotion(parent->state, state))
            break;  // the map changed under the old branch: keep what still holds
        parent = addMotion(parent, state, true);
    }
    clearHistory();
}

bool RhNbv::sample(ob::State *out, const nbv::Position &center)
{
    const nbv::GridGeometry &grid = map_->geometry();
    nbv::Position low = grid.minCorner();
    nbv::Position high = grid.maxCorner();
    if (sample_box_m_ > 0.0)
    {
        low = low.cwiseMax(center - nbv::Position::Constant(0.5 * sample_box_m_));
        high = high.cwiseMin(center + nbv::Position::Constant(0.5 * sample_box_m_));
    }
    statePosition_.set(out, nbv::Position(rng_.uniformReal(low.x(), high.x()), rng_.uniformReal(low.y(), high.y())),
                       rng_.uniformReal(-nbv::kPi, nbv::kPi));
    return true;
}

bool RhNbv::steer(const ob::State *near, const ob::State *random, ob::State *out)
{
    const nbv::Position from = statePosition_.position(near);
    const nbv::Position to = statePosition_.position(random);
    const double distance = (to - from).norm();
    if (distance < 1e-9)
        return false;
    const nbv::Position direction = (to - from) / distance;
    const nbv::Position target = from + std::min(distance, range_m_) * direction;
    statePosition_.set(out, target, statePosition_.yaw(random));
    ob::State *overshoot = scratchState(Scratch::Overshoot);
    statePosition_.set(overshoot, target + overshoot_m_ * direction, statePosition_.yaw(random));
    // Unlike the overshoot RRT, a segment that meets anything but free space is simply discarded.
    return si_->satisfiesBounds(out) && si_->satisfiesBounds(overshoot) && si_->checkMotion(near, overshoot);
}

void RhNbv::keepBranch(const Motion *best)
{
    clearHistory();
    std::vector<const Motion *> branch;
    for (const Motion *motion = best; motion->parent != nullptr; motion = motion->parent)
        branch.push_back(motion);
    // branch runs from best back to the first node; keep everything after the first node, root side first.
    for (auto it = branch.rbegin() + 1; it < branch.rend(); ++it)
        kept_branch_.push_back(si_->cloneState((*it)->state));
}

ob::PlannerStatus RhNbv::solve(const ob::PlannerTerminationCondition &ptc)
{
    if (const std::optional<ob::PlannerStatus> answered = beginQuery())
        return *answered;
    freeTree();
    gain_ = std::make_unique<nbv::VisibilityGain>(*map_, gain_params_);
    Motion *root = addMotion(nullptr, startState(), false);
    reinsertKeptBranch(root);
    Motion *best = root;
    for (const auto &motion : motions_)
        if (motion->branch_gain > best->branch_gain)
            best = motion.get();

    const nbv::Position center = statePosition_.position(root->state);
    ob::State *random = scratchState(Scratch::Random);
    ob::State *candidate = scratchState(Scratch::Candidate);
    Motion query;
    query.state = random;
    unsigned int iterations = 0;
    bool cut_off = false;
    while (!ptc && iterations < max_iterations_)
    {
        if (motions_.size() - 1 >= min_nodes_ && best->branch_gain > 0.0)
            break;
        if (best->branch_gain <= 0.0 && iterations >= cutoff_iterations_)
        {
            // nbvplanner's cutoff: no gain anywhere the tree reached. nbvplanner ends exploration here; frontiers
            // are within reach (beginQuery() checked), so this planner gives up instead of claiming completion.
            cut_off = true;
            break;
        }
        ++iterations;
        reportProgress(best->branch_gain, iterations, motions_.size() - 1);
        sample(random, center);
        Motion *near = nn_->nearest(&query);
        if (!steer(near->state, random, candidate))
            continue;
        Motion *added = addMotion(near, candidate, false);
        if (added->branch_gain > best->branch_gain)
            best = added;
    }
    reportProgress(best->branch_gain, iterations, motions_.size() - 1);
    if (best == root)
    {
        if (ptc && !cut_off)
            return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
        return answerWithoutView("no gain in " + std::to_string(iterations) + " iterations");
    }

    // The receding horizon: the robot drives the first edge of the best branch, which rarely reaches a frontier,
    // so the answer is approximate unless it does.
    keepBranch(best);
    const Motion *first = best;
    while (first->parent != root)
        first = first->parent;
    return publish(og::PathGeometric(si_, root->state, first->state), best->branch_gain);
}

void RhNbv::getPlannerData(ob::PlannerData &data) const
{
    ExplorationPlanner::getPlannerData(data);
    for (const auto &motion : motions_)
    {
        const ob::PlannerDataVertex vertex(motion->state, motion->reinserted ? 1 : 0);
        if (motion->parent == nullptr)
            data.addStartVertex(vertex);
        else
            data.addEdge(ob::PlannerDataVertex(motion->parent->state), vertex, ob::PlannerDataEdge(),
                         ob::Cost(motion->branch_gain));
    }
}

}  // namespace nbv_ompl
