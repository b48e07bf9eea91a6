#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// The robots' own maps when they talk only within a range (EpisodeConfig::comm_range_m): each robot maps what its
/// own laser sees, and two robots within range hand each other every cell the other has not heard of yet, their own
/// and what they heard from others (so news travels along a chain of meetings).
///
/// Each robot keeps the list of cells whose state changed in its map, in order, and for each teammate how much of it
/// that teammate has heard: a meeting sends only the list's tail, a few hundred cells per scan, not whole maps.
class TeamMaps
{
public:
    /// `robots` empty maps over `grid`.
    TeamMaps(const GridGeometry &grid, std::size_t robots, double range_m);

    OccupancyMap &of(std::size_t robot) { return maps_[robot]; }
    const OccupancyMap &of(std::size_t robot) const { return maps_[robot]; }

    /// Whether robots at `a` and `b` talk: within the range, walls or not (a radio's range, not a line of sight).
    bool talk(const Position &a, const Position &b) const;

    /// Notes the cells whose state changed in the map of `robot` (by its scan or by a copy of another map).
    void noteChanges(std::size_t robot, const std::vector<Index> &changed);

    /// The robots at `positions` (in team order) that are within range of each other exchange what they have not
    /// told each other yet. Returns, per robot, the cells whose state changed in its map.
    std::vector<std::vector<Index>> exchange(const std::vector<Position> &positions);

private:
    /// Robot `to` hears from robot `from` what it has not heard yet; returns the cells that changed in its map.
    std::vector<Index> hear(std::size_t to, std::size_t from);

    double range_m_;
    std::vector<OccupancyMap> maps_;
    std::vector<std::vector<std::uint32_t>> news_;  // per robot: each cell whose state changed in its map, in order
    std::vector<std::vector<std::size_t>> heard_;   // heard_[to][from]: how much of news_[from] robot `to` has heard
};

}  // namespace nbv
