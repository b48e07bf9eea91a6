#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "nbv/GridGeometry.hpp"

namespace nbv
{
namespace detail
{
/// The state of an Amanatides & Woo walk in cell units: the current cell, the last cell, and per axis the step
/// direction, the ray parameter of the next boundary and the parameter between two boundaries.
struct DdaWalk
{
    int cell[2];
    int last[2];
    int step[2];
    double t_max[2];
    double t_delta[2];

    /// `start` is the walk's first point and `direction` the whole segment, both in cell units.
    DdaWalk(const Eigen::Vector2d &start, const Eigen::Vector2d &direction, const Index &first_cell,
            const Index &last_cell)
    {
        for (int axis = 0; axis < 2; ++axis)
        {
            cell[axis] = first_cell[axis];
            last[axis] = last_cell[axis];
            if (direction[axis] > 0.0)
            {
                step[axis] = 1;
                t_delta[axis] = 1.0 / direction[axis];
                t_max[axis] = (cell[axis] + 1.0 - start[axis]) * t_delta[axis];
            }
            else if (direction[axis] < 0.0)
            {
                step[axis] = -1;
                t_delta[axis] = -1.0 / direction[axis];
                t_max[axis] = (start[axis] - cell[axis]) * t_delta[axis];
            }
            else
            {
                step[axis] = 0;
                t_delta[axis] = std::numeric_limits<double>::infinity();
                t_max[axis] = std::numeric_limits<double>::infinity();
            }
        }
    }

    /// The number of cell boundaries between the first and the last cell: known in advance, so that counting them
    /// keeps the walk from drifting past the end.
    int boundaries() const { return std::abs(last[0] - cell[0]) + std::abs(last[1] - cell[1]); }

    /// Crosses the next boundary; returns the axis it crossed.
    int advance()
    {
        int axis = t_max[0] < t_max[1] ? 0 : 1;
        if (cell[axis] == last[axis])  // rounding must never carry the walk past the end cell on one axis
            axis = 1 - axis;
        cell[axis] += step[axis];
        t_max[axis] += t_delta[axis];
        return axis;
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
template <typename Visitor>
bool traverseRay(const GridGeometry &grid, const Position &from_m, const Position &to_m, Visitor &&visit)
{
    const Eigen::Vector2d start = (from_m - grid.origin()) / grid.resolution();
    const Eigen::Vector2d end = (to_m - grid.origin()) / grid.resolution();
    detail::DdaWalk walk(start, end - start, detail::floorIndex(start), detail::floorIndex(end));
    int remaining = walk.boundaries();
    if (!visit(Index(walk.cell[0], walk.cell[1])))
        return false;
    while (remaining-- > 0)
    {
        walk.advance();
        if (!visit(Index(walk.cell[0], walk.cell[1])))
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

    const std::ptrdiff_t stride[2] = {1, static_cast<std::ptrdiff_t>(grid.width())};
    std::ptrdiff_t linear = walk.cell[1] * stride[1] + walk.cell[0];
    int remaining = walk.boundaries();
    if (!visit(static_cast<std::size_t>(linear)))
        return false;
    while (remaining-- > 0)
    {
        const int axis = walk.advance();
        linear += walk.step[axis] * stride[axis];
        if (!visit(static_cast<std::size_t>(linear)))
            return false;
    }
    return ends_inside;
}

}  // namespace nbv
