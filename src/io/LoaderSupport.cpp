#include "LoaderSupport.hpp"

namespace nbv::loader
{
std::string resolveRelative(const std::string &reference_file, const std::string &relative)
{
    if (!relative.empty() && relative.front() == '/')
        return relative;
    const auto slash = reference_file.find_last_of('/');
    return slash == std::string::npos ? relative : reference_file.substr(0, slash + 1) + relative;
}

std::ifstream openForReading(const std::string &path)
{
    requireReadableFile(path);
    return std::ifstream(path, std::ios::binary);
}

}  // namespace nbv::loader
