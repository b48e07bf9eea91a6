#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace nbv_test
{
/// A tool's option parser, `Parse(argc, argv, default_map)`, called with an argv made of the tool's name and the
/// arguments; the default map is "default.yaml".
template <auto Parse>
struct CommandLine
{
    static auto parse(std::vector<std::string> arguments)
    {
        arguments.insert(arguments.begin(), "tool");
        std::vector<const char *> argv;
        for (const std::string &argument : arguments)
            argv.push_back(argument.c_str());
        return Parse(static_cast<int>(argv.size()), argv.data(), "default.yaml");
    }

    /// Expects the parser to refuse `arguments` with std::invalid_argument whose message holds `fragment`.
    static void expectRefused(const std::vector<std::string> &arguments, const std::string &fragment)
    {
        try
        {
            parse(arguments);
            ADD_FAILURE() << "accepted " << arguments.front();
        }
        catch (const std::invalid_argument &error)
        {
            EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
                << "message: " << error.what() << ", expected: " << fragment;
        }
    }
};

}  // namespace nbv_test
