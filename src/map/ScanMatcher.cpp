#include "nbv/map/ScanMatcher.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace nbv
{
namespace
{
/// The returns of every `stride`-th beam in the sensor frame.
std::vector<Eigen::Vector2d> returnsOf(const LaserScan &scan, int stride)
{
    std::vector<Eigen::Vector2d> points;
    for (std::size_t beam = 0; beam < scan.ranges_m.size(); beam += static_cast<std::size_t>(stride))
    {
        if (!scan.isSurfacePoint(beam))
            continue;  // a dropout, no return, a teammate, or no range at all
        const double range = scan.ranges_m[beam], angle = scan.beamAngle(beam);
        points.emplace_back(range * std::cos(angle), range * std::sin(angle));
    }
    return points;
}

/// The normal equations of the scan's returns at one pose (in information units: divided by the spread squared).
struct NormalEquations
{
    Eigen::Matrix3d hessian{Eigen::Matrix3d::Zero()};
    Eigen::Vector3d gradient{Eigen::Vector3d::Zero()};
    std::size_t used{0};
};

NormalEquations linearise(const ScanPointMap &map, const std::vector<Eigen::Vector2d> &points,
                          const Eigen::Vector3d &pose, const ScanMatchingConfig &config)
{
    const double c = std::cos(pose.z()), s = std::sin(pose.z());
    const double spread = config.return_spread_m, inverse_variance = 1.0 / (spread * spread);
    NormalEquations equations;
    for (const Eigen::Vector2d &p : points)
    {
        const Eigen::Vector2d world(pose.x() + c * p.x() - s * p.y(), pose.y() + s * p.x() + c * p.y());
        const std::optional<WallLine> line = map.lineAt(world);
        // The beam must reach the line's face from the side the face was seen from: a return from one face of a thin
        // wall must not be matched to the other face, a wall's thickness away.
        if (!line || line->normal.dot(world - pose.head<2>()) >= 0.0)
            continue;
        const double residual = line->normal.dot(world - line->point);
        if (std::abs(residual) > config.outlier_distance_m)
            continue;
        ++equations.used;
        const Eigen::Vector2d rotated(-s * p.x() - c * p.y(), c * p.x() - s * p.y());  // d(world)/d(yaw)
        const Eigen::Vector3d jacobian(line->normal.x(), line->normal.y(), line->normal.dot(rotated));
        const double huber = std::abs(residual) <= spread ? 1.0 : spread / std::abs(residual);
        equations.hessian += huber * inverse_variance * jacobian * jacobian.transpose();
        equations.gradient += huber * inverse_variance * residual * jacobian;
    }
    return equations;
}

void requirePositive(double value, const char *field)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string("ScanMatchingConfig::") + field + " must be a positive number");
}

/// Throws std::invalid_argument naming what of the config or the guess cannot be used.
void checkInput(const ScanMatchingConfig &config, const Pose2 &guess, const Eigen::Matrix3d &guess_information)
{
    if (config.beam_stride < 1)
        throw std::invalid_argument("ScanMatchingConfig::beam_stride must be at least 1");
    if (config.iterations < 1)
        throw std::invalid_argument("ScanMatchingConfig::iterations must be at least 1");
    requirePositive(config.outlier_distance_m, "outlier_distance_m");
    requirePositive(config.return_spread_m, "return_spread_m");
    requirePositive(config.max_correction_m, "max_correction_m");
    requirePositive(config.max_correction_rad, "max_correction_rad");
    if (!std::isfinite(guess.x_m) || !std::isfinite(guess.y_m) || !std::isfinite(guess.yaw_rad))
        throw std::invalid_argument("matchScan: the guess must be a finite pose");
    const double scale = guess_information.cwiseAbs().maxCoeff();
    if (!guess_information.allFinite() ||
        (guess_information - guess_information.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, scale))
        throw std::invalid_argument("matchScan: guess_information must be a finite symmetric matrix");
    if (guess_information.diagonal().minCoeff() < 0.0)
        throw std::invalid_argument("matchScan: guess_information must be positive semi-definite (a diagonal is < 0)");
}

}  // namespace

std::optional<ScanMatch> matchScan(const ScanPointMap &map, const LaserScan &scan, const Pose2 &guess,
                                   const Eigen::Matrix3d &guess_information, const ScanMatchingConfig &config)
{
    checkInput(config, guess, guess_information);
    const std::vector<Eigen::Vector2d> points = returnsOf(scan, config.beam_stride);
    if (points.size() < config.min_points)
        return std::nullopt;
    const Eigen::Vector3d guess_vector(guess.x_m, guess.y_m, guess.yaw_rad);
    Eigen::Vector3d pose = guess_vector;
    NormalEquations equations;
    for (int iteration = 0; iteration < config.iterations; ++iteration)
    {
        equations = linearise(map, points, pose, config);
        if (equations.used < config.min_points)
            return std::nullopt;
        Eigen::Vector3d from_guess = pose - guess_vector;
        from_guess.z() = std::remainder(from_guess.z(), 2.0 * kPi);
        const Eigen::Matrix3d hessian = equations.hessian + guess_information;
        const Eigen::Vector3d step = -hessian.ldlt().solve(equations.gradient + guess_information * from_guess);
        if (!step.allFinite())
            return std::nullopt;
        pose += step;
        if (step.head<2>().norm() < 1e-5 && std::abs(step.z()) < 1e-5)
            break;
    }
    const double moved_m = std::hypot(pose.x() - guess.x_m, pose.y() - guess.y_m);
    const double turned_rad = std::abs(std::remainder(pose.z() - guess.yaw_rad, 2.0 * kPi));
    if (moved_m > config.max_correction_m || turned_rad > config.max_correction_rad)
        return std::nullopt;
    return ScanMatch{Pose2{pose.x(), pose.y(), std::remainder(pose.z(), 2.0 * kPi)},
                     equations.hessian + guess_information, equations.used};
}

}  // namespace nbv
