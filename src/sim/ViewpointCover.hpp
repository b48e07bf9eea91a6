#pragma once

#include <cstdint>
#include <vector>

#include "nbv/sim/ExplorationMetrics.hpp"

namespace nbv
{
/// The observable area as a set-cover problem: each candidate viewpoint sees a set of world cells (the laser model of
/// ObservableArea, all around), and the cells to cover are the observable ones, exactly as ObservableArea counts
/// them on the world's grid. Picks are greedy, the viewpoint that adds the most uncovered cells first, found lazily
/// (a candidate's gain can only shrink, so a stale gain is an upper bound and only the best ones are recounted). The
/// laser is cast once per candidate: its visible cells are kept as runs along the grid's rows (a view in the open is
/// a disk of a few hundred rows, not of a hundred thousand cells).
class ViewpointCover
{
public:
    /// `reachable` as reachableWorldCells() gives it; the candidates are observationViewpoints().
    ViewpointCover(const World &world, const std::vector<std::uint8_t> &reachable,
                   const std::vector<Position> &candidates, const ObservabilityModel &model);

    /// How many world cells are observable: seen from some candidate, or reachable.
    std::size_t observableCells() const { return observable_cells_; }
    /// Calls `visit(cell)` once with the linear index of every world cell candidate `index` sees.
    template <typename Visitor>
    void forEachCellSeenBy(std::size_t index, Visitor &&visit) const
    {
        for (std::size_t run = run_offsets_[index]; run < run_offsets_[index + 1]; ++run)
            for (std::uint32_t cell = runs_[run].first; cell < runs_[run].first + runs_[run].length; ++cell)
                visit(static_cast<std::size_t>(cell));
    }
    /// True for an observable world cell (linear index).
    bool isObservable(std::size_t cell) const { return observable_[cell] != 0; }
    /// How many of them the viewpoints taken so far see.
    std::size_t coveredCells() const { return covered_cells_; }
    /// Takes candidate `index` (the robot's start, which it sees from anyway).
    void take(std::size_t index);
    /// Takes the best candidates, one by one, until at least `target_cells` are covered or no candidate adds a
    /// cell; returns the indices taken, in order.
    std::vector<std::size_t> takeUntil(std::size_t target_cells);

private:
    /// The observable cells `index` sees that are not covered yet.
    std::size_t gainOf(std::size_t index) const;

    /// Consecutive cells of a row: `length` cells from linear index `first`.
    struct Run
    {
        std::uint32_t first;
        std::uint32_t length;
    };
    /// Appends the runs of the cells marked `id` in `stamp` within the box [low, high].
    void appendRuns(const GridGeometry &grid, const std::vector<std::uint32_t> &stamp, std::uint32_t id,
                    const Index &low, const Index &high);

    /// The cells a candidate sees: candidate k's are the runs runs_[run_offsets_[k] .. run_offsets_[k + 1]).
    std::vector<Run> runs_;
    std::vector<std::size_t> run_offsets_;
    std::vector<std::uint8_t> observable_;  // per world cell
    std::vector<std::uint8_t> covered_;     // per world cell
    std::size_t observable_cells_{0};
    std::size_t covered_cells_{0};
    /// (gain when last counted, candidate), the best on top.
    std::vector<std::pair<std::size_t, std::size_t>> heap_;
};

}  // namespace nbv
