#include "nbv/World.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nbv/GridDisk.hpp"
#include "nbv/RayTraversal.hpp"

namespace nbv
{
namespace
{
/// Distance along a unit ray at which it enters an axis-aligned cell square (slab test; 0 if it starts inside).
double entryDistance(const GridGeometry &grid, const Index &cell, const Position &origin_m, const Position &direction)
{
    const Position low = grid.origin() + cell.cast<double>() * grid.resolution();
    const Position high = low + Position::Constant(grid.resolution());
    double t_enter = 0.0;
    for (int axis = 0; axis < 2; ++axis)
    {
        if (direction[axis] == 0.0)
            continue;
        const double t_low = (low[axis] - origin_m[axis]) / direction[axis];
        const double t_high = (high[axis] - origin_m[axis]) / direction[axis];
        t_enter = std::max(t_enter, std::min(t_low, t_high));
    }
    return t_enter;
}

}  // namespace

World::World(const GridGeometry &geometry, std::vector<std::uint8_t> walls) : geometry_(geometry), walls_(std::move(walls))
{
    if (walls_.size() != geometry_.cellCount())
        throw std::invalid_argument("world grid holds " + std::to_string(walls_.size()) + " cells, expected " +
                                    std::to_string(geometry_.cellCount()));
}

bool World::diskCollides(const Position &center_m, double radius_m) const
{
    return !forEachCellInDisk(geometry_, center_m, radius_m, [&](const Index &cell) { return !isWall(cell); });
}

double World::castRay(const Position &origin_m, double angle_rad, double max_range_m) const
{
    const Position direction(std::cos(angle_rad), std::sin(angle_rad));
    double range = std::numeric_limits<double>::infinity();
    traverseRay(geometry_, origin_m, origin_m + max_range_m * direction, [&](const Index &cell) {
        if (!isWall(cell))
            return true;
        range = entryDistance(geometry_, cell, origin_m, direction);
        return false;
    });
    return range <= max_range_m ? range : std::numeric_limits<double>::infinity();
}

std::size_t World::freeCellCount() const { return static_cast<std::size_t>(std::count(walls_.begin(), walls_.end(), 0)); }

}  // namespace nbv
