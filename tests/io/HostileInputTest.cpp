// Files whose headers promise more than the cap or than the file holds, grids without a finite layout, octrees at the
// edge of their key space and start headings outside [-pi, pi) (issue 13): each is refused naming the file and the
// reason before anything of the promised size is allocated, or, for headings and bands, read as what it means.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "LoaderTestSupport.hpp"
#include "nbv/io/HouseExpoWorld.hpp"
#include "nbv/io/MapDefaults.hpp"
#include "nbv/io/MapServerLoader.hpp"
#include "nbv/io/MovingAiWorld.hpp"
#include "nbv/io/OctoMapWorld.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv/report/Image.hpp"

using nbv_test::expectLoadError;
using nbv_test::writeTempFile;

namespace
{
const std::string kOverCap = "cells is larger than the cap of 25000000 cells on a world";

/// A map_server YAML for `image` at 0.05 m per cell.
std::string writeYamlFor(const std::string &name, const std::string &image, const std::string &origin = "[0, 0, 0]")
{
    return writeTempFile(name, "image: " + image + "\nresolution: 0.05\norigin: " + origin + "\n");
}

/// CRC-32 as PNG's chunks carry it, so that a header can be rewritten and still be read.
std::uint32_t pngCrc(const std::string &bytes)
{
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char byte : bytes)
    {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}

std::string bigEndian(std::uint32_t value)
{
    return {char(value >> 24), char(value >> 16), char(value >> 8), char(value)};
}

/// A valid 8 x 8 PNG whose header then claims width x height pixels.
std::string writeLyingPng(const std::string &name, std::uint32_t width, std::uint32_t height)
{
    const std::string path = testing::TempDir() + "/" + name;
    nbv::Image(8, 8).writePng(path);
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Signature (8), IHDR length (4) and type (4), then width and height; the CRC covers type and data (17 bytes).
    bytes.replace(16, 8, bigEndian(width) + bigEndian(height));
    bytes.replace(29, 4, bigEndian(pngCrc(bytes.substr(12, 17))));
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    return path;
}

}  // namespace

TEST(HostileInput, AMovingAiHeaderOverTheCapIsRefusedBeforeAnyRow)
{
    const std::string path = writeTempFile("huge_header.map", "type octile\nheight 100000\nwidth 100000\nmap\n");
    expectLoadError([&] { nbv::loadMovingAiWorld(path, 0.05); }, path, "a map of 100000 x 100000 " + kOverCap);
}

TEST(HostileInput, AMovingAiHeaderIsCheckedAgainstTheFileSize)
{
    // 4000 x 4000 is under the cap, but three short rows cannot hold it.
    const std::string path = writeTempFile("short.map", "type octile\nheight 4000\nwidth 4000\nmap\n...\n...\n...\n");
    expectLoadError([&] { nbv::loadMovingAiWorld(path, 0.05); }, path, "the map is truncated: 4000 rows of 4000 cells");
}

TEST(HostileInput, APgmHeaderOverTheCapIsRefusedNamingBothFiles)
{
    writeTempFile("over_cap.pgm", "P5\n20000 20000\n255\n" + std::string(100, '\0'));
    const std::string yaml = writeYamlFor("over_cap.yaml", "over_cap.pgm");
    expectLoadError([&] { nbv::loadMapServerWorld(yaml); }, yaml, "a PGM image of 20000 x 20000 " + kOverCap);
    expectLoadError([&] { nbv::loadMapServerWorld(yaml); }, yaml, "over_cap.pgm");
}

TEST(HostileInput, APgmHeaderIsCheckedAgainstTheFileSize)
{
    writeTempFile("short_binary.pgm", "P5\n4000 4000\n255\n" + std::string(100, '\0'));
    const std::string binary = writeYamlFor("short_binary.yaml", "short_binary.pgm");
    expectLoadError([&] { nbv::loadMapServerWorld(binary); }, binary,
                    "image data is truncated (4000 x 4000 pixels need at least 16000000 bytes, the file has 100");
    writeTempFile("short_wide.pgm", "P5\n100 100\n65535\n" + std::string(10000, '\0'));  // two bytes a sample
    const std::string wide = writeYamlFor("short_wide.yaml", "short_wide.pgm");
    expectLoadError([&] { nbv::loadMapServerWorld(wide); }, wide, "need at least 20000 bytes, the file has 10000");
    writeTempFile("short_text.pgm", "P2\n100 100\n255\n0 0 0 0\n");
    const std::string text = writeYamlFor("short_text.yaml", "short_text.pgm");
    expectLoadError([&] { nbv::loadMapServerWorld(text); }, text, "need at least 19999 bytes");
}

TEST(HostileInput, APngHeaderIsCheckedAgainstTheCapAndTheFileSize)
{
    writeLyingPng("over_cap.png", 6000, 6000);
    const std::string over_cap = writeYamlFor("over_cap_png.yaml", "over_cap.png");
    expectLoadError([&] { nbv::loadMapServerWorld(over_cap); }, over_cap, "a PNG image of 6000 x 6000 " + kOverCap);
    // 16 M pixels are under the cap, but a file of some 80 bytes holds at most 8256 pixels a byte.
    writeLyingPng("lying.png", 4000, 4000);
    const std::string lying = writeYamlFor("lying_png.yaml", "lying.png");
    expectLoadError([&] { nbv::loadMapServerWorld(lying); }, lying, "PNG of 4000 x 4000 pixels is empty or larger");
}

