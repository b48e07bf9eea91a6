#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"

namespace nbv
{
/// A straight piece of wall fitted to a map's points: a point on it and its unit normal, which points to the side
/// the wall was seen from (a wall's two faces are two lines, and a beam can only reach the face that looks at it).
struct WallLine
{
    Eigen::Vector2d point{0.0, 0.0};   ///< a point of the line (the mean of the points it was fitted to)
    Eigen::Vector2d normal{1.0, 0.0};  ///< unit normal, towards the side the wall was seen from
};

/// How a ScanPointMap keeps its points.
struct ScanPointMapConfig
{
    /// The side of a voxel. A wall line is fitted over a block of 3 x 3 voxels: 0.15 m of wall, short enough that
    /// the block around a corner or a wall's end is seen as one (and gives no line), long enough to hold a few
    /// returns of a scan from the laser's full range (a beam every 4.7 cm at 8 m for the paper's laser).
    double voxel_size_m{0.05};  // at least 0.001
    /// A voxel takes the returns of the first this many scans that reach it or a voxel next to it, and ignores later
    /// ones, so that a part of the map, once seen, is not moved by the drift of later poses (KISS-ICP's voxel map keeps
    /// its first points for the same reason). A scan counts for the block around each return, never for the one voxel
    /// the return fell in: a voxel that kept its own first few returns would keep those that the range noise threw
    /// across a wall's edge into it as readily as those on the wall, long after the wall's own voxel stopped taking
    /// more, and the line fitted over both would sit off the wall by a good part of the noise (1.5 cm standing still
    /// in a room, measured).
    int scans_per_voxel{4};
    /// A block whose points spread across their line by more than this share of their spread along it is a corner
    /// or clutter, not a wall, and gives no line (the ratio of the covariance's eigenvalues).
    double max_flatness{0.1};
};

/// The returns of earlier laser scans in the world frame, kept per voxel as their count, sum and sum of squares, with
/// a wall line fitted around each voxel: the map a scan is matched to (matchScan). The moments keep the returns'
/// centimetre accuracy, where an occupancy grid rounds each return to its cell (a twentieth of a metre at the maze's
/// cells) and thickens a wall by the range noise. Its size grows with the length of wall seen, not with the area.
class ScanPointMap
{
public:
    /// An empty map; throws std::invalid_argument naming the field of a config that cannot work.
    explicit ScanPointMap(const ScanPointMapConfig &config = {});

    /// Adds the returns of `scan`, taken at `pose` (dropouts, beams without a return and beams that met a teammate
    /// add nothing), and refits the wall lines around the voxels that took a point.
    void insert(const Pose2 &pose, const LaserScan &scan);
    /// The wall line around the voxel holding `point_m`, fitted to the points of the 3 x 3 voxels centred on it;
    /// nothing where they hold fewer than 3 points or do not lie on a line.
    std::optional<WallLine> lineAt(const Eigen::Vector2d &point_m) const;
    /// How many returns the map holds.
    std::size_t pointCount() const { return point_count_; }
    /// Its configuration.
    const ScanPointMapConfig &config() const { return config_; }

private:
    /// The sums of a voxel's points (count, first and second moments) and the line fitted around it.
    struct Voxel
    {
        int count{0};
        Eigen::Vector2d sum{0.0, 0.0};
        Eigen::Matrix2d sum_of_squares{Eigen::Matrix2d::Zero()};
        Eigen::Vector2d sum_of_views{0.0, 0.0};  ///< of the unit directions of the beams that brought the points
        std::optional<WallLine> line;
        bool stale{false};
        int scans{0};              ///< how many scans reached it or a voxel next to it
        std::size_t last_scan{0};  ///< the last of them
    };
    using Key = std::uint64_t;

    Key voxelKeyOf(const Eigen::Vector2d &point_m) const;
    /// Finite, and near enough the origin for the voxels' 32-bit coordinates.
    bool withinVoxelRange(const Eigen::Vector2d &point_m) const;
    /// A return in the world frame and the unit direction of its beam.
    struct Return
    {
        Eigen::Vector2d point_m;
        Eigen::Vector2d direction;
    };
    /// Counts scan number `scan` for the voxels around each of its returns.
    void countScan(const std::vector<Return> &returns, std::size_t scan);
    /// Adds one return and marks the lines around its voxel for refitting.
    void add(const Return &seen);
    /// Refits the line of every voxel marked stale.
    void refitStaleLines();
    std::optional<WallLine> fitAround(Key key) const;

    ScanPointMapConfig config_;
    std::unordered_map<Key, Voxel> voxels_;
    std::vector<Key> stale_;
    std::size_t point_count_{0};
    std::size_t scans_inserted_{0};
};

}  // namespace nbv
