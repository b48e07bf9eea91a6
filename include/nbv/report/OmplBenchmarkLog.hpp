#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace nbv
{
/// One typed column of an OMPL benchmark log: a name (spaces allowed) and an SQL type (REAL, INTEGER, BOOLEAN,
/// VARCHAR(n), ...); ompl_benchmark_statistics turns it into a column of its SQLite tables.
struct LogColumn
{
    std::string name;  ///< as ompl_benchmark_statistics should show it
    std::string type;  ///< its SQL type
};

/// One planner block: its name, its settings (free-form "name = value" lines), the per-run properties, and
/// optionally the per-run progress series (the first progress column must be "time REAL").
struct LogPlanner
{
    std::string name;                    ///< the planner's name
    std::vector<std::string> settings;   ///< "name = value" lines
    std::vector<LogColumn> run_columns;  ///< the per-run properties
    /// One row per run, one value per run column; "nan" for a missing value.
    std::vector<std::vector<std::string>> runs;
    std::vector<LogColumn> progress_columns;  ///< the per-sample properties, "time REAL" first (none: no progress)
    /// Per run, a series of samples, one value per progress column.
    std::vector<std::vector<std::vector<std::string>>> progress;
};

/// One experiment of an OMPL benchmark log, in the grammar ompl::tools::Benchmark writes and
/// ompl_benchmark_statistics reads.
struct LogExperiment
{
    std::string name;  ///< the experiment's name, without spaces
    /// Experiment property names become column names with their spaces dropped: use one_word_names.
    std::vector<std::pair<LogColumn, std::string>> properties;
    std::string hostname;              ///< the machine it ran on
    std::string date;                  ///< when it ran
    std::string setup;                 ///< how it ran (the command line)
    std::string cpu_info;              ///< the processor
    std::string seed;                  ///< the random seed
    double time_limit_s{0.0};          ///< the time limit of one run (s)
    double memory_limit_mb{0.0};       ///< the memory limit of one run (MB)
    int run_count{0};                  ///< runs per planner
    double total_time_s{0.0};          ///< wall time of the whole experiment (s)
    std::vector<LogPlanner> planners;  ///< one block per planner
};

/// Writes the experiment; throws std::invalid_argument naming what would break the grammar (a name with spaces, a
/// row whose length does not match its columns, a value holding the separators "; " or ",").
void writeOmplBenchmarkLog(std::ostream &out, const LogExperiment &experiment);

/// Throws std::invalid_argument naming `what` when `text` is empty or holds white space: the log's experiment and
/// host names are one word.
void requireLogWord(const std::string &what, const std::string &text);
/// Throws std::invalid_argument when `value` holds ';', ',' or a line break, which the log's format cannot carry.
void requireLogValue(const std::string &value);

}  // namespace nbv
