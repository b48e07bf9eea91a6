#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "nbv/common/Types.hpp"
#include "nbv/map/MapChangeTracker.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// A piece of a frontier small enough to be seen from one place: 8-connected frontier cells whose extent along
/// each axis is at most the clusters' max_extent_m (a longer frontier is cut into pieces).
struct FrontierCluster
{
    /// Never reused: a cluster that the map changes is replaced by new ones with new ids, so a value computed for
    /// an id (a travel time, a viewpoint) stays true of that cluster for as long as the id exists.
    std::uint32_t id{0};
    std::vector<Index> cells;       ///< its frontier cells
    Position centroid_m{0.0, 0.0};  ///< their mean position
    Position middle_m{0.0, 0.0};    ///< the cell nearest to the centroid: a place on the frontier to aim at
};

/// The unknown area (m^2) that lies beyond `cluster`: the unknown cells connected to its cells through unknown cells
/// (4-connected) within `radius_m` of its middle, leaving out those next to an occupied cell (8-connected). Large
/// behind a frontier into unexplored space; none behind the frontier cells that line a wall whose surface the laser
/// partly missed, where the unknown cells are the wall's own and no view would make more of them.
double unknownAreaBeyond(const OccupancyMap &map, const FrontierCluster &cluster, double radius_m);

/// The frontier of a map as clusters, kept up to date incrementally (the frontier structure of FUEL, Zhou et al.
/// 2021, in 2D): update() re-clusters only where the map changed since the last call (MapChangeTracker blocks,
/// grown by a cell since a cell's frontier test reads its neighbours); clusters that touch a changed block are
/// dissolved and their cells, with the frontier cells of the changed blocks, clustered again. Clusters elsewhere keep
/// their ids. The result is the same as clustering the whole map afresh, up to where the cuts of long frontiers fall.
class FrontierClusters
{
public:
    /// Clusters no larger than `max_extent_m` along x and y. Throws std::invalid_argument when it is not positive.
    explicit FrontierClusters(double max_extent_m = 2.0);

    /// Brings the clusters up to date with `map`; returns true when any changed.
    bool update(const OccupancyMap &map);
    /// The clusters after the last update(), in no particular order.
    const std::vector<FrontierCluster> &clusters() const { return clusters_; }
    /// The largest extent of a cluster (m).
    double maxExtent() const { return max_extent_m_; }
    /// Forgets every cluster: the next update() clusters the whole map.
    void clear();

private:
    void dissolveAround(const OccupancyMap &map, const std::vector<CellBox> &boxes, std::vector<Index> &pool);
    void clusterPool(const OccupancyMap &map, const std::vector<Index> &pool);
    void addPieces(const GridGeometry &grid, std::vector<Index> cells);
    std::uint32_t nextStamp();

    double max_extent_m_;
    MapChangeTracker changes_;
    std::vector<FrontierCluster> clusters_;
    std::vector<std::uint32_t> owner_;  // per map cell: the id of its cluster, 0 for none
    // Per map cell, the pass that last marked it (a cell met, pooled or grouped): scratch of update() that needs no
    // clearing of the whole map, so that an update costs what changed.
    std::vector<std::uint32_t> stamps_;
    std::uint32_t last_stamp_{0};
    std::uint32_t next_id_{1};
};

}  // namespace nbv
