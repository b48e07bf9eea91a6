#pragma once

#include "nbv/common/RobotModel.hpp"
#include "nbv/common/Types.hpp"

namespace nbv
{
/// How the ground moves the robot differently from its wheels: each control period the executed speeds are the
/// robot's own times (1 + e), with e drawn from a zero-mean Gaussian per speed (wheel slip, uneven floor). The
/// defaults are exact; wheelSlip() is what an episode uses unless told to be exact.
struct MotionNoise
{
    double linear_slip_std{0.0};   ///< standard deviation of e for the linear speed (a fraction of it)
    double angular_slip_std{0.0};  ///< the same for the turn rate

    /// 2 % of the linear speed and 5 % of the turn rate, one standard deviation: a differential drive on an indoor
    /// floor, whose turns slip more than its straight runs.
    static MotionNoise wheelSlip() { return MotionNoise{0.02, 0.05}; }
    /// Whether the ground moves the robot exactly as its wheels do.
    bool isExact() const { return linear_slip_std == 0.0 && angular_slip_std == 0.0; }
};

/// What the ground made of one control period's speeds: factors on the linear speed and the turn rate.
struct Slip
{
    double linear{1.0};   ///< executed over commanded linear speed
    double angular{1.0};  ///< executed over commanded turn rate
};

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
    /// Advances by `dt_s` towards the commanded twist, the ground scaling the executed speeds by `slip`; returns the
    /// distance travelled.
    double step(const Twist &command, double dt_s, const Slip &slip = {});

private:
    RobotConfig config_;
    Pose2 pose_;
    Twist twist_;
};

}  // namespace nbv
