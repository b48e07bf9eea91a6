#pragma once

#include "nbv/common/Types.hpp"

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

/// The heading part of one integrateUnicycle step: it depends on the turn rate, not on the forward speed, so a
/// controller that tries many speeds at one turn rate computes its sines and cosines once.
struct HeadingStep
{
    double angular_radps;  ///< the turn rate
    double dt_s;           ///< the step's duration
    double sin_start;      ///< sine of the heading at the step's start
    double cos_start;      ///< its cosine
    double sin_end;        ///< sine of the heading at its end, before wrapping (the start's when not turning)
    double cos_end;        ///< its cosine
    double end_yaw_rad;    ///< the heading at its end, wrapped
};

/// The step from heading `yaw_rad` at `angular_radps` for `dt_s`.
HeadingStep headingStep(double yaw_rad, double angular_radps, double dt_s);

/// The pose reached from `pose` at `linear_mps` over `step`, which starts at `pose`'s heading: bit for bit
/// integrateUnicycle's answer.
Pose2 advanceAlong(const Pose2 &pose, double linear_mps, const HeadingStep &step);

}  // namespace nbv
