#pragma once

#include <string>
#include <vector>

#include "nbv/map/OccupancyMap.hpp"
#include "nbv/report/Image.hpp"
#include "nbv/sim/Episode.hpp"
#include "nbv/sim/ReferenceRoute.hpp"
#include "nbv/sim/World.hpp"

namespace nbv
{
/// The final map of an episode in the style of the paper's Fig. 3: unknown grey, free white, occupied black, the
/// driven path blue (a team's robots each in its own colour), the next-best-view goals red, the start green and the
/// final position yellow, with a legend and a scale bar.
Image renderEpisodeMap(const OccupancyMap &map, const EpisodeResult &result, const std::string &title);

/// A reference route over the ground truth in the same style: free white, walls black, the route blue, its viewpoints
/// red, the start green and the last viewpoint yellow.
Image renderReferenceRoute(const World &world, const ReferenceRoute &route, const std::string &title);

/// Explored area over simulated time, with the coverage thresholds as dashed lines.
Image renderCoveragePlot(const EpisodeResult &result, const std::string &title);

}  // namespace nbv
