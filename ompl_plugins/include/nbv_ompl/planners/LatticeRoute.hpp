#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "nbv/common/GridSearch.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
class MapValidityChecker;

/// Routes from a start through the valid states of a SpaceInformation, on the lattice of the map's cell centres
/// (8-connected): how the frontier planners turn the frontier they chose into a path a host can execute.
///
/// route() runs A* from the start over the cells where a state is valid; a step is taken only when it is a motion
/// the SpaceInformation accepts (SpaceInformation::checkMotion). With a MapValidityChecker in a space of straight
/// motions, a step between two cells whose footprints, grown by half a cell diagonal, are known free needs no motion
/// check: every footprint along it lies inside those. The route is then shortened where straight motions allow.
/// With any other checker or space every cell and step is checked by the SpaceInformation itself. The work is
/// proportional to the cells the search touches, not to the map.
class LatticeRoute
{
public:
    /// Routes for `si` over the cells of `map` (which `si`'s states are checked against; it must outlive this).
    LatticeRoute(const ompl::base::SpaceInformationPtr &si, const nbv::OccupancyMap &map);
    ~LatticeRoute();
    LatticeRoute(const LatticeRoute &) = delete;
    LatticeRoute &operator=(const LatticeRoute &) = delete;

    /// The route from `start` to the first cell `is_target` accepts, start first, found by A* guided by the
    /// distance to `aim_m` less `aim_radius_m` (the shortest route when every target lies within that radius of the
    /// aim). Every state after the start is valid and every motion passes checkMotion, in the map's slice (the
    /// planner checks the path again before it publishes it). Nothing when no target can be reached or `ptc`
    /// stopped the search first (stopped() says which).
    std::optional<ompl::geometric::PathGeometric> route(const ompl::base::State *start, const nbv::Position &aim_m,
                                                        double aim_radius_m,
                                                        const std::function<bool(const nbv::Index &)> &is_target,
                                                        const ompl::base::PlannerTerminationCondition &ptc);
    /// True when a state at the centre of `cell` keeps half a cell diagonal more than the footprint from every cell
    /// that is not known free (with a host's checker or curved motions: when it is valid): a view a navigator that
    /// keeps a margin from walls can reach.
    bool isRoomy(const nbv::Index &cell);
    /// Forgets what the searches learned from the map: the footprint tests' verdicts
    /// (nbv::FootprintChecker::forgetVerdicts()) and the cells the start reaches. Call it when the map has changed.
    void forgetMap();
    /// True when a search from `start` since forgetMap() ran out of cells without finding its target, so that
    /// reaches() knows every cell a route from `start` can end in. Only with our checker in a space of straight
    /// motions, where whether a step is taken does not depend on the route to it.
    bool knowsReach(const ompl::base::State *start) const;
    /// When knowsReach(): true when a route from that start can end in `cell`.
    bool reaches(std::size_t cell) const { return reached_[cell] != 0; }
    /// True when the termination condition stopped the last route() search.
    bool stopped() const { return stopped_; }

private:
    enum CellClass : std::uint8_t
    {
        kUnclassified = 0,
        kBlocked,
        kValid,
        kSafe  ///< valid with the footprint grown by half a cell diagonal
    };
    CellClass classify(std::size_t cell);
    bool acceptStep(std::size_t from, const ompl::base::State *from_state, std::size_t to, ompl::base::State *to_state);
    void setCellState(ompl::base::State *state, std::size_t cell, double yaw) const;
    nbv::Position centerOf(std::size_t cell) const;
    void forget();
    ompl::geometric::PathGeometric pathTo(std::size_t cell) const;
    ompl::geometric::PathGeometric shortcut(const std::vector<std::size_t> &cells) const;

    ompl::base::SpaceInformationPtr si_;
    const nbv::OccupancyMap &map_;
    StatePosition position_;
    const MapValidityChecker *checker_;  // ours, or null for a host's checker
    bool fast_;                          // our checker in a space of straight motions
    std::unique_ptr<nbv::FootprintChecker> grown_footprint_;
    ompl::base::State *start_{nullptr};
    bool stopped_{false};
    // Distances (m), parents and settled cells of the last search; a cell reached from the start state has no parent.
    nbv::GridSearch search_;
    // Per cell, the class the last search gave it (touched_ lists the classified cells, to reset them), and the
    // heading with which it was reached.
    std::vector<std::uint8_t> class_;
    std::vector<std::size_t> touched_;
    std::vector<float> yaw_rad_;
    // The cells a search from start_ settled when it ran out of cells: all that start reaches, until forgetMap().
    std::vector<std::uint8_t> reached_;
    bool reach_known_{false};
};

}  // namespace nbv_ompl
