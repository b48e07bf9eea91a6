#pragma once

#include <cstddef>
#include <vector>

namespace nbv
{
/// A short open tour: an order of the nodes 0 .. n-1 that starts at node 0, visits every node once and ends
/// anywhere. `cost` is an n x n matrix of finite travel costs, symmetric but for the costs out of node 0 (the start:
/// its costs may include what leaving it costs, such as a turn from the robot's heading; the costs into it are never
/// used). Built by nearest neighbour, then
/// improved by 2-opt (reversing a stretch) and Or-opt (moving a stretch of one to three nodes elsewhere, either way
/// round) until no such move shortens it: a local optimum, not the shortest tour.
std::vector<std::size_t> shortOpenTour(const std::vector<std::vector<double>> &cost);

/// shortOpenTour() improved by `restarts` rounds of iterated local search: each kicks the best tour so far by a
/// double bridge (three cuts drawn from `seed`'s generator), improves it by 2-opt and Or-opt, and keeps it when it is
/// shorter. Never longer than shortOpenTour(cost); the same cost, restarts and seed give the same tour.
std::vector<std::size_t> shortOpenTour(const std::vector<std::vector<double>> &cost, unsigned int restarts,
                                       unsigned int seed);

/// The weighted latency of the open tour `order`: each node's weight times the cost of the tour up to it, summed. With
/// weights the area each node would reveal, it is the area under the curve of what is left unseen over the tour: the
/// order that makes it smallest sees the most soonest, which is what a time to 90 % of the area rewards.
double weightedLatency(const std::vector<std::vector<double>> &cost, const std::vector<double> &weight,
                       const std::vector<std::size_t> &order);

/// An open tour from node 0 of low weightedLatency() (the weighted minimum-latency, or travelling repairman, problem):
/// begun from `first_order` when it orders all n nodes from node 0 (the order being followed, kept), else by taking
/// the node of the best weight per cost next; improved by moving one node elsewhere and by reversing a
/// stretch while either lowers it, then by `restarts` rounds of double-bridge kicks drawn from `seed`'s generator.
/// `cost` as for shortOpenTour(); `weight` has a non-negative weight per node (node 0's is not used). Each round costs
/// O(n^3): meant for tours of a few tens of nodes.
std::vector<std::size_t> lowLatencyTour(const std::vector<std::vector<double>> &cost, const std::vector<double> &weight,
                                        unsigned int restarts, unsigned int seed,
                                        const std::vector<std::size_t> &first_order = {});

/// The cost of visiting the nodes in `order`.
double tourCost(const std::vector<std::vector<double>> &cost, const std::vector<std::size_t> &order);

}  // namespace nbv
