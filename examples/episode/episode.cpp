// One exploration episode, built as nbv_explore builds it (the map's sidecar, the planner by name through the OMPL
// adapter): the bundled maze and nearest_frontier unless told otherwise, 120 simulated seconds.
//   episode [MAP] [PLANNER]
#include <cstdio>
#include <exception>

#include "nbv/session/BundledMaps.hpp"
#include "nbv/session/ExplorationSession.hpp"

int main(int argc, char **argv)
{
    try
    {
        nbv::EpisodeSpec spec;
        spec.map_path = argc > 1 ? argv[1] : nbv::defaultMapPath();  // the installed maze
        spec.planner = argc > 2 ? argv[2] : "nearest_frontier";
        spec.seed = 3;
        spec.episode.time_limit_s = 120.0;  // over the sidecar's 900 s
        nbv::ExplorationSession session(spec);
        const nbv::EpisodeResult result = session.run();
        std::printf("%s on %s: %s after %.0f s, explored %.1f of %.1f m^2, path %.1f m, %d decisions\n",
                    spec.planner.c_str(), spec.map_path.c_str(), nbv::toString(result.outcome), result.simulated_time_s,
                    result.explored_area_m2, result.observable_area_m2, result.path_length_m, result.decisions);
        for (const nbv::ThresholdResult &threshold : result.thresholds)
            std::printf("  %s: %s\n", threshold.label.c_str(), threshold.reached ? "reached" : "not reached");
        return result.outcome == nbv::EpisodeOutcome::Collision ? 2 : 0;
    }
    catch (const std::exception &error)
    {
        std::fprintf(stderr, "episode: %s\n", error.what());
        return 1;
    }
}
