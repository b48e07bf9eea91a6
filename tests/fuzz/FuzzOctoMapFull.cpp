// libFuzzer harness: an OctoMap .ot file, sliced at the default height band under the harnesses'
// lower world-cell cap (nbv_fuzz::kWorldCells).

#include "FuzzSupport.hpp"
#include "nbv/io/OctoMapWorld.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = nbv_fuzz::scratchPath("map.ot");
    nbv_fuzz::writeBytes(path, data, size);
    nbv_fuzz::refusalIsFine([&] { nbv::loadOctoMapWorld(path, nbv::HeightBand{}, nbv_fuzz::kWorldCells); });
    return 0;
}
