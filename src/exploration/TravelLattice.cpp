#include "nbv/exploration/TravelLattice.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
TravelLattice::TravelLattice(double cell_size_m) : cell_size_m_(cell_size_m)
{
    if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
        throw std::invalid_argument("TravelLattice: cell_size_m must be a positive number, got " +
                                    std::to_string(cell_size_m));
}

void TravelLattice::clear()
{
    changes_.forget();
    passable_.clear();
    checked_.clear();
}

void TravelLattice::update(const OccupancyMap &map, double reach_m, const CanStand &can_stand)
{
    const std::vector<CellBox> boxes = changes_.changes(map);
    if (boxes.empty())
        return;
    const GridGeometry &grid = map.geometry();
    if (changes_.wholeMapChanged())
    {
        factor_ = std::max(1, static_cast<int>(std::lround(cell_size_m_ / grid.resolution())));
        lattice_ = GridGeometry(grid.origin(), grid.resolution() * factor_, (grid.width() + factor_ - 1) / factor_,
                                (grid.height() + factor_ - 1) / factor_);
        passable_.assign(lattice_.cellCount(), 0);
        checked_.assign(lattice_.cellCount(), 0);
        search_.resize(lattice_.cellCount());
        update_count_ = 0;
    }
    ++update_count_;
    const int reach_cells = static_cast<int>(std::ceil(reach_m / grid.resolution())) + 1;
    const Index last(lattice_.width() - 1, lattice_.height() - 1);
    for (const CellBox &box : boxes)
    {
        const Index low = ((box.low - Index::Constant(reach_cells)).cwiseMax(Index(0, 0)).array() / factor_).matrix();
        const Index high = ((box.high + Index::Constant(reach_cells)).array() / factor_).matrix().cwiseMin(last);
        recheck(map, CellBox{low, high}, can_stand);
    }
}

void TravelLattice::recheck(const OccupancyMap &map, const CellBox &lattice_box, const CanStand &can_stand)
{
    for (int y = lattice_box.low.y(); y <= lattice_box.high.y(); ++y)
        for (int x = lattice_box.low.x(); x <= lattice_box.high.x(); ++x)
        {
            const std::size_t cell = lattice_.linear(Index(x, y));
            if (checked_[cell] == update_count_)
                continue;
            checked_[cell] = update_count_;
            passable_[cell] = anyStandingPlace(map, cell, can_stand) ? 1 : 0;
        }
}

bool TravelLattice::anyStandingPlace(const OccupancyMap &map, std::size_t lattice_cell, const CanStand &can_stand) const
{
    const GridGeometry &grid = map.geometry();
    const Index corner = lattice_.indexOfLinear(lattice_cell) * factor_;
    // The middle map cell first: in the open it decides at once.
    const Index middle = corner + Index::Constant(factor_ / 2);
    const auto standsAt = [&](const Index &cell)
    { return grid.contains(cell) && map.state(cell) == CellState::Free && can_stand(grid.centerOf(cell)); };
    if (standsAt(middle))
        return true;
    for (int dy = 0; dy < factor_; ++dy)
        for (int dx = 0; dx < factor_; ++dx)
        {
            const Index cell = corner + Index(dx, dy);
            if (cell != middle && standsAt(cell))
                return true;
        }
    return false;
}

std::optional<std::size_t> TravelLattice::cellOf(const Position &position_m) const
{
    const Index index = lattice_.indexOf(position_m);
    if (passable_.empty() || !lattice_.contains(index))
        return std::nullopt;
    return lattice_.linear(index);
}

std::optional<std::size_t> TravelLattice::passableCellNear(const Position &position_m, double radius_m) const
{
    if (passable_.empty())
        return std::nullopt;
    const int reach = static_cast<int>(std::ceil(radius_m / lattice_.resolution()));
    const Index centre = lattice_.indexOf(position_m);
    std::optional<std::size_t> best;
    double best_distance = radius_m * radius_m;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
        {
            const Index index = centre + Index(dx, dy);
            if (!lattice_.contains(index) || !passable_[lattice_.linear(index)])
                continue;
            const double distance = (lattice_.centerOf(index) - position_m).squaredNorm();
            if (distance <= best_distance)
            {
                best_distance = distance;
                best = lattice_.linear(index);
            }
        }
    return best;
}

bool TravelLattice::search(const Position &from_m, const std::vector<std::size_t> &targets)
{
    search_.begin();
    const std::optional<std::size_t> start = cellOf(from_m);
    if (!start)
        return false;
    std::size_t waiting = 0;
    for (const std::size_t target : targets)
        waiting += search_.mark(target) ? 1 : 0;
    using Entry = std::pair<float, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    search_.reach(*start, 0.0f, GridSearch::kNoParent);
    open.push({0.0f, *start});
    const auto step_m = static_cast<float>(lattice_.resolution());
    const auto diagonal_m = static_cast<float>(lattice_.resolution() * std::sqrt(2.0));
    while (!open.empty() && (targets.empty() || waiting > 0))
    {
        const auto [cost, cell] = open.top();
        open.pop();
        if (!search_.settle(cell))
            continue;
        if (search_.marked(cell))
            --waiting;
        const Index index = lattice_.indexOfLinear(cell);
        for (const Index &step : kEightNeighbours)
        {
            const Index next = index + step;
            if (!lattice_.contains(next) || !passable_[lattice_.linear(next)])
                continue;
            // A diagonal step needs both cells beside it: the robot does not cut a wall's corner.
            if (isDiagonal(step) && (!passable_[lattice_.linear(Index(next.x(), index.y()))] ||
                                     !passable_[lattice_.linear(Index(index.x(), next.y()))]))
                continue;
            const std::size_t next_cell = lattice_.linear(next);
            const float next_cost = cost + (isDiagonal(step) ? diagonal_m : step_m);
            if (search_.improve(next_cell, next_cost, static_cast<std::int64_t>(cell)))
                open.push({next_cost, next_cell});
        }
    }
    return true;
}

Position TravelLattice::pointAlongRouteTo(std::size_t cell, double distance_m) const
{
    const std::vector<std::size_t> route = search_.pathTo(cell);
    for (const std::size_t step : route)
        if (search_.cost(step) >= distance_m)
            return lattice_.centerOf(lattice_.indexOfLinear(step));
    return lattice_.centerOf(lattice_.indexOfLinear(cell));
}

}  // namespace nbv
