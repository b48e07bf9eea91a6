#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "nbv/common/Types.hpp"

namespace nbv
{
/// What a planar laser range finder sees: the one description of the sensor that the simulated laser, the visibility
/// gain and the observable area share. The defaults are the paper's Hokuyo UST-05LX (Table I and section IV-A).
struct LaserModel
{
    double field_of_view_rad{240.0 * kPi / 180.0};  ///< centred on the heading
    int beam_count{720};                            ///< beams spread evenly over the field of view
    double range_max_m{8.0};                        ///< the range (m)
};

/// One planar laser scan in the sensor frame (the sensor sits at the robot's centre, looking along its heading).
/// Beam k points at angle_min_rad + k * angle_increment_rad. As in ROS (REP 117): NaN is no measurement (a dropout:
/// the beam tells nothing and is skipped); any other range that is not finite or exceeds range_max_m means "no
/// return": the beam saw free space up to range_max_m and no obstacle. A beam marked in `clears_only` met something
/// the map must not hold (a teammate's body): it saw free space up to its range, and no obstacle of the map.
struct LaserScan
{
    double angle_min_rad{0.0};                     ///< angle of beam 0 from the sensor's heading
    double angle_increment_rad{0.0};               ///< angle between neighbouring beams
    double range_max_m{LaserModel{}.range_max_m};  ///< the sensor's range
    std::vector<double> ranges_m;                  ///< one range per beam
    /// Non-zero for a beam that clears the cells up to its range and marks none; empty: no such beam.
    std::vector<std::uint8_t> clears_only;

    /// The angle of a beam from the sensor's heading.
    double beamAngle(std::size_t beam) const { return angle_min_rad + static_cast<double>(beam) * angle_increment_rad; }
    /// True when the beam hit an obstacle of the map within range.
    bool isReturn(std::size_t beam) const
    {
        return std::isfinite(ranges_m[beam]) && ranges_m[beam] <= range_max_m && !clearsOnly(beam);
    }
    /// True when the beam gives a point on an obstacle: a return at a positive range short of range_max_m (what a
    /// scan matcher can match; a return at exactly range_max_m may be the sensor's cap rather than a surface).
    bool isSurfacePoint(std::size_t beam) const
    {
        return isReturn(beam) && ranges_m[beam] > 0.0 && ranges_m[beam] < range_max_m;
    }
    /// True when the beam met something the map must not hold at its range (see clears_only; a beam past the end of
    /// a shorter clears_only does not).
    bool clearsOnly(std::size_t beam) const { return beam < clears_only.size() && clears_only[beam] != 0; }
    /// How far the beam saw free space: its range for a return or a beam that clears only, else range_max_m.
    double freeRange(std::size_t beam) const
    {
        return isReturn(beam) || clearsOnly(beam) ? ranges_m[beam] : range_max_m;
    }
    /// True when the beam measured nothing (NaN): it neither clears nor marks a cell.
    bool isDropout(std::size_t beam) const { return std::isnan(ranges_m[beam]); }
};

/// Calls `visit(beam, direction)` for each of `beam_count` beams with the unit direction, in the world frame, of beam
/// k at angle yaw + angle_min + k * increment. The directions are rotated from one to the next (two multiplications
/// instead of a sine and a cosine per beam; the rounding error after 720 beams is below 1e-13).
template <typename Visitor>
void forEachBeamDirection(std::size_t beam_count, double yaw_rad, double angle_min_rad, double angle_increment_rad,
                          Visitor &&visit)
{
    Position direction(std::cos(yaw_rad + angle_min_rad), std::sin(yaw_rad + angle_min_rad));
    const double c = std::cos(angle_increment_rad);
    const double s = std::sin(angle_increment_rad);
    for (std::size_t beam = 0; beam < beam_count; ++beam)
    {
        visit(beam, static_cast<const Position &>(direction));
        direction = Position(c * direction.x() - s * direction.y(), s * direction.x() + c * direction.y());
    }
}

}  // namespace nbv
