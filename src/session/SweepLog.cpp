#include "nbv/session/SweepLog.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "nbv/common/AtomicFile.hpp"
#include "nbv/session/TrialJournal.hpp"

namespace nbv
{
namespace
{
/// The experiment property that names the sweep a log is of: its options' fingerprint (sweepFingerprint()), hashed
/// (FNV-1a, 64 bits) to one word the log can carry, so that --resume can tell a finished sweep from another one.
constexpr const char *kSweepProperty = "sweep";

std::string sweepId(const SweepOptions &options)
{
    std::uint64_t hash = 14695981039346656037ull;
    for (const unsigned char c : sweepFingerprint(options))
        hash = (hash ^ c) * 1099511628211ull;
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

/// The sweep id a log records, or "" for a log without one (written before 0.5.2, or not by a sweep).
std::string sweepIdOfLog(const std::string &path)
{
    std::ifstream log(path);
    const std::string prefix = std::string(kSweepProperty) + " VARCHAR(32) = ";
    for (std::string line; std::getline(log, line);)
    {
        if (line.rfind(prefix, 0) == 0)
            return line.substr(prefix.size());
        if (line == "<<<|")
            break;  // past the experiment's properties
    }
    return "";
}

std::string hostName()
{
    char name[256] = {0};
    if (gethostname(name, sizeof name - 1) != 0 || name[0] == '\0')
        return "unknown";
    std::string host(name);
    for (char &c : host)
        if (c == ' ')
            c = '_';
    return host;
}

std::string cpuInfo()
{
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line))
        if (line.rfind("model name", 0) == 0)
            return line.substr(line.find(':') + 2) + " x " + std::to_string(std::thread::hardware_concurrency());
    return "unknown";
}

std::string now()
{
    const std::time_t t = std::time(nullptr);
    char text[64];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
    return text;
}

/// A team's columns (none for one robot): its robots' yields, Explore-Bench's overlap rate and coverage spread, and
/// each robot's own coverage, path and share of the area known in its own map.
std::vector<LogColumn> teamColumns(std::size_t robots)
{
    if (robots <= 1)
        return {};
    std::vector<LogColumn> columns = {{"yields", "INTEGER"}, {"overlap rate", "REAL"}, {"coverage spread", "REAL"}};
    for (std::size_t robot = 0; robot < robots; ++robot)
    {
        columns.push_back({"robot " + std::to_string(robot) + " coverage", "REAL"});
        columns.push_back({"robot " + std::to_string(robot) + " path length", "REAL"});
        columns.push_back({"robot " + std::to_string(robot) + " map coverage", "REAL"});
    }
    return columns;
}

std::vector<std::string> teamValues(const EpisodeResult &result)
{
    if (result.robots.size() <= 1)
        return {};
    int yields = 0;
    for (const RobotResult &robot : result.robots)
        yields += robot.record.yields;
    std::vector<std::string> values = {std::to_string(yields), logNumber(result.overlap_rate),
                                       logNumber(result.coverage_spread)};
    for (const RobotResult &robot : result.robots)
    {
        values.push_back(logNumber(robot.coverage));
        values.push_back(logNumber(robot.record.path_length_m));
        values.push_back(logNumber(robot.map_coverage));
    }
    return values;
}

std::vector<LogColumn> runColumns(const CoverageThresholds &thresholds)
{
    std::vector<LogColumn> columns = {
        {"seed", "INTEGER"},
        {"start x", "REAL"},
        {"start y", "REAL"},
        {"start yaw", "REAL"},
        {"time", "REAL"},
        {"outcome", "VARCHAR(32)"},
        {"complete", "BOOLEAN"},
        {"explored area", "REAL"},
        {"coverage", "REAL"},
        {"path length", "REAL"},
        {"computation time", "REAL"},
        {"wall time", "REAL"},
        {"decisions", "INTEGER"},
        {"failed goals", "INTEGER"},
        {"retraces", "INTEGER"},
        // The belief's cost (EpisodeConfig::localization): the pose error, and the map against the ground truth.
        {"pose error rmse", "REAL"},
        {"pose error max", "REAL"},
        {"occupied precision", "REAL"},
        {"occupied recall", "REAL"},
        {"free precision", "REAL"},
        {"free recall", "REAL"}};
    for (std::size_t i = 0; i < thresholds.values.size(); ++i)
    {
        const std::string label = thresholds.columnLabel(i);
        columns.push_back({"reached " + label, "BOOLEAN"});
        columns.push_back({"time to " + label, "REAL"});
        columns.push_back({"path length to " + label, "REAL"});
        columns.push_back({"computation time to " + label, "REAL"});
        columns.push_back({"average speed to " + label, "REAL"});
    }
    return columns;
}

std::vector<std::string> runRow(unsigned int seed, const Pose2 &start, const EpisodeResult &result)
{
    std::vector<std::string> row = {std::to_string(seed),
                                    logNumber(start.x_m),
                                    logNumber(start.y_m),
                                    logNumber(start.yaw_rad),
                                    logNumber(result.simulated_time_s),
                                    toString(result.outcome),
                                    result.outcome == EpisodeOutcome::ExplorationComplete ? "1" : "0",
                                    logNumber(result.explored_area_m2),
                                    logNumber(result.coverage),
                                    logNumber(result.path_length_m),
                                    logNumber(result.computation_s),
                                    logNumber(result.wall_time_s),
                                    std::to_string(result.decisions),
                                    std::to_string(result.failed_goals),
                                    std::to_string(result.retraces),
                                    logNumber(result.pose_error.rmse_m),
                                    logNumber(result.pose_error.max_m),
                                    logNumber(result.map_accuracy.occupied_precision),
                                    logNumber(result.map_accuracy.occupied_recall),
                                    logNumber(result.map_accuracy.free_precision),
                                    logNumber(result.map_accuracy.free_recall)};
    for (const ThresholdResult &threshold : result.thresholds)
    {
        const double missing = std::nan("");
        row.emplace_back(threshold.reached ? "1" : "0");
        row.push_back(logNumber(threshold.reached ? threshold.time_s : missing));
        row.push_back(logNumber(threshold.reached ? threshold.path_length_m : missing));
        row.push_back(logNumber(threshold.reached ? threshold.computation_s : missing));
        row.push_back(logNumber(threshold.reached ? threshold.averageSpeed() : missing));
    }
    return row;
}

std::vector<std::vector<std::string>> progressSeries(const EpisodeResult &result)
{
    std::vector<std::vector<std::string>> series;
    for (const CoverageSample &sample : result.coverage_log)
        series.push_back({logNumber(sample.time_s), logNumber(sample.explored_m2), logNumber(sample.coverage),
                          logNumber(sample.path_length_m), logNumber(sample.computation_s)});
    return series;
}

/// The experiment properties of a map's log: the map, the laser its episodes used, the shard, the thresholds, and
/// where the start, time limit and thresholds came from.
std::vector<std::pair<LogColumn, std::string>> experimentProperties(const SweepOptions &options, const SweepMap &map)
{
    const LaserConfig &laser = map.config.laser;
    const CoverageThresholds &thresholds = map.config.thresholds;
    std::vector<std::pair<LogColumn, std::string>> properties = {
        {{"map", "VARCHAR(512)"}, map.path},
        {{"resolution_m", "REAL"}, logNumber(map.world.world.geometry().resolution())},
        {{"laser_beams", "INTEGER"}, std::to_string(laser.beam_count)},
        {{"laser_field_of_view_deg", "REAL"}, logNumber(laser.field_of_view_rad * 180.0 / kPi)},
        {{"laser_range_m", "REAL"}, logNumber(laser.range_max_m)},
        {{"scan_rate_hz", "REAL"}, logNumber(laser.scan_rate_hz)},
        {{"shard", "VARCHAR(32)"}, std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count)},
        {{"threshold_unit", "VARCHAR(16)"},
         thresholds.unit == CoverageThresholds::Unit::SquareMetres ? "m2" : "percent"}};
    for (std::size_t i = 0; i < thresholds.values.size(); ++i)
        properties.push_back({{"threshold_" + std::to_string(i + 1), "REAL"}, logNumber(thresholds.values[i])});
    properties.push_back({{"exact", "BOOLEAN"}, map.config.exact ? "1" : "0"});
    properties.push_back({{"replan_period_s", "REAL"}, logNumber(map.config.replan_period_s)});
    properties.push_back({{"localization", "VARCHAR(16)"}, toString(map.config.localization)});
    if (!map.config.teammate_starts.empty())  // a team: one robot's logs stay as they were
    {
        properties.push_back({{"robots", "INTEGER"}, std::to_string(map.config.teammate_starts.size() + 1)});
        properties.push_back({{"coordination", "VARCHAR(16)"}, toString(map.config.coordination)});
        properties.push_back({{"comm_range_m", "REAL"}, logNumber(map.config.comm_range_m)});
    }
    for (const auto &[name, value] : sensingSettings(map.config))
        properties.push_back({{name, "REAL"}, logNumber(value)});
    properties.push_back({{"start_source", "VARCHAR(16)"}, toString(map.settings.start.source)});
    properties.push_back({{"time_limit_source", "VARCHAR(16)"}, toString(map.settings.time_limit_s.source)});
    properties.push_back({{"thresholds_source", "VARCHAR(16)"}, toString(map.settings.thresholds.source)});
    return properties;
}

