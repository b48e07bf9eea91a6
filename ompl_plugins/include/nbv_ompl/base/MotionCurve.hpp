#pragma once

#include <cmath>
#include <vector>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

#include "nbv/common/Types.hpp"
#include "nbv_ompl/base/StatePosition.hpp"

namespace nbv_ompl
{
/// One piece of the planar curve a motion follows: a straight segment or a circular arc, driven forwards or
/// backwards from a start pose.
struct CurvePiece
{
    nbv::Position start_m;  ///< where the piece begins
    double heading_rad;     ///< the heading there (the way the vehicle faces, not the way it moves)
    int turn;               ///< +1 turns left (anticlockwise when driven forwards), -1 right, 0 straight
    double length_m;        ///< arc length; negative when driven backwards (Reeds-Shepp)
    double radius_m;        ///< turning radius of an arc; unused when straight

    /// The point at `distance_m` (0 to |length_m|) along the piece.
    nbv::Position pointAt(double distance_m) const;
    /// The point where the piece ends.
    nbv::Position end() const { return pointAt(std::abs(length_m)); }
    /// The heading where the piece ends.
    double endHeading() const;
    /// The centre of an arc's circle.
    nbv::Position centre() const;
    /// The direction (rad) from an arc's centre to its start.
    double centreAngle() const;
};

/// The planar curve that the motion between two states follows under its state space's interpolate(), as straight
/// pieces and circular arcs. In RealVectorStateSpace and SE2StateSpace (and any other space this project accepts
/// that is neither Dubins nor Reeds-Shepp) a motion is the straight segment between the two positions; in
/// DubinsStateSpace and ReedsSheppStateSpace it is the space's shortest word of arcs and segments, the curve their
/// interpolate() walks. Lets a cost be integrated exactly along the way the robot really goes.
class MotionCurve
{
public:
    /// Throws std::invalid_argument for a space StatePosition does not accept.
    explicit MotionCurve(const ompl::base::StateSpacePtr &space);

    /// The pieces from `from` to `to`, in order; none when the two states have the same position and, in the car
    /// spaces, the same heading.
    std::vector<CurvePiece> pieces(const ompl::base::State *from, const ompl::base::State *to) const;
    /// True when every motion is the straight segment between the two positions.
    bool isStraight() const { return kind_ == Kind::Straight; }

private:
    std::vector<CurvePiece> dubinsPieces(const ompl::base::State *from, const ompl::base::State *to) const;
    std::vector<CurvePiece> reedsSheppPieces(const ompl::base::State *from, const ompl::base::State *to) const;

    ompl::base::StateSpacePtr space_;
    StatePosition position_;
    enum class Kind
    {
        Straight,
        Dubins,
        ReedsShepp
    };
    Kind kind_;
};

}  // namespace nbv_ompl
