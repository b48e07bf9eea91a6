#pragma once

#include <vector>

#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// Distance from each cell centre of the map to the nearest occupied cell centre, capped at a maximum: what the
/// A* planner and the local controller use to keep the robot away from walls. The map's edge is a wall: the cells
/// just outside the map count as occupied, since nothing beyond it is known to be free.
///
/// A cell that turns occupied lowers the distances around it at once (a bounded stamp). A cell that stops being
/// occupied can only raise distances, which the stamp cannot undo, so it marks the field stale and the next
/// rebuildIfStale() recomputes it exactly (a Felzenszwalb distance transform, linear in the map size). Between the
/// two the field is conservative: it never reports more clearance than there is.
class ClearanceMap
{
public:
    /// The field of `map` (which must outlive it), exact up to `max_distance_m`; built at once.
    ClearanceMap(const OccupancyMap &map, double max_distance_m);

    /// Distance in metres, max_distance() when nothing occupied is nearer; 0 outside the map.
    double clearance(const Index &cell) const
    {
        return map_.geometry().contains(cell) ? distance_m_[map_.geometry().linear(cell)] : 0.0;
    }
    /// The clearance of the cell holding a position.
    double clearanceAt(const Position &position_m) const { return clearance(map_.geometry().indexOf(position_m)); }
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
    std::vector<Index> disk_offsets_;  // cells within max distance of a cell, with their distance
    std::vector<float> disk_distances_m_;
    bool stale_{false};
};

}  // namespace nbv
