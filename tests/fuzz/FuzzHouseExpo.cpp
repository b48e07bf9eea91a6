// libFuzzer harness: a HouseExpo JSON floor plan, rasterised at 0.1 m.

#include "FuzzSupport.hpp"
#include "nbv/io/HouseExpoWorld.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = nbv_fuzz::scratchPath("plan.json");
    nbv_fuzz::writeBytes(path, data, size);
    nbv_fuzz::refusalIsFine([&] { nbv::loadHouseExpoWorld(path, 0.1); });
    return 0;
}
