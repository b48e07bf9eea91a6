// nbv_decision_benchmark: one next-best-view decision, solved many times by every planner from the same pose of a
// saved partial map, with ompl::tools::Benchmark (time, memory, tree size, view gain, path cost), logged in OMPL's
// format.
//
//   nbv_decision_benchmark --make-snapshots DIR     explore the maze and save maps at about 10, 50 and 80 % coverage
//   nbv_decision_benchmark SNAPSHOT.bt X Y YAW [--runs N] [--time S] [--out LOG] [--answers FILE]
//   nbv_decision_benchmark --help

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "OptionParsing.hpp"
#include "nbv/common/AtomicFile.hpp"
#include "nbv/common/Footprint.hpp"
#include "nbv/io/MapServerLoader.hpp"
#include "nbv/session/OmplGoalPlanner.hpp"
#include "nbv/sim/Episode.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationGainObjective.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/base/FrontierGoal.hpp"
#include "nbv_ompl/planners/RhNbv.hpp"
#include "nbv_ompl/planners/RrtFrontier.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
/// The file of the snapshot at a coverage level, with extension `extension`.
std::string snapshotPath(const std::string &directory, double level, const char *extension)
{
    return directory + "/maze_coverage_" + std::to_string(int(level * 100)) + extension;
}

/// Explores the maze with the overshoot RRT (seed 1, exact sensing) and saves the map when coverage first passes
/// each level, with the robot's pose in `<level>.pose` beside `<level>.bt`. Snapshots already in `directory` (the
/// committed ones in maps/, which the decision tests pin) are kept unless `overwrite`.
int makeSnapshots(const std::string &directory, bool overwrite)
{
    const double levels[] = {0.1, 0.5, 0.8};
    std::filesystem::create_directories(directory);
    for (const double level : levels)
        for (const char *extension : {".bt", ".pose"})
            if (!overwrite && std::filesystem::exists(snapshotPath(directory, level, extension)))
                throw std::runtime_error("'" + snapshotPath(directory, level, extension) +
                                         "' exists: give another folder, or --overwrite to replace it");
    const nbv::WorldFile maze = nbv::loadMapServerWorld(NBV_MAZE);
    nbv::EpisodeConfig config;
    config.start = *maze.defaults.start_pose;
    config.exact = true;  // no sensing errors: the snapshots do not depend on them
    nbv::OmplGoalPlanner planner(nbv::OmplPlannerConfig{});
    nbv::Episode episode(maze.world, planner, config);
    std::size_t next = 0;
    std::vector<double> times;
    const nbv::EpisodeResult result = episode.run(
        [&](const nbv::CoverageSample &sample)
        {
            if (next < 3 && sample.coverage >= levels[next])
            {
                episode.map().save(snapshotPath(directory, levels[next], ".bt"));
                times.push_back(sample.time_s);
                ++next;
            }
        });
    for (std::size_t i = 0; i < times.size(); ++i)
    {
        const auto step = static_cast<std::size_t>(std::lround(times[i] / config.control_period_s));
        const nbv::Pose2 &pose = result.trajectory[std::min(step, result.trajectory.size() - 1)];
        std::ostringstream text;
        text << pose.x_m << ' ' << pose.y_m << ' ' << pose.yaw_rad << '\n';
        nbv::writeFileAtomically(snapshotPath(directory, levels[i], ".pose"), text.str());
        std::cout << "coverage " << levels[i] << " at " << times[i] << " s, pose " << pose.x_m << " " << pose.y_m << " "
                  << pose.yaw_rad << "\n";
    }
    return 0;
}

/// The CPU time (s) the process has used: unlike the wall time, hardly affected by other jobs on the machine.
double processCpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

