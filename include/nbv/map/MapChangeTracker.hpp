#pragma once

#include <cstdint>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/Types.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// A box of cells of a grid, both corners included.
struct CellBox
{
    Index low{0, 0};   ///< the corner of the smallest x and y
    Index high{0, 0};  ///< the corner of the largest x and y
};

/// Which parts of a map changed since it was last looked at, for structures kept up to date incrementally (the
/// frontier clusters and the travel lattice of tour_nbv): the map is cut into square blocks of cells, and a block
/// changed when a cell of it holds another state (free, occupied, unknown) than in the copy kept at the last call.
///
/// It asks nothing of the map's writers, so it sees every change whoever made it (a scan, a host's own edit, a map
/// replaced by another of the same grid). Finding the changed blocks compares the states row by row with the copy,
/// a memory-speed pass of a byte per cell (about 0.1 ms for 10^6 cells); everything done with the blocks is
/// proportional to what changed.
class MapChangeTracker
{
public:
    /// Blocks of `block_cells` x `block_cells` cells (32 by default: 1.6 m at 0.05 m). Throws std::invalid_argument
    /// for a block of no cells.
    explicit MapChangeTracker(int block_cells = 32);

    /// The blocks of `map` that changed since the last call, each as the box of its cells (clipped to the map).
    /// At the first call, after forget(), or when the map's grid is another (other size, cell size or origin), every
    /// block is changed and wholeMapChanged() says so.
    std::vector<CellBox> changes(const OccupancyMap &map);
    /// True when the last changes() returned the whole map because there was no copy of this grid to compare with.
    bool wholeMapChanged() const { return whole_map_changed_; }
    /// Forgets the copy: the next changes() returns the whole map.
    void forget();

private:
    bool sameGrid(const GridGeometry &grid) const;

    int block_cells_;
    GridGeometry grid_;
    bool has_copy_{false};
    bool whole_map_changed_{false};
    std::vector<std::uint8_t> copy_;
};

}  // namespace nbv
