#include "nbv/session/TrialSweep.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "nbv/report/OmplBenchmarkLog.hpp"
#include "nbv/session/OmplGoalPlanner.hpp"
#include "nbv/session/SweepLog.hpp"
#include "nbv/session/TeamPlanners.hpp"
#include "nbv/session/TrialJournal.hpp"

namespace nbv
{
namespace
{
using Clock = std::chrono::steady_clock;

/// The planner as an episode with `config` runs it: for its robot and its laser.
OmplPlannerConfig plannerConfigFor(const std::string &planner_name,
                                   const std::map<std::string, std::string> &parameters, const EpisodeConfig &config,
                                   unsigned int seed)
{
    return OmplPlannerConfig{planner_name, parameters,  config.robot.radius_m, OmplPlannerConfig::kDefaultTimeLimit_s,
                             seed,         config.laser};
}

/// `reason`, with the map's path in front unless it names the map already (every loader's own errors do).
std::string namingMap(const std::string &path, const std::string &reason)
{
    if (reason.find("'" + path + "'") != std::string::npos)
        return reason;
    return "cannot use map '" + path + "': " + reason;
}

/// Where a start came from, as the message refusing it says.
std::string startOrigin(const MapSetting<std::optional<Pose2>> &start, unsigned int seed)
{
    switch (start.source)
    {
        case SettingSource::Sidecar:
            return "start_pose";
        case SettingSource::CommandLine:
            return "--start";
        case SettingSource::Default:
            break;
    }
    return "the start drawn from seed " + std::to_string(seed);
}

/// A trial's expected wall time, up to a common factor, to order the trials: simulated seconds times cells per
/// metre of beam (a scan's ray walks grow with both). Only the order it gives matters.
std::uint64_t estimatedWork(const SweepMap &map)
{
    return static_cast<std::uint64_t>(map.config.time_limit_s / map.world.world.geometry().resolution()) + 1;
}

/// The trials, longest first: with N workers, the sweep then ends close to when its last long trial does, instead
/// of one worker starting a long trial as the others run out of work.
std::vector<std::size_t> longestFirst(const std::vector<SweepMap> &maps, const std::vector<Trial> &trials)
{
    std::vector<std::size_t> order(trials.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b)
                     { return estimatedWork(maps[trials[a].map]) > estimatedWork(maps[trials[b].map]); });
    return order;
}

/// Two maps of one sweep with the same name would write one log, the second over the first: refused, naming both.
void requireOwnLogName(const SweepMap &map, const std::vector<SweepMap> &before)
{
    const std::string name = experimentNameOf(map.path);
    for (const SweepMap &other : before)
        if (experimentNameOf(other.path) == name)
            throw std::runtime_error(namingMap(map.path, "it would be logged as '" + name + "', as map '" + other.path +
                                                             "' is: give one of them another file name"));
}

}  // namespace

double SweepProgress::share() const
{
    return work_total == 0 ? 1.0 : static_cast<double>(work_done) / static_cast<double>(work_total);
}

std::map<std::string, std::string> parametersOf(const SweepOptions &options, const std::string &planner)
{
    const auto found = options.parameters.find(planner);
    return found == options.parameters.end() ? std::map<std::string, std::string>{} : found->second;
}

SweepMap prepareSweepMap(const std::string &path, const SweepOptions &options)
{
    try
    {
        WorldFile world = loadWorld(path, options.load);
        MapEpisodeSettings settings = resolveMapSettings(world.defaults, options.episode);
        EpisodeConfig config = episodeConfigFor(world, options.base_seed, settings.asOverrides());
        SweepMap map{path, std::move(world), std::move(settings), std::move(config)};
        // What the log must carry is checked before any trial runs, not when the logs are written at the end.
        requireLogWord("the map's name in the log (its file name without the extension)", experimentNameOf(path));
        requireLogValue(path);
        // A start that is given, not drawn, is the same for every trial: refuse it once, naming the map.
        requireStartOnMap(map.world, map.config, startOrigin(map.settings.start, options.base_seed));
        return map;
    }
    catch (const std::exception &error)
    {
        throw std::runtime_error(namingMap(path, error.what()));
    }
}

