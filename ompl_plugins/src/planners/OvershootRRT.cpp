#include "nbv_ompl/planners/OvershootRRT.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// The numeric parameters, each range written only here (see ParameterRange); what a value does is said with
/// its setter in the header.
constexpr ParameterRange<double> kLambdaParam{"lambda", 0.0, 0.05, 10.0};
constexpr ParameterRange<double> kGammaParam{"gamma", 0.0, 0.5, 20.0};
constexpr ParameterRange<double> kGainRadiusParam{"gain_radius", 0.05, 0.05, 5.0};
constexpr ParameterRange<unsigned int> kGainSamplesParam{"gain_samples", 1, 1, 1024};

/// Draws per sampleKnown() call before giving up (the known share of the map bounds is rarely below 1 %).
constexpr int kSampleAttempts = 200;

}  // namespace

OvershootRRT::OvershootRRT(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationTreePlanner(si, std::move(map), "overshoot_rrt")
{
    specs_.approximateSolutions = true;
    specs_.optimizingPaths = true;
    specs_.directed = true;

    declareParam(kLambdaParam, this, &OvershootRRT::setLambda, &OvershootRRT::getLambda);
    declareParam(kGammaParam, this, &OvershootRRT::setGamma, &OvershootRRT::getGamma);
    declareParam(kGainRadiusParam, this, &OvershootRRT::setGainRadius, &OvershootRRT::getGainRadius);
    declareParam(kGainSamplesParam, this, &OvershootRRT::setGainSamples, &OvershootRRT::getGainSamples);
    Planner::declareParam<std::string>("cell_weighting", this, &OvershootRRT::setCellWeighting,
                                       &OvershootRRT::getCellWeighting, "paper,unknown_peak");
    Planner::declareParam<bool>("return_best_node", this, &OvershootRRT::setReturnBestNode,
                                &OvershootRRT::getReturnBestNode, "0,1");
    Planner::declareParam<bool>("frontier_best", this, &OvershootRRT::setFrontierBest, &OvershootRRT::getFrontierBest,
                                "0,1");
    Planner::declareParam<bool>("lattice_fallback", this, &OvershootRRT::setLatticeFallback,
                                &OvershootRRT::getLatticeFallback, "0,1");
}

OvershootRRT::~OvershootRRT()
{
    freeMemory();
}

void OvershootRRT::setLambda(double lambda)
{
    kLambdaParam.require(lambda);
    gain_params_.lambda = lambda;
}

void OvershootRRT::setGamma(double gamma)
{
    kGammaParam.require(gamma);
    gain_params_.gamma = gamma;
}

void OvershootRRT::setGainRadius(double radius_m)
{
    kGainRadiusParam.require(radius_m);
    gain_params_.radius_m = radius_m;
}

void OvershootRRT::setGainSamples(unsigned int samples)
{
    kGainSamplesParam.require(samples);
    gain_params_.samples = samples;
}

void OvershootRRT::setup()
{
    Planner::setup();
    if (!nn_)
        nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(this));
    nn_->setDistanceFunction([this](const Motion *a, const Motion *b) { return positionDistance(a->state, b->state); });
}

void OvershootRRT::freeMemory()
{
    for (auto &motion : motions_)
        if (motion->state != nullptr)
            si_->freeState(motion->state);
    motions_.clear();
    best_ = nullptr;
}

void OvershootRRT::clear()
{
    ExplorationPlanner::clear();
    freeMemory();
    if (nn_)
        nn_->clear();
}

bool OvershootRRT::sampleKnown(ob::State *out)
{
    const nbv::GridGeometry &grid = map_->geometry();
    const nbv::Position low = grid.minCorner();
    const nbv::Position high = grid.maxCorner();
    for (int attempt = 0; attempt < kSampleAttempts; ++attempt)
    {
        const nbv::Position sample(rng_.uniformReal(low.x(), high.x()), rng_.uniformReal(low.y(), high.y()));
        if (map_->stateAt(sample) == nbv::CellState::Unknown)
            continue;
        statePosition_.set(out, sample, rng_.uniformReal(-nbv::kPi, nbv::kPi));
        return true;
    }
    return false;
}

