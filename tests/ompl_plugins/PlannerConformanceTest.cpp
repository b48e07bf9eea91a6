// Every planner x every supported space x the cases a host meets: the contract of nbv_ompl::ExplorationPlanner,
// checked with the host's own SpaceInformation.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <string>
#include <tuple>

#include "TestMaps.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv/map/MapsFromMemory.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/base/StatePosition.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using nbv::Position;
using nbv_ompl::ExplorationPlanner;

namespace
{
constexpr double kRobotRadius_m = 0.2;

/// How the host checks states.
enum class Host
{
    RealVector2,
    SE2,
    Dubins,
    ReedsShepp,
    /// SE2 with the host's own validity checker (footprint on known-free cells) and OMPL's discrete motion validator.
    SE2OwnChecker
};

std::string nameOf(Host host)
{
    switch (host)
    {
        case Host::RealVector2:
            return "RealVector2";
        case Host::SE2:
            return "SE2";
        case Host::Dubins:
            return "Dubins";
        case Host::ReedsShepp:
            return "ReedsShepp";
        case Host::SE2OwnChecker:
            return "SE2OwnChecker";
    }
    return "unknown";
}

/// A 10 m x 6 m room at 0.05 m, walls round it and across it at x = 5 m with a 1 m door; the left half known free,
/// the right half (and the door) unknown unless `fully_known`; with `unseen_patch`, the cells within 0.15 m of
/// (2, 3) unknown too.
std::shared_ptr<nbv::OccupancyMap> room(bool fully_known, bool unseen_patch = false)
{
    std::vector<std::string> rows(120, std::string(200, '.'));
    for (int row = 0; row < 120; ++row)
        for (int column = 0; column < 200; ++column)
        {
            const int y_row = 119 - row;  // rows run from the top
            const bool outer = y_row == 0 || y_row == 119 || column == 0 || column == 199;
            const bool door = y_row >= 50 && y_row < 70;
            const bool inner = (column == 100 || column == 101) && !door;
            if (outer || inner)
                rows[row][column] = '#';
            else if (column >= 100 && !fully_known)
                rows[row][column] = '?';
            const Position center(0.05 * column + 0.025, 0.05 * y_row + 0.025);
            if (unseen_patch && (center - Position(2.0, 3.0)).norm() < 0.15)
                rows[row][column] = '?';
        }
    return std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(rows));
}

/// What an octomap_server publishes of the room: only the observed (known) cells of room(false), as voxels at
/// z = 0.325 m; the planners' map is sliced from it with the room's bounds, so the unobserved half is unknown.
std::shared_ptr<nbv::OccupancyMap> observedOnlyRoom()
{
    const std::shared_ptr<nbv::OccupancyMap> seen = room(false);
    const nbv::GridGeometry &grid = seen->geometry();
    octomap::OcTree tree(grid.resolution());
    for (int row = 0; row < grid.height(); ++row)
        for (int column = 0; column < grid.width(); ++column)
        {
            const nbv::CellState state = seen->state(nbv::Index(column, row));
            const Position center = grid.centerOf(nbv::Index(column, row));
            if (state != nbv::CellState::Unknown)
                tree.updateNode(octomap::point3d(center.x(), center.y(), 0.325), state == nbv::CellState::Occupied);
        }
    return std::make_shared<nbv::OccupancyMap>(nbv::occupancyMapFromOctree(tree, {0.2, 0.5}, grid));
}

/// A host's own problem: its space over the map, its checker, a start pose.
struct HostProblem
{
    std::shared_ptr<nbv::OccupancyMap> map;
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;

    HostProblem(Host host, bool fully_known) : HostProblem(host, room(fully_known)) {}

    HostProblem(Host host, std::shared_ptr<nbv::OccupancyMap> host_map) : map(std::move(host_map))
    {
        const auto type = host == Host::RealVector2  ? nbv_ompl::ExplorationSpaceType::RealVector2
                          : host == Host::Dubins     ? nbv_ompl::ExplorationSpaceType::Dubins
                          : host == Host::ReedsShepp ? nbv_ompl::ExplorationSpaceType::ReedsShepp
                                                     : nbv_ompl::ExplorationSpaceType::SE2;
        const ob::StateSpacePtr space = nbv_ompl::makeExplorationStateSpace(type, map->geometry(), 0.3);
        if (host == Host::SE2OwnChecker)
        {
            si = std::make_shared<ob::SpaceInformation>(space);
            auto footprint = std::make_shared<nbv::FootprintChecker>(*map, kRobotRadius_m);
            const nbv_ompl::StatePosition position(space);
            si->setStateValidityChecker([footprint, position](const ob::State *state)
                                        { return footprint->isKnownFree(position.position(state)); });
            si->setStateValidityCheckingResolution(0.005);
            si->setup();
        }
        else
            si = nbv_ompl::makeExplorationSpaceInformation(space, map, kRobotRadius_m);
        setStart(Position(2.0, 3.0));
    }

