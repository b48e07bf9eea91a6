#pragma once

#include <cstdint>
#include <vector>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/LaserScan.hpp"
#include "nbv/common/Types.hpp"

namespace nbv
{
/// The cells of a map one robot of a team has seen with its own laser, for its share of the team's coverage
/// (Explore-Bench's overlap rate and coverage spread).
class SeenCells
{
public:
    /// Nothing seen yet on `grid` (which must outlive the mask).
    explicit SeenCells(const GridGeometry &grid);
    /// Marks the cells the beams of `scan` from `sensor` pass or end in.
    void add(const Pose2 &sensor, const LaserScan &scan);
    /// Whether the robot has seen the cell (row-major index).
    bool seen(std::size_t linear) const { return mask_[linear] != 0; }

private:
    const GridGeometry &grid_;
    std::vector<std::uint8_t> mask_;
};

}  // namespace nbv
