#include "nbv_ompl/base/StatePosition.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
/// "'RealVectorSpace3' of dimension 3", for messages.
std::string describe(const ob::StateSpacePtr &space)
{
    if (!space)
        return "null";
    return "'" + space->getName() + "' of dimension " + std::to_string(space->getDimension());
}

}  // namespace

StatePosition::StatePosition(const ob::StateSpacePtr &space)
{
    // Exactly two dimensions: the planners set x and y only, so a third would keep whatever the state held and the
    // tree would never reach samples spread along it (overshoot_rrt in RealVectorStateSpace(3) ran into its time
    // limit).
    if (std::dynamic_pointer_cast<ob::SE2StateSpace>(space))
        kind_ = Kind::SE2;
    else if (auto vector = std::dynamic_pointer_cast<ob::RealVectorStateSpace>(space);
             vector && vector->getDimension() == 2)
        kind_ = Kind::RealVector;
    else
        throw std::invalid_argument("state space " + describe(space) +
                                    " is not supported by the exploration planners: use RealVectorStateSpace(2) or "
                                    "SE2StateSpace (or Dubins / Reeds-Shepp)");
}

nbv::Position StatePosition::position(const ob::State *state) const
{
    if (kind_ == Kind::SE2)
    {
        const auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        return {se2->getX(), se2->getY()};
    }
    const auto *vector = state->as<ob::RealVectorStateSpace::StateType>();
    return {vector->values[0], vector->values[1]};
}

void StatePosition::set(ob::State *state, const nbv::Position &position_m, double yaw_rad) const
{
    if (kind_ == Kind::SE2)
    {
        auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(position_m.x(), position_m.y());
        // OMPL's SO2 holds [-pi, pi): atan2 may return pi itself.
        double yaw = std::remainder(yaw_rad, 2.0 * nbv::kPi);
        if (yaw >= nbv::kPi)
            yaw -= 2.0 * nbv::kPi;
        se2->setYaw(yaw);
        return;
    }
    auto *vector = state->as<ob::RealVectorStateSpace::StateType>();
    vector->values[0] = position_m.x();
    vector->values[1] = position_m.y();
}

double StatePosition::yaw(const ob::State *state) const
{
    return kind_ == Kind::SE2 ? state->as<ob::SE2StateSpace::StateType>()->getYaw() : 0.0;
}

}  // namespace nbv_ompl
