#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "nbv/io/MapServerLoader.hpp"
#include "nbv/report/Image.hpp"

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
    ASSERT_TRUE(file.defaults.start_pose.has_value());
    EXPECT_DOUBLE_EQ(file.defaults.start_pose->yaw_rad, 0.25);
}

TEST(MapServerLoader, ReadsAsciiPgmAndNegate)
{
    writeFile("ascii.pgm", "P2\n2 1\n255\n0 255\n");
    const nbv::WorldFile file = loadMapServerWorld(
        writeFile("ascii.yaml", "image: ascii.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 1\n"));
    EXPECT_FALSE(file.world.isWall(Index(0, 0)));  // negated: black is free
    EXPECT_TRUE(file.world.isWall(Index(1, 0)));
}

TEST(MapServerLoader, ReadsTheBundledMaze)
{
    const nbv::WorldFile maze = loadMapServerWorld(std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml");
    EXPECT_NEAR(maze.world.geometry().resolution(), 0.05, 1e-12);
    EXPECT_NEAR(maze.world.geometry().maxCorner().x() - maze.world.geometry().minCorner().x(), 20.3, 1e-9);
    ASSERT_TRUE(maze.defaults.start_pose.has_value());
    EXPECT_FALSE(maze.world.diskCollides(maze.defaults.start_pose->position(), 0.2));
    ASSERT_TRUE(maze.defaults.thresholds.has_value());
    EXPECT_EQ(maze.defaults.thresholds->unit, nbv::CoverageThresholds::Unit::SquareMetres);
    EXPECT_EQ(maze.defaults.thresholds->values, (std::vector<double>{120.0, 240.0, 360.0}));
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

TEST(MapServerLoader, RawModeReadsPixelValuesAsOccupancyPercent)
{
    // 0 and 10 % are free under free_thresh 0.196; 50 % is not; 255 (map_server's -1) is unknown.
    writeFile("raw.pgm", "P2\n4 1\n255\n0 10 50 255\n");
    const nbv::WorldFile file = loadMapServerWorld(writeFile("raw.yaml", yamlFor("raw.pgm", "mode: raw\n")));
    EXPECT_FALSE(file.world.isWall(Index(0, 0)));
    EXPECT_FALSE(file.world.isWall(Index(1, 0)));
    EXPECT_TRUE(file.world.isWall(Index(2, 0)));
    EXPECT_TRUE(file.world.isWall(Index(3, 0)));
}

TEST(MapServerLoader, ScaleModeFreesWhatTrinaryFreesAndThresholdsMove)
{
    writeFile("levels.pgm", "P2\n3 1\n255\n255 220 100\n");  // p = 0, 0.137, 0.608
    const nbv::WorldFile scale = loadMapServerWorld(writeFile("scale.yaml", yamlFor("levels.pgm", "mode: scale\n")));
    EXPECT_FALSE(scale.world.isWall(Index(0, 0)));
    EXPECT_FALSE(scale.world.isWall(Index(1, 0)));
    EXPECT_TRUE(scale.world.isWall(Index(2, 0)));
    const nbv::WorldFile strict = loadMapServerWorld(
        writeFile("strict.yaml",
                  "image: levels.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nfree_thresh: 0.1\noccupied_thresh: 0.9\n"));
    EXPECT_TRUE(strict.world.isWall(Index(1, 0)));
}

TEST(MapServerLoader, ResolvesTheImageRelativeToTheYaml)
{
    std::filesystem::create_directories(testing::TempDir() + "/nested/images");
    writeFile("nested/images/one.pgm", "P2\n1 1\n255\n255\n");
    const nbv::WorldFile file = loadMapServerWorld(writeFile("nested/relative.yaml", yamlFor("\"images/one.pgm\"")));
    EXPECT_EQ(file.world.freeCellCount(), 1u);
}

TEST(MapServerLoader, ResamplesARotatedOriginIntoTheWorldAxes)
{
    // A 4 x 2 image, left column free, rotated by +90 degrees about origin (1, -2): the image's x axis points to
    // world +y, so the free column (image x in [0, 0.5)) becomes the world row y in [-2, -1.5), x in [0, 1).
    writeFile("rotated.pgm", "P2\n4 2\n255\n255 0 0 0\n255 0 0 0\n");
    const nbv::WorldFile file =
        loadMapServerWorld(writeFile("rotated.yaml", "image: rotated.pgm\nresolution: 0.5\norigin: [1.0, -2.0, " +
                                                         std::to_string(nbv::kPi / 2) + "]\n"));
    const nbv::GridGeometry &grid = file.world.geometry();
    EXPECT_NEAR(grid.maxCorner().x() - grid.minCorner().x(), 1.0, 1e-9);
    EXPECT_NEAR(grid.maxCorner().y() - grid.minCorner().y(), 2.0, 1e-9);
    EXPECT_EQ(file.world.freeCellCount(), 2u);
    EXPECT_FALSE(file.world.isWallAt(nbv::Position(0.25, -1.75)));
    EXPECT_FALSE(file.world.isWallAt(nbv::Position(0.75, -1.75)));
    EXPECT_TRUE(file.world.isWallAt(nbv::Position(0.25, -0.25)));
}

TEST(MapServerLoader, ReadsPngImagesAsTheMeanOfTheirChannels)
{
    nbv::Image image(3, 1);
    image.set(0, 0, {255, 255, 255});  // free
    image.set(1, 0, {0, 0, 0});        // wall
    image.set(2, 0, {255, 255, 0});    // mean 170: p = 0.33, not free
    image.writePng(testing::TempDir() + "/colour.png");
    const nbv::WorldFile file = loadMapServerWorld(writeFile("colour.yaml", yamlFor("colour.png")));
    EXPECT_EQ(file.world.geometry().width(), 3);
    EXPECT_FALSE(file.world.isWall(Index(0, 0)));
    EXPECT_TRUE(file.world.isWall(Index(1, 0)));
    EXPECT_TRUE(file.world.isWall(Index(2, 0)));
}

TEST(MapServerLoader, RefusesBrokenPngsAndBadSettings)
{
    nbv::Image(8, 8).writePng(testing::TempDir() + "/whole.png");
    std::ifstream whole(testing::TempDir() + "/whole.png", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(whole)), std::istreambuf_iterator<char>());
    writeFile("cut.png", bytes.substr(0, bytes.size() / 2));
    expectLoadError(writeFile("cut.yaml", yamlFor("cut.png")), "cut.png");
    writeFile("not_an_image.png", "GIF89a........");
    expectLoadError(writeFile("not_an_image.yaml", yamlFor("not_an_image.png")), "not a PGM");
    expectLoadError(writeFile("mode.yaml", yamlFor("whole.png", "mode: fancy\n")), "mode 'fancy'");
    expectLoadError(writeFile("thresholds.yaml",
                              "image: whole.png\nresolution: 0.05\norigin: [0, 0, 0]\n"
                              "free_thresh: 0.8\noccupied_thresh: 0.2\n"),
                    "free_thresh");
    expectLoadError(writeFile("short_origin.yaml", "image: whole.png\nresolution: 0.05\norigin: [0, 0]\n"), "origin");
}
