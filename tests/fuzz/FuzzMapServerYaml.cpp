// libFuzzer harness: a map_server YAML (naming a fixed valid PGM beside it).

#include "FuzzSupport.hpp"
#include "nbv/io/MapServerLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string image = []
    {
        const std::string path = nbv_fuzz::scratchPath("image.pgm");
        std::ofstream(path, std::ios::binary) << "P5\n4 4\n255\n" << std::string(16, static_cast<char>(254));
        return path;
    }();
    const std::string yaml = nbv_fuzz::scratchPath("map.yaml");
    nbv_fuzz::writeBytes(yaml, data, size);
    nbv_fuzz::refusalIsFine([&] { nbv::loadMapServerWorld(yaml); });
    return 0;
}
