#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "nbv/common/AtomicFile.hpp"

namespace
{
std::string contentOf(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

/// The names in `folder`, to see that no temporary file was left.
std::vector<std::string> namesIn(const std::string &folder)
{
    std::vector<std::string> names;
    for (const auto &entry : std::filesystem::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    return names;
}

std::string freshFolder(const std::string &name)
{
    const std::string folder = testing::TempDir() + "/" + name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

}  // namespace

TEST(AtomicFile, WritesAndReplacesAFileWhole)
{
    const std::string folder = freshFolder("atomic_write");
    const std::string path = folder + "/log.txt";
    nbv::writeFileAtomically(path, "first\n");
    EXPECT_EQ(contentOf(path), "first\n");
    const std::string binary("a\0b\n", 4);
    nbv::writeFileAtomically(path, binary);
    EXPECT_EQ(contentOf(path), binary);
    EXPECT_EQ(namesIn(folder), std::vector<std::string>{"log.txt"}) << "no temporary file is left";
}

TEST(AtomicFile, FollowsASymbolicLink)
{
    const std::string folder = freshFolder("atomic_link");
    nbv::writeFileAtomically(folder + "/target.txt", "old");
    std::filesystem::create_symlink(folder + "/target.txt", folder + "/link.txt");
    nbv::writeFileAtomically(folder + "/link.txt", "new");
    EXPECT_TRUE(std::filesystem::is_symlink(folder + "/link.txt"));
    EXPECT_EQ(contentOf(folder + "/target.txt"), "new");
}

TEST(AtomicFile, RefusesWithTheReasonAndLeavesTheOldFile)
{
    const std::string folder = freshFolder("atomic_refuse");
    try
    {
        nbv::writeFileAtomically(folder + "/missing/log.txt", "x");
        FAIL() << "a missing folder must be refused";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find(folder + "/missing/log.txt"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("No such file or directory"), std::string::npos) << error.what();
    }
    std::filesystem::create_directories(folder + "/a_folder");
    EXPECT_THROW(nbv::writeFileAtomically(folder + "/a_folder", "x"), std::runtime_error);
    EXPECT_TRUE(std::filesystem::is_directory(folder + "/a_folder"));
}

TEST(AtomicFile, WritesADeviceInPlaceAndSaysWhenItIsFull)
{
    struct stat before;
    ASSERT_EQ(::stat("/dev/full", &before), 0);
    try
    {
        nbv::writeFileAtomically("/dev/full", "x");
        FAIL() << "/dev/full takes no bytes";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find("No space left on device"), std::string::npos) << error.what();
    }
    struct stat after;
    ASSERT_EQ(::stat("/dev/full", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode)) << "the device is still a device";
    EXPECT_NO_THROW(nbv::writeFileAtomically("/dev/null", "x"));
}
