#pragma once

// A sweep of exploration trials, as nbv_benchmark runs it: the maps, loaded once, the trials over them (planner x
// map x seed, in shards), run in parallel, longest first; and what the sweep records for its logs. runSweep() does it
// all; the steps it takes are here for a host that wants them one by one.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nbv/io/WorldLoader.hpp"
#include "nbv/session/EpisodeSetup.hpp"
#include "nbv/session/TrialReferences.hpp"
#include "nbv/sim/Episode.hpp"

namespace nbv
{
/// What a sweep runs: which planners on which maps, how many trials, with which seeds and settings.
struct SweepOptions
{
    std::vector<std::string> maps;  ///< map files, in any format loadWorld() reads
    /// Planners by registry name.
    std::vector<std::string> planners{"overshoot_rrt", "rh_nbv", "rrt_frontier", "nearest_frontier"};
    /// Per planner name, OMPL parameters by name.
    std::map<std::string, std::map<std::string, std::string>> parameters;
    /// Cell size and height band for formats without their own.
    WorldLoadOptions load;
    unsigned int trials{20};  ///< trials per planner and map
    /// Start and thresholds for the maps that do not set them themselves, and the time limit (resolveMapSettings).
    EpisodeOverrides episode;
    unsigned int base_seed{1};    ///< trial k runs seed base_seed + k
    unsigned int jobs{0};         ///< parallel trials; 0: one per core
    unsigned int shard_index{1};  ///< this sweep runs shard K (from 1) ...
    unsigned int shard_count{1};  ///< ... of N of the trial list
    /// Skip a map that cannot be loaded or set up, instead of stopping the sweep there.
    bool keep_going{false};
    /// Compute the full-knowledge reference route of every trial's start (TrialReferences) and log it.
    bool reference{true};
    /// The sweep's journal (TrialJournal): every finished trial is recorded there at once. Empty: no journal.
    std::string journal;
    /// Go on with the sweep the journal holds: its trials are not run again. A journal already there without
    /// `resume` is refused; `resume` without one starts the sweep afresh.
    bool resume{false};
};

/// One map of the sweep, loaded once for all its trials.
struct SweepMap
{
    std::string path;             ///< the file, as the options name it
    WorldFile world;              ///< the world, loaded once
    MapEpisodeSettings settings;  ///< the start, time limit and thresholds of its trials, and their sources
    /// The configuration with the base seed: its time limit, thresholds and laser go into the map's log.
    EpisodeConfig config;
};

/// One episode of the sweep and, once it ran, what it measured or why it failed.
struct Trial
{
    std::size_t map;                      ///< index into the sweep's maps
    std::size_t planner;                  ///< index into SweepOptions::planners
    unsigned int seed;                    ///< the episode's seed
    std::optional<EpisodeResult> result;  ///< what it measured, once it ran
    std::string error;                    ///< why it failed, when it did
};

/// What the sweep as a whole puts into every map's log.
struct SweepRecord
{
    std::string command_line;  ///< how the sweep was started, for the log's setup line
    /// Per planner, its parameter values (defaults and the given ones).
    std::vector<std::map<std::string, std::string>> parameter_values;
    std::vector<Trial> trials;  ///< this shard's trials
    double total_s{0.0};        ///< wall time of the whole sweep (s)
    /// The sweep was stopped (SweepProgress::stop) before every trial ran: the trials without a result did not.
    bool stopped{false};
    TrialReferences references;  ///< the reference routes of the trials' starts
};

/// The maps a sweep's trials run on, and why each of the others was skipped.
struct SweepMaps
{
    std::vector<SweepMap> maps;          ///< the maps that loaded
    std::vector<std::size_t> positions;  ///< each loaded map's place in SweepOptions::maps
    std::vector<std::string> skipped;    ///< the reason for each skipped map, naming it
};

/// How far a sweep has got: trials finished, and their share of the sweep's estimated work. Read it from another
/// thread while runTrials() works.
struct SweepProgress
{
    std::size_t trial_count{0};               ///< trials in the sweep
    std::uint64_t work_total{0};              ///< their estimated work, in arbitrary units
    std::atomic<std::size_t> trials_done{0};  ///< trials finished
    std::atomic<std::uint64_t> work_done{0};  ///< the estimated work of the finished trials

