#include "ViewpointCover.hpp"

#include <algorithm>

namespace nbv
{
namespace
{
/// Heap order: the larger gain on top, the lower index first among equals (so picks do not depend on the heap).
bool lessPromising(const std::pair<std::size_t, std::size_t> &a, const std::pair<std::size_t, std::size_t> &b)
{
    return a.first < b.first || (a.first == b.first && a.second > b.second);
}

}  // namespace

ViewpointCover::ViewpointCover(const World &world, const std::vector<std::uint8_t> &reachable,
                               const std::vector<Position> &candidates, const ObservabilityModel &model)
  : observable_(reachable), covered_(reachable.size(), 0)
{
    // Each candidate's cells, once each (a stamp per cell says whether this candidate has them already), then as
    // runs over the box that holds them.
    const GridGeometry &grid = world.geometry();
    std::vector<std::uint32_t> stamp(reachable.size(), 0);
    run_offsets_.push_back(0);
    for (std::size_t index = 0; index < candidates.size(); ++index)
    {
        const auto id = static_cast<std::uint32_t>(index + 1);
        Index low(grid.width(), grid.height()), high(-1, -1);
        forEachVisibleCell(world, candidates[index], model,
                           [&](std::size_t cell)
                           {
                               if (stamp[cell] == id)
                                   return;
                               stamp[cell] = id;
                               observable_[cell] = 1;
                               const Index at = grid.indexOfLinear(cell);
                               low = low.cwiseMin(at);
                               high = high.cwiseMax(at);
                           });
        appendRuns(grid, stamp, id, low, high);
        run_offsets_.push_back(runs_.size());
    }
    runs_.shrink_to_fit();
    observable_cells_ = static_cast<std::size_t>(std::count(observable_.begin(), observable_.end(), 1));
    for (std::size_t index = 0; index < candidates.size(); ++index)
        heap_.emplace_back(gainOf(index), index);
    std::make_heap(heap_.begin(), heap_.end(), lessPromising);
}

void ViewpointCover::appendRuns(const GridGeometry &grid, const std::vector<std::uint32_t> &stamp, std::uint32_t id,
                                const Index &low, const Index &high)
{
    for (int y = low.y(); y <= high.y(); ++y)
        for (int x = low.x(); x <= high.x(); ++x)
        {
            const auto cell = static_cast<std::uint32_t>(grid.linear(Index(x, y)));
            if (stamp[cell] != id)
                continue;
            if (!runs_.empty() && runs_.size() > run_offsets_.back() &&
                runs_.back().first + runs_.back().length == cell)
                ++runs_.back().length;
            else
                runs_.push_back({cell, 1});
        }
}

std::size_t ViewpointCover::gainOf(std::size_t index) const
{
    std::size_t gain = 0;
    forEachCellSeenBy(index, [&](std::size_t cell) { gain += covered_[cell] == 0; });
    return gain;  // every cell a candidate sees is observable
}

void ViewpointCover::take(std::size_t index)
{
    forEachCellSeenBy(index,
                      [&](std::size_t cell)
                      {
                          if (!covered_[cell])
                          {
                              covered_[cell] = 1;
                              ++covered_cells_;
                          }
                      });
}

std::vector<std::size_t> ViewpointCover::takeUntil(std::size_t target_cells)
{
    std::vector<std::size_t> taken;
    while (covered_cells_ < target_cells && !heap_.empty())
    {
        std::pop_heap(heap_.begin(), heap_.end(), lessPromising);
        const std::size_t index = heap_.back().second;
        const std::size_t gain = gainOf(index);
        heap_.pop_back();
        if (gain == 0)
            continue;  // it sees nothing new, and never will
        // The recounted gain is exact; when it still beats every other (stale, so upper-bound) gain, it is the best.
        if (!heap_.empty() && lessPromising(std::make_pair(gain, index), heap_.front()))
        {
            heap_.emplace_back(gain, index);
            std::push_heap(heap_.begin(), heap_.end(), lessPromising);
            continue;
        }
        take(index);
        taken.push_back(index);
    }
    return taken;
}

}  // namespace nbv
