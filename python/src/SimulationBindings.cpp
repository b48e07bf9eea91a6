// The environment's simulation: an episode stepped one goal at a time (nbv::Episode::advance), the robot's map
// shown to Python without a copy.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <pybind11/stl.h>

#include "ActionPlanner.hpp"
#include "Bindings.hpp"
#include "nbv/common/Footprint.hpp"
#include "nbv/exploration/FrontierReachability.hpp"
#include "nbv/map/FootprintChecker.hpp"
#include "nbv/session/EpisodeSetup.hpp"
#include "nbv/session/OmplGoalPlanner.hpp"

namespace nbv_python
{
namespace
{
/// How the simulation runs its episodes.
struct SimulationOptions
{
    std::string planner;  ///< empty: the actions are the goals; else this planner chooses them
    std::map<std::string, std::string> params;
    std::optional<double> time_limit_s;
    bool exact{false};
    double max_step_s{30.0};
    double planner_time_limit_s{nbv::OmplPlannerConfig::kDefaultTimeLimit_s};
    nbv::LocalizationMode localization{nbv::LocalizationMode::Exact};
};

/// One episode of the simulation with what it runs on. Shared with the numpy views of its map, so that a view kept
/// after a reset still reads the map it was taken of.
struct EpisodeState
{
    nbv::EpisodeConfig config;
    std::unique_ptr<ActionPlanner> planner;
    std::unique_ptr<nbv::Episode> episode;
};

class Simulation
{
public:
    Simulation(WorldHandle world, SimulationOptions options) : world_(std::move(world)), options_(std::move(options))
    {
        if (!(options_.max_step_s > 0.0) || !std::isfinite(options_.max_step_s))
            throw std::invalid_argument("ExplorationEnv: max_step_time must be a positive number of seconds");
        if (!options_.planner.empty())
            makePlanner(1);  // refuses an unknown planner or parameter now, not at the first reset
    }

    void reset(unsigned int seed, const py::object &start)
    {
        auto state = std::make_shared<EpisodeState>();
        nbv::EpisodeOverrides overrides;
        overrides.start = optionalPoseFrom(start, "start");
        overrides.time_limit_s = options_.time_limit_s;
        overrides.exact = options_.exact;
        overrides.localization = options_.localization;
        state->config = nbv::episodeConfigFor(*world_, seed, overrides);
        nbv::requireStartOnMap(*world_, state->config, overrides.start ? "start" : "the episode's start");
        // The actions are the policy's: a goal under the robot or one it cannot reach is a failed step, not a
        // reason to end the episode.
        state->config.max_goals_underfoot = std::numeric_limits<unsigned int>::max();
        state->planner = std::make_unique<ActionPlanner>(options_.planner.empty() ? nullptr : makePlanner(seed));
        state->episode = std::make_unique<nbv::Episode>(world_->world, *state->planner, state->config);
        {
            py::gil_scoped_release release;
            state->episode->advance(0.0);  // the first scan
        }
        state_ = std::move(state);
    }

    /// Drives to `goal` (or the planner's) until it is reached or failed, max_step_s passed or the episode ended;
    /// says which: "reached", "failed", "time_up" or "episode_ended".
    std::string step(const py::object &goal)
    {
        EpisodeState &state = current();
        if (state.episode->ended())
            throw std::runtime_error("ExplorationEnv.step: the episode has ended; call reset()");
        std::optional<nbv::Position> action;
        if (!goal.is_none())
        {
            const nbv::Pose2 pose = poseFrom(goal, "action");
            action = pose.position();
        }
        else if (!state.planner->delegates())
            throw std::invalid_argument("ExplorationEnv.step: the action must be a goal (x, y) in metres");
        const int failed_before = state.episode->robotRecord().failed_goals;
        const double until_s = state.episode->current().time_s + options_.max_step_s;
        state.planner->startStep(action);
        state.episode->dropGoal();
        {
            py::gil_scoped_release release;
            state.episode->advance(until_s, [&state] { return state.planner->taken(); });
        }
        if (state.episode->ended())
            return "episode_ended";
        if (state.episode->current().time_s + 1e-9 >= until_s)
            return "time_up";
        return state.episode->robotRecord().failed_goals > failed_before ? "failed" : "reached";
    }

    /// Whether no frontier is within reach of the robot on its map (the navigation footprint, the frontier reach and
    /// three cells, as the planners' FrontierGoal): nothing reachable is left to explore.
    bool nothingReachableLeft()
    {
        EpisodeState &state = current();
        py::gil_scoped_release release;  // a flood fill over the map: VectorExplorationEnv runs it on threads
        const nbv::Footprint footprint(state.config.robot.radius_m, state.config.map_resolution_m);
        const nbv::FootprintChecker checker(state.episode->map(), footprint.navigationRadius());
        return !nbv::isFrontierReachable(checker, state.episode->robotPose().position(), footprint.frontierReach(), 3);
    }

    py::dict status()
    {
        EpisodeState &state = current();
        const nbv::CoverageSample now = state.episode->current();
        const nbv::AgentRecord &record = state.episode->robotRecord();
        const nbv::Pose2 pose = state.episode->robotPose();
        py::dict out;
        // The clock steps by control periods summed in floating point: shown to the nanosecond, and never past the
        // limit, which the last sum may pass by a hair.
        out["time_s"] = std::round(std::min(now.time_s, state.config.time_limit_s) * 1e9) / 1e9;
        out["explored_m2"] = now.explored_m2;
        out["coverage"] = now.coverage;
        out["path_length_m"] = now.path_length_m;
        out["computation_s"] = now.computation_s;
        out["decisions"] = record.decisions;
        out["failed_goals"] = record.failed_goals;
        out["pose"] = py::make_tuple(pose.x_m, pose.y_m, pose.yaw_rad);
        out["time_limit_s"] = state.config.time_limit_s;
        out["ended"] = state.episode->ended();
        const std::optional<nbv::EpisodeEnd> end = state.episode->endedBy();
        out["outcome"] = end ? nbv::toString(end->outcome)
                             : (state.episode->ended() ? nbv::toString(nbv::EpisodeOutcome::TimeLimit) : "running");
        out["message"] = end ? end->message : std::string();
        return out;
    }

