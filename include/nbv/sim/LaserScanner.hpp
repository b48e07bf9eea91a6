#pragma once

#include <random>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// A planar laser range finder; the defaults are the paper's Hokuyo UST-05LX (Table I and section IV-A).
struct LaserConfig
{
    double field_of_view_rad{240.0 * M_PI / 180.0};  ///< centred on the heading
    int beam_count{720};                             ///< beams spread evenly over the field of view
    double range_max_m{8.0};                         ///< the range (m)
    double scan_rate_hz{10.0};                       ///< scans per simulated second
    /// Standard deviation of Gaussian range noise; 0 keeps the sensor exact.
    double range_noise_std_m{0.0};
};

/// Simulates scans by ray casting against the ground-truth world.
class LaserScanner
{
public:
    /// Throws std::invalid_argument naming the parameter when the configuration is not usable.
    explicit LaserScanner(const LaserConfig &config = {}, unsigned seed = 1);

    /// The settings in use.
    const LaserConfig &config() const { return config_; }
    /// One scan of `world` from the sensor pose.
    LaserScan scan(const World &world, const Pose2 &T_world_sensor);

private:
    LaserConfig config_;
    std::mt19937 noise_rng_;
};

}  // namespace nbv
