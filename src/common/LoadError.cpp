#include "nbv/common/LoadError.hpp"

#include <stdexcept>

namespace nbv::loader
{
void fail(const std::string &path, const std::string &reason)
{
    throw std::runtime_error("cannot load map '" + path + "': " + reason);
}

bool endsWith(const std::string &text, const std::string &suffix)
{
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace nbv::loader
