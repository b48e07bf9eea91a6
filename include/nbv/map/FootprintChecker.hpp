#pragma once

#include <memory>

#include "nbv/common/Types.hpp"
#include "nbv/map/FootprintVerdicts.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv
{
/// Decides whether the robot's round footprint may stand at a position of the map.
///
/// A position is free when (1) the footprint lies inside the map, (2) every slice cell it overlaps is known free
/// (FCL cannot say this: it treats unknown octree space as free) and (3) FCL finds no contact between the footprint
/// cylinder and the map's octree, which it shares without a copy. In a map built from 2D scans (3) follows from (2);
/// it matters when the octree holds 3D obstacles above or below the slice.
///
/// The slice test keeps, per cell of the map, whether it passes or fails wherever in the cell the centre lies
/// (nbv::FootprintVerdicts): most positions then cost one look-up, the same answer as the disk's own test.
class FootprintChecker
{
public:
    /// `map` must outlive the checker. Throws std::invalid_argument if the radius is not positive.
    FootprintChecker(const OccupancyMap &map, double radius_m);
    ~FootprintChecker();

    /// The footprint radius (m).
    double radius() const { return radius_m_; }
    /// The map checked against.
    const OccupancyMap &map() const { return map_; }
    /// (1) and (2) only: the cheap test on the slice.
    bool isKnownFree(const Position &center_m) const;
    /// Forgets the kept verdicts of the slice test, as a change of the map does: a planner's query starts afresh,
    /// so that its cost does not depend on the queries before it.
    void forgetVerdicts() const { verdicts_->forget(); }
    /// (3) only: FCL collision of the footprint with the octree.
    bool collidesWithOctree(const Position &center_m) const;
    /// (3) for the straight sweep of the footprint from `from_m` to `to_m`, less the disks at the two ends: one FCL
    /// query with a box as long as the segment and as wide as the footprint. With the end disks (checked as states)
    /// it covers the whole swept footprint.
    bool sweepCollidesWithOctree(const Position &from_m, const Position &to_m) const;
    /// The full test (1), (2) and (3).
    bool isFree(const Position &center_m) const { return isKnownFree(center_m) && !collidesWithOctree(center_m); }

private:
    struct FclObjects;
    /// True when no voxel that FCL counts as occupied lies within the radius, and a margin far above GJK's
    /// tolerance, of the segment from `from_m` to `to_m`: then FCL finds nothing in the disk at either end or in the
    /// box between, and need not be asked.
    bool surelyClearOfOctree(const Position &from_m, const Position &to_m) const;
    const OccupancyMap &map_;
    double radius_m_;
    std::unique_ptr<FclObjects> fcl_;
    std::unique_ptr<FootprintVerdicts> verdicts_;
};

}  // namespace nbv
