#pragma once

#include "nbv/common/RobotModel.hpp"
#include "nbv/common/Types.hpp"

namespace nbv
{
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
