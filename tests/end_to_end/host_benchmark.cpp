// A host's own OMPL benchmark, as a user outside this project writes one: its own octree (a 10 m x 6 m room with a
// 1 m door, the west half observed, as an octomap_server publishes it), sliced with the bounds the host chooses,
// its own SimpleSetup, and ompl::tools::Benchmark with our four planners beside OMPL's RRT, RRTConnect and RRT*
// (with our objective). Writes OMPL's benchmark log to the path given.
//
//   host_benchmark LOG [RUNS]
#include <octomap/OcTree.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <memory>
#include <string>

#include "nbv/map/MapsFromMemory.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
/// What the robot has seen of the room: the west half free, its walls and the wall with the door occupied.
octomap::OcTree observedRoom()
{
    const double cell = 0.05;
    octomap::OcTree tree(cell);
    for (double x = 0.5 * cell; x < 5.1; x += cell)
        for (double y = 0.5 * cell; y < 6.0; y += cell)
        {
            const bool outer_wall = x < cell || y < cell || y > 6.0 - cell;
            const bool door = y > 2.5 && y < 3.5;
            const bool inner_wall = x > 5.0 && !door;
            if (x > 5.0 && door)
                continue;  // the door itself has not been seen through yet
            tree.updateNode(octomap::point3d(x, y, 0.325), outer_wall || inner_wall);
        }
    return tree;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::cerr << "usage: host_benchmark LOG [RUNS]\n";
        return 1;
    }
    const unsigned int runs = argc > 2 ? static_cast<unsigned int>(std::stoul(argv[2])) : 5;
    ompl::RNG::setSeed(1);

    const octomap::OcTree tree = observedRoom();
    const nbv::GridGeometry bounds = nbv::GridGeometry::covering({0.0, 0.0}, {10.0, 6.0}, tree.getResolution());
    const auto map = std::make_shared<const nbv::OccupancyMap>(nbv::occupancyMapFromOctree(tree, {0.2, 0.5}, bounds));

    og::SimpleSetup setup(nbv_ompl::makeExplorationStateSpace(nbv_ompl::ExplorationSpaceType::SE2, bounds));
    const ob::SpaceInformationPtr si = setup.getSpaceInformation();
    nbv_ompl::useMapForValidity(si, map, 0.2);
    ob::ScopedState<ob::SE2StateSpace> start(si);
    start->setXY(2.0, 3.0);
    start->setYaw(0.0);
    setup.setStartState(start);
    setup.setGoal(std::make_shared<nbv_ompl::FrontierGoal>(si, map));
    setup.setOptimizationObjective(std::make_shared<nbv_ompl::ExplorationGainObjective>(si, map));

    ompl::tools::Benchmark benchmark(setup, "host benchmark");
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
        benchmark.addPlanner(nbv_ompl::createPlanner(entry.name, si, map));
    benchmark.addPlanner(std::make_shared<og::RRT>(si));
    benchmark.addPlanner(std::make_shared<og::RRTConnect>(si));
    benchmark.addPlanner(std::make_shared<og::RRTstar>(si));
    ompl::tools::Benchmark::Request request(1.0, 1024.0, runs);
    request.displayProgress = false;
    // OMPL's collector takes its first sample one period after the run starts, and our answers take 1 to 6 ms: a
    // period of 0.5 ms gives each run a few rows (5 ms gave rows only to runs longer than that, none once the
    // planners got faster).
    request.timeBetweenUpdates = 0.0005;
    request.saveConsoleOutput = false;
    benchmark.benchmark(request);
    if (!benchmark.saveResultsToFile(argv[1]))
    {
        std::cerr << "host_benchmark: cannot write '" << argv[1] << "'\n";
        return 1;
    }
    std::cout << "host_benchmark: wrote " << argv[1] << "\n";
    return 0;
}
