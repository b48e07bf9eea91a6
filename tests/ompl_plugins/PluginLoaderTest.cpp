// Loads the built plugin by path, as a host that does not link it would, and plans with it. This test links
// nbv_core and OMPL but not nbv_ompl_plugins.

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>

#include "TestMaps.hpp"
#include "nbv_ompl/PluginLoader.hpp"

namespace ob = ompl::base;

TEST(PluginLoader, ListsThePlannersThroughTheCEntryPoint)
{
    const nbv_ompl::PluginLoader loader(NBV_PLUGIN_PATH);
    const nbv_plugin &plugin = loader.plugin();
    EXPECT_EQ(plugin.abi_version, NBV_PLUGIN_ABI_VERSION);
    ASSERT_EQ(plugin.planner_count, 4u);
    EXPECT_STREQ(plugin.planner_name(0), "overshoot_rrt");
    EXPECT_NE(std::string(plugin.planner_description(0)).find("overshoot"), std::string::npos);
    EXPECT_EQ(plugin.planner_name(4), nullptr);
    const auto parameters = loader.factory().parameters("overshoot_rrt");
    const auto range = std::find_if(parameters.begin(), parameters.end(),
                                    [](const nbv_ompl::PlannerParameter &p) { return p.name == "range"; });
    ASSERT_NE(range, parameters.end());
    EXPECT_EQ(std::stod(range->default_value), 1.5);
    EXPECT_FALSE(range->range.empty());
}

TEST(PluginLoader, PlansWithAPlannerCreatedByName)
{
    const nbv_ompl::PluginLoader loader(NBV_PLUGIN_PATH);
    const nbv_ompl::PlannerFactory &factory = loader.factory();
    std::vector<std::string> rows(60, std::string(100, '.'));
    for (auto &row : rows)
        std::fill(row.begin() + 70, row.end(), '?');
    const auto map = std::make_shared<const nbv::OccupancyMap>(nbv_test::mapFromRows(rows));

    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(0, 5.0);
    bounds.setHigh(1, 3.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    factory.useMapForValidity(si, map, 0.2);
    ob::ScopedState<ob::SE2StateSpace> start(space);
    start->setXY(1.0, 1.5);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start);
    pdef->setGoal(factory.frontierGoal(si, map));
    {
        const ob::PlannerPtr planner = factory.create("overshoot_rrt", si, map);
        planner->setProblemDefinition(pdef);
        ASSERT_TRUE(planner->solve(ob::timedPlannerTerminationCondition(5.0)));
    }
    const auto *view = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates().back();
    EXPECT_GT(view->as<ob::SE2StateSpace::StateType>()->getX(), 2.5);
    EXPECT_THROW(factory.create("no_such_planner", si, map), std::invalid_argument);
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
