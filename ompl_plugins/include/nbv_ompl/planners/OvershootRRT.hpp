#pragma once

#include <memory>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>

#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/planners/ExplorationTreePlanner.hpp"

namespace nbv_ompl
{
/**
   @anchor gOvershootRRT
   @par Short description
   The overshoot RRT grows a tree through the known free space of an occupancy map from the robot's pose, scores
   every node with an exploration gain accumulated along its branch, and returns the next-best view: the first node
   of the branch that leads to the best node. Each extension looks `alpha` beyond the new node (the "overshoot"), so
   no edge ends just short of an obstacle, and a branch that reaches unknown space ends there as a frontier leaf.
   Nodes are scored with the paper's gain, ExplorationGainObjective::nodeGain(): that of the problem definition's
   objective when it is an ExplorationGainObjective, otherwise that of one built from this planner's parameters (a
   host's objective of another kind, path length say, has no gain of eq. 4 and is not used for scoring). A problem
   without an objective gets that ExplorationGainObjective; the solution's cost is the returned path's cost under
   the problem's objective.
   @par External documentation
   An Enhanced Sampling-Based Method With Modified Next-Best View Strategy For 2D Autonomous Robot Exploration,
   Algorithm 1 and eqs. 2 to 6; defaults from its Table I.
*/
class OvershootRRT : public ExplorationTreePlanner
{
public:
    /// A planner over `si` that explores `map`; the map must be the one `si`'s validity checker uses.
    OvershootRRT(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map);
    ~OvershootRRT() override;

    /// Algorithm 1: grows the overshoot tree in known space and returns the branch to the next-best view: exact when
    /// it ends at a frontier, approximate when the budget ran out first (see ExplorationPlanner for every status).
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    /// Forgets the tree.
    void clear() override;
    /// Checks the parameters and the state space and makes the gain objective.
    void setup() override;
    // range (epsilon), overshoot (alpha), min_nodes (N_max) and max_iterations: see ExplorationTreePlanner.
    /// The tree: one vertex per node (tag 1 marks frontier leaves), edges from parent to child weighted with the
    /// child's accumulated gain g; the start vertex is the root and the goal vertex the best node.
    void getPlannerData(ompl::base::PlannerData &data) const override;

    ///@{
    /// Distance weight lambda of eq. 4. The paper uses 0.5.
    void setLambda(double lambda);
    double getLambda() const { return gain_params_.lambda; }
    ///@}
    ///@{
    /// Occupancy weight gamma of eq. 5. The paper uses 4.
    void setGamma(double gamma);
    double getGamma() const { return gain_params_.gamma; }
    ///@}
    ///@{
    /// Radius r_max^gain (m) of the disk that eq. 6 samples. The paper uses 0.3.
    void setGainRadius(double radius_m);
    double getGainRadius() const { return gain_params_.radius_m; }
    ///@}
    ///@{
    /// Number n of cells eq. 6 samples per node. The paper does not give it; 32 keeps the standard error of the
    /// estimated unknown fraction of the disk (about 113 cells at 0.05 m) under 0.09 at a cost of a few
    /// microseconds per node.
    void setGainSamples(unsigned int samples);
    unsigned int getGainSamples() const { return gain_params_.samples; }
    ///@}
    ///@{
    /// Cell weighting of eq. 5: "paper" (as written) or "unknown_peak" (see CellWeighting).
    void setCellWeighting(const std::string &name) { gain_params_.weighting = parseCellWeighting(name); }
    std::string getCellWeighting() const { return toString(gain_params_.weighting); }
    ///@}
    ///@{
    /// When set (the default), the next-best view is the best node x_best itself; when cleared, the first node of
    /// the branch from the root to x_best, as Algorithm 1's extractNextBestView reads literally. In closed-loop runs
    /// on the maze the literal reading makes the robot dither between branches of successive trees (see
    /// docs/overshoot_rrt.md), so the default is the best node.
    void setReturnBestNode(bool best_node) { return_best_node_ = best_node; }
    bool getReturnBestNode() const { return return_best_node_; }
    ///@}
    ///@{
    /// When set (the default), once a branch has reached a frontier only frontier nodes compete for x_best, as in
    /// the paper's "the RRT vertex with the highest gain in the final node is selected"; when cleared, every node
    /// competes.
    void setFrontierBest(bool frontier_best) { frontier_best_ = frontier_best; }
    bool getFrontierBest() const { return frontier_best_; }
    ///@}

    ///@{
    /// When set (the default), a query whose tree grew no node from the robot's pose (clutter leaves no straight
    /// extension of epsilon + alpha in free space) answers with the view of the nearest frontier by a lattice
    /// route (ExplorationPlanner::answerByLatticeFallback) instead of giving up; the planner data property
    /// `lattice fallback BOOLEAN` says when it did. Cleared, the planner gives up there, as Algorithm 1 would.
    void setLatticeFallback(bool fallback) { lattice_fallback_ = fallback; }
    bool getLatticeFallback() const { return lattice_fallback_; }
    ///@}

    /// The outcome of one steerOvershoot() call (eq. 3).
    enum class Steer
    {
        /// No new node: x_new = x_near.
        Rejected,
        Node,
        /// A node at the edge of known space; the tree does not grow from it.
        FrontierLeaf
    };
    /// Eq. 3 with the filter of section III: moves from `near` towards `random` and writes the new node to `out`.
    Steer steerOvershoot(const ompl::base::State *near, const ompl::base::State *random, ompl::base::State *out);
    /// The random model: a uniform sample over the map bounds, kept only where the map is known. False when none was
    /// found in a bounded number of attempts.
    bool sampleKnown(ompl::base::State *out);

protected:
    /// @cond IMPLEMENTATION
    struct Motion
    {
        ompl::base::State *state{nullptr};
        Motion *parent{nullptr};
        /// g of eq. 4 summed from the root: the paper's gain, larger is better (not an OMPL cost).
        double gain{0.0};
        bool frontier_leaf{false};
    };

    /// The filter part of eq. 3: checks the way from `near` to the overshoot point; when only unknown space blocks
    /// it, moves `out` (x_new) back to the last valid state, where the branch ends as a frontier leaf.
    Steer checkWayToOvershoot(const ompl::base::State *near, const ompl::base::State *overshoot, double target_fraction,
                              ompl::base::State *out);
    void freeMemory();
    Motion *addMotion(Motion *parent, const ompl::base::State *state, bool frontier_leaf);
    Motion *extractNextBestView(Motion *best) const;
    bool isBetterThanBest(const Motion *candidate, bool candidate_on_frontier) const;
    bool treeReachesFrontier() const;
    ompl::geometric::PathGeometric branchTo(const Motion *node) const;

    std::shared_ptr<ompl::NearestNeighbors<Motion *>> nn_;
    std::vector<std::unique_ptr<Motion>> motions_;
    ompl::base::OptimizationObjectivePtr objective_;
    /// Scores the nodes (eq. 4): objective_ itself when it is an ExplorationGainObjective, else one of our own.
    std::shared_ptr<const ExplorationGainObjective> gain_;
    Motion *best_{nullptr};
    bool best_on_frontier_{false};

    ExplorationGainObjective::Params gain_params_;
    bool return_best_node_{true};
    bool frontier_best_{true};
    bool lattice_fallback_{true};
    /// @endcond
};

}  // namespace nbv_ompl
