#include "nbv/sim/LaserScanner.hpp"

#include <stdexcept>
#include <string>

namespace nbv
{
LaserScanner::LaserScanner(const LaserConfig &config, unsigned seed) : config_(config), noise_rng_(seed)
{
    if (!(config.field_of_view_rad > 0.0 && config.field_of_view_rad <= 2.0 * kPi))
        throw std::invalid_argument("laser field_of_view_rad must lie in (0, 2 pi], got " +
                                    std::to_string(config.field_of_view_rad));
    if (config.beam_count < 2)
        throw std::invalid_argument("laser beam_count must be at least 2, got " + std::to_string(config.beam_count));
    if (!(config.range_max_m > 0.0))
        throw std::invalid_argument("laser range_max_m must be positive, got " + std::to_string(config.range_max_m));
    if (!(config.scan_rate_hz > 0.0))
        throw std::invalid_argument("laser scan_rate_hz must be positive, got " + std::to_string(config.scan_rate_hz));
    if (!(config.range_noise_std_m >= 0.0))
        throw std::invalid_argument("laser range_noise_std_m must not be negative");
}

LaserScan LaserScanner::scan(const World &world, const Pose2 &T_world_sensor)
{
    LaserScan scan;
    scan.range_max_m = config_.range_max_m;
    scan.angle_min_rad = -0.5 * config_.field_of_view_rad;
    scan.angle_increment_rad = config_.field_of_view_rad / (config_.beam_count - 1);
    scan.ranges_m.resize(static_cast<std::size_t>(config_.beam_count));
    std::normal_distribution<double> noise(0.0, config_.range_noise_std_m);
    forEachBeamDirection(scan.ranges_m.size(), T_world_sensor.yaw_rad, scan.angle_min_rad, scan.angle_increment_rad,
                         [&](std::size_t beam, const Position &direction)
                         {
                             double range = world.castRay(T_world_sensor.position(), direction, config_.range_max_m);
                             if (config_.range_noise_std_m > 0.0 && std::isfinite(range))
                                 range = std::max(0.0, range + noise(noise_rng_));
                             scan.ranges_m[beam] = range;
                         });
    return scan;
}

}  // namespace nbv
