#include "TestMaps.hpp"

#include <stdexcept>

namespace nbv_test
{
nbv::GridGeometry geometryOf(const std::vector<std::string> &rows, double resolution_m)
{
    return nbv::GridGeometry(nbv::Position(0.0, 0.0), resolution_m, static_cast<int>(rows.front().size()),
                             static_cast<int>(rows.size()));
}

nbv::OccupancyMap mapFromRows(const std::vector<std::string> &rows, double resolution_m)
{
    nbv::OccupancyMap map(geometryOf(rows, resolution_m));
    const int height = static_cast<int>(rows.size());
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < static_cast<int>(rows[row].size()); ++column)
        {
            const char c = rows[row][column];
            const nbv::Index cell(column, height - 1 - row);
            if (c == '.')
                map.setCellState(cell, nbv::CellState::Free);
            else if (c == '#')
                map.setCellState(cell, nbv::CellState::Occupied);
            else if (c != '?')
                throw std::invalid_argument(std::string("unknown map character '") + c + "'");
        }
    return map;
}

nbv::World worldFromRows(const std::vector<std::string> &rows, double resolution_m)
{
    const nbv::GridGeometry geometry = geometryOf(rows, resolution_m);
    std::vector<std::uint8_t> walls(geometry.cellCount(), 0);
    const int height = static_cast<int>(rows.size());
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < static_cast<int>(rows[row].size()); ++column)
            walls[geometry.linear(nbv::Index(column, height - 1 - row))] = rows[row][column] == '#' ? 1 : 0;
    return nbv::World(geometry, std::move(walls));
}

std::vector<std::string> filledRows(int columns, int rows, char cell)
{
    return std::vector<std::string>(static_cast<std::size_t>(rows),
                                    std::string(static_cast<std::size_t>(columns), cell));
}

nbv::OccupancyMap roomThatNoStraightLineLeaves()
{
    std::vector<std::string> rows(60, std::string(40, '#'));
    for (int row = 0; row < 60; ++row)
        for (int column = 0; column < 40; ++column)
        {
            const bool room = column < 20 && row < 20;
            const bool door = column == 20 && row >= 4 && row < 16;
            const bool corridor = column >= 21 && column < 34;
            if (room || door || corridor)
                rows[59 - row][column] = corridor && row >= 50 ? '?' : '.';
        }
    return mapFromRows(rows);
}

}  // namespace nbv_test
