#include "nbv/common/RobotModel.hpp"

#include <cmath>

namespace nbv
{
namespace
{
/// Below this turn rate (rad/s) a step is a straight line: the arc's formula would divide by almost zero.
bool isStraight(double angular_radps)
{
    return std::abs(angular_radps) < 1e-9;
}

}  // namespace

Pose2 integrateUnicycle(const Pose2 &pose, const Twist &twist, double dt_s)
{
    return advanceAlong(pose, twist.linear_mps, headingStep(pose.yaw_rad, twist.angular_radps, dt_s));
}

HeadingStep headingStep(double yaw_rad, double angular_radps, double dt_s)
{
    HeadingStep step{angular_radps, dt_s, std::sin(yaw_rad), std::cos(yaw_rad), 0.0, 0.0, 0.0};
    step.sin_end = step.sin_start;
    step.cos_end = step.cos_start;
    if (!isStraight(angular_radps))
    {
        const double end_yaw = yaw_rad + angular_radps * dt_s;
        step.sin_end = std::sin(end_yaw);
        step.cos_end = std::cos(end_yaw);
    }
    step.end_yaw_rad = wrapAngle(yaw_rad + angular_radps * dt_s);
    return step;
}

Pose2 advanceAlong(const Pose2 &pose, double linear_mps, const HeadingStep &step)
{
    const double v = linear_mps;
    const double w = step.angular_radps;
    Pose2 next = pose;
    if (isStraight(w))
    {
        next.x_m += v * step.dt_s * step.cos_start;
        next.y_m += v * step.dt_s * step.sin_start;
    }
    else
    {
        next.x_m += v / w * (step.sin_end - step.sin_start);
        next.y_m -= v / w * (step.cos_end - step.cos_start);
    }
    next.yaw_rad = step.end_yaw_rad;
    return next;
}

}  // namespace nbv
