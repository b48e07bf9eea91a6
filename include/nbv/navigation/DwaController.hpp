#pragma once

#include <optional>

#include "nbv/common/Footprint.hpp"
#include "nbv/common/RobotModel.hpp"
#include "nbv/map/ClearanceMap.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// Settings of the Dynamic Window Approach local planner (Fox, Burgard and Thrun, 1997).
struct DwaConfig
{
    double predict_time_s{1.5};    ///< how far ahead each candidate trajectory is simulated (s)
    double predict_step_s{0.1};    ///< integration step of the simulated trajectories (s)
    int linear_samples{7};         ///< forward speeds sampled across the dynamic window
    int angular_samples{15};       ///< turn rates sampled across the dynamic window
    double target_weight{1.0};     ///< cost per metre between a trajectory's end and the target
    double heading_weight{0.3};    ///< cost per radian of heading error at the trajectory's end
    double clearance_weight{0.5};  ///< reward per metre of the trajectory's smallest clearance
    double speed_weight{0.5};      ///< reward per m/s of forward speed
    /// Clearance above this earns no more reward.
    double clearance_reward_cap_m{0.6};
    /// With the target more than this off the heading, the robot turns on the spot first.
    double turn_in_place_threshold_rad{1.0};
    /// When boxed in, the robot may creep forwards or backwards at up to this fraction of its top speed.
    double escape_speed_fraction{0.5};
};

/// Picks the velocity command, within what the robot can reach in one control period, whose short constant-twist
/// trajectory gets closest to a target point while staying clear of the map's obstacles.
class DwaController
{
public:
    /// A controller for `robot` on `map` and its `clearance` field (both must outlive it). A trajectory one of whose
    /// predicted points lies closer to an occupied cell's square than the footprint's tracking clearance
    /// (Footprint(robot.radius_m, map.resolution())), or outside a free cell, is not admissible.
    DwaController(const OccupancyMap &map, const ClearanceMap &clearance, const RobotConfig &robot,
                  const DwaConfig &config = {});

    /// The settings in use.
    const DwaConfig &config() const { return config_; }
    /// The footprint whose clearances it keeps.
    const Footprint &footprint() const { return footprint_; }
    /// The command for the next `control_period_s`. Closer to an obstacle than the tracking clearance, the robot
    /// creeps, forwards or backwards, along the short motion that gains the most clearance without ever coming
    /// closer; when no trajectory is admissible it turns towards the target on the spot, which is always safe for a
    /// round robot.
    Twist computeCommand(const Pose2 &pose, const Twist &current, const Position &target_m,
                         double control_period_s) const;

private:
    /// Steps of a predicted trajectory.
    int predictionSteps() const;
    /// Cost of one candidate (lower is better), or +infinity if it is not admissible. `headings` are the
    /// predictionSteps() heading steps of its turn rate from `pose`'s heading.
    double score(const Pose2 &pose, const Twist &candidate, const HeadingStep *headings,
                 const Position &target_m) const;
    Twist turnTowards(const Pose2 &pose, const Position &target_m) const;
    /// The motion, reverse allowed, that ends farthest from the obstacles without ever coming closer, if any gains.
    std::optional<Twist> escape(const Pose2 &pose, double start_clearance) const;

    const OccupancyMap &map_;
    const ClearanceMap &clearance_;
    RobotConfig robot_;
    Footprint footprint_;
    DwaConfig config_;
};

}  // namespace nbv
