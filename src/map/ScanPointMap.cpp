#include "nbv/map/ScanPointMap.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

namespace nbv
{
namespace
{
std::int32_t voxelCoordinate(double metres, double voxel_size_m)
{
    return static_cast<std::int32_t>(std::floor(metres / voxel_size_m));
}

/// A voxel's key: its two 32-bit coordinates in one word.
std::uint64_t keyOf(std::int32_t x, std::int32_t y)
{
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

std::int32_t xOf(std::uint64_t key)
{
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(key >> 32));
}
std::int32_t yOf(std::uint64_t key)
{
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(key));
}

/// Calls `visit(key)` for the voxel of `key` and the 8 around it: the block a wall line is fitted over.
template <typename Visitor>
void forEachInBlock(std::uint64_t key, Visitor &&visit)
{
    for (std::int32_t dy = -1; dy <= 1; ++dy)
        for (std::int32_t dx = -1; dx <= 1; ++dx)
            visit(keyOf(xOf(key) + dx, yOf(key) + dy));
}

}  // namespace

bool ScanPointMap::withinVoxelRange(const Eigen::Vector2d &point_m) const
{
    // Voxel coordinates are 32-bit: beyond about 2e9 voxels from the origin (100 000 km at 0.05 m) a point is refused.
    const double limit = 2e9 * config_.voxel_size_m;
    return point_m.allFinite() && std::abs(point_m.x()) < limit && std::abs(point_m.y()) < limit;
}

ScanPointMap::ScanPointMap(const ScanPointMapConfig &config) : config_(config)
{
    if (!(config.voxel_size_m >= 1e-3) || !std::isfinite(config.voxel_size_m))
        throw std::invalid_argument("ScanPointMapConfig::voxel_size_m must be a number of metres of at least 0.001");
    if (config.scans_per_voxel < 1)
        throw std::invalid_argument("ScanPointMapConfig::scans_per_voxel must be at least 1");
    if (!(config.max_flatness > 0.0 && config.max_flatness <= 1.0))
        throw std::invalid_argument("ScanPointMapConfig::max_flatness must lie in (0, 1]");
}

ScanPointMap::Key ScanPointMap::voxelKeyOf(const Eigen::Vector2d &point_m) const
{
    return keyOf(voxelCoordinate(point_m.x(), config_.voxel_size_m),
                 voxelCoordinate(point_m.y(), config_.voxel_size_m));
}

void ScanPointMap::insert(const Pose2 &pose, const LaserScan &scan)
{
    std::vector<Return> returns;
    returns.reserve(scan.ranges_m.size());
    forEachBeamDirection(scan.ranges_m.size(), pose.yaw_rad, scan.angle_min_rad, scan.angle_increment_rad,
                         [&](std::size_t beam, const Position &direction)
                         {
                             if (!scan.isSurfacePoint(beam))
                                 return;
                             const Eigen::Vector2d point = pose.position() + scan.ranges_m[beam] * direction;
                             if (withinVoxelRange(point))
                                 returns.push_back(Return{point, direction});
                         });
    const std::size_t scan_number = ++scans_inserted_;
    countScan(returns, scan_number);
    for (const Return &seen : returns)
        if (voxels_.at(voxelKeyOf(seen.point_m)).scans <= config_.scans_per_voxel)
            add(seen);
    refitStaleLines();
}

void ScanPointMap::countScan(const std::vector<Return> &returns, std::size_t scan)
{
    for (const Return &seen : returns)
    {
        forEachInBlock(voxelKeyOf(seen.point_m),
                       [&](Key around)
                       {
                           Voxel &voxel = voxels_[around];
                           if (voxel.last_scan != scan)
                           {
                               voxel.last_scan = scan;
                               ++voxel.scans;
                           }
                       });
    }
}

void ScanPointMap::add(const Return &seen)
{
    const Key key = voxelKeyOf(seen.point_m);
    Voxel &voxel = voxels_[key];
    ++voxel.count;
    voxel.sum += seen.point_m;
    voxel.sum_of_squares += seen.point_m * seen.point_m.transpose();
    voxel.sum_of_views += seen.direction;
    ++point_count_;
    // Every voxel whose block holds this one must refit its line; the empty ones around a wall get an entry too, so
    // that a point a few centimetres off the wall, across a voxel's edge, still finds the line.
    forEachInBlock(key,
                   [&](Key around)
                   {
                       Voxel &neighbour = voxels_[around];
                       if (!neighbour.stale)
                       {
                           neighbour.stale = true;
                           stale_.push_back(around);
                       }
                   });
}

void ScanPointMap::refitStaleLines()
{
    for (const Key key : stale_)
    {
        Voxel &voxel = voxels_.at(key);
        voxel.line = fitAround(key);
        voxel.stale = false;
    }
    stale_.clear();
}

std::optional<WallLine> ScanPointMap::fitAround(Key key) const
{
    int count = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d sum_of_squares = Eigen::Matrix2d::Zero();
    Eigen::Vector2d sum_of_views = Eigen::Vector2d::Zero();
    forEachInBlock(key,
                   [&](Key around)
                   {
                       const auto found = voxels_.find(around);
                       if (found == voxels_.end())
                           return;
                       count += found->second.count;
                       sum += found->second.sum;
                       sum_of_squares += found->second.sum_of_squares;
                       sum_of_views += found->second.sum_of_views;
                   });
    if (count < 3)
        return std::nullopt;
    const Eigen::Vector2d mean = sum / count;
    const Eigen::Matrix2d covariance = sum_of_squares / count - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
    const Eigen::Vector2d &spread = solver.eigenvalues();  // ascending
    if (!(spread.y() > 0.0) || spread.x() > config_.max_flatness * spread.y())
        return std::nullopt;
    const Eigen::Vector2d normal = solver.eigenvectors().col(0);
    return WallLine{mean, normal.dot(sum_of_views) > 0.0 ? Eigen::Vector2d(-normal) : normal};
}

std::optional<WallLine> ScanPointMap::lineAt(const Eigen::Vector2d &point_m) const
{
    if (!withinVoxelRange(point_m))
        return std::nullopt;
    const auto found = voxels_.find(voxelKeyOf(point_m));
    return found == voxels_.end() ? std::nullopt : found->second.line;
}

}  // namespace nbv
