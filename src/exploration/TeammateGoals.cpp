#include "nbv/exploration/TeammateGoals.hpp"

#include <algorithm>
#include <cmath>

#include "nbv/exploration/KnownFreePaths.hpp"

namespace nbv
{
void TeammateGoals::measure(const OccupancyMap &map, const std::vector<Position> &goals_m, double radius_m)
{
    grid_ = &map.geometry();
    radius_m_ = radius_m;
    measureKnownFreePaths(map, goals_m, search_, radius_m);
}

double TeammateGoals::overlap(const Position &position_m) const
{
    if (grid_ == nullptr || radius_m_ <= 0.0)
        return 0.0;
    const Index cell = grid_->indexOf(position_m);
    if (!grid_->contains(cell))
        return 0.0;
    const float path_m = search_.cost(grid_->linear(cell));
    return std::isfinite(path_m) ? std::max(0.0, 1.0 - static_cast<double>(path_m) / radius_m_) : 0.0;
}

}  // namespace nbv
