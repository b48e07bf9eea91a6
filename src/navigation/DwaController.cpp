#include "nbv/navigation/DwaController.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace nbv
{
namespace
{
double headingError(const Pose2 &pose, const Position &target_m)
{
    const Position to_target = target_m - pose.position();
    return wrapAngle(std::atan2(to_target.y(), to_target.x()) - pose.yaw_rad);
}

/// Below this (m/s, rad/s) a command does not move the robot.
constexpr double kStandingStill = 1e-6;

double sampleAt(double low, double high, int sample, int samples)
{
    return samples <= 1 ? 0.5 * (low + high) : low + (high - low) * sample / (samples - 1);
}

}  // namespace

DwaController::DwaController(const OccupancyMap &map, const ClearanceMap &clearance, const RobotConfig &robot,
                             const DwaConfig &config)
  : map_(map), clearance_(clearance), robot_(robot), footprint_(robot.radius_m, map.resolution()), config_(config)
{
}

Twist DwaController::turnTowards(const Pose2 &pose, const Position &target_m) const
{
    const double error = headingError(pose, target_m);
    return {0.0, std::clamp(2.0 * error, -robot_.max_angular_speed_radps, robot_.max_angular_speed_radps)};
}

Twist DwaController::computeCommand(const Pose2 &pose, const Twist &current, const Position &target_m,
                                    double control_period_s) const
{
    if (std::abs(headingError(pose, target_m)) > config_.turn_in_place_threshold_rad)
        return turnTowards(pose, target_m);

    // The dynamic window: twists reachable within one control period.
    const double dv = robot_.max_linear_acceleration_mps2 * control_period_s;
    const double dw = robot_.max_angular_acceleration_radps2 * control_period_s;
    const double v_low = std::max(0.0, current.linear_mps - dv);
    const double v_high = std::min(robot_.max_linear_speed_mps, current.linear_mps + dv);
    const double w_low = std::max(-robot_.max_angular_speed_radps, current.angular_radps - dw);
    const double w_high = std::min(robot_.max_angular_speed_radps, current.angular_radps + dw);

    // Closer to a wall than the tracking clearance (a wall just seen, or a start in a tight spot), only a motion
    // that gains clearance will do.
    if (!clearance_.keepsClearance(pose.position(), footprint_.trackingClearance()))
        return escape(pose, clearance_.distanceAt(pose.position())).value_or(turnTowards(pose, target_m));
    Twist best{0.0, 0.0};
    // A turn rate's headings are the same at every forward speed: their sines and cosines, computed once here,
    // were most of the trigonometry of a control step.
    const int steps = predictionSteps();
    const auto steps_per_rate = static_cast<std::size_t>(steps);
    std::vector<HeadingStep> headings(static_cast<std::size_t>(config_.angular_samples) * steps_per_rate);
    std::size_t next = 0;
    for (int j = 0; j < config_.angular_samples; ++j)
    {
        double yaw = pose.yaw_rad;
        for (int step = 0; step < steps; ++step)
        {
            HeadingStep &heading = headings[next++];
            heading = headingStep(yaw, sampleAt(w_low, w_high, j, config_.angular_samples), config_.predict_step_s);
            yaw = heading.end_yaw_rad;
        }
    }

    double best_cost = std::numeric_limits<double>::infinity();
    for (int i = 0; i < config_.linear_samples; ++i)
        for (int j = 0; j < config_.angular_samples; ++j)
        {
            const Twist candidate{sampleAt(v_low, v_high, i, config_.linear_samples),
                                  sampleAt(w_low, w_high, j, config_.angular_samples)};
            const double cost =
                score(pose, candidate, &headings[static_cast<std::size_t>(j) * steps_per_rate], target_m);
            if (cost < best_cost)
            {
                best_cost = cost;
                best = candidate;
            }
        }
    if (!std::isfinite(best_cost))
        return turnTowards(pose, target_m);
    // Standing still as the best answer is a local minimum (every way forward comes closer to the wall than the
    // tracking clearance): back out or turn along a motion that gains clearance, as near a wall just seen.
    if (std::abs(best.linear_mps) < kStandingStill && std::abs(best.angular_radps) < kStandingStill)
        return escape(pose, clearance_.distanceAt(pose.position())).value_or(turnTowards(pose, target_m));
    return best;
}

std::optional<Twist> DwaController::escape(const Pose2 &pose, double start_clearance) const
{
    const double never_closer = start_clearance - 1e-3;
    const double v_max = config_.escape_speed_fraction * robot_.max_linear_speed_mps;
    std::optional<Twist> best;
    double best_clearance = start_clearance;
    for (int i = 0; i < config_.linear_samples; ++i)
        for (int j = 0; j < config_.angular_samples; ++j)
        {
            const Twist candidate{
                sampleAt(-v_max, v_max, i, config_.linear_samples),
                sampleAt(-robot_.max_angular_speed_radps, robot_.max_angular_speed_radps, j, config_.angular_samples)};
            Pose2 predicted = pose;
            bool admissible = true;
            for (double t = 0.0; t < config_.predict_time_s && admissible; t += config_.predict_step_s)
            {
                predicted = integrateUnicycle(predicted, candidate, config_.predict_step_s);
                admissible = map_.state(map_.geometry().indexOf(predicted.position())) == CellState::Free &&
                             clearance_.keepsClearance(predicted.position(), never_closer);
            }
            const double end_clearance = clearance_.distanceAt(predicted.position());
            if (admissible && end_clearance > best_clearance)
            {
                best_clearance = end_clearance;
                best = candidate;
            }
        }
    return best;
}

int DwaController::predictionSteps() const
{
    return static_cast<int>(std::ceil(config_.predict_time_s / config_.predict_step_s));
}

double DwaController::score(const Pose2 &pose, const Twist &candidate, const HeadingStep *headings,
                            const Position &target_m) const
{
    double min_clearance = std::numeric_limits<double>::infinity();
    Pose2 predicted = pose;
    const int steps = predictionSteps();
    for (int step = 0; step < steps; ++step)
    {
        predicted = advanceAlong(predicted, candidate.linear_mps, headings[step]);
        const Index cell = map_.geometry().indexOf(predicted.position());
        if (map_.state(cell) != CellState::Free ||
            !clearance_.keepsClearance(predicted.position(), footprint_.trackingClearance()))
            return std::numeric_limits<double>::infinity();
        min_clearance = std::min(min_clearance, clearance_.clearance(cell));
    }
    return config_.target_weight * (target_m - predicted.position()).norm() +
           config_.heading_weight * std::abs(headingError(predicted, target_m)) -
           config_.clearance_weight * std::min(min_clearance, config_.clearance_reward_cap_m) -
           config_.speed_weight * candidate.linear_mps;
}

}  // namespace nbv
