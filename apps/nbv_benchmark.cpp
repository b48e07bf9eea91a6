// nbv_benchmark: many exploration episodes per planner and map, in parallel, logged in OMPL's benchmark format.

#include <ompl/util/Console.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <optional>
#include <thread>

#include "BenchmarkLog.hpp"
#include "BenchmarkOptions.hpp"
#include "BenchmarkReference.hpp"
#include "BenchmarkSweep.hpp"
#include "DefaultMap.hpp"
#include "EpisodeSetup.hpp"
#include "OmplGoalPlanner.hpp"
#include "OptionParsing.hpp"
#include "nbv/io/WorldLoader.hpp"
#include "nbv/sim/Episode.hpp"

namespace
{
using Clock = std::chrono::steady_clock;
using nbv_apps::BenchmarkMap;
using nbv_apps::SweepRecord;
using nbv_apps::Trial;
using nbv_apps::trialsOf;

std::map<std::string, std::string> parametersOf(const nbv_apps::BenchmarkOptions &options, const std::string &planner)
{
    const auto found = options.parameters.find(planner);
    return found == options.parameters.end() ? std::map<std::string, std::string>{} : found->second;
}

/// The planner as an episode with `config` runs it: for its robot and its laser.
nbv_ompl::OmplPlannerConfig plannerConfigFor(const std::string &planner_name,
                                             const std::map<std::string, std::string> &parameters,
                                             const nbv::EpisodeConfig &config, unsigned int seed)
{
    return nbv_ompl::OmplPlannerConfig{
        planner_name, parameters,  config.robot.radius_m, nbv_ompl::OmplPlannerConfig::kDefaultTimeLimit_s,
        seed,         config.laser};
}

nbv::EpisodeResult runTrial(const BenchmarkMap &map, const std::string &planner_name,
                            const std::map<std::string, std::string> &parameters, unsigned int seed)
{
    const nbv::EpisodeConfig config = nbv_apps::episodeConfigFor(map.world, seed, map.settings.asOverrides());
    nbv_ompl::OmplGoalPlanner planner(plannerConfigFor(planner_name, parameters, config, seed));
    nbv::Episode episode(map.world.world, planner, config);
    return episode.run();
}

/// How far a sweep has got: trials finished, and their share of the sweep's estimated work.
struct SweepProgress
{
    std::size_t trial_count{0};
    std::uint64_t work_total{0};
    std::atomic<std::size_t> trials_done{0};
    std::atomic<std::uint64_t> work_done{0};
};

void printProgress(const SweepProgress &progress, double elapsed_s)
{
    constexpr int kWidth = 30;
    const std::size_t done = progress.trials_done;
    const double share = progress.work_total == 0
                             ? 1.0
                             : static_cast<double>(progress.work_done) / static_cast<double>(progress.work_total);
    const int filled = static_cast<int>(kWidth * share);
    // Extrapolated from the work done, not from the trials done: the longest trials run first.
    const double remaining_s = share <= 0.0 ? 0.0 : elapsed_s * (1.0 - share) / share;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu trials, %.0f s elapsed, about %.0f s left ",
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '-').c_str(), done,
                 progress.trial_count, elapsed_s, remaining_s);
}

/// `reason`, with the map's path in front unless it names the map already (every loader's own errors do).
std::string namingMap(const std::string &path, const std::string &reason)
{
    if (reason.find("'" + path + "'") != std::string::npos)
        return reason;
    return "cannot use map '" + path + "': " + reason;
}

/// Where a start came from, as the message refusing it says.
std::string startOrigin(const nbv_apps::MapSetting<std::optional<nbv::Pose2>> &start, unsigned int seed)
{
    switch (start.source)
    {
        case nbv_apps::SettingSource::Sidecar:
            return "start_pose";
        case nbv_apps::SettingSource::CommandLine:
            return "--start";
        case nbv_apps::SettingSource::Default:
            break;
    }
    return "the start drawn from seed " + std::to_string(seed);
}

/// Loads the map at `path` and sets up its episodes with the base seed, so that a map which cannot be used fails
/// here, before any trial. Throws std::runtime_error naming the map and the reason.
BenchmarkMap prepareMap(const std::string &path, const nbv_apps::BenchmarkOptions &options)
{
    try
    {
        BenchmarkMap map{path, nbv::loadWorld(path, options.load), {}, {}};
        map.settings = nbv_apps::resolveMapSettings(map.world.defaults, options.episode);
        map.config = nbv_apps::episodeConfigFor(map.world, options.base_seed, map.settings.asOverrides());
        // A start that is given, not drawn, is the same for every trial: refuse it once, naming the map.
        nbv_apps::requireStartOnMap(map.world, map.config, startOrigin(map.settings.start, options.base_seed));
        return map;
    }
    catch (const std::exception &error)
    {
        throw std::runtime_error(namingMap(path, error.what()));
    }
}