TEST(HostileInput, AHouseExpoBoxOverTheCapIsRefused)
{
    const std::string path = writeTempFile(
        "km_box.json", R"({"verts": [[0,0],[999,0],[999,999],[0,999]], "bbox": {"min": [0,0], "max": [999,999]}})");
    expectLoadError([&] { nbv::loadHouseExpoWorld(path, 0.05); }, path, "19983 x 19983 " + kOverCap);
    // The same box at 0.5 m per cell is 2000 x 2000 cells, under the cap.
    EXPECT_EQ(nbv::loadHouseExpoWorld(path, 0.5).world.geometry().width(), 2000);
}

TEST(HostileInput, OriginsWithoutAFiniteGridNameTheKeys)
{
    writeTempFile("tiny.pgm", "P2\n4 3\n255\n0 0 0 0\n0 254 254 0\n0 0 0 0\n");
    for (const char *origin : {"[-0, 1e308, 78]", "[0, 1e308, 0]"})
    {
        const std::string yaml = writeYamlFor("far_origin.yaml", "tiny.pgm", origin);
        expectLoadError([&] { nbv::loadMapServerWorld(yaml); }, yaml, "'origin' and 'resolution' give no usable grid");
    }
    const std::string tiny_cells =
        writeTempFile("tiny_cells.yaml", "image: tiny.pgm\nresolution: 1e-300\norigin: [1e300, 0, 0.5]\n");
    expectLoadError([&] { nbv::loadMapServerWorld(tiny_cells); }, tiny_cells,
                    "'origin' and 'resolution' give no usable grid");
}

TEST(HostileInput, AnOctreeSliceOverTheCapIsRefused)
{
    // Two voxels 3 km apart at 0.1 m: a 30 000 x 30 000 cell slice.
    octomap::OcTree tree(0.1);
    tree.updateNode(octomap::point3d(-1500.0f, -1500.0f, 0.35f), false);
    tree.updateNode(octomap::point3d(1500.0f, 1500.0f, 0.35f), false);
    EXPECT_THROW(nbv::sliceOctreeWorld(tree, nbv::HeightBand{0.2, 0.5}), std::invalid_argument);
    const std::string path = testing::TempDir() + "/far_apart.bt";
    ASSERT_TRUE(tree.writeBinary(path));
    expectLoadError([&] { nbv::loadOctoMapWorld(path, nbv::HeightBand{0.2, 0.5}); }, path, kOverCap);
    expectLoadError([&] { nbv::OccupancyMap::load(path); }, path, "the map's extent of 30001 x 30001 " + kOverCap);
}

TEST(HostileInput, OctreeBandsAndLeavesAtTheKeyRangeEdgeAreSlicedWithinIt)
{
    // At 0.1 m the key range ends at +-3276.8 m; a band far beyond it sees what the band within it sees.
    octomap::OcTree tree(0.1);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            tree.updateNode(octomap::point3d(0.05f + 0.1f * i, 0.05f + 0.1f * j, 0.35f), false);
    const std::size_t free_cells = nbv::sliceOctreeWorld(tree, nbv::HeightBand{0.2, 0.5}).freeCellCount();
    EXPECT_EQ(nbv::sliceOctreeWorld(tree, nbv::HeightBand{-3000.0, 0.5}).freeCellCount(), free_cells);
    EXPECT_EQ(nbv::sliceOctreeWorld(tree, nbv::HeightBand{0.2, 5000.0}).freeCellCount(), free_cells);
    EXPECT_EQ(nbv::sliceOctreeWorld(tree, nbv::HeightBand{-1e300, 1e300}).freeCellCount(), free_cells);

    // Leaves in the last cells of the key space, whose far sides lie on its boundary.
    octomap::OcTree edge(0.1);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            edge.updateNode(octomap::point3d(3274.85f + 0.1f * i, 3274.85f + 0.1f * j, 3276.75f), false);
    const nbv::World world = nbv::sliceOctreeWorld(edge, nbv::HeightBand{3276.0, 3277.0});
    EXPECT_EQ(world.freeCellCount(), 400u);
}

TEST(HostileInput, ASidecarStartHeadingIsWrappedIntoOmplsRange)
{
    const std::string path = writeTempFile("yaw4.exploration.yaml", "start_pose: [1.25, 1.0, 4.0]\n");
    const nbv::MapDefaults defaults = nbv::loadMapDefaults(path);
    ASSERT_TRUE(defaults.start_pose);
    EXPECT_NEAR(defaults.start_pose->yaw_rad, 4.0 - 2.0 * nbv::kPi, 1e-12);
    const std::string pi = writeTempFile("yaw_pi.exploration.yaml", "start_pose: [1.25, 1.0, 3.141592653589793]\n");
    EXPECT_DOUBLE_EQ(nbv::loadMapDefaults(pi).start_pose->yaw_rad, -nbv::kPi);
    const std::string kept = writeTempFile("yaw_kept.exploration.yaml", "start_pose: [1.25, 1.0, 0.3]\n");
    EXPECT_EQ(nbv::loadMapDefaults(kept).start_pose->yaw_rad, 0.3);  // bit for bit
}
