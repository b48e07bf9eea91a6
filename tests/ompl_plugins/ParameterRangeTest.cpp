#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "TestMaps.hpp"
#include "nbv_ompl/PlannerRegistry.hpp"
#include "nbv_ompl/base/ExplorationSpace.hpp"
#include "nbv_ompl/planners/ParameterRange.hpp"
#include "nbv_ompl/planners/RhNbv.hpp"

namespace
{
/// The ends of an OMPL range suggestion "low:step:high"; an end is empty when it is missing or not a number (an
/// open-ended range). Integer ranges are written without a decimal point, as OMPL does.
struct NumericRange
{
    std::optional<double> low;
    std::optional<double> high;
    bool integer{true};
};

std::optional<double> parseEnd(const std::string &text)
{
    try
    {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size())
            return value;
    }
    catch (const std::exception &)
    {
    }
    return std::nullopt;
}

/// The range `suggestion` describes, or nothing when it is not "low:step:high" (booleans "0,1", enumerations).
std::optional<NumericRange> parseRange(const std::string &suggestion)
{
    std::vector<std::string> fields;
    std::stringstream stream(suggestion);
    for (std::string field; std::getline(stream, field, ':');)
        fields.push_back(field);
    if (fields.size() != 3)
        return std::nullopt;
    NumericRange range;
    range.low = parseEnd(fields[0]);
    range.high = parseEnd(fields[2]);
    for (const std::string &field : fields)
        range.integer = range.integer && field.find_first_of(".eE") == std::string::npos;
    return range;
}

/// `value` as text that reads back exactly, so that "just beyond" stays beyond.
std::string exactText(double value)
{
    std::ostringstream text;
    text << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
    return text.str();
}

/// The nearest value past `end` in `direction` (+1 or -1): the next double, or the next integer.
double beyond(double end, bool integer, double direction)
{
    return integer ? end + direction : std::nextafter(end, direction * std::numeric_limits<double>::infinity());
}

/// Silences OMPL's warning for each refused value while a test runs.
struct QuietOmpl
{
    ompl::msg::LogLevel previous{ompl::msg::getLogLevel()};
    QuietOmpl() { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
    ~QuietOmpl() { ompl::msg::setLogLevel(previous); }
};

}  // namespace

// What keeps the advertised ranges (--list-planners, OMPL's ParamSet) and the setters' checks from drifting apart:
// for every numeric parameter of every planner, both ends of the declared range are accepted and the nearest values
// beyond them are refused.
TEST(ParameterRange, EveryDeclaredRangeIsWhatTheSetterAccepts)
{
    const QuietOmpl quiet;
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(nbv_test::filledRows(20, 20, '.')));
    const auto si = nbv_ompl::makeExplorationSpaceInformation(map, 0.2);
    for (const nbv_ompl::PlannerEntry &entry : nbv_ompl::plannerRegistry())
    {
        const auto planner = nbv_ompl::createPlanner(entry.name, si, map);
        ompl::base::ParamSet &params = planner->params();
        int numeric = 0;
        for (const auto &[name, param] : params.getParams())
        {
            const std::optional<NumericRange> range = parseRange(param->getRangeSuggestion());
            if (!range)
                continue;
            ++numeric;
            const std::string where = entry.name + "." + name + " (" + param->getRangeSuggestion() + ")";
            if (range->low)
            {
                EXPECT_TRUE(params.setParam(name, exactText(*range->low))) << where << ": low end refused";
                // An unsigned parameter cannot be set below 0 at all (OMPL would wrap "-1" round to a huge value).
                if (!range->integer || *range->low >= 1.0)
                {
                    EXPECT_FALSE(params.setParam(name, exactText(beyond(*range->low, range->integer, -1.0))))
                        << where << ": a value below the low end accepted";
                }
            }
            if (range->high)
            {
                EXPECT_TRUE(params.setParam(name, exactText(*range->high))) << where << ": high end refused";
                EXPECT_FALSE(params.setParam(name, exactText(beyond(*range->high, range->integer, 1.0))))
                    << where << ": a value above the high end accepted";
            }
        }
        EXPECT_GT(numeric, 0) << entry.name << " declares no numeric range";
    }
}

TEST(ParameterRange, WritesOmplRangeSuggestions)
{
    EXPECT_EQ((nbv_ompl::ParameterRange<double>{"range", 0.1, 0.1, 10.0}.text()), "0.1:0.1:10.");
    EXPECT_EQ((nbv_ompl::ParameterRange<double>{"overshoot", 0.0, 0.05, 2.0}.text()), "0.:0.05:2.");
    EXPECT_EQ((nbv_ompl::ParameterRange<unsigned int>{"query_iterations", 0, 100, 1000000}.text()), "0:100:1000000");
}

TEST(ParameterRange, NamesParameterValueAndRange)
{
    const nbv_ompl::ParameterRange<double> range{"range", 0.1, 0.1, 10.0};
    EXPECT_NO_THROW(range.require(0.1));
    EXPECT_NO_THROW(range.require(10.0));
    EXPECT_THROW(range.require(std::nan("")), std::invalid_argument);
    try
    {
        range.require(-3.0);
        FAIL();
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_STREQ(error.what(), "parameter range must lie in [0.1, 10], got -3");
    }
}

// A C++ host that calls the setters directly, not through OMPL's ParamSet, is checked too.
TEST(ParameterRange, SettersCheckDirectCalls)
{
    const auto map = std::make_shared<nbv::OccupancyMap>(nbv_test::mapFromRows(nbv_test::filledRows(20, 20, '.')));
    nbv_ompl::RhNbv planner(nbv_ompl::makeExplorationSpaceInformation(map, 0.2), map);
    EXPECT_THROW(planner.setRange(0.0), std::invalid_argument);
    EXPECT_THROW(planner.setMaxIterations(0), std::invalid_argument);
    EXPECT_THROW(planner.setUnknownWeight(-1.0), std::invalid_argument);
    EXPECT_THROW(planner.setFreeWeight(101.0), std::invalid_argument);
    EXPECT_THROW(planner.setOccupiedWeight(-0.5), std::invalid_argument);
    planner.setOccupiedWeight(2.0);
    EXPECT_EQ(planner.getOccupiedWeight(), 2.0);
    EXPECT_EQ(planner.getUnknownWeight(), 1.0);  // a refused value leaves the old one
}
