#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "nbv/io/WorldFormats.hpp"
#include "nbv/io/WorldLoader.hpp"

namespace
{
/// The harnesses that tests/fuzz/harnesses.txt lists (what the fuzz build makes and scripts/fuzz.sh runs).
std::set<std::string> listedHarnesses()
{
    std::ifstream list(std::string(NBV_MAPS_DIR) + "/../tests/fuzz/harnesses.txt");
    std::set<std::string> harnesses;
    std::string line;
    while (std::getline(list, line))
        if (line.rfind("Fuzz", 0) == 0)
            harnesses.insert(line.substr(0, line.find(' ')));
    return harnesses;
}

}  // namespace

TEST(WorldFormats, EveryFormatIsFuzzedByAListedHarness)
{
    const std::set<std::string> listed = listedHarnesses();
    ASSERT_FALSE(listed.empty()) << "tests/fuzz/harnesses.txt not found";
    for (const nbv::WorldFormat &format : nbv::worldFormats())
    {
        EXPECT_FALSE(format.fuzz_harnesses.empty()) << format.name;
        for (const std::string &harness : format.fuzz_harnesses)
            EXPECT_EQ(listed.count(harness), 1u) << format.name << ": " << harness << " is not in harnesses.txt";
    }
}

TEST(WorldFormats, PicksTheFormatByExtension)
{
    for (const nbv::WorldFormat &format : nbv::worldFormats())
        for (const std::string &extension : format.extensions)
        {
            const nbv::WorldFormat *found = nbv::worldFormatFor("/some/world" + extension);
            ASSERT_NE(found, nullptr) << extension;
            EXPECT_EQ(found->name, format.name);
        }
    EXPECT_EQ(nbv::worldFormatFor("world.txt"), nullptr);
    EXPECT_EQ(nbv::worldFormatFor("bt"), nullptr);
}

TEST(WorldFormats, TheUnknownFormatMessageNamesEveryExtension)
{
    EXPECT_EQ(nbv::supportedWorldFormats(),
              "map_server .yaml / .yml, MovingAI .map, OctoMap .bt / .ot, HouseExpo .json");
    try
    {
        nbv::loadWorld("world.txt");
        FAIL() << "a .txt world loaded";
    }
    catch (const std::runtime_error &error)
    {
        const std::string message = error.what();
        EXPECT_NE(message.find("'world.txt'"), std::string::npos) << message;
        for (const nbv::WorldFormat &format : nbv::worldFormats())
            for (const std::string &extension : format.extensions)
                EXPECT_NE(message.find(extension), std::string::npos) << message;
    }
}
