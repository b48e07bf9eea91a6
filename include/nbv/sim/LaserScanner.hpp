#pragma once

#include <random>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The simulated laser: the sensor (LaserModel: field of view, beams, range) and how it is sampled.
struct LaserConfig : LaserModel
{
    double scan_rate_hz{10.0};  ///< scans per simulated second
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
