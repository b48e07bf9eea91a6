#include "nbv/sim/TrailBack.hpp"

#include <unordered_map>

namespace nbv
{
std::vector<std::size_t> trailCandidates(const std::vector<Pose2> &trajectory, double spacing_m, double min_distance_m,
                                         std::size_t max_count)
{
    std::vector<std::size_t> candidates;
    if (trajectory.size() < 2 || max_count == 0)
        return candidates;
    const Position robot = trajectory.back().position();
    double path_since_last_m = 0.0;
    for (std::size_t i = trajectory.size() - 1; i-- > 1 && candidates.size() + 1 < max_count;)
    {
        path_since_last_m += (trajectory[i + 1].position() - trajectory[i].position()).norm();
        if (path_since_last_m < spacing_m || (trajectory[i].position() - robot).norm() < min_distance_m)
            continue;
        candidates.push_back(i);
        path_since_last_m = 0.0;
    }
    if ((trajectory.front().position() - robot).norm() >= min_distance_m)
        candidates.push_back(0);
    return candidates;
}

std::vector<Position> trailBack(const std::vector<Pose2> &trajectory, std::size_t to_index, const GridGeometry &grid)
{
    std::vector<Position> path;
    std::unordered_map<long long, std::size_t> position_of_cell;  // where in `path` each cell's point lies
    const auto key = [](const Index &cell) { return (static_cast<long long>(cell.x()) << 32) ^ cell.y(); };
    for (std::size_t i = trajectory.size(); i-- > to_index;)
    {
        const Position point = trajectory[i].position();
        const Index cell = grid.indexOf(point);
        const auto seen = position_of_cell.find(key(cell));
        if (seen != position_of_cell.end())
        {
            // Back in a cell the way back already passed: the points since then are a loop.
            for (std::size_t k = seen->second + 1; k < path.size(); ++k)
                position_of_cell.erase(key(grid.indexOf(path[k])));
            path.resize(seen->second + 1);
            continue;
        }
        position_of_cell.emplace(key(cell), path.size());
        path.push_back(point);
    }
    if (!path.empty())
        path.back() = trajectory[to_index].position();  // the cell's point is the place itself
    return path;
}

}  // namespace nbv
