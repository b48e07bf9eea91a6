#include "nbv/report/EpisodeOutput.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "nbv/common/AtomicFile.hpp"
#include "nbv/report/MapRenderer.hpp"

namespace nbv
{
namespace
{

using Json = nlohmann::ordered_json;

/// A number as the summary gives it: ten significant digits, as summaries always had, so that runs compare digit for
/// digit across versions (the digits beyond are float noise); null when it is not finite.
Json summaryNumber(double value)
{
    if (!std::isfinite(value))
        return nullptr;
    // to_chars and from_chars, unlike streams and stod, ignore the locale.
    char digits[32];
    const auto end = std::to_chars(std::begin(digits), std::end(digits), value, std::chars_format::general, 10).ptr;
    double rounded = value;
    std::from_chars(std::begin(digits), end, rounded);
    return rounded;
}

/// summaryNumber(value) where it was reached, else null.
Json reachedNumber(bool reached, double value)
{
    return reached ? summaryNumber(value) : Json(nullptr);
}

Json thresholdSummary(const ThresholdResult &t)
{
    return Json{{"area_m2", summaryNumber(t.area_m2)},
                {"reached", t.reached},
                {"time_s", reachedNumber(t.reached, t.time_s)},
                {"path_length_m", reachedNumber(t.reached, t.path_length_m)},
                {"computation_s", reachedNumber(t.reached, t.computation_s)},
                {"avg_speed_mps", reachedNumber(t.reached, t.averageSpeed())}};
}

Json poseErrorSummary(const PoseErrorSummary &error)
{
    return Json{{"rmse_m", summaryNumber(error.rmse_m)},
                {"max_m", summaryNumber(error.max_m)},
                {"final_m", summaryNumber(error.final_m)}};
}

Json robotSummary(const RobotResult &robot)
{
    const Pose2 start = robot.record.trajectory.empty() ? Pose2{} : robot.record.trajectory.front();
    return Json{{"start", {summaryNumber(start.x_m), summaryNumber(start.y_m), summaryNumber(start.yaw_rad)}},
                {"state", robot.state},
                {"coverage", summaryNumber(robot.coverage)},
                {"path_length_m", summaryNumber(robot.record.path_length_m)},
                {"computation_s", summaryNumber(robot.record.computation_s)},
                {"decisions", robot.record.decisions},
                {"failed_goals", robot.record.failed_goals},
                {"retraces", robot.record.retraces},
                {"yields", robot.record.yields},
                {"map_coverage", summaryNumber(robot.map_coverage)},
                {"pose_error", poseErrorSummary(robot.pose_error)}};
}

/// What a team did, robot by robot, with Explore-Bench's overlap rate and coverage spread.
Json teamSummary(const EpisodeInfo &info, const EpisodeResult &result)
{
    Json team{{"robots", result.robots.size()},
              {"coordination", toString(info.coordination)},
              {"map_sharing", info.comm_range_m > 0.0 ? "comm_range" : "shared"},
              {"comm_range_m", summaryNumber(info.comm_range_m)},  // 0 with a shared map, as in the logs
              {"overlap_rate", summaryNumber(result.overlap_rate)},
              {"coverage_spread", summaryNumber(result.coverage_spread)},
              {"per_robot", Json::array()}};
    for (const RobotResult &robot : result.robots)
        team["per_robot"].push_back(robotSummary(robot));
    return team;
}

Json episodeSummary(const EpisodeInfo &info, const EpisodeResult &result)
{
    Json summary{{"map", info.map},
                 {"planner", info.planner},
                 {"seed", info.seed},
                 {"time_limit_s", summaryNumber(info.time_limit_s)},
                 {"outcome", toString(result.outcome)},
                 {"message", result.message},
                 {"complete", result.outcome == EpisodeOutcome::ExplorationComplete},
                 {"simulated_time_s", summaryNumber(result.simulated_time_s)},
                 {"explored_area_m2", summaryNumber(result.explored_area_m2)},
                 {"observable_area_m2", summaryNumber(result.observable_area_m2)},
                 {"coverage", summaryNumber(result.coverage)},
                 {"path_length_m", summaryNumber(result.path_length_m)},
                 {"computation_s", summaryNumber(result.computation_s)},
                 {"wall_time_s", summaryNumber(result.wall_time_s)},
                 {"decisions", result.decisions},
                 {"failed_goals", result.failed_goals},
                 {"retraces", result.retraces},
                 {"parameters", Json::object()},
                 {"exact", info.exact},
                 {"replan_period_s", summaryNumber(info.replan_period_s)},
                 {"sensing", Json::object()},
                 {"localization", toString(info.localization)},
                 {"pose_error", poseErrorSummary(result.pose_error)},
                 {"map_accuracy",
                  {{"occupied_precision", summaryNumber(result.map_accuracy.occupied_precision)},
                   {"occupied_recall", summaryNumber(result.map_accuracy.occupied_recall)},
                   {"free_precision", summaryNumber(result.map_accuracy.free_precision)},
                   {"free_recall", summaryNumber(result.map_accuracy.free_recall)}}},
                 {"thresholds", Json::array()}};
    for (const auto &[name, value] : info.sensing)
        summary["sensing"][name] = summaryNumber(value);
    for (const auto &[name, value] : info.parameters)
        summary["parameters"][name] = value;
    for (const ThresholdResult &t : result.thresholds)
        summary["thresholds"].push_back(thresholdSummary(t));
    if (result.robots.size() > 1)
        summary["team"] = teamSummary(info, result);
    return summary;
}

}  // namespace

void writeCoverageCsv(const std::string &path, const EpisodeResult &result)
{
    std::ostringstream csv;
    csv << std::setprecision(10) << "time_s,explored_m2,coverage,path_length_m,computation_s\n";
    for (const CoverageSample &sample : result.coverage_log)
        csv << sample.time_s << ',' << sample.explored_m2 << ',' << sample.coverage << ',' << sample.path_length_m
            << ',' << sample.computation_s << '\n';
    writeFileAtomically(path, csv.str());
}

std::string summaryJson(const EpisodeInfo &info, const EpisodeResult &result)
{
    // Bytes that are not UTF-8 (a map path in Latin-1) are replaced rather than failing the whole summary.
    return episodeSummary(info, result).dump(2, ' ', false, Json::error_handler_t::replace) + '\n';
}

void writeSummaryJson(const std::string &path, const EpisodeInfo &info, const EpisodeResult &result)
{
    writeFileAtomically(path, summaryJson(info, result));
}

void writeEpisodeOutputs(const std::string &directory, const EpisodeInfo &info, const OccupancyMap &map,
                         const EpisodeResult &result)
{
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
        throw std::runtime_error("cannot create output directory '" + directory + "': " + error.message());
    // summary.json seals the set: an older one goes first and the new one comes last, so that a summary beside the
    // other files says they are all of its run, whenever the writing stopped.
    const std::string summary = directory + "/summary.json";
    std::filesystem::remove(summary, error);
    if (error)
        throw std::runtime_error("cannot replace '" + summary + "': " + error.message());
    const std::string title =
        info.planner + " on " + std::filesystem::path(info.map).stem().string() + ", seed " + std::to_string(info.seed);
    renderEpisodeMap(map, result, title).writePng(directory + "/map.png");
    renderCoveragePlot(result, title).writePng(directory + "/coverage.png");
    writeCoverageCsv(directory + "/coverage.csv", result);
    map.save(directory + "/map.bt");
    writeSummaryJson(summary, info, result);
}

}  // namespace nbv
