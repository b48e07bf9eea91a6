#pragma once

// What nbv_benchmark sweeps: the maps, loaded once, and the trials over them; and what the sweep records.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "BenchmarkOptions.hpp"
#include "BenchmarkReference.hpp"
#include "nbv/io/WorldLoader.hpp"
#include "nbv/sim/Episode.hpp"

namespace nbv_apps
{
/// One map of the sweep, loaded once for all its trials.
struct BenchmarkMap
{
    std::string path;
    nbv::WorldFile world;
    MapEpisodeSettings settings;
    /// The configuration with the base seed: its time limit, thresholds and laser go into the map's log.
    nbv::EpisodeConfig config;
};

/// One episode of the sweep and, once it ran, what it measured or why it failed.
struct Trial
{
    std::size_t map;
    std::size_t planner;
    unsigned int seed;
    std::optional<nbv::EpisodeResult> result;
    std::string error;
};

/// What the sweep as a whole puts into every map's log.
struct SweepRecord
{
    std::string command_line;
    std::vector<std::map<std::string, std::string>> parameter_values;  // per planner
    std::vector<Trial> trials;
    double total_s{0.0};
    TrialReferences references;
};

/// The trials of one planner on one map.
inline std::vector<const Trial *> trialsOf(const std::vector<Trial> &trials, std::size_t map, std::size_t planner)
{
    std::vector<const Trial *> selected;
    for (const Trial &trial : trials)
        if (trial.map == map && trial.planner == planner)
            selected.push_back(&trial);
    return selected;
}

}  // namespace nbv_apps
