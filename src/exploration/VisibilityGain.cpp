#include "nbv/exploration/VisibilityGain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/RayTraversal.hpp"

namespace nbv
{
VisibilityGain::VisibilityGain(const OccupancyMap &map, const Params &params)
  : map_(map), params_(params), stamp_(map.geometry().cellCount(), 0)
{
    if (!(params.range_m > 0.0))
        throw std::invalid_argument("visibility gain range must be positive, got " + std::to_string(params.range_m));
    if (!(params.field_of_view_rad > 0.0 && params.field_of_view_rad <= 2.0 * M_PI))
        throw std::invalid_argument("visibility gain field of view must lie in (0, 2 pi]");
    // Rays half a cell apart at full range reach every cell of the fan.
    ray_count_ =
        static_cast<std::size_t>(std::ceil(params.field_of_view_rad * params.range_m / (0.5 * map.resolution()))) + 1;
}

double VisibilityGain::gain(const Pose2 &pose) const
{
    if (++call_ == 0)
    {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        call_ = 1;
    }
    const double weights[3] = {params_.unknown_weight, params_.free_weight, params_.occupied_weight};
    const GridGeometry &grid = map_.geometry();
    const Position origin = pose.position();
    double total = 0.0;
    const double increment = params_.field_of_view_rad / static_cast<double>(ray_count_ - 1);
    forEachBeamDirection(ray_count_, pose.yaw_rad, -0.5 * params_.field_of_view_rad, increment,
                         [&](std::size_t, const Position &direction)
                         {
                             traverseRayInGrid(grid, origin, origin + params_.range_m * direction,
                                               [&](std::size_t cell)
                                               {
                                                   const CellState state = map_.stateOfLinear(cell);
                                                   if (stamp_[cell] != call_)
                                                   {
                                                       stamp_[cell] = call_;
                                                       total += weights[static_cast<int>(state)];
                                                   }
                                                   return state != CellState::Occupied;
                                               });
                         });
    return total * grid.cellArea();
}

}  // namespace nbv
