#include "nbv/session/TrialJournal.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace nbv
{
namespace
{
using Json = nlohmann::json;
constexpr int kJournalVersion = 2;  // 2: the pose error and the map accuracy

std::string systemError(const std::string &what, const std::string &path)
{
    return "sweep journal '" + path + "': " + what + ": " + std::strerror(errno);
}

/// A number as the journal holds it: JSON has no NaN or infinity, so those are null.
Json numberJson(double value)
{
    return std::isfinite(value) ? Json(value) : Json(nullptr);
}
double numberOf(const Json &value)
{
    return value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
}

EpisodeOutcome outcomeNamed(const std::string &name)
{
    for (EpisodeOutcome outcome : {EpisodeOutcome::TimeLimit, EpisodeOutcome::ExplorationComplete,
                                   EpisodeOutcome::Collision, EpisodeOutcome::PlannerGaveUp})
        if (name == toString(outcome))
            return outcome;
    throw std::invalid_argument("unknown outcome '" + name + "'");
}

Json resultJson(const EpisodeResult &result)
{
    Json thresholds = Json::array(), log = Json::array();
    for (const ThresholdResult &t : result.thresholds)
        thresholds.push_back({t.label, numberJson(t.area_m2), t.reached, numberJson(t.time_s),
                              numberJson(t.path_length_m), numberJson(t.computation_s)});
    for (const CoverageSample &s : result.coverage_log)
        log.push_back({numberJson(s.time_s), numberJson(s.explored_m2), numberJson(s.coverage),
                       numberJson(s.path_length_m), numberJson(s.computation_s)});
    const Pose2 start = result.trajectory.empty() ? Pose2{} : result.trajectory.front();
    Json line{{"outcome", toString(result.outcome)},
              {"message", result.message},
              {"simulated_time_s", numberJson(result.simulated_time_s)},
              {"explored_area_m2", numberJson(result.explored_area_m2)},
              {"observable_area_m2", numberJson(result.observable_area_m2)},
              {"coverage", numberJson(result.coverage)},
              {"path_length_m", numberJson(result.path_length_m)},
              {"computation_s", numberJson(result.computation_s)},
              {"wall_time_s", numberJson(result.wall_time_s)},
              {"decisions", result.decisions},
              {"failed_goals", result.failed_goals},
              {"retraces", result.retraces},
              {"start", {start.x_m, start.y_m, start.yaw_rad}},
              {"pose_error",
               {numberJson(result.pose_error.rmse_m), numberJson(result.pose_error.max_m),
                numberJson(result.pose_error.final_m)}},
              {"map_accuracy",
               {numberJson(result.map_accuracy.occupied_precision), numberJson(result.map_accuracy.occupied_recall),
                numberJson(result.map_accuracy.free_precision), numberJson(result.map_accuracy.free_recall)}},
              {"thresholds", thresholds},
              {"coverage_log", log}};
    if (result.robots.size() > 1)  // what a team's log holds besides (SweepLog's team columns)
    {
        Json robots = Json::array();
        for (const RobotResult &robot : result.robots)
            robots.push_back({numberJson(robot.coverage), numberJson(robot.record.path_length_m), robot.record.yields,
                              numberJson(robot.map_coverage)});
        line["team"] = {numberJson(result.overlap_rate), numberJson(result.coverage_spread), robots};
    }
    return line;
}

EpisodeResult resultOf(const Json &json)
{
    EpisodeResult result;
    result.outcome = outcomeNamed(json.at("outcome").get<std::string>());
    result.message = json.at("message").get<std::string>();
    result.simulated_time_s = numberOf(json.at("simulated_time_s"));
    result.explored_area_m2 = numberOf(json.at("explored_area_m2"));
    result.observable_area_m2 = numberOf(json.at("observable_area_m2"));
    result.coverage = numberOf(json.at("coverage"));
    result.path_length_m = numberOf(json.at("path_length_m"));
    result.computation_s = numberOf(json.at("computation_s"));
    result.wall_time_s = numberOf(json.at("wall_time_s"));
    result.decisions = json.at("decisions").get<int>();
    result.failed_goals = json.at("failed_goals").get<int>();
    result.retraces = json.at("retraces").get<int>();
    const Json &error = json.at("pose_error"), &accuracy = json.at("map_accuracy");
    result.pose_error = PoseErrorSummary{numberOf(error.at(0)), numberOf(error.at(1)), numberOf(error.at(2))};
    result.map_accuracy = MapAccuracy{numberOf(accuracy.at(0)), numberOf(accuracy.at(1)), numberOf(accuracy.at(2)),
                                      numberOf(accuracy.at(3))};
    const Json &start = json.at("start");
    result.trajectory.push_back(Pose2{start.at(0).get<double>(), start.at(1).get<double>(), start.at(2).get<double>()});
    for (const Json &t : json.at("thresholds"))
        result.thresholds.push_back(ThresholdResult{t.at(0).get<std::string>(), numberOf(t.at(1)), t.at(2).get<bool>(),
                                                    numberOf(t.at(3)), numberOf(t.at(4)), numberOf(t.at(5))});
    for (const Json &s : json.at("coverage_log"))
        result.coverage_log.push_back(CoverageSample{numberOf(s.at(0)), numberOf(s.at(1)), numberOf(s.at(2)),
                                                     numberOf(s.at(3)), numberOf(s.at(4))});
    if (json.contains("team"))
    {
        const Json &team = json.at("team");
        result.overlap_rate = numberOf(team.at(0));
        result.coverage_spread = numberOf(team.at(1));
        for (const Json &robot : team.at(2))
        {
            RobotResult own;
            own.coverage = numberOf(robot.at(0));
            own.record.path_length_m = numberOf(robot.at(1));
            own.record.yields = robot.at(2).get<int>();
            own.map_coverage = robot.size() > 3 ? numberOf(robot.at(3)) : result.coverage;  // 0.6.0 kept no map's
            result.robots.push_back(own);
        }
    }
    return result;
}

Json headerJson(const std::string &fingerprint)
{
    return Json{{"nbv_sweep_journal", kJournalVersion}, {"sweep", fingerprint}};
}

}  // namespace

std::string sweepFingerprint(const SweepOptions &options)
{
    const EpisodeOverrides &episode = options.episode;
    Json start = nullptr, thresholds = nullptr;
    if (episode.start)
        start = {episode.start->x_m, episode.start->y_m, episode.start->yaw_rad};
    if (episode.thresholds)
        thresholds = {episode.thresholds->unit == CoverageThresholds::Unit::SquareMetres ? "m2" : "percent",
                      episode.thresholds->values};
    Json fingerprint{{"maps", options.maps},
                     {"planners", options.planners},
                     {"parameters", options.parameters},
                     {"cell_size_m", options.load.cell_size_m ? Json(*options.load.cell_size_m) : Json(nullptr)},
                     {"height_band", options.load.height_band
                                         ? Json{options.load.height_band->min_z_m, options.load.height_band->max_z_m}
                                         : Json(nullptr)},
                     {"trials", options.trials},
                     {"base_seed", options.base_seed},
                     {"shard", {options.shard_index, options.shard_count}},
                     {"start", start},
                     {"time_limit_s", episode.time_limit_s ? Json(*episode.time_limit_s) : Json(nullptr)},
                     {"thresholds", thresholds},
                     {"exact", episode.exact},
                     {"replan_period_s", episode.replan_period_s},
                     {"localization", toString(episode.localization)},
                     {"reference", options.reference}};
    if (episode.robots > 1)  // so that a one-robot sweep keeps the id it had before teams
    {
        Json starts = Json::array();
        for (const Pose2 &pose : episode.teammate_starts)
            starts.push_back({pose.x_m, pose.y_m, pose.yaw_rad});
        fingerprint["team"] = {episode.robots, toString(episode.coordination), starts};
        if (episode.comm_range_m > 0.0)  // so that a sweep on a shared map keeps the id it had before
            fingerprint["team"].push_back(episode.comm_range_m);
    }
    return fingerprint.dump();
}

std::string journalLineOf(std::size_t map_position, const std::string &planner, unsigned int seed,
                          const EpisodeResult &result)
{
    const Json line{{"map", map_position}, {"planner", planner}, {"seed", seed}, {"result", resultJson(result)}};
    return line.dump(-1, ' ', false, Json::error_handler_t::replace) + '\n';
}

TrialJournal::TrialJournal(std::string path, const std::string &fingerprint, bool resume) : path_(std::move(path))
{
    const bool exists = ::access(path_.c_str(), F_OK) == 0;
    if (exists && !resume)
        throw std::runtime_error("sweep journal '" + path_ +
                                 "' is there: the folder holds an unfinished sweep. Resume it to run only the "
                                 "trials it lacks (nbv_benchmark --resume, run_benchmark(resume=True)), or start "
                                 "the sweep again (--overwrite, overwrite=True)");
    if (exists)
        readExisting(fingerprint);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw std::runtime_error(systemError("cannot open", path_));
    if (!exists)
        append(headerJson(fingerprint).dump() + '\n');
}

TrialJournal::~TrialJournal()
{
    if (fd_ >= 0)
        ::close(fd_);
}

void TrialJournal::readExisting(const std::string &fingerprint)
{
    std::ifstream in(path_, std::ios::binary);
    if (!in)
        throw std::runtime_error(systemError("cannot read", path_));
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    // Only lines that end in a newline were written whole; a kill may have cut the last one.
    const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    std::istringstream lines(text.substr(0, complete));
    std::string line;
    std::size_t number = 0;
    while (std::getline(lines, line))
    {
        ++number;
        try
        {
            const Json json = Json::parse(line);
            if (number == 1)
            {
                if (json != headerJson(fingerprint))
                    throw std::runtime_error(
                        "it is the journal of another sweep (other maps, planners, trials, seeds or settings); "
                        "give the options it was started with, or start again (--overwrite, overwrite=True)");
                continue;
            }
            entries_.push_back(Entry{json.at("map").get<std::size_t>(), json.at("planner").get<std::string>(),
                                     json.at("seed").get<unsigned int>(), resultOf(json.at("result"))});
        }
        catch (const std::exception &error)
        {
            throw std::runtime_error("sweep journal '" + path_ + "', line " + std::to_string(number) + ": " +
                                     error.what());
        }
    }
    if (number == 0)
        throw std::runtime_error("sweep journal '" + path_ +
                                 "' is empty or cut before its first line: remove it, "
                                 "or start again (--overwrite, overwrite=True)");
    if (complete < text.size() && ::truncate(path_.c_str(), static_cast<off_t>(complete)) != 0)
        throw std::runtime_error(systemError("cannot drop the cut last line", path_));
}

const EpisodeResult *TrialJournal::find(std::size_t map_position, const std::string &planner, unsigned int seed) const
{
    for (const Entry &entry : entries_)
        if (entry.map_position == map_position && entry.planner == planner && entry.seed == seed)
            return &entry.result;
    return nullptr;
}

void TrialJournal::record(std::size_t map_position, const std::string &planner, unsigned int seed,
                          const EpisodeResult &result)
{
    const std::string line = journalLineOf(map_position, planner, seed, result);
    const std::lock_guard<std::mutex> lock(mutex_);
    append(line);
}

void TrialJournal::append(const std::string &line)
{
    // One write per line, to a file opened O_APPEND: the line lands whole after the last, or, cut by a kill, as a
    // tail without its newline that the next reader drops.
    std::size_t written = 0;
    while (written < line.size())
    {
        const ssize_t n = ::write(fd_, line.data() + written, line.size() - written);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw std::runtime_error(systemError("cannot write", path_));
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd_) != 0)
        throw std::runtime_error(systemError("cannot sync", path_));
}

}  // namespace nbv
