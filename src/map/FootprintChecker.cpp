#include "nbv/map/FootprintChecker.hpp"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nbv
{
struct FootprintChecker::FclObjects
{
    fcl::CollisionObjectd octree;
    fcl::CollisionObjectd footprint;
    double slice_center_z_m;
    double height_m;
    double occupied_log_odds;  // FCL's threshold: a leaf at or above it is occupied
};

namespace
{
/// The cylinder is slightly shorter than one voxel so that it touches only the slice layer of the octree.
constexpr double kFootprintHeightFraction = 0.8;
/// How much farther than the footprint's radius (in cells) a voxel must be for FCL to be known to miss it: far above
/// the tolerance of FCL's GJK and the rounding of its transforms, far below what would keep FCL busy needlessly.
constexpr double kFclMarginCells = 1e-3;

/// Narrows [enter, leave], a range of the parameter t of the segment a + t (b - a) along one axis, to where the
/// segment lies in the slab [low, high] of that axis; false when nothing is left.
bool clipToSlab(double a, double b, double low, double high, double &enter, double &leave)
{
    const double delta = b - a;
    if (delta == 0.0)
        return a >= low && a <= high && enter <= leave;
    const double t_low = (low - a) / delta;
    const double t_high = (high - a) / delta;
    enter = std::max(enter, std::min(t_low, t_high));
    leave = std::min(leave, std::max(t_low, t_high));
    return enter <= leave;
}

/// Whether the segment from `a` to `b` meets the box [low, high].
bool segmentMeetsBox(const Position &a, const Position &b, const Position &low, const Position &high)
{
    double enter = 0.0;
    double leave = 1.0;
    return clipToSlab(a.x(), b.x(), low.x(), high.x(), enter, leave) &&
           clipToSlab(a.y(), b.y(), low.y(), high.y(), enter, leave);
}

/// The distance from `point` to the segment from `a` to `b`.
double distanceToSegment(const Position &point, const Position &a, const Position &b)
{
    const Position delta = b - a;
    const double length_squared = delta.squaredNorm();
    const double t = length_squared > 0.0 ? std::clamp((point - a).dot(delta) / length_squared, 0.0, 1.0) : 0.0;
    return (point - (a + t * delta)).norm();
}

/// Whether the segment from `a` to `b` comes within `reach` of the square [low, high]: whether it meets the square
/// grown by `reach`, the union of two boxes and four disks at the corners.
bool segmentComesWithin(const Position &a, const Position &b, const Position &low, const Position &high, double reach)
{
    if (segmentMeetsBox(a, b, low - Position(reach, 0.0), high + Position(reach, 0.0)) ||
        segmentMeetsBox(a, b, low - Position(0.0, reach), high + Position(0.0, reach)))
        return true;
    for (const Position &corner : {low, high, Position(low.x(), high.y()), Position(high.x(), low.y())})
        if (distanceToSegment(corner, a, b) < reach)
            return true;
    return false;
}

/// True when the voxel of a slice cell may be one FCL collides with: known and at or above FCL's threshold.
bool mayCollide(const OccupancyMap &map, std::size_t cell, double occupied_log_odds)
{
    return map.stateOfLinear(cell) != CellState::Unknown &&
           static_cast<double>(map.logOddsOfLinear(cell)) >= occupied_log_odds;
}

/// The range of the segment from `a` to `b` along x where its y lies in [low_y, high_y]; false when it has none.
bool xRangeWhereYWithin(const Position &a, const Position &b, double low_y, double high_y, double &min_x, double &max_x)
{
    double enter = 0.0;
    double leave = 1.0;
    if (!clipToSlab(a.y(), b.y(), low_y, high_y, enter, leave))
        return false;
    const double x_enter = a.x() + enter * (b.x() - a.x());
    const double x_leave = a.x() + leave * (b.x() - a.x());
    min_x = std::min(x_enter, x_leave);
    max_x = std::max(x_enter, x_leave);
    return true;
}

}  // namespace

FootprintChecker::FootprintChecker(const OccupancyMap &map, double radius_m) : map_(map), radius_m_(radius_m)
{
    if (!(radius_m > 0.0))
        throw std::invalid_argument("footprint radius must be positive, got " + std::to_string(radius_m));
    const double resolution = map.resolution();
    auto tree = std::make_shared<fcl::OcTreed>(map.octree());
    auto cylinder = std::make_shared<fcl::Cylinderd>(radius_m, kFootprintHeightFraction * resolution);
    fcl_ = std::unique_ptr<FclObjects>(new FclObjects{fcl::CollisionObjectd(tree), fcl::CollisionObjectd(cylinder),
                                                      0.5 * resolution, kFootprintHeightFraction * resolution,
                                                      static_cast<double>(map.octree()->getOccupancyThresLog())});
    verdicts_ = std::make_unique<FootprintVerdicts>(map, radius_m);
}

FootprintChecker::~FootprintChecker() = default;

bool FootprintChecker::isKnownFree(const Position &center_m) const
{
    const GridGeometry &grid = map_.geometry();
    const Position margin = Position::Constant(radius_m_);
    if (!grid.containsPoint(center_m - margin) || !grid.containsPoint(center_m + margin))
        return false;
    // Inside the map now: the cell's verdict, and the disk's own test only where the centre's place in it matters.
    const Index cell = grid.indexOf(center_m);
    switch (verdicts_->of(cell))
    {
        case FootprintVerdicts::Verdict::Free:
            return true;
        case FootprintVerdicts::Verdict::Blocked:
            return false;
        case FootprintVerdicts::Verdict::Mixed:
            break;
    }
    return verdicts_->mixedDiskIsFree(cell, center_m);
}

bool FootprintChecker::collidesWithOctree(const Position &center_m) const
{
    if (surelyClearOfOctree(center_m, center_m))
        return false;
    fcl_->footprint.setTranslation(fcl::Vector3d(center_m.x(), center_m.y(), fcl_->slice_center_z_m));
    fcl_->footprint.computeAABB();
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&fcl_->footprint, &fcl_->octree, request, result);
    return result.isCollision();
}

