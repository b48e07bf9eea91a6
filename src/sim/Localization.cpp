#include "nbv/sim/Localization.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace nbv
{
namespace
{
/// The start is where the robot is told it stands: known to a millimetre and a milliradian.
const Eigen::Matrix3d kStartCovariance = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();

}  // namespace

const char *toString(LocalizationMode mode)
{
    switch (mode)
    {
        case LocalizationMode::Exact:
            return "exact";
        case LocalizationMode::Odometry:
            return "odometry";
        case LocalizationMode::ScanMatching:
            return "scan-matching";
    }
    return "unknown";
}

LocalizationMode localizationModeNamed(const std::string &name)
{
    for (LocalizationMode mode : {LocalizationMode::Exact, LocalizationMode::Odometry, LocalizationMode::ScanMatching})
        if (name == toString(mode))
            return mode;
    throw std::invalid_argument("localization must be one of exact, odometry, scan-matching; got '" + name + "'");
}

Localization::Localization(LocalizationMode mode, const OdometryNoise &noise, const Pose2 &start, unsigned seed)
  : mode_(mode)
  , noise_(noise)
  , pose_(start)
  , rng_(seed * 2246822519u + 3266489917u)
  ,  // apart from the others
  covariance_(mode == LocalizationMode::ScanMatching ? kStartCovariance : Eigen::Matrix3d::Zero())
{
}

void Localization::onMotion(const Pose2 &before, const Pose2 &after)
{
    if (mode_ == LocalizationMode::Exact)
    {
        pose_ = after;
        return;
    }
    // The true increment in the robot's frame at `before`, as the encoders measure it, with its errors.
    const double c = std::cos(before.yaw_rad), s = std::sin(before.yaw_rad);
    const double dx = after.x_m - before.x_m, dy = after.y_m - before.y_m;
    double forward = c * dx + s * dy, sideways = -s * dx + c * dy;
    double turn = std::remainder(after.yaw_rad - before.yaw_rad, 2.0 * kPi);
    const double distance = std::hypot(forward, sideways);
    std::normal_distribution<double> unit(0.0, 1.0);
    const double position_std = noise_.translation_per_sqrt_m * std::sqrt(distance);
    const double heading_std = std::sqrt(noise_.rotation_per_sqrt_m * noise_.rotation_per_sqrt_m * distance +
                                         noise_.rotation_per_sqrt_rad * noise_.rotation_per_sqrt_rad * std::abs(turn));
    forward += position_std * unit(rng_);
    sideways += position_std * unit(rng_);
    turn += heading_std * unit(rng_);
    const double cb = std::cos(pose_.yaw_rad), sb = std::sin(pose_.yaw_rad);
    if (mode_ == LocalizationMode::ScanMatching)
    {
        // The belief's covariance grows by what the odometry's noise model says of this increment.
        Eigen::Matrix3d moved = Eigen::Matrix3d::Identity();  // d(new pose) / d(old pose)
        moved(0, 2) = -sb * forward - cb * sideways;
        moved(1, 2) = cb * forward - sb * sideways;
        Eigen::Matrix3d measured = Eigen::Matrix3d::Identity();  // d(new pose) / d(forward, sideways, turn)
        measured.topLeftCorner<2, 2>() << cb, -sb, sb, cb;
        const Eigen::Vector3d increment_variance(position_std * position_std, position_std * position_std,
                                                 heading_std * heading_std);
        covariance_ =
            moved * covariance_ * moved.transpose() + measured * increment_variance.asDiagonal() * measured.transpose();
    }
    pose_.x_m += cb * forward - sb * sideways;
    pose_.y_m += sb * forward + cb * sideways;
    pose_.yaw_rad = std::remainder(pose_.yaw_rad + turn, 2.0 * kPi);
}

void Localization::onScan(const LaserScan &scan)
{
    if (mode_ != LocalizationMode::ScanMatching)
        return;
    if (const std::optional<ScanMatch> matched = matchScan(scan_points_, scan, pose_, covariance_.inverse(), matching_))
    {
        pose_ = matched->pose;
        covariance_ = matched->information.inverse();
    }
    scan_points_.insert(pose_, scan);
}

}  // namespace nbv
