#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "TestMaps.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace ob = ompl::base;
using nbv_ompl::MapValidityChecker;

namespace
{
constexpr double kRadius = 0.2;

/// A 3 x 2 m map at 0.05 m: unknown for x < 0.5 m, a wall column at x 2.0 .. 2.05 m, free elsewhere.
std::shared_ptr<const nbv::OccupancyMap> wallAndUnknownMap()
{
    std::vector<std::string> rows(40, std::string(60, '.'));
    for (std::string &row : rows)
    {
        std::fill(row.begin(), row.begin() + 10, '?');
        row[40] = '#';
    }
    return std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
}

struct Checker
{
    explicit Checker(std::shared_ptr<const nbv::OccupancyMap> map)
      : map(std::move(map)), si(nbv_ompl::makeExplorationSpaceInformation(this->map, kRadius))
    {
    }
    const MapValidityChecker &checker() const
    {
        return *std::dynamic_pointer_cast<const MapValidityChecker>(si->getStateValidityChecker());
    }
    ob::ScopedState<ob::SE2StateSpace> at(double x, double y) const
    {
        ob::ScopedState<ob::SE2StateSpace> state(si);
        state->setXY(x, y);
        state->setYaw(0.0);
        return state;
    }
    double clearance(double x, double y) const { return checker().clearance(at(x, y).get()); }

    std::shared_ptr<const nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
};

/// The clearance by brute force: every cell of the map, and the map's border (beyond it is a wall).
double bruteForceClearance(const nbv::OccupancyMap &map, const nbv::Position &center_m, double radius_m)
{
    const nbv::GridGeometry &grid = map.geometry();
    const nbv::Position below = center_m - grid.minCorner(), above = grid.maxCorner() - center_m;
    double nearest = std::max(0.0, std::min({below.x(), below.y(), above.x(), above.y()}));
    for (std::size_t linear = 0; linear < grid.cellCount(); ++linear)
    {
        const nbv::Index cell = grid.indexOfLinear(linear);
        if (map.state(cell) != nbv::CellState::Free)
            nearest = std::min(nearest, std::sqrt(nbv::squaredDistanceToCell(grid, cell, center_m)));
    }
    return std::min(nearest - radius_m, MapValidityChecker::kMaxClearance_m);
}

}  // namespace

TEST(MapValidityChecker, ClearanceIsTheDistanceFromTheFootprintsEdgeToTheNearestCellNotKnownFree)
{
    const Checker room(wallAndUnknownMap());
    EXPECT_NEAR(room.clearance(1.2, 1.0), 0.5, 1e-9);        // unknown space 0.7 m to the west
    EXPECT_NEAR(room.clearance(1.6, 1.0), 0.2, 1e-9);        // the wall 0.4 m to the east
    EXPECT_NEAR(room.clearance(1.2, 0.3), 0.1, 1e-9);        // the map's edge 0.3 m below is a wall
    EXPECT_NEAR(room.clearance(1.8, 1.0), 0.0, 1e-9);        // touching the wall
    EXPECT_NEAR(room.clearance(1.85, 1.0), -0.05, 1e-9);     // overlapping it by 5 cm
    EXPECT_NEAR(room.clearance(2.02, 1.0), -kRadius, 1e-9);  // standing in it
    EXPECT_EQ(room.checker().getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE);
}

TEST(MapValidityChecker, ClearanceIsCappedAtItsMaximum)
{
    const Checker open(std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(nbv_test::filledRows(200, 200, '.'))));
    EXPECT_DOUBLE_EQ(open.clearance(5.0, 5.0), MapValidityChecker::kMaxClearance_m);
    EXPECT_NEAR(open.clearance(1.5, 5.0), 1.3, 1e-9);
}

