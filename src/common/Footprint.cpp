#include "nbv/common/Footprint.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nbv
{
namespace
{
constexpr double kTrackingMargin_m = 0.01;
constexpr double kPathMargin_m = 0.04;
constexpr double kEscapeMargin_m = 0.01;
constexpr double kStartRoom_m = 0.15;
constexpr double kFrontierMargin_m = 0.1;

void requirePositiveFinite(double value, const char *name)
{
    if (!(value > 0.0) || !std::isfinite(value))
        throw std::invalid_argument(std::string("footprint ") + name + " must be positive and finite, got " +
                                    std::to_string(value));
}

}  // namespace

Footprint::Footprint(double radius_m, double cell_size_m) : radius_m_(radius_m), cell_size_m_(cell_size_m)
{
    requirePositiveFinite(radius_m, "radius_m");
    requirePositiveFinite(cell_size_m, "cell_size_m");
}

double Footprint::trackingClearance() const
{
    return radius_m_ + kTrackingMargin_m;
}

double Footprint::pathClearance() const
{
    return radius_m_ + kPathMargin_m;
}

double Footprint::escapeClearance() const
{
    return radius_m_ + kEscapeMargin_m;
}

double Footprint::navigationRadius() const
{
    return std::max(radius_m_, pathClearance());
}

double Footprint::startClearance() const
{
    return radius_m_ + kStartRoom_m;
}

double Footprint::frontierReach() const
{
    return navigationRadius() + frontierMargin();
}

double Footprint::frontierMargin()
{
    return kFrontierMargin_m;
}

}  // namespace nbv
