#pragma once

#include <vector>

#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// Distance from each cell centre of the map to the nearest point of an occupied cell's square, capped at a
/// maximum: what the A* planner and the local controller use to keep the robot away from walls. The map's edge is a
/// wall: the cells just outside the map count as occupied, since nothing beyond it is known to be free.
///
/// Distances are to the squares, not to their centres, so that a door of w metres leaves a body of radius r
/// (w / 2 - r) of room on each side at every cell size, however coarse.
///
/// A cell that turns occupied lowers the distances around it at once (a bounded stamp). A cell that stops being
/// occupied can only raise distances, which the stamp cannot undo, so it marks the field stale and the next
/// rebuildIfStale() recomputes it exactly (a Felzenszwalb distance transform on the lattice of half cells, linear in
/// the map size). Between the two the field is conservative: it never reports more clearance than there is.
class ClearanceMap
{
public:
    /// The field of `map` (which must outlive it), exact up to `max_distance_m`; built at once.
    ClearanceMap(const OccupancyMap &map, double max_distance_m);

    /// Distance in metres from the cell's centre, max_distance() when nothing occupied is nearer; 0 outside the map.
    double clearance(const Index &cell) const
    {
        return map_.geometry().contains(cell) ? distance_m_[map_.geometry().linear(cell)] : 0.0;
    }
    /// The clearance of the cell holding a position.
    double clearanceAt(const Position &position_m) const { return clearance(map_.geometry().indexOf(position_m)); }
    /// A lower bound on the distance from the point itself to the nearest occupied square: the clearance of its cell
    /// less the point's offset from the cell's centre (never negative).
    double clearanceBoundAt(const Position &position_m) const;
    /// The distance from the point itself to the nearest occupied square or the map's edge, found among the cells
    /// around it (capped at max_distance(); never more than there is).
    double distanceAt(const Position &position_m) const;
    /// True when no occupied square (and no cell outside the map) lies within `clearance_m` of the point: the test
    /// a round body of that radius passes. Decided from the field where it is clear-cut, and cell by cell near the
    /// threshold.
    bool keepsClearance(const Position &position_m, double clearance_m) const;
    /// The cap on distances (m).
    double maxDistance() const { return max_distance_m_; }

    /// Folds in the cells whose state a scan changed (OccupancyMap::insertScan's answer).
    void update(const std::vector<Index> &changed_cells);
    /// Recomputes the whole field if a cell stopped being occupied since the last rebuild.
    void rebuildIfStale();
    /// Recomputes the whole field now.
    void rebuild();

private:
    void stampObstacle(const Index &cell);

    const OccupancyMap &map_;
    double max_distance_m_;
    std::vector<float> distance_m_;
    std::vector<Index> disk_offsets_;  // cells whose square lies within max distance of a cell's centre
    std::vector<float> disk_distances_m_;
    bool stale_{false};
};

}  // namespace nbv
