#include <gtest/gtest.h>

#include <filesystem>

#include "LoaderTestSupport.hpp"
#include "nbv/io/MapDefaults.hpp"
#include "nbv/io/WorldLoader.hpp"

using nbv::CoverageThresholds;

namespace
{
/// Expects the sidecar `content`, written as `name`, to be refused with `fragment` and its path in the message.
void expectError(const std::string &name, const std::string &content, const std::string &fragment)
{
    const std::string path = nbv_test::writeTempFile(name, content);
    nbv_test::expectLoadError([&] { nbv::loadMapDefaults(path); }, path, fragment);
}

}  // namespace

TEST(CoverageThresholds, ConvertsPercentagesOfTheObservableArea)
{
    const CoverageThresholds relative = CoverageThresholds::percent({50.0, 90.0});
    EXPECT_EQ(relative.areas(200.0), (std::vector<double>{100.0, 180.0}));
    EXPECT_EQ(relative.label(1), "90 %");
    EXPECT_EQ(relative.columnLabel(1), "90pct");
    const CoverageThresholds absolute = CoverageThresholds::squareMetres({120.0, 2.5});
    EXPECT_EQ(absolute.areas(200.0), (std::vector<double>{120.0, 2.5}));
    EXPECT_EQ(absolute.label(0), "120 m^2");
    EXPECT_EQ(absolute.columnLabel(1), "2_5");
}

TEST(MapDefaults, TheSidecarSitsBesideTheMap)
{
    EXPECT_EQ(nbv::sidecarPathFor("maps/geb079.bt"), "maps/geb079.exploration.yaml");
    EXPECT_EQ(nbv::sidecarPathFor("a/b.c/maze.yaml"), "a/b.c/maze.exploration.yaml");
}

TEST(MapDefaults, ReadsEveryKey)
{
    const nbv::MapDefaults defaults = nbv::loadMapDefaults(
        nbv_test::writeTempFile("all.exploration.yaml",
                                "start_pose: [1, 2, 0.5]\ncoverage_thresholds_percent: [30, 60]\n"
                                "time_limit_s: 1800  # larger map\ncell_size_m: 0.1\nslice_min_z_m: 0.1\n"
                                "slice_max_z_m: 0.4\n"));
    ASSERT_TRUE(defaults.start_pose && defaults.thresholds && defaults.time_limit_s && defaults.cell_size_m);
    EXPECT_DOUBLE_EQ(defaults.start_pose->y_m, 2.0);
    EXPECT_EQ(defaults.thresholds->unit, CoverageThresholds::Unit::PercentOfObservable);
    EXPECT_DOUBLE_EQ(*defaults.time_limit_s, 1800.0);
    EXPECT_DOUBLE_EQ(*defaults.slice_max_z_m, 0.4);
}

TEST(MapDefaults, TheSidecarOverridesKeysInAMapServerYaml)
{
    const std::string dir = testing::TempDir() + "/sidecar";
    std::filesystem::create_directories(dir);
    nbv_test::writeTempFile("sidecar/room.pgm", "P2\n1 1\n255\n255\n");
    nbv_test::writeTempFile("sidecar/room.yaml",
                            "image: room.pgm\nresolution: 1\norigin: [0, 0, 0]\n"
                            "start_pose: [0.5, 0.5, 0]\ntime_limit_s: 100\n");
    nbv_test::writeTempFile("sidecar/room.exploration.yaml", "time_limit_s: 250\n");
    const nbv::WorldFile file = nbv::loadWorld(dir + "/room.yaml");
    EXPECT_DOUBLE_EQ(*file.defaults.time_limit_s, 250.0);
    EXPECT_DOUBLE_EQ(file.defaults.start_pose->x_m, 0.5);
    EXPECT_FALSE(file.defaults.thresholds.has_value());
}

