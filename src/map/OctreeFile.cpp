#include "nbv/map/OctreeFile.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "nbv/common/LoadError.hpp"

namespace nbv::loader
{
namespace
{
std::shared_ptr<octomap::OcTree> readBinaryTree(const std::string &path, std::istream &file)
{
    // OctoMap reports a bad header on std::cerr as well; the exception below is the error that counts.
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    if (!tree->readBinary(file))
        fail(path, "not an OctoMap binary (.bt) octree, or its data is truncated");
    return tree;
}

std::shared_ptr<octomap::OcTree> readFullTree(const std::string &path, std::istream &file)
{
    std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(file));
    if (!abstract)
        fail(path, "not an OctoMap (.ot) file, or its data is truncated");
    if (dynamic_cast<octomap::OcTree *>(abstract.get()) == nullptr)
        fail(path, "holds a " + abstract->getTreeType() + ", not an OcTree");
    return std::shared_ptr<octomap::OcTree>(static_cast<octomap::OcTree *>(abstract.release()));
}

}  // namespace

std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string &path)
{
    const bool binary = endsWith(path, ".bt");
    if (!binary && !endsWith(path, ".ot"))
        fail(path, "expected an OctoMap file (.bt or .ot)");
    requireReadableFile(path);
    std::ifstream file(path, std::ios::binary);
    std::shared_ptr<octomap::OcTree> tree = binary ? readBinaryTree(path, file) : readFullTree(path, file);
    if (tree->size() == 0)
        fail(path, "holds an empty octree");
    // Every slice and grid is laid out in cells of this size; OctoMap takes whatever the header says.
    if (!(tree->getResolution() > 0.0) || !std::isfinite(tree->getResolution()))
        fail(path, "its resolution " + std::to_string(tree->getResolution()) + " is not a positive number of metres");
    return tree;
}

}  // namespace nbv::loader
