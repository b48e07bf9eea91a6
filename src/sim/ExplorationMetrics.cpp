#include "nbv/sim/ExplorationMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "nbv/common/FloodFill.hpp"
#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
namespace
{
/// World cells the robot can see from somewhere it can reach: everything visible from the observation viewpoints,
/// and the reachable cells themselves.
std::vector<std::uint8_t> observableWorldCells(const World &world, const Index &start, const ObservabilityModel &model)
{
    std::vector<std::uint8_t> seen = reachableWorldCells(world, start, model.robot_radius_m);
    for (const Position &viewpoint : observationViewpoints(world.geometry(), start, seen, model))
        forEachVisibleCell(world, viewpoint, model, [&](std::size_t cell) { seen[cell] = 1; });
    return seen;
}

}  // namespace

std::vector<std::uint8_t> reachableWorldCells(const World &world, const Index &start, double robot_radius_m)
{
    const GridGeometry &grid = world.geometry();
    std::vector<std::uint8_t> marks(grid.cellCount(), kUnvisited);
    // A robot may start closer to a wall than `robot_radius_m` (a planner's clearance, larger than its body), in a
    // cell whose centre lacks that room: then, within that radius of the start, a cell with as much room as the
    // start's own counts too, so that the region it leaves by is not cut off at its first step. The start always
    // counts.
    const Position start_m = grid.centerOf(start);
    const bool start_lacks_room = world.diskCollides(start_m, robot_radius_m);
    const double start_room_m = std::min(robot_radius_m, world.freeRadius(start_m));
    const auto has_room = [&](const Index &cell)
    {
        const Position center = grid.centerOf(cell);
        if (!world.diskCollides(center, robot_radius_m))
            return true;
        return start_lacks_room && (center - start_m).norm() <= robot_radius_m &&
               !world.diskCollides(center, start_room_m);
    };
    floodFill(
        grid, start, kFourNeighbours, marks,
        [&](const Index &cell) { return cell == start || (!world.isWall(cell) && has_room(cell)); },
        [](const Index &) { return true; });
    for (std::uint8_t &mark : marks)
        mark = mark == kReached ? 1 : 0;
    return marks;
}

std::vector<Position> observationViewpoints(const GridGeometry &world_grid, const Index &start,
                                            const std::vector<std::uint8_t> &reachable, const ObservabilityModel &model)
{
    const int stride = std::max(1, static_cast<int>(std::lround(model.viewpoint_spacing_m / world_grid.resolution())));
    std::vector<Position> viewpoints{world_grid.centerOf(start)};
    for (std::size_t cell = 0; cell < reachable.size(); ++cell)
    {
        const Index index = world_grid.indexOfLinear(cell);
        if (reachable[cell] && index.x() % stride == 0 && index.y() % stride == 0)
            viewpoints.push_back(world_grid.centerOf(index));
    }
    return viewpoints;
}

ObservableArea::ObservableArea(const World &world, const GridGeometry &map_grid, const Position &start_m,
                               const ObservabilityModel &model)
  : map_grid_(map_grid), observable_(map_grid.cellCount(), 0)
{
    const Index start = world.geometry().indexOf(start_m);
    if (world.isWall(start))
        throw std::invalid_argument("start position (" + std::to_string(start_m.x()) + ", " +
                                    std::to_string(start_m.y()) + ") is not on a free cell of the world");
    if (!(model.robot_radius_m >= 0.0) || !(model.sensor_range_m > 0.0) || model.ray_count < 1 ||
        !(model.viewpoint_spacing_m > 0.0))
        throw std::invalid_argument(
            "observability model needs a robot radius >= 0, a positive sensor range and "
            "viewpoint spacing, and at least one ray");
    const std::vector<std::uint8_t> world_observable = observableWorldCells(world, start, model);
    const GridGeometry &world_grid = world.geometry();
    // The world cell under a map cell's centre, if it is observable (else nullopt), and whether it is a wall.
    const auto observed = [&](const Index &map_cell) -> std::optional<bool>
    {
        const Index world_cell = world_grid.indexOf(map_grid.centerOf(map_cell));
        if (!world_grid.contains(world_cell) || !world_observable[world_grid.linear(world_cell)])
            return std::nullopt;
        return world.isWall(world_cell);
    };
    for (std::size_t cell = 0; cell < map_grid.cellCount(); ++cell)
    {
        const Index map_cell = map_grid.indexOfLinear(cell);
        const std::optional<bool> wall = observed(map_cell);
        if (!wall)
            continue;
        // A laser sees a wall's surface, not its inside: on a map finer than the world, the parts of a seen wall
        // cell behind its first layer of map cells stay unknown however the robot looks.
        if (*wall && std::none_of(kFourNeighbours.begin(), kFourNeighbours.end(),
                                  [&](const Index &step) { return observed(map_cell + step) == false; }))
            continue;
        observable_[cell] = 1;
        ++cell_count_;
    }
}

bool ObservableArea::isObservable(const Index &map_cell) const
{
    return map_grid_.contains(map_cell) && observable_[map_grid_.linear(map_cell)] != 0;
}

ExploredAreaCounter::ExploredAreaCounter(const ObservableArea &observable, const GridGeometry &map_grid)
  : observable_(observable), map_grid_(map_grid), cell_area_m2_(map_grid.cellArea()), counted_(map_grid.cellCount(), 0)
{
}

void ExploredAreaCounter::update(const OccupancyMap &map, const std::vector<Index> &changed_cells)
{
    for (const Index &cell : changed_cells)
    {
        std::uint8_t &counted = counted_[map_grid_.linear(cell)];
        if (!counted && map.state(cell) != CellState::Unknown && observable_.isObservable(cell))
        {
            counted = 1;
            ++explored_cells_;
        }
    }
}

MapAccuracy mapAccuracyOf(const OccupancyMap &map, const World &world, const ObservableArea &observable)
{
    std::size_t occupied = 0, occupied_on_wall = 0, free = 0, free_on_ground = 0;
    std::size_t walls_seen = 0, walls_known = 0, ground_seen = 0, ground_known = 0;
    const GridGeometry &grid = map.geometry();
    for (std::size_t linear = 0; linear < grid.cellCount(); ++linear)
    {
        const Index cell = grid.indexOfLinear(linear);
        const bool wall = world.isWallAt(grid.centerOf(cell));
        const CellState state = map.stateOfLinear(linear);
        occupied += state == CellState::Occupied;
        occupied_on_wall += state == CellState::Occupied && wall;
        free += state == CellState::Free;
        free_on_ground += state == CellState::Free && !wall;
        if (!observable.isObservable(cell))
            continue;
        (wall ? walls_seen : ground_seen) += 1;
        if (wall)
            walls_known += state == CellState::Occupied;
        else
            ground_known += state == CellState::Free;
    }
    const auto share = [](std::size_t part, std::size_t whole)
    { return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole); };
    return MapAccuracy{share(occupied_on_wall, occupied), share(walls_known, walls_seen), share(free_on_ground, free),
                       share(ground_known, ground_seen)};
}

}  // namespace nbv
