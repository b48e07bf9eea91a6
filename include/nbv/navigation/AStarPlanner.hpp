#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "nbv/common/Footprint.hpp"
#include "nbv/common/GridSearch.hpp"
#include "nbv/map/ClearanceMap.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// Settings of the global path planner.
struct AStarConfig
{
    /// Below this clearance a cell costs more, so that paths keep to the middle of corridors.
    double comfort_clearance_m{0.6};
    /// Extra cost per metre at zero clearance margin, relative to the plain distance.
    double clearance_cost_weight{3.0};
    /// When the goal's cell is not traversable, the search ends at the first traversable cell this close to it.
    double goal_tolerance_m{0.3};
    /// Near the start the robot may be closer to a wall than the footprint's path clearance; it may leave
    /// through cells within this distance (m) of the start that are no closer to a wall than it is, and never closer
    /// than the footprint's escape clearance. When no cell next to the robot may be entered that way (it stands on a
    /// cell of its own in a gap its map now shows narrower than the path clearance), any cell within this distance
    /// that keeps the escape clearance will do.
    double escape_radius_m{0.5};
};

/// A* on the map's slice: 8-connected, through known-free cells only, obstacles inflated through a ClearanceMap by
/// the footprint's path clearance.
class AStarPlanner
{
public:
    /// A planner for a robot of `footprint` over `map`, inflated through `clearance`; both must outlive it. Throws
    /// std::invalid_argument when the clearance field stops short of the footprint's path clearance (no cell
    /// could be told traversable) or the footprint is not for the map's cell size.
    AStarPlanner(const OccupancyMap &map, const ClearanceMap &clearance, const Footprint &footprint,
                 const AStarConfig &config = {});

    /// The settings in use.
    const AStarConfig &config() const { return config_; }
    /// A path from the start through cell centres to the goal (or, when the goal's cell is not traversable, to the
    /// nearest traversable cell within the goal tolerance), or nothing if the goal cannot be reached through known
    /// free space.
    std::optional<std::vector<Position>> plan(const Position &start_m, const Position &goal_m) const;
    /// Whether a cell may lie on a path (ignoring the escape allowance at the start).
    bool isTraversable(const Index &cell) const;

private:
    /// What one search needs besides the buffers: its ends, the goal tolerance and the escape allowance.
    struct Search;
    double stepPenalty(const Index &cell) const;
    /// Whether no cell next to the search's start may be entered: the robot stands on a cell of its own.
    bool boxedIn(const Search &search) const;
    /// Runs the search; the reached cell (linear index), or -1.
    std::int32_t expand(const Search &search) const;
    /// Relaxes the step from `cell` to its neighbour `cell + step` (the open list gets the neighbour if it improved).
    template <typename OpenList>
    void relax(const Search &search, const Index &cell, std::int32_t cell_linear, const Index &step,
               OpenList &open) const;
    /// The path from the start to `reached`, its ends replaced by the exact start and (if it was reached) goal.
    std::vector<Position> tracePath(const Search &search, std::int32_t reached) const;

    const OccupancyMap &map_;
    const ClearanceMap &clearance_;
    Footprint footprint_;
    AStarConfig config_;
    // The search's bookkeeping, reused between calls.
    mutable GridSearch search_;
};

}  // namespace nbv