bool FootprintChecker::sweepCollidesWithOctree(const Position &from_m, const Position &to_m) const
{
    const Position delta = to_m - from_m;
    const double length = delta.norm();
    if (length < 1e-9 || surelyClearOfOctree(from_m, to_m))
        return false;
    const Position middle = 0.5 * (from_m + to_m);
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translate(fcl::Vector3d(middle.x(), middle.y(), fcl_->slice_center_z_m));
    pose.rotate(Eigen::AngleAxisd(std::atan2(delta.y(), delta.x()), fcl::Vector3d::UnitZ()));
    fcl::CollisionObjectd sweep(std::make_shared<fcl::Boxd>(length, 2.0 * radius_m_, fcl_->height_m), pose);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&sweep, &fcl_->octree, request, result);
    return result.isCollision();
}

bool FootprintChecker::surelyClearOfOctree(const Position &from_m, const Position &to_m) const
{
    // FCL collides the footprint's layer of the octree only, whose voxels are the slice's cells (the layers above
    // and below lie a tenth of a cell away, outside the shapes' bounding boxes), and unknown cells have no voxel.
    // The rows and columns near the segment, one more each side for rounding; any outside the map: ask FCL.
    const GridGeometry &grid = map_.geometry();
    const double reach = radius_m_ + kFclMarginCells * grid.resolution();
    const Index low = grid.indexOf(from_m.cwiseMin(to_m) - Position::Constant(reach)) - Index(1, 1);
    const Index high = grid.indexOf(from_m.cwiseMax(to_m) + Position::Constant(reach)) + Index(1, 1);
    if (!grid.contains(low) || !grid.contains(high))
        return false;
    for (int row = low.y(); row <= high.y(); ++row)
    {
        const double row_low = grid.origin().y() + row * grid.resolution();
        double min_x = 0.0;
        double max_x = 0.0;
        if (!xRangeWhereYWithin(from_m, to_m, row_low - reach, row_low + grid.resolution() + reach, min_x, max_x))
            continue;
        const int first = std::max(low.x(), grid.indexOf(Position(min_x - reach, row_low)).x() - 1);
        const int last = std::min(high.x(), grid.indexOf(Position(max_x + reach, row_low)).x() + 1);
        const std::size_t row_start = grid.linear(Index(0, row));
        for (int column = first; column <= last; ++column)
        {
            if (!mayCollide(map_, row_start + static_cast<std::size_t>(column), fcl_->occupied_log_odds))
                continue;
            const Position cell_low = grid.origin() + Index(column, row).cast<double>() * grid.resolution();
            if (segmentComesWithin(from_m, to_m, cell_low, cell_low + Position::Constant(grid.resolution()), reach))
                return false;
        }
    }
    return true;
}

}  // namespace nbv
