#pragma once

#include <memory>
#include <string>

#include <ompl/base/OptimizationObjective.h>

#include "nbv/map/OccupancyMap.hpp"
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

/// The paper's exploration gain (eqs. 4 to 6) as a maximising OMPL objective.
///
/// The gain of a state x is G(x) = sum over n cells m_i sampled uniformly in the disk of radius r about x of
/// w(p(m_i)); the gain of a motion from x_{k-1} to x_k is G(x_k) exp(-lambda |x_k - x_{k-1}|); costs add along a
/// path, and a larger cost is better. The n samples are drawn from a generator seeded with the state's map cell, so
/// the same state always has the same gain (an objective must be a function) and runs are reproducible.
class ExplorationGainObjective : public ompl::base::OptimizationObjective
{
public:
    /// The defaults are the paper's Table I; `samples` is ours (see OvershootRRT::setGainSamples).
    struct Params
    {
        double lambda{0.5};                             ///< distance weight of eq. 4
        double gamma{4.0};                              ///< occupancy weight of eq. 5
        double radius_m{0.3};                           ///< radius of the disk eq. 6 samples (m)
        unsigned int samples{32};                       ///< cells eq. 6 samples per state
        CellWeighting weighting{CellWeighting::Paper};  ///< eq. 5 as written, or the named variant
    };

    /// The gain over `map` for states of `si`, with `params`.
    ExplorationGainObjective(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                             const Params &params);
    /// The same with the paper's parameters.
    ExplorationGainObjective(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map);

    /// The parameters in use.
    const Params &params() const { return params_; }

    /// G of eq. 5 at a position.
    double cellGain(const nbv::Position &position_m) const;
    /// The weight of one cell of occupancy probability p.
    double cellWeight(double probability) const;
    /// G at the state's position.
    double stateGain(const ompl::base::State *state) const;
    /// What eq. 4 adds to a branch's gain for the node `to` reached from `from`: G(to) exp(-lambda |to - from|).
    double nodeGain(const ompl::base::State *from, const ompl::base::State *to) const;

    /// A larger gain is better.
    bool isCostBetterThan(ompl::base::Cost a, ompl::base::Cost b) const override { return a.value() > b.value(); }
    /// G (eq. 5) at the state's position.
    ompl::base::Cost stateCost(const ompl::base::State *state) const override;
    /// G(to) exp(-lambda |to - from|) (eq. 4).
    ompl::base::Cost motionCost(const ompl::base::State *from, const ompl::base::State *to) const override;
    /// Gains add along a path.
    ompl::base::Cost combineCosts(ompl::base::Cost a, ompl::base::Cost b) const override
    {
        return ompl::base::Cost(a.value() + b.value());
    }
    /// No gain: 0.
    ompl::base::Cost identityCost() const override { return ompl::base::Cost(0.0); }
    /// The worst value a gain can have: minus infinity.
    ompl::base::Cost infiniteCost() const override;

private:
    std::shared_ptr<const nbv::OccupancyMap> map_;
    Params params_;
    StatePosition position_;
};

}  // namespace nbv_ompl
