#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "nbv/GridGeometry.hpp"

namespace nbv
{
/// Visits, in order, every cell that the segment from `from_m` to `to_m` passes through (Amanatides & Woo, 1987),
/// starting with the cell of `from_m` and ending with the cell of `to_m`. The visitor is called as
/// `bool visit(const Index&)` and stops the walk by returning false. Cells outside the grid are visited too: the
/// visitor decides what they mean. Returns false when the visitor stopped the walk.
template <typename Visitor>
bool traverseRay(const GridGeometry &grid, const Position &from_m, const Position &to_m, Visitor &&visit)
{
    const double resolution = grid.resolution();
    const Eigen::Vector2d start = (from_m - grid.origin()) / resolution;
    const Eigen::Vector2d end = (to_m - grid.origin()) / resolution;
    Index cell(static_cast<int>(std::floor(start.x())), static_cast<int>(std::floor(start.y())));
    const Index last(static_cast<int>(std::floor(end.x())), static_cast<int>(std::floor(end.y())));
    const Eigen::Vector2d direction = end - start;

    int step[2];
    double t_max[2];
    double t_delta[2];
    for (int axis = 0; axis < 2; ++axis)
    {
        if (direction[axis] > 0.0)
        {
            step[axis] = 1;
            t_delta[axis] = 1.0 / direction[axis];
            t_max[axis] = (std::floor(start[axis]) + 1.0 - start[axis]) * t_delta[axis];
        }
        else if (direction[axis] < 0.0)
        {
            step[axis] = -1;
            t_delta[axis] = -1.0 / direction[axis];
            t_max[axis] = (start[axis] - std::floor(start[axis])) * t_delta[axis];
        }
        else
        {
            step[axis] = 0;
            t_delta[axis] = std::numeric_limits<double>::infinity();
            t_max[axis] = std::numeric_limits<double>::infinity();
        }
    }

    // The number of cell boundaries crossed is known in advance; counting them avoids drifting past the end.
    int remaining = std::abs(last.x() - cell.x()) + std::abs(last.y() - cell.y());
    if (!visit(static_cast<const Index &>(cell)))
        return false;
    while (remaining-- > 0)
    {
        int axis = t_max[0] < t_max[1] ? 0 : 1;
        if (cell[axis] == last[axis])  // rounding must never carry the walk past the end cell on one axis
            axis = 1 - axis;
        cell[axis] += step[axis];
        t_max[axis] += t_delta[axis];
        if (!visit(static_cast<const Index &>(cell)))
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

    const Eigen::Vector2d first = start + t_in * direction;
    const Eigen::Vector2d last = start + t_out * direction;
    int cell[2];
    int last_cell[2];
    int step[2];
    double t_max[2];
    double t_delta[2];
    const std::ptrdiff_t stride[2] = {1, static_cast<std::ptrdiff_t>(grid.width())};
    for (int axis = 0; axis < 2; ++axis)
    {
        const int limit = static_cast<int>(size[axis]) - 1;
        cell[axis] = std::clamp(static_cast<int>(std::floor(first[axis])), 0, limit);
        last_cell[axis] = std::clamp(static_cast<int>(std::floor(last[axis])), 0, limit);
        // Parameters t are measured along the clipped segment, from `first`.
        if (direction[axis] > 0.0)
        {
            step[axis] = 1;
            t_delta[axis] = 1.0 / direction[axis];
            t_max[axis] = (cell[axis] + 1.0 - first[axis]) * t_delta[axis];
        }
        else if (direction[axis] < 0.0)
        {
            step[axis] = -1;
            t_delta[axis] = -1.0 / direction[axis];
            t_max[axis] = (first[axis] - cell[axis]) * t_delta[axis];
        }
        else
        {
            step[axis] = 0;
            t_delta[axis] = std::numeric_limits<double>::infinity();
            t_max[axis] = std::numeric_limits<double>::infinity();
        }
    }

    std::ptrdiff_t linear = cell[1] * stride[1] + cell[0];
    int remaining = std::abs(last_cell[0] - cell[0]) + std::abs(last_cell[1] - cell[1]);
    if (!visit(static_cast<std::size_t>(linear)))
        return false;
    while (remaining-- > 0)
    {
        int axis = t_max[0] < t_max[1] ? 0 : 1;
        if (cell[axis] == last_cell[axis])  // rounding must never carry the walk past the end cell on one axis
            axis = 1 - axis;
        cell[axis] += step[axis];
        t_max[axis] += t_delta[axis];
        linear += step[axis] * stride[axis];
        if (!visit(static_cast<std::size_t>(linear)))
            return false;
    }
    return ends_inside;
}

}  // namespace nbv