/// One line per run: the planner, the status and every state of the chosen path in hexadecimal floats (x y yaw),
/// so that two builds can be compared bit for bit (`diff`).
void writeAnswer(std::ostream &out, const ob::PlannerPtr &planner, const ompl::tools::Benchmark::RunProperties &run)
{
    const auto status = run.find("status ENUM");
    out << planner->getName() << " status " << (status == run.end() ? "?" : status->second);
    const ob::PathPtr solution = planner->getProblemDefinition()->getSolutionPath();
    if (const auto *path = dynamic_cast<const og::PathGeometric *>(solution.get()))
        for (std::size_t i = 0; i < path->getStateCount(); ++i)
        {
            const auto *state = path->getState(i)->as<ob::SE2StateSpace::StateType>();
            char text[96];
            std::snprintf(text, sizeof text, " %a %a %a", state->getX(), state->getY(), state->getYaw());
            out << text;
        }
    out << "\n";
}

int benchmarkDecision(const std::string &snapshot, const nbv::Pose2 &pose, unsigned int runs, double time_s,
                      const std::string &log, const std::string &answers_file)
{
    std::ofstream answers;
    if (!answers_file.empty())
    {
        answers.open(answers_file);
        if (!answers)
            throw std::runtime_error("cannot write answers file '" + answers_file + "'");
    }
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv::OccupancyMap::load(snapshot));
    // The robot as an episode sees it: states checked with the footprint's navigation radius.
    const nbv::Footprint footprint(nbv::RobotConfig{}.radius_m, map->resolution());
    og::SimpleSetup setup(nbv_ompl::makeExplorationSpaceInformation(map, footprint.navigationRadius()));
    ob::ScopedState<ob::SE2StateSpace> start(setup.getSpaceInformation());
    start->setXY(pose.x_m, pose.y_m);
    start->setYaw(pose.yaw_rad);
    setup.setStartState(start);
    setup.setGoal(
        std::make_shared<nbv_ompl::FrontierGoal>(setup.getSpaceInformation(), map, footprint.frontierReach()));
    // The paper's gain as the common yardstick for the solutions of all planners.
    const auto objective = std::make_shared<nbv_ompl::ExplorationGainObjective>(setup.getSpaceInformation(), map);
    setup.setOptimizationObjective(objective);

    ompl::tools::Benchmark benchmark(setup, "decision_" + std::filesystem::path(snapshot).stem().string());
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
        benchmark.addPlanner(entry.create(setup.getSpaceInformation(), map));
    // Every run is one decision from scratch: no detector or kept branch from the previous run.
    double run_start_cpu_s = 0.0;
    benchmark.setPreRunEvent(
        [&run_start_cpu_s](const ob::PlannerPtr &planner)
        {
            if (auto *frontier = dynamic_cast<nbv_ompl::RrtFrontier *>(planner.get()))
                frontier->clearDetectors();
            if (auto *rh_nbv = dynamic_cast<nbv_ompl::RhNbv *>(planner.get()))
                rh_nbv->clearHistory();
            run_start_cpu_s = processCpuSeconds();
        });
    // For every planner alike: the paper's gain G at the view it chose (eqs. 5 and 6), which does not depend on how
    // many states its path has, and the path's cost under the objective (its information-weighted length).
    benchmark.setPostRunEvent(
        [objective, &answers, &run_start_cpu_s](const ob::PlannerPtr &planner,
                                                ompl::tools::Benchmark::RunProperties &run)
        {
            // The solve and the benchmark's own bookkeeping of the run (getPlannerData() among it).
            run["cpu time REAL"] = std::to_string(processCpuSeconds() - run_start_cpu_s);
            const ob::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
            double view_gain = std::nan("");
            double path_cost = std::nan("");
            const ob::PathPtr solution = pdef->getSolutionPath();
            if (const auto *path = dynamic_cast<const og::PathGeometric *>(solution.get()))
            {
                view_gain = objective->stateGain(path->getState(path->getStateCount() - 1));
                path_cost = path->cost(objective).value();
            }
            run["view gain REAL"] = std::isfinite(view_gain) ? std::to_string(view_gain) : "nan";
            run["path cost REAL"] = std::isfinite(path_cost) ? std::to_string(path_cost) : "nan";
            if (answers.is_open())
                writeAnswer(answers, planner, run);
        });
    ompl::tools::Benchmark::Request request(time_s, 4096.0, runs, 0.05, false, false, false);
    benchmark.benchmark(request);
    // OMPL's saveResultsToFile() writes elsewhere, under its own name, when the file cannot be opened, and never
    // checks the bytes reached the disk: the log goes through our own writer.
    std::ostringstream results;
    if (!benchmark.saveResultsToStream(results))
        throw std::runtime_error("cannot write benchmark log '" + log + "': OMPL could not format the results");
    nbv::writeFileAtomically(log, results.str());
    std::cout << "decision benchmark of " << snapshot << ": " << runs << " runs per planner, written to " << log
              << "\n";
    return 0;
}

