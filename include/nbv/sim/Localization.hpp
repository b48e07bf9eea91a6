#pragma once

#include <random>
#include <string>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/ScanMatcher.hpp"
#include "nbv/map/ScanPointMap.hpp"

namespace nbv
{
/// Where the robot believes it is, which is where its map is built and from where it navigates.
enum class LocalizationMode
{
    Exact,     ///< the true pose (the default, and every episode before version 0.5)
    Odometry,  ///< the wheel odometry: the true motion with errors that grow with the distance driven
    /// the odometry, corrected at every scan by matching the scan to the returns of the robot's earlier scans
    /// (nbv::matchScan on a nbv::ScanPointMap built at the corrected poses)
    ScanMatching
};
/// "exact", "odometry" or "scan-matching".
const char *toString(LocalizationMode mode);
/// The mode of one of those names; throws std::invalid_argument listing them for another.
LocalizationMode localizationModeNamed(const std::string &name);

/// The errors of wheel odometry: Gaussian noise on each increment of the motion, whose variance grows with the
/// distance (and turn) of the increment, so that the error of the integrated pose grows with the square root of the
/// distance driven, whatever the control period, and the heading error makes the position error grow faster still.
struct OdometryNoise
{
    /// Position error along and across the motion per square root of metre driven (m / sqrt(m)): 0.01 gives 0.1 m
    /// after 100 m.
    double translation_per_sqrt_m{0.01};
    /// Heading error per square root of metre driven (rad / sqrt(m)): 0.005 gives 0.05 rad (3 degrees) after 100 m.
    double rotation_per_sqrt_m{0.005};
    /// Heading error per square root of radian turned (rad / sqrt(rad)).
    double rotation_per_sqrt_rad{0.01};
};

/// The robot's belief of its pose: the true pose, or the odometry (with scan matching).
class Localization
{
public:
    /// `seed` seeds the odometry's errors (a stream of its own).
    Localization(LocalizationMode mode, const OdometryNoise &noise, const Pose2 &start, unsigned seed);

    /// The believed pose.
    const Pose2 &pose() const { return pose_; }
    /// How it localizes.
    LocalizationMode mode() const { return mode_; }
    /// The robot moved (truly) from `before` to `after`: the belief moves by what its odometry measured.
    void onMotion(const Pose2 &before, const Pose2 &after);
    /// A scan taken at the true pose, before it is integrated into the robot's map: with scan matching, the belief
    /// moves to where the scan fits the returns of the earlier scans, and the scan's returns join them there.
    void onScan(const LaserScan &scan);
    /// The returns of the robot's scans that scan matching matches to (empty in the other modes).
    const ScanPointMap &scanPoints() const { return scan_points_; }
    /// How uncertain the believed pose is, as its covariance over (x, y, yaw) (m^2, rad^2): 1e-6 on the diagonal at
    /// the start (a millimetre, a milliradian), grown by the odometry's noise model at every motion and shrunk by
    /// every scan match (kept with scan matching only; zero otherwise).
    const Eigen::Matrix3d &covariance() const { return covariance_; }

private:
    LocalizationMode mode_;
    OdometryNoise noise_;
    Pose2 pose_;
    std::mt19937 rng_;
    ScanPointMap scan_points_;
    Eigen::Matrix3d covariance_;
    ScanMatchingConfig matching_;
};

}  // namespace nbv
