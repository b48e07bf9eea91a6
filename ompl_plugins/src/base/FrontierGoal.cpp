#include "nbv_ompl/base/FrontierGoal.hpp"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nbv/common/Footprint.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/common/RobotModel.hpp"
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
  : ob::Goal(si)
  , map_(std::move(map))
  , radius_m_(radius_m.value_or(defaultRadius(*si)))
  , min_cells_(min_cells)
  , position_(si->getStateSpace())
{
    if (!(radius_m_ > 0.0))
        throw std::invalid_argument("frontier goal radius must be positive, got " + std::to_string(radius_m_));
    if (min_cells == 0)
        throw std::invalid_argument("frontier goal needs at least one frontier cell");
}

bool FrontierGoal::isSatisfied(const ob::State *state) const
{
    return isSatisfied(state, nullptr);
}

bool FrontierGoal::isSatisfied(const ob::State *state, double *distance) const
{
    const nbv::Position center = position_.position(state);
    const nbv::GridGeometry &grid = map_->geometry();
    double nearest_squared = radius_m_ * radius_m_;
    unsigned int found = 0;
    nbv::forEachCellInDisk(grid, center, radius_m_,
                           [&](const nbv::Index &cell)
                           {
                               if (map_->isFrontier(cell))
                               {
                                   ++found;
                                   nearest_squared =
                                       std::min(nearest_squared, nbv::squaredDistanceToCell(grid, cell, center));
                               }
                               return true;
                           });
    if (distance != nullptr)
        *distance = std::sqrt(nearest_squared);
    return found >= min_cells_;
}

}  // namespace nbv_ompl
