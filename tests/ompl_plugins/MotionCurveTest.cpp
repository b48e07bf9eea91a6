#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <memory>
#include <vector>

#include "nbv_ompl/base/MotionCurve.hpp"

namespace ob = ompl::base;
using nbv::Position;
using nbv_ompl::CurvePiece;
using nbv_ompl::MotionCurve;

namespace
{
/// Start and end poses (x, y, yaw) that need each kind of word: turns both ways, straight stretches, reversing.
const std::vector<std::vector<double>> kPosePairs = {{0.0, 0.0, 0.0, 2.0, 0.5, 0.3},  {1.0, 1.0, 1.2, 0.2, 1.5, -2.5},
                                                     {0.0, 0.0, 0.0, 0.3, 0.1, 3.0},  {2.0, -1.0, -0.7, -1.0, 0.5, 2.0},
                                                     {0.0, 0.0, 0.0, -0.8, 0.0, 0.0}, {0.5, 0.5, 2.8, 0.6, 0.4, -2.9}};

std::shared_ptr<ob::SE2StateSpace> bounded(std::shared_ptr<ob::SE2StateSpace> space)
{
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-10.0);
    bounds.setHigh(10.0);
    space->setBounds(bounds);
    return space;
}

/// The total arc length of the pieces and the point `distance_m` along them.
double totalLength(const std::vector<CurvePiece> &pieces)
{
    double length = 0.0;
    for (const CurvePiece &piece : pieces)
        length += std::abs(piece.length_m);
    return length;
}

Position pointAlong(const std::vector<CurvePiece> &pieces, double distance_m)
{
    for (const CurvePiece &piece : pieces)
    {
        if (distance_m <= std::abs(piece.length_m))
            return piece.pointAt(distance_m);
        distance_m -= std::abs(piece.length_m);
    }
    return pieces.back().end();
}

/// The pieces follow the space's own interpolate(): same length as its distance, same points at every fraction.
void expectCurveFollowsInterpolation(const ob::StateSpacePtr &space)
{
    const MotionCurve curve(space);
    ob::ScopedState<ob::SE2StateSpace> from(space), to(space), between(space);
    for (const auto &pair : kPosePairs)
    {
        from->setXY(pair[0], pair[1]);
        from->setYaw(pair[2]);
        to->setXY(pair[3], pair[4]);
        to->setYaw(pair[5]);
        const std::vector<CurvePiece> pieces = curve.pieces(from.get(), to.get());
        ASSERT_FALSE(pieces.empty());
        const double length = totalLength(pieces);
        EXPECT_NEAR(length, space->distance(from.get(), to.get()), 1e-9);
        for (double t : {0.0, 0.1, 0.25, 0.5, 0.77, 0.9, 1.0})
        {
            space->interpolate(from.get(), to.get(), t, between.get());
            const Position expected(between->getX(), between->getY());
            EXPECT_NEAR((pointAlong(pieces, t * length) - expected).norm(), 0.0, 1e-9)
                << space->getName() << " pair " << pair[0] << "," << pair[1] << " t " << t;
        }
    }
}

}  // namespace

TEST(MotionCurve, StraightSpacesMoveAlongTheSegment)
{
    auto vector = std::make_shared<ob::RealVectorStateSpace>(2);
    vector->setBounds(-10.0, 10.0);
    const MotionCurve curve(vector);
    EXPECT_TRUE(curve.isStraight());
    ob::ScopedState<ob::RealVectorStateSpace> from(vector), to(vector);
    from[0] = 1.0;
    from[1] = 2.0;
    to[0] = 4.0;
    to[1] = -2.0;
    const std::vector<CurvePiece> pieces = curve.pieces(from.get(), to.get());
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(pieces[0].turn, 0);
    EXPECT_NEAR(pieces[0].length_m, 5.0, 1e-12);
    EXPECT_NEAR((pieces[0].end() - Position(4.0, -2.0)).norm(), 0.0, 1e-12);
    EXPECT_TRUE(curve.pieces(from.get(), from.get()).empty());
    EXPECT_TRUE(MotionCurve(bounded(std::make_shared<ob::SE2StateSpace>()))
                    .isStraight());  // the heading is interpolated apart from the position
}

TEST(MotionCurve, DubinsPiecesFollowTheSpaceInterpolation)
{
    expectCurveFollowsInterpolation(bounded(std::make_shared<ob::DubinsStateSpace>(0.5, false)));
}

TEST(MotionCurve, SymmetricDubinsPiecesFollowTheSpaceInterpolation)
{
    expectCurveFollowsInterpolation(bounded(std::make_shared<ob::DubinsStateSpace>(0.5, true)));
}

TEST(MotionCurve, ReedsSheppPiecesFollowTheSpaceInterpolation)
{
    expectCurveFollowsInterpolation(bounded(std::make_shared<ob::ReedsSheppStateSpace>(0.7)));
}

TEST(MotionCurve, AnArcKeepsItsCentreWhicheverWayItIsDriven)
{
    const CurvePiece forwards{Position(1.0, 0.0), nbv::kPi / 2.0, 1, nbv::kPi / 2.0, 1.0};  // a quarter circle about 0
    EXPECT_NEAR(forwards.centre().norm(), 0.0, 1e-12);
    EXPECT_NEAR((forwards.end() - Position(0.0, 1.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(forwards.endHeading(), nbv::kPi, 1e-12);
    const CurvePiece backwards{forwards.end(), forwards.endHeading(), 1, -forwards.length_m, 1.0};
    EXPECT_NEAR(backwards.centre().norm(), 0.0, 1e-12);
    EXPECT_NEAR((backwards.end() - Position(1.0, 0.0)).norm(), 0.0, 1e-12);
}
