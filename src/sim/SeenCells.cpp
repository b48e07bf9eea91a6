#include "nbv/sim/SeenCells.hpp"

#include "nbv/common/RayTraversal.hpp"

namespace nbv
{
SeenCells::SeenCells(const GridGeometry &grid) : grid_(grid), mask_(grid.cellCount(), 0) {}

void SeenCells::add(const Pose2 &sensor, const LaserScan &scan)
{
    const Position origin = sensor.position();
    forEachBeamDirection(scan.ranges_m.size(), sensor.yaw_rad, scan.angle_min_rad, scan.angle_increment_rad,
                         [&](std::size_t beam, const Position &direction)
                         {
                             if (scan.isDropout(beam))
                                 return;
                             traverseRayInGrid(grid_, origin, origin + scan.freeRange(beam) * direction,
                                               [&](std::size_t cell)
                                               {
                                                   mask_[cell] = 1;
                                                   return true;
                                               });
                         });
}

}  // namespace nbv
