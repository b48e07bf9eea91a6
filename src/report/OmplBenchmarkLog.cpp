#include "nbv/report/OmplBenchmarkLog.hpp"

#include "nbv/Version.hpp"

#include <stdexcept>

namespace nbv
{
namespace
{
void requireRow(const std::vector<std::string> &row, std::size_t columns, const std::string &what)
{
    if (row.size() != columns)
        throw std::invalid_argument(what + " has " + std::to_string(row.size()) + " values for " +
                                    std::to_string(columns) + " columns");
    for (const std::string &value : row)
        requireLogValue(value);
}

void writeColumns(std::ostream &out, const std::vector<LogColumn> &columns)
{
    for (const LogColumn &column : columns)
        out << column.name << ' ' << column.type << '\n';
}

void writePlanner(std::ostream &out, const LogPlanner &planner)
{
    out << planner.name << '\n';
    out << planner.settings.size() << " common properties\n";
    for (const std::string &setting : planner.settings)
        out << setting << '\n';
    out << planner.run_columns.size() << " properties for each run\n";
    writeColumns(out, planner.run_columns);
    out << planner.runs.size() << " runs\n";
    for (const auto &run : planner.runs)
    {
        requireRow(run, planner.run_columns.size(), "a run of " + planner.name);
        for (const std::string &value : run)
            out << value << "; ";
        out << '\n';
    }
    if (!planner.progress_columns.empty())
    {
        if (planner.progress_columns.front().name != "time")
            throw std::invalid_argument("the first progress column of " + planner.name + " must be time");
        out << planner.progress_columns.size() << " progress properties for each run\n";
        writeColumns(out, planner.progress_columns);
        out << planner.progress.size() << " runs\n";
        for (const auto &series : planner.progress)
        {
            for (const auto &sample : series)
            {
                requireRow(sample, planner.progress_columns.size(), "a progress sample of " + planner.name);
                for (const std::string &value : sample)
                    out << value << ',';
                out << ';';
            }
            out << '\n';
        }
    }
    out << ".\n";
}

}  // namespace

void requireLogWord(const std::string &what, const std::string &text)
{
    if (text.empty() || text.find_first_of(" \t\n") != std::string::npos)
        throw std::invalid_argument(what + " '" + text + "' must be one word for the OMPL benchmark log");
}

void requireLogValue(const std::string &value)
{
    if (value.find(';') != std::string::npos || value.find(',') != std::string::npos ||
        value.find('\n') != std::string::npos)
        throw std::invalid_argument("benchmark value '" + value + "' must not contain ';', ',' or a line break");
}

void writeOmplBenchmarkLog(std::ostream &out, const LogExperiment &experiment)
{
    requireLogWord("experiment name", experiment.name);
    requireLogWord("host name", experiment.hostname);
    out << "nbv_explore version " << kVersion << "\n";
    out << "Experiment " << experiment.name << '\n';
    out << experiment.properties.size() << " experiment properties\n";
    for (const auto &[column, value] : experiment.properties)
    {
        requireLogValue(value);
        out << column.name << ' ' << column.type << " = " << value << '\n';
    }
    out << "Running on " << experiment.hostname << '\n';
    out << "Starting at " << experiment.date << '\n';
    out << "<<<|\n"
        << experiment.setup << (experiment.setup.empty() || experiment.setup.back() == '\n' ? "" : "\n") << "|>>>\n";
    out << "<<<|\n"
        << experiment.cpu_info << (experiment.cpu_info.empty() || experiment.cpu_info.back() == '\n' ? "" : "\n")
        << "|>>>\n";
    out << experiment.seed << " is the random seed\n";
    out << experiment.time_limit_s << " seconds per run\n";
    out << experiment.memory_limit_mb << " MB per run\n";
    out << experiment.run_count << " runs per planner\n";
    out << experiment.total_time_s << " seconds spent to collect the data\n";
    out << "0 enum types\n";
    out << experiment.planners.size() << " planners\n";
    for (const LogPlanner &planner : experiment.planners)
        writePlanner(out, planner);
}

}  // namespace nbv
