#include "nbv/map/FootprintChecker.hpp"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "nbv/common/GridDisk.hpp"

namespace nbv
{
struct FootprintChecker::FclObjects
{
    fcl::CollisionObjectd octree;
    fcl::CollisionObjectd footprint;
    double slice_center_z_m;
    double height_m;
};

namespace
{
/// The cylinder is slightly shorter than one voxel so that it touches only the slice layer of the octree.
constexpr double kFootprintHeightFraction = 0.8;

}  // namespace

FootprintChecker::FootprintChecker(const OccupancyMap &map, double radius_m) : map_(map), radius_m_(radius_m)
{
    if (!(radius_m > 0.0))
        throw std::invalid_argument("footprint radius must be positive, got " + std::to_string(radius_m));
    const double resolution = map.resolution();
    auto tree = std::make_shared<fcl::OcTreed>(map.octree());
    auto cylinder = std::make_shared<fcl::Cylinderd>(radius_m, kFootprintHeightFraction * resolution);
    fcl_ = std::unique_ptr<FclObjects>(new FclObjects{fcl::CollisionObjectd(tree), fcl::CollisionObjectd(cylinder),
                                                      0.5 * resolution, kFootprintHeightFraction * resolution});
    verdicts_ = std::make_unique<FootprintVerdicts>(map, radius_m);
}

FootprintChecker::~FootprintChecker() = default;

bool FootprintChecker::isKnownFree(const Position &center_m) const
{
    const GridGeometry &grid = map_.geometry();
    const Position margin = Position::Constant(radius_m_);
    if (!grid.containsPoint(center_m - margin) || !grid.containsPoint(center_m + margin))
        return false;
    // Inside the map now: the cell's verdict, when the centre's place in it does not matter.
    switch (verdicts_->of(grid.indexOf(center_m)))
    {
        case FootprintVerdicts::Verdict::Free:
            return true;
        case FootprintVerdicts::Verdict::Blocked:
            return false;
        case FootprintVerdicts::Verdict::Mixed:
            break;
    }
    // Then the disk's cells a row at a time, each row's run of states compared in one sweep.
    return forEachRowOfDisk(grid, center_m, radius_m_,
                            [&](int row, int first_column, int last_column)
                            {
                                const std::size_t start = grid.linear(Index(first_column, row));
                                const std::size_t end = start + static_cast<std::size_t>(last_column - first_column);
                                // No early exit inside a row: a short run is cheaper tested whole than branched.
                                bool all_free = true;
                                for (std::size_t cell = start; cell <= end; ++cell)
                                    all_free &= map_.stateOfLinear(cell) == CellState::Free;
                                return all_free;
                            });
}

bool FootprintChecker::collidesWithOctree(const Position &center_m) const
{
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
    if (length < 1e-9)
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

}  // namespace nbv
