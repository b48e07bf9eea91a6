#pragma once

#include <ompl/base/MotionValidator.h>

#include "nbv_ompl/base/MapValidityChecker.hpp"

namespace nbv_ompl
{
/// Checks motions against the map with the same answer as OMPL's DiscreteMotionValidator over a
/// MapValidityChecker, in fewer FCL queries.
///
/// In spaces whose motions are straight in the plane (RealVectorStateSpace, SE2StateSpace) the slice test runs at
/// every interpolated state, as the discrete validator does, but FCL runs once for the end state and once for a box
/// swept along the segment instead of once per state (and, when the way is blocked, a bisection of such queries
/// finds the last clear state). In spaces with curved motions (Dubins, Reeds-Shepp) every
/// interpolated state gets the full test. The state validity checker must be a MapValidityChecker.
class MapMotionValidator : public ompl::base::MotionValidator
{
public:
    /// Throws std::invalid_argument unless `si`'s state validity checker is a MapValidityChecker.
    explicit MapMotionValidator(const ompl::base::SpaceInformationPtr &si);

    /// True when the motion from the valid state `s1` to `s2`, along the space's interpolation, is valid.
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
    /// The same; when it is not valid, `last_valid` gets the last valid state and its fraction of the way.
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                     std::pair<ompl::base::State *, double> &last_valid) const override;

private:
    /// The state `step` of `segments` along the motion into `state`; the last one is s2 itself.
    void stateAtStep(const ompl::base::State *s1, const ompl::base::State *s2, unsigned int step, unsigned int segments,
                     ompl::base::State *state) const;
    /// Index of the first interpolated state (1..segments) that fails `test`, or segments + 1 if none does.
    template <typename Test>
    unsigned int firstFailure(const ompl::base::State *s1, const ompl::base::State *s2, unsigned int segments,
                              Test &&test) const;
    /// For a straight motion: the last step in [0, limit] up to which FCL finds the way clear (0 is s1 itself).
    unsigned int lastClearStep(const ompl::base::State *s1, const ompl::base::State *s2, unsigned int segments,
                               unsigned int limit) const;

    const MapValidityChecker *checker_;
    bool straight_;
};

}  // namespace nbv_ompl
