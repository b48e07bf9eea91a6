#include "nbv/exploration/FrontierReachability.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "nbv/common/FloodFill.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/common/GridNeighbours.hpp"

namespace nbv
{
std::vector<std::uint16_t> frontierCellsWithin(const OccupancyMap &map, double radius_m)
{
    const GridGeometry &grid = map.geometry();
    std::vector<std::uint16_t> count(grid.cellCount(), 0);
    const double radius_squared = radius_m * radius_m;
    for (const Index &frontier : map.frontierCells())
    {
        // Cell centres within the radius of this frontier cell's square, as FrontierGoal measures.
        forEachCellInDisk(grid, grid.centerOf(frontier), radius_m + grid.resolution(),
                          [&](const Index &cell)
                          {
                              if (grid.contains(cell) &&
                                  squaredDistanceToCell(grid, frontier, grid.centerOf(cell)) < radius_squared &&
                                  count[grid.linear(cell)] < UINT16_MAX)
                                  ++count[grid.linear(cell)];
                              return true;
                          });
    }
    return count;
}

bool isFrontierReachable(const FootprintChecker &footprint, const Position &start_m, double frontier_radius_m,
                         unsigned int min_frontier_cells)
{
    return isFrontierReachable(footprint.map(), start_m, frontier_radius_m, min_frontier_cells,
                               [&](const Position &center_m) { return footprint.isKnownFree(center_m); });
}

std::vector<std::uint8_t> reachableCells(const FootprintChecker &footprint, const std::vector<Position> &starts_m)
{
    const GridGeometry &grid = footprint.map().geometry();
    std::vector<std::uint8_t> marks(grid.cellCount(), kUnvisited);
    for (const Position &start_m : starts_m)
    {
        const Index start = grid.indexOf(start_m);
        if (grid.contains(start) && marks[grid.linear(start)] != kReached)
            floodFill(
                grid, start, kFourNeighbours, marks,
                [&](const Index &cell) { return footprint.isKnownFree(grid.centerOf(cell)); },
                [](const Index &) { return true; });
    }
    return marks;
}

namespace
{
/// The number of set bits of a word, in a few instructions: GCC's builtin is a library call on plain x86-64.
unsigned int setBits(std::uint64_t word)
{
    word -= (word >> 1) & 0x5555555555555555u;
    word = (word & 0x3333333333333333u) + ((word >> 2) & 0x3333333333333333u);
    word = (word + (word >> 4)) & 0x0f0f0f0f0f0f0f0fu;
    return static_cast<unsigned int>((word * 0x0101010101010101u) >> 56);
}

/// Whether a cell has at least `min_cells` frontier cells within `radius_m` of its centre, measured as
/// frontierCellsWithin() measures (the distance from the centre to the frontier cell's square), asked only of the
/// cells a flood fill reaches: a fill that stops a few metres from the start then looks at a few thousand cells, not
/// at every cell of the map. The frontier cells are kept as bits, 64 cells of a row to a word, each word tested the
/// first time a disk reaches it, so that a row of the disk costs a population count or two, not a test per cell.
class NearFrontierTest
{
public:
    NearFrontierTest(const OccupancyMap &map, double radius_m, unsigned int min_cells)
      : map_(map)
      , radius_m_(radius_m)
      , min_cells_(min_cells)
      , words_per_row_((static_cast<std::size_t>(map.geometry().width()) + kWordCells - 1) / kWordCells)
      , frontier_bits_(words_per_row_ * static_cast<std::size_t>(map.geometry().height()), 0)
      , word_tested_(frontier_bits_.size(), 0)
    {
    }

