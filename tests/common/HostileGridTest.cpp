// What the grid and angle helpers do with the values hostile files feed them (issue 13): refuse before any cast,
// and wrap headings into OMPL's range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "nbv/common/GridGeometry.hpp"
#include "nbv/common/LoadError.hpp"

using nbv::GridGeometry;
using nbv::Position;

namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

TEST(WorldCap, AcceptsUpToTheCapAndRefusesBeyondItNamingTheSize)
{
    EXPECT_NO_THROW(nbv::checkWorldCells(5000, 5000, "a map"));
    EXPECT_NO_THROW(nbv::checkWorldCells(0, 0, "a map"));
    try
    {
        nbv::checkWorldCells(5000, 5001, "a map");
        FAIL() << "5000 x 5001 cells lie over the cap";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_EQ(std::string(error.what()),
                  "a map of 5000 x 5001 cells is larger than the cap of 25000000 cells on a world");
    }
}

TEST(WorldCap, ACallerMayLowerTheCapButNotRaiseIt)
{
    EXPECT_NO_THROW(nbv::checkWorldCells(100, 10, "a map", 1000));
    try
    {
        nbv::checkWorldCells(100, 11, "a map", 1000);
        FAIL() << "100 x 11 cells lie over a cap of 1000";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_EQ(std::string(error.what()), "a map of 100 x 11 cells is larger than the cap of 1000 cells on a world");
    }
    try
    {
        nbv::checkWorldCells(5000, 5001, "a map", 2 * nbv::kMaxWorldCells);
        FAIL() << "a cap above kMaxWorldCells counts as kMaxWorldCells";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_EQ(std::string(error.what()),
                  "a map of 5000 x 5001 cells is larger than the cap of 25000000 cells on a world");
    }
}

TEST(WorldCap, RefusesSizesNoIntHoldsAndNonNumbers)
{
    EXPECT_THROW(nbv::checkWorldCells(1e10, 1e10, "a map"), std::invalid_argument);
    EXPECT_THROW(nbv::checkWorldCells(kNaN, 1, "a map"), std::invalid_argument);
    EXPECT_THROW(nbv::checkWorldCells(1, kInfinity, "a map"), std::invalid_argument);
    EXPECT_THROW(nbv::checkWorldCells(-1, -1e9, "a map"), std::invalid_argument);
}

TEST(WorldCap, TheLoaderFormNamesTheFile)
{
    try
    {
        nbv::loader::requireWorldCells("maps/huge.map", 100000, 100000, "a map");
        FAIL() << "expected a refusal";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_EQ(std::string(error.what()).rfind("cannot load map 'maps/huge.map': a map of 100000 x 100000", 0), 0u)
            << error.what();
    }
}

TEST(FiniteGrid, CoveringRefusesCornersNoIntIndexReaches)
{
    // The two map_server reproducers: y 1e308 at 0.5 m per cell, x 1e300 at 1e-300 m per cell (both overflow to
    // infinity when divided by the resolution).
    EXPECT_THROW(GridGeometry::covering(Position(-2.5, 1e308), Position(0.0, 1e308), 0.5), std::invalid_argument);
    EXPECT_THROW(GridGeometry::covering(Position(1e300, 0.0), Position(1e300, 4e-300), 1e-300), std::invalid_argument);
    EXPECT_THROW(GridGeometry::covering(Position(kNaN, 0.0), Position(1.0, 1.0), 0.05), std::invalid_argument);
    EXPECT_THROW(GridGeometry::covering(Position(0.0, 0.0), Position(kInfinity, 1.0), 0.05), std::invalid_argument);
    EXPECT_THROW(GridGeometry::covering(Position(0.0, 0.0), Position(1.0, 1.0), kNaN), std::invalid_argument);
    EXPECT_THROW(GridGeometry::covering(Position(0.0, 0.0), Position(1.0, 1.0), kInfinity), std::invalid_argument);
    // Finite, but 2e10 cells across: no int holds the width.
    EXPECT_THROW(GridGeometry::covering(Position(-1e9, 0.0), Position(1e9, 1.0), 0.1), std::invalid_argument);
    EXPECT_NO_THROW(GridGeometry::covering(Position(-1e3, -1e3), Position(1e3, 1e3), 0.05));
}

TEST(FiniteGrid, TheConstructorRefusesOriginsBeyondTheIndexRange)
{
    EXPECT_THROW(GridGeometry(Position(0.0, 1e308), 0.5, 4, 3), std::invalid_argument);
    EXPECT_THROW(GridGeometry(Position(kNaN, 0.0), 0.5, 4, 3), std::invalid_argument);
    EXPECT_THROW(GridGeometry(Position(0.0, 0.0), kInfinity, 4, 3), std::invalid_argument);
    EXPECT_NO_THROW(GridGeometry(Position(-5e6, 4e6), 0.05, 4, 3));  // UTM-sized coordinates are fine
}

TEST(WrapAngle, LandsInOmplsHalfOpenRange)
{
    EXPECT_DOUBLE_EQ(nbv::wrapAngle(nbv::kPi), -nbv::kPi);
    EXPECT_DOUBLE_EQ(nbv::wrapAngle(-nbv::kPi), -nbv::kPi);
    EXPECT_NEAR(nbv::wrapAngle(3.2), 3.2 - 2.0 * nbv::kPi, 1e-12);
    EXPECT_NEAR(nbv::wrapAngle(4.0), 4.0 - 2.0 * nbv::kPi, 1e-12);
    for (double angle : {3.0 * nbv::kPi, -3.0 * nbv::kPi, 1e6, -1e6, std::nextafter(nbv::kPi, 0.0), -1e-300, 1e-300})
    {
        const double wrapped = nbv::wrapAngle(angle);
        EXPECT_GE(wrapped, -nbv::kPi) << angle;
        EXPECT_LT(wrapped, nbv::kPi) << angle;
    }
}

TEST(WrapYaw, KeepsHeadingsInRangeBitForBitAndWrapsTheRest)
{
    for (double yaw : {0.0, 0.3, -nbv::kPi, std::nextafter(nbv::kPi, 0.0), -2.5})
        EXPECT_EQ(nbv::wrapYaw(yaw), yaw);
    EXPECT_DOUBLE_EQ(nbv::wrapYaw(nbv::kPi), -nbv::kPi);
    EXPECT_NEAR(nbv::wrapYaw(3.2), 3.2 - 2.0 * nbv::kPi, 1e-12);
    EXPECT_NEAR(nbv::wrapYaw(-4.0), -4.0 + 2.0 * nbv::kPi, 1e-12);
    EXPECT_THROW(nbv::wrapYaw(kNaN), std::invalid_argument);
    EXPECT_THROW(nbv::wrapYaw(kInfinity), std::invalid_argument);
}
