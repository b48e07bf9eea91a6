#include "nbv_ompl/base/FrontierGoal.hpp"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "nbv/common/Footprint.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/common/RobotModel.hpp"
#include "nbv/exploration/FrontierReachability.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
double defaultRadius(const ob::SpaceInformation &si)
{
    const auto *checker = dynamic_cast<const MapValidityChecker *>(si.getStateValidityChecker().get());
    const double footprint_m = checker != nullptr ? checker->robotRadius() : nbv::RobotConfig{}.radius_m;
    return footprint_m + nbv::Footprint::frontierMargin();
}

}  // namespace

FrontierGoal::FrontierGoal(const ob::SpaceInformationPtr &si, std::shared_ptr<const nbv::OccupancyMap> map,
                           std::optional<double> radius_m, unsigned int min_cells)
  : ob::GoalSampleableRegion(si)
  , map_(std::move(map))
  , radius_m_(radius_m.value_or(defaultRadius(*si)))
  , min_cells_(min_cells)
  , position_(si->getStateSpace())
{
    if (!(radius_m_ > 0.0))
        throw std::invalid_argument("frontier goal radius must be positive, got " + std::to_string(radius_m_));
    if (min_cells == 0)
        throw std::invalid_argument("frontier goal needs at least one frontier cell");
    setThreshold(0.0);
}

bool FrontierGoal::isSatisfied(const ob::State *state) const
{
    unsigned int found = 0;
    nbv::forEachCellInDisk(map_->geometry(), position_.position(state), radius_m_,
                           [&](const nbv::Index &cell)
                           {
                               found += map_->isFrontier(cell) ? 1 : 0;
                               return found < min_cells_;
                           });
    return found >= min_cells_;
}

bool FrontierGoal::isSatisfied(const ob::State *state, double *distance) const
{
    const bool satisfied = isSatisfied(state);
    if (distance != nullptr)
        *distance = satisfied ? 0.0 : distanceGoal(state);
    return satisfied;
}

double FrontierGoal::distanceGoal(const ob::State *state) const
{
    if (isSatisfied(state))
        return 0.0;
    const nbv::Position position = position_.position(state);
    double nearest_squared = std::numeric_limits<double>::infinity();
    for (const nbv::Position &sample : samples())
        nearest_squared = std::min(nearest_squared, (sample - position).squaredNorm());
    return std::sqrt(nearest_squared);
}

void FrontierGoal::sampleGoal(ob::State *state) const
{
    const std::vector<nbv::Position> &candidates = samples();
    if (candidates.empty())
        throw std::logic_error("FrontierGoal::sampleGoal: no valid state lies at a frontier (check maxSampleCount)");
    const auto index = static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(candidates.size()) - 1));
    position_.set(state, candidates[index], rng_.uniformReal(-nbv::kPi, nbv::kPi));
}

unsigned int FrontierGoal::maxSampleCount() const
{
    return static_cast<unsigned int>(samples().size());
}

const std::vector<nbv::Position> &FrontierGoal::samples() const
{
    std::lock_guard<std::mutex> lock(samples_mutex_);
    if (samples_revision_ == map_->revision())
        return samples_;
    // Cells with enough frontier cells near their centre, kept when a state there is valid and satisfies the goal.
    const nbv::GridGeometry &grid = map_->geometry();
    const std::vector<std::uint16_t> near_frontier = nbv::frontierCellsWithin(*map_, radius_m_);
    ob::State *probe = si_->allocState();
    samples_.clear();
    for (std::size_t cell = 0; cell < near_frontier.size(); ++cell)
    {
        if (near_frontier[cell] < min_cells_)
            continue;
        const nbv::Position center = grid.centerOf(grid.indexOfLinear(cell));
        position_.set(probe, center);
        if (si_->satisfiesBounds(probe) && isSatisfied(probe) && si_->isValid(probe))
            samples_.push_back(center);
    }
    si_->freeState(probe);
    samples_revision_ = map_->revision();
    return samples_;
}

}  // namespace nbv_ompl
