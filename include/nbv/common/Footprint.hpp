#pragma once

namespace nbv
{
/// Every clearance the system keeps from walls, derived from the robot's radius and the map's cell size, so that
/// navigation, the planners' validity checks, the start choice and the observable area agree on where the robot
/// fits. Clearances are measured as the clearance field measures them: from a cell's centre to the nearest occupied
/// cell's centre.
class Footprint
{
public:
    /// Throws std::invalid_argument naming the value when the radius or the cell size is not positive and finite.
    Footprint(double radius_m, double cell_size_m);

    /// The round body's radius (m).
    double radius() const { return radius_m_; }
    /// The cell size of the map the clearances are measured on (m).
    double cellSize() const { return cell_size_m_; }

    /// The clearance of every cell a trajectory of the local planner (DWA) passes: the radius plus a cell diagonal,
    /// rounded up to a 5 mm grain. The robot's centre may lie anywhere in its cell and an obstacle fills its own, so
    /// the gap between body and obstacle is at least this clearance less a diagonal: never negative. The grain keeps
    /// the bound off the float distances of the clearance field, so that rounding never decides whether a cell passes.
    double trackingClearance() const;
    /// The clearance of every cell of a global (A*) path: one grain more than trackingClearance(), so that the local
    /// planner can follow a path between its cell centres.
    double pathClearance() const;
    /// Where the robot already stands closer to a wall than that (a wall just seen), it may still leave through
    /// cells no closer than this: the radius plus a centimetre.
    double escapeClearance() const;
    /// The radius of the disk that fits wherever navigation can take the robot's centre: pathClearance() less half a
    /// cell (a cell centre to the faces of the cells around it), never less than the body. Planners check their
    /// states with it, and the observable area places the robot with it, so that a view a planner chooses is one
    /// that navigation can reach.
    double navigationRadius() const;
    /// The clearance a drawn start keeps: the radius plus 0.15 m of room to turn in.
    double startClearance() const;
    /// How far from a view pose frontier cells count for it: the navigation radius plus 0.1 m, as a robot whose
    /// body stands on known free space sees the frontier just beyond its edge.
    double frontierReach() const;
    /// How far beyond a footprint's edge frontier cells count for a view pose (m).
    static double frontierMargin();

private:
    double radius_m_;
    double cell_size_m_;
};

}  // namespace nbv