OvershootRRT::Steer OvershootRRT::steerOvershoot(const ob::State *near, const ob::State *random, ob::State *out)
{
    const nbv::Position from = statePosition_.position(near);
    const nbv::Position to = statePosition_.position(random);
    const double distance = (to - from).norm();
    if (distance < 1e-9)
        return Steer::Rejected;
    const nbv::Position direction = (to - from) / distance;

    // Eq. 3: x_rand when it is within epsilon; otherwise nothing if the cell alpha ahead of x_near is not free,
    // else the point epsilon along the way.
    nbv::Position target = to;
    if (distance > range_m_)
    {
        if (map_->probabilityAt(from + overshoot_m_ * direction) >= 0.5)
            return Steer::Rejected;
        target = from + range_m_ * direction;
    }
    const double yaw = std::atan2(direction.y(), direction.x());
    statePosition_.set(out, target, yaw);
    if (!si_->satisfiesBounds(out))
        return Steer::Rejected;

    // The way must be clear up to x_new + alpha.
    ob::State *overshoot = scratchState(Scratch::Overshoot);
    statePosition_.set(overshoot, target + overshoot_m_ * direction, yaw);
    const double target_fraction = (target - from).norm() / ((target - from).norm() + overshoot_m_);
    return si_->satisfiesBounds(overshoot) ? checkWayToOvershoot(near, overshoot, target_fraction, out)
                                           : Steer::Rejected;
}

OvershootRRT::Steer OvershootRRT::checkWayToOvershoot(const ob::State *near, const ob::State *overshoot,
                                                      double target_fraction, ob::State *out)
{
    std::pair<ob::State *, double> last_valid(scratchState(Scratch::LastValid), 0.0);
    Steer outcome = Steer::Node;
    if (!si_->checkMotion(near, overshoot, last_valid))
    {
        // Stopped by unknown space only: the branch ends at the last valid state (or at x_new, if that came first).
        const unsigned int segments = std::max(1u, si_->getStateSpace()->validSegmentCount(near, overshoot));
        ob::State *first_invalid = scratchState(Scratch::FirstInvalid);
        si_->getStateSpace()->interpolate(near, overshoot, std::min(1.0, last_valid.second + 1.0 / segments),
                                          first_invalid);
        const auto *checker = dynamic_cast<const MapValidityChecker *>(si_->getStateValidityChecker().get());
        outcome = Steer::Rejected;
        if (checker != nullptr && checker->isBlockedByUnknownOnly(first_invalid))
        {
            if (last_valid.second < target_fraction)
                si_->copyState(out, last_valid.first);
            const double length = (statePosition_.position(out) - statePosition_.position(near)).norm();
            if (length >= 2.0 * map_->resolution())
                outcome = Steer::FrontierLeaf;
        }
    }
    return outcome;
}

OvershootRRT::Motion *OvershootRRT::addMotion(Motion *parent, const ob::State *state, bool frontier_leaf)
{
    auto motion = std::make_unique<Motion>();
    motion->state = si_->cloneState(state);
    motion->parent = parent;
    motion->frontier_leaf = frontier_leaf;
    // Eq. 4: g_new = g_near + G(x_new) exp(-lambda |x_new - x_near|).
    // In a coordinated team a node's gain loses the share a teammate at its goal would see too.
    motion->gain = parent == nullptr ? 0.0
                                     : parent->gain + gain_->nodeGain(parent->state, state) *
                                                          (1.0 - teammateOverlap(statePosition_.position(state)));
    Motion *raw = motion.get();
    motions_.push_back(std::move(motion));
    if (!frontier_leaf)
        nn_->add(raw);
    return raw;
}

OvershootRRT::Motion *OvershootRRT::extractNextBestView(Motion *best) const
{
    if (return_best_node_)
        return best;
    Motion *first = best;
    while (first->parent != nullptr && first->parent->parent != nullptr)
        first = first->parent;
    return first;
}

