#include "nbv/sim/World.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nbv/common/DistanceTransform.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/common/RayTraversal.hpp"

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

World::World(const GridGeometry &geometry, std::vector<std::uint8_t> walls)
  : geometry_(geometry), walls_(std::move(walls))
{
    if (walls_.size() != geometry_.cellCount())
        throw std::invalid_argument("world grid holds " + std::to_string(walls_.size()) + " cells, expected " +
                                    std::to_string(geometry_.cellCount()));
    wall_distance_m_.resize(walls_.size());
    for (std::size_t cell = 0; cell < walls_.size(); ++cell)
        wall_distance_m_[cell] = walls_[cell] ? 0.f : std::numeric_limits<float>::infinity();
    squaredDistanceTransform(wall_distance_m_, geometry_.width(), geometry_.height());
    for (float &distance : wall_distance_m_)
        distance = std::sqrt(distance) * static_cast<float>(geometry_.resolution());
    computeCellFreeRadii();
}

World World::translated(const Position &offset_m) const
{
    World moved = *this;
    moved.geometry_ =
        GridGeometry(geometry_.origin() + offset_m, geometry_.resolution(), geometry_.width(), geometry_.height());
    return moved;
}

void World::computeCellFreeRadii()
{
    // The same bound as freeRadius(), made to hold for every point of the cell's closed square: the ray caster
    // reads it per cell, without working out where in the cell it stands.
    const double resolution = geometry_.resolution();
    cell_free_radius_m_.resize(wall_distance_m_.size());
    for (int row = 0; row < geometry_.height(); ++row)
        for (int column = 0; column < geometry_.width(); ++column)
        {
            const std::size_t cell = geometry_.linear(Index(column, row));
            const int cells_to_edge =
                std::min({column, row, geometry_.width() - 1 - column, geometry_.height() - 1 - row});
            const double to_wall = wall_distance_m_[cell] - kSqrt2 * resolution;
            cell_free_radius_m_[cell] =
                walls_[cell] ? kWallMark
                             : static_cast<float>(std::max(0.0, std::min(to_wall, cells_to_edge * resolution)));
        }
}

double World::freeRadius(const Position &point_m) const
{
    const Index cell = geometry_.indexOf(point_m);
    if (!geometry_.contains(cell))
        return 0.0;
    // From any point of this cell to any point of the nearest wall cell is at least the distance between their
    // centres less two half diagonals; the world ends at the grid's edge.
    const double to_wall = wall_distance_m_[geometry_.linear(cell)] - kSqrt2 * geometry_.resolution();
    const Position low = point_m - geometry_.minCorner();
    const Position high = geometry_.maxCorner() - point_m;
    return std::max(0.0, std::min({to_wall, low.minCoeff(), high.minCoeff()}));
}

bool World::diskCollides(const Position &center_m, double radius_m) const
{
    const Index cell = geometry_.indexOf(center_m);
    if (geometry_.contains(cell))
    {
        // The clear-cut cases from the distance field. The square of the nearest wall centre comes within that
        // centre's distance less half a cell of this cell's centre.
        if (freeRadius(center_m) >= radius_m)
            return false;
        const double offset_m = (center_m - geometry_.centerOf(cell)).norm();
        if (wall_distance_m_[geometry_.linear(cell)] - 0.5 * geometry_.resolution() + offset_m < radius_m)
            return true;
    }
    return !forEachCellInDisk(geometry_, center_m, radius_m, [&](const Index &near) { return !isWall(near); });
}

double World::castRay(const Position &origin_m, double angle_rad, double max_range_m) const
{
    return castRay(origin_m, Position(std::cos(angle_rad), std::sin(angle_rad)), max_range_m);
}

double World::castRay(const Position &origin_m, const Position &direction, double max_range_m) const
{
    // Sphere tracing: leap through open space by the free radius of the current cell, and walk cell by cell
    // (exactly) only near walls. The hit is always the entry into the first wall cell, however the ray got there.
    const Position end = origin_m + max_range_m * direction;
    const double resolution = geometry_.resolution();
    double travelled = 0.0;
    while (travelled <= max_range_m)
    {
        const Position point = origin_m + travelled * direction;
        const double leap = cellFreeRadius(geometry_.indexOf(point));
        if (leap > resolution)
        {
            travelled += leap;
            continue;
        }
        double hit = std::numeric_limits<double>::infinity();
        bool open_again = false;
        traverseRay(geometry_, point, end,
                    [&](const Index &cell)
                    {
                        const double cell_leap = cellFreeRadius(cell);
                        if (cell_leap == kWallMark)
                        {
                            hit = entryDistance(geometry_, cell, origin_m, direction);
                            return false;
                        }
                        if (cell_leap > 2.0 * resolution)
                        {
                            // The bound holds on the cell's boundary too, so leaping from the entry point is safe.
                            travelled = entryDistance(geometry_, cell, origin_m, direction) + cell_leap;
                            open_again = true;
                            return false;
                        }
                        return true;
                    });
        if (!open_again)
            return hit <= max_range_m ? hit : std::numeric_limits<double>::infinity();
    }
    return std::numeric_limits<double>::infinity();
}

std::size_t World::freeCellCount() const
{
    return static_cast<std::size_t>(std::count(walls_.begin(), walls_.end(), 0));
}

}  // namespace nbv