TEST(MapValidityChecker, ClearanceAgreesWithBruteForceAndWithValidity)
{
    std::vector<std::string> rows(60, std::string(80, '.'));
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> column(0, 79), row(0, 59);
    for (int i = 0; i < 30; ++i)
        rows[row(rng)][column(rng)] = i % 3 == 0 ? '?' : '#';
    const Checker checker(std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows)));
    std::uniform_real_distribution<double> x(-0.1, 4.1), y(-0.1, 3.1);
    int valid = 0, known_obstacle = 0, unknown_only = 0;
    for (int trial = 0; trial < 2000; ++trial)
    {
        const auto state = checker.at(x(rng), y(rng));
        const nbv::Position center(state->getX(), state->getY());
        const double clearance = checker.checker().clearance(state.get());
        ASSERT_NEAR(clearance, bruteForceClearance(*checker.map, center, kRadius), 1e-9) << center.transpose();
        const bool is_valid = checker.si->isValid(state.get());
        const bool touches_obstacle = checker.checker().touchesKnownObstacle(state.get());
        const bool blocked_by_unknown = checker.checker().isBlockedByUnknownOnly(state.get());
        ASSERT_TRUE(clearance <= 0.0 || is_valid) << center.transpose();
        ASSERT_TRUE(clearance >= 0.0 || !is_valid) << center.transpose();
        // An invalid state is blocked either by something known or by unknown space alone, never both.
        ASSERT_EQ(!is_valid, touches_obstacle != blocked_by_unknown) << center.transpose();
        ASSERT_FALSE(is_valid && (touches_obstacle || blocked_by_unknown)) << center.transpose();
        valid += is_valid ? 1 : 0;
        known_obstacle += touches_obstacle ? 1 : 0;
        unknown_only += blocked_by_unknown ? 1 : 0;
    }
    EXPECT_GT(valid, 500);  // every kind of state was drawn
    EXPECT_GT(known_obstacle, 100);
    EXPECT_GT(unknown_only, 20);
}

TEST(MapValidityChecker, TellsKnownObstaclesFromUnknownSpace)
{
    const Checker room(wallAndUnknownMap());
    const auto touches = [&](double x, double y) { return room.checker().touchesKnownObstacle(room.at(x, y).get()); };
    const auto unknown_only = [&](double x, double y)
    { return room.checker().isBlockedByUnknownOnly(room.at(x, y).get()); };
    EXPECT_TRUE(touches(1.9, 1.0));  // overlaps the wall
    EXPECT_FALSE(unknown_only(1.9, 1.0));
    EXPECT_TRUE(touches(1.2, 0.1));   // leaves the map at its bottom edge
    EXPECT_TRUE(touches(2.9, 1.0));   // and at its right edge
    EXPECT_TRUE(touches(0.4, 0.1));   // in unknown space, but over the edge too
    EXPECT_FALSE(touches(0.6, 1.0));  // reaches into unknown space only
    EXPECT_TRUE(unknown_only(0.6, 1.0));
    EXPECT_FALSE(touches(1.2, 1.0));  // a valid state touches nothing
    EXPECT_FALSE(unknown_only(1.2, 1.0));
}

TEST(MapValidityChecker, GivesOmplsPathClearance)
{
    // What ompl::tools::Benchmark records as solution_clearance: the mean clearance of the path's states, here
    // 0.3 m (unknown space and the wall each 0.5 m away) and 0.2 m (the wall 0.4 m away).
    const Checker room(wallAndUnknownMap());
    ompl::geometric::PathGeometric path(room.si, room.at(1.0, 1.0).get(), room.at(1.6, 1.0).get());
    EXPECT_NEAR(path.clearance(), 0.25, 1e-9);
}

TEST(MapValidityChecker, WorksInARealVectorSpace)
{
    const auto map = wallAndUnknownMap();
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 3.0);
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(space, map, kRadius);
    ob::ScopedState<ob::RealVectorStateSpace> state(space);
    state[0] = 1.6;
    state[1] = 1.0;
    EXPECT_NEAR(si->getStateValidityChecker()->clearance(state.get()), 0.2, 1e-9);
}
