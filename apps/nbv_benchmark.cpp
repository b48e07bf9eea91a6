// nbv_benchmark: many exploration episodes per planner and map, in parallel, logged in OMPL's benchmark format.

#include <ompl/util/Console.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "BenchmarkOptions.hpp"
#include "DefaultMap.hpp"
#include "EpisodeSetup.hpp"
#include "OmplGoalPlanner.hpp"
#include "nbv/io/WorldLoader.hpp"
#include "nbv/report/OmplBenchmarkLog.hpp"
#include "nbv/sim/Episode.hpp"

namespace
{
using Clock = std::chrono::steady_clock;

struct Trial
{
    std::size_t map;
    std::size_t planner;
    unsigned int seed;
};

std::string number(double value)
{
    if (!std::isfinite(value))
        return "nan";
    std::ostringstream out;
    out.precision(10);
    out << value;
    return out.str();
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

nbv::EpisodeResult runTrial(const nbv::WorldFile &world, const std::string &planner_name,
                            const std::map<std::string, std::string> &parameters, unsigned int seed,
                            const nbv_apps::EpisodeOverrides &overrides)
{
    const nbv::EpisodeConfig config = nbv_apps::episodeConfigFor(world, seed, overrides);
    nbv_ompl::OmplGoalPlanner planner(
        nbv_ompl::OmplPlannerConfig{planner_name, parameters, nbv::navigationFootprintRadius(config),
                                    nbv_ompl::OmplPlannerConfig::kDefaultTimeLimit_s, seed});
    nbv::Episode episode(world.world, planner, config);
    return episode.run();
}

std::vector<nbv::LogColumn> runColumns(const nbv::CoverageThresholds &thresholds)
{
    std::vector<nbv::LogColumn> columns = {
        {"seed", "INTEGER"},      {"start x", "REAL"},        {"start y", "REAL"},          {"start yaw", "REAL"},
        {"time", "REAL"},         {"outcome", "VARCHAR(32)"}, {"complete", "BOOLEAN"},      {"explored area", "REAL"},
        {"coverage", "REAL"},     {"path length", "REAL"},    {"computation time", "REAL"}, {"wall time", "REAL"},
        {"decisions", "INTEGER"}, {"failed goals", "INTEGER"}};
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

std::vector<std::string> runRow(unsigned int seed, const nbv::Pose2 &start, const nbv::EpisodeResult &result)
{
    std::vector<std::string> row = {std::to_string(seed),
                                    number(start.x_m),
                                    number(start.y_m),
                                    number(start.yaw_rad),
                                    number(result.simulated_time_s),
                                    nbv::toString(result.outcome),
                                    result.outcome == nbv::EpisodeOutcome::ExplorationComplete ? "1" : "0",
                                    number(result.explored_area_m2),
                                    number(result.coverage),
                                    number(result.path_length_m),
                                    number(result.computation_s),
                                    number(result.wall_time_s),
                                    std::to_string(result.decisions),
                                    std::to_string(result.failed_goals)};
    for (const nbv::ThresholdResult &threshold : result.thresholds)
    {
        const double missing = std::nan("");
        row.push_back(threshold.reached ? "1" : "0");
        row.push_back(number(threshold.reached ? threshold.time_s : missing));
        row.push_back(number(threshold.reached ? threshold.path_length_m : missing));
        row.push_back(number(threshold.reached ? threshold.computation_s : missing));
        row.push_back(number(threshold.reached ? threshold.averageSpeed() : missing));
    }
    return row;
}

std::vector<std::vector<std::string>> progressSeries(const nbv::EpisodeResult &result)
{
    std::vector<std::vector<std::string>> series;
    for (const nbv::CoverageSample &sample : result.coverage_log)
        series.push_back({number(sample.time_s), number(sample.explored_m2), number(sample.coverage),
                          number(sample.path_length_m), number(sample.computation_s)});
    return series;
}

void printProgress(std::size_t done, std::size_t total, double elapsed_s)
{
    constexpr int kWidth = 30;
    const int filled = total == 0 ? kWidth : static_cast<int>(kWidth * done / total);
    const double remaining_s = done == 0 ? 0.0 : elapsed_s * static_cast<double>(total - done) / done;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu trials, %.0f s elapsed, about %.0f s left ",
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '-').c_str(), done, total, elapsed_s,
                 remaining_s);
}

int run(const nbv_apps::BenchmarkOptions &options, const std::string &command_line)
{
    std::vector<nbv::WorldFile> worlds;
    std::vector<nbv_apps::EpisodeOverrides> overrides;
    for (const std::string &map : options.maps)
    {
        worlds.push_back(nbv::loadWorld(map, options.load));
        overrides.push_back(nbv_apps::EpisodeOverrides{std::nullopt, options.time_limit_s, std::nullopt});
        nbv_apps::episodeConfigFor(worlds.back(), options.base_seed, overrides.back());  // a bad map fails here
    }
    // Every planner and its parameters are checked before any trial runs; their values go into the log.
    std::vector<std::map<std::string, std::string>> parameter_values;
    for (const std::string &planner : options.planners)
    {
        const auto parameters =
            options.parameters.count(planner) ? options.parameters.at(planner) : std::map<std::string, std::string>{};
        parameter_values.push_back(
            nbv_ompl::OmplGoalPlanner(nbv_ompl::OmplPlannerConfig{planner, parameters, 0.2,
                                                                  nbv_ompl::OmplPlannerConfig::kDefaultTimeLimit_s, 1})
                .parameterValues());
    }
    for (const auto &[planner, parameters] : options.parameters)
        if (std::find(options.planners.begin(), options.planners.end(), planner) == options.planners.end())
            throw std::invalid_argument("--param names planner '" + planner + "', which is not in --planners");

    std::vector<Trial> trials;
    std::size_t index = 0;
    for (std::size_t map = 0; map < worlds.size(); ++map)
        for (std::size_t planner = 0; planner < options.planners.size(); ++planner)
            for (unsigned int k = 0; k < options.trials; ++k, ++index)
                if (index % options.shard_count == options.shard_index - 1)
                    trials.push_back(Trial{map, planner, options.base_seed + k});

    std::vector<std::optional<nbv::EpisodeResult>> results(trials.size());
    std::vector<std::string> errors(trials.size());
    std::atomic<std::size_t> next{0}, done{0};
    const unsigned int jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
    const auto start = Clock::now();
    std::vector<std::thread> workers;
    for (unsigned int j = 0; j < std::min<std::size_t>(jobs, trials.size()); ++j)
        workers.emplace_back(
            [&]
            {
                for (std::size_t t = next++; t < trials.size(); t = next++)
                {
                    const Trial &trial = trials[t];
                    const std::string &planner = options.planners[trial.planner];
                    try
                    {
                        results[t] = runTrial(worlds[trial.map], planner,
                                              options.parameters.count(planner) ? options.parameters.at(planner)
                                                                                : std::map<std::string, std::string>{},
                                              trial.seed, overrides[trial.map]);
                    }
                    catch (const std::exception &error)
                    {
                        errors[t] = error.what();
                    }
                    ++done;
                }
            });
    // On a terminal the bar redraws in place; in a log file it gets a line per tenth of the trials.
    const bool terminal = isatty(STDERR_FILENO) != 0;
    std::size_t reported = 0;
    while (done < trials.size())
    {
        const std::size_t finished = done;
        if (!options.quiet && (terminal || finished * 10 / trials.size() > reported * 10 / trials.size()))
        {
            printProgress(finished, trials.size(), std::chrono::duration<double>(Clock::now() - start).count());
            if (!terminal)
                std::fprintf(stderr, "\n");
            reported = finished;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    for (std::thread &worker : workers)
        worker.join();
    const double total_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (!options.quiet)
    {
        printProgress(done, trials.size(), total_s);
        std::fprintf(stderr, "\n");
    }
    for (std::size_t t = 0; t < trials.size(); ++t)
        if (!errors[t].empty())
            throw std::runtime_error("trial of " + options.planners[trials[t].planner] + " on " +
                                     options.maps[trials[t].map] + " with seed " + std::to_string(trials[t].seed) +
                                     " failed: " + errors[t]);

    std::filesystem::create_directories(options.out_dir);
    const std::string shard_suffix = options.shard_count > 1 ? ".shard" + std::to_string(options.shard_index) + "-of-" +
                                                                   std::to_string(options.shard_count)
                                                             : "";
    for (std::size_t map = 0; map < worlds.size(); ++map)
    {
        const nbv::WorldFile &world = worlds[map];
        const nbv::EpisodeConfig config = nbv_apps::episodeConfigFor(world, options.base_seed, overrides[map]);
        const nbv::CoverageThresholds &thresholds = config.thresholds;
        const nbv::LaserConfig laser;
        nbv::LogExperiment experiment;
        experiment.name = std::filesystem::path(options.maps[map]).stem().string();
        experiment.properties = {{{"map", "VARCHAR(512)"}, options.maps[map]},
                                 {{"resolution_m", "REAL"}, number(world.world.geometry().resolution())},
                                 {{"laser_beams", "INTEGER"}, std::to_string(laser.beam_count)},
                                 {{"laser_field_of_view_deg", "REAL"}, number(laser.field_of_view_rad * 180.0 / M_PI)},
                                 {{"laser_range_m", "REAL"}, number(laser.range_max_m)},
                                 {{"scan_rate_hz", "REAL"}, number(laser.scan_rate_hz)},
                                 {{"shard", "VARCHAR(32)"},
                                  std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count)}};
        experiment.properties.push_back(
            {{"threshold_unit", "VARCHAR(16)"},
             thresholds.unit == nbv::CoverageThresholds::Unit::SquareMetres ? "m2" : "percent"});
        for (std::size_t i = 0; i < thresholds.values.size(); ++i)
            experiment.properties.push_back(
                {{"threshold_" + std::to_string(i + 1), "REAL"}, number(thresholds.values[i])});
        experiment.hostname = hostName();
        experiment.date = now();
        experiment.setup = command_line;
        experiment.cpu_info = cpuInfo();
        experiment.seed = std::to_string(options.base_seed);
        experiment.time_limit_s = config.time_limit_s;
        experiment.run_count = static_cast<int>(options.trials);
        experiment.total_time_s = total_s;
        for (std::size_t planner = 0; planner < options.planners.size(); ++planner)
        {
            nbv::LogPlanner block;
            block.name = options.planners[planner];
            for (const auto &[name, value] : parameter_values[planner])
                block.settings.push_back(name + " = " + value);
            block.run_columns = runColumns(thresholds);
            block.progress_columns = {{"time", "REAL"},
                                      {"explored area", "REAL"},
                                      {"coverage", "REAL"},
                                      {"path length", "REAL"},
                                      {"computation time", "REAL"}};
            for (std::size_t t = 0; t < trials.size(); ++t)
                if (trials[t].map == map && trials[t].planner == planner)
                {
                    block.runs.push_back(runRow(trials[t].seed, results[t]->trajectory.front(), *results[t]));
                    block.progress.push_back(progressSeries(*results[t]));
                }
            if (!block.runs.empty())
                experiment.planners.push_back(std::move(block));
        }
        const std::string path = options.out_dir + "/" + experiment.name + shard_suffix + ".log";
        std::ofstream log(path);
        if (!log)
            throw std::runtime_error("cannot write benchmark log '" + path + "'");
        nbv::writeOmplBenchmarkLog(log, experiment);
        std::printf("%s: %zu planners, written to %s\n", experiment.name.c_str(), experiment.planners.size(),
                    path.c_str());
        for (const nbv::LogPlanner &block : experiment.planners)
        {
            std::printf("  %-18s", block.name.c_str());
            for (std::size_t i = 0; i < thresholds.values.size(); ++i)
            {
                int reached = 0;
                double time_sum = 0.0;
                for (std::size_t t = 0; t < trials.size(); ++t)
                    if (trials[t].map == map && options.planners[trials[t].planner] == block.name &&
                        results[t]->thresholds[i].reached)
                    {
                        ++reached;
                        time_sum += results[t]->thresholds[i].time_s;
                    }
                std::printf("  %s: %d/%zu reached", thresholds.label(i).c_str(), reached, block.runs.size());
                if (reached > 0)
                    std::printf(" (mean %.0f s)", time_sum / reached);
            }
            std::printf("\n");
        }
    }
    std::printf("%zu trials in %.1f s of wall time on %u threads\n", trials.size(), total_s, jobs);
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    try
    {
        const nbv_apps::BenchmarkOptions options =
            nbv_apps::parseBenchmarkOptions(argc, argv, nbv_apps::defaultMapPath());
        if (options.help)
        {
            std::cout << nbv_apps::benchmarkUsage(nbv_apps::defaultMapPath());
            return 0;
        }
        std::string command_line;
        for (int i = 0; i < argc; ++i)
            command_line += (i ? " " : "") + std::string(argv[i]);
        return run(options, command_line);
    }
    catch (const std::exception &error)
    {
        std::cerr << "nbv_benchmark: " << error.what() << "\n";
        return 1;
    }
}
