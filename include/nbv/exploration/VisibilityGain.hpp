#pragma once

#include <cstdint>
#include <vector>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// What a sensor at a pose would see of the map: each slice cell within range and field of view that a ray from
/// the pose reaches (occupied cells stop rays, unknown and free cells do not; each cell counts once) adds its
/// state's weight times the cell area. With weights 1 / 0 / 0 for unknown / free / occupied this is the RH-NBV gain
/// of Bircher et al. (2016) in 2D: the unknown area the sensor would observe.
class VisibilityGain
{
public:
    /// The sensor and the cell weights; the defaults are the paper's laser and nbvplanner's weights.
    struct Params
    {
        double range_m{LaserModel{}.range_max_m};                  ///< sensor range (m)
        double field_of_view_rad{LaserModel{}.field_of_view_rad};  ///< centred on the heading
        double unknown_weight{1.0};                                ///< weight of an unknown cell
        double free_weight{0.0};                                   ///< weight of a free cell
        double occupied_weight{0.0};                               ///< weight of an occupied cell
    };

    /// `map` must outlive this object. Throws std::invalid_argument naming a parameter that is out of range.
    VisibilityGain(const OccupancyMap &map, const Params &params);

    /// The parameters in use.
    const Params &params() const { return params_; }
    /// The gain of a sensor at `pose` looking along its heading, in weighted square metres.
    double gain(const Pose2 &pose) const;

private:
    const OccupancyMap &map_;
    Params params_;
    std::size_t ray_count_;
    // The cells counted by the current call, a bit each, over the rows within range of its pose.
    mutable std::vector<std::uint64_t> counted_;
    // The cells of the ray being walked and of the one before it, in order, each as long as the longest walk.
    mutable std::vector<std::size_t> ray_, previous_ray_;
};

}  // namespace nbv
