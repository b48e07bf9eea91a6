#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace nbv
{
/// The bookkeeping of a best-first search (A*, Dijkstra) over the cells of a grid, by linear index: per cell the
/// cost so far, the parent it was reached from and whether it is settled, plus a per-search mark (the cells a search
/// waits for). begin() forgets the last search in O(1): a cell's entries count only when its stamp is the search's.
/// The open list, the steps and their costs stay with the search that uses this (AStarPlanner, LatticePaths,
/// nbv_ompl::LatticeRoute).
class GridSearch
{
public:
    /// The parent of a cell reached from the search's root (the start cell, or the start state around it).
    static constexpr std::int64_t kNoParent = -1;

    /// Bookkeeping for `cell_count` cells.
    explicit GridSearch(std::size_t cell_count = 0) { resize(cell_count); }
    /// Sizes the buffers for `cell_count` cells and forgets every search.
    void resize(std::size_t cell_count);
    /// The number of cells it is sized for.
    std::size_t cellCount() const { return stamp_.size(); }

    /// Starts a new search: every cell unreached and unmarked.
    void begin();

    /// Whether the current search reached `cell`.
    bool reached(std::size_t cell) const { return stamp_[cell] == search_; }
    /// Whether the current search settled `cell` (its cost is final).
    bool settled(std::size_t cell) const { return reached(cell) && closed_[cell] != 0; }
    /// The cell's cost so far; +infinity when the search has not reached it.
    float cost(std::size_t cell) const { return reached(cell) ? cost_[cell] : std::numeric_limits<float>::infinity(); }
    /// The cell it was reached from, or kNoParent.
    std::int64_t parent(std::size_t cell) const { return parent_[cell]; }

    /// Whether reaching `cell` at `cost` would improve on what the search knows: the cell is unreached, or not
    /// settled and dearer now.
    bool wouldImprove(std::size_t cell, float cost) const
    {
        return !reached(cell) || (closed_[cell] == 0 && cost < cost_[cell]);
    }
    /// Records `cell` as reached at `cost` from `parent` (unsettled). Callers check wouldImprove() first, or lower
    /// the cost of a cell they know is open.
    void reach(std::size_t cell, float cost, std::int64_t parent)
    {
        stamp_[cell] = search_;
        closed_[cell] = 0;
        cost_[cell] = cost;
        parent_[cell] = parent;
    }
    /// wouldImprove(), then reach() when it would; true if it did.
    bool improve(std::size_t cell, float cost, std::int64_t parent)
    {
        if (!wouldImprove(cell, cost))
            return false;
        reach(cell, cost, parent);
        return true;
    }
    /// Settles a reached cell; false when it was settled already (a stale entry of the open list).
    bool settle(std::size_t cell)
    {
        if (closed_[cell] != 0)
            return false;
        closed_[cell] = 1;
        return true;
    }

    /// Marks `cell` for the current search; false when it was marked already.
    bool mark(std::size_t cell);
    /// Whether `cell` is marked in the current search.
    bool marked(std::size_t cell) const { return !mark_.empty() && mark_[cell] == search_; }

    /// The cells from the root to `cell` along the parents, both included.
    std::vector<std::size_t> pathTo(std::size_t cell) const;

private:
    std::vector<std::uint32_t> stamp_;
    std::vector<std::uint8_t> closed_;
    std::vector<float> cost_;
    std::vector<std::int64_t> parent_;
    std::vector<std::uint32_t> mark_;  // allocated by the first mark()
    std::uint32_t search_{0};
};

}  // namespace nbv
