#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"

namespace octomap
{
class OcTree;
}  // namespace octomap

namespace nbv
{
class SliceOctreeWriter;

/// OctoMap's sensor model (the defaults are OctoMap's own).
struct SensorModel
{
    double probability_hit{0.7};      ///< occupancy probability a beam's end cell gets from one hit
    double probability_miss{0.4};     ///< the same for a cell a beam passes through
    double clamping_min{0.1192};      ///< probabilities are clamped to [clamping_min, clamping_max]
    double clamping_max{0.971};       ///< (see clamping_min)
    double occupancy_threshold{0.5};  ///< above it a known cell is occupied, at or below it free
};

/// The robot's map: an octomap::OcTree is the source of truth (it is what gets saved, and what FCL collides with),
/// and a dense 2D slice of it at the robot's height answers the planners' hot queries in constant time.
///
/// Every write goes through insertScan(), which updates the slice and then writes to the octree exactly those cells
/// whose clamped log-odds changed, so the two always hold the same value for every cell of the slice.
/// A cell that was never observed is unknown, with the prior probability 0.5.
class OccupancyMap
{
public:
    /// An empty (all unknown) map over `bounds`, whose resolution is also the octree's. Throws
    /// std::invalid_argument when the bounds reach beyond the octree's key range, 2^15 cells from (0, 0) each way
    /// (+-1638.4 m at 0.05 m), where its keys would wrap onto other cells.
    explicit OccupancyMap(const GridGeometry &bounds, const SensorModel &model = {});
    ~OccupancyMap();
    /// Maps move (the octree goes along); they do not copy.
    OccupancyMap(OccupancyMap &&) noexcept;
    /// (see the move constructor)
    OccupancyMap &operator=(OccupancyMap &&) noexcept;

    /// Reads a map written by save(): `.bt` (OctoMap binary: free / occupied only) or `.ot` (full probabilities).
    /// The slice covers the tree's horizontal extent at the layer z in [0, resolution). Throws std::runtime_error
    /// naming the file and the reason when it cannot be read.
    static OccupancyMap load(const std::string &path);
    /// Writes the octree as `.bt` or `.ot`, by extension. Throws std::runtime_error naming the file on failure.
    void save(const std::string &path) const;

    /// Integrates one scan taken at `T_world_sensor`: every beam clears the cells it passes and marks its end cell
    /// occupied; a beam without a return clears up to the maximum range; a dropout (NaN) does nothing. A cell is
    /// updated at most once per scan, and a hit wins over a miss (as in OctoMap's insertPointCloud). Returns the cells
    /// whose state changed.
    const std::vector<Index> &insertScan(const Pose2 &T_world_sensor, const LaserScan &scan);

    /// Sets one cell outright: Free and Occupied take the clamping values of the sensor model, Unknown removes the
    /// cell from the octree. For maps that come from elsewhere (a grid in memory, a hand-made test map); scans go
    /// through insertScan(). Throws std::out_of_range for a cell outside the map.
    void setCellState(const Index &cell, CellState state);

    /// Takes from `other`, a map over the same grid, each of `cells` (linear indices) that `other` knows with more
    /// certainty than this map does (a larger |log-odds|): how two robots' maps merge when they meet. Merging again,
    /// or in the other order, changes nothing more. Returns the cells whose state changed. Throws
    /// std::invalid_argument when the grids differ.
    const std::vector<Index> &mergeCells(const OccupancyMap &other, const std::vector<std::uint32_t> &cells);

    /// The slice's grid.
    const GridGeometry &geometry() const { return geometry_; }
    /// Its cell size, also the octree's (m).
    double resolution() const { return geometry_.resolution(); }
    /// The sensor model scans are integrated with.
    const SensorModel &sensorModel() const { return model_; }
    /// The octree behind the map, shared so that FCL can collide with it without a copy.
    std::shared_ptr<const octomap::OcTree> octree() const;

