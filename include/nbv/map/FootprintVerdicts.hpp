#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// What the slice test of a round footprint (every cell the open disk overlaps known free) answers for a centre
/// anywhere in a cell, when the answer is the same wherever in the cell the centre lies: per cell of the map, worked
/// out the first time a centre falls in it and kept until the map changes or forget() is called.
///
/// A cell is Free when every cell that a disk centred anywhere in it could overlap is known free, Blocked when a cell
/// that is not known free lies within the disk wherever in it the centre lies, and Mixed otherwise (about three cells
/// along walls and unknown space at 0.05 m); only a Mixed cell needs the disk itself tested, and only on the rows near
/// it that hold cells that are not known free (mixedDiskIsFree()). Both sets are taken with a margin of a millionth of
/// a cell, far above the rounding of the exact test, so that a verdict never differs from it. The verdict does not look
/// at the map's edge: the caller tests that the disk lies inside first.
///
/// Safe to ask from several threads at once while the map does not change (what OMPL asks of a validity checker).
class FootprintVerdicts
{
public:
    /// What the slice test answers for centres in a cell.
    enum class Verdict : std::uint8_t
    {
        Free = 1,     ///< passes wherever in the cell the centre lies
        Blocked = 2,  ///< fails wherever in the cell the centre lies
        Mixed = 3     ///< depends on where: test the disk itself
    };

    /// Verdicts for a footprint of `radius_m` on `map`, which must outlive this object.
    FootprintVerdicts(const OccupancyMap &map, double radius_m);
    ~FootprintVerdicts();

    /// The verdict for centres in `cell`, which must lie inside the map.
    Verdict of(const Index &cell) const;
    /// For a centre in a Mixed `cell` whose footprint lies inside the map: the disk's own test, the same answer, made
    /// on the few rows near the cell that hold cells that are not known free.
    bool mixedDiskIsFree(const Index &cell, const Position &center_m) const;
    /// Forgets every verdict, as a change of the map does.
    void forget() const;

private:
    /// Per row offset from the centre's cell, the half width (cells) of the run of cells the disk may overlap and
    /// of the run it certainly overlaps, -1 for none.
    struct RowRuns
    {
        int may;
        int certain;
    };
    /// The verdict, and in `blocked_rows` bit k for each row offset k - reach_rows_ that holds a cell the disk may
    /// overlap and that is not known free (complete for a Mixed cell).
    Verdict workOut(const Index &cell, std::uint32_t &blocked_rows) const;
    /// Works the verdict out and keeps it under `epoch`.
    Verdict workOutAndKeep(const Index &cell, std::uint8_t epoch) const;
    /// Forgets the verdicts of an older map, once, whichever thread sees the change first.
    void forgetOlderMap(std::uint64_t revision) const;
    void advanceEpoch() const;

    const OccupancyMap &map_;
    double radius_m_;
    std::vector<RowRuns> rows_;  // row offsets -(size - 1) / 2 .. (size - 1) / 2
    int reach_rows_;
    // Per cell: epoch << 2 | verdict; an epoch of 0 is never current.
    std::unique_ptr<std::atomic<std::uint8_t>[]> verdicts_;
    // Per cell: the rows of workOut()'s blocked_rows.
    std::unique_ptr<std::atomic<std::uint32_t>[]> blocked_rows_;
    mutable std::mutex forgetting_;
    mutable std::atomic<std::uint64_t> revision_seen_;
    mutable std::atomic<std::uint8_t> epoch_{1};
};

// Inline: most calls end at the look-up, and the call itself would cost as much.
inline FootprintVerdicts::Verdict FootprintVerdicts::of(const Index &cell) const
{
    const std::uint64_t revision = map_.revision();
    if (revision != revision_seen_.load(std::memory_order_acquire))
        forgetOlderMap(revision);
    const std::uint8_t epoch = epoch_.load(std::memory_order_relaxed);
    const std::uint8_t stored = verdicts_[map_.geometry().linear(cell)].load(std::memory_order_acquire);
    if (stored >> 2 == epoch)
        return static_cast<Verdict>(stored & 3);
    return workOutAndKeep(cell, epoch);
}

}  // namespace nbv
