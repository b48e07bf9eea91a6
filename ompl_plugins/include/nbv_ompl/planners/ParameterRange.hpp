#pragma once

#include <string>

namespace nbv_ompl
{
/// The one place a numeric planner parameter's name and range are written down. A planner keeps one constant per
/// parameter and reads both its OMPL declaration (text(), the range suggestion a user or GUI sees) and its setter's
/// check (require()) from it, so what is advertised and what is accepted cannot drift apart.
///
/// `T` is the setter's value type: double or unsigned int. Example:
/// @code
/// constexpr ParameterRange<double> kRange{"range", 0.1, 0.1, 10.0};
/// @endcode
template <typename T>
struct ParameterRange
{
    const char *name;  ///< the OMPL parameter name
    T low;             ///< smallest accepted value
    T step;            ///< suggested increment, for interfaces only; not checked
    T high;            ///< largest accepted value

    /// OMPL's range suggestion "low:step:high"; doubles keep a decimal point ("0.:0.05:10.") as OMPL's planners
    /// write them, integers have none ("1:1:1000").
    std::string text() const;
    /// Throws std::invalid_argument naming the parameter, `value` and the range when `value` is outside [low, high].
    void require(T value) const;
};

extern template struct ParameterRange<double>;
extern template struct ParameterRange<unsigned int>;

}  // namespace nbv_ompl
