// Sweeps from Python, as nbv_benchmark runs them (nbv::runSweep): the OMPL logs stay the record, and the runs come
// back as rows of a table.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include <pybind11/stl.h>

#include "Bindings.hpp"
#include "nbv/common/OutputLock.hpp"
#include "nbv/session/SweepLog.hpp"
#include "nbv/session/TrialSweep.hpp"

namespace nbv_python
{
namespace
{
/// A log value as Python: by its column's SQL type; "nan" (missing) as None.
py::object valueOf(const std::string &text, const std::string &type)
{
    if (text == "nan")
        return py::none();
    if (type == "REAL")
        return py::float_(std::stod(text));
    if (type == "INTEGER")
        return py::int_(std::stoll(text));
    if (type == "BOOLEAN")
        return py::bool_(text == "1");
    return py::str(text);
}

/// One dict per run of every planner on every map of the sweep, keyed by the log's column names.
py::list rowsOf(const std::vector<nbv::LogExperiment> &experiments)
{
    py::list rows;
    for (const nbv::LogExperiment &experiment : experiments)
        for (const nbv::LogPlanner &planner : experiment.planners)
            for (const std::vector<std::string> &run : planner.runs)
            {
                py::dict row;
                row["map"] = experiment.name;
                row["planner"] = planner.name;
                for (std::size_t column = 0; column < run.size() && column < planner.run_columns.size(); ++column)
                    row[py::str(planner.run_columns[column].name)] =
                        valueOf(run[column], planner.run_columns[column].type);
                rows.append(row);
            }
    return rows;
}

nbv::SweepOptions optionsFrom(const py::handle &maps, const std::optional<std::vector<std::string>> &planners,
                              long long trials, long long seed, long long jobs, const std::optional<double> &time_limit,
                              bool exact, bool reference, const py::handle &params,
                              const std::optional<std::pair<unsigned int, unsigned int>> &shard,
                              const std::string &localization, const py::object &robots,
                              const std::string &coordination, double comm_range)
{
    // One map on its own is a sweep over it (a str is not taken for the list of its letters).
    const bool one_map =
        py::isinstance<py::str>(maps) || py::isinstance<nbv::WorldFile>(maps) || py::hasattr(maps, "__fspath__");
    py::list map_list = one_map ? py::list() : py::list(py::reinterpret_borrow<py::object>(maps));
    if (one_map)
        map_list.append(maps);
    std::vector<std::string> map_paths;
    for (const py::handle &map : map_list)
    {
        map_paths.push_back(mapPathOf(map));
        if (py::isinstance<nbv::WorldFile>(map) && !std::filesystem::is_regular_file(map_paths.back()))
            throw std::invalid_argument("run_benchmark: the World '" + map_paths.back() +
                                        "' was not read from a file; a sweep takes map files (their logs name them)");
    }
    if (trials < 1 || trials > 1000000)
        throw std::invalid_argument("run_benchmark: trials must be a whole number from 1 to 1000000, got " +
                                    std::to_string(trials));
    if (jobs < 0 || jobs > 4096)
        throw std::invalid_argument("run_benchmark: jobs must be 0 (one per core) or a number of threads, got " +
                                    std::to_string(jobs));
    if (planners && planners->empty())
        throw std::invalid_argument("run_benchmark: planners is empty; give at least one (planners())");
    if (time_limit && (!(*time_limit > 0.0) || !std::isfinite(*time_limit)))
        throw std::invalid_argument("run_benchmark: time_limit must be a positive number of seconds");
    std::map<std::string, std::map<std::string, std::string>> parameters;
    if (!params.is_none())
    {
        if (!py::isinstance<py::dict>(params))
            throw std::invalid_argument("run_benchmark: params must map planner names to dicts of their parameters");
        for (const auto &[planner, values] : params.cast<py::dict>())
        {
            if (!py::isinstance<py::dict>(values))
                throw std::invalid_argument(
                    "run_benchmark: params must map planner names to dicts of their "
                    "parameters, as {'nearest_frontier': {'min_frontier_size': 0.7}}; got " +
                    py::repr(values).cast<std::string>() + " for '" + py::str(planner).cast<std::string>() + "'");
            parameters[py::str(planner).cast<std::string>()] = parametersFrom(values);
        }
    }
    nbv::SweepOptions options;
    options.maps = map_paths;
    if (planners)
        options.planners = *planners;
    options.trials = static_cast<unsigned int>(trials);
    options.base_seed = seedFrom(seed);
    options.jobs = static_cast<unsigned int>(jobs);
    options.episode.time_limit_s = time_limit;
    options.episode.exact = exact;
    options.episode.localization = nbv::localizationModeNamed(localization);
    options.episode.robots = teamSizeFrom(robots, "run_benchmark");
    try
    {
        options.episode.coordination = nbv::teamCoordinationNamed(coordination);
    }
    catch (const std::invalid_argument &error)
    {
        throw std::invalid_argument(std::string("run_benchmark: coordination: ") + error.what());
    }
    if (!(comm_range >= 0.0) || !std::isfinite(comm_range))
        throw std::invalid_argument(
            "run_benchmark: comm_range must be 0 (one shared map) or a finite positive number of metres, got " +
            py::repr(py::float_(comm_range)).cast<std::string>());
    if (comm_range > 0.0 && options.episode.robots == 1)
        throw std::invalid_argument("run_benchmark: comm_range is for a team: give robots=2 or more");
    options.episode.comm_range_m = comm_range;
    options.reference = reference;
    options.parameters = parameters;
    if (shard)
    {
        if (shard->first < 1 || shard->first > shard->second)
            throw std::invalid_argument("run_benchmark: shard must be (K, N) with 1 <= K <= N");
        options.shard_index = shard->first;
        options.shard_count = shard->second;
    }
    if (map_paths.empty())
        throw std::invalid_argument("run_benchmark: give at least one map");
    return options;
}

/// Waits for the sweep on the calling thread, and stops it when Python has a signal to raise (Ctrl-C).
bool watchForInterrupt(nbv::SweepProgress &progress)
{
    bool interrupted = false;
    while (!progress.done())
    {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        py::gil_scoped_acquire acquire;
        if (!interrupted && PyErr_CheckSignals() != 0)
        {
            interrupted = true;
            progress.stop = true;
        }
    }
    return interrupted;
}

py::dict runBenchmark(const py::object &maps, const std::optional<std::vector<std::string>> &planners, long long trials,
                      long long seed, long long jobs, const std::optional<double> &time_limit, bool exact,
                      bool reference, const py::object &params, const std::optional<std::string> &out,
                      const std::optional<std::pair<unsigned int, unsigned int>> &shard, bool resume, bool overwrite,
                      const std::string &localization, const py::object &robots, const std::string &coordination,
                      double comm_range)
{
    nbv::SweepOptions options = optionsFrom(maps, planners, trials, seed, jobs, time_limit, exact, reference, params,
                                            shard, localization, robots, coordination, comm_range);
    if (resume && overwrite)
        throw std::invalid_argument("run_benchmark: resume and overwrite: give one");
    if ((resume || overwrite) && !out)
        throw std::invalid_argument("run_benchmark: resume and overwrite are about the logs in out: give out");
    options.resume = resume;
    std::unique_ptr<nbv::OutputLock> lock;
    if (out)
    {
        std::error_code error;
        std::filesystem::create_directories(*out, error);
        if (error)
            throw std::runtime_error("run_benchmark: cannot create out '" + *out + "': " + error.message());
        lock = std::make_unique<nbv::OutputLock>(nbv::sweepLockPath(*out, options),
                                                 "the benchmark logs in '" + *out + "'");
        if (const std::optional<std::string> finished = nbv::prepareSweepOutput(*out, options, overwrite))
            throw std::runtime_error("run_benchmark: nothing to resume: '" + *out +
                                     "' holds the logs of a finished sweep (" + *finished +
                                     ") and no journal; overwrite=True runs it again");
    }
    nbv::SweepProgress progress;
    bool interrupted = false;
    std::vector<nbv::LogExperiment> experiments;
    py::list logs, skipped;
    std::vector<std::string> failures;
    nbv::Sweep sweep;
    {
        py::gil_scoped_release release;
        sweep = nbv::runSweep(options, "nbv_explore.run_benchmark (Python)", progress,
                              [&] { interrupted = watchForInterrupt(progress); });
        for (std::size_t map = 0; map < sweep.maps.maps.size(); ++map)
        {
            experiments.push_back(nbv::experimentFor(options, sweep.maps.maps, map, sweep.record));
            if (out)
            {
                const std::string path = nbv::logPath(*out, options, experiments.back().name);
                nbv::writeLog(experiments.back(), path);
                py::gil_scoped_acquire acquire;
                logs.append(path);
            }
        }
        failures = nbv::failedTrials(options, sweep.maps.maps, sweep.record.trials);
        if (!sweep.record.stopped && failures.empty())
            nbv::removeJournal(options);  // whole, and its logs are written
    }
    if (interrupted)
        throw py::error_already_set();  // the KeyboardInterrupt Python has pending; the logs of what ran are out
    for (const std::string &reason : sweep.maps.skipped)
        skipped.append(reason);
    return py::dict(py::arg("runs") = rowsOf(experiments), py::arg("logs") = logs, py::arg("skipped") = skipped,
                    py::arg("wall_time_s") = sweep.record.total_s, py::arg("resumed") = sweep.resumed,
                    py::arg("failed") = failures);
}

}  // namespace

void bindBenchmark(py::module_ &module)
{
    module.def(
        "run_benchmark", &runBenchmark, py::arg("maps"), py::arg("planners") = py::none(), py::arg("trials") = 20,
        py::arg("seed") = 1, py::arg("jobs") = 0, py::arg("time_limit") = py::none(), py::arg("exact") = false,
        py::arg("reference") = true, py::arg("params") = py::none(), py::arg("out") = py::none(),
        py::arg("shard") = py::none(), py::arg("resume") = false, py::arg("overwrite") = false,
        py::arg("localization") = "exact", py::arg("robots") = 1, py::arg("coordination") = "reduce_utility",
        py::arg("comm_range") = 0.0,
        "Runs the sweep nbv_benchmark runs: every planner (default: all four) on every map (map files, or "
        "Worlds read from files), trials seeded "
        "seed, seed + 1, ..., on `jobs` threads (0: one per core), with the full-knowledge reference route "
        "of each start unless reference=False; robots > 1 runs teams (coordination 'reduce_utility', 'assignment' or "
        "'none', "
        "comm_range in m for maps of their own merged within it, docs/teams.md), and the runs gain the team columns; "
        "params maps a planner's name to its OMPL parameters. With "
        "out, writes the OMPL benchmark logs there (one per map, as nbv_benchmark --out does; "
        "ompl_benchmark_statistics makes the database of them). Returns a dict: runs (one dict per trial: "
        "map, planner and the log's run columns, such as 'time to 120' on the maze, whose thresholds are in m^2, 'time "
        "to 90pct' on a map with percent "
        "thresholds, or 'reference time to 90pct'), "
        "logs (the files written), skipped, wall_time_s, resumed (trials taken from the journal), failed (a "
        "message per trial that failed: the runs and logs hold the others, and resume=True runs it again). With out, "
        "every finished trial goes into the journal out/sweep.journal at once; Ctrl-C stops the sweep, "
        "writes the logs of the trials that finished and raises KeyboardInterrupt, and resume=True then "
        "runs only the rest. A folder holding the logs of a finished sweep is refused unless "
        "overwrite=True.");
}

}  // namespace nbv_python
