#pragma once

#include <Eigen/Core>

namespace nbv
{
/// A point in the world frame, metres.
using Position = Eigen::Vector2d;
/// A cell of a 2D grid: (column, row), column along x, row along y.
using Index = Eigen::Vector2i;

/// A planar pose in the world frame: position in metres, heading in radians.
struct Pose2
{
    double x_m{0.0};      ///< x (m)
    double y_m{0.0};      ///< y (m)
    double yaw_rad{0.0};  ///< heading, counter-clockwise from +x (rad)

    /// x and y.
    Position position() const { return {x_m, y_m}; }
};

/// What a map knows about a cell.
enum class CellState
{
    Unknown,
    Free,
    Occupied
};

/// Wraps an angle to (-pi, pi].
double wrapAngle(double angle_rad);

}  // namespace nbv
