#include "nbv/sim/ReferenceRoute.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "LatticePaths.hpp"
#include "TourOrder.hpp"
#include "ViewpointCover.hpp"

namespace nbv
{
namespace
{
/// Where the robot looks along the route: ahead with the laser's field of view while it drives, all around after
/// each look around at a viewpoint.
struct Sighting
{
    double time_s;
    double path_length_m;
    Position at_m;
    double heading_rad;
    bool all_around;
};

/// Robot and laser sample the route about this often while driving (m): every 1.7 s at 0.3 m/s.
constexpr double kSightingSpacing_m = 0.5;
/// Sightings during a look around, before the last (all around), the first where it stands before turning.
constexpr int kSweepSightings = 4;

/// The time (s) from standstill to `distance` along a move at the limits, before braking.
double timeFromStandstill(double distance, double max_speed, double max_acceleration)
{
    const double ramp = 0.5 * max_speed * max_speed / max_acceleration;
    if (distance <= ramp)
        return std::sqrt(2.0 * distance / max_acceleration);
    return max_speed / max_acceleration + (distance - ramp) / max_speed;
}

/// The time (s) at `distance` into a stop-to-stop move of `length` (symmetric: braking mirrors accelerating).
double timeAlong(double distance, double length, double max_speed, double max_acceleration)
{
    if (!(max_acceleration > 0.0) || std::isinf(max_acceleration))
        return distance / max_speed;
    if (distance <= 0.5 * length)
        return timeFromStandstill(distance, max_speed, max_acceleration);
    return stopToStopTime(length, max_speed, max_acceleration) -
           timeFromStandstill(length - distance, max_speed, max_acceleration);
}

/// Adds up a route driven stop and go: straight segments at the linear limits, turns on the spot at the angular
/// ones, and at each viewpoint a turn through the laser's blind sector; and records where the robot looks.
class RouteDriver
{
public:
    /// Without `look_around` the robot only stops at each viewpoint, seeing what its laser sees ahead.
    RouteDriver(const Pose2 &start, const ReferenceRouteConfig &config, bool look_around)
      : look_around_(look_around)
      , robot_(config.robot)
      , scan_turn_rad_(std::max(0.0, 2.0 * M_PI - config.laser.field_of_view_rad))
      , heading_rad_(start.yaw_rad)
    {
    }

    /// Turns on the spot through the blind sector, looking as it turns, and so has seen all around `at_m`.
    void lookAround(ReferenceRoute &route, const Position &at_m)
    {
        if (!look_around_)
        {
            sightings_.push_back({route.time(), route.path_length_m, at_m, heading_rad_, false});
            return;
        }
        const double start_s = route.time();
        const double w = robot_.max_angular_speed_radps, alpha = robot_.max_angular_acceleration_radps2;
        for (int k = 0; k < kSweepSightings; ++k)
        {
            const double turned_rad = scan_turn_rad_ * k / kSweepSightings;
            sightings_.push_back({start_s + timeAlong(turned_rad, scan_turn_rad_, w, alpha), route.path_length_m, at_m,
                                  heading_rad_ + turned_rad, false});
        }
        route.turn_time_s += turnTime(scan_turn_rad_);
        sightings_.push_back({route.time(), route.path_length_m, at_m, heading_rad_, true});
        turned_around_ = true;
    }

    /// Drives straight from `from_m` to `to_m`, turning towards it first, looking ahead on the way.
    void drive(ReferenceRoute &route, const Position &from_m, const Position &to_m)
    {
        const Position step = to_m - from_m;
        const double length_m = step.norm();
        if (length_m <= 0.0)
            return;
        turnTo(route, std::atan2(step.y(), step.x()));
        const double v = robot_.max_linear_speed_mps, a = robot_.max_linear_acceleration_mps2;
        for (double along_m = 0.0; along_m < length_m + kSightingSpacing_m; along_m += kSightingSpacing_m)
        {
            const double at_m = std::min(along_m, length_m);
            sightings_.push_back({route.time() + timeAlong(at_m, length_m, v, a), route.path_length_m + at_m,
                                  from_m + step * (at_m / length_m), heading_rad_, false});
        }
        route.drive_time_s += stopToStopTime(length_m, v, a);
        route.path_length_m += length_m;
    }

    const std::vector<Sighting> &sightings() const { return sightings_; }

private:
    double turnTime(double angle_rad) const
    {
        return stopToStopTime(angle_rad, robot_.max_angular_speed_radps, robot_.max_angular_acceleration_radps2);
    }

