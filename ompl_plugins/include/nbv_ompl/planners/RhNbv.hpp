#pragma once

#include <memory>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>

#include "nbv/exploration/VisibilityGain.hpp"
#include "nbv_ompl/planners/ExplorationTreePlanner.hpp"

namespace nbv_ompl
{
/**
   @anchor gRhNbv
   @par Short description
   The receding-horizon next-best-view planner, adapted to a 2D grid: an RRT rooted at the robot grows through
   known free space (samples uniform in a box about the robot, headings uniform, steps of at most `range`; a sample
   whose segment, extended by `overshoot`, is not free is discarded). A node's gain is the unknown area its sensor
   would see (VisibilityGain: range, field of view, occlusion by occupied cells, weights per cell state); a branch
   accumulates g = g_parent + gain exp(-lambda c), with c the path length from the root. The planner grows at least
   `min_nodes` nodes until some gain is found. After `cutoff_iterations` without any, nbvplanner ends exploration;
   here the planner gives up (kPlannerGaveUp), since completion is decided by the reachability test every planner
   shares. The robot drives only the first edge of the best branch (the receding horizon), so the answer is
   approximate unless that edge ends at a frontier; with keep_between_queries set the rest of that branch is kept
   and re-inserted, with fresh gains, into the next tree.
   @par External documentation
   A. Bircher, M. Kamel, K. Alexis, H. Oleynikova, R. Siegwart, Receding Horizon "Next-Best-View" Planner for 3D
   Exploration, ICRA 2016 (ethz-asl/nbvplanner). Gain weights 1 / 0 / 0 and lambda 0.5 as there; range, overshoot
   and min_nodes the paper's Table I values, shared with OvershootRRT.
*/
class RhNbv : public ExplorationTreePlanner
{
public:
    /// A planner over `si` that explores `map`; the map must be the one `si`'s validity checker uses.
    RhNbv(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map);
    ~RhNbv() override;

    /// One decision: grows the tree (with the kept branch re-inserted) and returns its best branch's first edge.
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    /// Clears the tree, and the kept branch unless keep_between_queries is set (clearHistory()).
    void clear() override;
    /// Checks the parameters and the state space.
    void setup() override;
    /// The tree: vertices tagged 1 for re-inserted nodes, edges weighted with the child's branch gain g.
    void getPlannerData(ompl::base::PlannerData &data) const override;
    /// Drops the kept branch too, as at the start of an episode.
    void clearHistory();
    // range, overshoot, min_nodes and max_iterations: see ExplorationTreePlanner.

    ///@{
    /// Path-length discount of the branch gain. nbvplanner uses 0.5.
    void setLambda(double lambda);
    double getLambda() const { return lambda_; }
    ///@}
    ///@{
    /// Iterations without any gain after which exploration is complete. nbvplanner's cutoff: 200.
    void setCutoffIterations(unsigned int iterations);
    unsigned int getCutoffIterations() const { return cutoff_iterations_; }
    ///@}
    ///@{
    /// Side of the square sampling box centred on the robot (m); 0 samples the whole map.
    void setSampleBoxSize(double size_m);
    double getSampleBoxSize() const { return sample_box_m_; }
    ///@}
    ///@{
    /// Sensor range (m) and field of view (degrees) of the gain. The paper's laser: 8 m, 240 degrees.
    void setSensorRange(double range_m);
    double getSensorRange() const { return gain_params_.range_m; }
    ///@}
    ///@{
    /// Field of view of the gain's sensor (degrees).
    void setSensorFieldOfView(double degrees);
    double getSensorFieldOfView() const { return gain_params_.field_of_view_rad * 180.0 / nbv::kPi; }
    ///@}
    ///@{
    /// Weight of an unknown cell in the gain. nbvplanner: 1.
    void setUnknownWeight(double weight);
    double getUnknownWeight() const { return gain_params_.unknown_weight; }
    ///@}
    ///@{
    /// Weight of a free cell in the gain. nbvplanner: 0.
    void setFreeWeight(double weight);
    double getFreeWeight() const { return gain_params_.free_weight; }
    ///@}
    ///@{
    /// Weight of an occupied cell in the gain. nbvplanner: 0.
    void setOccupiedWeight(double weight);
    double getOccupiedWeight() const { return gain_params_.occupied_weight; }
    ///@}

    /// The branch kept for the next query (its states, from the second node of the last best branch on).
    const std::vector<ompl::base::State *> &keptBranch() const { return kept_branch_; }

protected:
    /// @cond IMPLEMENTATION
    struct Motion
    {
        ompl::base::State *state{nullptr};
        Motion *parent{nullptr};
        double gain{0.0};         // the node's own visibility gain
        double branch_gain{0.0};  // g along the branch
        double path_length{0.0};  // c from the root
        bool reinserted{false};
    };

    Motion *addMotion(Motion *parent, const ompl::base::State *state, bool reinserted);
    void reinsertKeptBranch(Motion *root);
    bool sample(ompl::base::State *out, const nbv::Position &center);
    bool steer(const ompl::base::State *near, const ompl::base::State *random, ompl::base::State *out);
    void keepBranch(const Motion *best);
    void freeTree();

    std::shared_ptr<ompl::NearestNeighbors<Motion *>> nn_;
    std::vector<std::unique_ptr<Motion>> motions_;
    std::vector<ompl::base::State *> kept_branch_;
    std::unique_ptr<nbv::VisibilityGain> gain_;

    double lambda_{0.5};
    unsigned int cutoff_iterations_{200};
    double sample_box_m_{0.0};
    nbv::VisibilityGain::Params gain_params_;
    /// @endcond
};

}  // namespace nbv_ompl
