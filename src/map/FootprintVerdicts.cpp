#include "nbv/map/FootprintVerdicts.hpp"

#include <algorithm>
#include <cstdlib>

#include "nbv/common/GridDisk.hpp"

namespace nbv
{
namespace
{
/// The margin (in cells) by which both sets of cells are taken wider and narrower than the exact disk.
constexpr double kMarginCells = 1e-6;
/// Rows whose blocked cells a verdict marks: a larger disk's further rows are all looked at.
constexpr int kMarkedRows = 32;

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
  : map_(map)
  , radius_m_(radius_m)
  , verdicts_(new std::atomic<std::uint8_t>[map.geometry().cellCount()]())
  , blocked_rows_(new std::atomic<std::uint32_t>[map.geometry().cellCount()]())
  , revision_seen_(map.revision())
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
    std::uint32_t blocked_rows = 0;
    const Verdict verdict = workOut(cell, blocked_rows);
    const std::size_t linear = map_.geometry().linear(cell);
    // The rows first: a thread that sees the verdict sees them too.
    blocked_rows_[linear].store(blocked_rows, std::memory_order_relaxed);
    verdicts_[linear].store(static_cast<std::uint8_t>(epoch << 2 | static_cast<std::uint8_t>(verdict)),
                            std::memory_order_release);
    return verdict;
}

bool FootprintVerdicts::mixedDiskIsFree(const Index &cell, const Position &center_m) const
{
    // The disk's cells are those of its bounding box whose two axis terms sum to less than the radius squared, as
    // forEachRowOfDisk() finds them, and all of them lie among the cells the disk may overlap: it fails when one of
    // the cells there that are not known free is one of them. Those lie in the rows marked only.
    const GridGeometry &grid = map_.geometry();
    const Index low = grid.indexOf(center_m - Position::Constant(radius_m_));
    const Index high = grid.indexOf(center_m + Position::Constant(radius_m_));
    const double radius_squared = radius_m_ * radius_m_;
    const std::uint32_t blocked_rows = blocked_rows_[grid.linear(cell)].load(std::memory_order_relaxed);
    for (int offset = 0; offset < static_cast<int>(rows_.size()); ++offset)
    {
        const int row = cell.y() + offset - reach_rows_;
        const bool marked = offset >= kMarkedRows || (blocked_rows >> offset & 1u) != 0;
        if (!marked || row < low.y() || row > high.y())
            continue;
        const double row_term = squaredAxisDistanceToCell(grid.origin().y(), grid.resolution(), row, center_m.y());
        const int first = std::max(cell.x() - rows_[static_cast<std::size_t>(offset)].may, low.x());
        const int last = std::min(cell.x() + rows_[static_cast<std::size_t>(offset)].may, high.x());
        const std::size_t row_start = grid.linear(Index(0, row));
        for (int column = first; column <= last; ++column)
            if (map_.stateOfLinear(row_start + static_cast<std::size_t>(column)) != CellState::Free &&
                squaredAxisDistanceToCell(grid.origin().x(), grid.resolution(), column, center_m.x()) + row_term <
                    radius_squared)
                return false;
    }
    return true;
}

void FootprintVerdicts::forget() const
{
    const std::lock_guard<std::mutex> lock(forgetting_);
    advanceEpoch();
}

FootprintVerdicts::Verdict FootprintVerdicts::workOut(const Index &cell, std::uint32_t &blocked_rows) const
{
    const GridGeometry &grid = map_.geometry();
    if (map_.state(cell) != CellState::Free)
        return Verdict::Blocked;
    bool mixed = false;
    for (int dy = -reach_rows_; dy <= reach_rows_; ++dy)
    {
        const int run_row = dy + reach_rows_;
        const RowRuns &runs = rows_[static_cast<std::size_t>(run_row)];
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
                if (dy + reach_rows_ < kMarkedRows)
                    blocked_rows |= std::uint32_t{1} << (dy + reach_rows_);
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