    /// Occupancy probability of a cell; 0.5 for unknown cells and for cells outside the map.
    double probability(const Index &cell) const;
    /// The probability of the cell holding a position.
    double probabilityAt(const Position &position_m) const { return probability(geometry_.indexOf(position_m)); }
    /// State of a cell; Unknown outside the map.
    CellState state(const Index &cell) const
    {
        return geometry_.contains(cell) ? static_cast<CellState>(state_[geometry_.linear(cell)]) : CellState::Unknown;
    }
    /// The state of the cell holding a position.
    CellState stateAt(const Position &position_m) const { return state(geometry_.indexOf(position_m)); }
    /// State of a cell by its row-major index inside the map (for ray walks that already have it).
    CellState stateOfLinear(std::size_t cell) const { return static_cast<CellState>(state_[cell]); }
    /// Every cell's state (a CellState value), row-major like the slice's grid: for a host that reads the whole map
    /// at once (the Python module's view of it). Valid while the map lives; insertScan() changes it in place.
    const std::vector<std::uint8_t> &states() const { return state_; }
    /// Clamped log-odds of a known cell (0 for unknown cells).
    float logOdds(const Index &cell) const;
    /// The same by a cell's row-major index inside the map.
    float logOddsOfLinear(std::size_t cell) const { return log_odds_[cell]; }
    /// A known-free cell with at least one unknown 4-neighbour inside the map.
    bool isFrontier(const Index &cell) const;
    /// All frontier cells, row by row.
    std::vector<Index> frontierCells() const;
    /// How many there are: frontierCells().size() without the list.
    std::size_t frontierCellCount() const;
    /// Number of known (free or occupied) cells, and their area in square metres.
    std::size_t knownCellCount() const { return known_cells_; }
    /// (see knownCellCount)
    double knownArea() const { return static_cast<double>(known_cells_) * geometry_.cellArea(); }
    /// Counts the changes: it grows with every insertScan() and setCellState(), so a reader can cache what it
    /// derives from the map and know when to derive it again.
    std::uint64_t revision() const { return revision_; }

private:
    OccupancyMap(const GridGeometry &bounds, std::shared_ptr<octomap::OcTree> tree, const SensorModel &model);
    void rebuildSliceFromTree();
    /// Calls visit(row, below, here, above) with each row's states and its neighbour rows' (the row itself where
    /// there is none).
    template <typename Visitor>
    void forEachRowOfStates(Visitor &&visit) const;
    /// The same for one row.
    template <typename Visitor>
    void visitRowOfStates(int row, Visitor &&visit) const;
    void markBeam(const Position &origin_m, const Position &end_m, bool hit);
    void markHit(std::size_t cell, std::uint32_t free_stamp);
    void applyUpdate(std::size_t cell, bool hit);

    GridGeometry geometry_;
    SensorModel model_;
    std::shared_ptr<octomap::OcTree> tree_;
    std::unique_ptr<SliceOctreeWriter> writer_;
    Eigen::Vector2i key_offset_{0, 0};  // octree key of slice cell (0, 0)
    std::uint16_t slice_key_z_{0};

    std::vector<float> log_odds_;
    std::vector<std::uint8_t> state_;  // CellState per cell
    std::size_t known_cells_{0};
    std::uint64_t revision_{0};
    float hit_log_{0.f}, miss_log_{0.f}, clamp_min_log_{0.f}, clamp_max_log_{0.f}, threshold_log_{0.f};
    float saturated_free_log_{0.f};  // a miss cannot change a cell at this value (NaN when no value qualifies)

    // Per-scan de-duplication: a cell touched by the current scan carries (scan id << 1) | hit.
    std::uint32_t scan_id_{0};
    std::vector<std::uint32_t> touched_in_scan_;
    std::vector<std::size_t> touched_cells_;
    std::vector<Index> changed_cells_;
};

}  // namespace nbv
