#pragma once

#include <optional>

#include <Eigen/Core>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// How a scan is matched to the map.
struct ScanMatchingConfig
{
    int beam_stride{2};              ///< every n-th beam with a return is used
    int iterations{10};              ///< Gauss-Newton steps
    std::size_t min_points{30};      ///< fewer usable returns than this: no match
    double max_correction_m{0.15};   ///< a match that moves the guess further than this is refused
    double max_correction_rad{0.1};  ///< the same for the heading
    /// Per point used, the weight of the guess (x, y in 1/m^2, yaw in 1/rad^2) against the map's wallness gradient
    /// (about (1 / cell size)^2 per point at a wall): how much a match trusts the odometry's guess.
    Eigen::Vector3d prior_weight{100.0, 100.0, 100.0};
};

/// Where a scan fits the map best near `guess`: the pose that maximises the map's occupancy, bilinearly interpolated,
/// at the scan's end points, found by Gauss-Newton from the guess (the scan matcher of Hector SLAM, Kohlbrecher et al.,
/// SSRR 2011, at one resolution). Nothing when the scan has too few returns on known map, when the steps do not
/// settle, or when the match lies further from the guess than the config allows (the guess is then kept).
std::optional<Pose2> matchScan(const OccupancyMap &map, const LaserScan &scan, const Pose2 &guess,
                               const ScanMatchingConfig &config = {});

}  // namespace nbv
