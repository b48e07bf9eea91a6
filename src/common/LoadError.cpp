#include "nbv/common/LoadError.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "nbv/common/GridGeometry.hpp"

namespace nbv::loader
{
void fail(const std::string &path, const std::string &reason)
{
    throw std::runtime_error("cannot load map '" + path + "': " + reason);
}

void requireReadableFile(const std::string &path)
{
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
        fail(path, "is a directory, not a file");
    if (!std::ifstream(path, std::ios::binary))
        fail(path, "file not found or not readable");
}

void requireWorldCells(const std::string &path, double width_cells, double height_cells, const std::string &what)
{
    try
    {
        checkWorldCells(width_cells, height_cells, what);
    }
    catch (const std::invalid_argument &error)
    {
        fail(path, error.what());
    }
}

bool endsWith(const std::string &text, const std::string &suffix)
{
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace nbv::loader
