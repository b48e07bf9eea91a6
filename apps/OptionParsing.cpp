#include "OptionParsing.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nbv_apps
{
double parseNumber(const std::string &option, const std::string &text)
{
    std::size_t used = 0;
    double value = 0.0;
    try
    {
        value = std::stod(text, &used);
    }
    catch (const std::exception &)
    {
        used = 0;
    }
    if (text.empty() || used != text.size() || !std::isfinite(value))
        throw std::invalid_argument(option + " expects a number, got '" + text + "'");
    return value;
}

unsigned int parseCount(const std::string &option, const std::string &text, unsigned int minimum)
{
    const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    const double value = digits && text.size() <= 10 ? std::stod(text) : -1.0;
    if (value < minimum || value > 4294967295.0)
        throw std::invalid_argument(option + " expects a whole number of at least " + std::to_string(minimum) +
                                    ", got '" + text + "'");
    return static_cast<unsigned int>(value);
}

std::vector<std::string> splitList(const std::string &text)
{
    std::vector<std::string> items;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        if (!item.empty())
            items.push_back(item);
    return items;
}

std::vector<double> parseNumbers(const std::string &option, const std::string &text)
{
    std::vector<double> values;
    for (const std::string &item : splitList(text))
        values.push_back(parseNumber(option, item));
    return values;
}

double parsePositive(const std::string &option, const std::string &text)
{
    const double value = parseNumber(option, text);
    if (!(value > 0.0))
        throw std::invalid_argument(option + " must be positive, got '" + text + "'");
    return value;
}

nbv::CoverageThresholds parseThresholds(const std::string &option, const std::string &text)
{
    std::vector<std::string> items = splitList(text);
    std::size_t percent = 0;
    for (std::string &item : items)
        if (!item.empty() && item.back() == '%')
        {
            item.pop_back();
            ++percent;
        }
    if (items.empty() || (percent != 0 && percent != items.size()))
        throw std::invalid_argument(option + " expects A,B,... (m^2) or A%,B%,... (percent), got '" + text + "'");
    std::vector<double> values;
    for (const std::string &item : items)
        values.push_back(parsePositive(option, item));
    if (percent == 0)
        return nbv::CoverageThresholds::squareMetres(values);
    for (double value : values)
        if (value > 100.0)
            throw std::invalid_argument(option + " percentages must not exceed 100, got '" + text + "'");
    return nbv::CoverageThresholds::percent(values);
}

nbv::HeightBand parseHeightBand(const std::string &option, const std::string &text)
{
    const std::vector<double> heights = parseNumbers(option, text);
    if (heights.size() != 2 || !(heights[0] < heights[1]))
        throw std::invalid_argument(option + " expects MIN,MAX with MIN below MAX, got '" + text + "'");
    return nbv::HeightBand{heights[0], heights[1]};
}

std::string ArgumentCursor::value()
{
    if (index_ + 1 >= argc_)
        throw std::invalid_argument(option() + " needs a value");
    return argv_[++index_];
}

}  // namespace nbv_apps
