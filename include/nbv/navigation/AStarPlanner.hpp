#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "nbv/map/ClearanceMap.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// Settings of the global path planner.
struct AStarConfig
{
    /// Cells closer than this to an occupied cell are not entered (robot radius plus a margin for the cell size).
    double lethal_clearance_m{0.28};
    /// Below this clearance a cell costs more, so that paths keep to the middle of corridors.
    double comfort_clearance_m{0.6};
    /// Extra cost per metre at zero clearance margin, relative to the plain distance.
    double clearance_cost_weight{3.0};
    /// When the goal's cell is not traversable, the search ends at the first traversable cell this close to it.
    double goal_tolerance_m{0.3};
    /// Near the start the robot may be closer to a wall than lethal_clearance_m; it may leave through cells within
    /// escape_radius_m of the start that are no closer to a wall than it is, and never closer than this (the robot
    /// radius plus a hair).
    double escape_clearance_m{0.21};
    /// How far from the start (m) the escape allowance holds.
    double escape_radius_m{0.5};
};

/// A* on the map's slice: 8-connected, through known-free cells only, obstacles inflated through a ClearanceMap.
class AStarPlanner
{
public:
    /// A planner over `map`, inflated through `clearance`; both must outlive it.
    AStarPlanner(const OccupancyMap &map, const ClearanceMap &clearance, const AStarConfig &config = {});

    /// The settings in use.
    const AStarConfig &config() const { return config_; }
    /// A path from the start through cell centres to the goal (or, when the goal's cell is not traversable, to the
    /// nearest traversable cell within the goal tolerance), or nothing if the goal cannot be reached through known
    /// free space.
    std::optional<std::vector<Position>> plan(const Position &start_m, const Position &goal_m) const;
    /// Whether a cell may lie on a path (ignoring the escape allowance at the start).
    bool isTraversable(const Index &cell) const;

private:
    double stepPenalty(const Index &cell) const;

    const OccupancyMap &map_;
    const ClearanceMap &clearance_;
    AStarConfig config_;
    // Search buffers reused between calls; a cell's entries are valid when its stamp equals the search id.
    mutable std::vector<float> cost_to_come_;
    mutable std::vector<std::int32_t> parent_;
    mutable std::vector<std::uint32_t> stamp_;
    mutable std::vector<std::uint8_t> closed_;
    mutable std::uint32_t search_id_{0};
};

}  // namespace nbv
