// nbv_benchmark: many exploration episodes per planner and map, in parallel, logged in OMPL's benchmark format.

#include <ompl/util/Console.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "BenchmarkOptions.hpp"
#include "OptionParsing.hpp"
#include "nbv/common/OutputLock.hpp"
#include "nbv/session/BundledMaps.hpp"
#include "nbv/session/SweepLog.hpp"
#include "nbv/session/TrialSweep.hpp"

namespace
{
using Clock = std::chrono::steady_clock;
using nbv::SweepMap;
using nbv::SweepProgress;
using nbv::SweepRecord;
using nbv::Trial;
using nbv::trialsOf;

void printProgress(const SweepProgress &progress, double elapsed_s)
{
    constexpr int kWidth = 30;
    const std::size_t done = progress.trials_done;
    const double share = progress.share();
    const int filled = static_cast<int>(kWidth * share);
    // Extrapolated from the work done, not from the trials done: the longest trials run first.
    const double remaining_s = share <= 0.0 ? 0.0 : elapsed_s * (1.0 - share) / share;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu trials, %.0f s elapsed, about %.0f s left ",
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '-').c_str(), done,
                 progress.trial_count, elapsed_s, remaining_s);
}

/// The signal that asked the sweep to stop (SIGINT, SIGTERM or SIGHUP), or 0.
volatile std::sig_atomic_t g_stop_signal = 0;
/// The running sweep's stop flag, set by the handler itself, so that a signal stops the sweep in every phase (while
/// its reference routes are computed, before any trial, too), not only while watchSweep() looks. Storing to a
/// lock-free atomic is safe in a signal handler.
std::atomic<bool> *g_sweep_stop = nullptr;
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onStopSignal(int signal)
{
    g_stop_signal = signal;
    if (std::atomic<bool> *stop = g_sweep_stop)
        stop->store(true);
}

/// Points the handler at a sweep's stop flag while the sweep runs.
class StopFlagForSignals
{
public:
    explicit StopFlagForSignals(std::atomic<bool> &stop) { g_sweep_stop = &stop; }
    ~StopFlagForSignals() { g_sweep_stop = nullptr; }
    StopFlagForSignals(const StopFlagForSignals &) = delete;
    StopFlagForSignals &operator=(const StopFlagForSignals &) = delete;
};

/// INT, TERM and HUP stop the sweep and let it write the logs of the trials that finished; a second one, with the
/// handler gone (SA_RESETHAND), ends the process at once.
void installStopHandlers()
{
    struct sigaction action = {};
    action.sa_handler = &onStopSignal;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    for (const int signal : {SIGINT, SIGTERM, SIGHUP})
        sigaction(signal, &action, nullptr);
}

