#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/RobotModel.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/FootprintChecker.hpp"

namespace nbv
{
/// Another robot of the team, as one robot sees it: which one, and where its centre is. Every robot of a team has
/// the same round body (EpisodeConfig::robot).
struct Teammate
{
    std::size_t robot{0};         ///< its index in the team (0: the first, which has the right of way over all)
    Position position_m{0, 0};    ///< its centre
    std::vector<Position> route;  ///< the way it still means to drive (its navigation path), nearest point first
};

/// How robots of a team keep out of each other's way.
struct TrafficRules
{
    /// A robot stops when its motion would bring its centre this close to a teammate's within `horizon_s`, beyond the
    /// two radii (m): the margin covers the few centimetres both brake through.
    double stop_margin_m{0.1};
    /// How far ahead a robot predicts its own motion (s): one second at 0.5 m/s and 1 m/s^2 of braking leaves a
    /// robot that stops at once more than a braking distance short of the margin.
    double horizon_s{1.0};
    /// A robot stops a teammate this long (s) before it makes way for it.
    double patience_s{1.0};
    /// A robot that makes way drives to where its centre is this far, beyond the two radii, from the whole way the
    /// other means to drive (m).
    double aside_margin_m{0.3};
    /// A robot waiting aside drives on after this long (s) even when the other has not passed ...
    double max_wait_s{30.0};
    /// ... or when the other has not moved for this long (s): it is held up itself, and waiting frees nothing.
    double still_s{5.0};
};

/// How far along the beam from `sensor_m` in (unit) `direction` it meets a teammate's body first, within `limit_m`;
/// nothing when the beam passes every body of `radius_m` around the teammates' centres.
std::optional<double> beamMeetsTeammate(const Position &sensor_m, const Position &direction,
                                        const std::vector<Teammate> &teammates, double radius_m, double limit_m);

/// Cuts the beams of `scan`, taken at `sensor`, that meet a teammate's body there and marks them clears_only: they
/// clear the free space before the teammate, but the map never holds a teammate as a wall, nor the space it hides as
/// seen. What a robot on a real team does too: it knows where its teammates are and filters them out of its scans.
void hideTeammates(LaserScan &scan, const Pose2 &sensor, const std::vector<Teammate> &teammates, double radius_m);

/// The teammate a robot of `radius_m` at `position_m` touches (the two bodies overlap), if any.
std::optional<std::size_t> touchedTeammate(const Position &position_m, const std::vector<Teammate> &teammates,
                                           double radius_m);

/// The teammate the robot at `pose`, driving `command` (at least at `speed_mps` along its heading), would come
/// closer to than the two radii and `rules.stop_margin_m` within `rules.horizon_s`, while drawing nearer to it.
std::optional<std::size_t> teammateInTheWay(const Pose2 &pose, const Twist &command, double speed_mps,
                                            const std::vector<Teammate> &teammates, double radius_m,
                                            const TrafficRules &rules);

/// The way, from `from_m` through the cells where `footprint` fits and no teammate stands (`other` nor any of
/// `bystanders`, by the two radii and `rules.stop_margin_m`), to the nearest place (in steps) whose distance to
/// `other`'s centre and to every point of its route is at least the two radii and `rules.aside_margin_m`; nothing
/// when there is none near. The robot drives there to let `other` pass.
std::optional<std::vector<Position>> wayAside(const FootprintChecker &footprint, const Position &from_m,
                                              const Teammate &other, const std::vector<Teammate> &bystanders,
                                              double radius_m, const TrafficRules &rules);

}  // namespace nbv