/// The block of one planner on one map: its parameter values and a run with its progress per trial.
LogPlanner plannerBlock(const std::string &name, const std::map<std::string, std::string> &parameter_values,
                        const CoverageThresholds &thresholds, std::size_t robots,
                        const std::vector<const Trial *> &trials, const TrialReferences &references)
{
    LogPlanner block;
    block.name = name;
    for (const auto &[parameter, value] : parameter_values)
        block.settings.push_back(parameter + " = " + value);
    block.run_columns = runColumns(thresholds);
    for (const LogColumn &column : teamColumns(robots))
        block.run_columns.push_back(column);
    if (references.computed())
        for (const LogColumn &column : referenceColumns())
            block.run_columns.push_back(column);
    block.progress_columns = {{"time", "REAL"},
                              {"explored area", "REAL"},
                              {"coverage", "REAL"},
                              {"path length", "REAL"},
                              {"computation time", "REAL"}};
    for (const Trial *trial : trials)
    {
        const Pose2 &start = trial->result->trajectory.front();
        block.runs.push_back(runRow(trial->seed, start, *trial->result));
        for (const std::string &value : teamValues(*trial->result))
            block.runs.back().push_back(value);
        if (references.computed())
            for (const std::string &value : referenceValues(references.of(trial->map, start)))
                block.runs.back().push_back(value);
        block.progress.push_back(progressSeries(*trial->result));
    }
    return block;
}

}  // namespace

