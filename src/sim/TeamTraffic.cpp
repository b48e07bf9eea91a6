#include "nbv/sim/TeamTraffic.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "nbv/common/GridNeighbours.hpp"
#include "nbv/common/RobotModel.hpp"

namespace nbv
{
namespace
{
/// The steps of the prediction over the horizon.
constexpr int kPredictionSteps = 10;
/// The search for a place aside looks at no more cells than a square of this side (m) holds: a place aside lies
/// near, or making way does not help.
constexpr double kAsideSearchSide_m = 16.0;

double distanceToSegment(const Position &point_m, const Position &from_m, const Position &to_m)
{
    const Position along = to_m - from_m;
    const double length_squared = along.squaredNorm();
    const double t = length_squared > 0.0 ? std::clamp((point_m - from_m).dot(along) / length_squared, 0.0, 1.0) : 0.0;
    return (point_m - (from_m + t * along)).norm();
}

/// The distance from `point_m` to `other` and the polyline of its route (which starts near it).
double distanceToRoute(const Position &point_m, const Teammate &other)
{
    double nearest_m = (point_m - other.position_m).norm();
    Position previous = other.position_m;
    for (const Position &waypoint : other.route)
    {
        nearest_m = std::min(nearest_m, distanceToSegment(point_m, previous, waypoint));
        previous = waypoint;
    }
    return nearest_m;
}

std::vector<Position> wayTo(std::size_t goal, std::size_t start,
                            const std::unordered_map<std::size_t, std::size_t> &parent, const GridGeometry &grid,
                            const Position &from_m)
{
    std::vector<Position> way;
    for (std::size_t cell = goal; cell != start; cell = parent.at(cell))
        way.push_back(grid.centerOf(grid.indexOfLinear(cell)));
    way.push_back(from_m);
    return {way.rbegin(), way.rend()};
}

}  // namespace

std::optional<double> beamMeetsTeammate(const Position &sensor_m, const Position &direction,
                                        const std::vector<Teammate> &teammates, double radius_m, double limit_m)
{
    std::optional<double> nearest;
    for (const Teammate &teammate : teammates)
    {
        const Position to_centre = teammate.position_m - sensor_m;
        const double along_m = to_centre.dot(direction);
        const double aside_squared = to_centre.squaredNorm() - along_m * along_m;
        if (aside_squared > radius_m * radius_m)
            continue;
        const double half_chord_m = std::sqrt(radius_m * radius_m - aside_squared);
        if (along_m + half_chord_m < 0.0)
            continue;  // behind the sensor
        const double meet_m = std::max(0.0, along_m - half_chord_m);
        if (meet_m <= limit_m && (!nearest || meet_m < *nearest))
            nearest = meet_m;
    }
    return nearest;
}

void hideTeammates(LaserScan &scan, const Pose2 &sensor, const std::vector<Teammate> &teammates, double radius_m)
{
    if (teammates.empty())
        return;
    const Position origin = sensor.position();
    scan.clears_only.assign(scan.ranges_m.size(), 0);
    forEachBeamDirection(scan.ranges_m.size(), sensor.yaw_rad, scan.angle_min_rad, scan.angle_increment_rad,
                         [&](std::size_t beam, const Position &direction)
                         {
                             if (scan.isDropout(beam))
                                 return;
                             if (const std::optional<double> meet_m =
                                     beamMeetsTeammate(origin, direction, teammates, radius_m, scan.freeRange(beam)))
                             {
                                 scan.ranges_m[beam] = *meet_m;
                                 scan.clears_only[beam] = 1;
                             }
                         });
}

std::optional<std::size_t> touchedTeammate(const Position &position_m, const std::vector<Teammate> &teammates,
                                           double radius_m)
{
    for (const Teammate &teammate : teammates)
        if ((teammate.position_m - position_m).norm() < 2.0 * radius_m)
            return teammate.robot;
    return std::nullopt;
}

std::optional<std::size_t> teammateInTheWay(const Pose2 &pose, const Twist &command, double speed_mps,
                                            const std::vector<Teammate> &teammates, double radius_m,
                                            const TrafficRules &rules)
{
    if (command.linear_mps == 0.0 || teammates.empty())
        return std::nullopt;  // a robot turning on the spot sweeps no more than its body
    const double speed = std::copysign(std::max(std::abs(command.linear_mps), std::abs(speed_mps)), command.linear_mps);
    const double keep_m = 2.0 * radius_m + rules.stop_margin_m;
    const double dt_s = rules.horizon_s / kPredictionSteps;
    Pose2 ahead = pose;
    for (int step = 0; step < kPredictionSteps; ++step)
    {
        ahead = integrateUnicycle(ahead, Twist{speed, command.angular_radps}, dt_s);
        for (const Teammate &teammate : teammates)
        {
            const double now_m = (teammate.position_m - pose.position()).norm();
            const double then_m = (teammate.position_m - ahead.position()).norm();
            if (then_m < keep_m && then_m < now_m)
                return teammate.robot;
        }
    }
    return std::nullopt;
}

std::optional<std::vector<Position>> wayAside(const FootprintChecker &footprint, const Position &from_m,
                                              const Teammate &other, const std::vector<Teammate> &bystanders,
                                              double radius_m, const TrafficRules &rules)
{
    const GridGeometry &grid = footprint.map().geometry();
    const Index start_cell = grid.indexOf(from_m);
    if (!grid.contains(start_cell))
        return std::nullopt;
    const double aside_m = 2.0 * radius_m + rules.aside_margin_m;
    const double pass_m = 2.0 * radius_m + rules.stop_margin_m;  // never through the other's body
    const double side_cells = kAsideSearchSide_m / grid.resolution();
    const auto max_cells = static_cast<std::size_t>(side_cells * side_cells);
    const std::size_t start = grid.linear(start_cell);
    std::unordered_map<std::size_t, std::size_t> parent{{start, start}};
    std::vector<std::size_t> queue{start};
    for (std::size_t head = 0; head < queue.size() && head < max_cells; ++head)
    {
        const std::size_t cell = queue[head];
        const Index index = grid.indexOfLinear(cell);
        const Position centre = grid.centerOf(index);
        if (head > 0 && distanceToRoute(centre, other) >= aside_m)
            return wayTo(cell, start, parent, grid, from_m);
        for (const Index &step : kEightNeighbours)
        {
            const Index next = index + step;
            if (!grid.contains(next) || parent.count(grid.linear(next)) != 0)
                continue;
            const Position next_centre = grid.centerOf(next);
            const auto in_the_way = [&](const Teammate &teammate)
            { return (next_centre - teammate.position_m).norm() < pass_m; };
            if (in_the_way(other) || std::any_of(bystanders.begin(), bystanders.end(), in_the_way) ||
                !footprint.isFree(next_centre))
                continue;
            parent.emplace(grid.linear(next), cell);
            queue.push_back(grid.linear(next));
        }
    }
    return std::nullopt;
}

}  // namespace nbv
