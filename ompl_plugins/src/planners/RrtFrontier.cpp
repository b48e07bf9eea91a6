#include "nbv_ompl/planners/RrtFrontier.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "nbv/common/GridDisk.hpp"
#include "nbv/common/RayTraversal.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// The numeric parameters, each range written only here (see ParameterRange); what a value does is said with
/// its setter in the header.
constexpr ParameterRange<double> kEtaGlobalParam{"eta_global", 0.1, 0.5, 100.0};
constexpr ParameterRange<double> kEtaLocalParam{"eta_local", 0.1, 0.1, 100.0};
constexpr ParameterRange<unsigned int> kIterationsPerUpdateParam{"iterations_per_update", 0, 1, 10000};
constexpr ParameterRange<unsigned int> kQueryIterationsParam{"query_iterations", 0, 100, 1000000};
constexpr ParameterRange<double> kInfoRadiusParam{"info_radius", 0.1, 0.1, 10.0};
constexpr ParameterRange<double> kInfoMultiplierParam{"info_multiplier", 0.0, 0.5, 100.0};
constexpr ParameterRange<double> kHysteresisRadiusParam{"hysteresis_radius", 0.0, 0.5, 100.0};
constexpr ParameterRange<double> kHysteresisGainParam{"hysteresis_gain", 1.0, 0.5, 100.0};
constexpr ParameterRange<double> kClusterBandwidthParam{"cluster_bandwidth", 0.05, 0.05, 10.0};
constexpr ParameterRange<double> kMinGoalDistanceParam{"min_goal_distance", 0.0, 0.05, 10.0};
constexpr ParameterRange<double> kBlacklistRadiusParam{"blacklist_radius", 0.0, 0.1, 10.0};
constexpr ParameterRange<double> kMinInfoGainParam{"min_info_gain", 0.0, 0.05, 100.0};

enum class Edge
{
    Free,
    Unknown,
    Occupied
};

/// Walks the map's cells from `from_m` to `to_m` (Umari's ObstacleFree): the first unknown cell makes the edge a
/// frontier edge, the first occupied (or off-map) cell a blocked one. `last_free_m` gets the centre of the last free
/// cell before the one that decided.
Edge classifyEdge(const nbv::OccupancyMap &map, const nbv::Position &from_m, const nbv::Position &to_m,
                  nbv::Position &last_free_m)
{
    const nbv::GridGeometry &grid = map.geometry();
    Edge edge = Edge::Free;
    last_free_m = from_m;
    nbv::traverseRay(grid, from_m, to_m,
                     [&](const nbv::Index &cell)
                     {
                         const nbv::CellState state = map.state(cell);
                         if (!grid.contains(cell) || state == nbv::CellState::Occupied)
                             edge = Edge::Occupied;
                         else if (state == nbv::CellState::Unknown)
                             edge = Edge::Unknown;
                         else
                         {
                             last_free_m = grid.centerOf(cell);
                             return true;
                         }
                         return false;
                     });
    return edge;
}

}  // namespace

/// One RRT frontier detector: a tree of positions.
struct RrtFrontier::Detector
{
    static constexpr std::size_t kQuery = std::numeric_limits<std::size_t>::max();

    double eta_m;
    std::vector<nbv::Position> nodes;
    nbv::Position query_m{0.0, 0.0};
    ompl::NearestNeighborsGNATNoThreadSafety<std::size_t> nn;

    Detector(double eta, const nbv::Position &root) : eta_m(eta)
    {
        nn.setDistanceFunction([this](std::size_t a, std::size_t b) { return (position(a) - position(b)).norm(); });
        reset(root);
    }
    const nbv::Position &position(std::size_t node) const { return node == kQuery ? query_m : nodes[node]; }
    void reset(const nbv::Position &root)
    {
        nn.clear();
        nodes.assign(1, root);
        nn.add(0);
    }
    std::size_t nearest(const nbv::Position &point_m)
    {
        query_m = point_m;
        return nn.nearest(kQuery);
    }
    void add(const nbv::Position &point_m)
    {
        nodes.push_back(point_m);
        nn.add(nodes.size() - 1);
    }
};

