#include "nbv/sim/CoverageThresholds.hpp"

#include <sstream>

namespace nbv
{
namespace
{
std::string formatValue(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

}  // namespace

CoverageThresholds CoverageThresholds::squareMetres(std::vector<double> areas_m2)
{
    return CoverageThresholds{Unit::SquareMetres, std::move(areas_m2)};
}

CoverageThresholds CoverageThresholds::percent(std::vector<double> percentages)
{
    return CoverageThresholds{Unit::PercentOfObservable, std::move(percentages)};
}

std::vector<double> CoverageThresholds::areas(double observable_area_m2) const
{
    std::vector<double> result;
    for (double value : values)
        result.push_back(unit == Unit::SquareMetres ? value : value / 100.0 * observable_area_m2);
    return result;
}

std::string CoverageThresholds::label(std::size_t i) const
{
    return formatValue(values.at(i)) + (unit == Unit::SquareMetres ? " m^2" : " %");
}

std::string CoverageThresholds::columnLabel(std::size_t i) const
{
    std::string text = formatValue(values.at(i));
    for (char &c : text)
        if (c == '.')
            c = '_';
    return unit == Unit::SquareMetres ? text : text + "pct";
}

}  // namespace nbv
