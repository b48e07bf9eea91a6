#pragma once

#include <vector>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/RobotModel.hpp"
#include "nbv/sim/Episode.hpp"
#include "nbv/sim/ExplorationMetrics.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// A yardstick for exploration: the route a robot that already holds the ground-truth map would drive to see a share
/// of the observable area, from the same start, with the same sensor, body and limits.
///
/// 1. Cover: viewpoints from the observable area's own lattice (observationViewpoints()), chosen greedily, the one
///    that sees the most not yet seen observable cells first, after the start, until the share is seen.
/// 2. Order, two ways, on shortest lattice path lengths (8-connected, over the cells where the navigation footprint
///    fits, as A* moves): an open tour from the start over the share's cover by nearest neighbour, 2-opt and Or-opt;
///    and a next-best-view order over the largest share's cover, each time to the viewpoint that sees the most not
///    yet seen cells per second of travel, until the share is seen.
/// 3. Drive: each leg the shortest lattice path, drawn taut (straight segments over such cells only), stop and go:
///    each straight segment at the robot's limits (accelerate, cruise at the maximum speed, brake), a turn on the
///    spot at each corner at the angular limits, and at each viewpoint either a turn through the laser's blind
///    sector (360 degrees less the field of view), so that it sees all around as the cover assumed, or only a stop.
/// 4. Watch: what the laser sees on the way (its field of view ahead every 0.5 m and while it turns, with its beams)
///    and all around after a look around (with the model's rays); a route's time and path to the share are those
///    at which it has first seen it. Of the four routes (two orders, looking around or not) the soonest is the
///    reference.
///
/// The cover and the orders are heuristics and the robot stops where it need not, so the route is a feasible way to
/// see the share and its time an upper bound on the best possible, not the optimum. A planner's time over the
/// reference's says how far it is at most from the best; a ratio below 1 is possible (a planner that does not stop
/// at corners and sees at every scan can beat the heuristic).
struct ReferenceRouteConfig
{
    /// The laser's range, the rays it casts and the lattice of viewpoints; the robot radius is the navigation
    /// footprint's, as for the observable area (observabilityModelFor()).
    ObservabilityModel observability;
    RobotConfig robot;  ///< speed and acceleration limits
    LaserModel laser;   ///< its field of view sets the turn at each viewpoint
    /// Shares of the observable area (0 .. 1] to compute a route for, one route each.
    std::vector<double> shares{0.9, 0.99};
};

/// The configuration for an episode's robot, laser and observable area.
ReferenceRouteConfig referenceRouteConfigFor(const EpisodeConfig &config);

/// The route to one share of the observable area.
struct ReferenceRoute
{
    double share{0.0};  ///< the share asked for
    /// Whether the route sees it (the laser model may not reach some cells); if not, the times to the share are the
    /// whole route's.
    bool reached{false};
    double seen_share{0.0};  ///< the share the cover's viewpoints see from where they stand
    /// Whether the robot looks all around at each viewpoint, as the cover planned, or only stops there.
    bool looks_around{true};
    /// Whether it takes the viewpoints in the order of the next-best-view rule rather than the tour's.
    bool next_best_view{false};
    std::vector<Position> viewpoints;  ///< in the order driven, the start first
    std::vector<Position> path;        ///< the polyline driven, the start first, through every viewpoint
    double path_length_m{0.0};         ///< its length (m), to the last viewpoint
    double drive_time_s{0.0};          ///< time spent on straight segments (s)
    double turn_time_s{0.0};           ///< time spent turning on the spot, at corners and viewpoints (s)
    /// The time to drive it to its last viewpoint (s): a route stops at the viewpoint where it has seen the share.
    double time() const { return drive_time_s + turn_time_s; }
    /// When the robot has first seen the share on the way (s), counting what the laser sees while it drives and
    /// turns as well as at the viewpoints: the reference time, at most time().
    double time_to_share_s{0.0};
    /// How far it has driven by then (m): the reference path length.
    double path_length_to_share_m{0.0};
};

/// The reference routes over one world from one start.
struct ReferenceRoutes
{
    double observable_area_m2{0.0};      ///< on the world's grid
    std::vector<ReferenceRoute> routes;  ///< one per share, in the configuration's order
};

/// Computes one route per share from `start`. Throws std::invalid_argument when the start is not on a free cell or
/// a share lies outside (0, 1].
ReferenceRoutes computeReferenceRoutes(const World &world, const Pose2 &start, const ReferenceRouteConfig &config);

/// The time (s) to move `distance` from standing to standing with at most `max_speed` and `max_acceleration` (a
/// trapezoidal or, for a short move, triangular speed profile); for a turn, an angle and the angular limits.
double stopToStopTime(double distance, double max_speed, double max_acceleration);

}  // namespace nbv
