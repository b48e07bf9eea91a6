#pragma once

namespace nbv
{
/// The heights (m) at which a 3D map is cut into the robot's 2D world: the band its laser and body occupy.
struct HeightBand
{
    double min_z_m{0.2};  ///< bottom of the band
    double max_z_m{0.5};  ///< top of the band
};

}  // namespace nbv
