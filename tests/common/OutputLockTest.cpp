#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

#include "nbv/common/OutputLock.hpp"

TEST(OutputLock, RefusesASecondRunUntilTheFirstIsDone)
{
    const std::string path = testing::TempDir() + "/outputs.lock";
    std::optional<nbv::OutputLock> first;
    first.emplace(path, "the outputs");
    try
    {
        nbv::OutputLock second(path, "the outputs in 'out'");
        FAIL() << "a second lock on the same file must be refused";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find("another run is writing the outputs in 'out'"), std::string::npos)
            << error.what();
    }
    first.reset();
    EXPECT_NO_THROW(nbv::OutputLock(path, "the outputs")) << "released with the first";
}

TEST(OutputLock, NamesALockFileItCannotMake)
{
    try
    {
        nbv::OutputLock lock(testing::TempDir() + "/no_such_folder/outputs.lock", "the outputs");
        FAIL() << "a lock in a missing folder must be refused";
    }
    catch (const std::runtime_error &error)
    {
        EXPECT_NE(std::string(error.what()).find("no_such_folder/outputs.lock"), std::string::npos) << error.what();
    }
}
