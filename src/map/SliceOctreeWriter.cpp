#include "SliceOctreeWriter.hpp"

#include <algorithm>

namespace nbv
{
SliceOctreeWriter::SliceOctreeWriter(octomap::OcTree &tree, const Eigen::Vector2i &key_offset, octomap::key_type key_z,
                                     int width, int height)
  : tree_(tree), key_offset_(key_offset), key_z_(key_z), tree_depth_(static_cast<int>(tree.getTreeDepth()))
{
    levels_.resize(static_cast<std::size_t>(tree_depth_) + 1);
    path_.assign(static_cast<std::size_t>(tree_depth_) + 1, nullptr);
    for (int level = 1; level <= tree_depth_; ++level)
    {
        Level &blocks = levels_[level];
        blocks.base_x = key_offset.x() >> level;
        blocks.base_y = key_offset.y() >> level;
        blocks.width = ((key_offset.x() + width - 1) >> level) - blocks.base_x + 1;
        const int rows = ((key_offset.y() + height - 1) >> level) - blocks.base_y + 1;
        blocks.stamp.assign(static_cast<std::size_t>(blocks.width) * rows, 0);
    }
}

octomap::OcTreeKey SliceOctreeWriter::keyOf(const Index &cell) const
{
    return octomap::OcTreeKey(static_cast<octomap::key_type>(key_offset_.x() + cell.x()),
                              static_cast<octomap::key_type>(key_offset_.y() + cell.y()), key_z_);
}

void SliceOctreeWriter::write(const Index &cell, float log_odds)
{
    const octomap::OcTreeKey key = keyOf(cell);
    if (tree_.getRoot() == nullptr)
        tree_.setNodeValue(key, log_odds, true);  // creates the root
    else
        descend(key)->setLogOdds(log_odds);
    markDirty(key);
}

octomap::OcTreeNode *SliceOctreeWriter::descend(const octomap::OcTreeKey &key)
{
    path_[0] = tree_.getRoot();
    // Start at the deepest node the new key shares with the cached path: above its highest differing key bit.
    const unsigned int differing = (key[0] ^ last_key_[0]) | (key[1] ^ last_key_[1]) | (key[2] ^ last_key_[2]);
    int depth = tree_depth_;
    for (unsigned int bits = differing; bits != 0; bits >>= 1)
        --depth;
    depth = std::min(depth, cached_depth_);
    bool created = false;
    for (; depth < tree_depth_; ++depth)
    {
        octomap::OcTreeNode *node = path_[depth];
        const int bit = tree_depth_ - depth - 1;
        const unsigned int child =
            ((key[0] >> bit) & 1u) | (((key[1] >> bit) & 1u) << 1) | (((key[2] >> bit) & 1u) << 2);
        if (!tree_.nodeChildExists(node, child))
        {
            // An existing inner node without children is pruned: it stands for eight equal children.
            if (!created && depth > 0 && !tree_.nodeHasChildren(node))
                tree_.expandNode(node);
            if (!tree_.nodeChildExists(node, child))
            {
                tree_.createNodeChild(node, child);
                created = true;
            }
        }
        path_[depth + 1] = tree_.getNodeChild(node, child);
    }
    last_key_ = key;
    cached_depth_ = tree_depth_;
    return path_[tree_depth_];
}

void SliceOctreeWriter::erase(const Index &cell)
{
    // OctoMap's deleteNode() deletes an inner node it has emptied with `delete`, which leaves the node's child array
    // behind and trips an assertion in liboctomap (children == NULL). So walk down ourselves, expanding pruned
    // nodes, remove the leaf, and remove every node the removal empties the way pruneNode() can: a node refilled
    // with eight equal leaves collapses cleanly into one leaf, which its parent may then delete.
    const octomap::OcTreeKey key = keyOf(cell);
    std::vector<octomap::OcTreeNode *> path{tree_.getRoot()};
    std::vector<unsigned int> child_of_parent;
    for (int depth = 0; depth < tree_depth_ && path.back() != nullptr; ++depth)
    {
        octomap::OcTreeNode *node = path.back();
        const unsigned int child = octomap::computeChildIdx(key, tree_depth_ - 1 - depth);
        if (!tree_.nodeChildExists(node, child))
        {
            if (tree_.nodeHasChildren(node) || depth == 0)
                return;              // nothing stored there: the cell is unknown already
            tree_.expandNode(node);  // a pruned leaf: the cell is one of its eight children
        }
        path.push_back(tree_.getNodeChild(node, child));
        child_of_parent.push_back(child);
    }
    if (path.size() != static_cast<std::size_t>(tree_depth_) + 1)
        return;
    for (std::size_t depth = path.size() - 1; depth > 0; --depth)
    {
        octomap::OcTreeNode *node = path[depth];
        if (tree_.nodeHasChildren(node))
            break;  // a sibling of the erased cell keeps it
        if (depth < path.size() - 1)
            collapseEmptied(node);  // an inner node emptied by the deletion below it
        tree_.deleteNodeChild(path[depth - 1], child_of_parent[depth - 1]);
    }
    if (!tree_.nodeHasChildren(tree_.getRoot()))
        tree_.clear();  // a root without children would read as one leaf over all space
    cached_depth_ = 0;  // nodes of the cached path may be gone
    markDirty(key);
}

void SliceOctreeWriter::collapseEmptied(octomap::OcTreeNode *node)
{
    // An inner node whose children are all gone still holds its child array; refilled with eight equal leaves it
    // prunes into a plain leaf, which deleting frees completely.
    for (unsigned int child = 0; child < 8; ++child)
        tree_.createNodeChild(node, child)->setLogOdds(node->getLogOdds());
    tree_.pruneNode(node);
}

void SliceOctreeWriter::markDirty(const octomap::OcTreeKey &key)
{
    pending_ = true;
    for (int level = 1; level <= tree_depth_; ++level)
    {
        Level &blocks = levels_[level];
        const std::size_t index = static_cast<std::size_t>((key[1] >> level) - blocks.base_y) * blocks.width +
                                  ((key[0] >> level) - blocks.base_x);
        if (blocks.stamp[index] == batch_)
            return;  // this block, and so every block above it, is already dirty
        blocks.stamp[index] = batch_;
    }
}

bool SliceOctreeWriter::isDirty(int level, std::uint32_t block_x, std::uint32_t block_y) const
{
    const Level &blocks = levels_[level];
    const int x = static_cast<int>(block_x) - blocks.base_x;
    const int y = static_cast<int>(block_y) - blocks.base_y;
    if (x < 0 || y < 0 || x >= blocks.width || static_cast<std::size_t>(y) * blocks.width + x >= blocks.stamp.size())
        return false;
    return blocks.stamp[static_cast<std::size_t>(y) * blocks.width + x] == batch_;
}

void SliceOctreeWriter::refresh(octomap::OcTreeNode *node, int level, std::uint32_t block_x, std::uint32_t block_y)
{
    const int child_level = level - 1;
    if (child_level >= 1)
    {
        // OctoMap numbers children by key bits: bit 0 for x, bit 1 for y, bit 2 for z.
        const unsigned int z_bit = (key_z_ >> child_level) & 1u;
        for (unsigned int xy = 0; xy < 4; ++xy)
        {
            const unsigned int child = xy | (z_bit << 2);
            if (!tree_.nodeChildExists(node, child))
                continue;
            const std::uint32_t child_x = (block_x << 1) | (xy & 1u);
            const std::uint32_t child_y = (block_y << 1) | (xy >> 1);
            if (isDirty(child_level, child_x, child_y))
                refresh(tree_.getNodeChild(node, child), child_level, child_x, child_y);
        }
    }
    node->updateOccupancyChildren();
}

void SliceOctreeWriter::flush()
{
    if (!pending_)
        return;
    if (octomap::OcTreeNode *root = tree_.getRoot())
        refresh(root, tree_depth_, 0, 0);
    pending_ = false;
    if (++batch_ == 0)
    {
        for (Level &blocks : levels_)
            std::fill(blocks.stamp.begin(), blocks.stamp.end(), 0);
        batch_ = 1;
    }
}

}  // namespace nbv
