#pragma once

#include <cstddef>
#include <string>

#include "nbv/common/Types.hpp"

namespace nbv
{
/// The one cap on the size of a world, in cells, that every loader checks against a file's header (and, where the
/// format allows, against the file's size) before it allocates anything: 25 M cells, 5000 x 5000, a square of 250 m
/// at 5 cm per cell (the bundled maps have at most 0.4 M). Images and octree slices fall under the same cap because
/// each pixel or column becomes one cell (a rotated map_server image is checked once more after resampling), and so
/// does the episode's own map, which is laid over the world at its own cell size.
/// Why this size: the ground truth keeps a wall flag and a float wall distance per cell and is set up (distance
/// transform, start-pose search) in a few seconds at the cap; a 197-byte octree asking for 67 M cells took 28 s
/// before its episode's map ended in std::bad_alloc, which names no file. A file asking for more is refused with its
/// size instead. A caller may lower the cap for a load of its own (checkWorldCells()'s `max_cells`, as
/// loadOctoMapWorld() passes it on), never raise it.
constexpr std::size_t kMaxWorldCells = 25'000'000u;

/// Throws std::invalid_argument "<what> of W x H cells is larger than the cap of 25000000 cells on a world" when
/// width x height exceeds the cap: kMaxWorldCells, or `max_cells` where a caller lowers it (a fuzzer, a test, a host
/// with little memory); a `max_cells` above kMaxWorldCells counts as kMaxWorldCells, and the message names the cap
/// that applied. Takes doubles so that a size read from a file or computed from metres is checked before anything
/// casts it to int; NaN, infinity and negative sizes are refused too.
void checkWorldCells(double width_cells, double height_cells, const std::string &what,
                     std::size_t max_cells = kMaxWorldCells);

/// Whether two cell sizes are the same up to rounding (a relative 1e-9): the one test of every place where two grids
/// must share their cells (a map and its footprint, an initial map and the episode's, a source and its bounds).
bool sameResolution(double a_m, double b_m);

/// The placement of a 2D raster in the world: origin of cell (0, 0)'s lower-left corner, cell size and extent.
/// Cell (i, j) covers [origin + i * resolution, origin + (i + 1) * resolution) along each axis.
class GridGeometry
{
public:
    /// An empty grid (no cells).
    GridGeometry() = default;
    /// Throws std::invalid_argument when the resolution is not a positive finite number, the size is not positive,
    /// or the origin is not finite or lies more than 2^31 cells from (0, 0) (where cells stop being told apart).
    GridGeometry(const Position &origin_m, double resolution_m, int width_cells, int height_cells);

    /// The smallest grid of cells of `resolution_m`, aligned to multiples of the resolution, that covers the box.
    /// Throws std::invalid_argument, before any cast to int, when the corners or the resolution are not finite or
    /// the box reaches more than 2^31 cells from (0, 0): no grid of int indices covers it.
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
