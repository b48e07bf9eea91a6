#pragma once

#include "nbv/Types.hpp"

namespace nbv
{
/// A differential-drive robot; the defaults are the paper's (section IV-B).
struct RobotConfig
{
    double radius_m{0.2};                         ///< the round body's radius (m)
    double max_linear_speed_mps{0.3};             ///< forwards and backwards
    double max_angular_speed_radps{1.0};          ///< either way
    double max_linear_acceleration_mps2{0.5};     ///< how fast the forward speed changes
    double max_angular_acceleration_radps2{2.0};  ///< how fast the turn rate changes
};

/// A velocity command or a measured twist: forward speed and turn rate.
struct Twist
{
    double linear_mps{0.0};     ///< forward speed (m/s)
    double angular_radps{0.0};  ///< turn rate, counter-clockwise positive (rad/s)
};

/// The pose reached after moving for `dt_s` at a constant twist (an exact arc).
Pose2 integrateUnicycle(const Pose2 &pose, const Twist &twist, double dt_s);

/// Unicycle kinematics with speed and acceleration limits. The robot follows a command as fast as its
/// acceleration limits allow, and moves along exact arcs.
class DiffDriveRobot
{
public:
    /// Throws std::invalid_argument naming the parameter when a limit is not positive.
    DiffDriveRobot(const RobotConfig &config, const Pose2 &start);

    /// The limits in use.
    const RobotConfig &config() const { return config_; }
    /// Where the robot is.
    const Pose2 &pose() const { return pose_; }
    /// How it moves now.
    const Twist &twist() const { return twist_; }
    /// Advances by `dt_s` towards the commanded twist; returns the distance travelled.
    double step(const Twist &command, double dt_s);

private:
    RobotConfig config_;
    Pose2 pose_;
    Twist twist_;
};

}  // namespace nbv
