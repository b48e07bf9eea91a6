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
              "Exact solution, 17 vertices: 0x1.9195aaf78feefp+1 0x1.73de939eadd59p+2 0x1.7bfa6defc7a3ap+0 "
              "0x1.5b70067303c76p+1 0x1.cff907d6487b9p+2 0x1.db50188af7113p+0 0x1.fe206c7497122p+0 "
              "0x1.cb0b6a4539d95p+2 0x1.4e952353f3409p+1");
    EXPECT_EQ(decide("overshoot_rrt", 50, 7),
              "Exact solution, 16 vertices: 0x1.4773eab367a1p+3 0x1.89020c49ba5e3p+3 -0x1.a919bf43cd345p-9 "
              "0x1.77045f2f28d75p+3 0x1.8f75fb7f7ab56p+3 0x1.142895037cd97p-3 0x1.7f50b8c6ca671p+3 "
              "0x1.a6336b2a94192p+3 0x1.c3da70027574dp-1");
    EXPECT_EQ(decide("overshoot_rrt", 80, 7),
              "Exact solution, 214 vertices: 0x1.1fed916872b02p+4 0x1.a8d4aa10e0221p+2 -0x1.d99999999999ap-1 "
              "0x1.126c27765e599p+4 0x1.f8302f87b8f2fp+2 0x1.1590c9dd5096p+1 0x1.f58406698f7b8p+3 "
              "0x1.e831fb9c37055p+2 -0x1.7cb3331b8b646p+1 0x1.d4fd6cb64b605p+3 0x1.1765bb3f13532p+3 "
              "0x1.285c5b225fe44p+1 0x1.c9bd9c65745b2p+3 0x1.460f82775896bp+3 0x1.ceaee7c9c668ep+0 "
              "0x1.9f55a0203f466p+3 0x1.5c8c76ccf0e45p+3 0x1.53b63570a1c22p+1 0x1.89d369d3761bfp+3 "
              "0x1.8775c0c244dcep+3 0x1.04890507bafb6p+1 0x1.9e8d911f95b4p+3 0x1.b2c10f2d3e0e8p+3 0x1.1fd18d63572bp+0 "
              "0x1.831985f7becacp+3 0x1.da20d18e872e7p+3 0x1.16ff6a979494ap+1 0x1.9d6cfd3786c86p+3 "
              "0x1.0121e20c59f5bp+4 0x1.fb057345080a1p-1 0x1.c8cc2e31645f6p+3 0x1.0b6a176d9e57bp+4 "
              "0x1.c55e5a0cb207fp-2 0x1.cbf94412152d2p+3 0x1.118dfe04aa6edp+4 0x1.51557d8f56688p+0 "
              "0x1.cd0e92c2989a5p+3 0x1.298c6d7318b7bp+4 0x1.8c589c1c7d41ep+0 0x1.f75af564188b1p+3 "
              "0x1.34e4c746d2577p+4 0x1.f82f25b588da5p-2 0x1.0c5732ec48e2dp+4 0x1.34cc93a855b5p+4 "
              "-0x1.73d0d0ba67d39p-8 0x1.072b2e095db57p+4 0x1.29b6bf72891dep+4 -0x1.00f065d6ffb4ap+1");
}

TEST(DecisionAnswers, RhNbvIsPinnedOnEachSnapshot)
{
    EXPECT_EQ(decide("rh_nbv", 10, 7),
              "Approximate solution, 16 vertices: 0x1.9195aaf78feefp+1 0x1.73de939eadd59p+2 0x1.7bfa6defc7a3ap+0 "
              "0x1.a868527103d27p+1 0x1.84e4eb5957897p+2 0x1.5ff65fa796352p+1");
    EXPECT_EQ(decide("rh_nbv", 50, 7),
              "Approximate solution, 16 vertices: 0x1.4773eab367a1p+3 0x1.89020c49ba5e3p+3 -0x1.a919bf43cd345p-9 "
              "0x1.7773c48b4123ap+3 0x1.893e922d668e1p+3 -0x1.bedaf637059ap-4");
    EXPECT_EQ(decide("rh_nbv", 80, 7),
              "Approximate solution, 16 vertices: 0x1.1fed916872b02p+4 0x1.a8d4aa10e0221p+2 -0x1.d99999999999ap-1 "
              "0x1.2ae1405e4b5d7p+4 0x1.baf779e33cc83p+2 0x1.38195250cfa6p+0");
}
