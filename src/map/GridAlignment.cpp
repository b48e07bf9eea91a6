#include "GridAlignment.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace nbv::alignment
{
namespace
{
/// How far (in cells) an offset may lie from a whole number of cells and still count as one: rounding only.
constexpr double kCellTolerance = 1e-6;

}  // namespace

std::string format(double value)
{
    std::ostringstream text;
    text << std::setprecision(12) << value;
    return text.str();
}

std::string format(const Position &point)
{
    return "(" + format(point.x()) + ", " + format(point.y()) + ")";
}

void requireSameResolution(double resolution_m, const std::string &what, double source_resolution_m,
                           const std::string &source)
{
    if (!sameResolution(resolution_m, source_resolution_m))
        throw std::invalid_argument(what + " has cells of " + format(resolution_m) + " m, " + source +
                                    " has cells of " + format(source_resolution_m) + " m: they must be equal");
}

std::optional<Index> wholeCells(const Position &offset_m, double resolution_m)
{
    const Eigen::Vector2d cells = offset_m / resolution_m;
    const Eigen::Vector2d rounded = cells.array().round();
    // Checked as doubles before the cast: two origins 2^31 cells from (0, 0) each may lie 2^32 cells apart.
    constexpr double kMaxCells = std::numeric_limits<int>::max();
    if (!cells.allFinite() || (rounded.array().abs() > kMaxCells).any() ||
        ((cells - rounded).array().abs() > kCellTolerance).any())
        return std::nullopt;
    return Index(rounded.cast<int>());
}

}  // namespace nbv::alignment
