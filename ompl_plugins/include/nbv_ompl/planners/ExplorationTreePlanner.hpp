#pragma once

#include <array>
#include <memory>
#include <string>

#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace nbv_ompl
{
/// The RRT settings the tree-based exploration planners share. The paper compares its method with RH-NBV "using
/// the same RRT methodology with identical parameters", so both take them from here, declared once as OMPL
/// parameters: `range`, `overshoot`, `min_nodes` and `max_iterations`.
class ExplorationTreePlanner : public ExplorationPlanner
{
public:
    ///@{
    /// Maximum edge length epsilon (m). The paper uses 1.5.
    void setRange(double range_m);
    double getRange() const { return range_m_; }
    ///@}
    ///@{
    /// Overshoot alpha (m): how far beyond a new node the way must be clear too. The paper uses 0.3.
    void setOvershoot(double overshoot_m);
    double getOvershoot() const { return overshoot_m_; }
    ///@}
    ///@{
    /// N_max: the tree grows to at least this many nodes. The paper uses 15.
    void setMinNodes(unsigned int nodes);
    unsigned int getMinNodes() const { return min_nodes_; }
    ///@}
    ///@{
    /// Hard cap on loop iterations per solve(), successful or not. Typical: 2000.
    void setMaxIterations(unsigned int iterations);
    unsigned int getMaxIterations() const { return max_iterations_; }
    ///@}

protected:
    /// Declares the shared parameters; see ExplorationPlanner.
    ExplorationTreePlanner(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                           const std::string &name);
    ~ExplorationTreePlanner() override;

    /// The working states of an iteration: the sample, the candidate node, the overshoot point, and the last valid
    /// and first invalid states of a motion.
    enum class Scratch
    {
        Random,
        Candidate,
        Overshoot,
        LastValid,
        FirstInvalid,
        Count
    };
    /// The state of `slot`: allocated on first use and kept until the planner goes, as OMPL's RRT keeps its own
    /// working states, so that no iteration allocates.
    ompl::base::State *scratchState(Scratch slot);

    /// Eq. 2's metric: the Euclidean distance between the positions of two states, whatever else they hold.
    double positionDistance(const ompl::base::State *a, const ompl::base::State *b) const;

    double range_m_{1.5};                ///< epsilon
    double overshoot_m_{0.3};            ///< alpha
    unsigned int min_nodes_{15};         ///< N_max
    unsigned int max_iterations_{2000};  ///< iteration cap per solve()

private:
    std::array<ompl::base::State *, static_cast<std::size_t>(Scratch::Count)> scratch_{};
};

}  // namespace nbv_ompl
