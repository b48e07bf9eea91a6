#pragma once

#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "nbv/exploration/GoalPlanner.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv/navigation/Navigator.hpp"
#include "nbv/sim/EpisodeConfig.hpp"
#include "nbv/sim/LaserScanner.hpp"
#include "nbv/sim/Localization.hpp"
#include "nbv/sim/Robot.hpp"
#include "nbv/sim/TeamTraffic.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// What one robot of an episode did.
struct AgentRecord
{
    double path_length_m{0.0};  ///< distance driven (m)
    /// Wall time spent inside its planner: its decisions and its work between them (s).
    double computation_s{0.0};
    int decisions{0};     ///< planner queries
    int failed_goals{0};  ///< goals navigation gave up on
    /// Times the robot drove back along its own trail to where its planner could reach a frontier again.
    int retraces{0};
    /// Times the robot drove aside to let a teammate pass (TrafficRules).
    int yields{0};
    /// The pose every control period, the start first: the believed pose (EpisodeConfig::localization), in which
    /// the map is built.
    std::vector<Pose2> trajectory;
    std::vector<Position> goals;  ///< every goal its planner chose, in order
    /// The distance between the believed and the true position, every control period: its sum of squares, its
    /// largest, its last, and how many there were.
    double pose_error_square_sum_m2{0.0};
    double pose_error_max_m{0.0};       ///< (see pose_error_square_sum_m2)
    double pose_error_last_m{0.0};      ///< (see pose_error_square_sum_m2)
    std::size_t pose_error_samples{0};  ///< (see pose_error_square_sum_m2)
};

/// How and why an episode ends, when one of its agents ends it.
struct EpisodeEnd
{
    EpisodeOutcome outcome{EpisodeOutcome::TimeLimit};  ///< how it ends
    std::string message;                                ///< why, in words (the planner's or the collision's)
};

/// One robot of an episode: its body, its laser, its navigation on the episode's map, and what it keeps of its
/// planner's answers (the goal it drives to, the recovery turn, its give-ups in a row). An episode steps its agents
/// on one simulated clock, which an agent moves only by its planner's wall time, when that is charged.
///
/// When its planner gives up, or finds no frontier within reach, while one is within reach of a place on the
/// robot's trail that the robot's map no longer connects to where it stands (a range error closed a gap it came
/// through), the robot drives back along its trail to the latest such place and asks again (nbv::trailBack,
/// Navigator::retrace). Exploration is complete only when no place on the trail reaches a frontier.
class Agent
{
public:
    /// `planner` and `map` must outlive the agent; `config` gives the robot, laser, navigation and decision rules
    /// (and, unless config.exact, the laser's errors and the wheel slip); `seed` seeds those errors.
    Agent(const EpisodeConfig &config, const Pose2 &start, GoalPlanner &planner, const OccupancyMap &map,
          unsigned seed);

    /// Where the robot believes it is (EpisodeConfig::localization): where it maps, plans and navigates from.
    const Pose2 &pose() const { return localization_.pose(); }
    /// Where it is: where it scans and touches walls.
    const Pose2 &truePose() const { return robot_.pose(); }
    /// What the robot did so far.
    const AgentRecord &record() const { return record_; }
    /// Hands the record over at the end of the episode.
    AgentRecord takeRecord() { return std::move(record_); }

    /// Lets the planner work while the robot moves (its wall time counts as computation).
    void observe();
    /// Whether the planner is to be asked at `time_s`: the robot has no goal and is not turning on the spot, or,
    /// with decisions on the move, it drives to a goal of the planner's and the period is up or the goal has lost
    /// its reason.
    bool wantsDecision(double time_s) const;
    /// Asks the planner for the next goal at `time_s`; with charge_planning_time its wall time passes on `time_s`.
    /// On the move, a new goal replaces the one the robot drives to, and an answer without one leaves it (a
    /// "complete" is taken as at rest). Returns how the episode ends when the planner's answer ends it.
    std::optional<EpisodeEnd> decide(double &time_s);
    /// The command of the next control period at `time_s`: a recovery turn, a stop while waiting for a goal, or
    /// navigation's.
    Twist command(double time_s);
    /// Moves the robot for one control period at the physics step; returns the collision when it touched a wall or a
    /// teammate (at their true positions).
    std::optional<EpisodeEnd> drive(const Twist &twist, const World &world, double time_s,
                                    const std::vector<Teammate> &teammates = {});
    /// `command` unless it would bring the robot too close to a teammate (teammateInTheWay, at the positions the team
    /// tells each other: the believed ones): then the robot stops, turning as commanded, and remembers who stopped it.
    Twist giveWay(const Twist &command, const std::vector<Teammate> &teammates, double time_s);
    /// The teammate that has kept the robot stopped for EpisodeConfig::traffic's patience or longer at `time_s`, if
    /// any.
    std::optional<std::size_t> stoppedBy(double time_s) const;
    /// Drives aside to let `other` pass (wayAside) and waits there until it has passed (watchTeammate()), then drives
    /// on to its goal; a robot waiting aside that still stops `other` looks for a place further aside. Nothing happens
    /// when there is no place aside or the robot is already driving aside.
    void makeWayFor(const Teammate &other, const std::vector<Teammate> &bystanders, double time_s);
    /// Whether the robot is driving aside for a teammate, or waiting there.
    bool makingWay() const { return making_way_ || waiting_aside_; }
    /// The teammate the robot makes way for, while it does.
    std::optional<std::size_t> makingWayFor() const
    {
        return makingWay() ? std::optional<std::size_t>(making_way_for_) : std::nullopt;
    }
    /// Told where the teammate it makes way for is (believed): a robot waiting aside drives on once that teammate
    /// has passed (it draws away, beyond the place-aside distance), has not moved for TrafficRules::still_s, or
    /// after TrafficRules::max_wait_s.
    void watchTeammate(const Position &teammate_m, double time_s);
    /// The goal of its planner's the robot drives to (or will drive on to, when it makes way), if any.
    std::optional<Position> headedFor() const;
    /// Tells its planner where its teammates are headed, or what the team gave them (GoalPlanner::setTeammateGoals):
    /// `teammate_goals` works the places out. Both count as the robot's computation, as coordination on a robot would.
    void hearTeammateGoals(const std::function<std::vector<Position>()> &teammate_goals, double radius_m);
    /// The way the robot still means to drive, nearest point first (its navigation path; empty when it has none).
    std::vector<Position> routeAhead() const;
    /// Forgets the goal (and a turn on the spot): the robot stops and asks its planner at the next period.
    void dropGoal();
    /// Appends the believed pose to the trajectory and its error to the record (once per control period).
    void recordPose();

