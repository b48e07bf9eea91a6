#include "nbv_ompl/base/ExplorationGainObjective.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "nbv/common/RayTraversal.hpp"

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

/// The share (0 to 1) of the segment start + t way, t in [0, 1], that lies in `cell`; all in cell units. Adjacent
/// cells compute their common boundary from the same integer, so the shares of the cells a segment crosses tile
/// [0, 1] without gap or overlap.
double shareInCell(const Eigen::Vector2d &start, const Eigen::Vector2d &way, const nbv::Index &cell)
{
    double low = 0.0;
    double high = 1.0;
    for (int axis = 0; axis < 2; ++axis)
    {
        const double lower_edge = cell[axis];
        const double upper_edge = cell[axis] + 1.0;
        if (way[axis] == 0.0)
        {
            if (start[axis] < lower_edge || start[axis] >= upper_edge)
                return 0.0;
            continue;
        }
        double enter = (lower_edge - start[axis]) / way[axis];
        double leave = (upper_edge - start[axis]) / way[axis];
        if (enter > leave)
            std::swap(enter, leave);
        low = std::max(low, enter);
        high = std::min(high, leave);
    }
    return std::max(0.0, high - low);
}

/// An angle in [0, 2 pi).
double wrapToTurn(double angle_rad)
{
    double wrapped = std::fmod(angle_rad, 2.0 * nbv::kPi);
    if (wrapped < 0.0)
        wrapped += 2.0 * nbv::kPi;
    return wrapped < 2.0 * nbv::kPi ? wrapped : 0.0;
}

/// Adds the fractions (0 to 1) of an arc, from `start_rad` through the signed `sweep_rad`, at which it passes the
/// direction `angle_rad` seen from its centre (more than once when the arc turns more than a full circle).
void addPassages(double angle_rad, double start_rad, double sweep_rad, std::vector<double> &fractions)
{
    const double span = std::abs(sweep_rad);
    for (double along = wrapToTurn(std::copysign(1.0, sweep_rad) * (angle_rad - start_rad)); along < span;
         along += 2.0 * nbv::kPi)
        if (along > 0.0)
            fractions.push_back(along / span);
}

/// The sorted fractions at which an arc crosses the grid's lines: where the length it spends in one cell begins
/// and ends.
std::vector<double> gridCrossings(const nbv::GridGeometry &grid, const nbv::Position &centre_m, double radius_m,
                                  double start_rad, double sweep_rad)
{
    std::vector<double> fractions;
    for (int axis = 0; axis < 2; ++axis)
    {
        const double origin = grid.origin()[axis];
        const auto first = static_cast<long>(std::ceil((centre_m[axis] - radius_m - origin) / grid.resolution()));
        const auto last = static_cast<long>(std::floor((centre_m[axis] + radius_m - origin) / grid.resolution()));
        for (long line = first; line <= last; ++line)
        {
            const double offset =
                std::clamp((origin + line * grid.resolution() - centre_m[axis]) / radius_m, -1.0, 1.0);
            // A vertical line x = X meets the circle where cos(angle) = offset, a horizontal one where sin does.
            const double angle = axis == 0 ? std::acos(offset) : std::asin(offset);
            addPassages(angle, start_rad, sweep_rad, fractions);
            addPassages(axis == 0 ? -angle : nbv::kPi - angle, start_rad, sweep_rad, fractions);
        }
    }
    std::sort(fractions.begin(), fractions.end());
    return fractions;
}

}  // namespace

/// Each cell's omega, computed when it is first asked for and kept, in tiles of 32 x 32 cells allocated on first use
/// (a few kilobytes for the cells a planner touches, not one slot per cell of a large map). Safe from several
/// threads at once, as PRM* asks from two: tiles are published with a compare-and-swap, slots are atomics, and two
/// threads that race to fill a slot store the same value.
class ExplorationGainObjective::WeightCache
{
public:
    explicit WeightCache(const nbv::GridGeometry &grid)
      : tiles_x_((grid.width() + kTileSide - 1) / kTileSide)
      , tile_count_(static_cast<std::size_t>(tiles_x_) * ((grid.height() + kTileSide - 1) / kTileSide))
      , tiles_(std::make_unique<std::atomic<Tile *>[]>(tile_count_))
    {
    }

    ~WeightCache()
    {
        // The tiles were released into the atomics: take each back to free it.
        for (std::size_t i = 0; i < tile_count_; ++i)
            std::unique_ptr<Tile>{tiles_[i].load()}.reset();
    }

    WeightCache(const WeightCache &) = delete;
    WeightCache &operator=(const WeightCache &) = delete;

    /// The slot of a cell inside the grid; NaN until it is filled.
    std::atomic<double> &slot(const nbv::Index &cell)
    {
        std::atomic<Tile *> &entry =
            tiles_[static_cast<std::size_t>(cell.y() / kTileSide) * tiles_x_ + cell.x() / kTileSide];
        Tile *tile = entry.load(std::memory_order_acquire);
        if (tile == nullptr)
        {
            auto fresh = std::make_unique<Tile>();
            // Another thread may have published its tile meanwhile: then `tile` becomes that one and ours goes.
            if (entry.compare_exchange_strong(tile, fresh.get(), std::memory_order_acq_rel))
                tile = fresh.release();
        }
        return tile->weights[(cell.y() % kTileSide) * kTileSide + cell.x() % kTileSide];
    }

private:
    static constexpr int kTileSide = 32;
    struct Tile
    {
        Tile()
        {
            for (auto &weight : weights)
                weight.store(std::numeric_limits<double>::quiet_NaN(), std::memory_order_relaxed);
        }
        std::array<std::atomic<double>, kTileSide * kTileSide> weights;
    };

