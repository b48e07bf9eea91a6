// libFuzzer harness: a MovingAI .map grid at 0.1 m cells.

#include "FuzzSupport.hpp"
#include "nbv/io/MovingAiWorld.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = nbv_fuzz::scratchPath("grid.map");
    nbv_fuzz::writeBytes(path, data, size);
    nbv_fuzz::refusalIsFine([&] { nbv::loadMovingAiWorld(path, 0.1); });
    return 0;
}
