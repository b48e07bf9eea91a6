#include "nbv/exploration/VisibilityGain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/RayTraversal.hpp"

namespace nbv
{
namespace
{
/// The cells a call has counted, a bit each, over the rows within range of its pose (two more each side for
/// rounding): a band of whole rows, so that a cell's bit is its linear index less the band's first, small enough to
/// stay in the cache, where one stamp per cell of the map did not.
class CountedCells
{
public:
    CountedCells(const GridGeometry &grid, const Position &origin_m, double range_m, std::vector<std::uint64_t> &bits)
    {
        const int range_rows = static_cast<int>(std::ceil(range_m / grid.resolution())) + 2;
        const int origin_row = grid.indexOf(origin_m).y();
        const int first_row = std::clamp(origin_row - range_rows, 0, grid.height() - 1);
        const int last_row = std::clamp(origin_row + range_rows, 0, grid.height() - 1);
        band_start_ = grid.linear(Index(0, first_row));
        const std::size_t band_cells = static_cast<std::size_t>(last_row - first_row + 1) * grid.width();
        bits.assign((band_cells + 63) / 64, 0);
        bits_ = bits.data();
    }

    /// True the first time it is asked about `cell`.
    bool countFirstTime(std::size_t cell)
    {
        const std::size_t bit = cell - band_start_;
        const std::uint64_t mask = std::uint64_t{1} << (bit % 64);
        if ((bits_[bit / 64] & mask) != 0)
            return false;
        bits_[bit / 64] |= mask;
        return true;
    }

private:
    std::size_t band_start_{0};
    std::uint64_t *bits_{nullptr};
};

}  // namespace

VisibilityGain::VisibilityGain(const OccupancyMap &map, const Params &params) : map_(map), params_(params)
{
    if (!(params.range_m > 0.0))
        throw std::invalid_argument("visibility gain range must be positive, got " + std::to_string(params.range_m));
    if (!(params.field_of_view_rad > 0.0 && params.field_of_view_rad <= 2.0 * kPi))
        throw std::invalid_argument("visibility gain field of view must lie in (0, 2 pi]");
    // Rays half a cell apart at full range reach every cell of the fan.
    ray_count_ =
        static_cast<std::size_t>(std::ceil(params.field_of_view_rad * params.range_m / (0.5 * map.resolution()))) + 1;
    // A walk crosses at most range / resolution + 1 boundaries along each axis (one more for rounding).
    const std::size_t longest_walk =
        2 * (static_cast<std::size_t>(std::ceil(params.range_m / map.resolution())) + 2) + 1;
    ray_.resize(longest_walk);
    previous_ray_.resize(longest_walk);
}

double VisibilityGain::gain(const Pose2 &pose) const
{
    const double weights[3] = {params_.unknown_weight, params_.free_weight, params_.occupied_weight};
    const GridGeometry &grid = map_.geometry();
    const Position origin = pose.position();
    CountedCells counted(grid, origin, params_.range_m, counted_);

    // Neighbouring rays walk the same cells for most of their way (a call takes about 8 steps per cell it counts).
    // A cell that the previous ray walked at the same step, short of its last, is counted and not occupied: the two
    // rays may part for a cell and meet again, so the test is made at every step.
    std::size_t *ray = ray_.data();
    std::size_t *previous = previous_ray_.data();
    std::size_t vouched_steps = 0;
    double total = 0.0;
    const double increment = params_.field_of_view_rad / static_cast<double>(ray_count_ - 1);
    forEachBeamDirection(ray_count_, pose.yaw_rad, -0.5 * params_.field_of_view_rad, increment,
                         [&](std::size_t, const Position &direction)
                         {
                             std::size_t steps = 0;
                             traverseRayInGrid(grid, origin, origin + params_.range_m * direction,
                                               [&](std::size_t cell)
                                               {
                                                   const std::size_t step = steps++;
                                                   ray[step] = cell;
                                                   if (step < vouched_steps && previous[step] == cell)
                                                       return true;
                                                   const CellState state = map_.stateOfLinear(cell);
                                                   if (counted.countFirstTime(cell))
                                                       total += weights[static_cast<int>(state)];
                                                   return state != CellState::Occupied;
                                               });
                             vouched_steps = steps == 0 ? 0 : steps - 1;
                             std::swap(ray, previous);
                         });
    return total * grid.cellArea();
}

}  // namespace nbv
