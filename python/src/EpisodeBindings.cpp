// Whole episodes from Python, as nbv_explore runs them (nbv::ExplorationSession).

#include <cmath>
#include <stdexcept>
#include <string>

#include <pybind11/stl.h>

#include "Bindings.hpp"
#include "nbv/report/EpisodeOutput.hpp"
#include "nbv/session/ExplorationSession.hpp"

namespace nbv_python
{
namespace
{
py::dict coverageLogOf(const nbv::EpisodeResult &result)
{
    const auto column = [&](double nbv::CoverageSample::*field)
    {
        py::array_t<double> values(static_cast<py::ssize_t>(result.coverage_log.size()));
        double *out = values.mutable_data();
        for (const nbv::CoverageSample &sample : result.coverage_log)
            *out++ = sample.*field;
        return values;
    };
    py::dict log;
    log["time_s"] = column(&nbv::CoverageSample::time_s);
    log["explored_m2"] = column(&nbv::CoverageSample::explored_m2);
    log["coverage"] = column(&nbv::CoverageSample::coverage);
    log["path_length_m"] = column(&nbv::CoverageSample::path_length_m);
    log["computation_s"] = column(&nbv::CoverageSample::computation_s);
    return log;
}

py::array_t<double> posesOf(const std::vector<nbv::Pose2> &poses)
{
    py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), static_cast<py::ssize_t>(3)});
    auto rows = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
        rows(i, 0) = poses[i].x_m;
        rows(i, 1) = poses[i].y_m;
        rows(i, 2) = poses[i].yaw_rad;
    }
    return out;
}

py::array_t<double> positionsOf(const std::vector<nbv::Position> &positions)
{
    py::array_t<double> out({static_cast<py::ssize_t>(positions.size()), static_cast<py::ssize_t>(2)});
    auto rows = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < positions.size(); ++i)
    {
        rows(i, 0) = positions[i].x();
        rows(i, 1) = positions[i].y();
    }
    return out;
}

/// `start` as one pose (the first robot's) or, for a team, a list of poses (robot 0's first), into `episode`.
void startsFrom(const py::object &start, nbv::EpisodeOverrides &episode)
{
    const bool list_of_poses = !start.is_none() && py::isinstance<py::sequence>(start) &&
                               !py::isinstance<py::str>(start) && py::len(start) > 0 &&
                               py::isinstance<py::sequence>(start[py::int_(0)]);
    if (!list_of_poses)
    {
        episode.start = optionalPoseFrom(start, "start");
        return;
    }
    const py::sequence poses = start.cast<py::sequence>();
    for (std::size_t robot = 0; robot < py::len(poses); ++robot)
    {
        const std::string name = "start[" + std::to_string(robot) + "]";
        const nbv::Pose2 pose = poseFrom(poses[robot], name.c_str());
        if (robot == 0)
            episode.start = pose;
        else
            episode.teammate_starts.push_back(pose);
    }
}

nbv::EpisodeSpec specFrom(const py::object &map, const std::string &planner, long long seed,
                          const std::optional<double> &time_limit, const py::object &params, const py::object &start,
                          bool exact, double replan_period, bool charge_planning_time, double planner_time_limit,
                          const std::optional<double> &cell_size, const std::string &localization,
                          const py::object &robots, const std::string &coordination, double comm_range)
{
    nbv::EpisodeSpec spec;
    spec.map_path = mapPathOf(map);
    if (cell_size && py::isinstance<nbv::WorldFile>(map))
        throw std::invalid_argument(
            "run_episode: cell_size is for loading a map file (MovingAI, HouseExpo); a World "
            "has its cells already");
    spec.load.cell_size_m = cell_size;
    spec.planner = planner;
    spec.parameters = parametersFrom(params);
    spec.seed = seedFrom(seed);
    startsFrom(start, spec.episode);
    spec.episode.time_limit_s = time_limit;
    spec.episode.exact = exact;
    spec.episode.replan_period_s = replan_period;
    spec.episode.localization = nbv::localizationModeNamed(localization);
    spec.episode.robots = teamSizeFrom(robots, "run_episode");
    try
    {
        spec.episode.coordination = nbv::teamCoordinationNamed(coordination);
    }
    catch (const std::invalid_argument &error)
    {
        throw std::invalid_argument(std::string("run_episode: coordination: ") + error.what());
    }
    if (!(comm_range >= 0.0) || !std::isfinite(comm_range))
        throw std::invalid_argument(
            "run_episode: comm_range must be 0 (one shared map) or a finite positive number of "
            "metres, got " +
            py::repr(py::float_(comm_range)).cast<std::string>());
    if (comm_range > 0.0 && spec.episode.robots == 1)
        throw std::invalid_argument("run_episode: comm_range is for a team: give robots=2 or more");
    spec.episode.comm_range_m = comm_range;
    spec.charge_planning_time = charge_planning_time;
    if (!(planner_time_limit > 0.0) || !std::isfinite(planner_time_limit))
        throw std::invalid_argument(
            "run_episode: planner_time_limit must be a finite positive number of seconds, got " +
            py::repr(py::float_(planner_time_limit)).cast<std::string>());
    spec.planner_time_limit_s = planner_time_limit;
    spec.start_name = "start";
    return spec;
}

