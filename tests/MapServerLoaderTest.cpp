#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "nbv/MapServerLoader.hpp"

using nbv::Index;
using nbv::loadMapServerWorld;

namespace
{
std::string writeFile(const std::string &name, const std::string &content)
{
    const std::string path = testing::TempDir() + "/" + name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
}

std::string yamlFor(const std::string &image, const std::string &extra = "")
{
    return "image: " + image + "\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n" +
           "free_thresh: 0.196\n" + extra;
}

void expectLoadError(const std::string &yaml_path, const std::string &fragment)
{
    try
    {
        loadMapServerWorld(yaml_path);
        FAIL() << "expected an error containing '" << fragment << "'";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
}

}  // namespace

TEST(MapServerLoader, ReadsBinaryPgmWithCommentsTopRowFirst)
{
    // 3 x 2 image: top row free, free, black; bottom row grey (unknown), free, free.
    const std::string pgm =
        std::string("P5\n# a comment\n3 2\n# another\n255\n") + std::string("\xfe\xfe\x00\xcd\xfe\xfe", 6);
    writeFile("tiny.pgm", pgm);
    const nbv::WorldFile file =
        loadMapServerWorld(writeFile("tiny.yaml", yamlFor("tiny.pgm", "start_pose: [1.5, -1.5, 0.25]\n")));
    const nbv::World &world = file.world;
    EXPECT_EQ(world.geometry().width(), 3);
    EXPECT_EQ(world.geometry().height(), 2);
    EXPECT_DOUBLE_EQ(world.geometry().origin().x(), 1.0);
    EXPECT_DOUBLE_EQ(world.geometry().origin().y(), -2.0);
    EXPECT_FALSE(world.isWall(Index(0, 1)));
    EXPECT_TRUE(world.isWall(Index(2, 1)));
    EXPECT_TRUE(world.isWall(Index(0, 0)));  // unknown grey counts as wall
    EXPECT_FALSE(world.isWall(Index(1, 0)));
    ASSERT_TRUE(file.start_pose.has_value());
    EXPECT_DOUBLE_EQ(file.start_pose->yaw_rad, 0.25);
}

TEST(MapServerLoader, ReadsAsciiPgmAndNegate)
{
    writeFile("ascii.pgm", "P2\n2 1\n255\n0 255\n");
    const nbv::WorldFile file = loadMapServerWorld(writeFile("ascii.yaml", yamlFor("ascii.pgm", "negate: 1\n")));
    EXPECT_FALSE(file.world.isWall(Index(0, 0)));  // negated: black is free
    EXPECT_TRUE(file.world.isWall(Index(1, 0)));
}

TEST(MapServerLoader, ReadsTheBundledMaze)
{
    const nbv::WorldFile maze = loadMapServerWorld(std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml");
    EXPECT_NEAR(maze.world.geometry().resolution(), 0.05, 1e-12);
    EXPECT_NEAR(maze.world.geometry().maxCorner().x() - maze.world.geometry().minCorner().x(), 20.3, 1e-9);
    ASSERT_TRUE(maze.start_pose.has_value());
    EXPECT_FALSE(maze.world.diskCollides(maze.start_pose->position(), 0.2));
    EXPECT_EQ(maze.coverage_thresholds_m2, (std::vector<double>{120.0, 240.0, 360.0}));
}

TEST(MapServerLoader, NamesTheFileAndTheReasonForBadInput)
{
    expectLoadError("/nonexistent/map.yaml", "not found");
    expectLoadError(writeFile("missing_image.yaml", yamlFor("no_such_image.pgm")), "no_such_image.pgm");
    writeFile("bad_magic.pgm", "P7\n1 1\n255\n\x00");
    expectLoadError(writeFile("bad_magic.yaml", yamlFor("bad_magic.pgm")), "magic");
    writeFile("truncated.pgm", "P5\n4 4\n255\n\x00\x00");
    expectLoadError(writeFile("truncated.yaml", yamlFor("truncated.pgm")), "truncated");
    writeFile("huge.pgm", "P5\n999999999 2\n255\n");
    expectLoadError(writeFile("huge.yaml", yamlFor("huge.pgm")), "width");
    writeFile("ok.pgm", "P2\n1 1\n255\n255\n");
    expectLoadError(writeFile("negative.yaml", "image: ok.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n"), "resolution");
    expectLoadError(writeFile("text.yaml", "image: ok.pgm\nresolution: fine\norigin: [0, 0, 0]\n"), "resolution");
    expectLoadError(writeFile("no_origin.yaml", "image: ok.pgm\nresolution: 0.05\n"), "origin");
    expectLoadError(writeFile("bad_pixel.yaml", yamlFor("bad_pixel.pgm")), "bad_pixel.pgm");
    writeFile("bad_pixel.pgm", "P2\n2 1\n255\n12 300\n");
    expectLoadError(writeFile("bad_pixel.yaml", yamlFor("bad_pixel.pgm")), "pixel");
}
