#include "nbv/exploration/FrontierClusters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
namespace
{
/// Every cell of `boxes`, grown by one cell and clipped to `grid`, once each (the boxes may overlap once grown).
template <typename Visitor>
void forEachCellAround(const GridGeometry &grid, const std::vector<CellBox> &boxes, std::vector<std::uint32_t> &seen,
                       std::uint32_t stamp, Visitor &&visit)
{
    for (const CellBox &box : boxes)
    {
        const Index low = (box.low - Index(1, 1)).cwiseMax(Index(0, 0));
        const Index high = (box.high + Index(1, 1)).cwiseMin(Index(grid.width() - 1, grid.height() - 1));
        for (int y = low.y(); y <= high.y(); ++y)
            for (int x = low.x(); x <= high.x(); ++x)
            {
                const std::size_t cell = grid.linear(Index(x, y));
                if (seen[cell] == stamp)
                    continue;
                seen[cell] = stamp;
                visit(Index(x, y), cell);
            }
    }
}

}  // namespace

double unknownAreaBeyond(const OccupancyMap &map, const FrontierCluster &cluster, double radius_m)
{
    const GridGeometry &grid = map.geometry();
    const double radius_squared = radius_m * radius_m;
    // Unknown cells next to an occupied one do not count, nor lead further: they are what the laser missed of a wall
    // it saw (its grazed surface, the inside of a thick wall), which no view will make more of.
    const auto besideAWall = [&](const Index &cell)
    {
        for (const Index &step : kEightNeighbours)
            if (grid.contains(cell + step) && map.state(cell + step) == CellState::Occupied)
                return true;
        return false;
    };
    const auto within = [&](const Index &cell)
    {
        return grid.contains(cell) && map.state(cell) == CellState::Unknown &&
               (grid.centerOf(cell) - cluster.middle_m).squaredNorm() <= radius_squared && !besideAWall(cell);
    };
    std::vector<Index> region;
    std::unordered_set<std::size_t> met;
    const auto meet = [&](const Index &cell)
    {
        if (within(cell) && met.insert(grid.linear(cell)).second)
            region.push_back(cell);
    };
    for (const Index &cell : cluster.cells)
        for (const Index &step : kFourNeighbours)
            meet(cell + step);
    for (std::size_t next = 0; next < region.size(); ++next)
        for (const Index &step : kFourNeighbours)
            meet(region[next] + step);
    return static_cast<double>(region.size()) * grid.cellArea();
}

FrontierClusters::FrontierClusters(double max_extent_m) : max_extent_m_(max_extent_m)
{
    if (!(max_extent_m > 0.0) || !std::isfinite(max_extent_m))
        throw std::invalid_argument("FrontierClusters: max_extent_m must be a positive number, got " +
                                    std::to_string(max_extent_m));
}

std::uint32_t FrontierClusters::nextStamp()
{
    if (++last_stamp_ == 0)  // wrapped: stamps of 2^32 passes ago would read as current
    {
        std::fill(stamps_.begin(), stamps_.end(), 0);
        last_stamp_ = 1;
    }
    return last_stamp_;
}

void FrontierClusters::clear()
{
    clusters_.clear();
    owner_.clear();
    changes_.forget();
}

bool FrontierClusters::update(const OccupancyMap &map)
{
    const std::vector<CellBox> boxes = changes_.changes(map);
    if (boxes.empty())
        return false;
    std::vector<Index> pool;
    if (changes_.wholeMapChanged())
    {
        clusters_.clear();
        owner_.assign(map.geometry().cellCount(), 0);
        stamps_.assign(map.geometry().cellCount(), 0);
        last_stamp_ = 0;
        pool = map.frontierCells();
    }
    else
        dissolveAround(map, boxes, pool);
    clusterPool(map, pool);
    return true;
}

