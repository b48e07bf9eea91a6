#include <gtest/gtest.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv/exploration/VisibilityGain.hpp"

using nbv::Pose2;
using nbv::VisibilityGain;

namespace
{
/// One row of 20 cells at 0.05 m: the robot's cell free, the rest unknown, with an optional wall cell.
nbv::OccupancyMap row(int wall_column = -1)
{
    std::string cells = "." + std::string(19, '?');
    if (wall_column >= 0)
        cells[wall_column] = '#';
    return nbv_test::mapFromRows({cells});
}

VisibilityGain::Params narrowSensor()
{
    VisibilityGain::Params params;
    params.range_m = 0.5;
    params.field_of_view_rad = 10.0 * nbv::kPi / 180.0;
    return params;
}

}  // namespace

TEST(VisibilityGain, CountsTheUnknownCellsInRange)
{
    const nbv::OccupancyMap map = row();
    const VisibilityGain gain(map, narrowSensor());
    // From the centre of cell 0 along +x for 0.5 m: cells 0 to 10; cell 0 is free, 1 to 10 unknown.
    EXPECT_NEAR(gain.gain(Pose2{0.025, 0.025, 0.0}), 10 * 0.0025, 1e-12);
    // Looking the other way it sees only its own, free cell.
    EXPECT_NEAR(gain.gain(Pose2{0.025, 0.025, nbv::kPi}), 0.0, 1e-12);
}

TEST(VisibilityGain, AWallHidesWhatLiesBehindIt)
{
    const nbv::OccupancyMap map = row(6);
    EXPECT_NEAR(VisibilityGain(map, narrowSensor()).gain(Pose2{0.025, 0.025, 0.0}), 5 * 0.0025, 1e-12);
    VisibilityGain::Params weighted = narrowSensor();
    weighted.occupied_weight = 1.0;
    weighted.free_weight = 0.5;
    EXPECT_NEAR(VisibilityGain(map, weighted).gain(Pose2{0.025, 0.025, 0.0}), (5 + 1 + 0.5) * 0.0025, 1e-12);
}

TEST(VisibilityGain, SeesTheWholeDiskWithAFullFieldOfView)
{
    const nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(100, 100, '?'));
    VisibilityGain::Params params;
    params.range_m = 2.0;
    params.field_of_view_rad = 2.0 * nbv::kPi;
    const double seen = VisibilityGain(map, params).gain(Pose2{2.5, 2.5, 0.0});
    EXPECT_NEAR(seen, nbv::kPi * 4.0, 0.05 * nbv::kPi * 4.0);  // the cells the rays touch make a slightly ragged disk
    params.range_m = 0.0;
    EXPECT_THROW(VisibilityGain(map, params), std::invalid_argument);
}
