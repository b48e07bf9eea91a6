#pragma once

#include <memory>
#include <string>

#include <ompl/base/OptimizationObjective.h>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/MotionCurve.hpp"
#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
/// How the gain weighs one cell of occupancy probability p.
enum class CellWeighting
{
    /// The paper's eq. 5 as written: exp(-gamma (1 - 2 p)). It rises with p: with gamma = 4 an occupied cell
    /// (p = 0.971) weighs about 43, an unknown one (p = 0.5) 1 and a free one (p = 0.119) about 0.05.
    Paper,
    /// A named variant that peaks at unknown cells: exp(-gamma |1 - 2 p|). Unknown weighs 1, a clamped free cell
    /// about 0.05 and a clamped occupied cell about 0.02: the gain then measures what is left to see.
    UnknownPeak
};

CellWeighting parseCellWeighting(const std::string &name);
std::string toString(CellWeighting weighting);

/// The paper's exploration gain (eqs. 4 to 6) over an occupancy map, in two forms: a well-posed cost that any OMPL
/// planner may minimise, and the paper's branch gain, which the overshoot RRT maximises through named functions.
///
/// **The gain.** G(x) = sum over n cells m_i sampled uniformly in the disk of radius r about x of w(p(m_i)) (eqs. 5
/// and 6, cellGain()). The n samples are drawn from a generator seeded with x's map cell, so the same position
/// always has the same gain and runs are reproducible. The paper scores a node x_k reached from x_{k-1} with
/// G(x_k) exp(-lambda |x_k - x_{k-1}|) (eq. 4, nodeGain()) and a branch with the sum of its nodes' scores. That sum
/// is not an OMPL cost: it grows with every state added to a path, so inserting states "improves" any path, RRT*'s
/// rewiring then makes cycles, and a path's value depends on how finely it is interpolated. It is therefore offered
/// only as nodeGain(), stateGain() and cellGain(), never through the OptimizationObjective interface.
///
/// **The cost OMPL planners see: an information-weighted length, minimised.** A path costs the integral, along the
/// curve it follows in the plane, of a weight per metre that is small where the gain is large:
///
///     cost = integral of omega ds,   omega(c) = 1 / (1 + min(G(centre of c) / n, 1))   for the map cell c under ds,
///
/// G / n being the mean cell weight of eq. 5 in the disk (1 for all-unknown space). Paths that pass through space
/// with much left to see are cheaper: a metre in open known-free space costs about 0.95, one beside unknown space
/// down to 0.5. Under the paper's weighting as written, cells near walls have a mean weight above 1 (an occupied cell
/// weighs e^gamma, 43 at gamma = 4). The clip at 1 keeps them no cheaper than unknown space, so that a host's
/// planner is not drawn along walls, and keeps omega within a factor of 2: the admissible heuristic below is then
/// within a factor of 2 of a straight motion's cost, where unclipped (omega from 1 / (1 + e^gamma) = 0.018) it would
/// be within a factor of 55 and tell BIT* and informed sampling little.
/// - Units and bounds: weighted metres. omega lies in [0.5, 1), so a path of planar length L costs between L / 2 and
///   L. Turning on the spot (a heading change alone) costs nothing.
/// - Comparison and combination are OMPL's defaults: costs add, smaller is better, identityCost() is 0,
///   infiniteCost() is +infinity. Every motion costs at least half its length, so appending a motion never makes a
///   path better: RRT*, PRM* and BIT* get the monotone, non-negative cost they require.
/// - Exact, so independent of interpolation: omega is constant over each map cell and the length of the motion's
///   curve inside each cell is computed exactly (nbv::traverseRay for straight motions, the crossings of the circle
///   with the grid lines for the arcs of Dubins and Reeds-Shepp motions; see MotionCurve). Splitting a straight
///   motion at any point, PathGeometric::interpolate() or dropping a state between collinear motions changes the
///   cost only by rounding (the tests hold it to 1e-12 relative); PathSimplifier changes it only where it changes
///   the path. In the car spaces a state inserted on a motion is reached by OMPL's own shortest word, which is the
///   rest of the same curve up to OMPL's solver precision (about 1e-8) except where two words tie: there the path
///   itself changes, and so may the cost.
/// - motionCostHeuristic() is 0.5 times the straight distance: admissible for every motion of every supported space,
///   as BIT* and informed sampling require. The cost-to-go heuristic (costToGo()) is the same to the nearest state of
///   a GoalState or GoalStates goal (GoalLazySamples too), consistent with it, as OMPL's rejection sampler needs when
///   BIT* asks it for the samples of a cost band (without it, BIT* kept only samples farther from the start than the
///   goal, and found no path around one wall in 3000 iterations). For any other goal it is 0: still admissible.
/// - The cost threshold is identityCost(), never met, so optimising planners refine until their termination
///   condition, as with OMPL's PathLengthOptimizationObjective; set another with setCostThreshold().
/// - Each cell's omega is computed the first time it is asked for and then kept, so costs a planner stored earlier
///   stay comparable with new ones; a map changed after that is seen by a new objective (the planners of this
///   project get one per problem). The gain functions read the map on every call.
class ExplorationGainObjective : public ompl::base::OptimizationObjective
{
public:
    /// The defaults are the paper's Table I; `samples` is ours (see OvershootRRT::setGainSamples).
    struct Params
    {
        double lambda{0.5};                             ///< distance weight of eq. 4
        double gamma{4.0};                              ///< occupancy weight of eq. 5
        double radius_m{0.3};                           ///< radius of the disk eq. 6 samples (m)
        unsigned int samples{32};                       ///< cells eq. 6 samples per state; at least 1
        CellWeighting weighting{CellWeighting::Paper};  ///< eq. 5 as written, or the named variant
    };

