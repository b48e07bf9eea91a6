#include "nbv/exploration/ClusterAssignment.hpp"

#include <cmath>
#include <limits>

#include "nbv/common/MinimumCostAssignment.hpp"
#include "nbv/exploration/KnownFreePaths.hpp"

namespace nbv
{
ClusterAssignment::ClusterAssignment(double max_extent_m, double min_length_m)
  : clusters_(max_extent_m), min_length_m_(min_length_m)
{
}

std::vector<std::vector<double>> ClusterAssignment::pathLengths(const OccupancyMap &map,
                                                                const std::vector<Position> &robots_m,
                                                                const std::vector<const FrontierCluster *> &clusters)
{
    const GridGeometry &grid = map.geometry();
    cluster_of_.resize(grid.cellCount(), -1);
    for (std::size_t k = 0; k < clusters.size(); ++k)
        for (const Index &cell : clusters[k]->cells)
            cluster_of_[grid.linear(cell)] = static_cast<int>(k);
    std::vector<std::vector<double>> lengths(
        robots_m.size(), std::vector<double>(clusters.size(), std::numeric_limits<double>::infinity()));
    for (std::size_t robot = 0; robot < robots_m.size(); ++robot)
    {
        // The search settles cells nearest first: a cluster's first settled cell is its nearest, and the search
        // ends when every cluster has one.
        std::size_t left = clusters.size();
        measureKnownFreePaths(map, {robots_m[robot]}, search_, std::numeric_limits<double>::infinity(),
                              [&](std::size_t cell)
                              {
                                  const int k = cluster_of_[cell];
                                  if (k < 0 || std::isfinite(lengths[robot][static_cast<std::size_t>(k)]))
                                      return false;
                                  lengths[robot][static_cast<std::size_t>(k)] = search_.cost(cell);
                                  return --left == 0;
                              });
    }
    for (const FrontierCluster *cluster : clusters)
        for (const Index &cell : cluster->cells)
            cluster_of_[grid.linear(cell)] = -1;
    return lengths;
}

std::vector<std::optional<Position>> ClusterAssignment::assign(const OccupancyMap &map,
                                                               const std::vector<Position> &robots_m)
{
    clusters_.update(map);
    std::vector<const FrontierCluster *> candidates;
    for (const FrontierCluster &cluster : clusters_.clusters())
        if (static_cast<double>(cluster.cells.size()) * map.resolution() >= min_length_m_)
            candidates.push_back(&cluster);
    const std::vector<int> assigned = minimumCostAssignment(pathLengths(map, robots_m, candidates));
    std::vector<std::optional<Position>> targets(robots_m.size());
    for (std::size_t robot = 0; robot < robots_m.size(); ++robot)
        if (assigned[robot] >= 0)
            targets[robot] = candidates[static_cast<std::size_t>(assigned[robot])]->middle_m;
    return targets;
}

}  // namespace nbv
