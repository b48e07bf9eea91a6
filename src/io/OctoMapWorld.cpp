#include "nbv/io/OctoMapWorld.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <stdexcept>

#include "LoaderSupport.hpp"
#include "nbv/map/OctreeFile.hpp"
#include "nbv/map/OctreeSlice.hpp"

namespace nbv
{
World sliceOctreeWorld(const octomap::OcTree &tree, const HeightBand &band, std::size_t max_cells)
{
    const OctreeSlice slice = sliceOctree(tree, band, max_cells);
    std::vector<std::uint8_t> walls(slice.cells.size());
    std::size_t free_cells = 0;
    for (std::size_t i = 0; i < slice.cells.size(); ++i)
    {
        const bool free = slice.cells[i] == CellState::Free;
        walls[i] = free ? 0 : 1;
        free_cells += free ? 1 : 0;
    }
    // Refused before the world is built: its distance field is linear in the cells, and a tiny file can span
    // millions of cells that are all wall.
    if (free_cells == 0)
        throw std::invalid_argument("the slice at " + describe(band) + " has no free cell");
    return World(slice.grid, std::move(walls));
}

WorldFile loadOctoMapWorld(const std::string &path, const HeightBand &band, std::size_t max_cells)
{
    const std::shared_ptr<octomap::OcTree> tree = loader::readOctreeFile(path);
    try
    {
        return WorldFile{path, sliceOctreeWorld(*tree, band, max_cells), {}};
    }
    catch (const std::invalid_argument &error)
    {
        loader::fail(path, error.what());
    }
}

}  // namespace nbv
