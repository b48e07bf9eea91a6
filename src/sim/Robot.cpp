#include "nbv/sim/Robot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nbv
{
namespace
{
double approach(double current, double target, double max_change)
{
    return current + std::clamp(target - current, -max_change, max_change);
}

void requirePositive(double value, const char *name)
{
    if (!(value > 0.0))
        throw std::invalid_argument(std::string("robot ") + name + " must be positive, got " + std::to_string(value));
}

}  // namespace

DiffDriveRobot::DiffDriveRobot(const RobotConfig &config, const Pose2 &start) : config_(config), pose_(start)
{
    requirePositive(config.radius_m, "radius_m");
    requirePositive(config.max_linear_speed_mps, "max_linear_speed_mps");
    requirePositive(config.max_angular_speed_radps, "max_angular_speed_radps");
    requirePositive(config.max_linear_acceleration_mps2, "max_linear_acceleration_mps2");
    requirePositive(config.max_angular_acceleration_radps2, "max_angular_acceleration_radps2");
}

double DiffDriveRobot::step(const Twist &command, double dt_s, const Slip &slip)
{
    const double v_target = std::clamp(command.linear_mps, -config_.max_linear_speed_mps, config_.max_linear_speed_mps);
    const double w_target =
        std::clamp(command.angular_radps, -config_.max_angular_speed_radps, config_.max_angular_speed_radps);
    twist_.linear_mps = approach(twist_.linear_mps, v_target, config_.max_linear_acceleration_mps2 * dt_s);
    twist_.angular_radps = approach(twist_.angular_radps, w_target, config_.max_angular_acceleration_radps2 * dt_s);

    // The wheels keep their speeds (the acceleration limits act on them); the ground moves the robot by the slipped
    // ones.
    const Twist executed{twist_.linear_mps * slip.linear, twist_.angular_radps * slip.angular};
    pose_ = integrateUnicycle(pose_, executed, dt_s);
    return std::abs(executed.linear_mps) * dt_s;
}

}  // namespace nbv
