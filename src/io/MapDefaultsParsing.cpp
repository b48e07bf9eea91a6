#include "MapDefaultsParsing.hpp"

#include <algorithm>

#include "nbv/common/LoadError.hpp"

namespace nbv::loader
{
namespace
{
const char *const kKeys[] = {"start_pose",   "start_poses", "coverage_thresholds_m2", "coverage_thresholds_percent",
                             "time_limit_s", "cell_size_m", "slice_min_z_m",          "slice_max_z_m"};

/// [x, y, yaw] from `values`, read for `what`; the yaw wrapped into [-pi, pi) (OMPL only asserts on other headings).
Pose2 poseFrom(const YamlFile &file, const std::vector<double> &values, const std::string &what)
{
    if (values.size() != 3)
        fail(file.path(), what + " must be [x, y, yaw]");
    return Pose2{values[0], values[1], wrapYaw(values[2])};
}

std::vector<Pose2> startPoses(const YamlFile &file)
{
    if (!file.has("start_poses"))
        return {};
    std::vector<Pose2> poses;
    for (const std::vector<double> &values : file.numberLists("start_poses"))
        poses.push_back(poseFrom(file, values, "item " + std::to_string(poses.size()) + " of 'start_poses'"));
    return poses;
}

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
        defaults.start_pose = poseFrom(file, file.numbers("start_pose"), "'start_pose'");
    defaults.start_poses = startPoses(file);
    defaults.thresholds = thresholds(file);
    defaults.time_limit_s = positiveNumber(file, "time_limit_s");
    defaults.cell_size_m = positiveNumber(file, "cell_size_m");
    defaults.slice_min_z_m = file.optionalNumber("slice_min_z_m");
    defaults.slice_max_z_m = file.optionalNumber("slice_max_z_m");
    return defaults;
}

}  // namespace nbv::loader
