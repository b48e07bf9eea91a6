#include "nbv/common/RobotModel.hpp"

#include <cmath>

namespace nbv
{
Pose2 integrateUnicycle(const Pose2 &pose, const Twist &twist, double dt_s)
{
    const double v = twist.linear_mps;
    const double w = twist.angular_radps;
    Pose2 next = pose;
    if (std::abs(w) < 1e-9)
    {
        next.x_m += v * dt_s * std::cos(pose.yaw_rad);
        next.y_m += v * dt_s * std::sin(pose.yaw_rad);
    }
    else
    {
        const double new_yaw = pose.yaw_rad + w * dt_s;
        next.x_m += v / w * (std::sin(new_yaw) - std::sin(pose.yaw_rad));
        next.y_m -= v / w * (std::cos(new_yaw) - std::cos(pose.yaw_rad));
    }
    next.yaw_rad = wrapAngle(pose.yaw_rad + w * dt_s);
    return next;
}

}  // namespace nbv
