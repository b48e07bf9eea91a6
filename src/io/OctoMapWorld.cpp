#include "nbv/io/OctoMapWorld.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <stdexcept>

#include "LoaderSupport.hpp"
#include "nbv/map/OctreeFile.hpp"
#include "nbv/map/OctreeSlice.hpp"

namespace nbv
{
World sliceOctreeWorld(const octomap::OcTree &tree, const HeightBand &band)
{
    const OctreeSlice slice = sliceOctree(tree, band);
    std::vector<std::uint8_t> walls(slice.cells.size());
    for (std::size_t i = 0; i < slice.cells.size(); ++i)
        walls[i] = slice.cells[i] == CellState::Free ? 0 : 1;
    World world(slice.grid, std::move(walls));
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
