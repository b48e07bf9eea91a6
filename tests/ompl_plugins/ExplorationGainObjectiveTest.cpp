#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>

#include "TestMaps.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"

namespace ob = ompl::base;
using nbv_ompl::CellWeighting;
using nbv_ompl::ExplorationGainObjective;

namespace
{
/// Left third unknown, middle third free, right third occupied; each 1 m x 1 m at 0.05 m.
std::shared_ptr<const nbv::OccupancyMap> threePatches()
{
    std::vector<std::string> rows(20, std::string(20, '?') + std::string(20, '.') + std::string(20, '#'));
    return std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
}

double weight(double gamma, double p)
{
    return std::exp(-gamma * (1.0 - 2.0 * p));
}

}  // namespace

TEST(ExplorationGainObjective, GainOfUniformPatchesEqualsTheFormula)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    const unsigned int n = objective.params().samples;
    const double p_free = map->probability(nbv::Index(30, 10));
    const double p_occupied = map->probability(nbv::Index(50, 10));
    EXPECT_NEAR(p_free, 0.1192, 1e-4);
    EXPECT_NEAR(p_occupied, 0.971, 1e-4);
    EXPECT_NEAR(objective.cellGain(nbv::Position(0.5, 0.5)), n * 1.0, 1e-9);
    EXPECT_NEAR(objective.cellGain(nbv::Position(1.5, 0.5)), n * weight(4.0, p_free), 1e-9);
    EXPECT_NEAR(objective.cellGain(nbv::Position(2.5, 0.5)), n * weight(4.0, p_occupied), 1e-6);
    // As written, an occupied cell weighs about 43, an unknown one 1 and a free one about 0.05.
    EXPECT_NEAR(weight(4.0, p_occupied), 43.4, 0.2);
    EXPECT_NEAR(weight(4.0, p_free), 0.0476, 1e-3);
}

TEST(ExplorationGainObjective, UnknownPeakVariantFavoursUnknownCells)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    ExplorationGainObjective::Params params;
    params.weighting = CellWeighting::UnknownPeak;
    const ExplorationGainObjective objective(si, map, params);
    const double unknown = objective.cellGain(nbv::Position(0.5, 0.5));
    EXPECT_GT(unknown, 10.0 * objective.cellGain(nbv::Position(1.5, 0.5)));
    EXPECT_GT(unknown, 10.0 * objective.cellGain(nbv::Position(2.5, 0.5)));
    EXPECT_THROW(nbv_ompl::parseCellWeighting("entropy"), std::invalid_argument);
}

TEST(ExplorationGainObjective, MotionGainDecaysWithDistanceAndLargerIsBetter)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    ob::ScopedState<ob::SE2StateSpace> from(si), to(si);
    from->setXY(0.3, 0.5);
    to->setXY(0.5, 0.8);
    const double distance = std::hypot(0.2, 0.3);
    EXPECT_NEAR(objective.motionCost(from.get(), to.get()).value(),
                objective.cellGain(nbv::Position(0.5, 0.8)) * std::exp(-0.5 * distance), 1e-12);
    EXPECT_TRUE(objective.isCostBetterThan(ob::Cost(2.0), ob::Cost(1.0)));
    EXPECT_FALSE(objective.isCostBetterThan(ob::Cost(1.0), ob::Cost(2.0)));
    EXPECT_TRUE(objective.isCostBetterThan(objective.identityCost(), objective.infiniteCost()));
    EXPECT_EQ(objective.combineCosts(ob::Cost(1.5), ob::Cost(2.0)).value(), 3.5);
}

TEST(ExplorationGainObjective, TheSameStateAlwaysHasTheSameGain)
{
    const auto map = threePatches();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ExplorationGainObjective objective(si, map);
    const nbv::Position border(1.02, 0.5);  // half unknown, half free: the samples matter
    const double first = objective.cellGain(border);
    EXPECT_EQ(objective.cellGain(border), first);
    EXPECT_GT(first, objective.cellGain(nbv::Position(1.5, 0.5)));
    EXPECT_LT(first, objective.cellGain(nbv::Position(0.5, 0.5)));
}
