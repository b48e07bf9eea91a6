#include "nbv_ompl/base/MapMotionValidator.hpp"

#include "nbv_ompl/base/ExplorationSpace.hpp"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <stdexcept>

namespace ob = ompl::base;

namespace nbv_ompl
{
MapMotionValidator::MapMotionValidator(const ob::SpaceInformationPtr &si)
  : ob::MotionValidator(si)
  , checker_(dynamic_cast<const MapValidityChecker *>(si->getStateValidityChecker().get()))
  , straight_(hasStraightMotions(si->getStateSpace()))
{
    if (checker_ == nullptr)
        throw std::invalid_argument("MapMotionValidator needs a MapValidityChecker as the state validity checker");
}

void MapMotionValidator::stateAtStep(const ob::State *s1, const ob::State *s2, unsigned int step, unsigned int segments,
                                     ob::State *state) const
{
    // The last step is s2 itself, as in OMPL's DiscreteMotionValidator: interpolating to it need not give it back
    // (OMPL's SO2 interpolation from 3 pi / 4 to -pi ends at +pi, outside SO2's bounds), and a motion must not fail
    // at an end state that isValid() accepts.
    if (step == segments)
        si_->copyState(state, s2);
    else
        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(step) / segments, state);
}

template <typename Test>
unsigned int MapMotionValidator::firstFailure(const ob::State *s1, const ob::State *s2, unsigned int segments,
                                              Test &&test) const
{
    ob::State *state = si_->allocState();
    unsigned int step = 1;
    for (; step <= segments; ++step)
    {
        stateAtStep(s1, s2, step, segments, state);
        if (!test(state))
            break;
    }
    si_->freeState(state);
    return step;
}

unsigned int MapMotionValidator::lastClearStep(const ob::State *s1, const ob::State *s2, unsigned int segments,
                                               unsigned int limit) const
{
    // The way to step k is clear when FCL finds nothing in the box swept from s1 to it nor in the disk at it: with
    // s1 valid, that covers the disk at every step before k, so clearness only ever turns off along the way and
    // a bisection finds where, in a handful of FCL queries instead of one per step.
    const StatePosition &position = checker_->statePosition();
    const nbv::Position from = position.position(s1);
    ob::State *state = si_->allocState();
    const auto clear = [&](unsigned int step)
    {
        stateAtStep(s1, s2, step, segments, state);
        const nbv::Position to = position.position(state);
        return !checker_->footprint().sweepCollidesWithOctree(from, to) &&
               !checker_->footprint().collidesWithOctree(to);
    };
    unsigned int last_clear = 0;
    if (limit > 0 && clear(limit))
        last_clear = limit;
    else
        for (unsigned int blocked = limit; blocked - last_clear > 1;)
        {
            const unsigned int middle = last_clear + (blocked - last_clear) / 2;
            (clear(middle) ? last_clear : blocked) = middle;
        }
    si_->freeState(state);
    return last_clear;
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
    unsigned int failure = 0;
    if (straight_)
    {
        // The cheap slice test at every step, then FCL only for the part of the way the slice lets through.
        failure = firstFailure(s1, s2, segments,
                               [&](const ob::State *state)
                               { return si_->satisfiesBounds(state) && checker_->isKnownFree(state); });
        failure = std::min(failure, lastClearStep(s1, s2, segments, failure - 1) + 1);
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
