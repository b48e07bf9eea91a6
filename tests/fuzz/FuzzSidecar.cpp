// libFuzzer harness: a sidecar of exploration defaults.

#include "FuzzSupport.hpp"
#include "nbv/io/MapDefaults.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = nbv_fuzz::scratchPath("map.exploration.yaml");
    nbv_fuzz::writeBytes(path, data, size);
    nbv_fuzz::refusalIsFine([&] { nbv::loadMapDefaults(path); });
    return 0;
}
