#include "nbv_ompl/planners/TourNbv.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "nbv/exploration/TourOrder.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// The numeric parameters, each range written only here (see ParameterRange); what a value does is said with
/// its setter in the header.
constexpr ParameterRange<double> kClusterSizeParam{"cluster_size", 0.2, 0.1, 20.0};
constexpr ParameterRange<double> kMinClusterSizeParam{"min_cluster_size", 0.0, 0.05, 10.0};
constexpr ParameterRange<double> kMinUnknownAreaParam{"min_unknown_area", 0.0, 0.1, 100.0};
constexpr ParameterRange<double> kLatticeCellParam{"lattice_cell", 0.05, 0.05, 2.0};
constexpr ParameterRange<double> kTurnCostParam{"turn_cost", 0.0, 0.05, 10.0};
constexpr ParameterRange<unsigned int> kRestartsParam{"restarts", 0, 1, 1000};
constexpr ParameterRange<double> kBlacklistRadiusParam{"blacklist_radius", 0.0, 0.1, 10.0};

/// The clusters in a tour: the nearest ones by lattice distance.
constexpr std::size_t kMaxTourStops = 24;
/// The tour's kicks are drawn from one seed: the same map and start give the same tour, and two queries from nearly
/// the same place do not differ by the draw alone.
constexpr unsigned int kTourSeed = 20211;
/// The weight of a cluster that is not worth a detour of its own (too short, or too little unknown beyond it) is
/// this share of its unknown area: the tour takes it where it lies on the way, else last.
constexpr double kSmallClusterWeight = 0.1;
/// A tour solved afresh replaces the one being followed only when its weighted latency is lower by this share.
constexpr double kTourSwitchGain = 0.1;
/// Clusters tried along the tour, in its order, before the lattice fallback: each try is a route search.
constexpr std::size_t kClustersTried = 8;
/// The first leg's heading is read this far (m) along its lattice route.
constexpr double kHeadingLookahead_m = 1.0;
/// How far (m) from a changed cell the robot's standing test can change, with a host's validity checker.
constexpr double kHostCheckerReach_m = 0.5;

/// Distances between lattice cells are measured again after this many queries: the map has grown since.
constexpr std::uint64_t kDistanceLifetime = 20;

std::uint64_t pairKey(std::size_t a, std::size_t b)
{
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint64_t>(std::max(a, b));
}

double wrappedAngle(double angle_rad)
{
    return std::remainder(angle_rad, 2.0 * nbv::kPi);
}

}  // namespace

TourNbv::TourNbv(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map)
  : ExplorationPlanner(si, std::move(map), "tour_nbv"), candidates_(si)
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    declareParam(kClusterSizeParam, this, &TourNbv::setClusterSize, &TourNbv::getClusterSize);
    declareParam(kMinClusterSizeParam, this, &TourNbv::setMinClusterSize, &TourNbv::getMinClusterSize);
    declareParam(kMinUnknownAreaParam, this, &TourNbv::setMinUnknownArea, &TourNbv::getMinUnknownArea);
    declareParam(kLatticeCellParam, this, &TourNbv::setLatticeCell, &TourNbv::getLatticeCell);
    declareParam(kTurnCostParam, this, &TourNbv::setTurnCost, &TourNbv::getTurnCost);
    declareParam(kRestartsParam, this, &TourNbv::setRestarts, &TourNbv::getRestarts);
    declareParam(kBlacklistRadiusParam, this, &TourNbv::setBlacklistRadius, &TourNbv::getBlacklistRadius);
}

TourNbv::~TourNbv() = default;

void TourNbv::setClusterSize(double size_m)
{
    kClusterSizeParam.require(size_m);
    if (size_m != cluster_size_m_)
        forgetStructures();
    cluster_size_m_ = size_m;
}

void TourNbv::setMinClusterSize(double size_m)
{
    kMinClusterSizeParam.require(size_m);
    min_cluster_size_m_ = size_m;
}

void TourNbv::setMinUnknownArea(double area_m2)
{
    kMinUnknownAreaParam.require(area_m2);
    min_unknown_area_m2_ = area_m2;
}

void TourNbv::setLatticeCell(double size_m)
{
    kLatticeCellParam.require(size_m);
    if (size_m != lattice_cell_m_)
        forgetStructures();
    lattice_cell_m_ = size_m;
}

void TourNbv::setTurnCost(double metres_per_radian)
{
    kTurnCostParam.require(metres_per_radian);
    turn_cost_m_per_rad_ = metres_per_radian;
}

void TourNbv::setRestarts(unsigned int restarts)
{
    kRestartsParam.require(restarts);
    restarts_ = restarts;
}

