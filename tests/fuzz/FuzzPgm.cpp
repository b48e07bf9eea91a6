// libFuzzer harness: a PGM image (P5 or P2), named by a fixed map_server YAML.

#include "FuzzSupport.hpp"
#include "nbv/io/MapServerLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string yaml = []
    {
        const std::string path = nbv_fuzz::scratchPath("map.yaml");
        std::ofstream(path) << "image: image.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                               "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
        return path;
    }();
    nbv_fuzz::writeBytes(nbv_fuzz::scratchPath("image.pgm"), data, size);
    nbv_fuzz::refusalIsFine([&] { nbv::loadMapServerWorld(yaml); });
    return 0;
}
