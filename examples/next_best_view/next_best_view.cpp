// The smallest complete use of the library from another project: your own SimpleSetup with an SE2 space, your
// own OctoMap (here read from geb079.bt), and our overshoot RRT asked for by name. Prints the next-best view.
//
//   next_best_view [MAP.bt X Y]   (without arguments: the installed geb079.bt from (21.5, 0.3))

#include <octomap/OcTree.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Time.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "nbv/map/MapsFromMemory.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/planners/ExplorationPlanner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
/// A start coordinate from the command line, or an error naming it.
double coordinate(const char *text, const char *name)
{
    char *end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(value))
        throw std::invalid_argument(std::string(name) + " must be a number (m), got '" + text + "'");
    return value;
}

/// The example itself; main() only reports what it throws.
int run(int argc, char **argv)
{
    if (argc != 1 && argc != 4)
    {
        std::cerr << "usage: next_best_view [MAP.bt X Y]  (a map of your own needs the robot's start)\n";
        return 1;
    }
    const std::string path = argc > 1 ? argv[1] : NBV_MAPS_DIR "/geb079.bt";
    const double start_x = argc > 1 ? coordinate(argv[2], "X") : 21.5;
    const double start_y = argc > 1 ? coordinate(argv[3], "Y") : 0.3;

    // The 3D map, as your system holds it, cut at the robot's height into the planners' 2D map. A map that
    // nbv_explore wrote (its map.bt, the maze_coverage_*.bt snapshots) is one layer of cells at z 0 already, below
    // that band: nbv::OccupancyMap::load reads it as it is.
    octomap::OcTree tree(0.1);
    if (!tree.readBinary(path))
    {
        std::cerr << "next_best_view: cannot read OctoMap '" << path << "'\n";
        return 1;
    }
    double min_x = 0.0, min_y = 0.0, min_z = 0.0, max_x = 0.0, max_y = 0.0, max_z = 0.0;
    tree.getMetricMin(min_x, min_y, min_z);
    tree.getMetricMax(max_x, max_y, max_z);
    const bool one_layer = max_z - min_z < 1.5 * tree.getResolution();
    const auto map = std::make_shared<const nbv::OccupancyMap>(
        one_layer ? nbv::OccupancyMap::load(path) : nbv::occupancyMapFromOctree(tree, {0.2, 0.5}));

    // Your own state space and SimpleSetup; the library checks states and motions against the map.
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, map->geometry().minCorner().x());
    bounds.setLow(1, map->geometry().minCorner().y());
    bounds.setHigh(0, map->geometry().maxCorner().x());
    bounds.setHigh(1, map->geometry().maxCorner().y());
    space->setBounds(bounds);
    og::SimpleSetup setup(space);
    nbv_ompl::useMapForValidity(setup.getSpaceInformation(), map, 0.2);

    ob::ScopedState<ob::SE2StateSpace> start(space);
    start->setXY(start_x, start_y);
    start->setYaw(0.0);
    setup.setStartState(start);
    setup.setGoal(std::make_shared<nbv_ompl::FrontierGoal>(setup.getSpaceInformation(), map));
    const auto objective = std::make_shared<nbv_ompl::ExplorationGainObjective>(setup.getSpaceInformation(), map);
    setup.setOptimizationObjective(objective);
    setup.setPlanner(nbv_ompl::createPlanner("overshoot_rrt", setup.getSpaceInformation(), map));

    // The tree stops after max_iterations samples (2000); an approximate answer is then its best node short of every
    // frontier. Asking again grows the same tree on, until a branch reaches a frontier or the budget is spent.
    const ompl::time::point deadline = ompl::time::now() + ompl::time::seconds(2.0);
    ob::PlannerStatus status = setup.solve(2.0);
    while (status == ob::PlannerStatus::APPROXIMATE_SOLUTION && ompl::time::now() < deadline)
        status = setup.solve(ompl::time::seconds(deadline - ompl::time::now()));
    if (nbv_ompl::ExplorationPlanner::isExplorationComplete(status))
    {
        std::cout << "exploration complete: no frontier within reach of (" << start_x << ", " << start_y << ")\n";
        return 0;
    }
    if (!status)
    {
        std::cerr << "next_best_view: no view from (" << start_x << ", " << start_y << "): " << status.asString()
                  << "\n";
        return 1;
    }
    const auto *view = setup.getSolutionPath().getStates().back()->as<ob::SE2StateSpace::StateType>();
    std::cout << status.asString() << ": next-best view from (" << start_x << ", " << start_y << "): x " << view->getX()
              << " y " << view->getY() << " yaw " << view->getYaw() << ", gain " << objective->stateGain(view)
              << ", path cost " << setup.getSolutionPath().cost(objective).value() << "\n";
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception &error)  // a start off the map, a map the band misses, ...: say so, do not abort
    {
        std::cerr << "next_best_view: " << error.what() << "\n";
        return 1;
    }
}
