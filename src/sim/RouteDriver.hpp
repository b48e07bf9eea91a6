#pragma once

#include <cstdint>
#include <vector>

#include "ViewpointCover.hpp"
#include "nbv/sim/ReferenceRoute.hpp"

namespace nbv
{
/// Where the robot looks along a reference route: ahead with the laser's field of view while it drives and turns,
/// all around after a look around at a viewpoint.
struct Sighting
{
    double time_s;         ///< when (s from the start)
    double path_length_m;  ///< how far it has driven by then
    Position at_m;
    double heading_rad;
    bool all_around;
};

/// The reference route's time model: a route driven stop and go, each straight segment at the linear limits
/// (stopToStopTime), a turn on the spot at the angular limits before each, and at a viewpoint, if it looks around,
/// a turn through the laser's blind sector. Adds the times and the length up in a ReferenceRoute and records where
/// the robot looks: every 0.5 m of a segment, and a few times in a look around.
class RouteDriver
{
public:
    /// Without `look_around` the robot only stops at each viewpoint, seeing what its laser sees ahead.
    RouteDriver(const Pose2 &start, const ReferenceRouteConfig &config, bool look_around);

    /// At a viewpoint: turns through the blind sector, looking as it turns (or, without looks around, only stops).
    void lookAround(ReferenceRoute &route, const Position &at_m);
    /// Drives straight from `from_m` to `to_m`, turning towards it first, looking ahead on the way.
    void drive(ReferenceRoute &route, const Position &from_m, const Position &to_m);
    /// The sightings recorded since the last call.
    std::vector<Sighting> takeSightings();

private:
    double turnTime(double angle_rad) const;
    /// The turn to `heading_rad`; after a look around, which way it turned is chosen to leave the shorter turn.
    void turnTo(ReferenceRoute &route, double heading_rad);

    bool look_around_;
    RobotConfig robot_;
    double scan_turn_rad_;
    double heading_rad_;
    bool turned_around_{false};
    std::vector<Sighting> sightings_;
};

/// Counts the observable cells the sightings of a route see (all around with the observability model's rays, as
/// the cover counts; ahead with the laser's beams, as a scan in an episode sees, but no more than one per cell of
/// arc at the laser's range), and notes in the route when it first sees `target_cells` of them: its time
/// and path length to its share.
class SightCounter
{
public:
    /// `world` and `cover` must outlive the counter.
    SightCounter(const World &world, const ViewpointCover &cover, const ReferenceRouteConfig &config,
                 std::size_t target_cells);

    /// Counts what `sighting` sees; when that reaches the target for the first time, sets the route's time and path
    /// length to its share.
    void see(const Sighting &sighting, ReferenceRoute &route);
    /// True once the target is seen.
    bool reached() const { return seen_cells_ >= target_cells_; }
    /// True for a world cell (linear index) some sighting saw.
    bool isSeen(std::size_t cell) const { return seen_[cell] != 0; }

private:
    const World &world_;
    const ViewpointCover &cover_;
    ObservabilityModel model_;
    LaserModel laser_;
    int beam_count_;  ///< the laser's, or fewer where its beams are denser than the world's cells
    std::size_t target_cells_;
    std::vector<std::uint8_t> seen_;
    std::size_t seen_cells_{0};
};

}  // namespace nbv
