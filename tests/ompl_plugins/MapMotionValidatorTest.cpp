#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <random>

#include "TestMaps.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/MapMotionValidator.hpp"

namespace ob = ompl::base;

TEST(MapMotionValidator, AgreesWithTheDiscreteValidator)
{
    // A 4 m x 3 m room with scattered obstacles and an unknown band.
    std::vector<std::string> rows(60, std::string(80, '.'));
    std::mt19937 rng(2);
    std::uniform_int_distribution<int> column(0, 79), row(0, 59);
    for (int i = 0; i < 25; ++i)
        rows[row(rng)][column(rng)] = '#';
    for (int r = 0; r < 60; ++r)
        for (int c = 60; c < 66; ++c)
            rows[r][c] = '?';
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const nbv_ompl::MapMotionValidator ours(si);
    const ob::DiscreteMotionValidator discrete(si);

    std::uniform_real_distribution<double> x(0.25, 3.75), y(0.25, 2.75);
    ob::ScopedState<ob::SE2StateSpace> from(si), to(si), ours_last(si), discrete_last(si);
    int valid = 0, invalid = 0, verdicts_differ = 0, same_last_valid = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        do  // checkMotion's contract: the motion starts at a valid state
            from->setXY(x(rng), y(rng));
        while (!si->isValid(from.get()));
        to->setXY(x(rng), y(rng));
        std::pair<ob::State *, double> ours_pair(ours_last.get(), 0.0), discrete_pair(discrete_last.get(), 0.0);
        const bool ours_ok = ours.checkMotion(from.get(), to.get(), ours_pair);
        const bool discrete_ok = discrete.checkMotion(from.get(), to.get(), discrete_pair);
        ASSERT_EQ(ours.checkMotion(from.get(), to.get()), ours_ok) << "trial " << trial;
        // FCL sweeps the whole way where the discrete validator samples it: ours may only be the stricter.
        ASSERT_TRUE(!ours_ok || discrete_ok) << "trial " << trial;
        verdicts_differ += ours_ok != discrete_ok ? 1 : 0;
        if (!ours_ok && !discrete_ok)
        {
            ASSERT_LE(ours_pair.second, discrete_pair.second + 1e-12) << "trial " << trial;
            same_last_valid += ours_pair.second == discrete_pair.second ? 1 : 0;
            ++invalid;
        }
        valid += discrete_ok ? 1 : 0;
    }
    EXPECT_GT(valid, 100);  // both kinds of answer were exercised
    EXPECT_GT(invalid, 100);
    RecordProperty("verdicts_differ", verdicts_differ);
    RecordProperty("same_last_valid", same_last_valid);
    RecordProperty("invalid", invalid);
    EXPECT_LE(verdicts_differ, 30);                  // the sweep's extra strictness is a sliver along the way
    EXPECT_GE(same_last_valid, invalid * 95 / 100);  // and the last valid state is nearly always the same
}

TEST(MapMotionValidator, AcceptsAMotionThatTurnsToFaceWest)
{
    // OMPL's SO2 interpolation from 3 pi / 4 towards -pi ends at +pi, which SO2's bounds [-pi, pi) refuse: the
    // motion's last step must be its end state, not an interpolation of it. (Every westward step of a route that
    // came from the north-west failed, and the frontier planners' answers stopped short, decision after decision.)
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(nbv_test::filledRows(40, 40, '.')));
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const nbv_ompl::MapMotionValidator validator(si);
    ob::ScopedState<ob::SE2StateSpace> from(si), to(si);
    from->setXY(1.05, 1.0);
    from->setYaw(0.75 * nbv::kPi);
    to->setXY(1.0, 1.0);
    to->setYaw(-nbv::kPi);
    ASSERT_TRUE(si->isValid(from.get()) && si->isValid(to.get()));
    EXPECT_TRUE(validator.checkMotion(from.get(), to.get()));
    std::pair<ob::State *, double> last_valid(nullptr, 0.0);
    EXPECT_TRUE(validator.checkMotion(from.get(), to.get(), last_valid));
}

TEST(MapMotionValidator, NeedsAMapValidityChecker)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(1.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    EXPECT_THROW(nbv_ompl::MapMotionValidator{si}, std::invalid_argument);
}
