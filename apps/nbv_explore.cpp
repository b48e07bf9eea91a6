// nbv_explore: one exploration episode of a simulated robot, with its pictures and figures.

#include <ompl/util/Console.h>

#include <unistd.h>
#include <cstdio>
#include <exception>
#include <iostream>

#include "CommandLine.hpp"
#include "OptionParsing.hpp"
#include "nbv/common/OutputLock.hpp"
#include "nbv/report/EpisodeOutput.hpp"
#include "nbv/session/BundledMaps.hpp"
#include "nbv/session/ExplorationSession.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"

namespace
{
void listPlanners()
{
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
    {
        std::cout << entry.name << ": " << entry.description << "\n";
        for (const nbv_ompl::PlannerParameter &parameter : nbv_ompl::plannerParameters(entry.name))
            std::cout << "    " << parameter.name << " = " << parameter.default_value << "  (range " << parameter.range
                      << ")\n";
    }
}

void printProgress(const nbv::CoverageSample &sample, double time_limit_s, bool terminal)
{
    const bool every_minute = static_cast<long>(sample.time_s) % 60 == 0;
    if (!terminal && !every_minute)
        return;
    std::fprintf(stderr, "%s t = %4.0f / %.0f s   explored %6.1f m^2 (%5.1f %%)   path %6.1f m   planning %6.2f s%s",
                 terminal ? "\r" : "", sample.time_s, time_limit_s, sample.explored_m2, 100.0 * sample.coverage,
                 sample.path_length_m, sample.computation_s, terminal ? "" : "\n");
}

/// "120 m^2", or "90 % (363.2 m^2)" for a relative threshold.
std::string describe(const nbv::ThresholdResult &threshold)
{
    if (threshold.label.back() != '%')
        return threshold.label;
    char area[32];
    std::snprintf(area, sizeof area, " (%.1f m^2)", threshold.area_m2);
    return threshold.label + area;
}

int run(const nbv_apps::ExploreOptions &options)
{
    nbv_apps::requireWritableDirectory("--out", options.out_dir);
    nbv::ExplorationSession session(options);
    // Taken once the map and the planner are accepted: bad input is reported as such, whoever else writes there.
    const nbv::OutputLock lock(options.out_dir + "/.nbv_explore.lock",
                               "the episode outputs in '" + options.out_dir + "'");
    const nbv::EpisodeConfig &config = session.config();
    const bool terminal = isatty(STDERR_FILENO) != 0;
    const nbv::EpisodeResult result = session.run(
        [&](const nbv::CoverageSample &sample)
        {
            if (!options.quiet)
                printProgress(sample, config.time_limit_s, terminal);
        });
    if (!options.quiet && terminal)
        std::fprintf(stderr, "\n");
    nbv::writeEpisodeOutputs(options.out_dir, session.info(), session.map(), result);

    std::printf("%s on %s, seed %u, start (%.2f, %.2f, %.2f): %s after %.0f s simulated (%.2f s wall)\n",
                options.planner.c_str(), options.map_path.c_str(), options.seed, config.start.x_m, config.start.y_m,
                config.start.yaw_rad, nbv::toString(result.outcome), result.simulated_time_s, result.wall_time_s);
    std::printf(
        "  explored %.1f of %.1f m^2 (%.1f %%), path %.1f m, planning %.2f s over %d decisions, %d failed goals, "
        "%d retraces\n",
        result.explored_area_m2, result.observable_area_m2, 100.0 * result.coverage, result.path_length_m,
        result.computation_s, result.decisions, result.failed_goals, result.retraces);
    for (const nbv::ThresholdResult &threshold : result.thresholds)
    {
        if (threshold.reached)
            std::printf("  %s reached at %6.1f s, path %6.1f m, planning %5.2f s, %.2f m/s\n",
                        describe(threshold).c_str(), threshold.time_s, threshold.path_length_m, threshold.computation_s,
                        threshold.averageSpeed());
        else
            std::printf("  %s not reached\n", describe(threshold).c_str());
    }
    if (result.robots.size() > 1)
    {
        char sharing[64] = "one shared map";
        if (config.comm_range_m > 0.0)
            std::snprintf(sharing, sizeof sharing, "own maps merged within %g m", config.comm_range_m);
        std::printf("  team of %zu (%s, %s): overlap rate %.3f, coverage spread %.3f\n", result.robots.size(),
                    nbv::toString(config.coordination), sharing, result.overlap_rate, result.coverage_spread);
        for (std::size_t robot = 0; robot < result.robots.size(); ++robot)
        {
            const nbv::RobotResult &own = result.robots[robot];
            const nbv::Pose2 &start = own.record.trajectory.front();
            std::printf(
                "  robot %zu from (%.2f, %.2f): saw %.1f %%, knew %.1f %%, path %.1f m, %d decisions, %d failed "
                "goals, gave way %d time(s), %s\n",
                robot, start.x_m, start.y_m, 100.0 * own.coverage, 100.0 * own.map_coverage, own.record.path_length_m,
                own.record.decisions, own.record.failed_goals, own.record.yields, own.state.c_str());
        }
    }
    std::printf("  outputs in %s/\n", options.out_dir.c_str());
    if (result.outcome == nbv::EpisodeOutcome::Collision)
    {
        std::fprintf(stderr, "nbv_explore: episode failed: %s\n", result.message.c_str());
        return 2;
    }
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        const nbv_apps::ExploreOptions options = nbv_apps::parseExploreOptions(argc, argv, nbv::defaultMapPath());
        if (options.help)
        {
            std::cout << nbv_apps::exploreUsage(nbv::defaultMapPath());
            return 0;
        }
        if (options.list_planners)
        {
            listPlanners();
            return 0;
        }
        return run(options);
    }
    catch (const std::exception &error)
    {
        std::cerr << "nbv_explore: " << error.what() << "\n";
        return 1;
    }
}
