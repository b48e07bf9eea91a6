// The factory a plugin host reaches through the C entry point, called here by a host that links the library.

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>

#include <cstdint>
#include <string>

#include "TestMaps.hpp"
#include "nbv_ompl/PlannerFactory.hpp"
#include "nbv_ompl/Plugin.h"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"

namespace ob = ompl::base;

namespace
{
/// A 5 x 3 m room at 0.05 m, known free on its left 3.5 m.
std::shared_ptr<const nbv::OccupancyMap> halfKnownRoom()
{
    std::vector<std::string> rows(60, std::string(100, '.'));
    for (auto &row : rows)
        std::fill(row.begin() + 70, row.end(), '?');
    return std::make_shared<const nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
}

/// The view overshoot_rrt, made and seeded by the factory, chooses from (1, 1.5).
nbv::Position seededView(const std::shared_ptr<const nbv::OccupancyMap> &map, std::uint_fast32_t seed)
{
    const nbv_ompl::PlannerFactory &factory = nbv_ompl::plannerFactory();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE2StateSpace> start(si);
    start->setXY(1.0, 1.5);
    pdef->addStartState(start);
    pdef->setGoal(factory.frontierGoal(si, map));
    const ob::PlannerPtr planner = factory.create("overshoot_rrt", si, map);
    factory.seed(*planner, seed);
    planner->setProblemDefinition(pdef);
    if (!planner->solve(ob::timedPlannerTerminationCondition(5.0)))
        return {-1.0, -1.0};
    const auto *view = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates().back();
    return {view->as<ob::SE2StateSpace::StateType>()->getX(), view->as<ob::SE2StateSpace::StateType>()->getY()};
}

}  // namespace

TEST(PlannerFactory, SeedsItsPlannersReproducibly)
{
    const auto map = halfKnownRoom();
    const nbv::Position first = seededView(map, 4);
    EXPECT_GT(first.x(), 2.5);
    EXPECT_EQ(seededView(map, 4), first);
}

TEST(PlannerFactory, RefusesToSeedAPlannerItDidNotMake)
{
    const auto map = halfKnownRoom();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    ompl::geometric::RRT rrt(si);
    try
    {
        nbv_ompl::plannerFactory().seed(rrt, 1);
        ADD_FAILURE() << "seeded OMPL's RRT";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find("cannot seed planner 'RRT'"), std::string::npos) << error.what();
    }
}

TEST(PlannerFactory, MakesTheGainObjectiveWithThePapersParameters)
{
    const auto map = halfKnownRoom();
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    const ob::OptimizationObjectivePtr objective = nbv_ompl::plannerFactory().gainObjective(si, map);
    const auto gain = std::dynamic_pointer_cast<nbv_ompl::ExplorationGainObjective>(objective);
    ASSERT_NE(gain, nullptr);
    const nbv_ompl::ExplorationGainObjective::Params defaults;
    EXPECT_EQ(gain->params().lambda, defaults.lambda);
    EXPECT_EQ(gain->params().radius_m, defaults.radius_m);
    EXPECT_EQ(gain->params().samples, defaults.samples);
    EXPECT_EQ(nbv_explore_plugin()->abi_version, 2u);
}
