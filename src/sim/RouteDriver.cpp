#include "RouteDriver.hpp"

#include <algorithm>
#include <cmath>

namespace nbv
{
namespace
{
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

}  // namespace

RouteDriver::RouteDriver(const Pose2 &start, const ReferenceRouteConfig &config, bool look_around)
  : look_around_(look_around)
  , robot_(config.robot)
  , scan_turn_rad_(std::max(0.0, 2.0 * kPi - config.laser.field_of_view_rad))
  , heading_rad_(start.yaw_rad)
{
}

void RouteDriver::lookAround(ReferenceRoute &route, const Position &at_m)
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

void RouteDriver::drive(ReferenceRoute &route, const Position &from_m, const Position &to_m)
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

std::vector<Sighting> RouteDriver::takeSightings()
{
    std::vector<Sighting> taken;
    taken.swap(sightings_);
    return taken;
}

double RouteDriver::turnTime(double angle_rad) const
{
    return stopToStopTime(angle_rad, robot_.max_angular_speed_radps, robot_.max_angular_acceleration_radps2);
}

void RouteDriver::turnTo(ReferenceRoute &route, double heading_rad)
{
    double turn_rad = std::abs(wrapAngle(heading_rad - heading_rad_));
    if (turned_around_)
        turn_rad = std::min(std::abs(wrapAngle(heading_rad - heading_rad_ - scan_turn_rad_)),
                            std::abs(wrapAngle(heading_rad - heading_rad_ + scan_turn_rad_)));
    turned_around_ = false;
    route.turn_time_s += turnTime(turn_rad);
    heading_rad_ = heading_rad;
}

SightCounter::SightCounter(const World &world, const ViewpointCover &cover, const ReferenceRouteConfig &config,
                           std::size_t target_cells)
  : world_(world)
  , cover_(cover)
  , model_(config.observability)
  , laser_(config.laser)
  // Beams closer than a cell apart at the range see no cell more: at most one per cell of arc at the range.
  , beam_count_(std::min(config.laser.beam_count,
                         static_cast<int>(std::ceil(config.laser.field_of_view_rad * config.laser.range_max_m /
                                                    world.geometry().resolution())) +
                             1))
  , target_cells_(target_cells)
  , seen_(world.geometry().cellCount(), 0)
{
}

void SightCounter::see(const Sighting &sighting, ReferenceRoute &route)
{
    if (reached())
        return;
    const auto mark = [&](std::size_t cell)
    {
        if (!seen_[cell] && cover_.isObservable(cell))
        {
            seen_[cell] = 1;
            ++seen_cells_;
        }
    };
    if (sighting.all_around)
        forEachVisibleCell(world_, sighting.at_m, model_, mark);
    else  // the laser's beams, as a scan of the episode's laser sees
        forEachBeamDirection(static_cast<std::size_t>(beam_count_), sighting.heading_rad,
                             -0.5 * laser_.field_of_view_rad, laser_.field_of_view_rad / std::max(1, beam_count_ - 1),
                             [&](std::size_t, const Position &direction)
                             {
                                 // Each cell the beam passes, up to and including the first wall cell.
                                 traverseRayInGrid(world_.geometry(), sighting.at_m,
                                                   sighting.at_m + model_.sensor_range_m * direction,
                                                   [&](std::size_t cell)
                                                   {
                                                       mark(cell);
                                                       return !world_.isWall(world_.geometry().indexOfLinear(cell));
                                                   });
                             });
    if (reached())
    {
        route.reached = true;
        route.time_to_share_s = sighting.time_s;
        route.path_length_to_share_m = sighting.path_length_m;
    }
}

}  // namespace nbv
