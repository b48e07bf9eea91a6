#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/GridSearch.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/MapChangeTracker.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// A coarse lattice over a map for travel distances between many places (a tour's cost matrix): a lattice cell,
/// a square of whole map cells, is passable when the robot may stand at the centre of one of its map cells.
/// Passability is kept incrementally: update() re-checks only the lattice cells near where the map changed
/// (MapChangeTracker), so its cost follows what a scan changed, not the map's size. Distances are Dijkstra's over
/// passable cells (8-connected, no corner cutting); they estimate, from above up to a lattice cell's size, the
/// routes on the map's own cells, which the planners still search before they answer.
class TravelLattice
{
public:
    /// Where the robot may stand: the centre of a known-free map cell is given.
    using CanStand = std::function<bool(const Position &)>;

    /// Lattice cells of `cell_size_m`, rounded to a whole number of map cells (at least one). Throws
    /// std::invalid_argument when it is not positive.
    explicit TravelLattice(double cell_size_m = 0.25);

    /// Brings passability up to date with `map`: every lattice cell within `reach_m` (how far from the robot's
    /// centre a map cell can change whether it may stand there: its radius) of a changed map cell is re-checked
    /// with `can_stand`.
    void update(const OccupancyMap &map, double reach_m, const CanStand &can_stand);
    /// Forgets everything: the next update() checks the whole map.
    void clear();

    /// The lattice's grid (after the first update()).
    const GridGeometry &geometry() const { return lattice_; }
    /// The lattice cell (linear index) holding `position_m`, or nothing outside the lattice.
    std::optional<std::size_t> cellOf(const Position &position_m) const;
    /// True for a lattice cell where the robot may stand.
    bool passable(std::size_t cell) const { return passable_[cell] != 0; }
    /// The passable lattice cell nearest to `position_m` within `radius_m`, or nothing.
    std::optional<std::size_t> passableCellNear(const Position &position_m, double radius_m) const;

    /// Dijkstra's search from the lattice cell of `from_m` (taken as passable, so that a robot against a wall still
    /// has distances), until every cell of `targets` is settled or nothing is left. Returns false when `from_m` lies
    /// outside the lattice.
    bool search(const Position &from_m, const std::vector<std::size_t> &targets);
    /// The last search's distance (m) to `cell`; +infinity when it did not reach it.
    float distance(std::size_t cell) const { return search_.cost(cell); }
    /// The point `distance_m` along the last search's route to a reached `cell` (the cell's centre when the route is
    /// shorter): where that route heads from its start.
    Position pointAlongRouteTo(std::size_t cell, double distance_m) const;

private:
    void recheck(const OccupancyMap &map, const CellBox &lattice_box, const CanStand &can_stand);
    bool anyStandingPlace(const OccupancyMap &map, std::size_t lattice_cell, const CanStand &can_stand) const;

    double cell_size_m_;
    int factor_{1};  // map cells per lattice cell along an axis
    GridGeometry lattice_;
    MapChangeTracker changes_;
    std::vector<std::uint8_t> passable_;
    std::vector<std::uint32_t> checked_;  // per lattice cell: the update that re-checked it last
    std::uint32_t update_count_{0};
    GridSearch search_;
};

}  // namespace nbv
