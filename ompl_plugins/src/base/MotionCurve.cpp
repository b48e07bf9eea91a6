#include "nbv_ompl/base/MotionCurve.hpp"

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <algorithm>

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
/// A left turn (+1), a right turn (-1) or straight (0) of a Dubins word's letter.
int turnOf(ob::DubinsStateSpace::DubinsPathSegmentType type)
{
    switch (type)
    {
        case ob::DubinsStateSpace::DUBINS_LEFT:
            return 1;
        case ob::DubinsStateSpace::DUBINS_RIGHT:
            return -1;
        default:
            return 0;
    }
}

int turnOf(ob::ReedsSheppStateSpace::ReedsSheppPathSegmentType type)
{
    switch (type)
    {
        case ob::ReedsSheppStateSpace::RS_LEFT:
            return 1;
        case ob::ReedsSheppStateSpace::RS_RIGHT:
            return -1;
        default:
            return 0;
    }
}

/// Appends a piece of `length_m` that starts where the last one ended (or at the start pose); skips empty ones.
void appendPiece(std::vector<CurvePiece> &pieces, const nbv::Position &start_m, double heading_rad, int turn,
                 double length_m, double radius_m)
{
    if (length_m == 0.0)
        return;
    if (pieces.empty())
        pieces.push_back({start_m, heading_rad, turn, length_m, radius_m});
    else
        pieces.push_back({pieces.back().end(), pieces.back().endHeading(), turn, length_m, radius_m});
}

/// The same curve walked the other way: the pieces in reverse order, each driven backwards from its end.
std::vector<CurvePiece> reversed(const std::vector<CurvePiece> &pieces)
{
    std::vector<CurvePiece> out;
    for (auto it = pieces.rbegin(); it != pieces.rend(); ++it)
        out.push_back({it->end(), it->endHeading(), it->turn, -it->length_m, it->radius_m});
    return out;
}

}  // namespace

nbv::Position CurvePiece::pointAt(double distance_m) const
{
    const double signed_distance = std::copysign(distance_m, length_m);
    if (turn == 0)
        return start_m + signed_distance * nbv::Position(std::cos(heading_rad), std::sin(heading_rad));
    const double angle = centreAngle() + turn * signed_distance / radius_m;
    return centre() + radius_m * nbv::Position(std::cos(angle), std::sin(angle));
}

double CurvePiece::endHeading() const
{
    return turn == 0 ? heading_rad : heading_rad + turn * length_m / radius_m;
}

nbv::Position CurvePiece::centre() const
{
    // The centre lies on the side the vehicle turns to, a radius away, whichever way it drives.
    return start_m + turn * radius_m * nbv::Position(-std::sin(heading_rad), std::cos(heading_rad));
}

double CurvePiece::centreAngle() const
{
    return heading_rad - turn * nbv::kPi / 2.0;
}

MotionCurve::MotionCurve(const ob::StateSpacePtr &space) : space_(space), position_(space), kind_(Kind::Straight)
{
    if (std::dynamic_pointer_cast<ob::DubinsStateSpace>(space))
        kind_ = Kind::Dubins;
    else if (std::dynamic_pointer_cast<ob::ReedsSheppStateSpace>(space))
        kind_ = Kind::ReedsShepp;
}

std::vector<CurvePiece> MotionCurve::pieces(const ob::State *from, const ob::State *to) const
{
    if (kind_ == Kind::Dubins)
        return dubinsPieces(from, to);
    if (kind_ == Kind::ReedsShepp)
        return reedsSheppPieces(from, to);
    const nbv::Position start = position_.position(from);
    const nbv::Position end = position_.position(to);
    const nbv::Position way = end - start;
    std::vector<CurvePiece> straight;
    appendPiece(straight, start, std::atan2(way.y(), way.x()), 0, way.norm(), 0.0);
    return straight;
}

std::vector<CurvePiece> MotionCurve::dubinsPieces(const ob::State *from, const ob::State *to) const
{
    const auto &dubins = static_cast<const ob::DubinsStateSpace &>(*space_);
    // As DubinsStateSpace::interpolate() chooses: the word from `from` to `to`, or, in a symmetric space, the word
    // from `to` back to `from` when it is strictly shorter (walked backwards, it is the same curve).
    ob::DubinsStateSpace::DubinsPath word = dubins.dubins(from, to);
    const ob::State *start = from;
    if (dubins.hasSymmetricInterpolate())
    {
        const ob::DubinsStateSpace::DubinsPath back = dubins.dubins(to, from);
        if (back.length() < word.length())
        {
            word = back;
            start = to;
        }
    }
    if (word.length() <= 0.0)
        return {};
    // The word is in units of the turning radius, which the space keeps to itself; its distance is radius x length.
    const double radius_m = dubins.distance(from, to) / word.length();
    std::vector<CurvePiece> out;
    for (int i = 0; i < 3; ++i)
        appendPiece(out, position_.position(start), position_.yaw(start), turnOf(word.type_[i]),
                    radius_m * word.length_[i], radius_m);
    return start == from ? out : reversed(out);
}

std::vector<CurvePiece> MotionCurve::reedsSheppPieces(const ob::State *from, const ob::State *to) const
{
    const auto &reeds_shepp = static_cast<const ob::ReedsSheppStateSpace &>(*space_);
    const ob::ReedsSheppStateSpace::ReedsSheppPath word = reeds_shepp.reedsShepp(from, to);
    if (word.length() <= 0.0)
        return {};
    const double radius_m = reeds_shepp.distance(from, to) / word.length();
    std::vector<CurvePiece> out;
    for (int i = 0; i < 5 && word.type_[i] != ob::ReedsSheppStateSpace::RS_NOP; ++i)
        appendPiece(out, position_.position(from), position_.yaw(from), turnOf(word.type_[i]),
                    radius_m * word.length_[i], radius_m);
    return out;
}

}  // namespace nbv_ompl