std::string logNumber(double value)
{
    if (!std::isfinite(value))
        return "nan";
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
}

LogExperiment experimentFor(const SweepOptions &options, const std::vector<SweepMap> &maps, std::size_t map,
                            const SweepRecord &sweep)
{
    if (map >= maps.size() || sweep.parameter_values.size() != options.planners.size())
        throw std::invalid_argument("experimentFor: the sweep record needs map " + std::to_string(map) + " of " +
                                    std::to_string(maps.size()) + " and the parameter values of each of the " +
                                    std::to_string(options.planners.size()) +
                                    " planners (checkPlanners(), or runSweep(), gives them)");
    std::size_t failed = 0;
    for (const Trial &trial : sweep.trials)
    {
        if (!trial.result && trial.error.empty() && !sweep.stopped)
            throw std::invalid_argument("experimentFor: a trial of the record has not run (runTrials() runs them)");
        failed += trial.map == map && !trial.error.empty() ? 1 : 0;
    }
    LogExperiment experiment;
    experiment.name = experimentNameOf(maps[map].path);
    experiment.properties = experimentProperties(options, maps[map]);
    // A stopped sweep's log holds the trials that finished: a reader must be able to tell it from a whole one.
    experiment.properties.push_back({{"stopped_early", "BOOLEAN"}, sweep.stopped ? "1" : "0"});
    // So is one without the trials that failed (their reasons are in the sweep's messages).
    experiment.properties.push_back({{"failed_trials", "INTEGER"}, std::to_string(failed)});
    experiment.properties.push_back({{kSweepProperty, "VARCHAR(32)"}, sweepId(options)});
    experiment.hostname = hostName();
    experiment.date = now();
    experiment.setup = sweep.command_line;
    experiment.cpu_info = cpuInfo();
    experiment.seed = std::to_string(options.base_seed);
    experiment.time_limit_s = maps[map].config.time_limit_s;
    experiment.run_count = static_cast<int>(options.trials);
    if (sweep.stopped || failed > 0)  // the header's runs per planner: those that ran, at most
    {
        experiment.run_count = 0;
        for (std::size_t planner = 0; planner < options.planners.size(); ++planner)
            experiment.run_count =
                std::max(experiment.run_count, static_cast<int>(trialsOf(sweep.trials, map, planner).size()));
    }
    experiment.total_time_s = sweep.total_s;
    for (std::size_t planner = 0; planner < options.planners.size(); ++planner)
    {
        const std::vector<const Trial *> trials = trialsOf(sweep.trials, map, planner);
        if (!trials.empty())
            experiment.planners.push_back(
                plannerBlock(options.planners[planner], sweep.parameter_values[planner], maps[map].config.thresholds,
                             maps[map].config.teammate_starts.size() + 1, trials, sweep.references));
    }
    return experiment;
}

