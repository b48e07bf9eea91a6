#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace nbv_test
{
/// Calls `parse(argc, argv, default_map)` with the tool's name and `arguments` as argv.
template <typename Parse>
auto parseArguments(Parse parse, std::vector<std::string> arguments)
{
    arguments.insert(arguments.begin(), "tool");
    std::vector<const char *> argv;
    for (const std::string &argument : arguments)
        argv.push_back(argument.c_str());
    return parse(static_cast<int>(argv.size()), argv.data(), "default.yaml");
}

/// Expects `parse` to refuse `arguments` with std::invalid_argument whose message holds `fragment`.
template <typename Parse>
void expectRefused(Parse parse, const std::vector<std::string> &arguments, const std::string &fragment)
{
    try
    {
        parseArguments(parse, arguments);
        ADD_FAILURE() << "accepted " << arguments.front();
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
            << "message: " << error.what() << ", expected: " << fragment;
    }
}

}  // namespace nbv_test
