#include "MapDefaultsParsing.hpp"

#include <algorithm>

namespace nbv::loader
{
namespace
{
const char *const kKeys[] = {
    "start_pose",    "coverage_thresholds_m2", "coverage_thresholds_percent", "time_limit_s", "cell_size_m",
    "slice_min_z_m", "slice_max_z_m"};

std::optional<double> positiveNumber(const FlatYaml &keys, const std::string &path, const std::string &key)
{
    const auto it = keys.find(key);
    if (it == keys.end())
        return std::nullopt;
    const double value = parseNumber(path, key, it->second);
    if (value <= 0.0)
        fail(path, "'" + key + "' must be positive, got " + it->second);
    return value;
}

std::optional<double> anyNumber(const FlatYaml &keys, const std::string &path, const std::string &key)
{
    const auto it = keys.find(key);
    return it == keys.end() ? std::nullopt : std::optional<double>(parseNumber(path, key, it->second));
}

std::vector<double> positiveList(const FlatYaml &keys, const std::string &path, const std::string &key)
{
    std::vector<double> values = parseList(path, key, keys.at(key));
    if (values.empty() || std::any_of(values.begin(), values.end(), [](double v) { return v <= 0.0; }))
        fail(path, "'" + key + "' must be a non-empty list of positive numbers");
    return values;
}

std::optional<CoverageThresholds> thresholds(const FlatYaml &keys, const std::string &path)
{
    const bool absolute = keys.count("coverage_thresholds_m2") != 0;
    const bool relative = keys.count("coverage_thresholds_percent") != 0;
    if (absolute && relative)
        fail(path, "give either 'coverage_thresholds_m2' or 'coverage_thresholds_percent', not both");
    if (absolute)
        return CoverageThresholds::squareMetres(positiveList(keys, path, "coverage_thresholds_m2"));
    if (!relative)
        return std::nullopt;
    CoverageThresholds result = CoverageThresholds::percent(positiveList(keys, path, "coverage_thresholds_percent"));
    if (std::any_of(result.values.begin(), result.values.end(), [](double v) { return v > 100.0; }))
        fail(path, "'coverage_thresholds_percent' values must lie in (0, 100]");
    return result;
}

}  // namespace

bool isMapDefaultsKey(const std::string &key)
{
    return std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
}

MapDefaults parseMapDefaults(const FlatYaml &keys, const std::string &path)
{
    MapDefaults defaults;
    if (keys.count("start_pose"))
    {
        const std::vector<double> pose = parseList(path, "start_pose", keys.at("start_pose"));
        if (pose.size() != 3)
            fail(path, "'start_pose' must be [x, y, yaw]");
        defaults.start_pose = Pose2{pose[0], pose[1], pose[2]};
    }
    defaults.thresholds = thresholds(keys, path);
    defaults.time_limit_s = positiveNumber(keys, path, "time_limit_s");
    defaults.cell_size_m = positiveNumber(keys, path, "cell_size_m");
    defaults.slice_min_z_m = anyNumber(keys, path, "slice_min_z_m");
    defaults.slice_max_z_m = anyNumber(keys, path, "slice_max_z_m");
    return defaults;
}

}  // namespace nbv::loader
