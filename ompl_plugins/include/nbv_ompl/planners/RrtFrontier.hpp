#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>

#include "nbv/exploration/GoalBlacklist.hpp"
#include "nbv_ompl/planners/CandidateGoals.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace nbv_ompl
{
/**
   @anchor gRrtFrontier
   @par Short description
   Sampling-based frontier detection: two RRT frontier detectors keep growing while the robot moves (update(),
   `iterations_per_update` iterations each per call; the episode calls it every control step). The global detector
   grows from the start over the whole map and is never reset; the local detector is re-rooted at the robot each
   time it finds a frontier. An edge that reaches unknown space yields a frontier point (its last free point before
   the unknown; the reference publishes the edge's end, often inside unknown space, which a planner through known
   space cannot reach) and is not added; an edge through an occupied cell is dropped. On each query the points are
   filtered (dropped when no frontier cell lies within `cluster_bandwidth` of them any more, when they lie in or
   within the robot's radius of an occupied cell, or see less than `min_info_gain` of unknown area), clustered by mean
   shift (`cluster_bandwidth`), and assigned: revenue = `info_multiplier` x information gain x (`hysteresis_gain` if
   within `hysteresis_radius` of the robot) - cost. The information gain is the unknown area within `info_radius`; the
   cost is the straight- line distance from the robot, as in the reference (cheap, and it lets the detectors' points be
   ranked without a path search for each). The goal is the cluster point nearest the winning cluster's centre; the
   solution path is the shortest route through known space (LatticeRoute) to the valid state within the goal's
   radius of that point nearest to it, else within that radius of any of the cluster's points. A cluster without a
   reachable view is passed over for the next best.
   @par External documentation
   H. Umari and S. Mukhopadhyay, Autonomous robotic exploration based on multiple rapidly-exploring randomized
   trees, IROS 2017 (hasauino/rrt_exploration). Defaults: local eta = the paper's epsilon 1.5 m, global eta 15 m
   (the reference's single-robot launch), info_radius 1 m, info_multiplier 3, hysteresis 2 within 3 m, bandwidth
   0.3 m.
*/
class RrtFrontier : public ExplorationPlanner
{
public:
    /// A planner over `si` that explores `map`; the map must be the one `si`'s validity checker uses.
    RrtFrontier(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map);
    ~RrtFrontier() override;

    /// One decision: filters, clusters and assigns the detected frontier points (growing the detectors more when
    /// there are none); the solution path runs from the start to the chosen point.
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    /// Forgets the last query's clusters, and, unless keep_between_queries is set, the detectors, their frontier
    /// points and the blacklist (clearDetectors()).
    void clear() override;
    /// The filtered frontier clusters of the last query: one vertex per cluster point (tag: cluster index), the
    /// start vertex the robot, the goal vertex the chosen point.
    void getPlannerData(ompl::base::PlannerData &data) const override;
    /// Grows both detectors by `iterations_per_update` iterations; the local one restarts at `robot_m`.
    void update(const nbv::Position &robot_m) override;
    /// Drops the frontier points near a goal navigation gave up on, and keeps new ones away from it (within
    /// `blacklist_radius`). Ours: the reference leaves failures to move_base's recovery behaviours.
    void reportFailedGoal(const nbv::Position &goal_m) override;
    /// Resets both detectors and forgets their frontier points, as at the start of an episode.
    void clearDetectors();

    ///@{
    /// Growth step of the global detector (m). The reference's single-robot launch: 15.
    void setGlobalEta(double eta_m);
    double getGlobalEta() const { return eta_global_m_; }
    ///@}
    ///@{
    /// Growth step of the local detector (m); the paper's epsilon, 1.5.
    void setLocalEta(double eta_m);
    double getLocalEta() const { return eta_local_m_; }
    ///@}
    ///@{
    /// Iterations each detector grows by per update() call.
    void setIterationsPerUpdate(unsigned int iterations);
    unsigned int getIterationsPerUpdate() const { return iterations_per_update_; }
    ///@}
    ///@{
    /// Detector iterations a query may add when it finds no frontier point, before it says exploration is complete.
    void setQueryIterations(unsigned int iterations);
    unsigned int getQueryIterations() const { return query_iterations_; }
    ///@}
    ///@{
    /// Radius (m) within which a point's information gain counts unknown area. The reference: 1.
    void setInfoRadius(double radius_m);
    double getInfoRadius() const { return info_radius_m_; }
    ///@}
    ///@{
    /// Weight of the information gain against the distance in the revenue. The reference: 3.
    void setInfoMultiplier(double multiplier);
    double getInfoMultiplier() const { return info_multiplier_; }
    ///@}
    ///@{
    /// Clusters within this distance (m) of the robot get the hysteresis gain. The reference: 3.
    void setHysteresisRadius(double radius_m);
    double getHysteresisRadius() const { return hysteresis_radius_m_; }
    ///@}
    ///@{
    /// Factor on the information gain of clusters near the robot. The reference: 2.
    void setHysteresisGain(double gain);
    double getHysteresisGain() const { return hysteresis_gain_; }
    ///@}
    ///@{
    /// Mean-shift bandwidth (m), also the distance within which a point must still see a frontier cell. 0.3.
    void setClusterBandwidth(double bandwidth_m);
    double getClusterBandwidth() const { return bandwidth_m_; }
    ///@}
    ///@{
    /// Clusters closer than this (m) to the robot are not assigned: the robot is there already. Ours, not the
    /// reference's (whose robot turns on the spot between goals); typical 0.5.
    void setMinGoalDistance(double distance_m);
    double getMinGoalDistance() const { return min_goal_distance_m_; }
    ///@}
    ///@{
    /// Radius (m) around a failed goal within which frontier points are dropped.
    void setBlacklistRadius(double radius_m);
    double getBlacklistRadius() const { return blacklist_.radius(); }
    ///@}
    ///@{
    /// Points that see less unknown area than this (m^2) within info_radius are dropped. Typical: 0.05.
    void setMinInfoGain(double area_m2);
    double getMinInfoGain() const { return min_info_gain_m2_; }
    ///@}

    ///@{
    /// When set (the default), a query whose detectors hold no point, or whose clusters have no reachable view,
    /// answers with the view of the nearest frontier that is not blacklisted, by a lattice route
    /// (ExplorationPlanner::answerByLatticeFallback), where the reference's robot would wait for its detectors.
    /// Cleared, the planner gives up there.
    void setLatticeFallback(bool fallback) { lattice_fallback_ = fallback; }
    bool getLatticeFallback() const { return lattice_fallback_; }
    ///@}

    /// Adds a detected frontier point (one per map cell). The detectors call it; so may a detector of the user's.
    void addFrontierPoint(const nbv::Position &point_m);
    /// The detected frontier points not yet filtered out.
    const std::vector<nbv::Position> &frontierPoints() const { return frontier_points_; }
    /// Unknown area (m^2) within info_radius of a point.
    double informationGain(const nbv::Position &point_m) const;
    /// Filters the frontier points in place (see the class description).
    void filterFrontierPoints();
    /// Mean-shift modes of the frontier points, each with its member points.
    struct Cluster
    {
        nbv::Position center_m{0.0, 0.0};   ///< the mode
        std::vector<nbv::Position> points;  ///< the frontier points that converged to it
    };
    /// The clusters of the current frontier points.
    std::vector<Cluster> clusterFrontierPoints() const;

private:
    /// @cond IMPLEMENTATION
    struct Detector;
    void grow(Detector &detector, unsigned int iterations, bool reset_on_frontier, const nbv::Position &robot_m);
    bool isStillFrontier(const nbv::Position &point_m) const;
    std::vector<std::pair<double, std::size_t>> rankClusters(const nbv::Position &robot_m) const;
    static nbv::Position pointNearestCenter(const Cluster &cluster);
    /// The cells of the cluster's points.
    std::vector<nbv::Index> cellsOf(const Cluster &cluster) const;
    /// The answer of a query without a point to go to: the lattice fallback, or a give-up with `reason`.
    ompl::base::PlannerStatus answerWithoutPoint(const std::string &reason,
                                                 const std::function<bool(const nbv::Position &)> &allowed,
                                                 const ompl::base::PlannerTerminationCondition &ptc);

    std::unique_ptr<Detector> global_;
    std::unique_ptr<Detector> local_;
    std::vector<nbv::Position> frontier_points_;
    std::vector<std::uint8_t> point_cells_;  // cells that hold a frontier point
    std::vector<Cluster> clusters_;
    // The last query's cluster points, tagged with their cluster.
    CandidateGoals candidates_;

    double eta_global_m_{15.0};
    double eta_local_m_{1.5};
    unsigned int iterations_per_update_{10};
    unsigned int query_iterations_{2000};
    double info_radius_m_{1.0};
    double info_multiplier_{3.0};
    double hysteresis_radius_m_{3.0};
    double hysteresis_gain_{2.0};
    double bandwidth_m_{0.3};
    double min_goal_distance_m_{0.5};
    nbv::GoalBlacklist blacklist_{0.5};
    double min_info_gain_m2_{0.05};
    double robot_radius_m_{0.2};
    bool lattice_fallback_{true};
    /// @endcond
};

}  // namespace nbv_ompl
