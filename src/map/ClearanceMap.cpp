#include "nbv/map/ClearanceMap.hpp"

#include "nbv/common/DistanceTransform.hpp"
#include "nbv/common/GridDisk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nbv
{
namespace
{
/// Distance, in cells, from a cell's centre to the square of the cell `dx`, `dy` cells away.
double centreToSquare(int dx, int dy)
{
    return std::hypot(std::max(std::abs(dx) - 0.5, 0.0), std::max(std::abs(dy) - 0.5, 0.0));
}

}  // namespace

ClearanceMap::ClearanceMap(const OccupancyMap &map, double max_distance_m) : map_(map), max_distance_m_(max_distance_m)
{
    const double resolution = map.resolution();
    const int reach = static_cast<int>(std::ceil(max_distance_m / resolution)) + 2;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
        {
            const double distance = centreToSquare(dx, dy) * resolution;
            if (distance < max_distance_m)
            {
                disk_offsets_.emplace_back(dx, dy);
                disk_distances_m_.push_back(static_cast<float>(distance));
            }
        }
    rebuild();
}

double ClearanceMap::clearanceBoundAt(const Position &position_m) const
{
    const GridGeometry &grid = map_.geometry();
    const Index cell = grid.indexOf(position_m);
    return std::max(0.0, clearance(cell) - (position_m - grid.centerOf(cell)).norm());
}

double ClearanceMap::distanceAt(const Position &position_m) const
{
    const GridGeometry &grid = map_.geometry();
    const Index cell = grid.indexOf(position_m);
    if (!grid.contains(cell))
        return 0.0;
    // Nothing occupied lies nearer the cell's centre than its clearance, so nothing nearer the point than that plus
    // the point's offset: the search stays within that disk, and an empty disk answers with its radius.
    double nearest_m = std::min(max_distance_m_, clearance(cell) + (position_m - grid.centerOf(cell)).norm());
    forEachCellInDisk(grid, position_m, nearest_m,
                      [&](const Index &near)
                      {
                          if (!grid.contains(near) || map_.state(near) == CellState::Occupied)
                              nearest_m = std::min(nearest_m, std::sqrt(squaredDistanceToCell(grid, near, position_m)));
                          return true;
                      });
    return nearest_m;
}

bool ClearanceMap::keepsClearance(const Position &position_m, double clearance_m) const
{
    const GridGeometry &grid = map_.geometry();
    const Index cell = grid.indexOf(position_m);
    if (!grid.contains(cell))
        return false;
    const double offset_m = (position_m - grid.centerOf(cell)).norm();
    const double at_centre_m = clearance(cell);
    if (at_centre_m - offset_m >= clearance_m)
        return true;
    if (at_centre_m + offset_m < clearance_m)
        return false;  // the field never reports more than there is, so the point has less
    return forEachCellInDisk(grid, position_m, clearance_m,
                             [&](const Index &near)
                             { return grid.contains(near) && map_.state(near) != CellState::Occupied; });
}

void ClearanceMap::update(const std::vector<Index> &changed_cells)
{
    for (const Index &cell : changed_cells)
    {
        if (map_.state(cell) == CellState::Occupied)
            stampObstacle(cell);
        else if (clearance(cell) == 0.0)
            stale_ = true;  // an obstacle went away
    }
}

void ClearanceMap::stampObstacle(const Index &cell)
{
    const GridGeometry &grid = map_.geometry();
    for (std::size_t i = 0; i < disk_offsets_.size(); ++i)
    {
        const Index neighbour = cell + disk_offsets_[i];
        if (!grid.contains(neighbour))
            continue;
        float &distance = distance_m_[grid.linear(neighbour)];
        distance = std::min(distance, disk_distances_m_[i]);
    }
}

void ClearanceMap::rebuildIfStale()
{
    if (stale_)
        rebuild();
}

void ClearanceMap::rebuild()
{
    // The point of an occupied square nearest a cell centre has coordinates that are whole or half cells, so on the
    // lattice of half cells (corners, edge midpoints and centres) the transform is exact: its sources are the 3 x 3
    // lattice points of every occupied square, and its answers are read at the centres.
    const GridGeometry &grid = map_.geometry();
    const int width = grid.width();
    const int height = grid.height();
    const int lattice_width = 2 * width + 1;
    const auto latticePoint = [lattice_width](int x, int y)
    { return static_cast<std::size_t>(y) * lattice_width + static_cast<std::size_t>(x); };
    std::vector<float> squared(static_cast<std::size_t>(lattice_width) * (2 * height + 1),
                               std::numeric_limits<float>::infinity());
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column)
            if (map_.state(Index(column, row)) == CellState::Occupied)
                for (int dy = 0; dy <= 2; ++dy)
                    for (int dx = 0; dx <= 2; ++dx)
                        squared[latticePoint(2 * column + dx, 2 * row + dy)] = 0.f;
    squaredDistanceTransform(squared, lattice_width, 2 * height + 1);

    distance_m_.resize(grid.cellCount());
    const float half_cell = 0.5f * static_cast<float>(grid.resolution());
    const float cap = static_cast<float>(max_distance_m_);
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column)
        {
            const float to_occupied = std::sqrt(squared[latticePoint(2 * column + 1, 2 * row + 1)]) * half_cell;
            // Beyond the map's edge lies nothing the robot may enter: the cells just outside count as occupied.
            const int to_edge = std::min({column, row, width - 1 - column, height - 1 - row});
            const float to_outside = static_cast<float>(2 * to_edge + 1) * half_cell;
            distance_m_[grid.linear(Index(column, row))] = std::min({cap, to_occupied, to_outside});
        }
    stale_ = false;
}

}  // namespace nbv
