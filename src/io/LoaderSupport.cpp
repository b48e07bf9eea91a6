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

std::uintmax_t bytesLeft(std::istream &file)
{
    const std::istream::pos_type here = file.tellg();
    if (here < 0)
        return 0;
    file.seekg(0, std::ios::end);
    const std::istream::pos_type end = file.tellg();
    file.seekg(here);
    return end > here ? static_cast<std::uintmax_t>(end - here) : 0;
}

}  // namespace nbv::loader
