#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "nbv/exploration/FrontierClusters.hpp"
#include "nbv/exploration/GoalBlacklist.hpp"
#include "nbv/exploration/TravelLattice.hpp"
#include "nbv_ompl/planners/CandidateGoals.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace nbv_ompl
{
/**
   @anchor gTourNbv
   @par Short description
   A tour over every frontier cluster that sees the most unknown space soonest, the planner this project recommends
   for real use. The frontier is kept as clusters of at most `cluster_size` metres, updated only where the map
   changed since the last query (nbv::FrontierClusters); travel distances come from a coarse lattice of
   `lattice_cell` metres whose passability is kept the same way (nbv::TravelLattice). Each query weighs every
   reachable cluster by the unknown area beyond it (nbv::unknownAreaBeyond; a tenth of it for a cluster shorter
   than `min_cluster_size` or with less than `min_unknown_area` beyond it, which the tour then takes on its way)
   and orders the 24 nearest by a tour from the robot of low weighted latency (the sum over clusters of weight times
   arrival: the area under the curve of what is left unseen; nbv::lowLatencyTour with `restarts` rounds of iterated
   local search). A tour's cost is the lattice distance plus, for the first leg, `turn_cost` metres per radian the
   robot must turn from its heading. The tour being followed stays unless a new one is 10 % better, so that the
   robot is not swung between two halves of the map as it moves. The answer is the shortest route through known
   space (LatticeRoute) to a view of the tour's first cluster that has one; when none has, the route to the nearest
   frontier's view (`lattice fallback`): the planner never gives up while a frontier is within reach. Lattice
   distances between clusters are kept for 20 queries and capped by the way through the robot, so a query searches
   the lattice from the robot and from the few clusters that are new.
   @par External documentation
   B. Zhou, Y. Zhang, X. Chen, S. Shen, FUEL: Fast UAV Exploration using Incremental Frontier Structure and
   Hierarchical Planning, IEEE RA-L 2021 (frontier clusters kept incrementally, cut along their principal axis, and a
   global tour over them); C. Cao, H. Zhu, H. Choset, J. Zhang, TARE: A Hierarchical Framework for Efficiently
   Exploring Complex 3D Environments, RSS 2021 (a tour over the whole frontier, kept from one decision to the next).
   The weighted-latency order is this project's: docs/tour_nbv.md says why, and what is taken from each.
*/
class TourNbv : public ExplorationPlanner
{
public:
    /// A planner over `si` that explores `map`; the map must be the one `si`'s validity checker uses.
    TourNbv(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map);
    ~TourNbv() override;

    /// One decision: updates the clusters and the lattice where the map changed, orders the reachable clusters by
    /// a tour from the start and returns the route to a view of the first one that has one.
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    /// Forgets the last query; also the clusters, the lattice, the kept distances and the blacklist unless
    /// keep_between_queries is set.
    void clear() override;
    /// The clusters of the last tour, in its order: one vertex at each cluster's middle (tag: its place in the tour,
    /// from 1), the start vertex the robot, the goal vertex the chosen view.
    void getPlannerData(ompl::base::PlannerData &data) const override;
    void reportFailedGoal(const nbv::Position &goal_m) override;

    ///@{
    /// The largest extent (m) of a frontier cluster along x and y; a longer frontier is cut. Smaller clusters make a
    /// finer tour and more work. Typical: 2.
    void setClusterSize(double size_m);
    double getClusterSize() const { return cluster_size_m_; }
    ///@}
    ///@{
    /// A cluster shorter than this (m of frontier) weighs a tenth of its unknown area in the tour: it is visited on the
    /// way, or last. Typical: 0.3.
    void setMinClusterSize(double size_m);
    double getMinClusterSize() const { return min_cluster_size_m_; }
    ///@}
    ///@{
    /// A cluster with less unknown area than this (m^2) beyond it, within cluster_size of its middle
    /// (nbv::unknownAreaBeyond), weighs a tenth of it in the tour: visited on the way, or last. Typical: 1.
    void setMinUnknownArea(double area_m2);
    double getMinUnknownArea() const { return min_unknown_area_m2_; }
    ///@}
    ///@{
    /// The cell size (m) of the travel lattice, rounded to whole map cells. Coarser is cheaper and less exact.
    /// Typical: 0.25.
    void setLatticeCell(double size_m);
    double getLatticeCell() const { return lattice_cell_m_; }
    ///@}
    ///@{
    /// What one radian of turning from the robot's heading costs, in metres of travel: the robot's top speed over
    /// its top turn rate (0.3 m/s over 1 rad/s for the default robot). 0 ignores the heading. Only in spaces with a
    /// heading (SE2 and its kin).
    void setTurnCost(double metres_per_radian);
    double getTurnCost() const { return turn_cost_m_per_rad_; }
    ///@}
    ///@{
    /// Rounds of iterated local search (double-bridge kicks) after the tour's local moves. Typical: 10.
    void setRestarts(unsigned int restarts);
    unsigned int getRestarts() const { return restarts_; }
    ///@}
    ///@{
    /// A cluster whose view lies this close (m) to a goal navigation gave up on is skipped. Typical: 0.5.
    void setBlacklistRadius(double radius_m);
    double getBlacklistRadius() const { return blacklist_.radius(); }
    ///@}
    /// The goals navigation gave up on.
    const nbv::GoalBlacklist &blacklist() const { return blacklist_; }

private:
    /// @cond IMPLEMENTATION
    /// A cluster in the tour: where the lattice reaches it and how far it is from the start.
    struct TourStop
    {
        const nbv::FrontierCluster *cluster;
        std::size_t lattice_cell;
        double distance_m;
        double unknown_m2;  ///< the unknown area beyond it
        bool worthwhile;    ///< long enough, and with enough unknown area beyond it, for a detour of its own
    };
    void updateStructures();
    std::vector<TourStop> reachableStops(const nbv::Position &start_m);
    /// Leaves out the clusters nearer to a teammate's goal than to the robot (a team's split of the tour).
    void leaveTeammatesTheirPart(std::vector<TourStop> &stops) const;
    std::vector<std::size_t> followedOrder(const std::vector<TourStop> &stops) const;
    std::vector<std::size_t> chooseOrder(const std::vector<std::vector<double>> &cost,
                                         const std::vector<double> &weight, const std::vector<TourStop> &stops);
    std::optional<ompl::base::PlannerStatus> answerByTour(const std::vector<TourStop> &stops,
                                                          const nbv::Position &start_m,
                                                          const ompl::base::PlannerTerminationCondition &ptc);
    std::vector<std::vector<double>> tourCosts(const std::vector<TourStop> &stops, const nbv::Position &start_m);
    void keepDistancesFrom(const TourStop &from, const std::vector<TourStop> &stops);
    double turnCost(const TourStop &stop, const nbv::Position &start_m) const;
    void forgetOldDistances();
    void forgetClustersThatAreGone();
    double unknownAreaBeyond(const nbv::FrontierCluster &cluster);
    void forgetStructures();

    double cluster_size_m_{2.0};
    double min_cluster_size_m_{0.3};
    double min_unknown_area_m2_{1.0};
    double lattice_cell_m_{0.25};
    double turn_cost_m_per_rad_{0.3};
    unsigned int restarts_{10};
    nbv::GoalBlacklist blacklist_{0.5};

    std::unique_ptr<nbv::FrontierClusters> clusters_;
    std::unique_ptr<nbv::TravelLattice> lattice_;
    // Lattice distances (m) between two lattice cells (the smaller index in the high half), and the query that
    // measured them.
    struct KeptDistance
    {
        float distance_m;
        std::uint64_t query;
    };
    std::unordered_map<std::uint64_t, KeptDistance> kept_distances_;
    std::uint64_t queries_{0};
    // The clusters no route reached a view of, by id: skipped until the map changes them.
    std::unordered_set<std::uint32_t> viewless_;
    // The unknown area beyond each living cluster (nbv::unknownAreaBeyond), by id.
    std::unordered_map<std::uint32_t, double> unknown_area_m2_;
    // The middles of the clusters of the last tour, in its order: the order being followed.
    std::vector<nbv::Position> last_tour_m_;
    // The last tour's clusters (their middles), in its order, and the chosen view.
    CandidateGoals candidates_;
    /// @endcond
};

}  // namespace nbv_ompl
