#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "TestMaps.hpp"
#include "nbv/common/GridDisk.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv/map/FootprintVerdicts.hpp"

using nbv::FootprintVerdicts;
using nbv::Index;
using nbv::Position;

namespace
{
/// The slice test by its definition: the footprint's bounding square inside the map and every cell the open disk
/// overlaps known free.
bool knownFreeByDefinition(const nbv::OccupancyMap &map, const Position &center_m, double radius_m)
{
    const nbv::GridGeometry &grid = map.geometry();
    if (!grid.containsPoint(center_m - Position::Constant(radius_m)) ||
        !grid.containsPoint(center_m + Position::Constant(radius_m)))
        return false;
    return nbv::forEachCellInDisk(grid, center_m, radius_m,
                                  [&](const Index &cell) { return map.state(cell) == nbv::CellState::Free; });
}

/// A room of free cells with a few walls and patches of unknown.
nbv::OccupancyMap randomRoom(std::mt19937 &rng)
{
    std::uniform_int_distribution<int> pick(0, 99);
    std::vector<std::string> rows = nbv_test::filledRows(50, 40, '.');
    for (auto &row : rows)
        for (char &cell : row)
        {
            const int draw = pick(rng);
            cell = draw < 2 ? '#' : (draw < 3 ? '?' : '.');
        }
    return nbv_test::mapFromRows(rows);
}

}  // namespace

TEST(FootprintVerdicts, NeverDisagreeWithTheDisksOwnTest)
{
    // Centres anywhere, and on the places where the exact test is closest to a tie: cell boundaries, quarter cells,
    // and the radius a whole number of cells (0.25 m at 0.05 m); 0.85 m reaches over more rows than a verdict marks.
    std::mt19937 rng(11);
    for (int trial = 0; trial < 20; ++trial)
    {
        const nbv::OccupancyMap map = randomRoom(rng);
        for (const double radius : {0.05, 0.1, 0.24, 0.25, 0.2621, 0.85})
        {
            const nbv::FootprintChecker checker(map, radius);
            std::uniform_real_distribution<double> coordinate(0.0, 2.5);
            std::uniform_int_distribution<int> quarter(0, 4 * 50);
            for (int probe = 0; probe < 2000; ++probe)
            {
                const Position center = probe % 2 == 0 ? Position(coordinate(rng), coordinate(rng))
                                                       : Position(0.0125 * quarter(rng), 0.0125 * quarter(rng));
                ASSERT_EQ(checker.isKnownFree(center), knownFreeByDefinition(map, center, radius))
                    << "trial " << trial << ", radius " << radius << ", centre " << center.transpose();
            }
        }
    }
}

TEST(FootprintVerdicts, TellFreeBlockedAndMixedCellsApart)
{
    std::vector<std::string> rows = nbv_test::filledRows(40, 40, '.');
    rows[20][30] = '#';  // the cell (30, 19)
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows);
    const FootprintVerdicts verdicts(map, 0.2);
    EXPECT_EQ(verdicts.of(Index(10, 10)), FootprintVerdicts::Verdict::Free);
    EXPECT_EQ(verdicts.of(Index(30, 19)), FootprintVerdicts::Verdict::Blocked);
    EXPECT_EQ(verdicts.of(Index(28, 19)), FootprintVerdicts::Verdict::Blocked);  // two cells from the wall
    EXPECT_EQ(verdicts.of(Index(26, 19)), FootprintVerdicts::Verdict::Mixed);    // four cells: depends where
    EXPECT_EQ(verdicts.of(Index(24, 19)), FootprintVerdicts::Verdict::Free);     // six cells away
}

TEST(FootprintVerdicts, AreWorkedOutAgainWhenTheMapChanges)
{
    nbv::OccupancyMap map = nbv_test::mapFromRows(nbv_test::filledRows(40, 40, '.'));
    const nbv::FootprintChecker checker(map, 0.2);
    const Position center(1.0, 1.0);
    EXPECT_TRUE(checker.isKnownFree(center));
    map.setCellState(map.geometry().indexOf(center + Position(0.1, 0.0)), nbv::CellState::Unknown);
    EXPECT_FALSE(checker.isKnownFree(center));
    map.setCellState(map.geometry().indexOf(center + Position(0.1, 0.0)), nbv::CellState::Free);
    EXPECT_TRUE(checker.isKnownFree(center));
}
