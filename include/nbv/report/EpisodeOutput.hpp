#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "nbv/sim/Episode.hpp"

namespace nbv
{
/// What identifies an episode in its outputs.
struct EpisodeInfo
{
    std::string map;             ///< the map file
    std::string planner;         ///< the planner's registry name
    unsigned seed{1};            ///< the episode's seed
    double time_limit_s{900.0};  ///< simulated seconds
    /// Planner parameters as the planner reports them.
    std::map<std::string, std::string> parameters;
    /// Whether sensing and motion were exact (EpisodeConfig::exact).
    bool exact{false};
    /// The sensing and motion errors in effect, by name (nbv::sensingSettings).
    std::vector<std::pair<std::string, double>> sensing;
    /// Decisions on the move at this period (EpisodeConfig::replan_period_s); 0: at the goal only.
    double replan_period_s{0.0};
    /// The robot's localization (EpisodeConfig::localization).
    LocalizationMode localization{LocalizationMode::Exact};
    /// How a team shared the work (EpisodeConfig::coordination; said only for a team).
    TeamCoordination coordination{TeamCoordination::ReduceUtility};
    /// How far a team's robots talked (EpisodeConfig::comm_range_m); 0: one shared map.
    double comm_range_m{0.0};
};

/// `coverage.csv`: one row per recorded sample (simulated time, explored m^2, coverage, path length, computation).
void writeCoverageCsv(const std::string &path, const EpisodeResult &result);
/// The text of `summary.json` (writeSummaryJson), for a host that keeps it in memory.
std::string summaryJson(const EpisodeInfo &info, const EpisodeResult &result);
/// `summary.json`: the episode's totals and, per threshold, the metrics at the moment it was first reached
/// (null where it was not reached).
void writeSummaryJson(const std::string &path, const EpisodeInfo &info, const EpisodeResult &result);
/// Writes map.png, coverage.png, coverage.csv, map.bt and summary.json into `directory`, creating it if needed. Each
/// file is written whole or not at all; summary.json seals the set: an older one is removed before the others are
/// written and the new one written last, so a summary.json lies beside files of its own run only. Throws
/// std::runtime_error naming the file that cannot be written.
void writeEpisodeOutputs(const std::string &directory, const EpisodeInfo &info, const OccupancyMap &map,
                         const EpisodeResult &result);

}  // namespace nbv