    bool operator()(const Index &cell)
    {
        // frontierCellsWithin() counts up to UINT16_MAX: a larger minimum is never met.
        if (min_cells_ > UINT16_MAX)
            return false;
        const GridGeometry &grid = map_.geometry();
        if (!enoughInBoundingSquare(grid.centerOf(cell)))
            return false;
        unsigned int found = 0;
        // The frontier cells whose squares come within the radius of the centre, as frontierCellsWithin() counts.
        return !forEachRowOfDisk(grid, grid.centerOf(cell), radius_m_,
                                 [&](int row, int first_column, int last_column)
                                 {
                                     if (row < 0 || row >= grid.height())
                                         return true;
                                     found += frontierCellsInRun(row, std::max(first_column, 0),
                                                                 std::min(last_column, grid.width() - 1));
                                     return found < min_cells_;
                                 });
    }

private:
    static constexpr int kWordCells = 64;

    /// Whether the square of cells that forEachRowOfDisk() looks at holds enough frontier cells: most cells of a
    /// fill lie far from any frontier, and a row of the square costs a population count or two, where a row of the
    /// disk costs the search for its ends first.
    bool enoughInBoundingSquare(const Position &center_m)
    {
        const GridGeometry &grid = map_.geometry();
        const Index low = grid.indexOf(center_m - Position::Constant(radius_m_)).cwiseMax(Index::Zero());
        const Index high =
            grid.indexOf(center_m + Position::Constant(radius_m_)).cwiseMin(Index(grid.width() - 1, grid.height() - 1));
        unsigned int found = 0;
        for (int row = low.y(); row <= high.y() && found < min_cells_; ++row)
            found += frontierCellsInRun(row, low.x(), high.x());
        return found >= min_cells_;
    }

    /// The number of frontier cells among columns first..last (inside the map) of a row.
    unsigned int frontierCellsInRun(int row, int first, int last)
    {
        unsigned int count = 0;
        for (int word = first / kWordCells; word <= last / kWordCells && first <= last; ++word)
        {
            const int low = std::max(first, word * kWordCells) - word * kWordCells;
            const int high = std::min(last, word * kWordCells + kWordCells - 1) - word * kWordCells;
            const std::uint64_t run = (~std::uint64_t{0} >> (kWordCells - 1 - high)) & (~std::uint64_t{0} << low);
            count += setBits(frontierWord(row, word) & run);
        }
        return count;
    }

    /// Bit k: whether cell word * 64 + k of the row is a frontier cell.
    std::uint64_t frontierWord(int row, int word)
    {
        const std::size_t at = static_cast<std::size_t>(row) * words_per_row_ + static_cast<std::size_t>(word);
        if (word_tested_[at] == 0)
        {
            const int end = std::min(map_.geometry().width(), (word + 1) * kWordCells);
            for (int column = word * kWordCells; column < end; ++column)
                if (map_.isFrontier(Index(column, row)))
                    frontier_bits_[at] |= std::uint64_t{1} << (column - word * kWordCells);
            word_tested_[at] = 1;
        }
        return frontier_bits_[at];
    }

    const OccupancyMap &map_;
    double radius_m_;
    unsigned int min_cells_;
    std::size_t words_per_row_;
    std::vector<std::uint64_t> frontier_bits_;
    std::vector<std::uint8_t> word_tested_;
};

}  // namespace

bool isFrontierReachable(const OccupancyMap &map, const Position &start_m, double frontier_radius_m,
                         unsigned int min_frontier_cells, const std::function<bool(const Position &)> &can_stand)
{
    const GridGeometry &grid = map.geometry();
    const Index start = grid.indexOf(start_m);
    if (!grid.contains(start))
        return false;
    NearFrontierTest near_frontier(map, frontier_radius_m, min_frontier_cells);
    std::vector<std::uint8_t> marks(grid.cellCount(), kUnvisited);
    const bool exhausted = floodFill(
        grid, start, kFourNeighbours, marks, [&](const Index &cell) { return can_stand(grid.centerOf(cell)); },
        [&](const Index &cell) { return !near_frontier(cell); },
        FillOrder::BreadthFirst);  // the nearest frontier first: the fill usually stops within a few metres
    return !exhausted;
}

}  // namespace nbv
