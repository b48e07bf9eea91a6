#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace nbv_test
{
/// Writes `content` to a file under the test's temporary directory and returns its path.
inline std::string writeTempFile(const std::string &name, const std::string &content)
{
    const std::string path = testing::TempDir() + "/" + name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
}

/// Expects `load` to throw std::runtime_error whose message holds `fragment` and `path`.
inline void expectLoadError(const std::function<void()> &load, const std::string &path, const std::string &fragment)
{
    try
    {
        load();
        ADD_FAILURE() << "expected an error containing '" << fragment << "' for " << path;
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    }
}

}  // namespace nbv_test
