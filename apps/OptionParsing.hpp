#pragma once

#include <string>
#include <vector>

#include "nbv/io/MapDefaults.hpp"
#include "nbv/io/OctoMapWorld.hpp"

namespace nbv_apps
{
/// Parsers for command-line values; each throws std::invalid_argument naming the option and the text it got.

/// A finite number, the whole text.
double parseNumber(const std::string &option, const std::string &text);
/// A whole number in [minimum, 4294967295].
unsigned int parseCount(const std::string &option, const std::string &text, unsigned int minimum);
/// Comma-separated items, empty ones dropped.
std::vector<std::string> splitList(const std::string &text);
/// Comma-separated numbers.
std::vector<double> parseNumbers(const std::string &option, const std::string &text);

/// Coverage thresholds: `A,B,...` in square metres, or `A%,B%,...` in percent of the observable area.
nbv::CoverageThresholds parseThresholds(const std::string &option, const std::string &text);
/// `MIN,MAX` heights in metres, MIN below MAX.
nbv::HeightBand parseHeightBand(const std::string &option, const std::string &text);
/// A number above zero.
double parsePositive(const std::string &option, const std::string &text);

/// Walks argv: next() gives the value that follows the current option, or throws naming the option.
class ArgumentCursor
{
public:
    ArgumentCursor(int argc, char **argv) : argc_(argc), argv_(argv) {}
    bool advance() { return ++index_ < argc_; }
    std::string option() const { return argv_[index_]; }
    std::string value();

private:
    int argc_;
    char **argv_;
    int index_{0};
};

}  // namespace nbv_apps
