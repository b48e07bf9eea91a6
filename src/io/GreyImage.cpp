#include "GreyImage.hpp"

#include <fstream>

#include "LoaderSupport.hpp"

namespace nbv::loader
{
GreyImage readGreyImage(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file)
        fail(path, "image file not found or not readable");
    char magic[8] = {0};
    file.read(magic, sizeof magic);
    const std::string start(magic, static_cast<std::size_t>(file.gcount()));
    if (start.size() == 8 && start == std::string("\x89PNG\r\n\x1a\n", 8))
        return readPng(path);
    if (start.rfind("P5", 0) == 0 || start.rfind("P2", 0) == 0)
        return readPgm(path);
    fail(path, "not a PGM (P5, P2) or PNG image");
}

}  // namespace nbv::loader
