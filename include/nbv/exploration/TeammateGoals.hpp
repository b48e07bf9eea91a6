#pragma once

#include <cstdint>
#include <vector>

#include "nbv/common/GridSearch.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// Where a robot's teammates are headed, as the share of a view they will see too: the utility reduction of Burgard
/// et al. (T-RO 2005), with the visibility falling linearly from 1 at a teammate's goal to 0 at `radius_m` of path
/// through the known free cells of the map (not of straight line: a view behind a wall sees other rooms).
class TeammateGoals
{
public:
    /// Measures the paths from `goals_m` over `map` as it is now (which must outlive the measure), up to
    /// `radius_m`; the buffers of the last measure are reused, so a measure costs what the paths within the radius
    /// cost.
    void measure(const OccupancyMap &map, const std::vector<Position> &goals_m, double radius_m);

    /// The share of a view from `position_m` that a teammate at its goal sees too (0 beyond the radius, or off the
    /// known free cells the goals reach).
    double overlap(const Position &position_m) const;
    /// overlap() as a detour (m): the radius at a teammate's goal.
    double detour(const Position &position_m) const { return radius_m_ * overlap(position_m); }

private:
    const GridGeometry *grid_{nullptr};
    double radius_m_{0.0};
    GridSearch search_;
};

}  // namespace nbv
