#include "nbv/io/HouseExpoWorld.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "LoaderSupport.hpp"

namespace nbv
{
namespace
{
/// A length for messages, in as many digits as it needs: "1e-09", "0.05", "999" (to_string would print 0.000000).
std::string metres(double value_m)
{
    std::ostringstream text;
    text << std::setprecision(6) << value_m;
    return text.str();
}

using loader::fail;
using Json = nlohmann::json;

/// The member `key` of `object`, or nullptr when `object` is no object or lacks it.
const Json *member(const Json &object, const char *key)
{
    if (!object.is_object())
        return nullptr;
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

Position pointOf(const Json *value, const std::string &path, const std::string &what)
{
    if (value == nullptr || !value->is_array() || value->size() != 2 || !(*value)[0].is_number() ||
        !(*value)[1].is_number())
        fail(path, what + " must be a pair of numbers [x, y]");
    return {(*value)[0].get<double>(), (*value)[1].get<double>()};
}

std::vector<Position> outlineOf(const Json &document, const std::string &path)
{
    const Json *verts = member(document, "verts");
    if (verts == nullptr || !verts->is_array())
        fail(path, "missing 'verts', the list of outline vertices");
    if (verts->size() < 3)
        fail(path, "'verts' has " + std::to_string(verts->size()) + " vertices; a floor needs at least 3");
    std::vector<Position> outline;
    for (std::size_t i = 0; i < verts->size(); ++i)
        outline.push_back(pointOf(&(*verts)[i], path, "vertex " + std::to_string(i)));
    return outline;
}

/// The whole file as JSON. nlohmann's parser keeps its own stack, so deep nesting cannot exhaust ours, and it reads
/// numbers without the C locale.
Json readJson(const std::string &path)
{
    std::ifstream file = loader::openForReading(path);
    try
    {
        return Json::parse(file);
    }
    catch (const Json::exception &error)
    {
        fail(path, std::string("not valid JSON: ") + error.what());
    }
}

/// Fills the cells of one row whose centres lie inside the outline.
void fillRow(const std::vector<Position> &outline, const GridGeometry &grid, int row, std::vector<std::uint8_t> &walls)
{
    const double y = grid.centerOf(Index(0, row)).y();
    std::vector<double> crossings;
    for (std::size_t i = 0; i < outline.size(); ++i)
    {
        const Position &a = outline[i];
        const Position &b = outline[(i + 1) % outline.size()];
        if ((a.y() <= y) != (b.y() <= y))
            crossings.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2)
    {
        const double first = (crossings[k] - grid.origin().x()) / grid.resolution() - 0.5;
        const double last = (crossings[k + 1] - grid.origin().x()) / grid.resolution() - 0.5;
        for (int column = std::max(0, static_cast<int>(std::ceil(first)));
             column <= std::min(grid.width() - 1, static_cast<int>(std::floor(last))); ++column)
            walls[grid.linear(Index(column, row))] = 0;
    }
}

}  // namespace

World rasterisePolygon(const std::vector<Position> &outline_m, const Position &min_m, const Position &max_m,
                       double cell_size_m)
{
    if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
        throw std::invalid_argument("cell size must be a positive number of metres, got " + metres(cell_size_m));
    const Position border(cell_size_m, cell_size_m);
    const Position extent = (max_m - min_m) / cell_size_m;
    if (!(extent.x() > 0.0 && extent.y() > 0.0))
        throw std::invalid_argument("a box of " + metres(max_m.x() - min_m.x()) + " x " +
                                    metres(max_m.y() - min_m.y()) + " m is empty");
    // Before covering() and the allocation: 86 bytes of JSON may describe a square kilometre at 5 cm per cell.
    checkWorldCells(std::ceil(extent.x()) + 3.0, std::ceil(extent.y()) + 3.0,
                    "a box of " + metres(max_m.x() - min_m.x()) + " x " + metres(max_m.y() - min_m.y()) + " m at " +
                        metres(cell_size_m) + " m per cell");
    const GridGeometry grid = GridGeometry::covering(min_m - border, max_m + border, cell_size_m);
    std::vector<std::uint8_t> walls(grid.cellCount(), 1);
    for (int row = 0; row < grid.height(); ++row)
        fillRow(outline_m, grid, row, walls);
    return World(grid, std::move(walls));
}

WorldFile loadHouseExpoWorld(const std::string &path, double cell_size_m)
{
    if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
        throw std::invalid_argument("HouseExpo cell size must be a positive number of metres, got " +
                                    metres(cell_size_m));
    const Json document = readJson(path);
    const std::vector<Position> outline = outlineOf(document, path);
    const Json *bbox = member(document, "bbox");
    if (bbox == nullptr || member(*bbox, "min") == nullptr || member(*bbox, "max") == nullptr)
        fail(path, "missing 'bbox' with 'min' and 'max'");
    const Position min_m = pointOf(member(*bbox, "min"), path, "bbox min");
    const Position max_m = pointOf(member(*bbox, "max"), path, "bbox max");
    if (!(max_m.x() > min_m.x() && max_m.y() > min_m.y()))
        fail(path, "'bbox' max must lie above min on both axes");
    const double tolerance = cell_size_m;
    for (const Position &vertex : outline)
        if ((vertex.array() < min_m.array() - tolerance).any() || (vertex.array() > max_m.array() + tolerance).any())
            fail(path,
                 "vertex (" + std::to_string(vertex.x()) + ", " + std::to_string(vertex.y()) + ") lies outside 'bbox'");
    try
    {
        World world = rasterisePolygon(outline, min_m, max_m, cell_size_m);
        if (world.freeCellCount() == 0)
            fail(path, "the outline encloses no cell at " + metres(cell_size_m) + " m per cell");
        return WorldFile{path, std::move(world), {}};
    }
    catch (const std::invalid_argument &error)
    {
        fail(path, error.what());
    }
}

}  // namespace nbv