TEST(MapDefaults, NamesTheFileAndTheReasonForBadValues)
{
    expectError("typo.yaml", "time_limit: 100\n", "unknown key 'time_limit'");
    expectError("both.yaml", "coverage_thresholds_m2: [1]\ncoverage_thresholds_percent: [50]\n", "not both");
    expectError("percent.yaml", "coverage_thresholds_percent: [50, 120]\n", "(0, 100]");
    expectError("negative.yaml", "coverage_thresholds_m2: [-5]\n", "positive");
    expectError("empty.yaml", "coverage_thresholds_m2: []\n", "non-empty");
    expectError("time.yaml", "time_limit_s: soon\n", "must be a number");
    expectError("zero_time.yaml", "time_limit_s: 0\n", "positive");
    expectError("pose.yaml", "start_pose: [1, 2]\n", "[x, y, yaw]");
    expectError("cell.yaml", "cell_size_m: -1\n", "positive");
}

TEST(MapDefaults, ReadsBlockListsAndFlowMappings)
{
    const nbv::MapDefaults block = nbv::loadMapDefaults(nbv_test::writeTempFile(
        "block.exploration.yaml",
        "---\nstart_pose:\n  - 1\n  - 2\n  - 0.5\ncoverage_thresholds_m2: [\n  10,\n  20\n]\n"));
    ASSERT_TRUE(block.start_pose && block.thresholds);
    EXPECT_DOUBLE_EQ(block.start_pose->yaw_rad, 0.5);
    EXPECT_EQ(block.thresholds->values, (std::vector<double>{10.0, 20.0}));
    const nbv::MapDefaults flow = nbv::loadMapDefaults(
        nbv_test::writeTempFile("flow.exploration.yaml", "{\"time_limit_s\": 300, cell_size_m: 0.1}\n"));
    EXPECT_DOUBLE_EQ(*flow.time_limit_s, 300.0);
    EXPECT_DOUBLE_EQ(*flow.cell_size_m, 0.1);
}

TEST(MapDefaults, AnEmptySidecarHasNoDefaults)
{
    const nbv::MapDefaults defaults =
        nbv::loadMapDefaults(nbv_test::writeTempFile("empty.exploration.yaml", "# nothing to say yet\n"));
    EXPECT_FALSE(defaults.start_pose || defaults.thresholds || defaults.time_limit_s || defaults.cell_size_m);
}

TEST(MapDefaults, RefusesWrongTypesNamingTheKey)
{
    expectError("list_time.yaml", "time_limit_s: [100]\n", "'time_limit_s' must be a number, got a list");
    expectError("map_pose.yaml", "start_pose: {x: 1, y: 2, yaw: 0}\n", "'start_pose' must be a list");
    expectError("text_pose.yaml", "start_pose: [1, two, 0]\n", "item 1 of 'start_pose' must be a number");
    expectError("nan_cell.yaml", "cell_size_m: .nan\n", "'cell_size_m' must be a finite number");
    expectError("inf_slice.yaml", "slice_max_z_m: .inf\n", "'slice_max_z_m' must be a finite number");
    expectError("nested_unknown.yaml", "time_limit_s: 10\nextras:\n  time_limit_s: 20\n", "unknown key 'extras'");
}

TEST(MapDefaults, ReadsTheStartsOfATeam)
{
    const nbv::MapDefaults defaults = nbv::loadMapDefaults(nbv_test::writeTempFile(
        "team.exploration.yaml", "start_pose: [1, 1, 0]\nstart_poses:\n  - [2, 1, 0]\n  - [3, 1, 7]\n"));
    ASSERT_EQ(defaults.start_poses.size(), 2u);
    EXPECT_DOUBLE_EQ(defaults.start_poses[1].x_m, 3.0);
    EXPECT_LT(defaults.start_poses[1].yaw_rad, 3.2);  // wrapped
    expectError("flat.exploration.yaml", "start_poses: [1, 2, 3]\n", "item 0 of 'start_poses' must be a list");
    expectError("short.exploration.yaml", "start_poses: [[1, 2]]\n", "item 0 of 'start_poses' must be [x, y, yaw]");
    expectError("empty.exploration.yaml", "start_poses: []\n", "'start_poses' must be a non-empty list");
    expectError("word.exploration.yaml", "start_poses: [[1, a, 0]]\n", "item 0 of 'start_poses' must be a number");
}