/// What the command line asks for: the snapshots made, or one decision benchmarked.
struct DecisionOptions
{
    std::string snapshot_dir;
    bool overwrite{false};
    std::string snapshot;
    std::optional<double> x_m, y_m, yaw_rad;
    unsigned int runs{50};
    double time_s{nbv::OmplPlannerConfig::kDefaultTimeLimit_s};
    std::string log{"decision.log"};
    std::string answers;
};

/// The options, or nothing when --help printed them; throws std::invalid_argument naming what is wrong.
std::optional<DecisionOptions> parseDecisionOptions(int argc, const char *const *argv)
{
    DecisionOptions options;
    const auto app = nbv_apps::makeCommandLine(
        "nbv_decision_benchmark",
        "Solves one next-best-view decision many times with every planner, from a pose of a saved partial map, and "
        "logs it in OMPL's benchmark format; or, with --make-snapshots, saves such maps of the maze.");
    app->add_option("--make-snapshots", options.snapshot_dir,
                    "explore the maze and save maps at about 10, 50 and 80 % coverage into DIR (exact sensing)")
        ->type_name("DIR");
    app->add_flag("--overwrite", options.overwrite, "let --make-snapshots replace snapshots already in DIR");
    app->add_option("SNAPSHOT", options.snapshot, "saved partial map (.bt) to plan on")->type_name("FILE");
    nbv_apps::addOption(*app, "X", "M", options.x_m, nbv_apps::parseNumber, "robot x (m)");
    nbv_apps::addOption(*app, "Y", "M", options.y_m, nbv_apps::parseNumber, "robot y (m)");
    nbv_apps::addOption(*app, "YAW", "RAD", options.yaw_rad, nbv_apps::parseNumber, "robot heading (rad)");
    nbv_apps::addOption(*app, "--runs", "N", options.runs, nbv_apps::countAtLeast(1), "runs per planner");
    nbv_apps::addOption(*app, "--time", "S", options.time_s, nbv_apps::parsePositive,
                        "wall-time budget (s) of one decision");
    app->add_option("--out", options.log, "benchmark log")->type_name("LOG")->capture_default_str();
    app->add_option("--answers", options.answers,
                    "also write every run's status and path (hexadecimal floats), to compare builds bit for bit")
        ->type_name("FILE");
    if (!nbv_apps::parseOrPrintHelp(*app, argc, argv))
        return std::nullopt;
    if (options.snapshot_dir.empty() && !options.yaw_rad)
        throw std::invalid_argument("expects SNAPSHOT.bt X Y YAW, or --make-snapshots DIR (see --help)");
    return options;
}

}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);
    try
    {
        const std::optional<DecisionOptions> options = parseDecisionOptions(argc, argv);
        if (!options)
            return 0;
        if (!options->snapshot_dir.empty())
            return makeSnapshots(options->snapshot_dir, options->overwrite);
        return benchmarkDecision(options->snapshot, nbv::Pose2{*options->x_m, *options->y_m, *options->yaw_rad},
                                 options->runs, options->time_s, options->log, options->answers);
    }
    catch (const std::exception &error)
    {
        std::cerr << "nbv_decision_benchmark: " << error.what() << "\n";
        return 1;
    }
}