    /// The objective over `map` for states of `si`, with `params`. Throws std::invalid_argument when
    /// `params.samples` is 0 or `si`'s space is not one StatePosition accepts.
    ExplorationGainObjective(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                             const Params &params);
    /// The same with the paper's parameters.
    ExplorationGainObjective(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map);
    ~ExplorationGainObjective() override;

    /// The parameters in use.
    const Params &params() const { return params_; }

    /// @name The paper's gain (eqs. 4 to 6): larger is better; for the overshoot RRT, not OMPL costs
    ///@{
    /// G of eqs. 5 and 6 at a position.
    double cellGain(const nbv::Position &position_m) const;
    /// The weight of one cell of occupancy probability p (eq. 5).
    double cellWeight(double probability) const;
    /// G at the state's position.
    double stateGain(const ompl::base::State *state) const;
    /// What eq. 4 adds to a branch's gain for the node `to` reached from `from`: G(to) exp(-lambda |to - from|).
    double nodeGain(const ompl::base::State *from, const ompl::base::State *to) const;
    ///@}

    /// @name The information-weighted length (minimised): what OMPL planners optimise
    ///@{
    /// omega of a map cell: 1 / (1 + min(G(centre of the cell) / n, 1)), in [0.5, 1).
    double weightPerMetre(const nbv::Index &cell) const;
    /// The smallest omega any cell can have: 0.5.
    static constexpr double minWeightPerMetre() { return kMinWeightPerMetre; }
    /// omega of the cell under the state.
    ompl::base::Cost stateCost(const ompl::base::State *state) const override;
    /// The integral of omega along the curve of the motion from `from` to `to` (weighted metres).
    ompl::base::Cost motionCost(const ompl::base::State *from, const ompl::base::State *to) const override;
    /// minWeightPerMetre() times the straight distance between the positions (less 1e-12 of it, for rounding):
    /// never more than motionCost().
    ompl::base::Cost motionCostHeuristic(const ompl::base::State *from, const ompl::base::State *to) const override;
    ///@}

private:
    class WeightCache;

    /// The mean cell weight at which omega stops falling: that of an unknown cell.
    static constexpr double kUnknownCellWeight = 1.0;
    static constexpr double kMinWeightPerMetre = 1.0 / (1.0 + kUnknownCellWeight);

    /// The cost-to-go heuristic: motionCostHeuristic() to the nearest state of a GoalState or GoalStates goal, 0 for
    /// any other goal.
    ompl::base::Cost goalCostHeuristic(const ompl::base::State *state, const ompl::base::Goal *goal) const;
    /// omega of a cell from the map, without the cache.
    double computeWeightPerMetre(const nbv::Index &cell) const;
    /// The integral of omega along the segment from `from_m` to `to_m`.
    double straightCost(const nbv::Position &from_m, const nbv::Position &to_m) const;
    /// The integral of omega along an arc.
    double arcCost(const CurvePiece &arc) const;

    std::shared_ptr<const nbv::OccupancyMap> map_;
    Params params_;
    StatePosition position_;
    MotionCurve curve_;
    std::unique_ptr<WeightCache> weights_;
};

}  // namespace nbv_ompl
