#include "nbv/io/MovingAiWorld.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "LoaderSupport.hpp"

namespace nbv
{
namespace
{
using loader::fail;

/// Reads "key value" from the next header line.
int headerValue(std::istream &file, const std::string &path, const std::string &key)
{
    std::string line;
    if (!std::getline(file, line))
        fail(path, "the header ends before '" + key + "'");
    std::istringstream fields(line);
    std::string name;
    long value = 0;
    if (!(fields >> name >> value) || name != key)
        fail(path, "expected '" + key + " <number>' in the header, got '" + line + "'");
    constexpr long kMaxSide = 100000;
    if (value <= 0 || value > kMaxSide)
        fail(path, "'" + key + "' " + std::to_string(value) + " is out of range (1.." + std::to_string(kMaxSide) + ")");
    return static_cast<int>(value);
}

}  // namespace

WorldFile loadMovingAiWorld(const std::string &path, double cell_size_m)
{
    if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m))
        throw std::invalid_argument("MovingAI cell size must be a positive number of metres, got " +
                                    std::to_string(cell_size_m));
    std::ifstream file = loader::openForReading(path);
    std::string line;
    if (!std::getline(file, line) || line.rfind("type ", 0) != 0)
        fail(path, "not a MovingAI map (the first line must be 'type ...')");
    const int height = headerValue(file, path, "height");
    const int width = headerValue(file, path, "width");
    if (!std::getline(file, line) || line.substr(0, 3) != "map")
        fail(path, "expected 'map' after the header");

    // Both checks before the grid is allocated: a 43-byte header may ask for 10 G cells.
    loader::requireWorldCells(path, width, height, "a map");
    const double row_bytes = static_cast<double>(width) + 1.0;  // a row's cells and its line break
    if (static_cast<double>(loader::bytesLeft(file)) < row_bytes * height - 1.0)
        fail(path, "the map is truncated: " + std::to_string(height) + " rows of " + std::to_string(width) +
                       " cells need " + std::to_string(static_cast<std::uintmax_t>(row_bytes * height - 1.0)) +
                       " bytes, the file has " + std::to_string(loader::bytesLeft(file)) + " after the header");
    const GridGeometry geometry(Position(0.0, 0.0), cell_size_m, width, height);
    std::vector<std::uint8_t> walls(geometry.cellCount(), 1);
    for (int row = 0; row < height; ++row)
    {
        if (!std::getline(file, line))
            fail(path, "the map is truncated: " + std::to_string(row) + " of " + std::to_string(height) + " rows");
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (static_cast<int>(line.size()) != width)
            fail(path, "row " + std::to_string(row + 1) + " has " + std::to_string(line.size()) +
                           " cells, the header "
                           "says " +
                           std::to_string(width));
        for (int column = 0; column < width; ++column)
        {
            const char cell = line[column];
            const bool passable = cell == '.' || cell == 'G' || cell == 'S';
            if (!passable && cell != '@' && cell != 'O' && cell != 'T' && cell != 'W')
                fail(path, std::string("unknown cell '") + cell + "' in row " + std::to_string(row + 1));
            walls[geometry.linear(Index(column, height - 1 - row))] = passable ? 0 : 1;
        }
    }
    return WorldFile{path, World(geometry, std::move(walls)), {}};
}

}  // namespace nbv
