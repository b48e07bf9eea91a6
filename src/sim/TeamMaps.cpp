#include "TeamMaps.hpp"

namespace nbv
{
TeamMaps::TeamMaps(const GridGeometry &grid, std::size_t robots, double range_m)
  : range_m_(range_m), news_(robots), heard_(robots, std::vector<std::size_t>(robots, 0))
{
    maps_.reserve(robots);
    for (std::size_t robot = 0; robot < robots; ++robot)
        maps_.emplace_back(grid);
}

bool TeamMaps::talk(const Position &a, const Position &b) const
{
    return (a - b).norm() <= range_m_;
}

void TeamMaps::noteChanges(std::size_t robot, const std::vector<Index> &changed)
{
    const GridGeometry &grid = maps_[robot].geometry();
    for (const Index &cell : changed)
        news_[robot].push_back(static_cast<std::uint32_t>(grid.linear(cell)));
}

std::vector<Index> TeamMaps::hear(std::size_t to, std::size_t from)
{
    std::vector<std::uint32_t> &told = news_[from];
    const std::size_t heard = heard_[to][from];
    heard_[to][from] = told.size();
    if (heard == told.size())
        return {};
    const std::vector<std::uint32_t> tail(told.begin() + static_cast<std::ptrdiff_t>(heard), told.end());
    std::vector<Index> changed = maps_[to].mergeCells(maps_[from], tail);
    noteChanges(to, changed);
    // What `to` now knows from `from`, `from` knew already: it need not hear it back.
    if (heard_[from][to] + changed.size() == news_[to].size())
        heard_[from][to] = news_[to].size();
    return changed;
}

std::vector<std::vector<Index>> TeamMaps::exchange(const std::vector<Position> &positions)
{
    std::vector<std::vector<Index>> changed(maps_.size());
    for (std::size_t a = 0; a < maps_.size(); ++a)
        for (std::size_t b = a + 1; b < maps_.size(); ++b)
            if (talk(positions[a], positions[b]))
            {
                std::vector<Index> into_b = hear(b, a);
                changed[b].insert(changed[b].end(), into_b.begin(), into_b.end());
                std::vector<Index> into_a = hear(a, b);
                changed[a].insert(changed[a].end(), into_a.begin(), into_a.end());
            }
    return changed;
}

}  // namespace nbv
