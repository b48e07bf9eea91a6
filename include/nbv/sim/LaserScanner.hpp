#pragma once

#include <random>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The simulated laser: the sensor (LaserModel: field of view, beams, range), how it is sampled, and how its
/// measurements depart from the truth. The defaults are an exact sensor; hokuyoUst05lx() is the paper's laser with
/// its errors, what an episode uses unless told to be exact (EpisodeConfig::exact).
struct LaserConfig : LaserModel
{
    double scan_rate_hz{10.0};  ///< scans per simulated second
    /// Standard deviation of Gaussian range noise; 0 keeps the ranges exact.
    double range_noise_std_m{0.0};
    /// A wall closer than this gives no measurement (a dropout); 0: none too close.
    double range_min_m{0.0};
    /// Every beam independently measures nothing with this probability (dark or absorbing surfaces).
    double dropout_probability{0.0};
    /// Beyond this angle between a beam and the normal of the wall it hits, dropouts grow linearly ...
    double grazing_incidence_rad{0.5 * kPi};
    /// ... to this probability at a beam parallel to the wall (shiny surfaces at grazing angles).
    double grazing_dropout_probability{0.0};

    /// The paper's Hokuyo UST-05LX with its errors: the field of view, beams and range of LaserModel (the paper's
    /// 240 degrees, 720 beams, 8 m), 10 Hz, Gaussian range noise of 10 mm standard deviation (the random part of the
    /// data sheet's +-40 mm accuracy, which bounds the systematic errors of surface and temperature too; small lasers'
    /// characterisations measure about 10 mm), no measurement within 0.06 m (the data sheet's minimum range), 1 % of
    /// beams lost at random, and beyond 70 degrees of incidence losses rising to 50 % at grazing (dark and shiny
    /// surfaces lose returns, most at grazing incidence: Kneip et al., ICRA 2009, for Hokuyo's URG series). The
    /// dropout figures are a model of that behaviour, not measurements.
    static LaserConfig hokuyoUst05lx();
    /// The same sensor without errors: noise and dropouts off.
    LaserConfig exact() const;
    /// Whether every error is off.
    bool isExact() const;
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
    /// The probability that a beam of `direction` that hit the wall at `range_m` from `origin_m` measures nothing.
    double dropoutProbability(const World &world, const Position &origin_m, const Position &direction,
                              double range_m) const;

    LaserConfig config_;
    double grazing_cosine_;  // cos(config_.grazing_incidence_rad), once rather than per beam
    std::mt19937 noise_rng_;
};

}  // namespace nbv
