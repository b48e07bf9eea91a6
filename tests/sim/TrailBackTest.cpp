#include <gtest/gtest.h>

#include <cmath>

#include "nbv/sim/TrailBack.hpp"

using nbv::Pose2;
using nbv::Position;

namespace
{
/// A straight trail along x from 0 to `length_m`, a pose every `step_m`.
std::vector<Pose2> straightTrail(double length_m, double step_m)
{
    std::vector<Pose2> trail;
    for (int i = 0; i * step_m <= length_m + 1e-9; ++i)
        trail.push_back(Pose2{i * step_m, 0.5, 0.0});
    return trail;
}

}  // namespace

TEST(TrailCandidates, AreLatestFirstSpacedApartAwayFromTheRobotAndEndAtTheStart)
{
    const std::vector<Pose2> trail = straightTrail(5.0, 0.1);  // the robot stands at x = 5
    const std::vector<std::size_t> candidates = nbv::trailCandidates(trail, 0.5, 1.0, 100);
    ASSERT_GE(candidates.size(), 3u);
    EXPECT_EQ(candidates.back(), 0u);
    for (std::size_t k = 0; k + 1 < candidates.size(); ++k)
    {
        EXPECT_GT(candidates[k], candidates[k + 1]) << "the latest first";
        EXPECT_GE(5.0 - trail[candidates[k]].x_m, 1.0 - 1e-9) << "none within a metre of the robot";
        EXPECT_GE(trail[candidates[k]].x_m - trail[candidates[k + 1]].x_m, 0.5 - 1e-9) << "half a metre apart";
    }
}

TEST(TrailCandidates, KeepTheirCountAndSkipAStartUnderfoot)
{
    const std::vector<Pose2> trail = straightTrail(5.0, 0.1);
    const std::vector<std::size_t> few = nbv::trailCandidates(trail, 0.5, 1.0, 3);
    EXPECT_EQ(few.size(), 3u);
    EXPECT_EQ(few.back(), 0u);
    EXPECT_TRUE(nbv::trailCandidates(straightTrail(0.5, 0.1), 0.5, 1.0, 10).empty()) << "everything is underfoot";
    EXPECT_TRUE(nbv::trailCandidates({Pose2{0.0, 0.0, 0.0}}, 0.5, 1.0, 10).empty());
}

TEST(TrailBack, LeadsFromTheRobotToThePlaceOneCellAtATime)
{
    const nbv::GridGeometry grid(Position(0.0, 0.0), 0.1, 60, 10);
    const std::vector<Pose2> trail = straightTrail(5.0, 0.02);
    const std::vector<Position> path = nbv::trailBack(trail, 100, grid);  // back to x = 2
    ASSERT_FALSE(path.empty());
    EXPECT_DOUBLE_EQ(path.front().x(), 5.0);
    EXPECT_DOUBLE_EQ(path.back().x(), trail[100].x_m);
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
    {
        EXPECT_LT(path[k + 1].x(), path[k].x());
        EXPECT_NE(grid.indexOf(path[k]), grid.indexOf(path[k + 1])) << "one point per cell";
    }
}

TEST(TrailBack, CutsOutTheLoopsTheRobotDrove)
{
    // Out along y = 0.5 to x = 3, a loop of a square metre above the trail, back to x = 3, on to x = 4.
    std::vector<Pose2> trail;
    const auto go = [&trail](double x, double y)
    {
        const Pose2 from = trail.empty() ? Pose2{0.0, 0.5, 0.0} : trail.back();
        const int steps = static_cast<int>(std::ceil(std::hypot(x - from.x_m, y - from.y_m) / 0.02));
        for (int i = 1; i <= steps; ++i)
            trail.push_back(Pose2{from.x_m + (x - from.x_m) * i / steps, from.y_m + (y - from.y_m) * i / steps, 0.0});
    };
    trail.push_back(Pose2{0.0, 0.5, 0.0});
    go(3.0, 0.5);
    go(3.0, 1.5);
    go(2.0, 1.5);
    go(2.0, 0.5);
    go(4.0, 0.5);
    const nbv::GridGeometry grid(Position(0.0, 0.0), 0.1, 50, 20);
    const std::vector<Position> path = nbv::trailBack(trail, 0, grid);
    for (const Position &point : path)
        EXPECT_LT(point.y(), 0.6) << "a point of the loop at (" << point.x() << ", " << point.y() << ")";
    EXPECT_NEAR(path.back().x(), 0.0, 1e-9);
}
