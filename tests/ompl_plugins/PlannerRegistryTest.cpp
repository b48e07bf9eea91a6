#include <gtest/gtest.h>

#include "TestMaps.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"

TEST(PlannerRegistry, CreatesPlannersByName)
{
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(nbv_test::filledRows(20, 20, '.')));
    const auto si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    ASSERT_FALSE(nbv_ompl::plannerRegistry().empty());
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
    {
        EXPECT_FALSE(entry.description.empty());
        EXPECT_NE(nbv_ompl::createPlanner(entry.name, si, map), nullptr) << entry.name;
    }
    EXPECT_EQ(nbv_ompl::findPlanner("overshoot_rrt").name, "overshoot_rrt");
}

TEST(PlannerRegistry, NamesWhatIsWrong)
{
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(nbv_test::filledRows(20, 20, '.')));
    const auto si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    try
    {
        nbv_ompl::createPlanner("rrt_magic", si, map);
        FAIL();
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find("overshoot_rrt"), std::string::npos) << error.what();
    }
    const auto planner = nbv_ompl::createPlanner("overshoot_rrt", si, map);
    EXPECT_THROW(nbv_ompl::applyParameters(*planner, {{"no_such_parameter", "1"}}), std::invalid_argument);
    try
    {
        nbv_ompl::applyParameters(*planner, {{"range", "-3"}});
        FAIL();
    }
    catch (const std::invalid_argument &error)
    {
        // Refused before OMPL sees it (OMPL would warn first), with the range as an interval.
        EXPECT_NE(std::string(error.what()).find("'range' of planner overshoot_rrt: it must be in [0.1, 10]"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_THROW(nbv_ompl::applyParameters(*planner, {{"range", "far"}}), std::invalid_argument);
    EXPECT_THROW(nbv_ompl::applyParameters(*planner, {{"cell_weighting", "entropy"}}), std::invalid_argument);
    // A whole-number parameter takes whole numbers only: OMPL would read "1e3" as 1 and "2.5" as 2 without a word.
    for (const char *cut : {"1e3", "2.5", "", "+"})
        EXPECT_THROW(nbv_ompl::applyParameters(*planner, {{"max_iterations", cut}}), std::invalid_argument) << cut;
    nbv_ompl::applyParameters(*planner, {{"max_iterations", "1000"}});
    EXPECT_EQ(nbv_ompl::parameterValues(*planner).at("max_iterations"), "1000");
    nbv_ompl::applyParameters(*planner, {{"range", "2.5"}, {"cell_weighting", "unknown_peak"}});
    const auto values = nbv_ompl::parameterValues(*planner);
    EXPECT_EQ(std::stod(values.at("range")), 2.5);
    EXPECT_EQ(values.at("cell_weighting"), "unknown_peak");
}