void TourNbv::setBlacklistRadius(double radius_m)
{
    kBlacklistRadiusParam.require(radius_m);
    blacklist_.setRadius(radius_m);
}

void TourNbv::forgetStructures()
{
    clusters_.reset();
    lattice_.reset();
    kept_distances_.clear();
    viewless_.clear();
    unknown_area_m2_.clear();
    last_tour_m_.clear();
}

void TourNbv::clear()
{
    ExplorationPlanner::clear();
    candidates_.clear();
    if (!getKeepBetweenQueries())
    {
        forgetStructures();
        blacklist_.clear();
    }
}

void TourNbv::reportFailedGoal(const nbv::Position &goal_m)
{
    blacklist_.add(goal_m);
}

void TourNbv::updateStructures()
{
    if (!clusters_)
        clusters_ = std::make_unique<nbv::FrontierClusters>(cluster_size_m_);
    if (!lattice_)
        lattice_ = std::make_unique<nbv::TravelLattice>(lattice_cell_m_);
    clusters_->update(*map_);
    const auto *checker = dynamic_cast<const MapValidityChecker *>(si_->getStateValidityChecker().get());
    if (checker != nullptr)
    {
        lattice_->update(*map_, checker->robotRadius(),
                         [&](const nbv::Position &center_m) { return checker->footprint().isKnownFree(center_m); });
        return;
    }
    ob::State *probe = si_->allocState();
    lattice_->update(*map_, kHostCheckerReach_m,
                     [&](const nbv::Position &center_m)
                     {
                         statePosition_.set(probe, center_m);
                         return si_->isValid(probe);
                     });
    si_->freeState(probe);
}

std::vector<TourNbv::TourStop> TourNbv::reachableStops(const nbv::Position &start_m)
{
    // Where the lattice meets each cluster: its passable cell nearest to the cluster's middle, within the goal's
    // radius and a lattice cell (a view stands off the frontier by about the footprint).
    const double near_m = frontierGoal().radius() + lattice_->geometry().resolution();
    std::vector<TourStop> stops;
    std::vector<std::size_t> targets;
    for (const nbv::FrontierCluster &cluster : clusters_->clusters())
    {
        if (blacklist_.contains(cluster.middle_m) || viewless_.count(cluster.id) != 0)
            continue;
        if (const std::optional<std::size_t> cell = lattice_->passableCellNear(cluster.middle_m, near_m))
        {
            const double unknown_m2 = unknownAreaBeyond(cluster);
            const bool worthwhile =
                static_cast<double>(cluster.cells.size()) * map_->resolution() >= min_cluster_size_m_ &&
                unknown_m2 >= min_unknown_area_m2_;
            stops.push_back({&cluster, *cell, 0.0, unknown_m2, worthwhile});
            targets.push_back(*cell);
        }
    }
    lattice_->search(start_m, targets);
    for (TourStop &stop : stops)
        stop.distance_m = lattice_->distance(stop.lattice_cell);
    stops.erase(std::remove_if(stops.begin(), stops.end(),
                               [](const TourStop &stop) { return !std::isfinite(stop.distance_m); }),
                stops.end());
    leaveTeammatesTheirPart(stops);
    // The tour's search grows with the cube of its length: the worthwhile clusters nearest first, then the nearest of
    // the others, which the tour takes where they lie on its way.
    std::stable_sort(stops.begin(), stops.end(),
                     [](const TourStop &a, const TourStop &b)
                     { return a.worthwhile != b.worthwhile ? a.worthwhile : a.distance_m < b.distance_m; });
    if (stops.size() > kMaxTourStops)
        stops.resize(kMaxTourStops);
    return stops;
}

void TourNbv::leaveTeammatesTheirPart(std::vector<TourStop> &stops) const
{
    // A team splits the tour: a cluster nearer by path to a teammate's goal than to this robot is the teammate's
    // part, left out of this robot's tour while a worthwhile cluster of its own is left.
    std::vector<TourStop> own;
    for (const TourStop &stop : stops)
        if (!(teammatePathLength(stop.cluster->middle_m) < stop.distance_m))
            own.push_back(stop);
    if (std::any_of(own.begin(), own.end(), [](const TourStop &stop) { return stop.worthwhile; }))
        stops = std::move(own);
}

double TourNbv::turnCost(const TourStop &stop, const nbv::Position &start_m) const
{
    if (turn_cost_m_per_rad_ <= 0.0 || !statePosition_.hasYaw())
        return 0.0;
    const nbv::Position ahead = lattice_->pointAlongRouteTo(stop.lattice_cell, kHeadingLookahead_m);
    if ((ahead - start_m).squaredNorm() < 1e-12)
        return 0.0;
    const double heading = std::atan2(ahead.y() - start_m.y(), ahead.x() - start_m.x());
    return turn_cost_m_per_rad_ * std::abs(wrappedAngle(heading - statePosition_.yaw(startState())));
}

