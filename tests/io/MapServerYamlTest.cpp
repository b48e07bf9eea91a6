// map_server YAML files as real tools write them: each must load as ROS map_server and Nav2's map_io load it, or be
// refused naming the file and the key.

#include <gtest/gtest.h>

#include <string>

#include "LoaderTestSupport.hpp"
#include "nbv/io/MapServerLoader.hpp"

using nbv::Index;

namespace
{
/// Writes a 2 x 1 image (left pixel white, right black) once and `yaml` beside it as `name`.
nbv::WorldFile load(const std::string &name, const std::string &yaml)
{
    nbv_test::writeTempFile("two.pgm", "P2\n2 1\n255\n255 0\n");
    return nbv::loadMapServerWorld(nbv_test::writeTempFile(name, yaml));
}

void expectRefused(const std::string &name, const std::string &yaml, const std::string &fragment)
{
    nbv_test::writeTempFile("two.pgm", "P2\n2 1\n255\n255 0\n");
    const std::string path = nbv_test::writeTempFile(name, yaml);
    nbv_test::expectLoadError([&] { nbv::loadMapServerWorld(path); }, path, fragment);
}

}  // namespace

TEST(MapServerYaml, ANestedKeyDoesNotReplaceATopLevelOne)
{
    const nbv::WorldFile file = load("nested.yaml",
                                     "image: two.pgm\nresolution: 0.05\nmetadata:\n  resolution: 0.5\n"
                                     "  origin: [9, 9, 0]\norigin: [0, 0, 0]\n");
    EXPECT_DOUBLE_EQ(file.world.geometry().resolution(), 0.05);
    EXPECT_DOUBLE_EQ(file.world.geometry().origin().x(), 0.0);
}

TEST(MapServerYaml, ReadsBlockAndMultiLineFlowLists)
{
    const nbv::WorldFile block = load("block.yaml", "image: two.pgm\nresolution: 0.5\norigin:\n  - 1\n  - 2\n  - 0\n");
    EXPECT_DOUBLE_EQ(block.world.geometry().origin().x(), 1.0);
    EXPECT_DOUBLE_EQ(block.world.geometry().origin().y(), 2.0);
    const nbv::WorldFile flow =
        load("flow.yaml", "image: two.pgm\nresolution: 0.5\norigin: [\n  -1.5,\n  2,\n  0\n]\n");
    EXPECT_DOUBLE_EQ(flow.world.geometry().origin().x(), -1.5);
}

TEST(MapServerYaml, WarnsOfAKeyNeitherMapServerNorTheSidecarKnowsAndLoadsTheMap)
{
    testing::internal::CaptureStderr();
    const nbv::WorldFile file = load("misspelt.yaml",
                                     "image: two.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nocupied_thresh: 0.9\n"
                                     "free_thresh: 0.2\nstart_pose: [0.25, 0.25, 0]\n");
    const std::string warnings = testing::internal::GetCapturedStderr();
    EXPECT_NE(warnings.find("misspelt.yaml: key 'ocupied_thresh' is neither a map_server key"), std::string::npos)
        << warnings;
    // The misspelling leaves the real key missing, which map_server and Nav2 refuse: said too.
    EXPECT_NE(warnings.find("misspelt.yaml: no 'occupied_thresh' (ROS map_server and Nav2 refuse a map without it)"),
              std::string::npos)
        << warnings;
    EXPECT_EQ(warnings.find("start_pose"), std::string::npos) << "an exploration default is a known key";
    EXPECT_EQ(warnings.find("resolution"), std::string::npos);
    EXPECT_FALSE(file.world.isWall(Index(0, 0)));
}

TEST(MapServerYaml, ReadsNegateAsABoolean)
{
    const std::string head = "image: two.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n";
    EXPECT_FALSE(load("negate_false.yaml", head + "negate: false\n").world.isWall(Index(0, 0)));
    EXPECT_TRUE(load("negate_true.yaml", head + "negate: true\n").world.isWall(Index(0, 0)));
    EXPECT_TRUE(load("negate_one.yaml", head + "negate: 1\n").world.isWall(Index(0, 0)));
    expectRefused("negate_maybe.yaml", head + "negate: maybe\n", "'negate' must be true, false, 0 or 1");
}

