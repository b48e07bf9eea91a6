#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "nbv/common/GridGeometry.hpp"

namespace nbv
{
namespace detail
{
/// The state of an Amanatides & Woo walk in cell units: the current cell, how many boundaries are left to cross
/// along each axis (known in advance, so that the walk never drifts past its last cell), the step directions, the
/// ray parameters of the next boundaries and the parameter between two boundaries.
struct DdaWalk
{
    int x, y;
    int remaining_x, remaining_y;
    // Their sum, the boundaries left: done() tests this one register. Testing the two counts made GCC 12 store both
    // and reload them as one 64-bit word on every step, a store-forwarding stall that cost most of a walk's time.
    int remaining;
    int step_x, step_y;
    double t_max_x, t_max_y;
    double t_delta_x, t_delta_y;

    /// `start` is the walk's first point and `direction` the whole segment, both in cell units.
    DdaWalk(const Eigen::Vector2d &start, const Eigen::Vector2d &direction, const Index &first_cell,
            const Index &last_cell)
      : x(first_cell.x())
      , y(first_cell.y())
      , remaining_x(std::abs(last_cell.x() - first_cell.x()))
      , remaining_y(std::abs(last_cell.y() - first_cell.y()))
      , remaining(remaining_x + remaining_y)
    {
        initAxis(start.x(), direction.x(), x, step_x, t_max_x, t_delta_x);
        initAxis(start.y(), direction.y(), y, step_y, t_max_y, t_delta_y);
    }

    bool done() const { return remaining == 0; }

    /// Crosses the next boundary; returns true when it was one along x.
    bool advance()
    {
        --remaining;
        if (remaining_y == 0 || (remaining_x != 0 && t_max_x < t_max_y))
        {
            x += step_x;
            t_max_x += t_delta_x;
            --remaining_x;
            return true;
        }
        y += step_y;
        t_max_y += t_delta_y;
        --remaining_y;
        return false;
    }

private:
    static void initAxis(double start, double direction, int cell, int &step, double &t_max, double &t_delta)
    {
        if (direction > 0.0)
        {
            step = 1;
            t_delta = 1.0 / direction;
            t_max = (cell + 1.0 - start) * t_delta;
        }
        else if (direction < 0.0)
        {
            step = -1;
            t_delta = -1.0 / direction;
            t_max = (start - cell) * t_delta;
        }
        else
        {
            step = 0;
            t_delta = std::numeric_limits<double>::infinity();
            t_max = std::numeric_limits<double>::infinity();
        }
    }
};

inline Index floorIndex(const Eigen::Vector2d &point)
{
    return Index(static_cast<int>(std::floor(point.x())), static_cast<int>(std::floor(point.y())));
}

}  // namespace detail

/// Visits, in order, every cell that the segment from `from_m` to `to_m` passes through (Amanatides & Woo, 1987),
/// starting with the cell of `from_m` and ending with the cell of `to_m`. The visitor is called as
/// `bool visit(const Index&)` and stops the walk by returning false. Cells outside the grid are visited too: the
/// visitor decides what they mean. Returns false when the visitor stopped the walk.
///
/// Ours rather than OctoMap's computeRayKeys: it walks the 2D slice (not 3D keys), stops when the visitor says so,
/// and never drifts past the last cell.
template <typename Visitor>
bool traverseRay(const GridGeometry &grid, const Position &from_m, const Position &to_m, Visitor &&visit)
{
    const Eigen::Vector2d start = (from_m - grid.origin()) / grid.resolution();
    const Eigen::Vector2d end = (to_m - grid.origin()) / grid.resolution();
    detail::DdaWalk walk(start, end - start, detail::floorIndex(start), detail::floorIndex(end));
    if (!visit(Index(walk.x, walk.y)))
        return false;
    while (!walk.done())
    {
        walk.advance();
        if (!visit(Index(walk.x, walk.y)))
            return false;
    }
    return true;
}

/// The fast path of traverseRay for rays that matter only inside the grid: clips the segment to the grid, then
/// visits the row-major linear indices of the cells it passes, in order. The visitor is `bool visit(std::size_t)`.
/// Returns true when the walk reached the cell of `to_m` inside the grid, false when the visitor stopped it, the
/// segment left the grid, or it misses the grid altogether.
template <typename Visitor>
bool traverseRayInGrid(const GridGeometry &grid, const Position &from_m, const Position &to_m, Visitor &&visit)
{
    const Eigen::Vector2d start = (from_m - grid.origin()) / grid.resolution();
    const Eigen::Vector2d direction = (to_m - from_m) / grid.resolution();
    const double size[2] = {static_cast<double>(grid.width()), static_cast<double>(grid.height())};

    // Liang-Barsky clipping against [0, width] x [0, height] in cell units.
    double t_in = 0.0;
    double t_out = 1.0;
    for (int axis = 0; axis < 2; ++axis)
    {
        if (direction[axis] == 0.0)
        {
            if (start[axis] < 0.0 || start[axis] >= size[axis])
                return false;
            continue;
        }
        double t_low = (0.0 - start[axis]) / direction[axis];
        double t_high = (size[axis] - start[axis]) / direction[axis];
        if (t_low > t_high)
            std::swap(t_low, t_high);
        t_in = std::max(t_in, t_low);
        t_out = std::min(t_out, t_high);
    }
    if (t_in > t_out)
        return false;
    const bool ends_inside = t_out >= 1.0;

    // The clipped end points may lie on the grid's edge: clamp their cells into the grid.
    const Eigen::Vector2d first = start + t_in * direction;
    const Index limit(grid.width() - 1, grid.height() - 1);
    const Index first_cell = detail::floorIndex(first).cwiseMax(Index::Zero()).cwiseMin(limit);
    const Index last_cell = detail::floorIndex(start + t_out * direction).cwiseMax(Index::Zero()).cwiseMin(limit);
    detail::DdaWalk walk(first, direction, first_cell, last_cell);

    const std::ptrdiff_t row_step = static_cast<std::ptrdiff_t>(walk.step_y) * grid.width();
    std::ptrdiff_t linear = static_cast<std::ptrdiff_t>(walk.y) * grid.width() + walk.x;
    if (!visit(static_cast<std::size_t>(linear)))
        return false;
    while (!walk.done())
    {
        linear += walk.advance() ? walk.step_x : row_step;
        if (!visit(static_cast<std::size_t>(linear)))
            return false;
    }
    return ends_inside;
}

}  // namespace nbv
