#pragma once

#include <Eigen/Core>

namespace nbv
{
/// pi, as M_PI (which standard C++ does not promise) spells it.
inline constexpr double kPi = 3.14159265358979323846;
/// The square root of 2, the length of a diagonal step on a grid of unit cells (as M_SQRT2 spells it).
inline constexpr double kSqrt2 = 1.41421356237309504880;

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

/// Wraps an angle to [-pi, pi), the range OMPL's SO(2) space asserts on (an angle of exactly pi becomes -pi).
double wrapAngle(double angle_rad);

/// A heading that enters a state (a start pose from the command line, a sidecar or a draw) wrapped into [-pi, pi):
/// unchanged bit for bit when it already lies there, so that a start pose printed by one episode reproduces it,
/// and wrapAngle() otherwise. Throws std::invalid_argument for NaN or infinity, which no wrapping can place.
double wrapYaw(double yaw_rad);

}  // namespace nbv
