#pragma once

#include <memory>
#include <optional>

#include <ompl/base/Goal.h>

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
class FrontierGoal : public ompl::base::Goal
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
    /// Also reports the distance from the position to the nearest frontier cell within the radius (the radius
    /// when there is none).
    bool isSatisfied(const ompl::base::State *state, double *distance) const override;
    /// The radius (m) within which frontier cells count.
    double radius() const { return radius_m_; }
    /// The number of frontier cells a goal state needs within the radius.
    unsigned int minCells() const { return min_cells_; }

private:
    std::shared_ptr<const nbv::OccupancyMap> map_;
    double radius_m_;
    unsigned int min_cells_;
    StatePosition position_;
};

}  // namespace nbv_ompl
