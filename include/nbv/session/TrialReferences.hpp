#pragma once

#include <atomic>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "nbv/report/OmplBenchmarkLog.hpp"
#include "nbv/sim/Episode.hpp"
#include "nbv/sim/ReferenceRoute.hpp"

namespace nbv
{
/// The full-knowledge reference routes of a sweep's trials (computeReferenceRoutes, to 90 % and 99 % of the
/// observable area), one per map and distinct start: a map with a start of its own needs one, a map whose starts are
/// drawn from the trials' seeds one per seed, shared by every planner.
class TrialReferences
{
public:
    /// Asks for the routes of an episode with `config` on map number `map`, over `world` (which must outlive this).
    void add(std::size_t map, const World &world, const EpisodeConfig &config);
    /// Computes every route asked for, on `jobs` threads. Throws the first error of any. When `stop` is given and set
    /// (by a signal, say) no further route is started, and the routes stay not computed.
    void compute(unsigned int jobs, const std::atomic<bool> *stop = nullptr);
    /// True once compute() ran to its end.
    bool computed() const { return computed_; }
    /// The routes of map number `map` from `start` (added and computed before).
    const ReferenceRoutes &of(std::size_t map, const Pose2 &start) const;
    /// Every computed set of routes of map number `map`.
    std::vector<const ReferenceRoutes *> ofMap(std::size_t map) const;

private:
    using Key = std::tuple<std::size_t, double, double, double>;
    struct Job
    {
        const World *world;
        EpisodeConfig config;
        ReferenceRoutes routes;
    };
    std::map<Key, Job> jobs_;
    bool computed_{false};
};

/// The run columns that carry a trial's reference: path length and time to 90 % and 99 % of the observable area.
std::vector<LogColumn> referenceColumns();
/// Their values for `routes` ("nan" for a share the routes do not reach).
std::vector<std::string> referenceValues(const ReferenceRoutes &routes);

/// When an episode first reached `coverage` of the observable area (time and path length): the threshold's exact
/// figures when one of the episode's thresholds is that share, else interpolated between the coverage log's samples
/// (as scripts/report.py does); false when it never did.
bool firstReaching(const EpisodeResult &result, double coverage, double &time_s, double &path_length_m);

}  // namespace nbv
