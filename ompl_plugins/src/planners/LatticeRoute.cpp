#include "nbv_ompl/planners/LatticeRoute.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "nbv/common/GridNeighbours.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// Cells A* settles between two looks at the termination condition: few, since with curved motions every step of a
/// cell costs a motion check.
constexpr std::size_t kCellsPerTerminationCheck = 16;
/// Routes join lattice steps into straight motions of at most this length (m): long enough to make a route a few
/// states, short enough that the checks stay cheap.
constexpr double kMaxShortcut_m = 3.0;

}  // namespace

LatticeRoute::LatticeRoute(const ob::SpaceInformationPtr &si, const nbv::OccupancyMap &map)
  : si_(si)
  , map_(map)
  , position_(si->getStateSpace())
  , checker_(dynamic_cast<const MapValidityChecker *>(si->getStateValidityChecker().get()))
  , fast_(checker_ != nullptr && hasStraightMotions(si->getStateSpace()))
{
    if (fast_)
        grown_footprint_ = std::make_unique<nbv::FootprintChecker>(
            map_, checker_->robotRadius() + 0.5 * std::sqrt(2.0) * map_.resolution());
}

LatticeRoute::~LatticeRoute()
{
    if (start_ != nullptr)
        si_->freeState(start_);
}

nbv::Position LatticeRoute::centerOf(std::size_t cell) const
{
    return map_.geometry().centerOf(map_.geometry().indexOfLinear(cell));
}

void LatticeRoute::setCellState(ob::State *state, std::size_t cell, double yaw) const
{
    position_.set(state, centerOf(cell), yaw);
}

LatticeRoute::CellClass LatticeRoute::classify(std::size_t cell)
{
    std::uint8_t &known = class_[cell];
    if (known != kUnclassified)
        return static_cast<CellClass>(known);
    touched_.push_back(cell);  // a search reaches a cell only through its class: forget() resets exactly these
    if (fast_)
    {
        const nbv::Position center = centerOf(cell);
        known = grown_footprint_->isKnownFree(center)       ? kSafe
                : checker_->footprint().isKnownFree(center) ? kValid
                                                            : kBlocked;
    }
    else
    {
        ob::State *probe = si_->allocState();
        setCellState(probe, cell, 0.0);
        known = si_->isValid(probe) ? kValid : kBlocked;
        si_->freeState(probe);
    }
    return static_cast<CellClass>(known);
}

bool LatticeRoute::acceptStep(std::size_t from, const ob::State *from_state, std::size_t to, ob::State *to_state)
{
    const CellClass target = classify(to);
    if (target == kBlocked)
        return false;
    if (fast_ && from != std::numeric_limits<std::size_t>::max() && classify(from) == kSafe && target == kSafe)
        return true;
    return si_->checkMotion(from_state, to_state);
}

void LatticeRoute::forgetMap()
{
    if (grown_footprint_)
        grown_footprint_->forgetVerdicts();
    reach_known_ = false;
}

bool LatticeRoute::knowsReach(const ob::State *start) const
{
    return reach_known_ && si_->equalStates(start_, start);
}

bool LatticeRoute::isRoomy(const nbv::Index &cell)
{
    const CellClass known = classify(map_.geometry().linear(cell));
    return fast_ ? known == kSafe : known != kBlocked;
}

void LatticeRoute::forget()
{
    const std::size_t cells = map_.geometry().cellCount();
    if (class_.size() != cells)
    {
        class_.assign(cells, kUnclassified);
        yaw_rad_.assign(cells, 0.f);
        search_.resize(cells);
        touched_.clear();
    }
    for (std::size_t cell : touched_)
        class_[cell] = kUnclassified;
    touched_.clear();
    search_.begin();
}

