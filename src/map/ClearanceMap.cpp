#include "nbv/map/ClearanceMap.hpp"

#include "nbv/common/DistanceTransform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nbv
{
ClearanceMap::ClearanceMap(const OccupancyMap &map, double max_distance_m) : map_(map), max_distance_m_(max_distance_m)
{
    const double resolution = map.resolution();
    const int reach = static_cast<int>(std::ceil(max_distance_m / resolution));
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
        {
            const double distance = std::hypot(dx, dy) * resolution;
            if (distance < max_distance_m)
            {
                disk_offsets_.emplace_back(dx, dy);
                disk_distances_m_.push_back(static_cast<float>(distance));
            }
        }
    rebuild();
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
    const GridGeometry &grid = map_.geometry();
    const int width = grid.width();
    const int height = grid.height();
    constexpr float kInf = std::numeric_limits<float>::infinity();
    std::vector<float> squared(grid.cellCount(), kInf);
    for (std::size_t cell = 0; cell < grid.cellCount(); ++cell)
        if (map_.state(grid.indexOfLinear(cell)) == CellState::Occupied)
            squared[cell] = 0.f;

    squaredDistanceTransform(squared, width, height);
    distance_m_.resize(grid.cellCount());
    const float resolution = static_cast<float>(grid.resolution());
    const float cap = static_cast<float>(max_distance_m_);
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column)
        {
            // Beyond the map's edge lies nothing the robot may enter: the cells just outside count as occupied.
            const int to_edge = 1 + std::min({column, row, width - 1 - column, height - 1 - row});
            const std::size_t cell = grid.linear(Index(column, row));
            distance_m_[cell] =
                std::min({cap, std::sqrt(squared[cell]) * resolution, static_cast<float>(to_edge) * resolution});
        }
    stale_ = false;
}

}  // namespace nbv
