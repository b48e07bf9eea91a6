#pragma once

#include <optional>
#include <vector>

#include "nbv/common/GridSearch.hpp"
#include "nbv/exploration/FrontierClusters.hpp"

namespace nbv
{
/// Assigns the robots of a team to the frontier clusters of a map so that each robot has a cluster of its own
/// (while there are enough) and the sum of their path lengths to them, through the map's known free cells, is least:
/// the assignment rrt_exploration's and explore_lite's users ask for, solved exactly (minimumCostAssignment) instead
/// of greedily by straight-line distance. Kept per map: the clusters are updated incrementally (FrontierClusters).
class ClusterAssignment
{
public:
    /// Clusters at most `max_extent_m` across; a cluster shorter than `min_length_m` (its cells times the cell size)
    /// takes part in no assignment: a few cells of frontier in a wall the laser grazed are no place to send a robot.
    explicit ClusterAssignment(double max_extent_m = 2.0, double min_length_m = 0.3);

    /// For robots at `robots_m` on `map`, per robot the middle of its cluster (FrontierCluster::middle_m), or none
    /// when no cluster is left for it or none can be reached through known free cells.
    std::vector<std::optional<Position>> assign(const OccupancyMap &map, const std::vector<Position> &robots_m);

private:
    /// Per robot, per cluster, the path length (m) from the robot to the cluster's nearest cell; +infinity when no
    /// path through known free cells reaches it.
    std::vector<std::vector<double>> pathLengths(const OccupancyMap &map, const std::vector<Position> &robots_m,
                                                 const std::vector<const FrontierCluster *> &clusters);

    FrontierClusters clusters_;
    double min_length_m_;
    GridSearch search_;
    std::vector<int> cluster_of_;  // per map cell: the candidate cluster it belongs to, -1 for none (kept all -1)
};

}  // namespace nbv