    /// A scan of `world` from the robot's true pose, without the beams that end on a teammate's body or behind one
    /// (hideTeammates; `teammates` at their true positions).
    LaserScan scan(const World &world, const std::vector<Teammate> &teammates = {});
    /// Lets the localization correct the believed pose with `scan`, before it is integrated into the map.
    void localize(const LaserScan &scan) { localization_.onScan(scan); }
    /// Tells navigation which cells of the map changed (by any robot's scan, or an initial map before the first).
    void onMapUpdate(const std::vector<Index> &changed_cells) { navigator_.onMapUpdate(changed_cells, pose()); }

private:
    /// The robot turns on the spot for a while, scanning, before the next decision.
    void turnOnTheSpot(double time_s) { recovery_until_s_ = time_s + config_.recovery_turn_s; }
    /// Whether the planner is asked while the robot drives to a goal of the planner's (not back along its trail).
    bool onTheMove() const { return config_.replan_period_s > 0.0 && !retracing_ && !makingWay(); }
    /// Ends a wait aside: on to the goal it left, or to its planner when it had none.
    void driveOn(double time_s);
    void startRecovery(const Position &failed_goal, double time_s);
    /// What the ground makes of the next control period's speeds.
    Slip drawSlip();
    /// The planner's answer while the robot stands (no goal): drive to it, turn, or end.
    std::optional<EpisodeEnd> actAtRest(const GoalDecision &decision, double time_s);
    /// The planner's answer while the robot drives to a goal: a new goal replaces it when the old one lost its
    /// reason, or when it is clearly nearer; anything else leaves it.
    void actOnTheMove(const GoalDecision &decision, bool reason_lost, double time_s);
    /// A "complete" from the planner: the end, unless its own test or the trail finds a frontier within reach.
    std::optional<EpisodeEnd> checkComplete(const GoalDecision &decision, double time_s);
    /// A give-up by the planner: the episode's end after max_planner_give_ups in a row; before that the way back
    /// along the trail when there is one, else a turn on the spot.
    std::optional<EpisodeEnd> giveUp(const std::string &message, std::optional<std::vector<Position>> way_back,
                                     double time_s);
    /// The path back along the trail to the latest place the robot's map no longer connects to where it stands, and
    /// from which the planner reaches a frontier; nothing when there is no such place.
    std::optional<std::vector<Position>> wayBackToAFrontier();

    const EpisodeConfig &config_;
    GoalPlanner &planner_;
    const OccupancyMap &map_;
    LaserScanner laser_;
    DiffDriveRobot robot_;
    Localization localization_;
    MotionNoise motion_noise_;
    std::mt19937 slip_rng_;
    Navigator navigator_;
    AgentRecord record_;

    bool needs_goal_{true};
    unsigned int give_ups_in_a_row_{0};
    unsigned int goals_underfoot_in_a_row_{0};
    double recovery_until_s_{-1.0};
    bool retracing_{false};                  // navigation drives the way back, not to a goal of the planner
    bool making_way_{false};                 // navigation drives aside for a teammate, not to a goal of the planner
    std::optional<std::size_t> stopped_by_;  // the teammate that stops the robot, since stopped_since_s_
    double stopped_since_s_{0.0};
    bool waiting_aside_{false};  // aside, the robot waits for making_way_for_ to pass
    std::size_t making_way_for_{0};
    std::optional<Position> goal_left_;  // the planner's goal it drove to when it made way
    double waiting_since_s_{0.0};
    double teammate_distance_m_{0.0};     // to making_way_for_, at the last watchTeammate()
    double next_way_search_s_{0.0};       // makeWayFor() looks for a place aside again from then
    Position teammate_seen_m_{0.0, 0.0};  // where making_way_for_ was when it last moved
    double teammate_moved_s_{0.0};        // when that was
    double next_decision_s_{0.0};         // with decisions on the move: when the planner is asked again
    // Where the planner gave up since its last goal: the way back never leads to a place connected to them.
    std::vector<Position> give_up_places_;
};

}  // namespace nbv
