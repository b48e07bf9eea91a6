#include "nbv/map/OctreeFile.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <sstream>
#include <streambuf>

#include "nbv/common/LoadError.hpp"

namespace nbv::loader
{
namespace
{
const char *const kUnreadableBinary = "not an OctoMap binary (.bt) octree, or its data is truncated";
const char *const kUnreadableFull = "not an OctoMap (.ot) file, or its data is truncated";

/// A file's bytes and then zeros, for OctoMap's readers. They take each node's child flags from a read that, past
/// the end of the stream, leaves them indeterminate, and recurse on whatever they hold: a truncated 1.4 KB .ot grew
/// into a tree of 4.8 M nodes (250 MB) in a Release build. Past the end they read zeros, "no child", which closes
/// every open branch; padded() tells that the file was cut short. Each branch still open at the end takes at most
/// 8 more nodes of at most 5 bytes, and no branch is deeper than the file has bytes, so 40 zeros a byte suffice.
class ZeroPaddedFile : public std::streambuf
{
public:
    ZeroPaddedFile(const std::string &path, std::uintmax_t file_bytes) : zeros_left_(40 * file_bytes + 64)
    {
        file_.open(path, std::ios::in | std::ios::binary);
    }

    /// True once a reader has asked for bytes past the end of the file.
    bool padded() const { return padded_; }

protected:
    int_type underflow() override
    {
        std::streamsize filled = file_.sgetn(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        if (filled <= 0)
        {
            if (zeros_left_ == 0)
                return traits_type::eof();
            padded_ = true;
            filled = static_cast<std::streamsize>(std::min<std::uintmax_t>(zeros_left_, buffer_.size()));
            std::fill_n(buffer_.data(), filled, '\0');
            zeros_left_ -= static_cast<std::uintmax_t>(filled);
        }
        setg(buffer_.data(), buffer_.data(), buffer_.data() + filled);
        return traits_type::to_int_type(buffer_[0]);
    }

private:
    std::filebuf file_;
    std::array<char, 4096> buffer_{};
    std::uintmax_t zeros_left_;
    bool padded_{false};
};

std::shared_ptr<octomap::OcTree> readBinaryTree(const std::string &path, std::istream &file)
{
    // OctoMap reports a bad header on std::cerr as well; the exception below is the error that counts.
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    if (!tree->readBinary(file))
        fail(path, kUnreadableBinary);
    return tree;
}

std::shared_ptr<octomap::OcTree> readFullTree(const std::string &path, std::istream &file)
{
    std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(file));
    if (!abstract)
        fail(path, kUnreadableFull);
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
    std::error_code error;
    const std::uintmax_t file_bytes = std::filesystem::file_size(path, error);
    ZeroPaddedFile bytes(path, error ? 0 : file_bytes);
    std::istream file(&bytes);
    std::shared_ptr<octomap::OcTree> tree = binary ? readBinaryTree(path, file) : readFullTree(path, file);
    if (bytes.padded())
        fail(path, binary ? kUnreadableBinary : kUnreadableFull);
    if (tree->size() == 0)
        fail(path, "holds an empty octree");
    // Every slice and grid is laid out in cells of this size; OctoMap takes whatever the header says.
    if (!(tree->getResolution() > 0.0) || !std::isfinite(tree->getResolution()))
        fail(path, "its resolution " + std::to_string(tree->getResolution()) + " is not a positive number of metres");
    return tree;
}

}  // namespace nbv::loader
