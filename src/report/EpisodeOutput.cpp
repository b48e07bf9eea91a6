#include "nbv/report/EpisodeOutput.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "nbv/report/MapRenderer.hpp"

namespace nbv
{
namespace
{
std::ofstream openForWriting(const std::string &path)
{
    std::ofstream file(path);
    if (!file)
        throw std::runtime_error("cannot write '" + path + "': cannot open the file for writing");
    file << std::setprecision(10);
    return file;
}

std::string jsonString(const std::string &text)
{
    std::ostringstream out;
    out << '"';
    for (char c : text)
    {
        if (c == '"' || c == '\\')
            out << '\\' << c;
        else if (static_cast<unsigned char>(c) < 0x20)
            out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c) << std::dec;
        else
            out << c;
    }
    out << '"';
    return out.str();
}

std::string jsonNumber(double value)
{
    if (!std::isfinite(value))
        return "null";
    std::ostringstream out;
    out << std::setprecision(10) << value;
    return out.str();
}

std::string jsonNumberIf(bool present, double value)
{
    return present ? jsonNumber(value) : "null";
}

}  // namespace

void writeCoverageCsv(const std::string &path, const EpisodeResult &result)
{
    std::ofstream file = openForWriting(path);
    file << "time_s,explored_m2,coverage,path_length_m,computation_s\n";
    for (const CoverageSample &sample : result.coverage_log)
        file << sample.time_s << ',' << sample.explored_m2 << ',' << sample.coverage << ',' << sample.path_length_m
             << ',' << sample.computation_s << '\n';
    if (!file)
        throw std::runtime_error("cannot write '" + path + "'");
}

void writeSummaryJson(const std::string &path, const EpisodeInfo &info, const EpisodeResult &result)
{
    std::ofstream file = openForWriting(path);
    file << "{\n";
    file << "  \"map\": " << jsonString(info.map) << ",\n";
    file << "  \"planner\": " << jsonString(info.planner) << ",\n";
    file << "  \"seed\": " << info.seed << ",\n";
    file << "  \"time_limit_s\": " << jsonNumber(info.time_limit_s) << ",\n";
    file << "  \"outcome\": " << jsonString(toString(result.outcome)) << ",\n";
    file << "  \"message\": " << jsonString(result.message) << ",\n";
    file << "  \"complete\": " << (result.outcome == EpisodeOutcome::ExplorationComplete ? "true" : "false") << ",\n";
    file << "  \"simulated_time_s\": " << jsonNumber(result.simulated_time_s) << ",\n";
    file << "  \"explored_area_m2\": " << jsonNumber(result.explored_area_m2) << ",\n";
    file << "  \"observable_area_m2\": " << jsonNumber(result.observable_area_m2) << ",\n";
    file << "  \"coverage\": " << jsonNumber(result.coverage) << ",\n";
    file << "  \"path_length_m\": " << jsonNumber(result.path_length_m) << ",\n";
    file << "  \"computation_s\": " << jsonNumber(result.computation_s) << ",\n";
    file << "  \"wall_time_s\": " << jsonNumber(result.wall_time_s) << ",\n";
    file << "  \"decisions\": " << result.decisions << ",\n";
    file << "  \"failed_goals\": " << result.failed_goals << ",\n";
    file << "  \"parameters\": {";
    std::size_t written = 0;
    for (const auto &[name, value] : info.parameters)
        file << (written++ ? ", " : "") << jsonString(name) << ": " << jsonString(value);
    file << "},\n";
    file << "  \"thresholds\": [";
    for (std::size_t i = 0; i < result.thresholds.size(); ++i)
    {
        const ThresholdResult &t = result.thresholds[i];
        file << (i ? "," : "") << "\n    {\"area_m2\": " << jsonNumber(t.area_m2)
             << ", \"reached\": " << (t.reached ? "true" : "false")
             << ", \"time_s\": " << jsonNumberIf(t.reached, t.time_s)
             << ", \"path_length_m\": " << jsonNumberIf(t.reached, t.path_length_m)
             << ", \"computation_s\": " << jsonNumberIf(t.reached, t.computation_s)
             << ", \"avg_speed_mps\": " << jsonNumberIf(t.reached, t.averageSpeed()) << "}";
    }
    file << (result.thresholds.empty() ? "" : "\n  ") << "]\n}\n";
    if (!file)
        throw std::runtime_error("cannot write '" + path + "'");
}

void writeEpisodeOutputs(const std::string &directory, const EpisodeInfo &info, const OccupancyMap &map,
                         const EpisodeResult &result)
{
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
        throw std::runtime_error("cannot create output directory '" + directory + "': " + error.message());
    const std::string title =
        info.planner + " on " + std::filesystem::path(info.map).stem().string() + ", seed " + std::to_string(info.seed);
    renderEpisodeMap(map, result, title).writePng(directory + "/map.png");
    renderCoveragePlot(result, title).writePng(directory + "/coverage.png");
    writeCoverageCsv(directory + "/coverage.csv", result);
    map.save(directory + "/map.bt");
    writeSummaryJson(directory + "/summary.json", info, result);
}

}  // namespace nbv
