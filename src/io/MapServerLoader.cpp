#include "nbv/io/MapServerLoader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "GreyImage.hpp"
#include "LoaderSupport.hpp"
#include "MapDefaultsParsing.hpp"

namespace nbv
{
namespace
{
using loader::fail;

/// The keys ROS map_server and Nav2's map_io read from a map's YAML.
constexpr std::array<const char *, 7> kMapServerKeys{"image",           "resolution",  "origin", "negate",
                                                     "occupied_thresh", "free_thresh", "mode"};

/// A key that neither map_server nor nbv_explore reads is ignored by both, as map_server and Nav2 ignore it, but not
/// silently: a misspelt `ocupied_thresh` would otherwise leave the default threshold in force unnoticed.
void warnOfUnknownKeys(const loader::YamlFile &file)
{
    for (const std::string &key : file.keys())
        if (std::find(kMapServerKeys.begin(), kMapServerKeys.end(), key) == kMapServerKeys.end() &&
            !loader::isMapDefaultsKey(key))
            std::cerr << "warning: " << file.path() << ": key '" << key
                      << "' is neither a map_server key nor an exploration default; it is ignored (as map_server and "
                         "Nav2 ignore it)\n";
}

enum class Mode
{
    Trinary,
    Scale,
    Raw
};

struct MapServerSettings
{
    std::string image_path;
    double resolution_m{0.05};
    Pose2 origin;
    Mode mode{Mode::Trinary};
    bool negate{false};
    double free_threshold{0.196};
    double occupied_threshold{0.65};
};

Mode parseMode(const loader::YamlFile &file)
{
    const std::string mode = file.has("mode") ? file.text("mode") : "trinary";
    if (mode == "trinary")
        return Mode::Trinary;
    if (mode == "scale")
        return Mode::Scale;
    if (mode == "raw")
        return Mode::Raw;
    fail(file.path(), "map mode '" + mode + "' is not one of trinary, scale, raw");
}

/// The threshold `key`, or `fallback` with a warning: ROS map_server and Nav2 refuse a map without it, and a
/// misspelt key (warned of on its own) leaves it missing.
double thresholdOrDefault(const loader::YamlFile &file, const char *key, double fallback)
{
    if (const std::optional<double> value = file.optionalNumber(key))
        return *value;
    std::cerr << "warning: " << file.path() << ": no '" << key
              << "' (ROS map_server and Nav2 refuse a map without it); " << fallback << " is used\n";
    return fallback;
}

MapServerSettings readSettings(const loader::YamlFile &file)
{
    MapServerSettings settings;
    settings.resolution_m = file.number("resolution");
    if (settings.resolution_m <= 0.0)
        fail(file.path(), "'resolution' must be positive, got " + file.text("resolution"));
    const std::vector<double> origin = file.numbers("origin");
    if (origin.size() != 3)
        fail(file.path(), "'origin' must be [x, y, yaw]");
    settings.origin = Pose2{origin[0], origin[1], origin[2]};
    settings.mode = parseMode(file);
    settings.negate = file.has("negate") && file.flag("negate");
    settings.free_threshold = thresholdOrDefault(file, "free_thresh", settings.free_threshold);
    settings.occupied_threshold = thresholdOrDefault(file, "occupied_thresh", settings.occupied_threshold);
    if (!(0.0 <= settings.free_threshold && settings.free_threshold <= settings.occupied_threshold &&
          settings.occupied_threshold <= 1.0))
        fail(file.path(), "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
    settings.image_path = loader::resolveRelative(file.path(), file.text("image"));
    return settings;
}

/// map_server's reading of one pixel, reduced to what ground truth needs: free or not.
bool isFreePixel(int sample, int max_value, const MapServerSettings &settings)
{
    const int level = settings.negate ? max_value - sample : sample;
    if (settings.mode == Mode::Raw)
        return level <= 100 && level / 100.0 < settings.free_threshold;
    const double occupancy = static_cast<double>(max_value - level) / max_value;
    return occupancy < settings.free_threshold;
}

/// Ground truth for an unrotated origin: one cell per pixel.
World axisAlignedWorld(const loader::GreyImage &image, const MapServerSettings &settings)
{
    const GridGeometry geometry(settings.origin.position(), settings.resolution_m, image.width, image.height);
    std::vector<std::uint8_t> walls(geometry.cellCount(), 1);
    for (int row = 0; row < image.height; ++row)
        for (int column = 0; column < image.width; ++column)
        {
            const Index cell(column, image.height - 1 - row);  // image row 0 is the top of the map
            walls[geometry.linear(cell)] = isFreePixel(image.at(column, row), image.max_value, settings) ? 0 : 1;
        }
    return World(geometry, std::move(walls));
}

/// Ground truth for a rotated origin: the image resampled (nearest pixel) onto a grid along the world's axes that
/// covers it; cells outside the image are walls.
World rotatedWorld(const std::string &yaml_path, const loader::GreyImage &image, const MapServerSettings &settings)
{
    const double c = std::cos(settings.origin.yaw_rad), s = std::sin(settings.origin.yaw_rad);
    const Position origin = settings.origin.position();
    const Position size(image.width * settings.resolution_m, image.height * settings.resolution_m);
    Position min_corner = origin, max_corner = origin;
    for (const Position &corner : {Position(size.x(), 0.0), Position(0.0, size.y()), size})
    {
        const Position world(origin.x() + c * corner.x() - s * corner.y(),
                             origin.y() + s * corner.x() + c * corner.y());
        min_corner = min_corner.cwiseMin(world);
        max_corner = max_corner.cwiseMax(world);
    }
    // Shrink by a thousandth of a cell so that a yaw written to six decimals (pi / 2 = 1.570796) does not add a row
    // of cells to a right-angle turn.
    const Position hair = Position::Constant(1e-3 * settings.resolution_m);
    const GridGeometry geometry = GridGeometry::covering(min_corner + hair, max_corner - hair, settings.resolution_m);
    // Turned 45 degrees, an image under the cap covers up to twice its cells.
    loader::requireWorldCells(yaml_path, geometry.width(), geometry.height(), "the rotated image's grid");
    std::vector<std::uint8_t> walls(geometry.cellCount(), 1);
    for (std::size_t i = 0; i < walls.size(); ++i)
    {
        const Position offset = geometry.centerOf(geometry.indexOfLinear(i)) - origin;
        const Position local(c * offset.x() + s * offset.y(), -s * offset.x() + c * offset.y());
        const int column = static_cast<int>(std::floor(local.x() / settings.resolution_m));
        const int row_from_bottom = static_cast<int>(std::floor(local.y() / settings.resolution_m));
        if (column < 0 || row_from_bottom < 0 || column >= image.width || row_from_bottom >= image.height)
            continue;
        walls[i] = isFreePixel(image.at(column, image.height - 1 - row_from_bottom), image.max_value, settings) ? 0 : 1;
    }
    return World(geometry, std::move(walls));
}

}  // namespace

WorldFile loadMapServerWorld(const std::string &yaml_path)
{
    const loader::YamlFile file(yaml_path);
    warnOfUnknownKeys(file);
    const MapServerSettings settings = readSettings(file);
    loader::GreyImage image;
    try
    {
        image = loader::readGreyImage(settings.image_path);
    }
    catch (const std::runtime_error &error)
    {
        fail(yaml_path, std::string("its image: ") + error.what());
    }
    World world;
    try
    {
        world = settings.origin.yaw_rad == 0.0 ? axisAlignedWorld(image, settings)
                                               : rotatedWorld(yaml_path, image, settings);
    }
    catch (const std::invalid_argument &error)
    {
        // GridGeometry's checks: an origin far beyond the resolution's reach (1e308 m, or 1e300 m at 1e-300 m per
        // cell) has no finite grid; say which keys did it rather than fail later with "no room to start".
        fail(yaml_path, "'origin' and 'resolution' give no usable grid: " + std::string(error.what()));
    }
    return WorldFile{yaml_path, std::move(world), loader::parseMapDefaults(file)};
}

}  // namespace nbv