void FrontierClusters::dissolveAround(const OccupancyMap &map, const std::vector<CellBox> &boxes,
                                      std::vector<Index> &pool)
{
    const GridGeometry &grid = map.geometry();
    const std::uint32_t in_pool = nextStamp();
    std::unordered_set<std::uint32_t> dissolved;
    forEachCellAround(grid, boxes, stamps_, in_pool,
                      [&](const Index &index, std::size_t cell)
                      {
                          if (owner_[cell] != 0)
                              dissolved.insert(owner_[cell]);
                          if (map.isFrontier(index))
                              pool.push_back(index);
                      });
    // The dissolved clusters' cells outside the changed boxes join the pool when they are still frontier cells
    // (they are: nothing changed around them); those inside were met above.
    for (const FrontierCluster &cluster : clusters_)
    {
        if (dissolved.count(cluster.id) == 0)
            continue;
        for (const Index &index : cluster.cells)
        {
            const std::size_t cell = grid.linear(index);
            owner_[cell] = 0;
            if (stamps_[cell] != in_pool)
            {
                stamps_[cell] = in_pool;
                pool.push_back(index);
            }
        }
    }
    clusters_.erase(std::remove_if(clusters_.begin(), clusters_.end(),
                                   [&](const FrontierCluster &cluster) { return dissolved.count(cluster.id) != 0; }),
                    clusters_.end());
}

void FrontierClusters::clusterPool(const OccupancyMap &map, const std::vector<Index> &pool)
{
    const GridGeometry &grid = map.geometry();
    // The pool's 8-connected groups, each cut into pieces; a cell belongs to the pool while it is marked 1.
    const std::uint32_t pooled = nextStamp(), grouped = nextStamp();
    for (const Index &cell : pool)
        stamps_[grid.linear(cell)] = pooled;
    for (const Index &seed : pool)
    {
        if (stamps_[grid.linear(seed)] != pooled)
            continue;
        std::vector<Index> group{seed};
        stamps_[grid.linear(seed)] = grouped;
        for (std::size_t next = 0; next < group.size(); ++next)
            for (const Index &step : kEightNeighbours)
            {
                const Index neighbour = group[next] + step;
                if (grid.contains(neighbour) && stamps_[grid.linear(neighbour)] == pooled)
                {
                    stamps_[grid.linear(neighbour)] = grouped;
                    group.push_back(neighbour);
                }
            }
        addPieces(grid, std::move(group));
    }
}

void FrontierClusters::addPieces(const GridGeometry &grid, std::vector<Index> cells)
{
    Position mean = Position::Zero();
    Index low = cells.front(), high = cells.front();
    for (const Index &cell : cells)
    {
        mean += grid.centerOf(cell);
        low = low.cwiseMin(cell);
        high = high.cwiseMax(cell);
    }
    mean /= static_cast<double>(cells.size());
    const double extent_m = static_cast<double>((high - low).maxCoeff() + 1) * grid.resolution();
    if (extent_m > max_extent_m_ && cells.size() > 1)
    {
        // Cut across the principal axis at the mean, as FUEL splits a cluster that is too large (Zhou et al. 2021).
        double xx = 0.0, xy = 0.0, yy = 0.0;
        for (const Index &cell : cells)
        {
            const Position d = grid.centerOf(cell) - mean;
            xx += d.x() * d.x();
            xy += d.x() * d.y();
            yy += d.y() * d.y();
        }
        const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
        const Position axis(std::cos(angle), std::sin(angle));
        std::vector<Index> first, second;
        for (const Index &cell : cells)
            ((grid.centerOf(cell) - mean).dot(axis) < 0.0 ? first : second).push_back(cell);
        if (!first.empty() && !second.empty())
        {
            addPieces(grid, std::move(first));
            addPieces(grid, std::move(second));
            return;
        }
    }
    FrontierCluster cluster;
    cluster.id = next_id_++;
    cluster.centroid_m = mean;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Index &cell : cells)
    {
        owner_[grid.linear(cell)] = cluster.id;
        const double distance = (grid.centerOf(cell) - mean).squaredNorm();
        if (distance < nearest)
        {
            nearest = distance;
            cluster.middle_m = grid.centerOf(cell);
        }
    }
    cluster.cells = std::move(cells);
    clusters_.push_back(std::move(cluster));
}

}  // namespace nbv
