#pragma once

#include <cstdint>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
class MapValidityChecker;

/// Shortest routes from a start through the valid states of a SpaceInformation, on the lattice of the map's cell
/// centres (8-connected): how the frontier planners turn the frontier they chose into a path a host can execute.
///
/// explore() runs Dijkstra from the start over the cells where a state is valid; a step is taken only when it is a
/// motion the SpaceInformation accepts (SpaceInformation::checkMotion). With a MapValidityChecker in a space of
/// straight motions two shortcuts keep this fast and exact for the slice: a distance transform of the cells that are
/// not known free decides most cells at once, and a step between two cells whose footprints, grown by half a cell
/// diagonal, are known free needs no motion check (every footprint along it lies inside those). routeTo() then
/// shortens the route where straight motions allow. With any other checker or space every cell and step is checked
/// by the SpaceInformation itself.
class LatticeRoute
{
public:
    /// Routes for `si` over the cells of `map` (which `si`'s states are checked against).
    LatticeRoute(const ompl::base::SpaceInformationPtr &si, const nbv::OccupancyMap &map);
    ~LatticeRoute();
    LatticeRoute(const LatticeRoute &) = delete;
    LatticeRoute &operator=(const LatticeRoute &) = delete;

    /// Dijkstra from `start` over the lattice until every reachable cell is reached; false when `ptc` stopped it
    /// first (what was reached by then stays usable).
    bool explore(const ompl::base::State *start, const ompl::base::PlannerTerminationCondition &ptc);
    /// True when a route to the centre of `cell` was found.
    bool reached(const nbv::Index &cell) const;
    /// Length (m) of the lattice route from the start to the centre of `cell`; infinity when it was not reached.
    double distance(const nbv::Index &cell) const;
    /// The route from the start to the centre of a reached `cell`, start first; every state after the start is
    /// valid and every motion passes checkMotion (in the map's slice; the planner checks the path again before it
    /// publishes it).
    ompl::geometric::PathGeometric routeTo(const nbv::Index &cell) const;

private:
    enum CellClass : std::uint8_t
    {
        kUnclassified = 0,
        kBlocked,
        kValid,
        kSafe  ///< valid with the footprint grown by half a cell diagonal
    };
    CellClass classify(std::size_t cell) const;
    CellClass classifyByClearance(std::size_t cell) const;
    void computeWallDistances();
    bool acceptStep(std::size_t from, const ompl::base::State *from_state, std::size_t to,
                    ompl::base::State *to_state) const;
    void setCellState(ompl::base::State *state, std::size_t cell, double yaw) const;
    std::vector<std::size_t> cellsTo(std::size_t cell) const;
    ompl::geometric::PathGeometric shortcut(const std::vector<std::size_t> &cells) const;

    static constexpr std::int32_t kNoParent = -1;
    static constexpr std::int32_t kStartParent = -2;

    ompl::base::SpaceInformationPtr si_;
    const nbv::OccupancyMap &map_;
    StatePosition position_;
    const MapValidityChecker *checker_;  // ours, or null for a host's checker
    bool fast_;                          // our checker in a space of straight motions
    double robot_radius_m_{0.0};
    ompl::base::State *start_{nullptr};
    std::vector<float> wall_distance_m_;  // centre to the nearest cell centre that is not known free
    mutable std::vector<std::uint8_t> class_;
    std::vector<float> distance_m_;
    std::vector<std::int32_t> parent_;
    std::vector<float> yaw_rad_;
};

}  // namespace nbv_ompl
