// The answers of the tree planners on the shipped maze snapshots, pinned bit for bit for fixed seeds: a change that
// only makes a planner faster must leave every chosen state, and the size of the tree it grew, exactly as it was.

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "nbv/common/Footprint.hpp"
#include "nbv/common/RobotModel.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
/// One decision as nbv_decision_benchmark poses it: the snapshot, the robot's pose from its `.pose` file, states
/// checked with the footprint's navigation radius, the frontier goal at its reach and the paper's gain objective.
/// Returns the status, the tree's vertex count and every state of the path, the doubles in hexadecimal.
std::string decide(const std::string &planner_name, int coverage, unsigned int seed)
{
    const std::string stem = std::string(NBV_MAPS_DIR) + "/maze_coverage_" + std::to_string(coverage);
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv::OccupancyMap::load(stem + ".bt"));
    double x = 0.0, y = 0.0, yaw = 0.0;
    std::ifstream(stem + ".pose") >> x >> y >> yaw;
    const nbv::Footprint footprint(nbv::RobotConfig{}.radius_m, map->resolution());
    const ob::SpaceInformationPtr si = nbv_ompl::makeExplorationSpaceInformation(map, footprint.navigationRadius());
    const auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE2StateSpace> start(si);
    start->setXY(x, y);
    start->setYaw(yaw);
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<nbv_ompl::FrontierGoal>(si, map, footprint.frontierReach()));
    pdef->setOptimizationObjective(std::make_shared<nbv_ompl::ExplorationGainObjective>(si, map));

    const ob::PlannerPtr planner = nbv_ompl::createPlanner(planner_name, si, map);
    dynamic_cast<nbv_ompl::ExplorationPlanner &>(*planner).setSeed(seed);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(60.0);
    ob::PlannerData data(si);
    planner->getPlannerData(data);

    std::string answer = status.asString() + ", " + std::to_string(data.numVertices()) + " vertices:";
    if (const auto *path = dynamic_cast<const og::PathGeometric *>(pdef->getSolutionPath().get()))
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
        {
            const auto *state = path->getState(i)->as<ob::SE2StateSpace::StateType>();
            char text[96];
            std::snprintf(text, sizeof text, " %a %a %a", state->getX(), state->getY(), state->getYaw());
            answer += text;
        }
    return answer;
}

}  // namespace

TEST(DecisionAnswers, OvershootRrtIsPinnedOnEachSnapshot)
{
    EXPECT_EQ(decide("overshoot_rrt", 10, 7),
              "Exact solution, 25 vertices: 0x1.9161e4f765fd9p+1 0x1.70811b1d92b8p+2 0x1.962046c764aep+0 "
              "0x1.5760ced25badap+1 0x1.cc04c7cb0c0f5p+2 0x1.e0b0bd9a9307ep+0 0x1.aed036b84b874p+1 "
              "0x1.b1ac98c7c49d4p+2 -0x1.15acb38e43518p-1 0x1.012b7fa92aee8p+2 0x1.ac8882cc0913cp+2 "
              "-0x1.f5af331472debp-4 0x1.09261d78d8b78p+2 0x1.c3a9cdae1c111p+2 0x1.3d1607c89b6c2p+0 "
              "0x1.167a5e5c21f0dp+2 0x1.d116dbf8c1b36p+2 0x1.93fa56477411p-1 0x1.6756f7e597613p+2 "
              "0x1.d6d9a109261f4p+2 0x1.22a51048707aap-2");
    EXPECT_EQ(decide("overshoot_rrt", 50, 7),
              "Exact solution, 17 vertices: 0x1.51851eb851eb8p+3 0x1.8ea3d70a3d70ap+3 0x1.64efd9414f55bp-5 "
              "0x1.817f06d6ecabdp+3 0x1.9026c3fc44a48p+3 0x1.01fe36d247118p-5 0x1.732901727a163p+3 "
              "0x1.6c931d4257746p+3 -0x1.7364968fa6a82p+0");
    EXPECT_EQ(decide("overshoot_rrt", 80, 7),
              "Exact solution, 316 vertices: 0x1.16240b780346ep+4 0x1.b922d0e560419p+2 -0x1.796ad560f004ep-4 "
              "0x1.2ae1405e4b5d7p+4 0x1.baf779e33cc83p+2 0x1.69820810d0602p-6 0x1.2e1fecc606ea5p+4 "
              "0x1.f65340bfc7904p+2 0x1.5b03b728ba796p+0 0x1.2b64ba51a1275p+4 0x1.091ef05ea08f9p+3 "
              "0x1.f19e14d810271p+0 0x1.3126498190b92p+4 0x1.37b84a71bdf21p+3 0x1.541f03c064238p+0 "
              "0x1.2f5a01c9e6532p+4 0x1.3917e83712fe4p+3 0x1.636c0cf002112p+1 0x1.247de37fec0cfp+4 "
              "0x1.52b41ce0c48c8p+3 0x1.23184cdb460efp+1 0x1.1f0bc7a43e1bep+4 0x1.444bbf4c0f921p+3 "
              "0x1.8aaf9531e5e39p+1");
}

TEST(DecisionAnswers, RhNbvIsPinnedOnEachSnapshot)
{
    EXPECT_EQ(decide("rh_nbv", 10, 7),
              "Approximate solution, 16 vertices: 0x1.9161e4f765fd9p+1 0x1.70811b1d92b8p+2 0x1.962046c764aep+0 "
              "0x1.a105b148c02c2p+1 0x1.83753dc1da4f9p+2 0x1.5ff65fa796352p+1");
    EXPECT_EQ(decide("rh_nbv", 50, 7),
              "Approximate solution, 16 vertices: 0x1.51851eb851eb8p+3 0x1.8ea3d70a3d70ap+3 "
              "0x1.64efd9414f55bp-5 0x1.76ff0c498753ap+3 0x1.70a5da47f15fep+3 -0x1.b692e81c1a24dp+0");
    EXPECT_EQ(decide("rh_nbv", 80, 7),
              "Approximate solution, 16 vertices: 0x1.16240b780346ep+4 0x1.b922d0e560419p+2 "
              "-0x1.796ad560f004ep-4 0x1.2d8c783312433p+4 0x1.a3f1918cee1fcp+2 -0x1.b692e81c1a24dp+0");
}
