#include "MapDefaultsParsing.hpp"

#include <algorithm>

#include "nbv/common/LoadError.hpp"

namespace nbv::loader
{
namespace
{
const char *const kKeys[] = {
    "start_pose",    "coverage_thresholds_m2", "coverage_thresholds_percent", "time_limit_s", "cell_size_m",
    "slice_min_z_m", "slice_max_z_m"};

std::optional<double> positiveNumber(const YamlFile &file, const std::string &key)
{
    const std::optional<double> value = file.optionalNumber(key);
    if (value && *value <= 0.0)
        fail(file.path(), "'" + key + "' must be positive, got " + file.text(key));
    return value;
}

std::vector<double> positiveList(const YamlFile &file, const std::string &key)
{
    std::vector<double> values = file.numbers(key);
    if (values.empty() || std::any_of(values.begin(), values.end(), [](double v) { return v <= 0.0; }))
        fail(file.path(), "'" + key + "' must be a non-empty list of positive numbers");
    return values;
}

std::optional<CoverageThresholds> thresholds(const YamlFile &file)
{
    const bool absolute = file.has("coverage_thresholds_m2");
    const bool relative = file.has("coverage_thresholds_percent");
    if (absolute && relative)
        fail(file.path(), "give either 'coverage_thresholds_m2' or 'coverage_thresholds_percent', not both");
    if (absolute)
        return CoverageThresholds::squareMetres(positiveList(file, "coverage_thresholds_m2"));
    if (!relative)
        return std::nullopt;
    CoverageThresholds result = CoverageThresholds::percent(positiveList(file, "coverage_thresholds_percent"));
    if (std::any_of(result.values.begin(), result.values.end(), [](double v) { return v > 100.0; }))
        fail(file.path(), "'coverage_thresholds_percent' values must lie in (0, 100]");
    return result;
}

}  // namespace

bool isMapDefaultsKey(const std::string &key)
{
    return std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
}

MapDefaults parseMapDefaults(const YamlFile &file)
{
    MapDefaults defaults;
    if (file.has("start_pose"))
    {
        const std::vector<double> pose = file.numbers("start_pose");
        if (pose.size() != 3)
            fail(file.path(), "'start_pose' must be [x, y, yaw]");
        // A yaw of 4 rad is a heading like any other; OMPL only asserts on it, so wrap it into [-pi, pi).
        defaults.start_pose = Pose2{pose[0], pose[1], wrapYaw(pose[2])};
    }
    defaults.thresholds = thresholds(file);
    defaults.time_limit_s = positiveNumber(file, "time_limit_s");
    defaults.cell_size_m = positiveNumber(file, "cell_size_m");
    defaults.slice_min_z_m = file.optionalNumber("slice_min_z_m");
    defaults.slice_max_z_m = file.optionalNumber("slice_max_z_m");
    return defaults;
}

}  // namespace nbv::loader