/// Watches the sweep until it is done: passes a stop signal on to it, and shows the progress unless `quiet`.
void watchSweep(SweepProgress &progress, Clock::time_point start, bool quiet)
{
    const bool terminal = isatty(STDERR_FILENO) != 0;
    const std::size_t total = progress.trial_count;
    std::size_t reported = 0;
    bool announced = false;
    while (!progress.done())
    {
        if (g_stop_signal != 0 && !announced)
        {
            announced = true;
            progress.stop = true;
            std::fprintf(stderr,
                         "\nnbv_benchmark: %s: stopping; the logs will hold the %zu trials that finished "
                         "(again to end at once)\n",
                         strsignal(g_stop_signal), static_cast<std::size_t>(progress.trials_done));
        }
        const std::size_t finished = progress.trials_done;
        if (!quiet && (terminal || finished * 10 / total > reported * 10 / total))
        {
            printProgress(progress, std::chrono::duration<double>(Clock::now() - start).count());
            if (!terminal)
                std::fprintf(stderr, "\n");
            reported = finished;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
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
std::string fromSource(nbv::SettingSource source)
{
    if (source == nbv::SettingSource::Default)
        return " by default";
    return std::string(" from the ") + nbv::toString(source);
}

/// "start (1.25, 1.00, 0.00) from the sidecar, time limit 900 s by default, thresholds 50 %, 70 %, 90 % from the
/// command line": what a map's trials ran with (and ", a team of 4 (reduce_utility)" for a team).
std::string describeSettings(const nbv::MapEpisodeSettings &settings)
{
    char start[96] = "start drawn from each trial's seed";
    if (const std::optional<nbv::Pose2> &pose = settings.start.value)
        std::snprintf(start, sizeof start, "start (%.2f, %.2f, %.2f)", pose->x_m, pose->y_m, pose->yaw_rad);
    std::string description = start + fromSource(settings.start.source);
    if (settings.start.value && !settings.exact)
        description += " (jittered per trial)";
    description +=
        ", time limit " + nbv::logNumber(settings.time_limit_s.value) + " s" + fromSource(settings.time_limit_s.source);
    const nbv::CoverageThresholds &thresholds = settings.thresholds.value;
    description += ", thresholds ";
    for (std::size_t i = 0; i < thresholds.values.size(); ++i)
        description += (i ? ", " : "") + thresholds.label(i);
    description += fromSource(settings.thresholds.source);
    if (settings.robots > 1)
        description +=
            ", a team of " + std::to_string(settings.robots) + " (" + nbv::toString(settings.coordination) +
            (settings.comm_range_m > 0.0 ? ", maps merged within " + nbv::logNumber(settings.comm_range_m) + " m"
                                         : ", one shared map") +
            ")";
    return description;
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
                           const nbv::TrialReferences &references)
{
    const std::vector<const nbv::ReferenceRoutes *> routes = references.ofMap(map);
    if (routes.empty() || !references.computed())
        return;  // none asked for, or a signal stopped their computation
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
            if (reference.reached && nbv::firstReaching(*trial->result, reference.share, time_s, path_m))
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
    // One lock per shard: the shards of one sweep write their own logs into one folder, side by side.
    const std::string shard = nbv::shardSuffix(options);
    const nbv::OutputLock lock(nbv::sweepLockPath(options.out_dir, options),
                               (shard.empty() ? std::string("the benchmark logs") : "the logs of " + shard.substr(1)) +
                                   " in '" + options.out_dir + "'");
    nbv_apps::BenchmarkOptions sweep_options = options;
    if (const std::optional<std::string> finished =
            nbv::prepareSweepOutput(options.out_dir, sweep_options, options.overwrite))
    {
        std::printf(
            "nothing to resume: '%s' holds the logs of a finished sweep (%s) and no journal; --overwrite "
            "runs it again\n",
            options.out_dir.c_str(), finished->c_str());
        return 0;
    }
    SweepProgress progress;
    const StopFlagForSignals stop_on_signals(progress.stop);
    const auto start = Clock::now();
    const nbv::Sweep run = nbv::runSweep(
        sweep_options, command_line, progress, [&] { watchSweep(progress, start, options.quiet); },
        [](const std::string &reason) { std::fprintf(stderr, "nbv_benchmark: skipping map: %s\n", reason.c_str()); });
    const nbv::SweepMaps &sweep_maps = run.maps;
    const std::vector<SweepMap> &maps = sweep_maps.maps;
    const SweepRecord &sweep = run.record;
    if (!options.quiet)
    {
        printProgress(progress, std::chrono::duration<double>(Clock::now() - start).count());
        std::fprintf(stderr, "\n");
    }

    for (std::size_t map = 0; map < maps.size(); ++map)
    {
        const nbv::LogExperiment experiment = nbv::experimentFor(options, maps, map, sweep);
        const std::string path = nbv::logPath(options.out_dir, options, experiment.name);
        nbv::writeLog(experiment, path);
        std::printf("%s: %zu planners, written to %s\n  %s\n", experiment.name.c_str(), experiment.planners.size(),
                    path.c_str(), describeSettings(maps[map].settings).c_str());
        if (options.episode.start && maps[map].settings.start.source == nbv::SettingSource::Sidecar)
            std::printf("  (--start was not used: a map's own start_pose wins, so that its trials compare)\n");
        printThresholdSummary(options, maps[map].config.thresholds, sweep.trials, map);
        printReferenceSummary(options, sweep.trials, map, sweep.references);
    }
    const unsigned int threads = nbv::workerCount(options);
    if (sweep.stopped)
    {
        std::printf(
            "stopped by %s after %zu of %zu trials, in %.1f s of wall time on %u thread%s: the logs hold those "
            "(experiment property stopped_early); the same command with --resume runs the rest (journal %s)\n",
            strsignal(g_stop_signal), static_cast<std::size_t>(progress.trials_done), sweep.trials.size(),
            sweep.total_s, threads, threads == 1 ? "" : "s", sweep_options.journal.c_str());
        return 128 + g_stop_signal;  // the shell's convention for a process ended by a signal
    }
    const std::vector<std::string> failures = nbv::failedTrials(options, maps, sweep.trials);
    if (!failures.empty())
    {
        for (const std::string &failure : failures)
            std::fprintf(stderr, "nbv_benchmark: %s\n", failure.c_str());
        std::fprintf(stderr,
                     "nbv_benchmark: %zu of %zu trials failed; the logs hold the others (experiment property "
                     "failed_trials), and the same command with --resume runs the failed ones again\n",
                     failures.size(), sweep.trials.size());
        return 1;
    }
    nbv::removeJournal(sweep_options);  // the sweep is whole and its logs are written
    std::printf("%zu trials in %.1f s of wall time on %u thread%s", sweep.trials.size(), sweep.total_s, threads,
                threads == 1 ? "" : "s");
    if (run.resumed > 0)
        std::printf(", %zu of them from the journal of the interrupted sweep", run.resumed);
    std::printf("\n");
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
        const nbv_apps::BenchmarkOptions options = nbv_apps::parseBenchmarkOptions(argc, argv, nbv::defaultMapPath());
        if (options.help)
        {
            std::cout << nbv_apps::benchmarkUsage(nbv::defaultMapPath());
            return 0;
        }
        std::string command_line;
        for (int i = 0; i < argc; ++i)
            command_line += (i ? " " : "") + std::string(argv[i]);
        installStopHandlers();
        return run(options, command_line);
    }
    catch (const std::exception &error)
    {
        std::cerr << "nbv_benchmark: " << error.what() << "\n";
        return 1;
    }
}
