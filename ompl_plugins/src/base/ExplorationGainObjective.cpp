#include "nbv_ompl/base/ExplorationGainObjective.hpp"

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
/// splitmix64: a tiny, fast generator with a good spread from consecutive seeds. Ours because it must give the same
/// samples for the same state on every machine and library version, which std:: distributions do not promise.
std::uint64_t nextRandom(std::uint64_t &state)
{
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double nextUnit(std::uint64_t &state)
{
    return static_cast<double>(nextRandom(state) >> 11) * 0x1.0p-53;
}

}  // namespace

CellWeighting parseCellWeighting(const std::string &name)
{
    if (name == "paper")
        return CellWeighting::Paper;
    if (name == "unknown_peak")
        return CellWeighting::UnknownPeak;
    throw std::invalid_argument("cell weighting must be 'paper' or 'unknown_peak', got '" + name + "'");
}

std::string toString(CellWeighting weighting)
{
    return weighting == CellWeighting::Paper ? "paper" : "unknown_peak";
}

ExplorationGainObjective::ExplorationGainObjective(const ob::SpaceInformationPtr &si,
                                                   std::shared_ptr<const nbv::OccupancyMap> map, const Params &params)
  : ob::OptimizationObjective(si), map_(std::move(map)), params_(params), position_(si->getStateSpace())
{
    description_ = "Exploration gain (maximised)";
    setCostThreshold(infiniteCost());
}

ExplorationGainObjective::ExplorationGainObjective(const ob::SpaceInformationPtr &si,
                                                   std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationGainObjective(si, std::move(map), Params{})
{
}

ob::Cost ExplorationGainObjective::infiniteCost() const
{
    return ob::Cost(-std::numeric_limits<double>::infinity());
}

double ExplorationGainObjective::cellWeight(double probability) const
{
    const double signed_uncertainty = 1.0 - 2.0 * probability;
    if (params_.weighting == CellWeighting::Paper)
        return std::exp(-params_.gamma * signed_uncertainty);
    return std::exp(-params_.gamma * std::abs(signed_uncertainty));
}

double ExplorationGainObjective::cellGain(const nbv::Position &position_m) const
{
    const nbv::Index cell = map_->geometry().indexOf(position_m);
    std::uint64_t state =
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell.x())) << 32) ^ static_cast<std::uint32_t>(cell.y());
    double gain = 0.0;
    for (unsigned int i = 0; i < params_.samples; ++i)
    {
        // Uniform in the disk: the radius goes with the square root of a uniform variable.
        const double radius = params_.radius_m * std::sqrt(nextUnit(state));
        const double angle = 2.0 * M_PI * nextUnit(state);
        gain += cellWeight(map_->probabilityAt(position_m + radius * nbv::Position(std::cos(angle), std::sin(angle))));
    }
    return gain;
}

double ExplorationGainObjective::stateGain(const ob::State *state) const
{
    return cellGain(position_.position(state));
}

double ExplorationGainObjective::nodeGain(const ob::State *from, const ob::State *to) const
{
    const nbv::Position target = position_.position(to);
    const double distance = (target - position_.position(from)).norm();
    return cellGain(target) * std::exp(-params_.lambda * distance);
}

ob::Cost ExplorationGainObjective::stateCost(const ob::State *state) const
{
    return ob::Cost(stateGain(state));
}

ob::Cost ExplorationGainObjective::motionCost(const ob::State *from, const ob::State *to) const
{
    return ob::Cost(nodeGain(from, to));
}

}  // namespace nbv_ompl
