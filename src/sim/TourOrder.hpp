#pragma once

#include <cstddef>
#include <vector>

namespace nbv
{
/// A short open tour: an order of the nodes 0 .. n-1 that starts at node 0, visits every node once and ends
/// anywhere. `cost` is an n x n matrix of travel costs (symmetric, finite). Built by nearest neighbour, then
/// improved by 2-opt (reversing a stretch) and Or-opt (moving a stretch of one to three nodes elsewhere, either way
/// round) until no such move shortens it: a local optimum, not the shortest tour.
std::vector<std::size_t> shortOpenTour(const std::vector<std::vector<double>> &cost);

/// The cost of visiting the nodes in `order`.
double tourCost(const std::vector<std::vector<double>> &cost, const std::vector<std::size_t> &order);

}  // namespace nbv
