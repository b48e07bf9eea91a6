#pragma once

#include <cstdint>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/GridSearch.hpp"

namespace nbv
{
/// Shortest paths over the passable cells of a grid, as the global planner moves: 8-connected, a diagonal step only
/// where both cells beside it are passable, steps of one cell or its diagonal. The reference route measures its legs
/// with it on the ground truth, where every cell is known, so the plain shortest path is what a robot with the map
/// would drive (AStarPlanner adds a comfort cost near walls, which a route of least time has no use for).
class LatticePaths
{
public:
    /// `passable` holds one flag per cell of `grid` (reachableWorldCells()); `grid` must outlive the object. Cells on
    /// the grid's edge never count as passable (no robot fits there: beyond the edge is wall), so that a search never
    /// steps outside.
    LatticePaths(const GridGeometry &grid, const std::vector<std::uint8_t> &passable);

    /// The path lengths (m) from cell `source` to each of `targets` (linear indices), +infinity for one that cannot
    /// be reached. One Dijkstra search that stops when every target is settled.
    std::vector<double> distancesTo(std::size_t source, const std::vector<std::size_t> &targets) const;
    /// A shortest path of cells from `source` to `target`, both included; empty when there is none.
    std::vector<std::size_t> path(std::size_t source, std::size_t target) const;
    /// The path drawn taut: from each corner, the next corner is the furthest cell of the path that a straight
    /// segment over passable cells only reaches. Never longer than the path; its ends are the path's cell centres.
    std::vector<Position> straightened(const std::vector<std::size_t> &cells) const;

private:
    /// Starts a search from `source`.
    void beginSearch(std::size_t source) const;
    /// Calls `reached(next, step_cells)` for every passable neighbour a step from `current` may go to.
    template <typename Reached>
    void forEachStep(std::size_t current, Reached &&reached) const;
    /// Lowers the cost of `next` to that through `current`, if that is cheaper; true if it did.
    bool improve(std::size_t current, std::size_t next, float step_cells) const;
    /// A* to `goal`; the goal's cell, or -1 when it cannot be reached.
    std::int64_t searchTowards(std::size_t source, std::size_t goal) const;
    /// Dijkstra from the search's source until `targets` cells marked in the search are settled.
    void settleUntil(std::size_t source, std::size_t targets) const;
    bool segmentIsPassable(const Position &from_m, const Position &to_m) const;
    bool passable(std::size_t cell) const { return passable_[cell] != 0; }

    const GridGeometry &grid_;
    std::vector<std::uint8_t> passable_;
    std::ptrdiff_t row_{0};  // the linear step from a cell to the one above it
    // Costs in cells; a Dijkstra search marks the cells it waits for.
    mutable GridSearch search_;
};

}  // namespace nbv
