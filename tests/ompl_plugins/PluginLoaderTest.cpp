// Loads the built plugin by path, as a host that does not link it would, and plans with it. This test links
// nbv_core and OMPL but not nbv_ompl_plugins.

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "TestMaps.hpp"
#include "nbv_ompl/PluginLoader.hpp"

namespace ob = ompl::base;

TEST(PluginLoader, ListsThePlannersThroughTheCEntryPoint)
{
    const nbv_ompl::PluginLoader loader(NBV_PLUGIN_PATH);
    const nbv_plugin &plugin = loader.plugin();
    EXPECT_EQ(plugin.abi_version, NBV_PLUGIN_ABI_VERSION);
    ASSERT_EQ(plugin.planner_count, 5u);
    EXPECT_STREQ(plugin.planner_name(0), "overshoot_rrt");
    EXPECT_NE(std::string(plugin.planner_description(0)).find("overshoot"), std::string::npos);
    EXPECT_STREQ(plugin.planner_name(4), "tour_nbv");
    EXPECT_EQ(plugin.planner_name(5), nullptr);
    const auto parameters = loader.factory().parameters("overshoot_rrt");
    const auto range = std::find_if(parameters.begin(), parameters.end(),
                                    [](const nbv_ompl::PlannerParameter &p) { return p.name == "range"; });
    ASSERT_NE(range, parameters.end());
    EXPECT_EQ(std::stod(range->default_value), 1.5);
    EXPECT_FALSE(range->range.empty());
}

namespace
{
/// A 5 x 3 m room at 0.05 m, known free on its left 3.5 m, with the robot at (1, 1.5) in an SE2 space, set up
/// through the loaded factory alone.
struct Exploration
{
    explicit Exploration(const nbv_ompl::PlannerFactory &factory)
    {
        std::vector<std::string> rows(60, std::string(100, '.'));
        for (auto &row : rows)
            std::fill(row.begin() + 70, row.end(), '?');
        map = std::make_shared<const nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
        auto space = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(0, 5.0);
        bounds.setHigh(1, 3.0);
        space->setBounds(bounds);
        si = std::make_shared<ob::SpaceInformation>(space);
        factory.useMapForValidity(si, map, 0.2);
        start = std::make_unique<ob::ScopedState<ob::SE2StateSpace>>(space);
        (*start)->setXY(1.0, 1.5);
        goal = factory.frontierGoal(si, map);
    }

    /// A fresh problem definition, so that each planner answers the same query.
    ob::ProblemDefinitionPtr problem() const
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->addStartState(*start);
        pdef->setGoal(goal);
        return pdef;
    }

    std::shared_ptr<const nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
    std::unique_ptr<ob::ScopedState<ob::SE2StateSpace>> start;
    ob::GoalPtr goal;
};

/// The x of the view a planner of the factory chooses, seeded with `seed`.
double viewX(const nbv_ompl::PlannerFactory &factory, const Exploration &exploration, std::uint_fast32_t seed)
{
    const ob::ProblemDefinitionPtr pdef = exploration.problem();
    const ob::PlannerPtr planner = factory.create("overshoot_rrt", exploration.si, exploration.map);
    factory.seed(*planner, seed);
    planner->setProblemDefinition(pdef);
    if (!planner->solve(ob::timedPlannerTerminationCondition(5.0)))
        return -1.0;
    const ob::State *view = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates().back();
    return view->as<ob::SE2StateSpace::StateType>()->getX();
}

}  // namespace

TEST(PluginLoader, PlansWithAPlannerCreatedByName)
{
    const nbv_ompl::PluginLoader loader(NBV_PLUGIN_PATH);
    const nbv_ompl::PlannerFactory &factory = loader.factory();
    const Exploration exploration(factory);
    const ob::ProblemDefinitionPtr pdef = exploration.problem();
    {
        const ob::PlannerPtr planner = factory.create("overshoot_rrt", exploration.si, exploration.map);
        planner->setProblemDefinition(pdef);
        ASSERT_TRUE(planner->solve(ob::timedPlannerTerminationCondition(5.0)));
    }
    const auto *view = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates().back();
    EXPECT_GT(view->as<ob::SE2StateSpace::StateType>()->getX(), 2.5);
    EXPECT_THROW(factory.create("no_such_planner", exploration.si, exploration.map), std::invalid_argument);
}

TEST(PluginLoader, SeedsThePlannersItCreates)
{
    const nbv_ompl::PluginLoader loader(NBV_PLUGIN_PATH);
    const nbv_ompl::PlannerFactory &factory = loader.factory();
    const Exploration exploration(factory);
    const double first = viewX(factory, exploration, 11);
    EXPECT_GT(first, 2.5);
    EXPECT_EQ(viewX(factory, exploration, 11), first);
    for (const auto &[name, description] : factory.planners())
        EXPECT_NO_THROW(factory.seed(*factory.create(name, exploration.si, exploration.map), 1)) << name;
    // A planner the plugin did not make has no generator of ours to seed.
    ompl::geometric::RRT rrt(exploration.si);
    EXPECT_THROW(factory.seed(rrt, 1), std::invalid_argument);
}

TEST(PluginLoader, MakesTheGainObjective)
{
    const nbv_ompl::PluginLoader loader(NBV_PLUGIN_PATH);
    const nbv_ompl::PlannerFactory &factory = loader.factory();
    const Exploration exploration(factory);
    const ob::OptimizationObjectivePtr gain = factory.gainObjective(exploration.si, exploration.map);
    ASSERT_NE(gain, nullptr);
    EXPECT_TRUE(gain->isCostBetterThan(ob::Cost(1.0), ob::Cost(2.0)));  // an information-weighted length: minimised
    // A metre beside the unknown part costs less than a metre on known-free floor.
    ob::ScopedState<ob::SE2StateSpace> known(exploration.si), frontier(exploration.si);
    known->setXY(1.0, 1.5);
    frontier->setXY(3.5, 1.5);
    EXPECT_TRUE(gain->isCostBetterThan(gain->stateCost(frontier.get()), gain->stateCost(known.get())));
}

TEST(PluginLoader, RefusesAPluginOfAnotherAbiVersion)
{
    try
    {
        nbv_ompl::PluginLoader loader(NBV_OLD_ABI_PLUGIN_PATH);
        ADD_FAILURE() << "loaded a plugin of ABI version 1";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find("it has plugin ABI version 1, this host expects 2"), std::string::npos)
            << error.what();
    }
}

TEST(PluginLoader, NamesTheLibraryWhenItCannotLoadIt)
{
    const auto expectError = [](const std::string &path, const std::string &fragment)
    {
        try
        {
            nbv_ompl::PluginLoader loader(path);
            ADD_FAILURE() << "loaded " << path;
        }
        catch (const std::runtime_error &error)
        {
            EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
            EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
        }
    };
    expectError("/nonexistent/libnbv_ompl_plugins.so", "cannot load plugin");
    expectError(NBV_CORE_PATH, "no nbv_explore_plugin entry point");
}
