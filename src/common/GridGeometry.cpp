#include "nbv/common/GridGeometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nbv
{
double wrapAngle(double angle_rad)
{
    angle_rad = std::fmod(angle_rad + M_PI, 2.0 * M_PI);
    if (angle_rad <= 0.0)
        angle_rad += 2.0 * M_PI;
    return angle_rad - M_PI;
}

GridGeometry::GridGeometry(const Position &origin_m, double resolution_m, int width_cells, int height_cells)
  : origin_m_(origin_m), resolution_m_(resolution_m), width_(width_cells), height_(height_cells)
{
    if (!(resolution_m > 0.0) || !std::isfinite(resolution_m))
        throw std::invalid_argument("grid resolution must be a positive number of metres, got " +
                                    std::to_string(resolution_m));
    if (width_cells <= 0 || height_cells <= 0)
        throw std::invalid_argument("grid size must be positive, got " + std::to_string(width_cells) + " x " +
                                    std::to_string(height_cells));
}

GridGeometry GridGeometry::covering(const Position &min_m, const Position &max_m, double resolution_m)
{
    if (!(resolution_m > 0.0))
        throw std::invalid_argument("grid resolution must be positive, got " + std::to_string(resolution_m));
    const Eigen::Vector2d first = (min_m / resolution_m).array().floor();
    const Eigen::Vector2d last = (max_m / resolution_m).array().ceil();
    const Eigen::Vector2i size = (last - first).cast<int>().cwiseMax(1);
    return GridGeometry(first * resolution_m, resolution_m, size.x(), size.y());
}

}  // namespace nbv
