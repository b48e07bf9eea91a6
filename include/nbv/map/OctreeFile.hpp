#pragma once

#include <memory>
#include <string>

namespace octomap
{
class OcTree;
}  // namespace octomap

namespace nbv::loader
{
/// Reads an OctoMap file by extension: `.bt` (binary, free / occupied) or `.ot` (full, must hold an OcTree).
/// Fails naming the file and the reason; an empty tree is an error too.
std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string &path);

}  // namespace nbv::loader
