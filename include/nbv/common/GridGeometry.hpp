#pragma once

#include <cstddef>

#include "nbv/common/Types.hpp"

namespace nbv
{
/// The placement of a 2D raster in the world: origin of cell (0, 0)'s lower-left corner, cell size and extent.
/// Cell (i, j) covers [origin + i * resolution, origin + (i + 1) * resolution) along each axis.
class GridGeometry
{
public:
    /// An empty grid (no cells).
    GridGeometry() = default;
    /// Throws std::invalid_argument when the resolution is not positive or the size is not positive.
    GridGeometry(const Position &origin_m, double resolution_m, int width_cells, int height_cells);

    /// The smallest grid of cells of `resolution_m`, aligned to multiples of the resolution, that covers the box.
    static GridGeometry covering(const Position &min_m, const Position &max_m, double resolution_m);

    /// The lower-left corner of cell (0, 0).
    const Position &origin() const { return origin_m_; }
    /// The side of a cell (m).
    double resolution() const { return resolution_m_; }
    /// Cells along x.
    int width() const { return width_; }
    /// Cells along y.
    int height() const { return height_; }
    /// width() x height().
    std::size_t cellCount() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }
    /// The area of one cell (m^2).
    double cellArea() const { return resolution_m_ * resolution_m_; }
    /// The grid's lower-left corner, the origin.
    Position minCorner() const { return origin_m_; }
    /// The grid's upper-right corner.
    Position maxCorner() const { return origin_m_ + Position(width_, height_) * resolution_m_; }

    /// True for a cell inside the grid.
    bool contains(const Index &index) const
    {
        return index.x() >= 0 && index.y() >= 0 && index.x() < width_ && index.y() < height_;
    }
    /// True for a position inside the grid.
    bool containsPoint(const Position &position_m) const { return contains(indexOf(position_m)); }

    /// The cell holding a position; may lie outside the grid (check with contains()).
    Index indexOf(const Position &position_m) const
    {
        return ((position_m - origin_m_) / resolution_m_).array().floor().cast<int>();
    }
    /// The centre of a cell.
    Position centerOf(const Index &index) const
    {
        return origin_m_ + (index.cast<double>() + Position(0.5, 0.5)) * resolution_m_;
    }
    /// Row-major linear index of a cell inside the grid.
    std::size_t linear(const Index &index) const
    {
        return static_cast<std::size_t>(index.y()) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(index.x());
    }
    /// The cell of a row-major linear index.
    Index indexOfLinear(std::size_t linear_index) const
    {
        return {static_cast<int>(linear_index % static_cast<std::size_t>(width_)),
                static_cast<int>(linear_index / static_cast<std::size_t>(width_))};
    }

private:
    Position origin_m_{0.0, 0.0};
    double resolution_m_{0.05};
    int width_{0};
    int height_{0};
};

}  // namespace nbv
