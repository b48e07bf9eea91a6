#pragma once

namespace nbv
{
/// Every clearance the system keeps from walls, derived from the robot's radius, so that navigation, the planners'
/// validity checks, the start choice and the observable area agree on where the robot fits. Clearances are measured as
/// the clearance field (ClearanceMap) measures them: from a point, or a cell's centre, to the nearest point of an
/// occupied cell's square. They are exact distances, so a door of 0.6 m lets the 0.2 m robot through at any cell size
/// up to 0.1 m, and a corridor two cells wide qualifies on a coarse grid.
class Footprint
{
public:
    /// Throws std::invalid_argument naming the value when the radius or the cell size is not positive and finite.
    Footprint(double radius_m, double cell_size_m);

    /// The round body's radius (m).
    double radius() const { return radius_m_; }
    /// The cell size of the map the clearances are measured on (m), so that a planner can check that a footprint
    /// belongs to its map; the clearances themselves do not depend on it.
    double cellSize() const { return cell_size_m_; }

    /// The clearance every point of a trajectory of the local planner (DWA) keeps, checked point by point
    /// (ClearanceMap::keepsClearance): the radius plus a centimetre, so the body never touches a wall.
    double trackingClearance() const;
    /// The clearance of every cell of a global (A*) path, at its centre: the radius plus 4 cm, the room the local
    /// planner has to follow a path between cell centres. A 0.6 m door leaves at least 0.25 m at the centre of some
    /// cell across it at every cell size up to 0.1 m.
    double pathClearance() const;
    /// Where the robot already stands closer to a wall than that (a wall just seen), it may still leave through
    /// cells no closer than this: the radius plus a centimetre.
    double escapeClearance() const;
    /// The radius of the disk that is free wherever navigation can take the robot's centre: pathClearance(), never
    /// less than the body. Planners check their states with it, and the observable area places the robot with it,
    /// so that a view a planner chooses is one that navigation can reach.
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
