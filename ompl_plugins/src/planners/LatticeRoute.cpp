#include "nbv_ompl/planners/LatticeRoute.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "nbv/common/DistanceTransform.hpp"
#include "nbv/common/GridNeighbours.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace nbv_ompl
{
namespace
{
/// Cells Dijkstra settles between two looks at the termination condition: few, since with curved motions every
/// step of a cell costs a motion check.
constexpr std::size_t kCellsPerTerminationCheck = 16;
/// routeTo() joins lattice steps into straight motions of at most this length (m): long enough to make a route a
/// few states, short enough that the checks stay cheap.
constexpr double kMaxShortcut_m = 3.0;

}  // namespace

LatticeRoute::LatticeRoute(const ob::SpaceInformationPtr &si, const nbv::OccupancyMap &map)
  : si_(si)
  , map_(map)
  , position_(si->getStateSpace())
  , checker_(dynamic_cast<const MapValidityChecker *>(si->getStateValidityChecker().get()))
  , fast_(checker_ != nullptr && hasStraightMotions(si->getStateSpace()))
{
    if (checker_ != nullptr)
        robot_radius_m_ = checker_->robotRadius();
}

LatticeRoute::~LatticeRoute()
{
    if (start_ != nullptr)
        si_->freeState(start_);
}

void LatticeRoute::computeWallDistances()
{
    const nbv::GridGeometry &grid = map_.geometry();
    std::vector<float> squared(grid.cellCount());
    for (std::size_t cell = 0; cell < squared.size(); ++cell)
        squared[cell] = map_.stateOfLinear(cell) == nbv::CellState::Free ? std::numeric_limits<float>::infinity() : 0.f;
    nbv::squaredDistanceTransform(squared, grid.width(), grid.height());
    wall_distance_m_.resize(squared.size());
    for (std::size_t cell = 0; cell < squared.size(); ++cell)
        wall_distance_m_[cell] = static_cast<float>(std::sqrt(squared[cell]) * grid.resolution());
}

LatticeRoute::CellClass LatticeRoute::classifyByClearance(std::size_t cell) const
{
    // The footprint overlaps a cell's square when it reaches within half a diagonal of its centre, so the distance
    // between centres decides at once except within half a diagonal of the radius, where the exact test decides.
    const nbv::GridGeometry &grid = map_.geometry();
    const double half_diagonal = 0.5 * std::sqrt(2.0) * grid.resolution();
    const nbv::Position center =
        grid.centerOf(nbv::Index(static_cast<int>(cell % grid.width()), static_cast<int>(cell / grid.width())));
    const nbv::Position to_low = center - grid.minCorner();
    const nbv::Position to_high = grid.maxCorner() - center;
    const double to_edge = std::min(to_low.minCoeff(), to_high.minCoeff());
    const double to_wall = wall_distance_m_[cell];
    if (to_wall - half_diagonal >= robot_radius_m_ + 2.0 * half_diagonal &&
        to_edge > robot_radius_m_ + 2.0 * half_diagonal)
        return kSafe;
    if (to_wall < robot_radius_m_)
        return kBlocked;
    if (to_wall - half_diagonal >= robot_radius_m_ && to_edge > robot_radius_m_)
        return kValid;
    return checker_->footprint().isKnownFree(center) ? kValid : kBlocked;
}

LatticeRoute::CellClass LatticeRoute::classify(std::size_t cell) const
{
    std::uint8_t &known = class_[cell];
    if (known != kUnclassified)
        return static_cast<CellClass>(known);
    if (fast_)
        known = classifyByClearance(cell);
    else
    {
        ob::State *probe = si_->allocState();
        setCellState(probe, cell, 0.0);
        known = si_->isValid(probe) ? kValid : kBlocked;
        si_->freeState(probe);
    }
    return static_cast<CellClass>(known);
}

void LatticeRoute::setCellState(ob::State *state, std::size_t cell, double yaw) const
{
    const nbv::GridGeometry &grid = map_.geometry();
    position_.set(
        state, grid.centerOf(nbv::Index(static_cast<int>(cell % grid.width()), static_cast<int>(cell / grid.width()))),
        yaw);
}

bool LatticeRoute::acceptStep(std::size_t from, const ob::State *from_state, std::size_t to, ob::State *to_state) const
{
    const CellClass target = classify(to);
    if (target == kBlocked)
        return false;
    if (fast_ && classify(from) == kSafe && target == kSafe)
        return true;
    return si_->checkMotion(from_state, to_state);
}

bool LatticeRoute::explore(const ob::State *start, const ob::PlannerTerminationCondition &ptc)
{
    const nbv::GridGeometry &grid = map_.geometry();
    const std::size_t cells = grid.cellCount();
    if (start_ == nullptr)
        start_ = si_->allocState();
    si_->copyState(start_, start);
    if (fast_)
        computeWallDistances();
    class_.assign(cells, kUnclassified);
    distance_m_.assign(cells, std::numeric_limits<float>::infinity());
    parent_.assign(cells, kNoParent);
    yaw_rad_.assign(cells, 0.f);

    using Entry = std::pair<float, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    ob::State *from_state = si_->allocState();
    ob::State *to_state = si_->allocState();
    const auto relax =
        [&](std::size_t from, const ob::State *from_position, float from_distance, const nbv::Index &next)
    {
        if (!grid.contains(next))
            return;
        const std::size_t to = grid.linear(next);
        const nbv::Position step = grid.centerOf(next) - position_.position(from_position);
        const float distance = from_distance + static_cast<float>(step.norm());
        if (distance >= distance_m_[to])
            return;
        const double yaw = std::atan2(step.y(), step.x());
        setCellState(to_state, to, yaw);
        const bool accepted = from == std::numeric_limits<std::size_t>::max()
                                  ? classify(to) != kBlocked && si_->checkMotion(from_position, to_state)
                                  : acceptStep(from, from_position, to, to_state);
        if (!accepted)
            return;
        distance_m_[to] = distance;
        parent_[to] = from == std::numeric_limits<std::size_t>::max() ? kStartParent : static_cast<std::int32_t>(from);
        yaw_rad_[to] = static_cast<float>(yaw);
        open.emplace(distance, to);
    };

    const nbv::Index start_cell = grid.indexOf(position_.position(start_));
    relax(std::numeric_limits<std::size_t>::max(), start_, 0.f, start_cell);
    for (const nbv::Index &step : nbv::kEightNeighbours)
        relax(std::numeric_limits<std::size_t>::max(), start_, 0.f, start_cell + step);

    std::vector<std::uint8_t> settled(cells, 0);
    std::size_t settled_count = 0;
    bool interrupted = false;
    while (!open.empty())
    {
        const auto [distance, cell] = open.top();
        open.pop();
        if (settled[cell])
            continue;
        settled[cell] = 1;
        if (++settled_count % kCellsPerTerminationCheck == 0 && ptc)
        {
            interrupted = true;
            break;
        }
        setCellState(from_state, cell, yaw_rad_[cell]);
        const nbv::Index index(static_cast<int>(cell % grid.width()), static_cast<int>(cell / grid.width()));
        for (const nbv::Index &step : nbv::kEightNeighbours)
        {
            const nbv::Index next = index + step;
            if (grid.contains(next) && !settled[grid.linear(next)])
                relax(cell, from_state, distance, next);
        }
    }
    si_->freeState(from_state);
    si_->freeState(to_state);
    return !interrupted;
}

bool LatticeRoute::reached(const nbv::Index &cell) const
{
    return map_.geometry().contains(cell) && parent_[map_.geometry().linear(cell)] != kNoParent;
}

double LatticeRoute::distance(const nbv::Index &cell) const
{
    return reached(cell) ? distance_m_[map_.geometry().linear(cell)] : std::numeric_limits<double>::infinity();
}

std::vector<std::size_t> LatticeRoute::cellsTo(std::size_t cell) const
{
    std::vector<std::size_t> cells;
    for (std::int32_t at = static_cast<std::int32_t>(cell); at != kStartParent; at = parent_[at])
        cells.push_back(static_cast<std::size_t>(at));
    std::reverse(cells.begin(), cells.end());
    return cells;
}

og::PathGeometric LatticeRoute::routeTo(const nbv::Index &cell) const
{
    const std::vector<std::size_t> cells = cellsTo(map_.geometry().linear(cell));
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
        setCellState(candidate, cell, 0.0);
        const nbv::Position step = position_.position(candidate) - position_.position(anchor);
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