    /// The share of the estimated work done, in [0, 1].
    double share() const;
    /// Set from any thread (a signal's watcher, say) to stop the sweep: no trial starts after it, and the running
    /// ones are abandoned at their next coverage record (about a simulated second), without a result.
    std::atomic<bool> stop{false};
    /// The worker threads still running trials.
    std::atomic<unsigned int> workers_running{0};
    /// Whether every trial finished, or the sweep was stopped and its workers are done.
    bool done() const { return trials_done >= trial_count || (stop && workers_running == 0); }
};

/// The planner's OMPL parameters that `options` sets, by name.
std::map<std::string, std::string> parametersOf(const SweepOptions &options, const std::string &planner);

/// Loads the map at `path` and sets up its episodes with the base seed, so that a map which cannot be used fails
/// here, before any trial. Throws std::runtime_error naming the map and the reason.
SweepMap prepareSweepMap(const std::string &path, const SweepOptions &options);
/// Every map of `options` that can be used. Without keep_going the first that cannot throws (naming it); with it,
/// the map is skipped (its reason passed to `on_skip`, when given, and kept) unless none is left.
SweepMaps loadSweepMaps(const SweepOptions &options,
                        const std::function<void(const std::string &reason)> &on_skip = {});

/// Every planner with its parameters is built once, so a bad name or value fails before any trial runs; returns
/// each planner's parameter values (defaults and the given ones) for the log. Throws std::invalid_argument.
std::vector<std::map<std::string, std::string>> checkPlanners(const SweepOptions &options, const EpisodeConfig &config);

/// Trials k = 0 .. N-1 of every planner on every loaded map, seeded base + k; of a shard, only its share. A trial's
/// shard follows from its map's place in the options' list (`map_positions`, per loaded map), not from which maps
/// loaded: shards run where different maps fail to load still split one list.
std::vector<Trial> trialList(const SweepOptions &options, const std::vector<std::size_t> &map_positions);

/// One trial: the episode of `planner_name` with `parameters` on `map`, seeded `seed`. When `stop` is given and
/// becomes true, the episode is abandoned at its next coverage record: nothing is returned.
std::optional<EpisodeResult> runTrial(const SweepMap &map, const std::string &planner_name,
                                      const std::map<std::string, std::string> &parameters, unsigned int seed,
                                      const std::atomic<bool> *stop = nullptr);

/// The number of threads a sweep uses: options.jobs, or one per core.
unsigned int workerCount(const SweepOptions &options);

/// Runs the trials that have no result yet on `jobs` threads, longest first (so that the sweep ends close to when
/// its last long trial does), and stores every trial's result or error in it. A trial's result depends only on its
/// seed, never on this order. `progress` is set up here (trials with a result count as done) and advanced as trials
/// finish; `watch`, when given, runs on the calling thread meanwhile and should return once progress.done();
/// `on_result`, when given, is called on the worker's thread with each trial that ran to its result (an exception
/// from it fails that trial and stops the sweep). Returns the wall time of the whole sweep (s).
double runTrials(const SweepOptions &options, const std::vector<SweepMap> &maps, unsigned int jobs,
                 std::vector<Trial> &trials, SweepProgress &progress, const std::function<void()> &watch = {},
                 const std::function<void(const Trial &)> &on_result = {});

/// A message per trial that failed, naming its planner, map and seed and saying why.
std::vector<std::string> failedTrials(const SweepOptions &options, const std::vector<SweepMap> &maps,
                                      const std::vector<Trial> &trials);
/// Throws std::runtime_error naming the first trial that failed, if any did.
void checkTrials(const SweepOptions &options, const std::vector<SweepMap> &maps, const std::vector<Trial> &trials);

/// Asks for the reference route of every trial's start and computes them on `jobs` threads; a `stop` that is set
/// ends the computation early (TrialReferences::compute). runSweep() passes SweepProgress::stop, so that a signal's
/// handler that sets it stops a sweep while its references are computed too.
void computeReferences(const std::vector<SweepMap> &maps, const std::vector<Trial> &trials, unsigned int jobs,
                       TrialReferences &references, const std::atomic<bool> *stop = nullptr);

/// A sweep that ran: its maps and its record, ready for experimentFor() (SweepLog.hpp).
struct Sweep
{
    SweepMaps maps;          ///< the maps that loaded, and why the others did not
    SweepRecord record;      ///< the planners' parameters, the trials with their results, the reference routes
    std::size_t resumed{0};  ///< trials whose results came from the journal (SweepOptions::resume)
};

/// Runs a whole sweep as nbv_benchmark does, in this order: loads the maps (loadSweepMaps, `on_skip` told of each map
/// skipped), checks the planners, lists this shard's trials, opens the journal (when options.journal: with
/// options.resume, the trials it holds take their results from it), computes their reference routes (when
/// options.reference) and runs the others (runTrials, with `progress` and `watch`, each recorded in the journal as
/// it finishes). A trial that fails keeps its reason (Trial::error, failedTrials()) and the others their results:
/// the logs hold those, and a resumed sweep runs the failed again. Throws what the first failing step before the
/// trials throws, naming the map or planner. The journal stays: remove it (removeJournal) once the logs of a sweep
/// without failures are written.
Sweep runSweep(const SweepOptions &options, const std::string &command_line, SweepProgress &progress,
               const std::function<void()> &watch = {},
               const std::function<void(const std::string &reason)> &on_skip = {});

/// Removes the sweep's journal (options.journal), if there is one: for after its logs are written.
void removeJournal(const SweepOptions &options);

/// The trials of one planner on one map that ran (a stopped sweep leaves some without a result).
std::vector<const Trial *> trialsOf(const std::vector<Trial> &trials, std::size_t map, std::size_t planner);

}  // namespace nbv