    /// The robot's map as a read-only view (uint8 CellState: 0 unknown, 1 free, 2 occupied), (rows, columns).
    py::array mapView()
    {
        current();
        const std::shared_ptr<EpisodeState> &state = state_;
        const nbv::OccupancyMap &map = state->episode->map();
        const auto keeper = new std::shared_ptr<EpisodeState>(state);
        py::capsule base(keeper, [](void *kept) { delete static_cast<std::shared_ptr<EpisodeState> *>(kept); });
        const nbv::GridGeometry &grid = map.geometry();
        py::array view(py::dtype::of<std::uint8_t>(), {grid.height(), grid.width()},
                       {static_cast<py::ssize_t>(grid.width()), static_cast<py::ssize_t>(1)}, map.states().data(),
                       base);
        view.attr("setflags")(py::arg("write") = false);
        return view;
    }

    /// A size x size window of the map centred on the robot's cell (cells off the map unknown), a copy.
    py::array_t<std::uint8_t> crop(int size)
    {
        if (size < 1)
            throw std::invalid_argument("crop size must be at least 1 cell");
        EpisodeState &state = current();
        const nbv::OccupancyMap &map = state.episode->map();
        const nbv::Index centre = map.geometry().indexOf(state.episode->robotPose().position());
        py::array_t<std::uint8_t> out({size, size});
        auto cells = out.mutable_unchecked<2>();
        const int first_row = centre.y() - size / 2, first_column = centre.x() - size / 2;
        for (int row = 0; row < size; ++row)
            for (int column = 0; column < size; ++column)
                cells(row, column) =
                    static_cast<std::uint8_t>(map.state(nbv::Index(first_column + column, first_row + row)));
        return out;
    }

    /// The frontier cells as (row, column) pairs, (K, 2) int32.
    py::array_t<std::int32_t> frontierCells()
    {
        const nbv::OccupancyMap &map = current().episode->map();
        std::vector<nbv::Index> cells;
        {
            py::gil_scoped_release release;  // a pass over the whole map
            cells = map.frontierCells();
        }
        py::array_t<std::int32_t> out({static_cast<py::ssize_t>(cells.size()), static_cast<py::ssize_t>(2)});
        auto rows = out.mutable_unchecked<2>();
        for (std::size_t i = 0; i < cells.size(); ++i)
        {
            rows(i, 0) = cells[i].y();
            rows(i, 1) = cells[i].x();
        }
        return out;
    }

    py::dict mapGeometry()
    {
        const nbv::GridGeometry &grid = current().episode->map().geometry();
        return py::dict(py::arg("resolution") = grid.resolution(),
                        py::arg("origin") = py::make_tuple(grid.origin().x(), grid.origin().y()),
                        py::arg("shape") = py::make_tuple(grid.height(), grid.width()),
                        py::arg("observable_m2") = current().episode->observableArea());
    }

    py::array_t<std::int8_t> occupancyGrid() { return occupancyGridOf(current().episode->map()); }

private:
    EpisodeState &current()
    {
        if (!state_)
            throw std::runtime_error("ExplorationEnv: call reset() before anything else");
        return *state_;
    }

    std::unique_ptr<nbv::GoalPlanner> makePlanner(unsigned int seed) const
    {
        nbv::OmplPlannerConfig config;
        config.planner = options_.planner;
        config.parameters = options_.params;
        config.time_limit_s = options_.planner_time_limit_s;
        config.seed = seed;
        return std::make_unique<nbv::OmplGoalPlanner>(config);
    }

    WorldHandle world_;
    SimulationOptions options_;
    std::shared_ptr<EpisodeState> state_;
};

}  // namespace

void bindSimulation(py::module_ &module)
{
    py::class_<Simulation>(module, "Simulation",
                           "The C++ side of ExplorationEnv: an episode stepped one goal at a time. Use ExplorationEnv.")
        .def(py::init(
                 [](WorldHandle world, const std::string &planner, const py::object &params,
                    const std::optional<double> &time_limit, bool exact, double max_step_time,
                    double planner_time_limit, const std::string &localization)
                 {
                     return Simulation(std::move(world), SimulationOptions{planner, parametersFrom(params), time_limit,
                                                                           exact, max_step_time, planner_time_limit,
                                                                           nbv::localizationModeNamed(localization)});
                 }),
             py::arg("world"), py::arg("planner") = "", py::arg("params") = py::none(),
             py::arg("time_limit") = py::none(), py::arg("exact") = false, py::arg("max_step_time") = 30.0,
             py::arg("planner_time_limit") = nbv::OmplPlannerConfig::kDefaultTimeLimit_s,
             py::arg("localization") = "exact")
        .def("reset", &Simulation::reset, py::arg("seed"), py::arg("start") = py::none())
        .def("step", &Simulation::step, py::arg("goal"))
        .def("nothing_reachable_left", &Simulation::nothingReachableLeft)
        .def("status", &Simulation::status)
        .def("map_view", &Simulation::mapView)
        .def("crop", &Simulation::crop, py::arg("size"))
        .def("frontier_cells", &Simulation::frontierCells)
        .def("map_geometry", &Simulation::mapGeometry)
        .def("occupancy_grid", &Simulation::occupancyGrid);
}

}  // namespace nbv_python
