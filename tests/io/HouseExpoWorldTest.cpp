#include <gtest/gtest.h>

#include <string>

#include "LoaderTestSupport.hpp"
#include "nbv/io/HouseExpoWorld.hpp"
#include "nbv/io/WorldLoader.hpp"

namespace
{
/// An L-shaped floor: a 2 x 1 m bar with a 1 x 1 m block on top of its left half (3 m^2).
const char *const kLShape = R"({"verts": [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]],
                                "bbox": {"min": [0, 0], "max": [2, 2]}, "room_num": 1})";

}  // namespace

TEST(HouseExpoWorld, FillsTheOutlineAndWallsEverythingElse)
{
    const nbv::WorldFile file = nbv::loadHouseExpoWorld(nbv_test::writeTempFile("l.json", kLShape), 0.1);
    EXPECT_EQ(file.world.freeCellCount(), 300u);
    EXPECT_FALSE(file.world.isWallAt(nbv::Position(0.5, 1.5)));
    EXPECT_FALSE(file.world.isWallAt(nbv::Position(1.5, 0.5)));
    EXPECT_TRUE(file.world.isWallAt(nbv::Position(1.5, 1.5)));    // the notch of the L
    EXPECT_TRUE(file.world.isWallAt(nbv::Position(-0.05, 0.5)));  // the border outside the box
}

TEST(HouseExpoWorld, TheCellSizeSetsTheRaster)
{
    const std::string path = nbv_test::writeTempFile("l_coarse.json", kLShape);
    EXPECT_EQ(nbv::loadHouseExpoWorld(path, 0.25).world.freeCellCount(), 48u);
    EXPECT_EQ(nbv::loadWorld(path, {0.5, std::nullopt}).world.freeCellCount(), 12u);
    EXPECT_THROW(nbv::loadHouseExpoWorld(path, 0.0), std::invalid_argument);
}

TEST(HouseExpoWorld, ReadsTheBundledPlan)
{
    const nbv::WorldFile plan = nbv::loadWorld(std::string(NBV_MAPS_DIR) + "/houseexpo_room_0000.json");
    const double free_m2 = plan.world.freeCellCount() * plan.world.geometry().cellArea();
    EXPECT_GT(free_m2, 50.0);  // four rooms inside a 10.1 x 8.1 m box
    EXPECT_LT(free_m2, 10.1 * 8.1);
}

TEST(HouseExpoWorld, NamesTheFileAndTheReasonForBadInput)
{
    const auto expectError = [](const std::string &name, const std::string &content, const std::string &fragment)
    {
        const std::string path = nbv_test::writeTempFile(name, content);
        nbv_test::expectLoadError([&] { nbv::loadHouseExpoWorld(path, 0.05); }, path, fragment);
    };
    nbv_test::expectLoadError([] { nbv::loadHouseExpoWorld("/nonexistent/plan.json", 0.05); }, "/nonexistent/plan.json",
                              "not found");
    expectError("truncated.json", R"({"verts": [[0, 0], [1, 0)", "not valid JSON");
    expectError("not_json.json", "P5\n1 1\n255\n",
                "not valid JSON: [json.exception.parse_error.101] parse error at line 1");
    expectError("no_verts.json", R"({"bbox": {"min": [0, 0], "max": [1, 1]}})", "missing 'verts'");
    expectError("two_verts.json", R"({"verts": [[0, 0], [1, 1]], "bbox": {"min": [0, 0], "max": [1, 1]}})",
                "at least 3");
    expectError("text_vertex.json",
                R"({"verts": [[0, 0], ["one", 0], [1, 1]], "bbox": {"min": [0, 0], "max": [1, 1]}})", "vertex 1");
    expectError("no_bbox.json", R"({"verts": [[0, 0], [1, 0], [1, 1]]})", "missing 'bbox'");
    expectError("flat_bbox.json", R"({"verts": [[0, 0], [1, 0], [1, 1]], "bbox": {"min": [0, 0], "max": [1, 0]}})",
                "max must lie above min");
    expectError("outside.json", R"({"verts": [[0, 0], [9, 0], [1, 1]], "bbox": {"min": [0, 0], "max": [1, 1]}})",
                "outside 'bbox'");
    expectError("huge.json", R"({"verts": [[0, 0], [1e6, 0], [1, 1e6]], "bbox": {"min": [0, 0], "max": [1e6, 1e6]}})",
                "larger than the cap");
    expectError("array.json", "[[0, 0], [1, 0], [1, 1]]", "missing 'verts'");
}

TEST(HouseExpoWorld, RefusesNumbersJsonDoesNotAllow)
{
    const auto expectRefused = [](const std::string &name, const std::string &number)
    {
        const std::string path = nbv_test::writeTempFile(
            name, R"({"verts": [[0, 0], [)" + number + R"(, 0], [1, 1]], "bbox": {"min": [0, 0], "max": [1, 1]}})");
        nbv_test::expectLoadError([&] { nbv::loadHouseExpoWorld(path, 0.05); }, path, "not valid JSON");
    };
    expectRefused("leading_zero.json", "01");
    expectRefused("hex.json", "-0x10");
    expectRefused("overflow.json", "1e999");
}

TEST(HouseExpoWorld, ReadsUnicodeEscapesInRoomNames)
{
    const std::string plan = R"({"verts": [[0, 0], [1, 0], [1, 1], [0, 1]], "bbox": {"min": [0, 0], "max": [1, 1]},
                                 "room_category": {"caf\u00e9": [[0, 0, 1, 1]]}, "id": "\u00e9t\u00e9"})";
    EXPECT_EQ(nbv::loadHouseExpoWorld(nbv_test::writeTempFile("unicode.json", plan), 0.1).world.freeCellCount(), 100u);
}

TEST(HouseExpoWorld, RefusesDeepNestingWithoutACrash)
{
    const std::string open = nbv_test::writeTempFile("deep_open.json", std::string(100000, '['));
    nbv_test::expectLoadError([&] { nbv::loadHouseExpoWorld(open, 0.05); }, open, "not valid JSON");
    const std::string closed =
        nbv_test::writeTempFile("deep_closed.json", std::string(100000, '[') + std::string(100000, ']'));
    nbv_test::expectLoadError([&] { nbv::loadHouseExpoWorld(closed, 0.05); }, closed, "missing 'verts'");
}