void TourNbv::keepDistancesFrom(const TourStop &from, const std::vector<TourStop> &stops)
{
    std::vector<std::size_t> targets;
    for (const TourStop &stop : stops)
        if (kept_distances_.count(pairKey(from.lattice_cell, stop.lattice_cell)) == 0)
            targets.push_back(stop.lattice_cell);
    if (targets.empty())
        return;
    lattice_->search(lattice_->geometry().centerOf(lattice_->geometry().indexOfLinear(from.lattice_cell)), targets);
    for (const std::size_t target : targets)
        kept_distances_.emplace(pairKey(from.lattice_cell, target), KeptDistance{lattice_->distance(target), queries_});
}

std::vector<std::vector<double>> TourNbv::tourCosts(const std::vector<TourStop> &stops, const nbv::Position &start_m)
{
    // Node 0 is the start; node k the k-th stop. The first legs, and their turns, come from the start's search.
    const std::size_t n = stops.size() + 1;
    std::vector<std::vector<double>> cost(n, std::vector<double>(n, 0.0));
    for (std::size_t k = 0; k < stops.size(); ++k)
        // A cluster a teammate heads for counts as further away: the tour leaves it to the teammate, or for later.
        cost[0][k + 1] = stops[k].distance_m + turnCost(stops[k], start_m) + teammateDetour(stops[k].cluster->middle_m);
    // A search from a stop measures its distances to every other: the stops missing the most go first, so that a
    // new cluster costs one search, not one from each of the others.
    std::vector<std::pair<std::size_t, const TourStop *>> missing;
    for (const TourStop &from : stops)
    {
        std::size_t count = 0;
        for (const TourStop &to : stops)
            count += kept_distances_.count(pairKey(from.lattice_cell, to.lattice_cell)) == 0 ? 1 : 0;
        if (count > 0)
            missing.emplace_back(count, &from);
    }
    std::stable_sort(missing.begin(), missing.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
    for (const auto &[count, from] : missing)
        keepDistancesFrom(*from, stops);
    // A kept distance may be older than what the map now knows: the way through the start caps it.
    for (std::size_t i = 0; i < stops.size(); ++i)
        for (std::size_t j = i + 1; j < stops.size(); ++j)
        {
            const double kept = kept_distances_.at(pairKey(stops[i].lattice_cell, stops[j].lattice_cell)).distance_m;
            const double through_start = stops[i].distance_m + stops[j].distance_m;
            cost[i + 1][j + 1] = cost[j + 1][i + 1] = std::min(kept, through_start);
        }
    return cost;
}

double TourNbv::unknownAreaBeyond(const nbv::FrontierCluster &cluster)
{
    const auto kept = unknown_area_m2_.find(cluster.id);
    if (kept != unknown_area_m2_.end())
        return kept->second;
    const double area_m2 = nbv::unknownAreaBeyond(*map_, cluster, cluster_size_m_);
    unknown_area_m2_.emplace(cluster.id, area_m2);
    return area_m2;
}

void TourNbv::forgetClustersThatAreGone()
{
    std::unordered_set<std::uint32_t> viewless;
    std::unordered_map<std::uint32_t, double> unknown_area_m2;
    for (const nbv::FrontierCluster &cluster : clusters_->clusters())
    {
        if (viewless_.count(cluster.id) != 0)
            viewless.insert(cluster.id);
        if (const auto kept = unknown_area_m2_.find(cluster.id); kept != unknown_area_m2_.end())
            unknown_area_m2.insert(*kept);
    }
    viewless_ = std::move(viewless);
    unknown_area_m2_ = std::move(unknown_area_m2);
}

void TourNbv::forgetOldDistances()
{
    for (auto kept = kept_distances_.begin(); kept != kept_distances_.end();)
        kept = queries_ - kept->second.query > kDistanceLifetime ? kept_distances_.erase(kept) : std::next(kept);
}

ob::PlannerStatus TourNbv::solve(const ob::PlannerTerminationCondition &ptc)
{
    if (const std::optional<ob::PlannerStatus> answered = beginQuery())
        return *answered;
    candidates_.clear();
    const nbv::Position start = statePosition_.position(startState());
    updateStructures();

    ++queries_;
    forgetOldDistances();
    forgetClustersThatAreGone();
    const std::vector<TourStop> stops = reachableStops(start);
    if (!stops.empty())
        if (const std::optional<ob::PlannerStatus> answer = answerByTour(stops, start, ptc))
            return *answer;
    return answerByLatticeFallback(
        "no frontier cluster on the tour has a reachable view",
        [&](const nbv::Position &view_m) { return !blacklist_.contains(view_m); }, ptc);
}

std::vector<std::size_t> TourNbv::followedOrder(const std::vector<TourStop> &stops) const
{
    // Each cluster of the last tour, in its order, is matched to the nearest stop within a cluster's size of its
    // middle (clusters are cut anew as the map changes); stops that match none follow.
    std::vector<std::size_t> order{0};
    std::vector<bool> taken(stops.size(), false);
    for (const nbv::Position &middle_m : last_tour_m_)
    {
        std::size_t best = stops.size();
        double best_distance = cluster_size_m_;
        for (std::size_t k = 0; k < stops.size(); ++k)
        {
            const double distance = (stops[k].cluster->middle_m - middle_m).norm();
            if (!taken[k] && distance <= best_distance)
            {
                best = k;
                best_distance = distance;
            }
        }
        if (best < stops.size())
        {
            taken[best] = true;
            order.push_back(best + 1);
        }
    }
    for (std::size_t k = 0; k < stops.size(); ++k)
        if (!taken[k])
            order.push_back(k + 1);
    return order;
}

std::vector<std::size_t> TourNbv::chooseOrder(const std::vector<std::vector<double>> &cost,
                                              const std::vector<double> &weight, const std::vector<TourStop> &stops)
{
    std::vector<std::size_t> order = nbv::lowLatencyTour(cost, weight, restarts_, kTourSeed);
    if (!last_tour_m_.empty())
    {
        // The order being followed, improved by local moves, stays unless the new one sees the unknown clearly sooner:
        // a tour solved afresh from each place the robot passes would swing it between two halves of the map.
        const std::vector<std::size_t> followed = nbv::lowLatencyTour(cost, weight, 0, kTourSeed, followedOrder(stops));
        if (nbv::weightedLatency(cost, weight, order) >
            (1.0 - kTourSwitchGain) * nbv::weightedLatency(cost, weight, followed))
            order = followed;
    }
    last_tour_m_.clear();
    for (std::size_t k = 1; k < order.size(); ++k)
        last_tour_m_.push_back(stops[order[k] - 1].cluster->middle_m);
    return order;
}

std::optional<ob::PlannerStatus> TourNbv::answerByTour(const std::vector<TourStop> &stops, const nbv::Position &start_m,
                                                       const ob::PlannerTerminationCondition &ptc)
{
    // Node 0 is the start, which reveals nothing more.
    std::vector<double> weight{0.0};
    for (const TourStop &stop : stops)
        weight.push_back(stop.worthwhile ? stop.unknown_m2 : kSmallClusterWeight * stop.unknown_m2);
    const std::vector<std::vector<double>> cost = tourCosts(stops, start_m);
    const std::vector<std::size_t> order = chooseOrder(cost, weight, stops);
    candidates_.clear();
    for (std::size_t k = 1; k < order.size(); ++k)
        candidates_.add(stops[order[k] - 1].cluster->middle_m, start_m, static_cast<int>(k));
    reportProgress(0.0, static_cast<unsigned int>(clusters_->clusters().size()), stops.size());

    const auto notBlacklisted = [&](const nbv::Position &view_m) { return !blacklist_.contains(view_m); };
    for (std::size_t k = 1; k < order.size() && k <= kClustersTried; ++k)
    {
        const nbv::FrontierCluster &cluster = *stops[order[k] - 1].cluster;
        std::optional<og::PathGeometric> route = routeToView(cluster.cells, cluster.middle_m, notBlacklisted, ptc);
        if (routeStopped())
            return ob::PlannerStatus(ob::PlannerStatus::TIMEOUT);
        if (!route)
        {
            viewless_.insert(cluster.id);  // until the map changes around it, and it with its id
            continue;
        }
        const ob::State *view = route->getState(route->getStateCount() - 1);
        candidates_.choose(candidates_.add(statePosition_.position(view), start_m, 0));
        const double frontier_m = static_cast<double>(cluster.cells.size()) * map_->resolution();
        reportProgress(frontier_m, static_cast<unsigned int>(clusters_->clusters().size()), stops.size());
        return publish(*route, frontier_m);
    }
    return std::nullopt;
}

void TourNbv::getPlannerData(ob::PlannerData &data) const
{
    ExplorationPlanner::getPlannerData(data);
    candidates_.exportTo(data, pdef_);
}

}  // namespace nbv_ompl
