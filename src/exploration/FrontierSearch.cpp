#include "nbv/exploration/FrontierSearch.hpp"

#include <cmath>
#include <deque>
#include <limits>

#include "nbv/common/FloodFill.hpp"
#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
namespace
{
/// The robot's cell if it is free, else the nearest free cell within a few cells (the robot may stand on a cell
/// that a grazing beam marked occupied).
bool startCell(const OccupancyMap &map, const Position &robot_m, Index &start)
{
    const Index robot = map.geometry().indexOf(robot_m);
    constexpr int kReach = 6;
    double best = std::numeric_limits<double>::infinity();
    for (int dy = -kReach; dy <= kReach; ++dy)
        for (int dx = -kReach; dx <= kReach; ++dx)
        {
            const Index cell = robot + Index(dx, dy);
            const double distance = std::hypot(dx, dy);
            if (map.state(cell) == CellState::Free && distance < best)
            {
                best = distance;
                start = cell;
            }
        }
    return std::isfinite(best);
}

Frontier growFrontier(const OccupancyMap &map, const Index &seed, const Position &robot_m,
                      std::vector<std::uint8_t> &in_frontier)
{
    const GridGeometry &grid = map.geometry();
    Frontier frontier;
    frontier.resolution_m = grid.resolution();
    frontier.min_distance_m = std::numeric_limits<double>::infinity();
    Position sum(0.0, 0.0);
    floodFill(
        grid, seed, kEightNeighbours, in_frontier, [&](const Index &cell) { return map.isFrontier(cell); },
        [&](const Index &cell)
        {
            frontier.cells.push_back(cell);
            sum += grid.centerOf(cell);
            frontier.min_distance_m = std::min(frontier.min_distance_m, (grid.centerOf(cell) - robot_m).norm());
            return true;
        });
    frontier.centroid_m = sum / static_cast<double>(frontier.cells.size());
    double nearest = std::numeric_limits<double>::infinity();
    for (const Index &cell : frontier.cells)
    {
        const double distance = (grid.centerOf(cell) - frontier.centroid_m).squaredNorm();
        if (distance < nearest)
        {
            nearest = distance;
            frontier.middle_m = grid.centerOf(cell);
        }
    }
    return frontier;
}

}  // namespace

std::vector<Frontier> searchFrontiers(const OccupancyMap &map, const Position &robot_m)
{
    std::vector<Frontier> frontiers;
    Index start;
    if (!startCell(map, robot_m, start))
        return frontiers;
    const GridGeometry &grid = map.geometry();
    std::vector<std::uint8_t> visited(grid.cellCount(), 0);
    std::vector<std::uint8_t> in_frontier(grid.cellCount(), kUnvisited);  // FloodMarks of the frontier fills
    // Breadth first from the robot through free space, as explore_lite searches.
    std::deque<Index> open{start};
    visited[grid.linear(start)] = 1;
    while (!open.empty())
    {
        const Index cell = open.front();
        open.pop_front();
        if (map.isFrontier(cell) && in_frontier[grid.linear(cell)] == kUnvisited)
            frontiers.push_back(growFrontier(map, cell, robot_m, in_frontier));
        for (const Index &step : kFourNeighbours)
        {
            const Index next = cell + step;
            if (!grid.contains(next) || visited[grid.linear(next)] || map.state(next) != CellState::Free)
                continue;
            visited[grid.linear(next)] = 1;
            open.push_back(next);
        }
    }
    return frontiers;
}

}  // namespace nbv