RrtFrontier::RrtFrontier(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationPlanner(si, std::move(map), "rrt_frontier"), candidates_(si)
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    if (const auto *checker = dynamic_cast<const MapValidityChecker *>(si->getStateValidityChecker().get()))
        robot_radius_m_ = checker->robotRadius();
    declareParam(kEtaGlobalParam, this, &RrtFrontier::setGlobalEta, &RrtFrontier::getGlobalEta);
    declareParam(kEtaLocalParam, this, &RrtFrontier::setLocalEta, &RrtFrontier::getLocalEta);
    declareParam(kIterationsPerUpdateParam, this, &RrtFrontier::setIterationsPerUpdate,
                 &RrtFrontier::getIterationsPerUpdate);
    declareParam(kQueryIterationsParam, this, &RrtFrontier::setQueryIterations, &RrtFrontier::getQueryIterations);
    declareParam(kInfoRadiusParam, this, &RrtFrontier::setInfoRadius, &RrtFrontier::getInfoRadius);
    declareParam(kInfoMultiplierParam, this, &RrtFrontier::setInfoMultiplier, &RrtFrontier::getInfoMultiplier);
    declareParam(kHysteresisRadiusParam, this, &RrtFrontier::setHysteresisRadius, &RrtFrontier::getHysteresisRadius);
    declareParam(kHysteresisGainParam, this, &RrtFrontier::setHysteresisGain, &RrtFrontier::getHysteresisGain);
    declareParam(kClusterBandwidthParam, this, &RrtFrontier::setClusterBandwidth, &RrtFrontier::getClusterBandwidth);
    declareParam(kMinGoalDistanceParam, this, &RrtFrontier::setMinGoalDistance, &RrtFrontier::getMinGoalDistance);
    declareParam(kBlacklistRadiusParam, this, &RrtFrontier::setBlacklistRadius, &RrtFrontier::getBlacklistRadius);
    declareParam(kMinInfoGainParam, this, &RrtFrontier::setMinInfoGain, &RrtFrontier::getMinInfoGain);
    Planner::declareParam<bool>("lattice_fallback", this, &RrtFrontier::setLatticeFallback,
                                &RrtFrontier::getLatticeFallback, "0,1");
}

RrtFrontier::~RrtFrontier() = default;

void RrtFrontier::setGlobalEta(double eta_m)
{
    kEtaGlobalParam.require(eta_m);
    eta_global_m_ = eta_m;
}

void RrtFrontier::setLocalEta(double eta_m)
{
    kEtaLocalParam.require(eta_m);
    eta_local_m_ = eta_m;
}

void RrtFrontier::setIterationsPerUpdate(unsigned int iterations)
{
    kIterationsPerUpdateParam.require(iterations);
    iterations_per_update_ = iterations;
}

void RrtFrontier::setQueryIterations(unsigned int iterations)
{
    kQueryIterationsParam.require(iterations);
    query_iterations_ = iterations;
}

void RrtFrontier::setInfoRadius(double radius_m)
{
    kInfoRadiusParam.require(radius_m);
    info_radius_m_ = radius_m;
}

void RrtFrontier::setInfoMultiplier(double multiplier)
{
    kInfoMultiplierParam.require(multiplier);
    info_multiplier_ = multiplier;
}

void RrtFrontier::setHysteresisRadius(double radius_m)
{
    kHysteresisRadiusParam.require(radius_m);
    hysteresis_radius_m_ = radius_m;
}

void RrtFrontier::setHysteresisGain(double gain)
{
    kHysteresisGainParam.require(gain);
    hysteresis_gain_ = gain;
}

void RrtFrontier::setClusterBandwidth(double bandwidth_m)
{
    kClusterBandwidthParam.require(bandwidth_m);
    bandwidth_m_ = bandwidth_m;
}

void RrtFrontier::setMinGoalDistance(double distance_m)
{
    kMinGoalDistanceParam.require(distance_m);
    min_goal_distance_m_ = distance_m;
}

void RrtFrontier::setMinInfoGain(double area_m2)
{
    kMinInfoGainParam.require(area_m2);
    min_info_gain_m2_ = area_m2;
}

void RrtFrontier::clear()
{
    ExplorationPlanner::clear();
    clusters_.clear();
    candidates_.clear();
    if (!getKeepBetweenQueries())
    {
        clearDetectors();
        blacklist_.clear();
    }
}

void RrtFrontier::clearDetectors()
{
    global_.reset();
    local_.reset();
    frontier_points_.clear();
    point_cells_.clear();
}

void RrtFrontier::update(const nbv::Position &robot_m)
{
    if (!global_)
    {
        global_ = std::make_unique<Detector>(eta_global_m_, robot_m);
        local_ = std::make_unique<Detector>(eta_local_m_, robot_m);
    }
    grow(*global_, iterations_per_update_, false, robot_m);
    grow(*local_, iterations_per_update_, true, robot_m);
}