TEST(MapServerYaml, ReadsAQuotedMode)
{
    const std::string head = "image: two.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n";
    EXPECT_EQ(load("trinary.yaml", head + "mode: \"trinary\"\n").world.freeCellCount(), 1u);
    // In raw mode 255 is map_server's "unknown" and 0 is free: the quoted mode is honoured, not read as text.
    EXPECT_TRUE(load("raw.yaml", head + "mode: 'raw'\n").world.isWall(Index(0, 0)));
}

TEST(MapServerYaml, AHashInsideAQuotedImagePathIsNotAComment)
{
    nbv_test::writeTempFile("a#b.pgm", "P2\n1 1\n255\n255\n");
    const nbv::WorldFile file =
        load("hash.yaml", "image: \"a#b.pgm\"  # the image\nresolution: 0.5\norigin: [0, 0, 0]\n");
    EXPECT_EQ(file.world.geometry().width(), 1);
}

TEST(MapServerYaml, ReadsDocumentMarkers)
{
    const nbv::WorldFile file = load("markers.yaml", "---\nimage: two.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n...\n");
    EXPECT_EQ(file.world.geometry().width(), 2);
}

TEST(MapServerYaml, ReadsAByteOrderMark)
{
    const nbv::WorldFile file = load("bom.yaml", "\xEF\xBB\xBFimage: two.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n");
    EXPECT_DOUBLE_EQ(file.world.geometry().resolution(), 0.5);
}

TEST(MapServerYaml, ReadsAFlowMapping)
{
    const nbv::WorldFile file =
        load("flow_mapping.yaml", "{image: two.pgm, resolution: 0.05, origin: [1, 0, 0], negate: 0}\n");
    EXPECT_DOUBLE_EQ(file.world.geometry().resolution(), 0.05);
    EXPECT_DOUBLE_EQ(file.world.geometry().origin().x(), 1.0);
}

TEST(MapServerYaml, ReadsQuotedKeys)
{
    const nbv::WorldFile file =
        load("quoted_keys.yaml", "\"image\": two.pgm\n\"resolution\": 0.05\n'origin': [0, 0, 0]\n");
    EXPECT_DOUBLE_EQ(file.world.geometry().resolution(), 0.05);
}

TEST(MapServerYaml, RefusesAListWhereANumberIsExpected)
{
    expectRefused("list_resolution.yaml", "image: two.pgm\nresolution: [0.05]\norigin: [0, 0, 0]\n",
                  "'resolution' must be a number, got a list");
}

TEST(MapServerYaml, RefusesANonNumericResolution)
{
    expectRefused("text_resolution.yaml", "image: two.pgm\nresolution: 5cm\norigin: [0, 0, 0]\n",
                  "'resolution' must be a number, got '5cm'");
    expectRefused("text_origin.yaml", "image: two.pgm\nresolution: 0.05\norigin: [0, zero, 0]\n",
                  "item 1 of 'origin' must be a number, got 'zero'");
}

TEST(MapServerYaml, RefusesNanAndInfinity)
{
    expectRefused("nan.yaml", "image: two.pgm\nresolution: .nan\norigin: [0, 0, 0]\n",
                  "'resolution' must be a finite number");
    expectRefused("inf.yaml", "image: two.pgm\nresolution: 0.05\norigin: [0, -.inf, 0]\n",
                  "item 1 of 'origin' must be a finite number");
    expectRefused("thresh_inf.yaml", "image: two.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: .inf\n",
                  "'free_thresh' must be a finite number");
}

TEST(MapServerYaml, RefusesAMappingWhereAScalarIsExpected)
{
    expectRefused("map_image.yaml", "image:\n  path: two.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
                  "'image' must be text, got a mapping");
    expectRefused("map_mode.yaml", "image: two.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: {raw: 1}\n",
                  "'mode' must be text, got a mapping");
    expectRefused("map_origin.yaml", "image: two.pgm\nresolution: 0.05\norigin: {x: 0, y: 0, yaw: 0}\n",
                  "'origin' must be a list like [a, b], got a mapping");
}

TEST(MapServerYaml, RefusesMalformedYamlAndRepeatedKeys)
{
    expectRefused("malformed.yaml", "image: two.pgm\nresolution: [0.05\norigin: [0, 0, 0]\n", "not valid YAML at line");
    expectRefused("twice.yaml", "image: two.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nresolution: 0.5\n",
                  "key 'resolution' appears twice");
    expectRefused("list.yaml", "- image: two.pgm\n", "expected top-level 'key: value' pairs, got a list");
}
