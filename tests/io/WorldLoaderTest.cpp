#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nbv/io/WorldLoader.hpp"

using nbv::Index;

namespace
{
std::string writeFile(const std::string &name, const std::string &content)
{
    const std::string path = testing::TempDir() + "/" + name;
    std::ofstream(path) << content;
    return path;
}

void expectLoadError(const std::string &path, const std::string &fragment)
{
    try
    {
        nbv::loadWorld(path);
        FAIL() << "expected an error containing '" << fragment << "'";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    }
}

}  // namespace

TEST(WorldLoader, ReadsMovingAiGridsTopRowFirst)
{
    const std::string path = writeFile("tiny.map", "type octile\nheight 2\nwidth 4\nmap\n@.GS\nOTW.\n");
    const nbv::WorldFile file = nbv::loadWorld(path, nbv::WorldLoadOptions{0.5, std::nullopt});
    const nbv::World &world = file.world;
    EXPECT_EQ(world.geometry().width(), 4);
    EXPECT_EQ(world.geometry().height(), 2);
    EXPECT_DOUBLE_EQ(world.geometry().resolution(), 0.5);
    EXPECT_TRUE(world.isWall(Index(0, 1)));   // '@', top row
    EXPECT_FALSE(world.isWall(Index(1, 1)));  // '.'
    EXPECT_FALSE(world.isWall(Index(2, 1)));  // 'G'
    EXPECT_FALSE(world.isWall(Index(3, 1)));  // 'S'
    EXPECT_TRUE(world.isWall(Index(0, 0)));   // 'O'
    EXPECT_TRUE(world.isWall(Index(1, 0)));   // 'T'
    EXPECT_TRUE(world.isWall(Index(2, 0)));   // 'W'
    EXPECT_FALSE(world.isWall(Index(3, 0)));  // '.'
    EXPECT_FALSE(file.defaults.start_pose.has_value());
}

TEST(WorldLoader, PicksTheLoaderByExtension)
{
    EXPECT_EQ(nbv::loadWorld(std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml").world.geometry().width(), 406);
    expectLoadError(writeFile("map.txt", "anything"), "unknown map format");
    expectLoadError(std::string(NBV_MAPS_DIR) + "/geb079.exploration.yaml", "sidecar");
    for (const char *map :
         {"willow-full.yaml", "tb3_world.yaml", "nav2_depot.yaml", "geb079.bt", "houseexpo_room_0000.json"})
        EXPECT_GT(nbv::loadWorld(std::string(NBV_MAPS_DIR) + "/" + map).world.freeCellCount(), 1000u) << map;
}

TEST(WorldLoader, NamesTheFileAndTheReasonForABadMovingAiMap)
{
    expectLoadError(testing::TempDir() + "/missing.map", "not found");
    expectLoadError(writeFile("magic.map", "P5\n1 1\n"), "type");
    expectLoadError(writeFile("height.map", "type octile\nheight -3\nwidth 2\nmap\n"), "height");
    expectLoadError(writeFile("text.map", "type octile\nheight two\nwidth 2\nmap\n"), "height");
    expectLoadError(writeFile("huge.map", "type octile\nheight 2\nwidth 999999999\nmap\n"), "out of range");
    expectLoadError(writeFile("nomap.map", "type octile\nheight 1\nwidth 2\nrows\n..\n"), "map");
    expectLoadError(writeFile("short.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n"), "truncated");
    expectLoadError(writeFile("wide.map", "type octile\nheight 1\nwidth 2\nmap\n...\n"), "has 3 cells");
    expectLoadError(writeFile("char.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n"), "unknown cell 'x'");
    EXPECT_THROW(nbv::loadWorld(writeFile("ok.map", "type octile\nheight 1\nwidth 1\nmap\n.\n"),
                                nbv::WorldLoadOptions{0.0, std::nullopt}),
                 std::invalid_argument);
}

TEST(WorldLoader, RefusesADirectoryNamedLikeAMap)
{
    const std::string directory = testing::TempDir() + "/not_a_map.yaml";
    std::filesystem::create_directories(directory);
    expectLoadError(directory, "is a directory, not a file");
}
