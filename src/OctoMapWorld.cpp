#include "nbv/OctoMapWorld.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <stdexcept>

#include "LoaderSupport.hpp"
#include "OctreeFile.hpp"

namespace nbv
{
namespace
{
enum : std::uint8_t
{
    kUnknown = 0,
    kFree = 1,
    kOccupied = 2
};

std::string describe(const HeightBand &band)
{
    return "z " + std::to_string(band.min_z_m) + " .. " + std::to_string(band.max_z_m) + " m";
}

/// Marks every cell whose centre lies under the leaf (a pruned leaf spans several cells); occupied wins over free.
void markLeaf(const GridGeometry &grid, const Position &center, double size, std::uint8_t state,
              std::vector<std::uint8_t> &cells)
{
    const double half = 0.5 * size - 0.25 * grid.resolution();
    const Index first = grid.indexOf(center - Position(half, half));
    const Index last = grid.indexOf(center + Position(half, half));
    for (int y = std::max(first.y(), 0); y <= std::min(last.y(), grid.height() - 1); ++y)
        for (int x = std::max(first.x(), 0); x <= std::min(last.x(), grid.width() - 1); ++x)
        {
            std::uint8_t &cell = cells[grid.linear(Index(x, y))];
            cell = std::max(cell, state);
        }
}

}  // namespace

World sliceOctreeWorld(const octomap::OcTree &tree, const HeightBand &band)
{
    if (!std::isfinite(band.min_z_m) || !std::isfinite(band.max_z_m) || !(band.min_z_m < band.max_z_m))
        throw std::invalid_argument("height band " + describe(band) + " is empty: min_z must lie below max_z");
    if (tree.size() == 0)
        throw std::invalid_argument("cannot slice an empty octree");
    double min_x, min_y, min_z, max_x, max_y, max_z;
    tree.getMetricMin(min_x, min_y, min_z);
    tree.getMetricMax(max_x, max_y, max_z);
    if (band.max_z_m < min_z || band.min_z_m > max_z)
        throw std::invalid_argument("height band " + describe(band) + " lies outside the octree's heights z " +
                                    std::to_string(min_z) + " .. " + std::to_string(max_z) + " m");

    const GridGeometry grid =
        GridGeometry::covering(Position(min_x, min_y), Position(max_x, max_y), tree.getResolution());
    std::vector<std::uint8_t> cells(grid.cellCount(), kUnknown);
    const octomap::point3d band_min(static_cast<float>(min_x), static_cast<float>(min_y),
                                    static_cast<float>(band.min_z_m));
    const octomap::point3d band_max(static_cast<float>(max_x), static_cast<float>(max_y),
                                    static_cast<float>(band.max_z_m));
    for (auto leaf = tree.begin_leafs_bbx(band_min, band_max), end = tree.end_leafs_bbx(); leaf != end; ++leaf)
        markLeaf(grid, Position(leaf.getX(), leaf.getY()), leaf.getSize(),
                 tree.isNodeOccupied(*leaf) ? kOccupied : kFree, cells);

    std::vector<std::uint8_t> walls(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i)
        walls[i] = cells[i] == kFree ? 0 : 1;
    World world(grid, std::move(walls));
    if (world.freeCellCount() == 0)
        throw std::invalid_argument("the slice at " + describe(band) + " has no free cell");
    return world;
}

WorldFile loadOctoMapWorld(const std::string &path, const HeightBand &band)
{
    const std::shared_ptr<octomap::OcTree> tree = loader::readOctreeFile(path);
    try
    {
        return WorldFile{path, sliceOctreeWorld(*tree, band), {}};
    }
    catch (const std::invalid_argument &error)
    {
        loader::fail(path, error.what());
    }
}

}  // namespace nbv