ob::PlannerStatus OvershootRRT::solve(const ob::PlannerTerminationCondition &ptc)
{
    if (const std::optional<ob::PlannerStatus> answered = beginQuery())
        return *answered;
    const ob::GoalPtr &goal = pdef_->getGoal();
    if (!pdef_->hasOptimizationObjective())
        pdef_->setOptimizationObjective(std::make_shared<ExplorationGainObjective>(si_, map_, gain_params_));
    objective_ = pdef_->getOptimizationObjective();
    // The paper's gain scores the nodes whatever the host's objective: another kind has no gain of eq. 4.
    gain_ = std::dynamic_pointer_cast<const ExplorationGainObjective>(objective_);
    if (!gain_)
        gain_ = std::make_shared<ExplorationGainObjective>(si_, map_, gain_params_);

    // The robot's own pose is the root even when its footprint touches unknown space: it is where the robot is.
    if (motions_.empty())
    {
        best_ = addMotion(nullptr, startState(), false);
        best_on_frontier_ = false;
    }

    ob::State *random = scratchState(Scratch::Random);
    ob::State *candidate = scratchState(Scratch::Candidate);
    Motion query;
    query.state = random;
    unsigned int iterations = 0;
    std::size_t nodes = motions_.size() - 1;
    bool reached_frontier = treeReachesFrontier();
    // Algorithm 1 runs while N_T < N_max or g_best = 0. The gain as written is never exactly 0 once a node exists,
    // so "g_best = 0" is read as the paper explains it: also keep growing until a branch reaches a frontier.
    while (!ptc && iterations < max_iterations_)
    {
        const bool gain_found = best_->gain > 0.0;
        if (nodes >= min_nodes_ && gain_found && reached_frontier)
            break;
        ++iterations;
        reportProgress(best_->gain, iterations, nodes);
        if (!sampleKnown(random))
            continue;
        Motion *near = nn_->nearest(&query);
        const Steer steer = steerOvershoot(near->state, random, candidate);
        if (steer == Steer::Rejected)
            continue;
        Motion *added = addMotion(near, candidate, steer == Steer::FrontierLeaf);
        ++nodes;
        const bool on_frontier = goal->isSatisfied(added->state);
        reached_frontier = reached_frontier || on_frontier;
        if (isBetterThanBest(added, on_frontier))
        {
            best_ = added;
            best_on_frontier_ = on_frontier;
        }
    }
    reportProgress(best_->gain, iterations, nodes);
    if (best_->parent == nullptr)
    {
        if (ptc)
            return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
        // A frontier is within reach (beginQuery() said so), but no straight extension from the robot's pose
        // clears epsilon + alpha of free space: in clutter the tree cannot start.
        const std::string reason = std::to_string(iterations) + " iterations grew no node";
        if (!lattice_fallback_)
            return answerWithoutView(reason);
        return answerByLatticeFallback(
            reason, [](const nbv::Position &) { return true; }, ptc);
    }
    return publish(branchTo(extractNextBestView(best_)), best_->gain);
}

bool OvershootRRT::isBetterThanBest(const Motion *candidate, bool candidate_on_frontier) const
{
    // "The RRT vertex with the highest gain in the final node": once a branch has reached a frontier, only
    // frontier nodes compete for x_best.
    if (frontier_best_ && candidate_on_frontier != best_on_frontier_)
        return candidate_on_frontier;
    return candidate->gain > best_->gain;
}

bool OvershootRRT::treeReachesFrontier() const
{
    const ob::GoalPtr &goal = pdef_->getGoal();
    return std::any_of(motions_.begin() + std::min<std::size_t>(1, motions_.size()), motions_.end(),
                       [&](const auto &motion) { return goal->isSatisfied(motion->state); });
}

og::PathGeometric OvershootRRT::branchTo(const Motion *node) const
{
    std::vector<const Motion *> branch;
    for (const Motion *motion = node; motion != nullptr; motion = motion->parent)
        branch.push_back(motion);
    og::PathGeometric path(si_);
    for (auto it = branch.rbegin(); it != branch.rend(); ++it)
        path.append((*it)->state);
    return path;
}

void OvershootRRT::getPlannerData(ob::PlannerData &data) const
{
    ExplorationPlanner::getPlannerData(data);
    for (const auto &motion : motions_)
    {
        const ob::PlannerDataVertex vertex(motion->state, motion->frontier_leaf ? 1 : 0);
        if (motion->parent == nullptr)
            data.addStartVertex(vertex);
        else
            data.addEdge(ob::PlannerDataVertex(motion->parent->state), vertex, ob::PlannerDataEdge(),
                         ob::Cost(motion->gain));
    }
    if (best_ != nullptr && best_->parent != nullptr)
        data.markGoalState(best_->state);
}

}  // namespace nbv_ompl