void RrtFrontier::grow(Detector &detector, unsigned int iterations, bool reset_on_frontier,
                       const nbv::Position &robot_m)
{
    const nbv::GridGeometry &grid = map_->geometry();
    for (unsigned int i = 0; i < iterations; ++i)
    {
        const nbv::Position sample(rng_.uniformReal(grid.minCorner().x(), grid.maxCorner().x()),
                                   rng_.uniformReal(grid.minCorner().y(), grid.maxCorner().y()));
        const nbv::Position near = detector.position(detector.nearest(sample));
        const double distance = (sample - near).norm();
        if (distance < 1e-9)
            continue;
        const nbv::Position target = near + std::min(distance, detector.eta_m) / distance * (sample - near);
        nbv::Position last_free;
        const Edge edge = classifyEdge(*map_, near, target, last_free);
        if (edge == Edge::Free)
            detector.add(target);
        else if (edge == Edge::Unknown)
        {
            addFrontierPoint(last_free);
            if (reset_on_frontier)
                detector.reset(robot_m);  // the local detector starts again from the robot
        }
    }
}

double RrtFrontier::informationGain(const nbv::Position &point_m) const
{
    const nbv::GridGeometry &grid = map_->geometry();
    std::size_t unknown = 0;
    nbv::forEachCellInDisk(grid, point_m, info_radius_m_,
                           [&](const nbv::Index &cell)
                           {
                               unknown += grid.contains(cell) && map_->state(cell) == nbv::CellState::Unknown ? 1 : 0;
                               return true;
                           });
    return static_cast<double>(unknown) * grid.cellArea();
}

void RrtFrontier::setBlacklistRadius(double radius_m)
{
    kBlacklistRadiusParam.require(radius_m);
    blacklist_.setRadius(radius_m);
}

void RrtFrontier::reportFailedGoal(const nbv::Position &goal_m)
{
    blacklist_.add(goal_m);
    filterFrontierPoints();
}

bool RrtFrontier::isStillFrontier(const nbv::Position &point_m) const
{
    if (blacklist_.contains(point_m))
        return false;
    if (map_->stateAt(point_m) != nbv::CellState::Free || informationGain(point_m) < min_info_gain_m2_)
        return false;
    // Still at the edge of known space: a frontier cell within the cluster bandwidth. Unknown area alone is not
    // enough: the far side of a wall stays unknown long after its near side has been seen.
    const bool near_frontier = !nbv::forEachCellInDisk(map_->geometry(), point_m, bandwidth_m_,
                                                       [&](const nbv::Index &cell) { return !map_->isFrontier(cell); });
    if (!near_frontier)
        return false;
    // Within the robot's radius of an obstacle the point cannot be reached (the reference's inflated-costmap test).
    return nbv::forEachCellInDisk(map_->geometry(), point_m, robot_radius_m_,
                                  [&](const nbv::Index &cell)
                                  { return map_->state(cell) != nbv::CellState::Occupied; });
}

void RrtFrontier::addFrontierPoint(const nbv::Position &point_m)
{
    // One point per map cell: the detectors meet the same frontier again and again.
    const nbv::GridGeometry &grid = map_->geometry();
    const nbv::Index cell = grid.indexOf(point_m);
    if (!grid.contains(cell))
        return;
    if (point_cells_.size() != grid.cellCount())
        point_cells_.assign(grid.cellCount(), 0);
    if (point_cells_[grid.linear(cell)])
        return;
    point_cells_[grid.linear(cell)] = 1;
    frontier_points_.push_back(point_m);
}

void RrtFrontier::filterFrontierPoints()
{
    std::vector<nbv::Position> kept;
    for (const nbv::Position &point : frontier_points_)
    {
        if (isStillFrontier(point))
            kept.push_back(point);
        else
            point_cells_[map_->geometry().linear(map_->geometry().indexOf(point))] = 0;
    }
    frontier_points_ = std::move(kept);
}

std::vector<RrtFrontier::Cluster> RrtFrontier::clusterFrontierPoints() const
{
    // Mean shift with a flat kernel: every point climbs to the mean of its neighbours within the bandwidth.
    std::vector<Cluster> clusters;
    for (const nbv::Position &point : frontier_points_)
    {
        nbv::Position mode = point;
        for (int step = 0; step < 100; ++step)
        {
            nbv::Position sum(0.0, 0.0);
            int count = 0;
            for (const nbv::Position &other : frontier_points_)
                if ((other - mode).norm() <= bandwidth_m_)
                {
                    sum += other;
                    ++count;
                }
            const nbv::Position mean = sum / count;
            const bool converged = (mean - mode).norm() < 1e-4;
            mode = mean;
            if (converged)
                break;
        }
        // Modes closer than half the bandwidth are one cluster.
        auto cluster = std::find_if(clusters.begin(), clusters.end(),
                                    [&](const Cluster &c) { return (c.center_m - mode).norm() < 0.5 * bandwidth_m_; });
        if (cluster == clusters.end())
            clusters.push_back(Cluster{mode, {point}});
        else
            cluster->points.push_back(point);
    }
    return clusters;
}

