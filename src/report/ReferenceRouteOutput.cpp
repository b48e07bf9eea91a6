#include "nbv/report/ReferenceRouteOutput.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "nbv/common/AtomicFile.hpp"
#include "nbv/report/MapRenderer.hpp"

namespace nbv
{
std::string referenceRoutesJson(const std::string &map_path, const Pose2 &start, const ReferenceRoutes &reference,
                                double computation_s)
{
    std::ostringstream out;
    out.precision(10);
    out << "{\"map\": \"" << map_path << "\", \"start\": [" << start.x_m << ", " << start.y_m << ", " << start.yaw_rad
        << "], \"observable_area_m2\": " << reference.observable_area_m2 << ", \"computation_s\": " << computation_s
        << ", \"routes\": [";
    for (std::size_t r = 0; r < reference.routes.size(); ++r)
    {
        const ReferenceRoute &route = reference.routes[r];
        out << (r ? ", " : "") << "{\"share\": " << route.share
            << ", \"reached\": " << (route.reached ? "true" : "false") << ", \"seen_share\": " << route.seen_share
            << ", \"time_to_share_s\": " << route.time_to_share_s
            << ", \"path_length_to_share_m\": " << route.path_length_to_share_m
            << ", \"path_length_m\": " << route.path_length_m << ", \"time_s\": " << route.time()
            << ", \"drive_time_s\": " << route.drive_time_s << ", \"turn_time_s\": " << route.turn_time_s
            << ", \"viewpoints\": [";
        for (std::size_t v = 0; v < route.viewpoints.size(); ++v)
            out << (v ? ", " : "") << "[" << route.viewpoints[v].x() << ", " << route.viewpoints[v].y() << "]";
        out << "], \"path\": [";
        for (std::size_t p = 0; p < route.path.size(); ++p)
            out << (p ? ", " : "") << "[" << route.path[p].x() << ", " << route.path[p].y() << "]";
        out << "], \"looks_around\": " << (route.looks_around ? "true" : "false")
            << ", \"next_best_view\": " << (route.next_best_view ? "true" : "false") << "}";
    }
    out << "]}";
    return out.str();
}

void writeReferenceRouteOutputs(const std::string &out_dir, const World &world, const std::string &name,
                                const std::string &json, const ReferenceRoutes &reference)
{
    writeFileAtomically(out_dir + "/reference.json", json + "\n");
    for (const ReferenceRoute &route : reference.routes)
    {
        char title[160];
        std::snprintf(title, sizeof title, "%s: reference route to %g %%: seen after %.1f m, %.0f s (%zu viewpoints)",
                      name.c_str(), route.share * 100.0, route.path_length_to_share_m, route.time_to_share_s,
                      route.viewpoints.size());
        char file_name[64];
        std::snprintf(file_name, sizeof file_name, "/route_%g.png", route.share * 100.0);
        renderReferenceRoute(world, route, title).writePng(out_dir + file_name);
    }
}

}  // namespace nbv
