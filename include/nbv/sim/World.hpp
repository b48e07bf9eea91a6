#pragma once

#include <cstdint>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/Types.hpp"

namespace nbv
{
/// The simulated ground truth: a 2D grid in which every cell is either free or a wall. Everything outside the grid
/// counts as wall, so a robot can never leave the world.
class World
{
public:
    World() = default;
    /// `walls` holds one flag per cell, row-major, row 0 at the bottom (smallest y).
    World(const GridGeometry &geometry, std::vector<std::uint8_t> walls);

    /// The same walls moved by `offset_m` (the grid's origin moved; nothing is resampled).
    World translated(const Position &offset_m) const;

    /// The grid of the ground truth.
    const GridGeometry &geometry() const { return geometry_; }
    /// True for a wall cell and for any cell outside the grid.
    bool isWall(const Index &cell) const { return !geometry_.contains(cell) || walls_[geometry_.linear(cell)] != 0; }
    /// True when the cell holding a position is a wall.
    bool isWallAt(const Position &position_m) const { return isWall(geometry_.indexOf(position_m)); }
    /// True when a disk of `radius_m` about `center_m` overlaps a wall cell (exact disk-square test).
    bool diskCollides(const Position &center_m, double radius_m) const;
    /// Distance from `origin_m` along `angle_rad` to the first wall, or +infinity if there is none within
    /// `max_range_m`. Exact for the grid's square cells.
    double castRay(const Position &origin_m, double angle_rad, double max_range_m) const;
    /// The same along a unit direction vector.
    double castRay(const Position &origin_m, const Position &direction, double max_range_m) const;
    /// The number of free cells.
    std::size_t freeCellCount() const;
    /// A lower bound on the distance from a point to the nearest wall (0 inside a wall or outside the grid).
    double freeRadius(const Position &point_m) const;

private:
    void computeCellFreeRadii();
    /// Marks a wall cell in cell_free_radius_m_, so that the ray caster learns both facts from one look-up.
    static constexpr float kWallMark = -1.f;
    /// A lower bound on the distance from any point of a cell's closed square to the nearest wall or the grid's
    /// edge; kWallMark for a wall cell and for any cell outside the grid.
    double cellFreeRadius(const Index &cell) const
    {
        return geometry_.contains(cell) ? cell_free_radius_m_[geometry_.linear(cell)] : kWallMark;
    }

    GridGeometry geometry_;
    std::vector<std::uint8_t> walls_;
    std::vector<float> wall_distance_m_;     // from each cell centre to the nearest wall cell centre
    std::vector<float> cell_free_radius_m_;  // see cellFreeRadius()
};

}  // namespace nbv