ob::PlannerStatus RrtFrontier::solve(const ob::PlannerTerminationCondition &ptc)
{
    if (const std::optional<ob::PlannerStatus> answered = beginQuery())
        return *answered;
    clusters_.clear();
    candidates_.clear();
    const nbv::Position robot = statePosition_.position(startState());
    if (!global_)
        update(robot);
    filterFrontierPoints();
    // No point left: let the detectors search for up to query_iterations more.
    for (unsigned int grown = 0; frontier_points_.empty() && grown < query_iterations_ && !ptc;
         grown += std::max(1u, iterations_per_update_))
    {
        update(robot);
        filterFrontierPoints();
    }
    const auto notBlacklisted = [&](const nbv::Position &view_m) { return !blacklist_.contains(view_m); };
    if (frontier_points_.empty())
    {
        if (ptc)
            return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
        return answerWithoutPoint(
            "the detectors found no frontier point in " + std::to_string(query_iterations_) + " iterations",
            notBlacklisted, ptc);
    }

    clusters_ = clusterFrontierPoints();
    const std::vector<std::pair<double, std::size_t>> ranked = rankClusters(robot);
    for (std::size_t i = 0; i < clusters_.size(); ++i)
        for (const nbv::Position &point : clusters_[i].points)
            candidates_.add(point, robot, static_cast<int>(i));
    if (ranked.empty())
        return answerWithoutView("every frontier cluster lies under the robot");

    // The route through known space to a view of the best cluster that has one: of the point nearest its centre,
    // the reference's goal, else of any of its points (the point nearest the centre may lie where the laser saw
    // through a gap the robot cannot pass, while others lie at the gap).
    for (const auto &[revenue, cluster] : ranked)
    {
        const nbv::Position point = pointNearestCenter(clusters_[cluster]);
        std::optional<og::PathGeometric> route = routeToView(cellsOf(clusters_[cluster]), point, notBlacklisted, ptc);
        if (routeStopped())
            return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
        if (!route)
            continue;
        const ob::State *view = route->getState(route->getStateCount() - 1);
        candidates_.choose(candidates_.add(statePosition_.position(view), robot, static_cast<int>(cluster)));
        reportProgress(revenue, 0, frontier_points_.size());
        return publish(*route, revenue);
    }
    return answerWithoutPoint("no view of a frontier point can be reached on the lattice of cell centres",
                              notBlacklisted, ptc);
}

ob::PlannerStatus RrtFrontier::answerWithoutPoint(const std::string &reason,
                                                  const std::function<bool(const nbv::Position &)> &allowed,
                                                  const ob::PlannerTerminationCondition &ptc)
{
    // The reference's robot waits while its detectors grow; here it drives to the nearest frontier meanwhile.
    if (!lattice_fallback_)
        return answerWithoutView(reason);
    return answerByLatticeFallback(reason, allowed, ptc);
}

std::vector<std::pair<double, std::size_t>> RrtFrontier::rankClusters(const nbv::Position &robot_m) const
{
    // The reference's assigner: revenue = info_multiplier x gain x hysteresis - distance, best first; in a
    // coordinated team the gain less the share a teammate at its goal would see too.
    std::vector<std::pair<double, std::size_t>> ranked;
    for (std::size_t i = 0; i < clusters_.size(); ++i)
    {
        const double distance = (clusters_[i].center_m - robot_m).norm();
        if (distance < min_goal_distance_m_)
            continue;  // the robot stands there already: going there shows nothing new
        const double hysteresis = distance <= hysteresis_radius_m_ ? hysteresis_gain_ : 1.0;
        const double gain = informationGain(clusters_[i].center_m) * (1.0 - teammateOverlap(clusters_[i].center_m));
        ranked.emplace_back(info_multiplier_ * gain * hysteresis - distance, i);
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
    return ranked;
}

std::vector<nbv::Index> RrtFrontier::cellsOf(const Cluster &cluster) const
{
    std::vector<nbv::Index> cells;
    cells.reserve(cluster.points.size());
    for (const nbv::Position &point : cluster.points)
        cells.push_back(map_->geometry().indexOf(point));
    return cells;
}

nbv::Position RrtFrontier::pointNearestCenter(const Cluster &cluster)
{
    return *std::min_element(cluster.points.begin(), cluster.points.end(),
                             [&](const nbv::Position &a, const nbv::Position &b)
                             { return (a - cluster.center_m).norm() < (b - cluster.center_m).norm(); });
}

void RrtFrontier::getPlannerData(ob::PlannerData &data) const
{
    ExplorationPlanner::getPlannerData(data);
    candidates_.exportTo(data, pdef_);
}

}  // namespace nbv_ompl