    int tiles_x_;
    std::size_t tile_count_;
    std::unique_ptr<std::atomic<Tile *>[]> tiles_;
};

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
  : ob::OptimizationObjective(si)
  , map_(std::move(map))
  , params_(params)
  , position_(si->getStateSpace())
  , curve_(si->getStateSpace())
  , weights_(std::make_unique<WeightCache>(map_->geometry()))
{
    if (params_.samples == 0)
        throw std::invalid_argument("the exploration gain needs at least one sample per state");
    description_ = "Information-weighted length (minimised)";
    // Never met: optimising planners refine until their termination condition.
    setCostThreshold(identityCost());
    setCostToGoHeuristic([this](const ob::State *state, const ob::Goal *goal)
                         { return goalCostHeuristic(state, goal); });
}

ExplorationGainObjective::ExplorationGainObjective(const ob::SpaceInformationPtr &si,
                                                   std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationGainObjective(si, std::move(map), Params{})
{
}

ExplorationGainObjective::~ExplorationGainObjective() = default;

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
        const double angle = 2.0 * nbv::kPi * nextUnit(state);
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

double ExplorationGainObjective::weightPerMetre(const nbv::Index &cell) const
{
    if (!map_->geometry().contains(cell))
        return computeWeightPerMetre(cell);
    std::atomic<double> &slot = weights_->slot(cell);
    double weight = slot.load(std::memory_order_relaxed);
    if (std::isnan(weight))
    {
        weight = computeWeightPerMetre(cell);
        slot.store(weight, std::memory_order_relaxed);
    }
    return weight;
}

double ExplorationGainObjective::computeWeightPerMetre(const nbv::Index &cell) const
{
    const double mean_cell_weight = cellGain(map_->geometry().centerOf(cell)) / params_.samples;
    return 1.0 / (1.0 + std::min(mean_cell_weight, kUnknownCellWeight));
}

ob::Cost ExplorationGainObjective::stateCost(const ob::State *state) const
{
    return ob::Cost(weightPerMetre(map_->geometry().indexOf(position_.position(state))));
}

ob::Cost ExplorationGainObjective::motionCost(const ob::State *from, const ob::State *to) const
{
    if (curve_.isStraight())
        return ob::Cost(straightCost(position_.position(from), position_.position(to)));
    double cost = 0.0;
    for (const CurvePiece &piece : curve_.pieces(from, to))
        cost += piece.turn == 0 ? straightCost(piece.start_m, piece.end()) : arcCost(piece);
    return ob::Cost(cost);
}

ob::Cost ExplorationGainObjective::motionCostHeuristic(const ob::State *from, const ob::State *to) const
{
    // A hair under the bound: a motion through cells that all weigh the minimum must not cost less after rounding.
    constexpr double kRoundingMargin = 1.0 - 1e-12;
    return ob::Cost(kRoundingMargin * kMinWeightPerMetre * (position_.position(to) - position_.position(from)).norm());
}

ob::Cost ExplorationGainObjective::goalCostHeuristic(const ob::State *state, const ob::Goal *goal) const
{
    if (const auto *single = dynamic_cast<const ob::GoalState *>(goal))
        return motionCostHeuristic(state, single->getState());
    const auto *states = dynamic_cast<const ob::GoalStates *>(goal);
    if (states == nullptr || !states->hasStates())
        return identityCost();
    ob::Cost best = infiniteCost();
    for (std::size_t i = 0; i < states->getStateCount(); ++i)
        best = betterCost(best, motionCostHeuristic(state, states->getState(static_cast<unsigned int>(i))));
    return best;
}

double ExplorationGainObjective::straightCost(const nbv::Position &from_m, const nbv::Position &to_m) const
{
    const double length = (to_m - from_m).norm();
    if (!(length > 0.0))
        return 0.0;
    const nbv::GridGeometry &grid = map_->geometry();
    const Eigen::Vector2d start = (from_m - grid.origin()) / grid.resolution();
    const Eigen::Vector2d way = (to_m - from_m) / grid.resolution();
    double mean_weight = 0.0;
    nbv::traverseRay(grid, from_m, to_m,
                     [&](const nbv::Index &cell)
                     {
                         mean_weight += weightPerMetre(cell) * shareInCell(start, way, cell);
                         return true;
                     });
    return mean_weight * length;
}

double ExplorationGainObjective::arcCost(const CurvePiece &arc) const
{
    const nbv::GridGeometry &grid = map_->geometry();
    const nbv::Position centre = arc.centre();
    const double start = arc.centreAngle();
    const double sweep = arc.turn * arc.length_m / arc.radius_m;
    std::vector<double> ends = gridCrossings(grid, centre, arc.radius_m, start, sweep);
    ends.push_back(1.0);
    // Between two crossings the arc stays in one cell: the one under the middle of that stretch.
    double mean_weight = 0.0;
    double previous = 0.0;
    for (double end : ends)
    {
        const double middle = start + 0.5 * (previous + end) * sweep;
        const nbv::Position point = centre + arc.radius_m * nbv::Position(std::cos(middle), std::sin(middle));
        mean_weight += weightPerMetre(grid.indexOf(point)) * (end - previous);
        previous = end;
    }
    return mean_weight * std::abs(arc.length_m);
}

}  // namespace nbv_ompl
