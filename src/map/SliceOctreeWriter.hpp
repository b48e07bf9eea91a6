#pragma once

#include <octomap/OcTree.h>

#include <cstdint>
#include <vector>

#include "nbv/common/Types.hpp"

namespace nbv
{
/// Writes cells of a 2D slice into an octree, in batches, and keeps the tree's inner nodes right.
///
/// OcTree::setNodeValue refreshes every ancestor of the leaf it writes, reading all eight children at each of the
/// sixteen levels. Here each write is lazy and marks the leaf's ancestors dirty (one stamp per level); flush() then
/// refreshes each dirty inner node once, bottom-up, by a walk that enters only dirty subtrees. A batch of n leaf
/// writes costs about n/3 inner-node refreshes instead of 16 n. Writes also reuse the path to the previous leaf:
/// cells written one after another along a beam share all but the last few levels of it.
class SliceOctreeWriter
{
public:
    /// `key_offset` is the octree key of slice cell (0, 0); the slice has `width` x `height` cells at `key_z`.
    SliceOctreeWriter(octomap::OcTree &tree, const Eigen::Vector2i &key_offset, octomap::key_type key_z, int width,
                      int height);

    void write(const Index &cell, float log_odds);
    /// Removes a cell from the tree (it becomes unknown).
    void erase(const Index &cell);
    /// The octree key of a slice cell: slice cells map one to one onto the octree's voxels at the slice height.
    octomap::OcTreeKey keyOf(const Index &cell) const;
    /// Refreshes the inner nodes above this batch's writes; the next write starts a new batch.
    void flush();

private:
    struct Level
    {
        int base_x{0}, base_y{0}, width{0};
        std::vector<std::uint32_t> stamp;
    };
    void markDirty(const octomap::OcTreeKey &key);
    void collapseEmptied(octomap::OcTreeNode *node);
    bool isDirty(int level, std::uint32_t block_x, std::uint32_t block_y) const;
    void refresh(octomap::OcTreeNode *node, int level, std::uint32_t block_x, std::uint32_t block_y);

    octomap::OcTreeNode *descend(const octomap::OcTreeKey &key);

    octomap::OcTree &tree_;
    Eigen::Vector2i key_offset_;
    octomap::key_type key_z_;
    int tree_depth_;
    std::vector<Level> levels_;  // levels_[l]: blocks of 2^l x 2^l leaves; l = tree depth is the root
    std::uint32_t batch_{1};
    // The nodes from the root (depth 0) to the last leaf written, valid down to cached_depth_, and that leaf's key.
    std::vector<octomap::OcTreeNode *> path_;
    int cached_depth_{0};
    octomap::OcTreeKey last_key_;
    bool pending_{false};
};

}  // namespace nbv
