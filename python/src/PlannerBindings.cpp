// The planners from Python: what there is, and one next-best view on the caller's own map.

#include <cmath>
#include <stdexcept>
#include <string>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <pybind11/stl.h>

#include "Bindings.hpp"
#include "nbv/exploration/GoalPlanner.hpp"
#include "nbv/map/MapsFromMemory.hpp"
#include "nbv/session/OmplGoalPlanner.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"

namespace nbv_python
{
namespace
{
namespace ob = ompl::base;
namespace og = ompl::geometric;

py::list plannerList()
{
    py::list planners;
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
    {
        py::list parameters;
        for (const nbv_ompl::PlannerParameter &parameter : nbv_ompl::plannerParameters(entry.name))
            parameters.append(py::dict(py::arg("name") = parameter.name, py::arg("default") = parameter.default_value,
                                       py::arg("range") = parameter.range));
        planners.append(py::dict(py::arg("name") = entry.name, py::arg("description") = entry.description,
                                 py::arg("parameters") = parameters));
    }
    return planners;
}

const char *statusName(nbv::GoalDecision::Status status)
{
    switch (status)
    {
        case nbv::GoalDecision::Status::Goal:
            return "goal";
        case nbv::GoalDecision::Status::ExplorationComplete:
            return "exploration_complete";
        case nbv::GoalDecision::Status::NoGoal:
            return "no_goal";
        case nbv::GoalDecision::Status::GaveUp:
            return "gave_up";
    }
    return "unknown";
}

/// The map of an OccupancyGrid-convention array, as a ROS host holds it.
nbv::OccupancyMap mapFromArray(const py::array &occupancy, double resolution, const std::pair<double, double> &origin)
{
    const nbv::GridGeometry grid = gridOfArray(occupancy, resolution, origin, "next_best_view");
    if (occupancy.dtype().kind() != 'i' && occupancy.dtype().kind() != 'u')
        throw std::invalid_argument(
            "next_best_view: occupancy must be an integer array (-1 unknown, 0..100), got "
            "dtype " +
            py::str(occupancy.dtype()).cast<std::string>());
    // Read wide, so that a value out of range is refused rather than wrapped into it.
    const auto values = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(occupancy);
    std::vector<std::int8_t> cells(static_cast<std::size_t>(values.size()));
    for (std::size_t i = 0; i < cells.size(); ++i)
    {
        const long long value = values.data()[i];
        if (value < -1 || value > 100)
            throw std::invalid_argument("next_best_view: occupancy holds " + std::to_string(value) +
                                        ", outside -1..100 (the OccupancyGrid convention)");
        cells[i] = static_cast<std::int8_t>(value);
    }
    return nbv::occupancyMapFromGrid(grid, cells);
}

/// The solution path's poses, (x, y, yaw) per row.
py::array_t<double> solutionPoses(const nbv::OmplGoalPlanner &planner)
{
    const ob::ProblemDefinitionPtr &problem = planner.planner()->getProblemDefinition();
    const ob::PathPtr path = problem ? problem->getSolutionPath() : nullptr;
    const auto *geometric = dynamic_cast<const og::PathGeometric *>(path.get());
    const std::size_t count = geometric != nullptr ? geometric->getStateCount() : 0;
    py::array_t<double> poses({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(3)});
    auto rows = poses.mutable_unchecked<2>();
    for (std::size_t i = 0; i < count; ++i)
    {
        const auto *state = geometric->getState(i)->as<ob::SE2StateSpace::StateType>();
        rows(i, 0) = state->getX();
        rows(i, 1) = state->getY();
        rows(i, 2) = state->getYaw();
    }
    return poses;
}

py::dict nextBestView(const py::object &occupancy_in, double resolution, const std::pair<double, double> &origin,
                      const py::object &pose, const std::string &planner_name, long long seed, double time_limit,
                      const py::object &params, double robot_radius)
{
    if (!(time_limit > 0.0) || !std::isfinite(time_limit))
        throw std::invalid_argument("next_best_view: time_limit must be a positive number of seconds");
    if (!(robot_radius > 0.0) || !std::isfinite(robot_radius))
        throw std::invalid_argument("next_best_view: robot_radius must be a positive number of metres");
    const py::array occupancy = py::array::ensure(occupancy_in);
    if (!occupancy)
        throw std::invalid_argument("next_best_view: occupancy must be a numpy array (or convertible to one)");
    const nbv::Pose2 robot = poseFrom(pose, "pose");
    const nbv::OccupancyMap map = mapFromArray(occupancy, resolution, origin);
    if (!map.geometry().contains(map.geometry().indexOf(robot.position())))
        throw std::invalid_argument("next_best_view: pose (" + std::to_string(robot.x_m) + ", " +
                                    std::to_string(robot.y_m) + ") lies outside the map");
    nbv::OmplPlannerConfig config;
    config.planner = planner_name;
    config.parameters = parametersFrom(params);
    config.robot_radius_m = robot_radius;
    config.time_limit_s = time_limit;
    config.seed = seedFrom(seed);
    nbv::OmplGoalPlanner planner(config);
    nbv::GoalDecision decision;
    {
        py::gil_scoped_release release;
        decision = planner.nextGoal(map, robot);
    }
    const bool has_goal = decision.status == nbv::GoalDecision::Status::Goal;
    const ob::ProblemDefinitionPtr &problem = planner.planner()->getProblemDefinition();
    py::dict answer;
    answer["status"] = statusName(decision.status);
    answer["goal"] = has_goal ? py::object(py::make_tuple(decision.goal_m.x(), decision.goal_m.y())) : py::none();
    answer["path"] = has_goal ? solutionPoses(planner) : py::array_t<double>(std::vector<py::ssize_t>{0, 3});
    answer["exact"] = has_goal && problem && problem->hasExactSolution();
    answer["message"] = decision.message;
    answer["planner"] = planner_name;
    return answer;
}

}  // namespace

void bindPlanners(py::module_ &module)
{
    module.def("planners", &plannerList,
               "Every exploration planner: a list of dicts with name, description and parameters (each a dict of "
               "name, default and OMPL's range suggestion, 'lo:step:hi' or '0,1'). A default is a new planner's; "
               "an episode sets keep_between_queries=1 (what the planner learns is kept across its decisions) and, "
               "for planners that model a sensor, the laser's sensor_range and sensor_fov_deg.");
    module.def("next_best_view", &nextBestView, py::arg("occupancy"), py::arg("resolution"), py::arg("origin"),
               py::arg("pose"), py::arg("planner") = "overshoot_rrt", py::arg("seed") = 1, py::arg("time_limit") = 1.0,
               py::arg("params") = py::none(), py::arg("robot_radius") = 0.2,
               "One decision of a planner on your own map: occupancy is an integer array in the ROS OccupancyGrid "
               "convention (-1 unknown, 0..100 occupancy in percent: 65 or more occupied, 25 or less free, values "
               "in between unknown; row 0 at origin's y, origin the (x, y) of cell (0, 0)'s corner), pose the "
               "robot's (x, y, yaw) on the map, params the planner's OMPL parameters by name (any value, as text). "
               "Returns a dict: status ('goal', 'exploration_complete' "
               "when no frontier is within reach, 'no_goal' when the time ran out first, 'gave_up'), goal (x, y) or "
               "None, path (an (N, 3) array of x, y, yaw from the robot's start to the goal, every motion valid on "
               "the map), exact (the goal lies at a frontier: OMPL's EXACT_SOLUTION), message. The planner returns "
               "within time_limit seconds. Raises ValueError naming the planner or parameter it refuses.");
}

}  // namespace nbv_python
