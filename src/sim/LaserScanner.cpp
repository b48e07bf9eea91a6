#include "nbv/sim/LaserScanner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace nbv
{
namespace
{
void requireProbability(double value, const char *name)
{
    if (!(value >= 0.0 && value <= 1.0))
        throw std::invalid_argument(std::string("laser ") + name + " must lie in [0, 1], got " + std::to_string(value));
}

/// The cosine of the angle between a beam of `direction` and the normal of the grid wall it enters at `hit_m`:
/// the wall's face is the side of the hit cell that the point lies on.
double incidenceCosine(const GridGeometry &grid, const Position &hit_m, const Position &direction)
{
    const Index cell = grid.indexOf(hit_m + 1e-6 * grid.resolution() * direction);
    const Position low = grid.origin() + cell.cast<double>() * grid.resolution();
    const Position offset = hit_m - low;
    const double to_x_face = std::min(std::abs(offset.x()), std::abs(grid.resolution() - offset.x()));
    const double to_y_face = std::min(std::abs(offset.y()), std::abs(grid.resolution() - offset.y()));
    return to_x_face <= to_y_face ? std::abs(direction.x()) : std::abs(direction.y());
}

}  // namespace

LaserConfig LaserConfig::hokuyoUst05lx()
{
    LaserConfig laser;
    laser.range_noise_std_m = 0.01;
    laser.range_min_m = 0.06;
    laser.dropout_probability = 0.01;
    laser.grazing_incidence_rad = 70.0 * kPi / 180.0;
    laser.grazing_dropout_probability = 0.5;
    return laser;
}

LaserConfig LaserConfig::exact() const
{
    LaserConfig laser = *this;
    laser.range_noise_std_m = 0.0;
    laser.range_min_m = 0.0;
    laser.dropout_probability = 0.0;
    laser.grazing_incidence_rad = 0.5 * kPi;
    laser.grazing_dropout_probability = 0.0;
    return laser;
}

bool LaserConfig::isExact() const
{
    return range_noise_std_m == 0.0 && range_min_m == 0.0 && dropout_probability == 0.0 &&
           grazing_dropout_probability == 0.0;
}

LaserScanner::LaserScanner(const LaserConfig &config, unsigned seed)
  : config_(config), grazing_cosine_(std::cos(config.grazing_incidence_rad)), noise_rng_(seed)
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
    if (!(config.range_noise_std_m >= 0.0) || !std::isfinite(config.range_noise_std_m))
        throw std::invalid_argument("laser range_noise_std_m must be a number of at least 0, got " +
                                    std::to_string(config.range_noise_std_m));
    if (!(config.range_min_m >= 0.0 && config.range_min_m < config.range_max_m))
        throw std::invalid_argument("laser range_min_m must lie in [0, range_max_m), got " +
                                    std::to_string(config.range_min_m));
    requireProbability(config.dropout_probability, "dropout_probability");
    requireProbability(config.grazing_dropout_probability, "grazing_dropout_probability");
    if (!(config.grazing_incidence_rad >= 0.0 && config.grazing_incidence_rad <= 0.5 * kPi))
        throw std::invalid_argument("laser grazing_incidence_rad must lie in [0, pi / 2], got " +
                                    std::to_string(config.grazing_incidence_rad));
}

double LaserScanner::dropoutProbability(const World &world, const Position &origin_m, const Position &direction,
                                        double range_m) const
{
    double probability = config_.dropout_probability;
    if (config_.grazing_dropout_probability > 0.0 && config_.grazing_incidence_rad < 0.5 * kPi)
    {
        // Compared as cosines first: most beams meet their wall well inside the grazing angle, and need no acos.
        const double cosine = incidenceCosine(world.geometry(), origin_m + range_m * direction, direction);
        if (cosine < grazing_cosine_)
        {
            const double grazing =
                (std::acos(cosine) - config_.grazing_incidence_rad) / (0.5 * kPi - config_.grazing_incidence_rad);
            probability = std::max(probability, std::min(1.0, grazing) * config_.grazing_dropout_probability);
        }
    }
    return probability;
}

LaserScan LaserScanner::scan(const World &world, const Pose2 &T_world_sensor)
{
    LaserScan scan;
    scan.range_max_m = config_.range_max_m;
    scan.angle_min_rad = -0.5 * config_.field_of_view_rad;
    scan.angle_increment_rad = config_.field_of_view_rad / (config_.beam_count - 1);
    scan.ranges_m.resize(static_cast<std::size_t>(config_.beam_count));
    std::normal_distribution<double> noise(0.0, config_.range_noise_std_m);
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    const bool dropouts = config_.dropout_probability > 0.0 || config_.grazing_dropout_probability > 0.0;
    constexpr double kDropout = std::numeric_limits<double>::quiet_NaN();
    const Position origin = T_world_sensor.position();
    forEachBeamDirection(
        scan.ranges_m.size(), T_world_sensor.yaw_rad, scan.angle_min_rad, scan.angle_increment_rad,
        [&](std::size_t beam, const Position &direction)
        {
            double range = world.castRay(origin, direction, config_.range_max_m);
            if (std::isfinite(range))
            {
                // Dropouts are decided on the true range and wall; noise then blurs the range.
                if (range < config_.range_min_m ||
                    (dropouts && chance(noise_rng_) < dropoutProbability(world, origin, direction, range)))
                    range = kDropout;
                else if (config_.range_noise_std_m > 0.0)
                    range = std::max(config_.range_min_m, range + noise(noise_rng_));
            }
            else if (config_.dropout_probability > 0.0 && chance(noise_rng_) < config_.dropout_probability)
                range = kDropout;
            scan.ranges_m[beam] = range;
        });
    return scan;
}

}  // namespace nbv