SweepMaps loadSweepMaps(const SweepOptions &options, const std::function<void(const std::string &reason)> &on_skip)
{
    SweepMaps sweep_maps;
    for (std::size_t position = 0; position < options.maps.size(); ++position)
    {
        try
        {
            SweepMap map = prepareSweepMap(options.maps[position], options);
            requireOwnLogName(map, sweep_maps.maps);
            sweep_maps.maps.push_back(std::move(map));
            sweep_maps.positions.push_back(position);
        }
        catch (const std::exception &error)
        {
            if (!options.keep_going)
                throw;
            if (on_skip)
                on_skip(error.what());
            sweep_maps.skipped.emplace_back(error.what());
        }
    }
    if (sweep_maps.maps.empty())
        throw std::runtime_error("no map left to run: all " + std::to_string(options.maps.size()) +
                                 " were skipped (see above)");
    return sweep_maps;
}

std::vector<std::map<std::string, std::string>> checkPlanners(const SweepOptions &options, const EpisodeConfig &config)
{
    for (const auto &[planner, parameters] : options.parameters)
        if (std::find(options.planners.begin(), options.planners.end(), planner) == options.planners.end())
            throw std::invalid_argument("parameters are given for planner '" + planner +
                                        "', which is not among the sweep's planners");
    std::vector<std::map<std::string, std::string>> parameter_values;
    for (const std::string &planner : options.planners)
        parameter_values.push_back(
            OmplGoalPlanner(plannerConfigFor(planner, parametersOf(options, planner), config, config.seed))
                .parameterValues());
    return parameter_values;
}

std::vector<Trial> trialList(const SweepOptions &options, const std::vector<std::size_t> &map_positions)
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

std::optional<EpisodeResult> runTrial(const SweepMap &map, const std::string &planner_name,
                                      const std::map<std::string, std::string> &parameters, unsigned int seed,
                                      const std::atomic<bool> *stop)
{
    const EpisodeConfig config = episodeConfigFor(map.world, seed, map.settings.asOverrides());
    const TeamPlanners planners(plannerConfigFor(planner_name, parameters, config, seed),
                                config.teammate_starts.size() + 1);
    Episode episode(map.world.world, planners.forEpisode(), config);
    // The episode has no way out but its end: a stop leaves it from its progress callback.
    struct Stopped
    {
    };
    try
    {
        return episode.run(
            [stop](const CoverageSample &)
            {
                if (stop != nullptr && *stop)
                    throw Stopped{};
            });
    }
    catch (const Stopped &)
    {
        return std::nullopt;
    }
}

unsigned int workerCount(const SweepOptions &options)
{
    return options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
}

