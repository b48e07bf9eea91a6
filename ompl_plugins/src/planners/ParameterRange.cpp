#include "nbv_ompl/planners/ParameterRange.hpp"

#include <charconv>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace nbv_ompl
{
namespace
{
/// The shortest text that reads back as `value`, with a decimal point: 0.1 is "0.1" (not "0.10000000000000001") and
/// 10 is "10.", as OMPL's own planners write double ranges.
std::string rangeNumber(double value)
{
    char buffer[32];
    const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    if (result.ec != std::errc())
        throw std::logic_error("cannot format a parameter range");  // 32 characters hold any double
    std::string text(buffer, result.ptr);
    if (text.find_first_of(".en") == std::string::npos)  // no point, exponent, "inf" or "nan" yet
        text += '.';
    return text;
}

std::string rangeNumber(unsigned int value)
{
    return std::to_string(value);
}

}  // namespace

template <typename T>
std::string ParameterRange<T>::text() const
{
    return rangeNumber(low) + ':' + rangeNumber(step) + ':' + rangeNumber(high);
}

template <typename T>
void ParameterRange<T>::require(T value) const
{
    if (value >= low && value <= high)  // false for NaN too
        return;
    std::ostringstream message;
    message << "parameter " << name << " must lie in [" << low << ", " << high << "], got " << value;
    throw std::invalid_argument(message.str());
}

template struct ParameterRange<double>;
template struct ParameterRange<unsigned int>;

}  // namespace nbv_ompl
