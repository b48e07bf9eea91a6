#include "nbv/map/MapChangeTracker.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace nbv
{
MapChangeTracker::MapChangeTracker(int block_cells) : block_cells_(block_cells)
{
    if (block_cells < 1)
        throw std::invalid_argument("MapChangeTracker: block_cells must be at least 1, got " +
                                    std::to_string(block_cells));
}

void MapChangeTracker::forget()
{
    has_copy_ = false;
    copy_.clear();
}

bool MapChangeTracker::sameGrid(const GridGeometry &grid) const
{
    return has_copy_ && grid.width() == grid_.width() && grid.height() == grid_.height() &&
           grid.resolution() == grid_.resolution() && grid.origin() == grid_.origin();
}

std::vector<CellBox> MapChangeTracker::changes(const OccupancyMap &map)
{
    const GridGeometry &grid = map.geometry();
    const std::vector<std::uint8_t> &states = map.states();
    const int blocks_x = (grid.width() + block_cells_ - 1) / block_cells_;
    const int blocks_y = (grid.height() + block_cells_ - 1) / block_cells_;
    const auto boxOf = [&](int bx, int by)
    {
        const Index low(bx * block_cells_, by * block_cells_);
        const Index high(std::min(low.x() + block_cells_, grid.width()) - 1,
                         std::min(low.y() + block_cells_, grid.height()) - 1);
        return CellBox{low, high};
    };
    std::vector<CellBox> changed;
    whole_map_changed_ = !sameGrid(grid);
    if (whole_map_changed_)
    {
        for (int by = 0; by < blocks_y; ++by)
            for (int bx = 0; bx < blocks_x; ++bx)
                changed.push_back(boxOf(bx, by));
        grid_ = grid;
        copy_ = states;
        has_copy_ = true;
        return changed;
    }
    // Row by row, a block's stretch of the row against the copy's; a block found changed skips its other rows.
    std::vector<std::uint8_t> block_changed(static_cast<std::size_t>(blocks_x), 0);
    const auto width = static_cast<std::size_t>(grid.width());
    for (int by = 0; by < blocks_y; ++by)
    {
        std::fill(block_changed.begin(), block_changed.end(), 0);
        const int last_row = std::min((by + 1) * block_cells_, grid.height());
        for (int row = by * block_cells_; row < last_row; ++row)
        {
            const std::size_t row_start = static_cast<std::size_t>(row) * width;
            if (std::memcmp(states.data() + row_start, copy_.data() + row_start, width) == 0)
                continue;
            for (int bx = 0; bx < blocks_x; ++bx)
            {
                if (block_changed[bx])
                    continue;
                const std::size_t start = row_start + static_cast<std::size_t>(bx * block_cells_);
                const std::size_t length = std::min<std::size_t>(block_cells_, width - bx * block_cells_);
                block_changed[bx] = std::memcmp(states.data() + start, copy_.data() + start, length) != 0;
            }
        }
        for (int bx = 0; bx < blocks_x; ++bx)
            if (block_changed[bx])
            {
                const CellBox box = boxOf(bx, by);
                changed.push_back(box);
                for (int row = box.low.y(); row <= box.high.y(); ++row)
                {
                    const std::size_t start = static_cast<std::size_t>(row) * width + box.low.x();
                    std::memcpy(copy_.data() + start, states.data() + start, box.high.x() - box.low.x() + 1);
                }
            }
    }
    return changed;
}

}  // namespace nbv