double runTrials(const SweepOptions &options, const std::vector<SweepMap> &maps, unsigned int jobs,
                 std::vector<Trial> &trials, SweepProgress &progress, const std::function<void()> &watch,
                 const std::function<void(const Trial &)> &on_result)
{
    std::vector<std::size_t> order;
    progress.trial_count = trials.size();
    progress.work_total = 0;
    for (std::size_t i : longestFirst(maps, trials))
    {
        progress.work_total += estimatedWork(maps[trials[i].map]);
        if (trials[i].result)  // from the journal
        {
            progress.work_done += estimatedWork(maps[trials[i].map]);
            ++progress.trials_done;
        }
        else
            order.push_back(i);
    }
    std::atomic<std::size_t> next{0};
    const auto work = [&]
    {
        for (std::size_t n = next++; n < order.size() && !progress.stop; n = next++)
        {
            Trial &trial = trials[order[n]];
            const std::string &planner = options.planners[trial.planner];
            try
            {
                trial.result =
                    runTrial(maps[trial.map], planner, parametersOf(options, planner), trial.seed, &progress.stop);
                if (trial.result && on_result)
                    on_result(trial);
            }
            catch (const std::exception &error)
            {
                if (trial.result)  // on_result failed: what is recorded is what the sweep's record holds
                    progress.stop = true;
                trial.result.reset();
                trial.error = error.what();
            }
            if (!trial.result && trial.error.empty())
                break;  // stopped
            progress.work_done += estimatedWork(maps[trial.map]);
            ++progress.trials_done;
        }
        --progress.workers_running;
    };
    const auto start = Clock::now();
    std::vector<std::thread> workers;
    const auto worker_count = static_cast<unsigned int>(std::min<std::size_t>(jobs, order.size()));
    progress.workers_running = worker_count;
    for (unsigned int j = 0; j < worker_count; ++j)
        workers.emplace_back(work);
    if (watch)
        watch();
    for (std::thread &worker : workers)
        worker.join();
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<std::string> failedTrials(const SweepOptions &options, const std::vector<SweepMap> &maps,
                                      const std::vector<Trial> &trials)
{
    std::vector<std::string> failures;
    for (const Trial &trial : trials)
        if (!trial.error.empty())
            failures.push_back("trial of " + options.planners[trial.planner] + " on " + maps[trial.map].path +
                               " with seed " + std::to_string(trial.seed) + " failed: " + trial.error);
    return failures;
}

void checkTrials(const SweepOptions &options, const std::vector<SweepMap> &maps, const std::vector<Trial> &trials)
{
    const std::vector<std::string> failures = failedTrials(options, maps, trials);
    if (!failures.empty())
        throw std::runtime_error(failures.front());
}

void computeReferences(const std::vector<SweepMap> &maps, const std::vector<Trial> &trials, unsigned int jobs,
                       TrialReferences &references, const std::atomic<bool> *stop)
{
    for (const Trial &trial : trials)
    {
        const SweepMap &map = maps[trial.map];
        references.add(trial.map, map.world.world, episodeConfigFor(map.world, trial.seed, map.settings.asOverrides()));
    }
    references.compute(jobs, stop);
}

Sweep runSweep(const SweepOptions &options, const std::string &command_line, SweepProgress &progress,
               const std::function<void()> &watch, const std::function<void(const std::string &reason)> &on_skip)
{
    Sweep sweep{loadSweepMaps(options, on_skip), {}};
    const std::vector<SweepMap> &maps = sweep.maps.maps;
    sweep.record.command_line = command_line;
    sweep.record.parameter_values = checkPlanners(options, maps.front().config);
    sweep.record.trials = trialList(options, sweep.maps.positions);
    std::unique_ptr<TrialJournal> journal;
    if (!options.journal.empty())
    {
        journal = std::make_unique<TrialJournal>(options.journal, sweepFingerprint(options), options.resume);
        for (Trial &trial : sweep.record.trials)
            if (const EpisodeResult *done =
                    journal->find(sweep.maps.positions[trial.map], options.planners[trial.planner], trial.seed))
            {
                trial.result = *done;
                ++sweep.resumed;
            }
    }
    const unsigned int jobs = workerCount(options);
    if (options.reference)
        computeReferences(maps, sweep.record.trials, jobs, sweep.record.references, &progress.stop);
    const auto record = [&](const Trial &trial)
    { journal->record(sweep.maps.positions[trial.map], options.planners[trial.planner], trial.seed, *trial.result); };
    sweep.record.total_s = runTrials(options, maps, jobs, sweep.record.trials, progress, watch,
                                     journal ? std::function<void(const Trial &)>(record) : nullptr);
    sweep.record.stopped = progress.stop && progress.trials_done < progress.trial_count;
    return sweep;
}

void removeJournal(const SweepOptions &options)
{
    if (!options.journal.empty() && std::remove(options.journal.c_str()) != 0 && errno != ENOENT)
        throw std::runtime_error("cannot remove the sweep journal '" + options.journal + "': " + std::strerror(errno));
}

std::vector<const Trial *> trialsOf(const std::vector<Trial> &trials, std::size_t map, std::size_t planner)
{
    std::vector<const Trial *> selected;
    for (const Trial &trial : trials)
        if (trial.map == map && trial.planner == planner && trial.result)
            selected.push_back(&trial);
    return selected;
}

}  // namespace nbv
