#include "nbv/sim/ReferenceRoute.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "LatticePaths.hpp"
#include "RouteDriver.hpp"
#include "ViewpointCover.hpp"
#include "nbv/exploration/TourOrder.hpp"

namespace nbv
{
namespace
{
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

/// Drives from viewpoint cell `from` to viewpoint cell `to` along the taut shortest lattice path.
void driveLeg(const LatticePaths &paths, std::size_t from, std::size_t to, RouteDriver &driver, ReferenceRoute &route)
{
    const std::vector<Position> corners = paths.straightened(paths.path(from, to));
    for (std::size_t c = 1; c < corners.size(); ++c)
    {
        driver.drive(route, route.path.back(), corners[c]);
        route.path.push_back(corners[c]);
    }
}

/// Arrives at viewpoint cell `cell`: notes it, looks (around), and counts what the robot saw since the last stop.
void stopAt(const GridGeometry &grid, std::size_t cell, RouteDriver &driver, SightCounter &counter,
            ReferenceRoute &route)
{
    route.viewpoints.push_back(grid.centerOf(grid.indexOfLinear(cell)));
    if (route.path.empty())
        route.path.push_back(route.viewpoints.back());
    driver.lookAround(route, route.viewpoints.back());
    for (const Sighting &sighting : driver.takeSightings())
        counter.see(sighting, route);
}

/// Drives the viewpoints `cells` (the start first) in the order `tour`, each leg the taut shortest lattice path,
/// until it has seen the counter's target or taken longer than `give_up_s`.
void driveTour(const LatticePaths &paths, const GridGeometry &grid, const std::vector<std::size_t> &cells,
               const std::vector<std::size_t> &tour, RouteDriver driver, SightCounter counter, double give_up_s,
               ReferenceRoute &route)
{
    for (std::size_t k = 0; k < tour.size() && !counter.reached() && route.time() <= give_up_s; ++k)
    {
        if (k > 0)
            driveLeg(paths, cells[tour[k - 1]], cells[tour[k]], driver, route);
        stopAt(grid, cells[tour[k]], driver, counter, route);
    }
}

/// What a next-best-view route needs of the cover: the viewpoints' cells and what each sees, and the travel
/// costs between them.
struct ViewpointSet
{
    const ViewpointCover &cover;
    const std::vector<std::size_t> &candidates;  // cover candidates, the start first
    const std::vector<std::size_t> &cells;       // their cells
    const std::vector<std::vector<double>> &cost_m;
};

/// The unvisited viewpoint with the most not yet seen observable cells per second of travel (the look around
/// included), or none when none sees anything new. Lazily: a stale count is an upper bound.
std::optional<std::size_t> nextBestView(const ViewpointSet &views, const SightCounter &counter, std::size_t here,
                                        double look_s, double speed_mps, std::vector<double> &stale_gain)
{
    const auto seconds = [&](std::size_t view) { return views.cost_m[here][view] / speed_mps + look_s + 1e-3; };
    std::vector<std::pair<double, std::size_t>> bounds;
    for (std::size_t view = 0; view < stale_gain.size(); ++view)
        if (stale_gain[view] > 0.0)
            bounds.emplace_back(stale_gain[view] / seconds(view), view);
    std::sort(bounds.begin(), bounds.end(),
              [](const auto &a, const auto &b)
              { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    std::optional<std::size_t> best;
    double best_score = 0.0;
    for (const auto &[bound, view] : bounds)
    {
        if (best && bound <= best_score)
            break;
        std::size_t gain = 0;
        views.cover.forEachCellSeenBy(views.candidates[view], [&](std::size_t cell) { gain += !counter.isSeen(cell); });
        stale_gain[view] = static_cast<double>(gain);
        const double score = stale_gain[view] / seconds(view);
        if (stale_gain[view] > 0.0 && (!best || score > best_score))
            best = view, best_score = score;
    }
    return best;
}

/// A route that goes, from the start, to the next best view each time (with the ground truth, so with exact gains)
/// until it has seen the counter's target (or taken longer than `give_up_s`): aware of what it has seen on the
/// way, where a tour over a fixed cover is not.
void driveNextBestViews(const LatticePaths &paths, const GridGeometry &grid, const ViewpointSet &views,
                        const ReferenceRouteConfig &config, RouteDriver driver, SightCounter counter, double give_up_s,
                        ReferenceRoute &route)
{
    const double look_s = route.looks_around ? stopToStopTime(std::max(0.0, 2.0 * kPi - config.laser.field_of_view_rad),
                                                              config.robot.max_angular_speed_radps,
                                                              config.robot.max_angular_acceleration_radps2)
                                             : 0.0;
    std::vector<double> stale_gain(views.cells.size(), std::numeric_limits<double>::max());
    stale_gain[0] = 0.0;
    std::size_t here = 0;
    stopAt(grid, views.cells[here], driver, counter, route);
    while (!counter.reached() && route.time() <= give_up_s)
    {
        const std::optional<std::size_t> next =
            nextBestView(views, counter, here, look_s, config.robot.max_linear_speed_mps, stale_gain);
        if (!next)
            return;
        driveLeg(paths, views.cells[here], views.cells[*next], driver, route);
        stopAt(grid, views.cells[*next], driver, counter, route);
        stale_gain[*next] = 0.0;
        here = *next;
    }
}

/// The cover of one share: how many of the chosen viewpoints (the start first) it takes, how many cells they see,
/// and how many it needs.
struct CoverStep
{
    double share;
    std::size_t chosen;
    std::size_t covered;
    std::size_t target;
};

/// The viewpoints the covers chose, in the order taken, and each share's step.
struct CoverSteps
{
    std::vector<std::size_t> chosen;
    std::vector<CoverStep> steps;

    const CoverStep &at(double share) const
    {
        return *std::find_if(steps.begin(), steps.end(), [&](const CoverStep &step) { return step.share == share; });
    }
};

/// The start, then the greedy picks to each share in increasing order (each continuing the last).
CoverSteps coverShares(ViewpointCover &cover, std::vector<double> shares)
{
    CoverSteps result;
    cover.take(0);
    result.chosen.push_back(0);
    std::sort(shares.begin(), shares.end());
    for (const double share : shares)
    {
        const auto target = static_cast<std::size_t>(std::ceil(share * static_cast<double>(cover.observableCells())));
        const std::vector<std::size_t> taken = cover.takeUntil(target);
        result.chosen.insert(result.chosen.end(), taken.begin(), taken.end());
        result.steps.push_back({share, result.chosen.size(), cover.coveredCells(), target});
    }
    return result;
}

/// Everything a route is driven with.
struct RouteContext
{
    const World &world;
    const Pose2 &start;
    const ReferenceRouteConfig &config;
    const LatticePaths &paths;
    ViewpointSet views;
};

/// Four feasible routes to the share, of which the one that sees it soonest is the reference: the tour over the
/// share's cover and the next-best-view route over all chosen viewpoints, each looking all around at its viewpoints
/// (as the cover planned) or only stopping there (what lies behind the robot at a viewpoint is mostly what it saw
/// driving in). The tour that looks around sees whatever the cover saw.
ReferenceRoute soonestRoute(const RouteContext &context, double share, const CoverStep &step,
                            const std::vector<std::size_t> &tour)
{
    const GridGeometry &grid = context.world.geometry();
    ReferenceRoute best;
    for (const bool next_best_view : {true, false})
        for (const bool look_around : {false, true})
        {
            ReferenceRoute route;
            route.share = share;
            route.looks_around = look_around;
            route.next_best_view = next_best_view;
            const RouteDriver driver(context.start, context.config, look_around);
            const SightCounter counter(context.world, context.views.cover, context.config, step.target);
            // A route slower than the best so far may stop there.
            const double give_up_s = best.reached ? best.time_to_share_s : std::numeric_limits<double>::infinity();
            if (next_best_view)
                driveNextBestViews(context.paths, grid, context.views, context.config, driver, counter, give_up_s,
                                   route);
            else
                driveTour(context.paths, grid, context.views.cells, tour, driver, counter, give_up_s, route);
            const bool cover_plan = !next_best_view && look_around;
            if ((route.reached && (!best.reached || route.time_to_share_s < best.time_to_share_s)) ||
                (!best.reached && cover_plan))
                best = route;  // the soonest, or, when none sees the share, the cover's plan to its end
        }
    if (!best.reached)
        best.time_to_share_s = best.time(), best.path_length_to_share_m = best.path_length_m;
    return best;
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
    const CoverSteps steps = coverShares(cover, config.shares);
    std::vector<std::size_t> cells;
    for (const std::size_t index : steps.chosen)
        cells.push_back(grid.linear(grid.indexOf(candidates[index])));

    // 2 to 4. Order, drive and watch: per share the route that sees it soonest.
    const LatticePaths paths(grid, reachable);
    const std::vector<std::vector<double>> cost = distanceMatrix(paths, cells);
    const RouteContext context{world, start, config, paths, ViewpointSet{cover, steps.chosen, cells, cost}};
    ReferenceRoutes result;
    result.observable_area_m2 = static_cast<double>(cover.observableCells()) * grid.cellArea();
    for (const double share : config.shares)
    {
        const CoverStep &step = steps.at(share);
        ReferenceRoute route = soonestRoute(context, share, step, shortOpenTour(leadingBlock(cost, step.chosen)));
        route.seen_share = static_cast<double>(step.covered) / static_cast<double>(cover.observableCells());
        result.routes.push_back(route);
    }
    return result;
}

}  // namespace nbv
