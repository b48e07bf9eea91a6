#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
/// The goal of an exploration query: a state lies on a frontier when at least `min_cells` frontier cells of the map
/// (known-free cells with an unknown 4-neighbour) lie within `radius_m` of its position; a lone frontier cell is a
/// speck of sensing, not a place worth a trip. Valid states keep the robot's footprint in
/// known free space, so a radius a little larger than the footprint's (nbv::Footprint::frontierMargin() larger, by
/// default) marks the states at the edge of known space. Unknown cells alone do not make a frontier: the far side of a
/// wall stays unknown until it is seen from the other side, and no robot can see it from here.
///
/// The goal is a sampleable region, so OMPL's bidirectional and goal-sampling planners (RRTConnect, PRM, ...) can
/// plan to it: its samples are the valid states at the centres of the map cells that satisfy it, with a random
/// heading. They are listed the first time they are needed and again whenever the map has changed
/// (OccupancyMap::revision()); distanceGoal() is the distance to the nearest of them.
class FrontierGoal : public ompl::base::GoalSampleableRegion
{
public:
    /// A frontier goal over `map`: at least `min_cells` frontier cells within `radius_m` of the state's position.
    /// Without a radius: the footprint radius of the space's MapValidityChecker (the default robot's when it has
    /// another checker) plus nbv::Footprint::frontierMargin(). Throws std::invalid_argument for a radius that is not
    /// positive or no cell.
    FrontierGoal(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                 std::optional<double> radius_m = std::nullopt, unsigned int min_cells = 3);

    /// True when the state lies at a frontier.
    bool isSatisfied(const ompl::base::State *state) const override;
    /// Also gives the distance to the goal: 0 when satisfied, distanceGoal() otherwise.
    bool isSatisfied(const ompl::base::State *state, double *distance) const override;
    /// Distance (m) from the state's position to the nearest goal sample; 0 when the state satisfies the goal,
    /// infinity when no valid state does.
    double distanceGoal(const ompl::base::State *state) const override;
    /// A valid state at the centre of a cell that satisfies the goal, drawn uniformly, with a random heading.
    void sampleGoal(ompl::base::State *state) const override;
    /// The number of distinct samples (cells).
    unsigned int maxSampleCount() const override;

    /// The radius (m) within which frontier cells count.
    double radius() const { return radius_m_; }
    /// The number of frontier cells a goal state needs within the radius.
    unsigned int minCells() const { return min_cells_; }

private:
    const std::vector<nbv::Position> &samples() const;

    std::shared_ptr<const nbv::OccupancyMap> map_;
    double radius_m_;
    unsigned int min_cells_;
    StatePosition position_;
    mutable std::mutex samples_mutex_;
    mutable std::vector<nbv::Position> samples_;
    mutable std::optional<std::uint64_t> samples_revision_;
    mutable ompl::RNG rng_;
};

}  // namespace nbv_ompl