py::dict runEpisode(const py::object &map, const std::string &planner, long long seed,
                    const std::optional<double> &time_limit, const py::object &robots, const py::object &params,
                    const py::object &start, bool exact, double replan_period, bool charge_planning_time,
                    double planner_time_limit, const std::optional<double> &cell_size,
                    const std::optional<std::string> &out, const std::string &localization,
                    const std::string &coordination, double comm_range)
{
    const nbv::EpisodeSpec spec =
        specFrom(map, planner, seed, time_limit, params, start, exact, replan_period, charge_planning_time,
                 planner_time_limit, cell_size, localization, robots, coordination, comm_range);
    const WorldHandle world = py::isinstance<nbv::WorldFile>(map) ? map.cast<WorldHandle>() : nullptr;
    std::unique_ptr<nbv::ExplorationSession> session;
    nbv::EpisodeResult result;
    {
        py::gil_scoped_release release;
        session = world ? std::make_unique<nbv::ExplorationSession>(spec, *world)
                        : std::make_unique<nbv::ExplorationSession>(spec);
        result = session->run();
        if (out)
            nbv::writeEpisodeOutputs(*out, session->info(), session->map(), result);
    }
    py::dict summary = py::module_::import("json").attr("loads")(nbv::summaryJson(session->info(), result));
    summary["coverage_log"] = coverageLogOf(result);
    summary["trajectory"] = posesOf(result.trajectory);
    summary["goals"] = positionsOf(result.goals);
    py::list trajectories;
    for (const nbv::RobotResult &robot : result.robots)
        trajectories.append(posesOf(robot.record.trajectory));
    summary["trajectories"] = trajectories;
    summary["final_map"] = occupancyGridOf(session->map());
    summary["map_resolution"] = session->map().resolution();
    const nbv::Position &origin = session->map().geometry().origin();
    summary["map_origin"] = py::make_tuple(origin.x(), origin.y());
    return summary;
}

}  // namespace

void bindEpisodes(py::module_ &module)
{
    module.def("run_episode", &runEpisode, py::arg("map"), py::arg("planner") = "overshoot_rrt", py::arg("seed") = 1,
               py::arg("time_limit") = py::none(), py::arg("robots") = 1, py::arg("params") = py::none(),
               py::arg("start") = py::none(), py::arg("exact") = false, py::arg("replan_period") = 0.0,
               py::arg("charge_planning_time") = false,
               py::arg("planner_time_limit") = nbv::OmplPlannerConfig::kDefaultTimeLimit_s,
               py::arg("cell_size") = py::none(), py::arg("out") = py::none(), py::arg("localization") = "exact",
               py::arg("coordination") = "reduce_utility", py::arg("comm_range") = 0.0,
               "Runs the episode nbv_explore runs: `map` is a map file (any format) or a World, with its sidecar's "
               "start, time limit and thresholds unless start (x, y, yaw) or time_limit (simulated s) are given. "
               "planner is a name from planners(), params its OMPL parameters by name; exact gives exact sensing "
               "and motion instead of the realistic default; replan_period (s) asks the planner on the move; "
               "charge_planning_time lets the planner's wall time pass on the simulated clock; planner_time_limit "
               "is the budget of one decision (s); cell_size (m) is for MovingAI and HouseExpo files; localization "
               "is 'exact', 'odometry' or 'scan-matching' (where the robot believes it is, builds its map and "
               "navigates from; the summary's pose_error and map_accuracy say what it cost); robots > 1 runs a team "
               "(docs/teams.md) on one shared map, or with comm_range (m) > 0 on maps of their own merged within "
               "that range, coordinated by coordination ('reduce_utility', 'assignment' or 'none'), with "
               "the robots after the first at the starts given (start as a list of poses, robot 0's first), else set "
               "down near it. Returns the fields of summary.json as a dict (map, "
               "planner, seed, "
               "time_limit_s, outcome, message, complete, simulated_time_s, explored_area_m2, observable_area_m2, "
               "coverage, path_length_m, computation_s, wall_time_s, decisions, failed_goals, retraces, parameters, "
               "exact, replan_period_s, sensing, localization, pose_error, map_accuracy, thresholds, and for a team "
               "team), and coverage_log "
               "(numpy arrays by column), trajectory "
               "((N, 3) poses of the first robot, one per control period), trajectories (one such array per robot), "
               "goals ((K, 2)), final_map (the robot's map, int8 in the "
               "OccupancyGrid convention, at its own cell size map_resolution, 0.05 m, over the world's bounds), "
               "map_resolution and map_origin. With out, also writes nbv_explore's output files there. Runs "
               "without the GIL. Raises ValueError or RuntimeError naming the file, planner or "
               "parameter it refuses.");
}

}  // namespace nbv_python
