#pragma once

#include <cstddef>

#include "nbv/Types.hpp"

namespace nbv
{
/// The placement of a 2D raster in the world: origin of cell (0, 0)'s lower-left corner, cell size and extent.
/// Cell (i, j) covers [origin + i * resolution, origin + (i + 1) * resolution) along each axis.
class GridGeometry
{
public:
    GridGeometry() = default;
    /// Throws std::invalid_argument when the resolution is not positive or the size is not positive.
    GridGeometry(const Position &origin_m, double resolution_m, int width_cells, int height_cells);

    /// The smallest grid of cells of `resolution_m`, aligned to multiples of the resolution, that covers the box.
    static GridGeometry covering(const Position &min_m, const Position &max_m, double resolution_m);

    const Position &origin() const { return origin_m_; }
    double resolution() const { return resolution_m_; }
    int width() const { return width_; }
    int height() const { return height_; }
    std::size_t cellCount() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }
    double cellArea() const { return resolution_m_ * resolution_m_; }
    Position minCorner() const { return origin_m_; }
    Position maxCorner() const { return origin_m_ + Position(width_, height_) * resolution_m_; }

    bool contains(const Index &index) const
    {
        return index.x() >= 0 && index.y() >= 0 && index.x() < width_ && index.y() < height_;
    }
    bool containsPoint(const Position &position_m) const { return contains(indexOf(position_m)); }

    /// The cell holding a position; may lie outside the grid (check with contains()).
    Index indexOf(const Position &position_m) const
    {
        return ((position_m - origin_m_) / resolution_m_).array().floor().cast<int>();
    }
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
