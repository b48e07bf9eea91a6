#include "nbv/map/OccupancyMap.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "GridAlignment.hpp"
#include "SliceOctreeWriter.hpp"
#include "nbv/common/AtomicFile.hpp"
#include "nbv/common/GridNeighbours.hpp"
#include "nbv/common/LoadError.hpp"
#include "nbv/common/RayTraversal.hpp"
#include "nbv/map/OctreeFile.hpp"

namespace nbv
{
namespace
{
/// isFrontier() for cell `column` of the row of states `here`, `below` and `above` the rows next to it (the row
/// itself where there is none), without a branch per neighbour: a scan of the whole map in a few cycles per cell.
bool isFrontierInRow(const std::uint8_t *below, const std::uint8_t *here, const std::uint8_t *above, int column,
                     int width)
{
    constexpr auto kUnknown = static_cast<std::uint8_t>(CellState::Unknown);
    const int left = column > 0 ? column - 1 : column;
    const int right = column + 1 < width ? column + 1 : column;
    return here[column] == static_cast<std::uint8_t>(CellState::Free) &&
           ((here[left] == kUnknown) | (here[right] == kUnknown) | (below[column] == kUnknown) |
            (above[column] == kUnknown));
}

std::shared_ptr<octomap::OcTree> makeTree(double resolution_m, const SensorModel &model)
{
    auto tree = std::make_shared<octomap::OcTree>(resolution_m);
    tree->setProbHit(model.probability_hit);
    tree->setProbMiss(model.probability_miss);
    tree->setClampingThresMin(model.clamping_min);
    tree->setClampingThresMax(model.clamping_max);
    tree->setOccupancyThres(model.occupancy_threshold);
    return tree;
}

SensorModel modelOf(const octomap::OcTree &tree)
{
    SensorModel model;
    model.probability_hit = tree.getProbHit();
    model.probability_miss = tree.getProbMiss();
    model.clamping_min = tree.getClampingThresMin();
    model.clamping_max = tree.getClampingThresMax();
    model.occupancy_threshold = tree.getOccupancyThres();
    return model;
}

/// OctoMap's keys hold 16 bits: coordToKey() maps a cell more than 2^15 cells from (0, 0) silently onto another
/// cell, so the slice and the tree would disagree about where it lies.
void requireWithinKeyRange(const GridGeometry &bounds, const octomap::OcTree &tree)
{
    const double half_range_cells = static_cast<double>(1u << (tree.getTreeDepth() - 1));
    const Eigen::Vector2d first = (bounds.centerOf(Index(0, 0)) / tree.getResolution()).array().floor();
    const Eigen::Vector2d last = first + Eigen::Vector2d(bounds.width() - 1, bounds.height() - 1);
    if ((first.array() < -half_range_cells).any() || (last.array() >= half_range_cells).any())
        throw std::invalid_argument("the map's bounds " + alignment::format(bounds.minCorner()) + " .. " +
                                    alignment::format(bounds.maxCorner()) + " m leave the octree's key range of +-" +
                                    alignment::format(half_range_cells * tree.getResolution()) + " m at " +
                                    alignment::format(tree.getResolution()) + " m per cell");
}

}  // namespace

OccupancyMap::OccupancyMap(const GridGeometry &bounds, const SensorModel &model)
  : OccupancyMap(bounds, makeTree(bounds.resolution(), model), model)
{
}

OccupancyMap::OccupancyMap(const GridGeometry &bounds, std::shared_ptr<octomap::OcTree> tree, const SensorModel &model)
  : geometry_(bounds), model_(model), tree_(std::move(tree))
{
    requireWithinKeyRange(bounds, *tree_);
    const octomap::OcTreeKey origin_key = tree_->coordToKey(
        bounds.centerOf(Index(0, 0)).x(), bounds.centerOf(Index(0, 0)).y(), 0.5 * bounds.resolution());
    key_offset_ = Eigen::Vector2i(origin_key[0], origin_key[1]);
    slice_key_z_ = origin_key[2];
    hit_log_ = tree_->getProbHitLog();
    miss_log_ = tree_->getProbMissLog();
    clamp_min_log_ = tree_->getClampingThresMinLog();
    clamp_max_log_ = tree_->getClampingThresMaxLog();
    threshold_log_ = tree_->getOccupancyThresLog();
    // Unknown cells hold 0, so the free clamp marks a saturated cell only below 0; and a miss must not raise it.
    saturated_free_log_ =
        clamp_min_log_ < 0.f && miss_log_ <= 0.f ? clamp_min_log_ : std::numeric_limits<float>::quiet_NaN();

    writer_ = std::make_unique<SliceOctreeWriter>(*tree_, key_offset_, slice_key_z_, bounds.width(), bounds.height());
    const std::size_t cells = geometry_.cellCount();
    log_odds_.assign(cells, 0.f);
    state_.assign(cells, static_cast<std::uint8_t>(CellState::Unknown));
    touched_in_scan_.assign(cells, 0);
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap &&) noexcept = default;
OccupancyMap &OccupancyMap::operator=(OccupancyMap &&) noexcept = default;

OccupancyMap OccupancyMap::load(const std::string &path)
{
    std::shared_ptr<octomap::OcTree> tree = loader::readOctreeFile(path);
    double min_x, min_y, min_z, max_x, max_y, max_z;
    tree->getMetricMin(min_x, min_y, min_z);
    tree->getMetricMax(max_x, max_y, max_z);
    GridGeometry bounds;
    try
    {
        bounds = GridGeometry::covering(Position(min_x, min_y), Position(max_x, max_y), tree->getResolution());
    }
    catch (const std::invalid_argument &error)
    {
        loader::fail(path, error.what());
    }
    // The map keeps several arrays of this many cells: check before allocating them.
    loader::requireWorldCells(path, bounds.width(), bounds.height(), "the map's extent");
    OccupancyMap map(bounds, tree, modelOf(*tree));
    map.rebuildSliceFromTree();
    return map;
}

void OccupancyMap::save(const std::string &path) const
{
    const bool binary = loader::endsWith(path, ".bt");
    if (!binary && !loader::endsWith(path, ".ot"))
        throw std::runtime_error("cannot write map '" + path + "': expected a .bt or .ot file name");
    // Into memory first, then to the file whole (writeFileAtomically); a binary tree with OctoMap's own header but
    // without OctoMap's writer, which prints " done." to stderr.
    std::ostringstream bytes(std::ios::out | std::ios::binary);
    bool written = true;
    if (binary)
    {
        bytes << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it "
                 "is!)\n#\nid "
              << tree_->getTreeType() << "\nsize " << tree_->size() << "\nres " << tree_->getResolution() << "\ndata\n";
        written = static_cast<bool>(tree_->writeBinaryData(bytes));
    }
    else
        written = tree_->write(bytes);
    if (!written)
        throw std::runtime_error("cannot write map '" + path + "': OctoMap refused the tree");
    writeFileAtomically(path, bytes.str());
}

std::shared_ptr<const octomap::OcTree> OccupancyMap::octree() const
{
    return tree_;
}

void OccupancyMap::rebuildSliceFromTree()
{
    known_cells_ = 0;
    for (std::size_t cell = 0; cell < geometry_.cellCount(); ++cell)
    {
        const octomap::OcTreeNode *node = tree_->search(writer_->keyOf(geometry_.indexOfLinear(cell)));
        if (node == nullptr)
            continue;
        log_odds_[cell] = node->getLogOdds();
        state_[cell] =
            static_cast<std::uint8_t>(log_odds_[cell] > threshold_log_ ? CellState::Occupied : CellState::Free);
        ++known_cells_;
    }
}

void OccupancyMap::setCellState(const Index &cell, CellState state)
{
    if (!geometry_.contains(cell))
        throw std::out_of_range("cell (" + std::to_string(cell.x()) + ", " + std::to_string(cell.y()) +
                                ") lies outside the map");
    ++revision_;
    const std::size_t linear = geometry_.linear(cell);
    const bool was_known = state_[linear] != static_cast<std::uint8_t>(CellState::Unknown);
    state_[linear] = static_cast<std::uint8_t>(state);
    if (state == CellState::Unknown)
    {
        log_odds_[linear] = 0.f;
        known_cells_ -= was_known ? 1 : 0;
        writer_->erase(cell);
        writer_->flush();
        return;
    }
    known_cells_ += was_known ? 0 : 1;
    log_odds_[linear] = state == CellState::Free ? clamp_min_log_ : clamp_max_log_;
    writer_->write(cell, log_odds_[linear]);
    writer_->flush();
}

const std::vector<Index> &OccupancyMap::mergeCells(const OccupancyMap &other, const std::vector<std::uint32_t> &cells)
{
    const bool same_grid = other.geometry_.width() == geometry_.width() &&
                           other.geometry_.height() == geometry_.height() &&
                           other.geometry_.origin() == geometry_.origin() && other.resolution() == resolution();
    if (!same_grid)
        throw std::invalid_argument("mergeCells: the maps must lie over the same grid");
    changed_cells_.clear();
    bool merged = false;
    for (const std::uint32_t cell : cells)
    {
        if (other.stateOfLinear(cell) == CellState::Unknown)
            continue;
        const float theirs = other.log_odds_[cell];
        const bool known = stateOfLinear(cell) != CellState::Unknown;
        if (known && std::abs(theirs) <= std::abs(log_odds_[cell]))
            continue;
        merged = true;
        const CellState old_state = stateOfLinear(cell);
        log_odds_[cell] = theirs;
        state_[cell] = other.state_[cell];
        known_cells_ += known ? 0 : 1;
        const Index index = geometry_.indexOfLinear(cell);
        if (stateOfLinear(cell) != old_state)
            changed_cells_.push_back(index);
        writer_->write(index, theirs);
    }
    if (merged)
    {
        ++revision_;
        writer_->flush();
    }
    return changed_cells_;
}

double OccupancyMap::probability(const Index &cell) const
{
    if (state(cell) == CellState::Unknown)
        return 0.5;
    return 1.0 / (1.0 + std::exp(-static_cast<double>(log_odds_[geometry_.linear(cell)])));
}

float OccupancyMap::logOdds(const Index &cell) const
{
    return state(cell) == CellState::Unknown ? 0.f : log_odds_[geometry_.linear(cell)];
}

template <typename Visitor>
void OccupancyMap::visitRowOfStates(int row, Visitor &&visit) const
{
    // Where a row has no neighbour row the row itself stands in: a free cell is not unknown, so it adds nothing.
    const auto width = static_cast<std::size_t>(geometry_.width());
    const std::uint8_t *here = state_.data() + static_cast<std::size_t>(row) * width;
    visit(row, row > 0 ? here - width : here, here, row + 1 < geometry_.height() ? here + width : here);
}

template <typename Visitor>
void OccupancyMap::forEachRowOfStates(Visitor &&visit) const
{
    for (int row = 0; row < geometry_.height(); ++row)
        visitRowOfStates(row, visit);
}

bool OccupancyMap::isFrontier(const Index &cell) const
{
    if (!geometry_.contains(cell))
        return false;
    bool frontier = false;
    visitRowOfStates(cell.y(), [&](int, const std::uint8_t *below, const std::uint8_t *here, const std::uint8_t *above)
                     { frontier = isFrontierInRow(below, here, above, cell.x(), geometry_.width()); });
    return frontier;
}

std::vector<Index> OccupancyMap::frontierCells() const
{
    std::vector<Index> frontier;
    forEachRowOfStates(
        [&](int row, const std::uint8_t *below, const std::uint8_t *here, const std::uint8_t *above)
        {
            for (int column = 0; column < geometry_.width(); ++column)
                if (isFrontierInRow(below, here, above, column, geometry_.width()))
                    frontier.emplace_back(column, row);
        });
    return frontier;
}

std::size_t OccupancyMap::frontierCellCount() const
{
    std::size_t count = 0;
    forEachRowOfStates(
        [&](int, const std::uint8_t *below, const std::uint8_t *here, const std::uint8_t *above)
        {
            for (int column = 0; column < geometry_.width(); ++column)
                count += isFrontierInRow(below, here, above, column, geometry_.width()) ? 1 : 0;
        });
    return count;
}

const std::vector<Index> &OccupancyMap::insertScan(const Pose2 &T_world_sensor, const LaserScan &scan)
{
    ++revision_;
    changed_cells_.clear();
    touched_cells_.clear();
    if (++scan_id_ >= (1u << 31))  // the stamp would wrap: forget every old stamp once
    {
        std::fill(touched_in_scan_.begin(), touched_in_scan_.end(), 0);
        scan_id_ = 1;
    }

    const Position origin = T_world_sensor.position();
    // A return lies on the surface of an obstacle, often exactly on a cell boundary; the occupied cell is the one
    // just behind that point, never the free cell in front of it.
    const double surface_depth_m = 1e-6 * geometry_.resolution();
    forEachBeamDirection(scan.ranges_m.size(), T_world_sensor.yaw_rad, scan.angle_min_rad, scan.angle_increment_rad,
                         [&](std::size_t beam, const Position &direction)
                         {
                             if (scan.isDropout(beam))
                                 return;
                             const bool hit = scan.isReturn(beam);
                             const double range = hit ? scan.ranges_m[beam] + surface_depth_m : scan.freeRange(beam);
                             markBeam(origin, origin + range * direction, hit);
                         });
    for (std::size_t cell : touched_cells_)
        applyUpdate(cell, (touched_in_scan_[cell] & 1u) != 0);
    writer_->flush();
    return changed_cells_;
}

void OccupancyMap::markBeam(const Position &origin_m, const Position &end_m, bool hit)
{
    // Stamps carry the scan id shifted left by one, with the lowest bit set when the cell was hit.
    const std::uint32_t free_stamp = scan_id_ << 1;
    std::uint32_t *stamps = touched_in_scan_.data();
    const float *log_odds = log_odds_.data();
    std::size_t last_cell = 0;
    const bool reached_end = traverseRayInGrid(geometry_, origin_m, end_m,
                                               [&](std::size_t cell)
                                               {
                                                   last_cell = cell;
                                                   // A miss leaves a cell at the free clamp as it is: most of a
                                                   // scan passes such cells, so skip their bookkeeping.
                                                   if (log_odds[cell] == saturated_free_log_)
                                                       return true;
                                                   if ((stamps[cell] | 1u) != (free_stamp | 1u))
                                                   {
                                                       stamps[cell] = free_stamp;
                                                       touched_cells_.push_back(cell);
                                                   }
                                                   return true;
                                               });
    if (reached_end && hit)
        markHit(last_cell, free_stamp);
}

void OccupancyMap::markHit(std::size_t cell, std::uint32_t free_stamp)
{
    if ((touched_in_scan_[cell] | 1u) != (free_stamp | 1u))
        touched_cells_.push_back(cell);
    touched_in_scan_[cell] = free_stamp | 1u;
}

void OccupancyMap::applyUpdate(std::size_t cell, bool hit)
{
    const CellState old_state = static_cast<CellState>(state_[cell]);
    const float old_value = old_state == CellState::Unknown ? 0.f : log_odds_[cell];
    // The same float arithmetic as OcTree::updateNodeLogOdds, so the slice and the tree agree bit for bit.
    const float new_value = std::clamp(old_value + (hit ? hit_log_ : miss_log_), clamp_min_log_, clamp_max_log_);
    if (old_state != CellState::Unknown && new_value == old_value)
        return;  // saturated: nothing to write

    log_odds_[cell] = new_value;
    const CellState new_state = new_value > threshold_log_ ? CellState::Occupied : CellState::Free;
    state_[cell] = static_cast<std::uint8_t>(new_state);
    if (old_state == CellState::Unknown)
        ++known_cells_;
    const Index index = geometry_.indexOfLinear(cell);
    if (new_state != old_state)
        changed_cells_.push_back(index);
    writer_->write(index, new_value);
}

}  // namespace nbv
