// One exploration decision benchmarked with ompl::tools::Benchmark: every planner of the library, found by name
// in its registry, beside OMPL's own RRT, on the bundled half-explored maze. Writes an OMPL benchmark log that
// ompl_benchmark_statistics loads.
//
//   decision_benchmark [LOG] [RUNS]

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <fstream>
#include <iostream>
#include <string>

#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char **argv)
{
    const std::string log = argc > 1 ? argv[1] : "decision_benchmark.log";
    const unsigned int runs = argc > 2 ? static_cast<unsigned int>(std::stoul(argv[2])) : 5;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    // The robot's map when half the maze was explored, and its pose then: "x y yaw" in maze_coverage_50.pose.
    const auto map =
        std::make_shared<const nbv::OccupancyMap>(nbv::OccupancyMap::load(NBV_MAPS_DIR "/maze_coverage_50.bt"));
    double x = 0.0, y = 0.0, yaw = 0.0;
    if (!(std::ifstream(NBV_MAPS_DIR "/maze_coverage_50.pose") >> x >> y >> yaw))
    {
        std::cerr << "decision_benchmark: cannot read the pose in " NBV_MAPS_DIR "/maze_coverage_50.pose\n";
        return 1;
    }
    og::SimpleSetup setup(nbv_ompl::makeExplorationSpaceInformation(map, 0.2));
    ob::ScopedState<ob::SE2StateSpace> start(setup.getSpaceInformation());
    start->setXY(x, y);
    start->setYaw(yaw);
    setup.setStartState(start);
    setup.setGoal(std::make_shared<nbv_ompl::FrontierGoal>(setup.getSpaceInformation(), map));
    setup.setOptimizationObjective(
        std::make_shared<nbv_ompl::ExplorationGainObjective>(setup.getSpaceInformation(), map));

    ompl::tools::Benchmark benchmark(setup, "next_best_view_decision");
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
        benchmark.addPlanner(nbv_ompl::createPlanner(entry.name, setup.getSpaceInformation(), map));
    benchmark.addPlanner(std::make_shared<og::RRT>(setup.getSpaceInformation()));
    benchmark.benchmark(ompl::tools::Benchmark::Request(1.0, 1024.0, runs, 0.05, false, false, false));
    if (!benchmark.saveResultsToFile(log.c_str()))
    {
        std::cerr << "decision_benchmark: cannot write '" << log << "'\n";
        return 1;
    }
    std::cout << "wrote " << log << ": " << runs << " runs of " << nbv_ompl::plannerRegistry().size()
              << " planners of ours and OMPL's RRT\n";
    return 0;
}
