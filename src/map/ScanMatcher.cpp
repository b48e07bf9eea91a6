#include "nbv/map/ScanMatcher.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

namespace nbv
{
namespace
{
/// The map's wallness at a point (wallness()), bilinear between the four nearest cell centres, and its gradient.
struct Interpolated
{
    double value{0.5};
    Eigen::Vector2d gradient{0.0, 0.0};
    bool known{false};  // at least one of the four cells is a wall
};

/// How much a cell says "a wall is here": 0 for free and unknown cells, rising from 0 to 1 with the occupancy of an
/// occupied one. Free and unknown cells alike must not attract a return: with the occupancy itself, the unknown
/// cells' 0.5 over a free cell's 0.4 (after one scan) pulls the returns that land in free space out into the unknown.
double wallness(const OccupancyMap &map, const Index &cell)
{
    return map.state(cell) == CellState::Occupied ? std::max(0.0, 2.0 * map.probability(cell) - 1.0) : 0.0;
}

Interpolated interpolate(const OccupancyMap &map, const Position &point_m)
{
    const GridGeometry &grid = map.geometry();
    const double resolution = grid.resolution();
    // In cell units, with cell centres on whole numbers.
    const double u = (point_m.x() - grid.origin().x()) / resolution - 0.5;
    const double v = (point_m.y() - grid.origin().y()) / resolution - 0.5;
    const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(v));
    const double fx = u - x0, fy = v - y0;
    const double p00 = wallness(map, Index(x0, y0)), p10 = wallness(map, Index(x0 + 1, y0));
    const double p01 = wallness(map, Index(x0, y0 + 1)), p11 = wallness(map, Index(x0 + 1, y0 + 1));
    Interpolated out;
    // Only a point next to a wall cell tells where the scan lies; one in open space has no gradient anyway.
    out.known = p00 > 0.0 || p10 > 0.0 || p01 > 0.0 || p11 > 0.0;
    out.value = (1 - fy) * ((1 - fx) * p00 + fx * p10) + fy * ((1 - fx) * p01 + fx * p11);
    out.gradient.x() = ((1 - fy) * (p10 - p00) + fy * (p11 - p01)) / resolution;
    out.gradient.y() = ((1 - fx) * (p01 - p00) + fx * (p11 - p10)) / resolution;
    return out;
}

/// The scan's end points in the sensor frame, every `stride`-th return. A return marks the cell it falls in, whose
/// centre lies within half a cell of it either way (walls lie anywhere on the map's grid), so the end point itself is
/// what matches the occupancy's peak, unbiased.
std::vector<Eigen::Vector2d> endPoints(const LaserScan &scan, int stride)
{
    std::vector<Eigen::Vector2d> points;
    for (std::size_t beam = 0; beam < scan.ranges_m.size(); beam += static_cast<std::size_t>(stride))
    {
        const double range = scan.ranges_m[beam];
        if (!scan.isReturn(beam) || range >= scan.range_max_m)
            continue;  // a dropout, no return, or a teammate
        const double angle = scan.beamAngle(beam);
        points.emplace_back(range * std::cos(angle), range * std::sin(angle));
    }
    return points;
}

}  // namespace

std::optional<Pose2> matchScan(const OccupancyMap &map, const LaserScan &scan, const Pose2 &guess,
                               const ScanMatchingConfig &config)
{
    const std::vector<Eigen::Vector2d> points = endPoints(scan, std::max(1, config.beam_stride));
    if (points.size() < config.min_points)
        return std::nullopt;
    Eigen::Vector3d pose(guess.x_m, guess.y_m, guess.yaw_rad);
    for (int iteration = 0; iteration < config.iterations; ++iteration)
    {
        const double c = std::cos(pose.z()), s = std::sin(pose.z());
        Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
        Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
        std::size_t used = 0;
        for (const Eigen::Vector2d &p : points)
        {
            const Position world(pose.x() + c * p.x() - s * p.y(), pose.y() + s * p.x() + c * p.y());
            const Interpolated m = interpolate(map, world);
            if (!m.known)
                continue;
            ++used;
            // d(world point)/d(yaw)
            const Eigen::Vector2d rotated(-s * p.x() - c * p.y(), c * p.x() - s * p.y());
            const Eigen::Vector3d jacobian(m.gradient.x(), m.gradient.y(), m.gradient.dot(rotated));
            const double residual = 1.0 - m.value;
            hessian += jacobian * jacobian.transpose();
            gradient += jacobian * residual;
        }
        if (used < config.min_points)
            return std::nullopt;
        // The guess as a prior (the odometry knows the last few centimetres well): without it a young map, a wall
        // seen once, lets a match slide along it by a cell or more, and the map built at that pose keeps the error.
        const Eigen::Vector3d prior_weight = static_cast<double>(used) * config.prior_weight;
        const Eigen::Vector3d guess_vector(guess.x_m, guess.y_m, guess.yaw_rad);
        Eigen::Vector3d from_guess = pose - guess_vector;
        from_guess.z() = std::remainder(from_guess.z(), 2.0 * kPi);
        hessian.diagonal() += prior_weight;
        gradient -= prior_weight.cwiseProduct(from_guess);
        // Levenberg's damping keeps a step on a flat stretch of the map (a long corridor) from running away.
        hessian.diagonal() *= 1.0 + 1e-3;
        hessian.diagonal().array() += 1e-6;
        const Eigen::Vector3d step = hessian.ldlt().solve(gradient);
        if (!step.allFinite())
            return std::nullopt;
        pose += step;
        if (step.head<2>().norm() < 1e-4 && std::abs(step.z()) < 1e-4)
            break;
    }
    const double moved_m = std::hypot(pose.x() - guess.x_m, pose.y() - guess.y_m);
    const double turned_rad = std::abs(std::remainder(pose.z() - guess.yaw_rad, 2.0 * kPi));
    if (moved_m > config.max_correction_m || turned_rad > config.max_correction_rad)
        return std::nullopt;
    return Pose2{pose.x(), pose.y(), std::remainder(pose.z(), 2.0 * kPi)};
}

}  // namespace nbv
