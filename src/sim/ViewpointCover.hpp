#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "nbv/sim/ExplorationMetrics.hpp"

namespace nbv
{
/// The observable area as a set-cover problem: each candidate viewpoint sees a set of world cells (the laser model of
/// ObservableArea, all around), and the cells to cover are the observable ones, exactly as ObservableArea counts
/// them on the world's grid. Picks are greedy, the viewpoint that adds the most uncovered cells first, found lazily
/// (a candidate's gain can only shrink, so a stale gain is an upper bound and only the best ones are recounted). The
/// laser is cast once per candidate: its visible cells are kept, each once (some 10 to 50 MB on the bundled maps).
class ViewpointCover
{
public:
    /// `reachable` as reachableWorldCells() gives it; the candidates are observationViewpoints().
    ViewpointCover(const World &world, const std::vector<std::uint8_t> &reachable,
                   const std::vector<Position> &candidates, const ObservabilityModel &model);

    /// How many world cells are observable: seen from some candidate, or reachable.
    std::size_t observableCells() const { return observable_cells_; }
    /// The world cells (linear indices) candidate `index` sees, each once: [first, second).
    std::pair<const std::uint32_t *, const std::uint32_t *> visibleCells(std::size_t index) const
    {
        return {visible_.data() + offsets_[index], visible_.data() + offsets_[index + 1]};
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

    /// The cells a candidate sees, each once: candidate k's are visible_[offsets_[k] .. offsets_[k + 1]).
    std::vector<std::uint32_t> visible_;
    std::vector<std::size_t> offsets_;
    std::vector<std::uint8_t> observable_;  // per world cell
    std::vector<std::uint8_t> covered_;     // per world cell
    std::size_t observable_cells_{0};
    std::size_t covered_cells_{0};
    /// (gain when last counted, candidate), the best on top.
    std::vector<std::pair<std::size_t, std::size_t>> heap_;
};

}  // namespace nbv
