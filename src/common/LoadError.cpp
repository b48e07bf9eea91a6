#include "nbv/common/LoadError.hpp"

#include <stdexcept>

#include "nbv/common/GridGeometry.hpp"

namespace nbv::loader
{
void fail(const std::string &path, const std::string &reason)
{
    throw std::runtime_error("cannot load map '" + path + "': " + reason);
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
