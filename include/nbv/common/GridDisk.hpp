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

/// One axis's term of squaredDistanceToCell(): the squared distance from `point_m` to the cell's span [origin +
/// cell * resolution, that + resolution] on one axis, computed with the same operations, so that the sum of the two
/// axes' terms equals squaredDistanceToCell() bit for bit.
inline double squaredAxisDistanceToCell(double origin_m, double resolution_m, int cell, double point_m)
{
    const double low = origin_m + static_cast<double>(cell) * resolution_m;
    const double high = low + resolution_m;
    const double offset = point_m - std::min(std::max(point_m, low), high);
    return offset * offset;
}

/// The cells of forEachCellInDisk(), bit for bit the same, a row at a time: calls `visit(row, first_column,
/// last_column)` for each row, bottom up, that holds any. In a row those cells are contiguous (the distance falls,
/// then rises, along it), so finding them costs a test per cell outside the disk and per row, not per cell. The
/// visitor returns false to stop; the function returns false when it was stopped.
template <typename Visitor>
bool forEachRowOfDisk(const GridGeometry &grid, const Position &center_m, double radius_m, Visitor &&visit)
{
    const Index low = grid.indexOf(center_m - Position::Constant(radius_m));
    const Index high = grid.indexOf(center_m + Position::Constant(radius_m));
    const double radius_squared = radius_m * radius_m;
    // Each column's term once (on the stack for disks up to 64 cells wide), not once per row.
    constexpr int kCachedColumns = 64;
    double cached_terms[kCachedColumns];
    const bool cached = high.x() - low.x() < kCachedColumns;
    for (int column = low.x(); cached && column <= high.x(); ++column)
        cached_terms[column - low.x()] =
            squaredAxisDistanceToCell(grid.origin().x(), grid.resolution(), column, center_m.x());
    const auto column_term = [&](int column)
    {
        return cached ? cached_terms[column - low.x()]
                      : squaredAxisDistanceToCell(grid.origin().x(), grid.resolution(), column, center_m.x());
    };
    for (int row = low.y(); row <= high.y(); ++row)
    {
        const double row_term = squaredAxisDistanceToCell(grid.origin().y(), grid.resolution(), row, center_m.y());
        int first = low.x();
        while (first <= high.x() && !(column_term(first) + row_term < radius_squared))
            ++first;
        if (first > high.x())
            continue;
        int last = high.x();
        while (!(column_term(last) + row_term < radius_squared))
            --last;
        if (!visit(row, first, last))
            return false;
    }
    return true;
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
