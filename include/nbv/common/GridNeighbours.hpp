#pragma once

#include <array>

#include "nbv/common/Types.hpp"

namespace nbv
{
/// The steps to a cell's four edge neighbours: +x, -x, +y, -y. Searches visit them in this order, so their results
/// (and every episode built on them) are the same on any machine.
inline const std::array<Index, 4> kFourNeighbours{Index(1, 0), Index(-1, 0), Index(0, 1), Index(0, -1)};

/// The four edge neighbours first (as kFourNeighbours), then the four corners.
inline const std::array<Index, 8> kEightNeighbours{Index(1, 0), Index(-1, 0), Index(0, 1),  Index(0, -1),
                                                   Index(1, 1), Index(1, -1), Index(-1, 1), Index(-1, -1)};

/// True for a diagonal step of kEightNeighbours.
inline bool isDiagonal(const Index &step)
{
    return step.x() != 0 && step.y() != 0;
}

}  // namespace nbv