    void setStart(const Position &start_m)
    {
        pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::State *start = si->allocState();
        nbv_ompl::StatePosition(si->getStateSpace()).set(start, start_m, 0.3);
        pdef->addStartState(start);
        si->freeState(start);
    }

    ob::PlannerPtr planner(const std::string &name, unsigned int seed) const
    {
        ob::PlannerPtr planner = nbv_ompl::createPlanner(name, si, map);
        static_cast<ExplorationPlanner &>(*planner).setSeed(seed);
        planner->setProblemDefinition(pdef);
        planner->setup();
        return planner;
    }
};

/// The contract for an answer: every state after the start valid, every motion accepted, exact only at the goal.
void expectHonestAnswer(const HostProblem &problem, const ob::PlannerStatus &status, const std::string &what)
{
    SCOPED_TRACE(what + ": " + status.asString());
    if (status != ob::PlannerStatus::EXACT_SOLUTION && status != ob::PlannerStatus::APPROXIMATE_SOLUTION)
    {
        EXPECT_FALSE(problem.pdef->hasSolution());
        return;
    }
    ASSERT_TRUE(problem.pdef->hasSolution());
    const auto &path = static_cast<const og::PathGeometric &>(*problem.pdef->getSolutionPath());
    ASSERT_GE(path.getStateCount(), 1u);
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
    {
        EXPECT_TRUE(problem.si->isValid(path.getState(i))) << "state " << i;
        EXPECT_TRUE(problem.si->checkMotion(path.getState(i - 1), path.getState(i))) << "motion " << i;
    }
    if (problem.si->isValid(path.getState(0)))
    {
        EXPECT_TRUE(path.check());
    }
    const ob::State *last = path.getState(path.getStateCount() - 1);
    const bool at_goal = problem.pdef->getGoal()->isSatisfied(last);
    EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, at_goal);
    EXPECT_EQ(problem.pdef->hasApproximateSolution(), !at_goal);
    if (!at_goal)
    {
        EXPECT_GT(problem.pdef->getSolutionDifference(), 0.0);
    }
}

ob::PlannerStatus solveFor(const ob::PlannerPtr &planner, double seconds)
{
    return planner->solve(ob::timedPlannerTerminationCondition(seconds));
}

class PlannerConformance : public ::testing::TestWithParam<std::tuple<std::string, Host>>
{
protected:
    const std::string &planner() const { return std::get<0>(GetParam()); }
    Host host() const { return std::get<1>(GetParam()); }
    bool straight() const { return host() != Host::Dubins && host() != Host::ReedsShepp; }
};

}  // namespace

TEST_P(PlannerConformance, AnswersANormalMapWithAValidPath)
{
    HostProblem problem(host(), false);
    const ob::PlannerStatus status = solveFor(problem.planner(planner(), 1), 2.0);
    expectHonestAnswer(problem, status, "normal map");
    if (straight())
    {
        EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
            << status.asString();
    }
    EXPECT_FALSE(ExplorationPlanner::isExplorationComplete(status));
}

TEST_P(PlannerConformance, FindsFrontiersInAnObservedOnlyOctree)
{
    HostProblem problem(host(), observedOnlyRoom());
    ASSERT_FALSE(problem.map->frontierCells().empty());
    const ob::PlannerStatus status = solveFor(problem.planner(planner(), 1), 2.0);
    EXPECT_FALSE(ExplorationPlanner::isExplorationComplete(status)) << status.asString();
    expectHonestAnswer(problem, status, "observed-only octree");
    if (straight())
    {
        EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
            << status.asString();
    }
}

TEST_P(PlannerConformance, SaysCompleteOnAFullyKnownMapWhateverTheBudget)
{
    for (const double seconds : {2.0, 0.001, 0.0})
    {
        HostProblem problem(host(), true);
        const ob::PlannerPtr solver = problem.planner(planner(), 1);
        const ob::PlannerStatus status = solveFor(solver, seconds);
        EXPECT_TRUE(ExplorationPlanner::isExplorationComplete(status)) << seconds << " s: " << status.asString();
        EXPECT_TRUE(static_cast<const ExplorationPlanner &>(*solver).explorationComplete());
        ob::PlannerData data(problem.si);
        solver->getPlannerData(data);
        EXPECT_EQ(data.properties["exploration complete BOOLEAN"], "1");
    }
}

