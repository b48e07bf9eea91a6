// Every exploration planner on every state space it accepts: RealVector(2), SE2, Dubins and Reeds-Shepp.

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <stdexcept>
#include <string>
#include <tuple>

#include "TestMaps.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/base/StatePosition.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv_ompl::ExplorationSpaceType;

namespace
{
/// A 6 x 4 m room at 0.05 m, known free on its left two thirds, unknown on the right, with a pillar.
std::shared_ptr<const nbv::OccupancyMap> partlyKnownRoom()
{
    std::vector<std::string> rows(80, std::string(120, '.'));
    for (int row = 0; row < 80; ++row)
        for (int column = 0; column < 120; ++column)
        {
            if (row == 0 || row == 79 || column == 0)
                rows[row][column] = '#';
            else if (column >= 80)
                rows[row][column] = '?';
            else if (row >= 30 && row < 40 && column >= 40 && column < 46)
                rows[row][column] = '#';
        }
    return std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
}

const char *spaceName(ExplorationSpaceType type)
{
    switch (type)
    {
        case ExplorationSpaceType::RealVector2:
            return "RealVector2";
        case ExplorationSpaceType::SE2:
            return "SE2";
        case ExplorationSpaceType::Dubins:
            return "Dubins";
        case ExplorationSpaceType::ReedsShepp:
            return "ReedsShepp";
    }
    return "unknown";
}

using Case = std::tuple<ExplorationSpaceType, std::string>;

class StateSpaces : public testing::TestWithParam<Case>
{
};

}  // namespace

TEST_P(StateSpaces, PlansAValidPathToAFrontier)
{
    const auto [type, planner_name] = GetParam();
    const auto map = partlyKnownRoom();
    const ob::StateSpacePtr space = nbv_ompl::makeExplorationStateSpace(type, map->geometry(), 0.4);
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(space, map, 0.2);
    const nbv_ompl::StatePosition position(space);

    ob::ScopedState<> start(space);
    position.set(start.get(), nbv::Position(1.0, 2.0), 0.0);
    ASSERT_TRUE(si->isValid(start.get()));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<nbv_ompl::FrontierGoal>(si, map));
    const ob::PlannerPtr planner = nbv_ompl::createPlanner(planner_name, si, map);
    std::dynamic_pointer_cast<nbv_ompl::ExplorationPlanner>(planner)->setSeed(3);
    planner->setProblemDefinition(pdef);
    planner->setup();

    const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(5.0));
    ASSERT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
        << status.asString();
    const auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    ASSERT_GE(path->getStateCount(), 2u);
    EXPECT_TRUE(space->equalStates(path->getState(0), start.get()));
    const nbv::Position view = position.position(path->getStates().back());
    EXPECT_EQ(map->stateAt(view), nbv::CellState::Free);
    if (planner_name == "rh_nbv")  // receding horizon: only the first edge of the best branch
        EXPECT_GT((view - nbv::Position(1.0, 2.0)).norm(), 0.1);
    else
        EXPECT_GT(view.x(), 2.0);  // towards the unknown part
    // The tree planners' path is a branch of their tree: every state and every motion along the space's own
    // interpolation is valid. The frontier planners name a frontier point, which the footprint may overhang into
    // unknown space; navigation takes the robot there.
    if (planner_name == "overshoot_rrt" || planner_name == "rh_nbv")
    {
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
            EXPECT_TRUE(si->isValid(path->getState(i))) << "state " << i;
        for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
            EXPECT_TRUE(si->checkMotion(path->getState(i), path->getState(i + 1))) << "motion " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(
    EveryPlannerOnEverySpace, StateSpaces,
    testing::Combine(testing::Values(ExplorationSpaceType::RealVector2, ExplorationSpaceType::SE2,
                                     ExplorationSpaceType::Dubins, ExplorationSpaceType::ReedsShepp),
                     testing::Values("overshoot_rrt", "rh_nbv", "rrt_frontier", "nearest_frontier", "tour_nbv")),
    [](const testing::TestParamInfo<Case> &info)
    { return std::string(spaceName(std::get<0>(info.param))) + "_" + std::get<1>(info.param); });

TEST(StateSpaces, RefusesABadTurningRadius)
{
    const nbv::GridGeometry grid(nbv::Position(0, 0), 0.05, 10, 10);
    EXPECT_THROW(nbv_ompl::makeExplorationStateSpace(ExplorationSpaceType::Dubins, grid, 0.0), std::invalid_argument);
    EXPECT_NO_THROW(nbv_ompl::makeExplorationStateSpace(ExplorationSpaceType::RealVector2, grid, 0.0));
}

TEST(StateSpaces, RefusesSpacesThePlannersCannotPlanIn)
{
    const auto refusal = [](const ob::StateSpacePtr &space)
    {
        try
        {
            nbv_ompl::StatePosition position(space);
        }
        catch (const std::invalid_argument &error)
        {
            return std::string(error.what());
        }
        return std::string("(accepted)");
    };
    // The planners set x and y only: a third dimension would never be planned in.
    auto xyz = std::make_shared<ob::RealVectorStateSpace>(3);
    xyz->setName("xyz");
    const std::string three = refusal(xyz);
    EXPECT_NE(three.find("state space 'xyz' of dimension 3 is not supported"), std::string::npos) << three;
    const std::string one = refusal(std::make_shared<ob::RealVectorStateSpace>(1));
    EXPECT_NE(one.find("of dimension 1 "), std::string::npos) << one;
    EXPECT_NE(refusal(std::make_shared<ob::SO2StateSpace>()).find("not supported"), std::string::npos);
    EXPECT_NE(refusal(nullptr).find("state space null"), std::string::npos);
    EXPECT_EQ(refusal(std::make_shared<ob::RealVectorStateSpace>(2)), "(accepted)");
    EXPECT_EQ(refusal(std::make_shared<ob::DubinsStateSpace>(0.5)), "(accepted)");
    EXPECT_EQ(refusal(std::make_shared<ob::ReedsSheppStateSpace>(0.5)), "(accepted)");

    // Creating a planner for such a space is refused the same way, by name, through the registry.
    const auto map = partlyKnownRoom();
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(0.0, 6.0);
    const auto si = std::make_shared<ob::SpaceInformation>(space);
    EXPECT_THROW(nbv_ompl::createPlanner("overshoot_rrt", si, map), std::invalid_argument);
}
