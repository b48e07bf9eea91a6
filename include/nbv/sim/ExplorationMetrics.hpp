#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/RayTraversal.hpp"
#include "nbv/common/RobotModel.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// What decides which part of a world a robot could ever see.
struct ObservabilityModel
{
    /// Where the robot's centre can be: world cells at least this far from every wall (m); observabilityModelFor()
    /// makes it the footprint's navigation radius.
    double robot_radius_m{RobotConfig{}.radius_m};
    /// The laser's range (m); it sees all around, since the robot can turn.
    double sensor_range_m{LaserModel{}.range_max_m};
    /// Rays cast from each viewpoint.
    int ray_count{180};
    /// Viewpoints lie on a lattice of this spacing (m) over the reachable cells.
    double viewpoint_spacing_m{0.5};
};

/// World cells where the robot's centre can be (1, else 0): those with room for a disk of `robot_radius_m`,
/// 4-connected to the start. The start always counts; when its cell lacks that room, so does a cell within
/// `robot_radius_m` of it with as much room as the start's, so that a start close to a wall has the region it leaves
/// by.
std::vector<std::uint8_t> reachableWorldCells(const World &world, const Index &start, double robot_radius_m);

/// The places the observable area looks from: the start's cell centre first, then the centres of the reachable cells
/// (`reachable`, as reachableWorldCells() gives it) on the lattice of the model's viewpoint spacing, row by row.
std::vector<Position> observationViewpoints(const GridGeometry &world_grid, const Index &start,
                                            const std::vector<std::uint8_t> &reachable,
                                            const ObservabilityModel &model);

/// Calls `visit(cell)` with the linear index of every world cell that `ray_count` rays from `origin_m`, the first at
/// `first_angle_rad` and each next `step_rad` further counter-clockwise, see within `range_m`: the cells along each
/// ray up to the wall cell that stops it. A cell may come more than once.
template <typename Visitor>
void forEachCellAlongRays(const World &world, const Position &origin_m, double first_angle_rad, double step_rad,
                          int ray_count, double range_m, Visitor &&visit)
{
    for (int ray = 0; ray < ray_count; ++ray)
    {
        const double angle_rad = first_angle_rad + ray * step_rad;
        const Position direction(std::cos(angle_rad), std::sin(angle_rad));
        const double hit_m = world.castRay(origin_m, direction, range_m);
        // A hair past the hit point lies in the wall cell that stopped the ray.
        const double reach_m = std::isfinite(hit_m) ? hit_m + 1e-6 : range_m;
        traverseRayInGrid(world.geometry(), origin_m, origin_m + reach_m * direction,
                          [&](std::size_t cell)
                          {
                              visit(cell);
                              return true;
                          });
    }
}

/// The cells the model's laser sees from `origin_m` all around (forEachCellAlongRays with its rays from angle 0).
template <typename Visitor>
void forEachVisibleCell(const World &world, const Position &origin_m, const ObservabilityModel &model, Visitor &&visit)
{
    forEachCellAlongRays(world, origin_m, 0.0, 2.0 * kPi / model.ray_count, model.ray_count, model.sensor_range_m,
                         std::forward<Visitor>(visit));
}

/// What the robot could ever see: the cells in line of sight, within the sensor's range, of some place its body fits
/// and it can drive to from the start (found from a lattice of such places), expressed on the grid of the robot's
/// map: a map cell counts when the world cell under its centre is seen, and, for a wall cell, when it faces a seen
/// free one (a laser marks a wall's surface, not the inside of a wall cell coarser than the map). Free space the robot
/// can neither enter nor look into (a room behind a gap narrower than the robot, a scanning artefact) is not
/// observable, so a percentage of this area is reachable on any map. Explored area counts the observable cells that the
/// map knows.
class ObservableArea
{
public:
    /// Throws std::invalid_argument if the start is not on a free cell of the world or the model is not usable.
    ObservableArea(const World &world, const GridGeometry &map_grid, const Position &start_m,
                   const ObservabilityModel &model = {});

    /// True for an observable cell of the map grid.
    bool isObservable(const Index &map_cell) const;
    /// The number of observable cells.
    std::size_t cellCount() const { return cell_count_; }
    /// The observable area (m^2).
    double area() const { return static_cast<double>(cell_count_) * map_grid_.cellArea(); }

private:
    GridGeometry map_grid_;
    std::vector<std::uint8_t> observable_;
    std::size_t cell_count_{0};
};

/// Keeps the explored area up to date from the cells each scan changed.
class ExploredAreaCounter
{
public:
    /// Counts known cells of `map_grid` among those `observable` holds (which must outlive the counter).
    ExploredAreaCounter(const ObservableArea &observable, const GridGeometry &map_grid);
    /// Counts the cells among `changed_cells` that have become known for the first time.
    void update(const OccupancyMap &map, const std::vector<Index> &changed_cells);
    /// The explored area so far (m^2).
    double exploredArea() const { return static_cast<double>(explored_cells_) * cell_area_m2_; }

private:
    const ObservableArea &observable_;
    GridGeometry map_grid_;
    double cell_area_m2_;
    std::vector<std::uint8_t> counted_;
    std::size_t explored_cells_{0};
};

/// The metrics at one coverage threshold (as summary.json reports them): the values when the explored area first
/// reached it.
struct ThresholdResult
{
    /// The threshold as configured: "120 m^2" or "90 %".
    std::string label;
    double area_m2{0.0};        ///< the threshold as an area (m^2)
    bool reached{false};        ///< whether the episode got there
    double time_s{0.0};         ///< simulated time when it did (s)
    double path_length_m{0.0};  ///< distance driven by then (m)
    double computation_s{0.0};  ///< planner wall time by then (s)
    /// Distance over time to the threshold (m/s).
    double averageSpeed() const { return time_s > 0.0 ? path_length_m / time_s : 0.0; }
};

/// How well the robot's map matches the ground truth, cell by cell of the map: of its occupied cells the share that
/// lie on a wall (precision) and of the walls it could see the share it holds as occupied (recall), and the same for
/// free cells. "Could see": the episode's observable cells (ObservableArea).
struct MapAccuracy
{
    double occupied_precision{0.0};  ///< known occupied cells on a wall, over known occupied cells
    double occupied_recall{0.0};     ///< observable wall cells known occupied, over observable wall cells
    double free_precision{0.0};      ///< known free cells on free ground, over known free cells
    double free_recall{0.0};         ///< observable free cells known free, over observable free cells
};

/// `map`'s cells against the ground truth of `world` at their centres, the recalls over `observable`'s cells.
MapAccuracy mapAccuracyOf(const OccupancyMap &map, const World &world, const ObservableArea &observable);

}  // namespace nbv
