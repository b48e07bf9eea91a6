#include "nbv/io/HouseExpoWorld.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "Json.hpp"
#include "LoaderSupport.hpp"

namespace nbv
{
namespace
{
using loader::fail;
using loader::JsonValue;

constexpr std::size_t kMaxCells = 400'000'000u;

Position pointOf(const JsonValue &value, const std::string &path, const std::string &what)
{
    if (value.type != JsonValue::Type::Array || value.items.size() != 2 ||
        value.items[0].type != JsonValue::Type::Number || value.items[1].type != JsonValue::Type::Number)
        fail(path, what + " must be a pair of numbers [x, y]");
    return {value.items[0].number, value.items[1].number};
}

std::vector<Position> outlineOf(const JsonValue &document, const std::string &path)
{
    const JsonValue *verts = document.find("verts");
    if (verts == nullptr || verts->type != JsonValue::Type::Array)
        fail(path, "missing 'verts', the list of outline vertices");
    if (verts->items.size() < 3)
        fail(path, "'verts' has " + std::to_string(verts->items.size()) + " vertices; a floor needs at least 3");
    std::vector<Position> outline;
    for (std::size_t i = 0; i < verts->items.size(); ++i)
        outline.push_back(pointOf(verts->items[i], path, "vertex " + std::to_string(i)));
    return outline;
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
        throw std::invalid_argument("cell size must be a positive number of metres, got " +
                                    std::to_string(cell_size_m));
    const Position border(cell_size_m, cell_size_m);
    const Position extent = (max_m - min_m) / cell_size_m;
    if (!(extent.x() > 0.0 && extent.y() > 0.0) || (extent.x() + 2.0) * (extent.y() + 2.0) > double(kMaxCells))
        throw std::invalid_argument("a box of " + std::to_string(max_m.x() - min_m.x()) + " x " +
                                    std::to_string(max_m.y() - min_m.y()) + " m at " + std::to_string(cell_size_m) +
                                    " m per cell is empty or too large");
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
                                    std::to_string(cell_size_m));
    std::ifstream file(path);
    if (!file)
        fail(path, "file not found or not readable");
    std::stringstream text;
    text << file.rdbuf();
    JsonValue document;
    try
    {
        document = loader::parseJson(text.str());
    }
    catch (const std::runtime_error &error)
    {
        fail(path, error.what());
    }
    const std::vector<Position> outline = outlineOf(document, path);
    const JsonValue *bbox = document.find("bbox");
    if (bbox == nullptr || bbox->find("min") == nullptr || bbox->find("max") == nullptr)
        fail(path, "missing 'bbox' with 'min' and 'max'");
    const Position min_m = pointOf(*bbox->find("min"), path, "bbox min");
    const Position max_m = pointOf(*bbox->find("max"), path, "bbox max");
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
            fail(path, "the outline encloses no cell at " + std::to_string(cell_size_m) + " m per cell");
        return WorldFile{path, std::move(world), {}};
    }
    catch (const std::invalid_argument &error)
    {
        fail(path, error.what());
    }
}

}  // namespace nbv