std::optional<og::PathGeometric> LatticeRoute::route(const ob::State *start, const nbv::Position &aim_m,
                                                     double aim_radius_m,
                                                     const std::function<bool(const nbv::Index &)> &is_target,
                                                     const ob::PlannerTerminationCondition &ptc)
{
    const nbv::GridGeometry &grid = map_.geometry();
    forget();  // the map may have changed since the last search
    stopped_ = false;
    if (start_ == nullptr)
        start_ = si_->allocState();
    reach_known_ = knowsReach(start);
    si_->copyState(start_, start);
    const auto guide = [&](std::size_t cell)
    { return static_cast<float>(std::max(0.0, (centerOf(cell) - aim_m).norm() - aim_radius_m)); };

    using Entry = std::pair<float, std::size_t>;  // (distance + guide, cell)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    ob::State *from_state = si_->allocState();
    ob::State *to_state = si_->allocState();
    constexpr std::size_t kFromStart = std::numeric_limits<std::size_t>::max();
    const auto relax =
        [&](std::size_t from, const ob::State *from_position, float from_distance, const nbv::Index &next)
    {
        if (!grid.contains(next))
            return;
        const std::size_t to = grid.linear(next);
        const nbv::Position step = grid.centerOf(next) - position_.position(from_position);
        const float distance = from_distance + static_cast<float>(step.norm());
        if (!search_.wouldImprove(to, distance))
            return;
        const double yaw = std::atan2(step.y(), step.x());
        setCellState(to_state, to, yaw);
        if (!acceptStep(from, from_position, to, to_state))
            return;
        search_.reach(to, distance, from == kFromStart ? nbv::GridSearch::kNoParent : static_cast<std::int64_t>(from));
        yaw_rad_[to] = static_cast<float>(yaw);
        open.emplace(distance + guide(to), to);
    };

    const nbv::Index start_cell = grid.indexOf(position_.position(start_));
    relax(kFromStart, start_, 0.f, start_cell);
    for (const nbv::Index &step : nbv::kEightNeighbours)
        relax(kFromStart, start_, 0.f, start_cell + step);

    std::optional<std::size_t> found;
    for (std::size_t settled = 0; !open.empty();)
    {
        const std::size_t cell = open.top().second;
        open.pop();
        if (!search_.settle(cell))
            continue;
        if (++settled % kCellsPerTerminationCheck == 0 && ptc)
        {
            stopped_ = true;
            break;
        }
        const nbv::Index index = grid.indexOfLinear(cell);
        if (is_target(index))
        {
            found = cell;
            break;
        }
        setCellState(from_state, cell, yaw_rad_[cell]);
        for (const nbv::Index &step : nbv::kEightNeighbours)
            relax(cell, from_state, search_.cost(cell), index + step);
    }
    si_->freeState(from_state);
    si_->freeState(to_state);
    if (!found && !stopped_ && fast_)
    {
        // Every cell the start reaches is settled: later searches from it for targets among none of these would
        // only repeat this one.
        reached_.assign(search_.cellCount(), 0);
        for (std::size_t cell = 0; cell < reached_.size(); ++cell)
            reached_[cell] = search_.settled(cell) ? 1 : 0;
        reach_known_ = true;
    }
    if (!found)
        return std::nullopt;
    return pathTo(*found);
}

og::PathGeometric LatticeRoute::pathTo(std::size_t cell) const
{
    const std::vector<std::size_t> cells = search_.pathTo(cell);
    if (fast_)
        return shortcut(cells);
    // Curved motions or a host's checker: the states exactly as the search checked them.
    og::PathGeometric path(si_, start_);
    ob::State *state = si_->allocState();
    for (std::size_t at : cells)
    {
        setCellState(state, at, yaw_rad_[at]);
        path.append(state);
    }
    si_->freeState(state);
    return path;
}

og::PathGeometric LatticeRoute::shortcut(const std::vector<std::size_t> &cells) const
{
    // Greedy: from each waypoint, the farthest later one a straight motion still reaches. Our checker does not
    // look at the heading, so each state may face along the motion that reaches it.
    og::PathGeometric path(si_, start_);
    ob::State *anchor = si_->cloneState(start_);
    ob::State *candidate = si_->allocState();
    const auto aim = [&](std::size_t cell)
    {
        const nbv::Position step = centerOf(cell) - position_.position(anchor);
        setCellState(candidate, cell, std::atan2(step.y(), step.x()));
        return step.norm();
    };
    for (std::size_t next = 0; next < cells.size();)
    {
        std::size_t reach = next;
        while (reach + 1 < cells.size() && aim(cells[reach + 1]) <= kMaxShortcut_m &&
               si_->checkMotion(anchor, candidate))
            ++reach;
        aim(cells[reach]);
        path.append(candidate);
        si_->copyState(anchor, candidate);
        next = reach + 1;
    }
    si_->freeState(anchor);
    si_->freeState(candidate);
    return path;
}

}  // namespace nbv_ompl
