#pragma once

#include <cmath>
#include <vector>

namespace nbv
{
/// One planar laser scan in the sensor frame (the sensor sits at the robot's centre, looking along its heading).
/// Beam k points at angle_min_rad + k * angle_increment_rad. A range that is not finite or exceeds range_max_m
/// means "no return": the beam saw free space up to range_max_m and no obstacle.
struct LaserScan
{
    double angle_min_rad{0.0};
    double angle_increment_rad{0.0};
    double range_max_m{8.0};
    std::vector<double> ranges_m;

    double beamAngle(std::size_t beam) const { return angle_min_rad + static_cast<double>(beam) * angle_increment_rad; }
    bool isReturn(std::size_t beam) const { return std::isfinite(ranges_m[beam]) && ranges_m[beam] <= range_max_m; }
};

}  // namespace nbv