TEST_P(PlannerConformance, RefusesAStartInOrTouchingAWall)
{
    // In the outer wall; 0.15 m from its face (the 0.2 m footprint overlaps it); in the door's jamb.
    for (const Position &start : {Position(0.025, 3.0), Position(0.2, 3.0), Position(4.9, 2.0)})
    {
        HostProblem problem(host(), false);
        problem.setStart(start);
        const ob::PlannerStatus status = solveFor(problem.planner(planner(), 1), 1.0);
        EXPECT_EQ(status, ob::PlannerStatus::INVALID_START) << start.transpose() << ": " << status.asString();
    }
}

TEST_P(PlannerConformance, AcceptsAStartThatTouchesUnknownSpaceOnly)
{
    HostProblem problem(host(), false);
    problem.setStart(Position(4.85, 3.0));  // in front of the unknown door, clear of its jambs
    const ob::PlannerStatus status = solveFor(problem.planner(planner(), 1), 2.0);
    // A host's own checker refuses the start, and only it knows why: the planner refuses it too.
    if (host() == Host::SE2OwnChecker)
    {
        EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
        return;
    }
    EXPECT_NE(status, ob::PlannerStatus::INVALID_START);
    expectHonestAnswer(problem, status, "start touching unknown space");
}

TEST_P(PlannerConformance, AnswersAStartOnAnUnobservedPatch)
{
    // A robot at start-up: a 0.3 m patch under it has not been seen, so no valid motion leads away from the start.
    HostProblem problem(host(), room(false, true));
    const ob::PlannerStatus status = solveFor(problem.planner(planner(), 1), 1.0);
    if (host() == Host::SE2OwnChecker)
    {
        EXPECT_EQ(status, ob::PlannerStatus::INVALID_START);
        return;
    }
    EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
        << status.asString();
    expectHonestAnswer(problem, status, "start on an unobserved patch");
}

TEST_P(PlannerConformance, RefusesAGoalItCannotUse)
{
    HostProblem problem(host(), false);
    auto goal = std::make_shared<ob::GoalState>(problem.si);
    ob::State *state = problem.si->allocState();
    nbv_ompl::StatePosition(problem.si->getStateSpace()).set(state, Position(3.0, 4.0));
    goal->setState(state);
    problem.si->freeState(state);
    problem.pdef->setGoal(goal);
    EXPECT_EQ(solveFor(problem.planner(planner(), 1), 1.0), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
}

TEST_P(PlannerConformance, ReturnsWithinAnExpiredOrTinyBudget)
{
    for (const double seconds : {0.0, 0.001})
    {
        HostProblem problem(host(), false);
        const ob::PlannerStatus status = solveFor(problem.planner(planner(), 1), seconds);
        expectHonestAnswer(problem, status, std::to_string(seconds) + " s");
        EXPECT_FALSE(ExplorationPlanner::isExplorationComplete(status));
    }
}

TEST_P(PlannerConformance, AClearedPlannerAnswersAsAFreshOne)
{
    HostProblem problem(host(), false);
    const auto answer = [&](const ob::PlannerPtr &solver)
    {
        problem.pdef->clearSolutionPaths();
        // A budget the planner's own rules end well within, even under a sanitizer on a loaded machine: a budget
        // that stops the tree would make the two answers depend on timing, not on the seed.
        const ob::PlannerStatus status = solveFor(solver, 60.0);
        std::vector<Position> states;
        if (problem.pdef->hasSolution())
            for (const ob::State *state :
                 static_cast<og::PathGeometric &>(*problem.pdef->getSolutionPath()).getStates())
                states.push_back(nbv_ompl::StatePosition(problem.si->getStateSpace()).position(state));
        return std::make_pair(static_cast<int>(static_cast<ob::PlannerStatus::StatusType>(status)), states);
    };
    const ob::PlannerPtr used = problem.planner(planner(), 7);
    answer(used);
    used->clear();
    static_cast<ExplorationPlanner &>(*used).setSeed(7);
    EXPECT_EQ(answer(used), answer(problem.planner(planner(), 7)));
}

INSTANTIATE_TEST_SUITE_P(AllPlannersAndSpaces, PlannerConformance,
                         ::testing::Combine(::testing::Values("overshoot_rrt", "rh_nbv", "rrt_frontier",
                                                              "nearest_frontier", "tour_nbv"),
                                            ::testing::Values(Host::RealVector2, Host::SE2, Host::Dubins,
                                                              Host::ReedsShepp, Host::SE2OwnChecker)),
                         [](const auto &info)
                         { return std::get<0>(info.param) + "_" + nameOf(std::get<1>(info.param)); });
