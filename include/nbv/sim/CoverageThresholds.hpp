#pragma once

#include <string>
#include <vector>

namespace nbv
{
/// Coverage levels at which an episode records its metrics: absolute areas, as the paper gives for its maze, or
/// percentages of the observable area, which carry over to maps of any size.
struct CoverageThresholds
{
    /// What the values mean.
    enum class Unit
    {
        SquareMetres,
        PercentOfObservable
    };
    Unit unit{Unit::PercentOfObservable};          ///< what the values mean
    std::vector<double> values{50.0, 70.0, 90.0};  ///< in increasing order, as a rule

    /// Thresholds in square metres.
    static CoverageThresholds squareMetres(std::vector<double> areas_m2);
    /// Thresholds in percent of the observable area.
    static CoverageThresholds percent(std::vector<double> percentages);

    /// The thresholds as areas, given the observable area of the episode.
    std::vector<double> areas(double observable_area_m2) const;
    /// "120 m^2" or "90 %".
    std::string label(std::size_t i) const;
    /// The same as a column-name fragment: "120" or "90pct".
    std::string columnLabel(std::size_t i) const;
};

}  // namespace nbv
