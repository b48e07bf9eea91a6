#include "nbv/session/TrialReferences.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace nbv
{
namespace
{
std::string value(const ReferenceRoute &route, double number)
{
    if (!route.reached || !std::isfinite(number))
        return "nan";
    std::ostringstream out;
    out.precision(10);
    out << number;
    return out.str();
}

}  // namespace

void TrialReferences::add(std::size_t map, const World &world, const EpisodeConfig &config)
{
    jobs_.emplace(Key{map, config.start.x_m, config.start.y_m, config.start.yaw_rad},
                  Job{&world, config, ReferenceRoutes{}});
}

void TrialReferences::compute(unsigned int jobs, const std::atomic<bool> *stop)
{
    std::vector<Job *> pending;
    for (auto &entry : jobs_)
        pending.push_back(&entry.second);
    std::atomic<std::size_t> next{0};
    std::vector<std::string> errors(pending.size());
    const auto stopped = [stop] { return stop != nullptr && *stop; };
    const auto work = [&]
    {
        for (std::size_t j = next++; j < pending.size() && !stopped(); j = next++)
        {
            try
            {
                Job &job = *pending[j];
                job.routes = computeReferenceRoutes(*job.world, job.config.start, referenceRouteConfigFor(job.config));
            }
            catch (const std::exception &error)
            {
                errors[j] = error.what();
            }
        }
    };
    std::vector<std::thread> workers;
    for (unsigned int w = 0; w < std::max(1u, std::min<unsigned int>(jobs, pending.size())); ++w)
        workers.emplace_back(work);
    for (std::thread &worker : workers)
        worker.join();
    for (const std::string &error : errors)
        if (!error.empty())
            throw std::runtime_error("reference route: " + error);
    computed_ = !stopped();
}

const ReferenceRoutes &TrialReferences::of(std::size_t map, const Pose2 &start) const
{
    return jobs_.at(Key{map, start.x_m, start.y_m, start.yaw_rad}).routes;
}

std::vector<const ReferenceRoutes *> TrialReferences::ofMap(std::size_t map) const
{
    std::vector<const ReferenceRoutes *> routes;
    for (const auto &[key, job] : jobs_)
        if (std::get<0>(key) == map)
            routes.push_back(&job.routes);
    return routes;
}

std::vector<LogColumn> referenceColumns()
{
    return {{"reference path length to 90pct", "REAL"},
            {"reference time to 90pct", "REAL"},
            {"reference path length to 99pct", "REAL"},
            {"reference time to 99pct", "REAL"}};
}

std::vector<std::string> referenceValues(const ReferenceRoutes &routes)
{
    std::vector<std::string> values;
    for (const ReferenceRoute &route : routes.routes)
    {
        values.push_back(value(route, route.path_length_to_share_m));
        values.push_back(value(route, route.time_to_share_s));
    }
    return values;
}

bool firstReaching(const EpisodeResult &result, double coverage, double &time_s, double &path_length_m)
{
    // A threshold at that share was timed exactly when it was crossed: the same figures the log's threshold columns
    // give, and scripts/report.py with them.
    const double area_m2 = coverage * result.observable_area_m2;
    for (const ThresholdResult &threshold : result.thresholds)
        if (std::abs(threshold.area_m2 - area_m2) <= 1e-6 * std::max(1.0, area_m2))
        {
            time_s = threshold.time_s;
            path_length_m = threshold.path_length_m;
            return threshold.reached;
        }
    // Else between the samples (a simulated second apart) before and at the crossing, as report.py interpolates.
    const CoverageSample *before = nullptr;
    for (const CoverageSample &sample : result.coverage_log)
    {
        if (sample.coverage >= coverage)
        {
            const double share = before == nullptr || sample.coverage <= before->coverage
                                     ? 1.0
                                     : (coverage - before->coverage) / (sample.coverage - before->coverage);
            const CoverageSample &from = before == nullptr ? sample : *before;
            time_s = from.time_s + share * (sample.time_s - from.time_s);
            path_length_m = from.path_length_m + share * (sample.path_length_m - from.path_length_m);
            return true;
        }
        before = &sample;
    }
    return false;
}

}  // namespace nbv
