#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <fstream>
#include <sstream>

#include "LoaderTestSupport.hpp"
#include "nbv/io/OctoMapWorld.hpp"
#include "nbv/io/WorldLoader.hpp"

namespace
{
constexpr double kResolution = 0.1;

void setVoxel(octomap::OcTree &tree, double x, double y, double z, bool occupied)
{
    tree.updateNode(octomap::point3d(float(x), float(y), float(z)), occupied);
}

/// A 1 x 1 m floor at 0.1 m: free voxels at z 0.35 everywhere except the column at x 0.55 (unknown in the band),
/// an occupied voxel in the band at (0.25, 0.25), and an occupied voxel above the band at (0.75, 0.75).
octomap::OcTree testTree()
{
    octomap::OcTree tree(kResolution);
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            if (i != 5)
                setVoxel(tree, 0.05 + i * kResolution, 0.05 + j * kResolution, 0.35, false);
    setVoxel(tree, 0.25, 0.25, 0.25, true);
    setVoxel(tree, 0.75, 0.75, 1.55, true);
    return tree;
}

}  // namespace

TEST(OctoMapWorld, CellsAreWallsUnlessOnlyFreeVoxelsLieInTheBand)
{
    const nbv::World world = nbv::sliceOctreeWorld(testTree(), nbv::HeightBand{0.2, 0.5});
    EXPECT_NEAR(world.geometry().resolution(), kResolution, 1e-9);
    EXPECT_FALSE(world.isWallAt(nbv::Position(0.05, 0.05)));
    EXPECT_TRUE(world.isWallAt(nbv::Position(0.25, 0.25)));   // occupied in the band
    EXPECT_TRUE(world.isWallAt(nbv::Position(0.55, 0.45)));   // nothing known in the band
    EXPECT_FALSE(world.isWallAt(nbv::Position(0.75, 0.75)));  // occupied only above the band
    EXPECT_EQ(world.freeCellCount(), 89u);
}

TEST(OctoMapWorld, ABandBelowTheFloorVoxelsSeesTheWallOnly)
{
    // z 0.2 .. 0.29 holds only the occupied voxel at z 0.25: nothing is free.
    EXPECT_THROW(nbv::sliceOctreeWorld(testTree(), nbv::HeightBand{0.2, 0.29}), std::invalid_argument);
}

TEST(OctoMapWorld, RefusesEmptyOrMisplacedBands)
{
    const octomap::OcTree tree = testTree();
    EXPECT_THROW(nbv::sliceOctreeWorld(tree, nbv::HeightBand{0.5, 0.2}), std::invalid_argument);
    EXPECT_THROW(nbv::sliceOctreeWorld(tree, nbv::HeightBand{5.0, 6.0}), std::invalid_argument);
    EXPECT_THROW(nbv::sliceOctreeWorld(octomap::OcTree(0.1), nbv::HeightBand{}), std::invalid_argument);
}

TEST(OctoMapWorld, LoadsBinaryAndFullFilesAlike)
{
    octomap::OcTree tree = testTree();
    const std::string bt = testing::TempDir() + "/floor.bt", ot = testing::TempDir() + "/floor.ot";
    ASSERT_TRUE(tree.writeBinary(bt));
    ASSERT_TRUE(tree.write(ot));
    const nbv::WorldFile binary = nbv::loadWorld(bt, {std::nullopt, nbv::HeightBand{0.2, 0.5}});
    const nbv::WorldFile full = nbv::loadOctoMapWorld(ot, nbv::HeightBand{0.2, 0.5});
    EXPECT_EQ(binary.world.freeCellCount(), 89u);
    EXPECT_EQ(full.world.freeCellCount(), 89u);
}

TEST(OctoMapWorld, ALoweredCellCapRefusesALargerSliceNamingTheFile)
{
    const std::string path = testing::TempDir() + "/capped.bt";
    ASSERT_TRUE(testTree().writeBinary(path));
    const nbv::HeightBand band{0.2, 0.5};
    // The floor is 10 x 10 cells: a cap of exactly that loads it, one cell less refuses it.
    EXPECT_EQ(nbv::loadOctoMapWorld(path, band, 100).world.freeCellCount(), 89u);
    nbv_test::expectLoadError([&] { nbv::loadOctoMapWorld(path, band, 99); }, path,
                              "the slice of 10 x 10 cells is larger than the cap of 99 cells on a world");
    EXPECT_THROW(nbv::sliceOctreeWorld(testTree(), band, 99), std::invalid_argument);
}

TEST(OctoMapWorld, ReadsTheBundledBuildingWithItsSidecarBand)
{
    const nbv::WorldFile geb079 = nbv::loadWorld(std::string(NBV_MAPS_DIR) + "/geb079.bt");
    ASSERT_TRUE(geb079.defaults.slice_min_z_m.has_value());
    EXPECT_NEAR(geb079.world.geometry().resolution(), 0.08, 1e-6);
    const double free_m2 = geb079.world.freeCellCount() * geb079.world.geometry().cellArea();
    EXPECT_GT(free_m2, 150.0);  // the corridor alone is some 37 x 2 m; rooms add the rest
    EXPECT_LT(free_m2, 600.0);
}

TEST(OctoMapWorld, NamesTheFileAndTheReasonForBadInput)
{
    const nbv::HeightBand band{0.2, 0.5};
    const auto expectError = [&](const std::string &path, const std::string &fragment)
    { nbv_test::expectLoadError([&] { nbv::loadOctoMapWorld(path, band); }, path, fragment); };
    expectError("/nonexistent/world.bt", "not found");
    expectError(nbv_test::writeTempFile("magic.bt", "# Not an octree\nhello\n"), "not an OctoMap binary");
    expectError(nbv_test::writeTempFile("magic.ot", "garbage"), "not an OctoMap (.ot)");
    octomap::OcTree tree = testTree();
    std::ostringstream bytes;
    tree.writeBinary(bytes);
    const std::string whole = bytes.str();
    expectError(nbv_test::writeTempFile("cut.bt", whole.substr(0, whole.size() / 2)), "truncated");
    // OctoMap's .ot reader alone does not notice the end of the data: the loader must.
    std::ostringstream full_bytes;
    tree.write(full_bytes);
    const std::string full = full_bytes.str();
    expectError(nbv_test::writeTempFile("cut.ot", full.substr(0, full.size() / 2)), "not an OctoMap (.ot) file");
    expectError(nbv_test::writeTempFile("empty.bt", ""), "not an OctoMap binary");
    const std::string high = testing::TempDir() + "/high.bt";
    tree.writeBinary(high);
    nbv_test::expectLoadError([&] { nbv::loadOctoMapWorld(high, nbv::HeightBand{7.0, 8.0}); }, high, "outside");
}