    /// The turn to `heading_rad`; after a look around, which way it turned is chosen to leave the shorter turn.
    void turnTo(ReferenceRoute &route, double heading_rad)
    {
        double turn_rad = std::abs(wrapAngle(heading_rad - heading_rad_));
        if (turned_around_)
            turn_rad = std::min(std::abs(wrapAngle(heading_rad - heading_rad_ - scan_turn_rad_)),
                                std::abs(wrapAngle(heading_rad - heading_rad_ + scan_turn_rad_)));
        turned_around_ = false;
        route.turn_time_s += turnTime(turn_rad);
        heading_rad_ = heading_rad;
    }

    bool look_around_;
    RobotConfig robot_;
    double scan_turn_rad_;
    double heading_rad_;
    bool turned_around_{false};
    std::vector<Sighting> sightings_;
};

/// When, along the sightings, the robot has seen `target_cells` observable cells: sets the route's time and path
/// length to its share (left at the whole route's when it never does); returns whether it does.
bool findWhenSeen(const World &world, const ViewpointCover &cover, const ReferenceRouteConfig &config,
                  const std::vector<Sighting> &sightings, std::size_t target_cells, ReferenceRoute &route)
{
    route.time_to_share_s = route.time();
    route.path_length_to_share_m = route.path_length_m;
    const ObservabilityModel &model = config.observability;
    const double step_rad = 2.0 * M_PI / model.ray_count;
    const int rays_ahead = static_cast<int>(std::floor(config.laser.field_of_view_rad / step_rad)) + 1;
    std::vector<std::uint8_t> seen(world.geometry().cellCount(), 0);
    std::size_t seen_cells = 0;
    const auto see = [&](std::size_t cell)
    {
        if (!seen[cell] && cover.isObservable(cell))
        {
            seen[cell] = 1;
            ++seen_cells;
        }
    };
    for (const Sighting &sighting : sightings)
    {
        if (sighting.all_around)
            forEachVisibleCell(world, sighting.at_m, model, see);
        else
            forEachCellAlongRays(world, sighting.at_m, sighting.heading_rad - 0.5 * config.laser.field_of_view_rad,
                                 step_rad, std::min(rays_ahead, model.ray_count), model.sensor_range_m, see);
        if (seen_cells >= target_cells)
        {
            route.time_to_share_s = sighting.time_s;
            route.path_length_to_share_m = sighting.path_length_m;
            return true;
        }
    }
    return false;
}

/// Shortest lattice path lengths between every two of `cells` (m).
std::vector<std::vector<double>> distanceMatrix(const LatticePaths &paths, const std::vector<std::size_t> &cells)
{
    const std::size_t n = cells.size();
    std::vector<std::vector<double>> cost(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i + 1 < n; ++i)
    {
        const std::vector<std::size_t> later(cells.begin() + static_cast<std::ptrdiff_t>(i) + 1, cells.end());
        const std::vector<double> distances = paths.distancesTo(cells[i], later);
        for (std::size_t j = i + 1; j < n; ++j)
            cost[i][j] = cost[j][i] = distances[j - i - 1];
    }
    return cost;
}

/// The first `count` rows and columns of `cost`.
std::vector<std::vector<double>> leadingBlock(const std::vector<std::vector<double>> &cost, std::size_t count)
{
    std::vector<std::vector<double>> block(count);
    for (std::size_t i = 0; i < count; ++i)
        block[i].assign(cost[i].begin(), cost[i].begin() + static_cast<std::ptrdiff_t>(count));
    return block;
}

/// Drives the viewpoints `cells` (the start first) in the order `tour`, each leg the taut shortest lattice path;
/// returns where the robot looked.
std::vector<Sighting> driveTour(const LatticePaths &paths, const GridGeometry &grid,
                                const std::vector<std::size_t> &cells, const std::vector<std::size_t> &tour,
                                RouteDriver driver, ReferenceRoute &route)
{
    route.path = {grid.centerOf(grid.indexOfLinear(cells[tour.front()]))};
    for (std::size_t k = 0; k < tour.size(); ++k)
    {
        route.viewpoints.push_back(grid.centerOf(grid.indexOfLinear(cells[tour[k]])));
        driver.lookAround(route, route.viewpoints.back());
        if (k + 1 == tour.size())
            break;
        const std::vector<Position> corners = paths.straightened(paths.path(cells[tour[k]], cells[tour[k + 1]]));
        for (std::size_t c = 1; c < corners.size(); ++c)
        {
            driver.drive(route, route.path.back(), corners[c]);
            route.path.push_back(corners[c]);
        }
    }
    return driver.sightings();
}

void requireUsable(const World &world, const Index &start, const ReferenceRouteConfig &config)
{
    if (world.isWall(start))
        throw std::invalid_argument("reference route: the start is not on a free cell of the world");
    for (const double share : config.shares)
        if (!(share > 0.0 && share <= 1.0))
            throw std::invalid_argument("reference route: share " + std::to_string(share) + " is not in (0, 1]");
}

}  // namespace

ReferenceRouteConfig referenceRouteConfigFor(const EpisodeConfig &config)
{
    ReferenceRouteConfig route_config;
    route_config.observability = observabilityModelFor(config);
    route_config.robot = config.robot;
    route_config.laser = config.laser;
    return route_config;
}

double stopToStopTime(double distance, double max_speed, double max_acceleration)
{
    if (!(distance > 0.0))
        return 0.0;
    if (!(max_acceleration > 0.0) || std::isinf(max_acceleration))
        return distance / max_speed;
    // Accelerating to the top speed and braking from it takes max_speed^2 / max_acceleration of the distance.
    if (distance >= max_speed * max_speed / max_acceleration)
        return distance / max_speed + max_speed / max_acceleration;
    return 2.0 * std::sqrt(distance / max_acceleration);
}

ReferenceRoutes computeReferenceRoutes(const World &world, const Pose2 &start, const ReferenceRouteConfig &config)
{
    const GridGeometry &grid = world.geometry();
    const Index start_cell = grid.indexOf(start.position());
    requireUsable(world, start_cell, config);
    const std::vector<std::uint8_t> reachable =
        reachableWorldCells(world, start_cell, config.observability.robot_radius_m);
    const std::vector<Position> candidates = observationViewpoints(grid, start_cell, reachable, config.observability);

    // 1. Cover: the start's view, then greedy picks; the larger shares continue the smaller ones' picks.
    ViewpointCover cover(world, reachable, candidates, config.observability);
    cover.take(0);
    std::vector<std::size_t> chosen{0};
    std::vector<double> shares = config.shares;
    std::sort(shares.begin(), shares.end());
    std::vector<std::size_t> chosen_count;
    std::vector<std::size_t> covered_at;
    std::vector<std::size_t> targets;
    for (const double share : shares)
    {
        const auto target = static_cast<std::size_t>(std::ceil(share * static_cast<double>(cover.observableCells())));
        targets.push_back(target);
        const std::vector<std::size_t> taken = cover.takeUntil(target);
        chosen.insert(chosen.end(), taken.begin(), taken.end());
        chosen_count.push_back(chosen.size());
        covered_at.push_back(cover.coveredCells());
    }
    std::vector<std::size_t> cells;
    for (const std::size_t index : chosen)
        cells.push_back(grid.linear(grid.indexOf(candidates[index])));

    // 2 and 3. Order and drive, one tour per share over the viewpoints its cover chose.
    const LatticePaths paths(grid, reachable);
    const std::vector<std::vector<double>> cost = distanceMatrix(paths, cells);
    ReferenceRoutes result;
    result.observable_area_m2 = static_cast<double>(cover.observableCells()) * grid.cellArea();
    for (const double share : config.shares)
    {
        const std::size_t k = static_cast<std::size_t>(std::find(shares.begin(), shares.end(), share) - shares.begin());
        const std::vector<std::size_t> tour = shortOpenTour(leadingBlock(cost, chosen_count[k]));
        // The route as the cover planned it, looking all around at each viewpoint, and the same route stopping only
        // (what the robot saw driving in is mostly what lies behind it): the sooner of the two that sees the share.
        ReferenceRoute best;
        for (const bool look_around : {true, false})
        {
            ReferenceRoute route;
            route.share = share;
            route.looks_around = look_around;
            const std::vector<Sighting> sightings =
                driveTour(paths, grid, cells, tour, RouteDriver(start, config, look_around), route);
            const bool seen = findWhenSeen(world, cover, config, sightings, targets[k], route);
            if (look_around)
            {
                route.seen_share = static_cast<double>(covered_at[k]) / static_cast<double>(cover.observableCells());
                route.reached = seen || route.seen_share >= share;
                best = route;
            }
            else if (seen && route.time_to_share_s < best.time_to_share_s)
            {
                route.seen_share = best.seen_share;
                route.reached = true;
                best = route;
            }
        }
        result.routes.push_back(best);
    }
    return result;
}

}  // namespace nbv
