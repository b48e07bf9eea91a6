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
    std::string name;
    std::string type;
};

/// One planner block: its name, its settings (free-form "name = value" lines), the per-run properties, and
/// optionally the per-run progress series (the first progress column must be "time REAL").
struct LogPlanner
{
    std::string name;
    std::vector<std::string> settings;
    std::vector<LogColumn> run_columns;
    /// One row per run, one value per run column; "nan" for a missing value.
    std::vector<std::vector<std::string>> runs;
    std::vector<LogColumn> progress_columns;
    /// Per run, a series of samples, one value per progress column.
    std::vector<std::vector<std::vector<std::string>>> progress;
};

/// One experiment of an OMPL benchmark log, in the grammar ompl::tools::Benchmark writes and
/// ompl_benchmark_statistics reads.
struct LogExperiment
{
    std::string name;  // no spaces
    /// Experiment property names become column names with their spaces dropped: use one_word_names.
    std::vector<std::pair<LogColumn, std::string>> properties;
    std::string hostname;
    std::string date;
    std::string setup;
    std::string cpu_info;
    std::string seed;
    double time_limit_s{0.0};
    double memory_limit_mb{0.0};
    int run_count{0};
    double total_time_s{0.0};
    std::vector<LogPlanner> planners;
};

/// Writes the experiment; throws std::invalid_argument naming what would break the grammar (a name with spaces, a
/// row whose length does not match its columns, a value holding the separators "; " or ",").
void writeOmplBenchmarkLog(std::ostream &out, const LogExperiment &experiment);

}  // namespace nbv
