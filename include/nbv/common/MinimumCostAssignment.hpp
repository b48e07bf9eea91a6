#pragma once

#include <vector>

namespace nbv
{
/// The assignment of rows to columns of `cost` (a rectangular matrix: rows of equal length) that pairs as many rows
/// with distinct columns as the smaller side has, with the least sum of their costs: the Hungarian method with
/// potentials (Kuhn 1955, Munkres 1957), O(n^2 m) for n rows and m columns. An infinite cost forbids its pair; a row
/// whose every pair is forbidden, or left over when there are more rows than columns, gets none.
///
/// Returns per row its column, or -1 for none. Throws std::invalid_argument for rows of different lengths or a NaN or
/// negative cost.
std::vector<int> minimumCostAssignment(const std::vector<std::vector<double>> &cost);

}  // namespace nbv