/// The maps the trials run on, and why each of the others was skipped.
struct SweepMaps
{
    std::vector<BenchmarkMap> maps;
    std::vector<std::size_t> positions;  ///< each loaded map's place in --maps
    std::vector<std::string> skipped;
};

/// Every map that can be used. Without --keep-going the first that cannot stops the run (the exception names it);
/// with it, the map is skipped with a message, unless none is left.
SweepMaps loadMaps(const nbv_apps::BenchmarkOptions &options)
{
    SweepMaps sweep_maps;
    for (std::size_t position = 0; position < options.maps.size(); ++position)
    {
        try
        {
            sweep_maps.maps.push_back(prepareMap(options.maps[position], options));
            sweep_maps.positions.push_back(position);
        }
        catch (const std::exception &error)
        {
            if (!options.keep_going)
                throw;
            std::fprintf(stderr, "nbv_benchmark: skipping map: %s\n", error.what());
            sweep_maps.skipped.push_back(error.what());
        }
    }
    if (sweep_maps.maps.empty())
        throw std::runtime_error("no map left to run: all " + std::to_string(options.maps.size()) +
                                 " were skipped (see above)");
    return sweep_maps;
}

/// Every planner with its parameters is built once, so a bad name or value fails before any trial runs; returns
/// each planner's parameter values (defaults and the given ones) for the log.
std::vector<std::map<std::string, std::string>> checkPlanners(const nbv_apps::BenchmarkOptions &options,
                                                              const nbv::EpisodeConfig &config)
{
    for (const auto &[planner, parameters] : options.parameters)
        if (std::find(options.planners.begin(), options.planners.end(), planner) == options.planners.end())
            throw std::invalid_argument("--param names planner '" + planner + "', which is not in --planners");
    std::vector<std::map<std::string, std::string>> parameter_values;
    for (const std::string &planner : options.planners)
        parameter_values.push_back(
            nbv_ompl::OmplGoalPlanner(plannerConfigFor(planner, parametersOf(options, planner), config, config.seed))
                .parameterValues());
    return parameter_values;
}

/// Trials k = 0 .. N-1 of every planner on every loaded map, seeded base + k; with --shard, only this shard's share.
/// A trial's shard follows from its map's place in --maps (`map_positions`, per loaded map), not from which maps
/// loaded: shards run where different maps fail to load (--keep-going) still split one list.
std::vector<Trial> trialList(const nbv_apps::BenchmarkOptions &options, const std::vector<std::size_t> &map_positions)
{
    const std::size_t trials_per_map = options.planners.size() * options.trials;
    std::vector<Trial> trials;
    for (std::size_t map = 0; map < map_positions.size(); ++map)
        for (std::size_t planner = 0; planner < options.planners.size(); ++planner)
            for (unsigned int k = 0; k < options.trials; ++k)
            {
                const std::size_t index = map_positions[map] * trials_per_map + planner * options.trials + k;
                if (index % options.shard_count == options.shard_index - 1)
                    trials.push_back(Trial{map, planner, options.base_seed + k, std::nullopt, {}});
            }
    return trials;
}

unsigned int workerCount(const nbv_apps::BenchmarkOptions &options)
{
    return options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
}

