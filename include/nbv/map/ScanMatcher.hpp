#pragma once

#include <cstddef>
#include <optional>

#include <Eigen/Core>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/ScanPointMap.hpp"

namespace nbv
{
/// How a scan is matched to a ScanPointMap.
struct ScanMatchingConfig
{
    int beam_stride{1};  ///< every n-th beam with a return is used
    int iterations{10};  ///< Gauss-Newton steps at most
    /// Fewer returns near a wall line than this: no match. A scan facing ground it has not mapped yet (turned into a
    /// new room, a hall whose walls lie beyond the laser's range) finds few lines; a handful pins it better than the
    /// odometry alone, which drifts over the seconds such a view lasts.
    std::size_t min_points{10};
    /// A return further than this from its wall line (five times the paper's laser's range noise) is taken for
    /// something the map does not hold yet. Clutter lies closer than 0.1 m to a wall often enough that a wider gate
    /// matched returns to the wrong line: on Willow a 7200 s episode of rrt_frontier drifted to 1.9 m RMSE with
    /// 0.1 m, 0.18 m with 0.05 m.
    double outlier_distance_m{0.05};
    /// The spread of a return's distance to its wall line (m): the range noise and the line's own error. Returns
    /// off their line by more than this count for less (Huber's weight). It sets what a scan knows against what the
    /// guess knows, and is larger than the range noise on purpose: the errors of neighbouring returns on one line
    /// are not independent, and a line fitted at a wall's end can be a few degrees off.
    double return_spread_m{0.03};
    double max_correction_m{0.15};   ///< a match that moves the guess further than this is refused
    double max_correction_rad{0.1};  ///< the same for the heading
};

/// A scan's pose found by matching, with how well it is known.
struct ScanMatch
{
    Pose2 pose;  ///< where the scan fits
    /// The inverse covariance of (x, y, yaw) after the match: what the guess knew plus what the scan's returns told.
    /// Weak along a direction no wall pins (a long corridor), where the guess's own uncertainty carries over.
    Eigen::Matrix3d information{Eigen::Matrix3d::Zero()};
    std::size_t returns_used{0};  ///< returns that lay near a wall line
};

/// Where a scan fits the map best near `guess`: the pose that brings the scan's returns onto the wall lines of the
/// map around them (point-to-line ICP, Censi's PL-ICP in kind, with Gauss-Newton steps and Huber weights), with the
/// guess as a Gaussian prior of inverse covariance `guess_information` (x, y in 1/m^2, yaw in 1/rad^2): in a
/// direction the walls do not pin, the guess stands, so that a few returns near a wall's end cannot drag the pose
/// along a corridor. Nothing when too few returns land near a wall line or when the match lies further from the
/// guess than the config allows. Throws std::invalid_argument, naming it, for a config field out of its range, a
/// guess that is not finite, or a `guess_information` that is not finite, symmetric and positive semi-definite.
std::optional<ScanMatch> matchScan(const ScanPointMap &map, const LaserScan &scan, const Pose2 &guess,
                                   const Eigen::Matrix3d &guess_information, const ScanMatchingConfig &config = {});

}  // namespace nbv
