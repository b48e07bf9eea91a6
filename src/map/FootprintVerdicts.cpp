#include "nbv/map/FootprintVerdicts.hpp"

#include <algorithm>
#include <cstdlib>

namespace nbv
{
namespace
{
/// The margin (in cells) by which both sets of cells are taken wider and narrower than the exact disk.
constexpr double kMarginCells = 1e-6;

/// The smallest distance (in cells) along one axis between a cell and one `offset` cells from it.
double nearestGap(int offset)
{
    return std::max(0, std::abs(offset) - 1);
}

/// The largest distance (in cells) along one axis from a point of a cell to the nearest point of the cell `offset`
/// cells from it.
double farthestGap(int offset)
{
    return std::abs(offset);
}

}  // namespace

FootprintVerdicts::FootprintVerdicts(const OccupancyMap &map, double radius_m)
  : map_(map), verdicts_(new std::atomic<std::uint8_t>[map.geometry().cellCount()]()), revision_seen_(map.revision())
{
    // Distances in cells; a disk centred in the cell may overlap a cell nearer than the radius plus the margin, and
    // certainly overlaps one whose farthest point is nearer than the radius less the margin.
    const double may = radius_m / map.resolution() + kMarginCells;
    const double certain = radius_m / map.resolution() - kMarginCells;
    const auto within = [](double gap_x, double gap_y, double limit)
    { return gap_x * gap_x + gap_y * gap_y < limit * limit; };
    reach_rows_ = 0;
    while (within(0.0, nearestGap(reach_rows_ + 1), may))
        ++reach_rows_;
    for (int dy = -reach_rows_; dy <= reach_rows_; ++dy)
    {
        RowRuns runs{-1, -1};
        while (within(nearestGap(runs.may + 1), nearestGap(dy), may))
            ++runs.may;
        while (within(farthestGap(runs.certain + 1) + kMarginCells, farthestGap(dy) + kMarginCells, certain))
            ++runs.certain;
        rows_.push_back(runs);
    }
}

FootprintVerdicts::~FootprintVerdicts() = default;

FootprintVerdicts::Verdict FootprintVerdicts::workOutAndKeep(const Index &cell, std::uint8_t epoch) const
{
    const Verdict verdict = workOut(cell);
    verdicts_[map_.geometry().linear(cell)].store(
        static_cast<std::uint8_t>(epoch << 2 | static_cast<std::uint8_t>(verdict)), std::memory_order_relaxed);
    return verdict;
}

void FootprintVerdicts::forget() const
{
    const std::lock_guard<std::mutex> lock(forgetting_);
    advanceEpoch();
}

FootprintVerdicts::Verdict FootprintVerdicts::workOut(const Index &cell) const
{
    const GridGeometry &grid = map_.geometry();
    if (map_.state(cell) != CellState::Free)
        return Verdict::Blocked;
    bool mixed = false;
    for (int dy = -reach_rows_; dy <= reach_rows_; ++dy)
    {
        const RowRuns &runs = rows_[static_cast<std::size_t>(dy + reach_rows_)];
        const int row = cell.y() + dy;
        if (row < 0 || row >= grid.height())
        {
            mixed = true;  // a cell the disk may overlap lies outside the map
            continue;
        }
        const int first = std::max(cell.x() - runs.may, 0);
        const int last = std::min(cell.x() + runs.may, grid.width() - 1);
        mixed = mixed || first != cell.x() - runs.may || last != cell.x() + runs.may;
        const std::size_t row_start = grid.linear(Index(0, row));
        for (int column = first; column <= last; ++column)
            if (map_.stateOfLinear(row_start + static_cast<std::size_t>(column)) != CellState::Free)
            {
                if (std::abs(column - cell.x()) <= runs.certain)
                    return Verdict::Blocked;
                mixed = true;
            }
    }
    return mixed ? Verdict::Mixed : Verdict::Free;
}

void FootprintVerdicts::forgetOlderMap(std::uint64_t revision) const
{
    const std::lock_guard<std::mutex> lock(forgetting_);
    if (revision != revision_seen_.load(std::memory_order_relaxed))
    {
        advanceEpoch();
        revision_seen_.store(revision, std::memory_order_release);
    }
}

void FootprintVerdicts::advanceEpoch() const
{
    // Six bits of epoch: every 63rd time the stamps start again from a cleared map.
    const std::uint8_t next = static_cast<std::uint8_t>(epoch_.load(std::memory_order_relaxed) % 63 + 1);
    if (next == 1)
        for (std::size_t cell = 0; cell < map_.geometry().cellCount(); ++cell)
            verdicts_[cell].store(0, std::memory_order_relaxed);
    epoch_.store(next, std::memory_order_relaxed);
}

}  // namespace nbv
