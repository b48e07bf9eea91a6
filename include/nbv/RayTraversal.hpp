#pragma once

#include <cmath>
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

}  // namespace nbv
