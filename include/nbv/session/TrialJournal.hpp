#pragma once
// The journal of a sweep: every finished trial is appended to it at once, so that a sweep stopped at any moment (a
// signal, a kill, a cluster's time limit) can go on from where it stopped (nbv_benchmark --resume) and end with the
// logs an uninterrupted sweep writes.

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "nbv/session/TrialSweep.hpp"

namespace nbv
{
/// What identifies a sweep's trials and their results: its maps, planners and their parameters, trials, seeds,
/// shard and episode settings, as one line of text. A journal holds the trials of one sweep only.
std::string sweepFingerprint(const SweepOptions &options);

/// A trial's result as the journal keeps it, and back. The journal keeps what the logs and the tables need: every
/// figure, the thresholds and the coverage log exactly (doubles round-trip), and of the trajectory only the start.
std::string journalLineOf(std::size_t map_position, const std::string &planner, unsigned int seed,
                          const EpisodeResult &result);

/// One line per finished trial, after a first line naming the sweep. Each line is written whole, flushed and synced
/// to the disk before record() returns; a line a kill cut short is dropped when the journal is read again. Safe to
/// call record() from several threads.
class TrialJournal
{
public:
    /// Opens the journal at `path` for the sweep `fingerprint`. A journal already there is read when `resume` (its
    /// complete lines; it must be of the same sweep) and refused otherwise; without one, a new journal is started.
    /// Throws std::runtime_error naming the file and the reason (another sweep's journal, one there without
    /// `resume`, a file that cannot be read or written).
    TrialJournal(std::string path, const std::string &fingerprint, bool resume);
    ~TrialJournal();
    TrialJournal(const TrialJournal &) = delete;
    TrialJournal &operator=(const TrialJournal &) = delete;

    /// The result recorded for a trial, if one was.
    const EpisodeResult *find(std::size_t map_position, const std::string &planner, unsigned int seed) const;
    /// The number of results read from an earlier run.
    std::size_t resumedCount() const { return entries_.size(); }
    /// Appends a finished trial's result. Throws std::runtime_error naming the file when it cannot be written.
    void record(std::size_t map_position, const std::string &planner, unsigned int seed, const EpisodeResult &result);
    /// Where it is.
    const std::string &path() const { return path_; }

private:
    struct Entry
    {
        std::size_t map_position;
        std::string planner;
        unsigned int seed;
        EpisodeResult result;
    };
    void readExisting(const std::string &fingerprint);
    void append(const std::string &line);

    std::string path_;
    std::vector<Entry> entries_;
    std::mutex mutex_;
    int fd_{-1};
};

}  // namespace nbv