std::string shardSuffix(const SweepOptions &options)
{
    return options.shard_count > 1
               ? ".shard" + std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count)
               : "";
}

std::vector<std::string> existingLogs(const std::string &out_dir, const SweepOptions &options)
{
    std::vector<std::string> logs;
    for (const std::string &map : options.maps)
    {
        const std::string path = logPath(out_dir, options, experimentNameOf(map));
        std::error_code error;
        if (std::filesystem::exists(path, error) && std::find(logs.begin(), logs.end(), path) == logs.end())
            logs.push_back(path);
    }
    return logs;
}

std::optional<std::string> prepareSweepOutput(const std::string &out_dir, SweepOptions &options, bool overwrite)
{
    options.journal = out_dir + "/sweep" + shardSuffix(options) + ".journal";
    if (overwrite)
        removeJournal(options);
    const std::vector<std::string> earlier_logs = existingLogs(out_dir, options);
    std::error_code error;
    if (overwrite || earlier_logs.empty() || std::filesystem::exists(options.journal, error))
        return std::nullopt;
    if (options.resume)
    {
        // Nothing to resume only when the logs are this sweep's: others, with other maps, planners or settings,
        // would pass for its results.
        const std::string this_sweep = sweepId(options);
        for (const std::string &log : earlier_logs)
            if (sweepIdOfLog(log) != this_sweep)
                throw std::runtime_error("'" + out_dir + "' holds the logs of another sweep (" + log +
                                         " was written with other options, or by an older version): --overwrite "
                                         "replaces them, or write to another folder");
        return earlier_logs.front();
    }
    throw std::runtime_error(
        "'" + out_dir + "' holds the logs of an earlier sweep (" + earlier_logs.front() +
        "): if they are of this sweep there is nothing to do (--resume, run_benchmark(resume=True), says so); replace "
        "them (nbv_benchmark --overwrite, run_benchmark(overwrite=True)), or write to another folder");
}

std::string experimentNameOf(const std::string &map_path)
{
    return std::filesystem::path(map_path).stem().string();
}

std::string sweepLockPath(const std::string &out_dir, const SweepOptions &options)
{
    return out_dir + "/.nbv_benchmark" + shardSuffix(options) + ".lock";
}

std::string logPath(const std::string &out_dir, const SweepOptions &options, const std::string &experiment_name)
{
    return out_dir + "/" + experiment_name + shardSuffix(options) + ".log";
}

void writeLog(const LogExperiment &experiment, const std::string &path)
{
    std::ostringstream log;
    writeOmplBenchmarkLog(log, experiment);
    writeFileAtomically(path, log.str());
}

}  // namespace nbv
