#pragma once

#include <cstdint>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/Types.hpp"

namespace nbv
{
/// What floodFill() has done with each cell (one entry per cell of the grid, row-major).
enum FloodMark : std::uint8_t
{
    kUnvisited = 0,  ///< not looked at yet
    kReached = 1,    ///< entered (the seed always is)
    kRefused = 2     ///< looked at from a reached neighbour, and refused
};

/// The order in which floodFill() visits cells.
enum class FillOrder
{
    DepthFirst,   ///< the least memory
    BreadthFirst  ///< nearest cells (in steps) first: a fill that stops at the first cell of a kind stops soonest
};

/// A flood fill from `seed` through the cells of `grid` that `can_enter(cell)` accepts, moving by the steps of
/// `neighbours` (kFourNeighbours or kEightNeighbours). The seed always counts. `visit(cell)` is called once for each
/// reached cell, in an order fixed by the grid, the steps and `order`; when it returns false the fill stops.
/// `marks` (grid.cellCount() FloodMarks) records what was reached or refused; cells already marked are not looked
/// at again, so one vector passed to several fills separates regions. Returns false when `visit` stopped the fill.
template <typename Steps, typename CanEnter, typename Visit>
bool floodFill(const GridGeometry &grid, const Index &seed, const Steps &neighbours, std::vector<std::uint8_t> &marks,
               CanEnter &&can_enter, Visit &&visit, FillOrder order = FillOrder::DepthFirst)
{
    std::vector<Index> open{seed};
    std::size_t head = 0;  // breadth first: open[head..] is the queue
    marks[grid.linear(seed)] = kReached;
    while (head < open.size())
    {
        Index cell;
        if (order == FillOrder::BreadthFirst)
            cell = open[head++];
        else
        {
            cell = open.back();
            open.pop_back();
        }
        if (!visit(cell))
            return false;
        for (const Index &step : neighbours)
        {
            const Index next = cell + step;
            if (!grid.contains(next))
                continue;
            std::uint8_t &mark = marks[grid.linear(next)];
            if (mark != kUnvisited)
                continue;
            mark = can_enter(next) ? kReached : kRefused;
            if (mark == kReached)
                open.push_back(next);
        }
    }
    return true;
}

}  // namespace nbv
