#pragma once
// The pieces of the Python module nbv_explore._core, one file each; Module.cpp puts them together.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "nbv/io/WorldFile.hpp"
#include "nbv/map/OccupancyMap.hpp"

namespace nbv_python
{
namespace py = pybind11;

/// A world as Python holds it: shared, so that episodes and environments keep it alive.
using WorldHandle = std::shared_ptr<nbv::WorldFile>;

void bindWorlds(py::module_ &module);
void bindPlanners(py::module_ &module);
void bindEpisodes(py::module_ &module);
void bindSimulation(py::module_ &module);
void bindBenchmark(py::module_ &module);

/// A map in the ROS OccupancyGrid convention: int8, -1 unknown, 0 free, 100 occupied, shape (rows, columns), row 0
/// at the origin's y. A copy: the convention's values are not the map's own.
py::array_t<std::int8_t> occupancyGridOf(const nbv::OccupancyMap &map);

/// The grid of a 2-D occupancy array with `resolution` and `origin` (x, y of cell (0, 0)'s corner); throws
/// std::invalid_argument naming `caller` and the argument when one is unusable (not 2-D, empty, too large).
nbv::GridGeometry gridOfArray(const py::array &occupancy, double resolution, const std::pair<double, double> &origin,
                              const std::string &caller);

/// (x, y, yaw) from a Python sequence of three numbers, or (x, y) facing yaw 0; `name` is the argument's, for the
/// error.
nbv::Pose2 poseFrom(const py::handle &value, const char *name);
/// The path of a map argument: a World's, or a path (str or os.PathLike); throws std::invalid_argument otherwise.
std::string mapPathOf(const py::handle &map);
/// OMPL parameters from a Python dict: any value as its text, a bool as 1 or 0 (None: none).
std::map<std::string, std::string> parametersFrom(const py::handle &params);
/// A seed from a Python int; throws std::invalid_argument for one below 0 or above the largest unsigned int.
unsigned int seedFrom(long long seed);
/// The robots of a team from a Python int (not a bool) from 1 to nbv::kMaxTeamSize; throws std::invalid_argument
/// naming `caller` otherwise.
std::size_t teamSizeFrom(const py::handle &robots, const char *caller);
/// The same for an optional argument (None: nothing).
std::optional<nbv::Pose2> optionalPoseFrom(const py::handle &value, const char *name);

}  // namespace nbv_python
