#pragma once

#include <algorithm>
#include <cmath>

#include "nbv/common/GridGeometry.hpp"

namespace nbv
{
/// Squared distance from a point to the nearest point of a cell's square (0 inside the cell).
inline double squaredDistanceToCell(const GridGeometry &grid, const Index &cell, const Position &point_m)
{
    const Position low = grid.origin() + cell.cast<double>() * grid.resolution();
    const Position high = low + Position::Constant(grid.resolution());
    const Position nearest = point_m.cwiseMax(low).cwiseMin(high);
    return (point_m - nearest).squaredNorm();
}

/// Visits every cell (inside or outside the grid) whose square intersects the open disk of `radius_m` about
/// `center_m`: exactly the cells a round footprint overlaps. The visitor returns false to stop; the function
/// returns false when it was stopped.
template <typename Visitor>
bool forEachCellInDisk(const GridGeometry &grid, const Position &center_m, double radius_m, Visitor &&visit)
{
    const Index low = grid.indexOf(center_m - Position::Constant(radius_m));
    const Index high = grid.indexOf(center_m + Position::Constant(radius_m));
    const double radius_squared = radius_m * radius_m;
    for (int row = low.y(); row <= high.y(); ++row)
        for (int column = low.x(); column <= high.x(); ++column)
        {
            const Index cell(column, row);
            if (squaredDistanceToCell(grid, cell, center_m) < radius_squared &&
                !visit(static_cast<const Index &>(cell)))
                return false;
        }
    return true;
}

}  // namespace nbv
