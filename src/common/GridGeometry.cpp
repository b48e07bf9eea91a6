#include "nbv/common/GridGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace nbv
{
namespace
{
/// The farthest a cell index may lie from (0, 0): what an int holds.
constexpr double kMaxIndex = std::numeric_limits<int>::max();

/// A number for a message: 1e+308 rather than std::to_string's 309 digits, 1e-300 rather than 0.000000.
std::string format(double value)
{
    std::ostringstream text;
    text << value;
    return text.str();
}

std::string format(const Position &point)
{
    return "(" + format(point.x()) + ", " + format(point.y()) + ")";
}

/// True when every coordinate is finite and at most kMaxIndex in magnitude.
bool withinIndexRange(const Eigen::Vector2d &cells)
{
    return cells.allFinite() && (cells.array().abs() <= kMaxIndex).all();
}

}  // namespace

double wrapAngle(double angle_rad)
{
    angle_rad = std::fmod(angle_rad + kPi, 2.0 * kPi);
    if (angle_rad < 0.0)
        angle_rad += 2.0 * kPi;
    // A tiny negative remainder plus 2 pi rounds to 2 pi: that is -pi again, not pi.
    return angle_rad >= 2.0 * kPi ? -kPi : angle_rad - kPi;
}

double wrapYaw(double yaw_rad)
{
    if (!std::isfinite(yaw_rad))
        throw std::invalid_argument("a heading must be a finite number of radians, got " + format(yaw_rad));
    return yaw_rad >= -kPi && yaw_rad < kPi ? yaw_rad : wrapAngle(yaw_rad);
}

bool sameResolution(double a_m, double b_m)
{
    return std::abs(a_m - b_m) <= 1e-9 * std::max(std::abs(a_m), std::abs(b_m));
}

void checkWorldCells(double width_cells, double height_cells, const std::string &what, std::size_t max_cells)
{
    // A caller may lower the cap, never raise it: the cap is what keeps a tiny file from costing gigabytes.
    const std::size_t cap = std::min(max_cells, kMaxWorldCells);
    // Written so that NaN fails every comparison and is refused.
    if (!(width_cells >= 0.0 && height_cells >= 0.0 && width_cells * height_cells <= double(cap)))
        throw std::invalid_argument(what + " of " + format(width_cells) + " x " + format(height_cells) +
                                    " cells is larger than the cap of " + std::to_string(cap) + " cells on a world");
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
    if (!withinIndexRange(origin_m / resolution_m))
        throw std::invalid_argument("grid origin " + format(origin_m) + " m must be finite and within 2^31 cells of " +
                                    format(resolution_m) + " m from (0, 0)");
}

GridGeometry GridGeometry::covering(const Position &min_m, const Position &max_m, double resolution_m)
{
    if (!(resolution_m > 0.0) || !std::isfinite(resolution_m))
        throw std::invalid_argument("grid resolution must be a positive number of metres, got " + format(resolution_m));
    const Eigen::Vector2d first = (min_m / resolution_m).array().floor();
    const Eigen::Vector2d last = (max_m / resolution_m).array().ceil();
    // Checked as doubles: casting NaN, infinity or anything beyond int's range to int is undefined behaviour.
    if (!withinIndexRange(first) || !withinIndexRange(last) || !withinIndexRange(last - first))
        throw std::invalid_argument("no finite grid of " + format(resolution_m) + " m cells covers the box " +
                                    format(min_m) + " .. " + format(max_m) + " m (more than 2^31 cells from (0, 0))");
    const Eigen::Vector2i size = (last - first).cast<int>().cwiseMax(1);
    return GridGeometry(first * resolution_m, resolution_m, size.x(), size.y());
}

}  // namespace nbv
