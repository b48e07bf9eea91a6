// Gives every test process a temporary directory of its own: ctest runs the tests of one binary as parallel
// processes, and tests that wrote files of the same name into a shared testing::TempDir() raced each other.
// testing::TempDir() reads TEST_TMPDIR each time it is called, so setting it before main() is enough.

#include <stdlib.h>

#include <filesystem>
#include <string>

namespace
{
struct PrivateTempDir
{
    std::string path;

    PrivateTempDir()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "nbv_test_XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr)
            return;  // testing::TempDir() falls back to the shared directory
        path = pattern;
        setenv("TEST_TMPDIR", (path + "/").c_str(), 1);
    }
    ~PrivateTempDir()
    {
        std::error_code ignored;
        if (!path.empty())
            std::filesystem::remove_all(path, ignored);
    }
};

const PrivateTempDir kPrivateTempDir;

}  // namespace
