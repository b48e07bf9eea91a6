#pragma once

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

#include "nbv/common/Types.hpp"

namespace nbv_ompl
{
/// Reads and writes the planar position (and, where the space has one, the heading) of states of the spaces the
/// exploration planners accept: RealVectorStateSpace of exactly two dimensions (x, y), and SE2StateSpace with the
/// spaces derived from it (Dubins, Reeds-Shepp). The planners set x, y and the heading only, so a space with more
/// dimensions (RealVectorStateSpace(3), a compound space) is refused rather than planned in half.
class StatePosition
{
public:
    /// Throws std::invalid_argument naming the space and its dimension when it is none of the above.
    explicit StatePosition(const ompl::base::StateSpacePtr &space);

    /// x and y of a state.
    nbv::Position position(const ompl::base::State *state) const;
    /// Sets x and y; sets the heading too when the space has one.
    void set(ompl::base::State *state, const nbv::Position &position_m, double yaw_rad = 0.0) const;
    /// The heading of a state (rad); 0 in spaces without one.
    double yaw(const ompl::base::State *state) const;
    /// True when the space's states have a heading.
    bool hasYaw() const { return kind_ == Kind::SE2; }

private:
    enum class Kind
    {
        RealVector,
        SE2
    };
    Kind kind_;
};

}  // namespace nbv_ompl
