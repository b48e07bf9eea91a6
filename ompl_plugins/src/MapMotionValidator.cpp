#include "nbv_ompl/MapMotionValidator.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include <stdexcept>

namespace ob = ompl::base;

namespace nbv_ompl
{
namespace
{
bool hasStraightMotions(const ob::StateSpacePtr &space)
{
    return !std::dynamic_pointer_cast<ob::DubinsStateSpace>(space) &&
           !std::dynamic_pointer_cast<ob::ReedsSheppStateSpace>(space);
}

}  // namespace

MapMotionValidator::MapMotionValidator(const ob::SpaceInformationPtr &si)
  : ob::MotionValidator(si)
  , checker_(dynamic_cast<const MapValidityChecker *>(si->getStateValidityChecker().get()))
  , straight_(hasStraightMotions(si->getStateSpace()))
{
    if (checker_ == nullptr)
        throw std::invalid_argument("MapMotionValidator needs a MapValidityChecker as the state validity checker");
}

template <typename Test>
unsigned int MapMotionValidator::firstFailure(const ob::State *s1, const ob::State *s2, unsigned int segments,
                                              Test &&test) const
{
    ob::State *state = si_->allocState();
    unsigned int step = 1;
    for (; step <= segments; ++step)
    {
        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(step) / segments, state);
        if (!test(state))
            break;
    }
    si_->freeState(state);
    return step;
}

bool MapMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
{
    std::pair<ob::State *, double> unused(nullptr, 0.0);
    return checkMotion(s1, s2, unused);
}

bool MapMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                     std::pair<ob::State *, double> &last_valid) const
{
    const unsigned int segments = std::max(1u, si_->getStateSpace()->validSegmentCount(s1, s2));
    const StatePosition &position = checker_->statePosition();
    unsigned int failure = 0;
    if (straight_)
    {
        // The cheap slice test at every step, then FCL for the swept box and the end disk.
        failure = firstFailure(s1, s2, segments,
                               [&](const ob::State *state)
                               { return si_->satisfiesBounds(state) && checker_->isKnownFree(state); });
        const bool slice_clear = failure > segments;
        if (slice_clear &&
            !checker_->footprint().sweepCollidesWithOctree(position.position(s1), position.position(s2)) &&
            !checker_->footprint().collidesWithOctree(position.position(s2)))
        {
            valid_++;
            return true;
        }
        if (slice_clear || checker_->footprint().sweepCollidesWithOctree(position.position(s1), position.position(s2)))
            failure = firstFailure(s1, s2, segments, [&](const ob::State *state) { return si_->isValid(state); });
    }
    else
        failure = firstFailure(s1, s2, segments, [&](const ob::State *state) { return si_->isValid(state); });

    if (failure > segments)
    {
        valid_++;
        return true;
    }
    last_valid.second = static_cast<double>(failure - 1) / segments;
    if (last_valid.first != nullptr)
        si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    invalid_++;
    return false;
}

}  // namespace nbv_ompl
