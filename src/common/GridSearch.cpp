#include "nbv/common/GridSearch.hpp"

#include <algorithm>

namespace nbv
{
void GridSearch::resize(std::size_t cell_count)
{
    stamp_.assign(cell_count, 0);
    closed_.assign(cell_count, 0);
    cost_.assign(cell_count, 0.f);
    parent_.assign(cell_count, kNoParent);
    mark_.clear();
    search_ = 0;
}

void GridSearch::begin()
{
    // Stamp 0 belongs to no search: when the counter wraps, every stamp is cleared once.
    if (++search_ == 0)
    {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        std::fill(mark_.begin(), mark_.end(), 0);
        search_ = 1;
    }
}

bool GridSearch::mark(std::size_t cell)
{
    if (mark_.empty())
        mark_.assign(stamp_.size(), 0);
    if (mark_[cell] == search_)
        return false;
    mark_[cell] = search_;
    return true;
}

std::vector<std::size_t> GridSearch::pathTo(std::size_t cell) const
{
    std::vector<std::size_t> cells;
    for (auto at = static_cast<std::int64_t>(cell); at != kNoParent; at = parent_[static_cast<std::size_t>(at)])
        cells.push_back(static_cast<std::size_t>(at));
    std::reverse(cells.begin(), cells.end());
    return cells;
}

}  // namespace nbv