/// Redraws the progress bar until every trial is done. On a terminal the bar redraws in place; in a log file it
/// gets a line per tenth of the trials.
void showProgressUntilDone(const SweepProgress &progress, Clock::time_point start)
{
    const bool terminal = isatty(STDERR_FILENO) != 0;
    const std::size_t total = progress.trial_count;
    std::size_t reported = 0;
    while (progress.trials_done < total)
    {
        const std::size_t finished = progress.trials_done;
        if (terminal || finished * 10 / total > reported * 10 / total)
        {
            printProgress(progress, std::chrono::duration<double>(Clock::now() - start).count());
            if (!terminal)
                std::fprintf(stderr, "\n");
            reported = finished;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
}

/// A trial's expected wall time, up to a common factor, to order the trials: simulated seconds times cells per
/// metre of beam (a scan's ray walks grow with both). Only the order it gives matters.
std::uint64_t estimatedWork(const BenchmarkMap &map)
{
    return static_cast<std::uint64_t>(map.config.time_limit_s / map.world.world.geometry().resolution()) + 1;
}

/// The trials, longest first: with N workers, the sweep then ends close to when its last long trial does, instead
/// of one worker starting a long trial as the others run out of work.
std::vector<std::size_t> longestFirst(const std::vector<BenchmarkMap> &maps, const std::vector<Trial> &trials)
{
    std::vector<std::size_t> order(trials.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b)
                     { return estimatedWork(maps[trials[a].map]) > estimatedWork(maps[trials[b].map]); });
    return order;
}

/// Runs the trials on `jobs` threads, longest first, each taking the next trial not yet started, and stores every
/// trial's result or error in it. A trial's result depends only on its seed, never on this order. Returns the wall
/// time of the whole sweep (s).
double runTrials(const nbv_apps::BenchmarkOptions &options, const std::vector<BenchmarkMap> &maps, unsigned int jobs,
                 std::vector<Trial> &trials)
{
    const std::vector<std::size_t> order = longestFirst(maps, trials);
    SweepProgress progress;
    progress.trial_count = trials.size();
    for (const Trial &trial : trials)
        progress.work_total += estimatedWork(maps[trial.map]);
    std::atomic<std::size_t> next{0};
    const auto work = [&]
    {
        for (std::size_t n = next++; n < order.size(); n = next++)
        {
            Trial &trial = trials[order[n]];
            const std::string &planner = options.planners[trial.planner];
            try
            {
                trial.result = runTrial(maps[trial.map], planner, parametersOf(options, planner), trial.seed);
            }
            catch (const std::exception &error)
            {
                trial.error = error.what();
            }
            progress.work_done += estimatedWork(maps[trial.map]);
            ++progress.trials_done;
        }
    };
    const auto start = Clock::now();
    std::vector<std::thread> workers;
    for (unsigned int j = 0; j < std::min<std::size_t>(jobs, trials.size()); ++j)
        workers.emplace_back(work);
    if (!options.quiet)
        showProgressUntilDone(progress, start);
    for (std::thread &worker : workers)
        worker.join();
    const double total_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (!options.quiet)
    {
        printProgress(progress, total_s);
        std::fprintf(stderr, "\n");
    }
    return total_s;
}

/// Throws naming the first trial that failed, if any did.
void checkTrials(const nbv_apps::BenchmarkOptions &options, const std::vector<BenchmarkMap> &maps,
                 const std::vector<Trial> &trials)
{
    for (const Trial &trial : trials)
        if (!trial.error.empty())
            throw std::runtime_error("trial of " + options.planners[trial.planner] + " on " + maps[trial.map].path +
                                     " with seed " + std::to_string(trial.seed) + " failed: " + trial.error);
}

/// Per planner that ran on map number `map`, how many of its trials reached each threshold and their mean time.
void printThresholdSummary(const nbv_apps::BenchmarkOptions &options, const nbv::CoverageThresholds &thresholds,
                           const std::vector<Trial> &trials, std::size_t map)
{
    for (std::size_t planner = 0; planner < options.planners.size(); ++planner)
    {
        const std::vector<const Trial *> ran = trialsOf(trials, map, planner);
        if (ran.empty())
            continue;
        std::printf("  %-18s", options.planners[planner].c_str());
        for (std::size_t i = 0; i < thresholds.values.size(); ++i)
        {
            int reached = 0;
            double time_sum = 0.0;
            for (const Trial *trial : ran)
                if (trial->result->thresholds[i].reached)
                {
                    ++reached;
                    time_sum += trial->result->thresholds[i].time_s;
                }
            std::printf("  %s: %d/%zu reached", thresholds.label(i).c_str(), reached, ran.size());
            if (reached > 0)
                std::printf(" (mean %.0f s)", time_sum / reached);
        }
        std::printf("\n");
    }
}

/// " from the sidecar", " from the command line" or " by default".
std::string fromSource(nbv_apps::SettingSource source)
{
    if (source == nbv_apps::SettingSource::Default)
        return " by default";
    return std::string(" from the ") + nbv_apps::toString(source);
}

/// "start (1.25, 1.00, 0.00) from the sidecar, time limit 900 s by default, thresholds 50 %, 70 %, 90 % from the
/// command line": what a map's trials ran with.
std::string describeSettings(const nbv_apps::MapEpisodeSettings &settings)
{
    char start[96] = "start drawn from each trial's seed";
    if (const std::optional<nbv::Pose2> &pose = settings.start.value)
        std::snprintf(start, sizeof start, "start (%.2f, %.2f, %.2f)", pose->x_m, pose->y_m, pose->yaw_rad);
    std::string description = start + fromSource(settings.start.source);
    description += ", time limit " + nbv_apps::logNumber(settings.time_limit_s.value) + " s" +
                   fromSource(settings.time_limit_s.source);
    const nbv::CoverageThresholds &thresholds = settings.thresholds.value;
    description += ", thresholds ";
    for (std::size_t i = 0; i < thresholds.values.size(); ++i)
        description += (i ? ", " : "") + thresholds.label(i);
    return description + fromSource(settings.thresholds.source);
}

/// The reference route of every trial's start, computed before the trials on `jobs` threads.
void computeReferences(const std::vector<BenchmarkMap> &maps, const std::vector<Trial> &trials, unsigned int jobs,
                       nbv_apps::TrialReferences &references)
{
    for (const Trial &trial : trials)
    {
        const BenchmarkMap &map = maps[trial.map];
        references.add(trial.map, map.world.world,
                       nbv_apps::episodeConfigFor(map.world, trial.seed, map.settings.asOverrides()));
    }
    references.compute(jobs);
}

/// Mean and count of `values`.
std::pair<double, std::size_t> meanOf(const std::vector<double> &values)
{
    double sum = 0.0;
    for (const double value : values)
        sum += value;
    return {values.empty() ? 0.0 : sum / static_cast<double>(values.size()), values.size()};
}

/// The map's reference routes (their mean over the trials' starts), and per planner how its time and path to 90 %
/// of the observable area compare with them (the mean of each trial's ratio to its own start's route).
void printReferenceSummary(const nbv_apps::BenchmarkOptions &options, const std::vector<Trial> &trials, std::size_t map,
                           const nbv_apps::TrialReferences &references)
{
    const std::vector<const nbv::ReferenceRoutes *> routes = references.ofMap(map);
    if (routes.empty())
        return;
    std::printf(
        "  reference route (full knowledge; an upper bound on the optimum, not the optimum), mean of %zu "
        "start(s):",
        routes.size());
    for (std::size_t r = 0; r < routes.front()->routes.size(); ++r)
    {
        std::vector<double> lengths, times;
        for (const nbv::ReferenceRoutes *each : routes)
            if (each->routes[r].reached)
            {
                lengths.push_back(each->routes[r].path_length_to_share_m);
                times.push_back(each->routes[r].time_to_share_s);
            }
        std::printf(" %g %%: %.1f m, %.0f s;", routes.front()->routes[r].share * 100.0, meanOf(lengths).first,
                    meanOf(times).first);
    }
    std::printf("\n");
    for (std::size_t planner = 0; planner < options.planners.size(); ++planner)
    {
        std::vector<double> time_ratios, path_ratios;
        const std::vector<const Trial *> ran = trialsOf(trials, map, planner);
        for (const Trial *trial : ran)
        {
            const nbv::ReferenceRoute &reference = references.of(map, trial->result->trajectory.front()).routes[0];
            double time_s = 0.0, path_m = 0.0;
            if (reference.reached && nbv_apps::firstReaching(*trial->result, reference.share, time_s, path_m))
            {
                time_ratios.push_back(time_s / reference.time_to_share_s);
                path_ratios.push_back(path_m / reference.path_length_to_share_m);
            }
        }
        if (ran.empty())
            continue;
        std::printf("  %-18s  to 90 %%: %zu/%zu reached", options.planners[planner].c_str(), time_ratios.size(),
                    ran.size());
        if (!time_ratios.empty())
            std::printf(", time %.2f x and path %.2f x the reference's (mean of the trials' ratios)",
                        meanOf(time_ratios).first, meanOf(path_ratios).first);
        std::printf("\n");
    }
}

int run(const nbv_apps::BenchmarkOptions &options, const std::string &command_line)
{
    nbv_apps::requireWritableDirectory("--out", options.out_dir);
    const SweepMaps sweep_maps = loadMaps(options);
    const std::vector<BenchmarkMap> &maps = sweep_maps.maps;
    SweepRecord sweep{
        command_line, checkPlanners(options, maps.front().config), trialList(options, sweep_maps.positions), 0.0, {}};
    const unsigned int jobs = workerCount(options);
    if (options.reference)
        computeReferences(maps, sweep.trials, jobs, sweep.references);
    sweep.total_s = runTrials(options, maps, jobs, sweep.trials);
    checkTrials(options, maps, sweep.trials);

    for (std::size_t map = 0; map < maps.size(); ++map)
    {
        const nbv::LogExperiment experiment = nbv_apps::experimentFor(options, maps, map, sweep);
        const std::string path = nbv_apps::logPath(options, experiment.name);
        nbv_apps::writeLog(experiment, path);
        std::printf("%s: %zu planners, written to %s\n  %s\n", experiment.name.c_str(), experiment.planners.size(),
                    path.c_str(), describeSettings(maps[map].settings).c_str());
        printThresholdSummary(options, maps[map].config.thresholds, sweep.trials, map);
        printReferenceSummary(options, sweep.trials, map, sweep.references);
    }
    std::printf("%zu trials in %.1f s of wall time on %u threads\n", sweep.trials.size(), sweep.total_s, jobs);
    if (sweep_maps.skipped.empty())
        return 0;
    std::printf("%zu of %zu maps skipped:\n", sweep_maps.skipped.size(), options.maps.size());
    for (const std::string &reason : sweep_maps.skipped)
        std::printf("  %s\n", reason.c_str());
    return nbv_apps::kExitMapsSkipped;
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
