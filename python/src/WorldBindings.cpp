// Worlds from Python: loaded from any map file the tools read, or made from an array.

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <pybind11/stl.h>

#include "Bindings.hpp"
#include "nbv/io/WorldFormats.hpp"
#include "nbv/io/WorldLoader.hpp"
#include "nbv/session/BundledMaps.hpp"
#include "nbv/session/EpisodeSetup.hpp"
#include "nbv/sim/ExplorationMetrics.hpp"

namespace nbv_python
{
namespace
{
using nbv::WorldFile;

nbv::WorldLoadOptions loadOptions(const std::optional<double> &cell_size, const py::object &slice_z)
{
    nbv::WorldLoadOptions options;
    options.cell_size_m = cell_size;
    if (!slice_z.is_none())
    {
        const auto band = slice_z.cast<std::pair<double, double>>();
        options.height_band = nbv::HeightBand{band.first, band.second};
    }
    return options;
}

WorldHandle loadWorldFile(const std::string &path, const std::optional<double> &cell_size, const py::object &slice_z)
{
    return std::make_shared<WorldFile>(nbv::loadWorld(path, loadOptions(cell_size, slice_z)));
}

/// A world from an OccupancyGrid-convention array (or a boolean one, True for a wall): a cell is free when its value
/// lies in 0..free_threshold, a wall otherwise (occupied, in between, or unknown), as map_server's trinary mode
/// makes a ground truth.
WorldHandle worldFromArray(const py::array &occupancy, double resolution, const std::pair<double, double> &origin,
                           int free_threshold, const py::object &start_pose, const std::optional<double> &time_limit,
                           const std::string &name)
{
    const nbv::GridGeometry grid = gridOfArray(occupancy, resolution, origin, "world_from_array");
    const int rows = grid.height(), columns = grid.width();
    const char kind = occupancy.dtype().kind();
    if (kind != 'b' && kind != 'i' && kind != 'u')
        throw std::invalid_argument(
            "world_from_array: occupancy must be an integer array (OccupancyGrid values) or a "
            "boolean one (True for a wall), got dtype " +
            py::str(occupancy.dtype()).cast<std::string>());
    if (free_threshold < 0 || free_threshold > 100)
        throw std::invalid_argument("world_from_array: free_threshold must lie in 0..100, got " +
                                    std::to_string(free_threshold));
    if (time_limit && (!(*time_limit > 0.0) || !std::isfinite(*time_limit)))
        throw std::invalid_argument("world_from_array: time_limit must be a positive number of seconds");
    const bool boolean = kind == 'b';
    const auto values = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(occupancy);
    if (!values)
        throw std::invalid_argument("world_from_array: occupancy must hold numbers or booleans");
    const auto cells = values.unchecked<2>();
    std::vector<std::uint8_t> walls(static_cast<std::size_t>(rows) * columns);
    for (int row = 0; row < rows; ++row)
        for (int column = 0; column < columns; ++column)
        {
            const int value = cells(row, column);
            const bool free = boolean ? value == 0 : value >= 0 && value <= free_threshold;
            walls[static_cast<std::size_t>(row) * columns + column] = free ? 0 : 1;
        }
    WorldFile world;
    world.path = name;
    world.world =
        nbv::World(nbv::GridGeometry({origin.first, origin.second}, resolution, columns, rows), std::move(walls));
    world.defaults.start_pose = optionalPoseFrom(start_pose, "start_pose");
    world.defaults.time_limit_s = time_limit;
    if (world.defaults.start_pose)  // refused now, naming it, rather than by the first episode
    {
        nbv::EpisodeOverrides overrides;
        overrides.exact = true;
        nbv::requireStartOnMap(world, nbv::episodeConfigFor(world, 1, overrides), "start_pose");
    }
    return std::make_shared<WorldFile>(std::move(world));
}

py::dict defaultsOf(const WorldFile &world)
{
    const nbv::MapDefaults &defaults = world.defaults;
    py::dict out;
    out["start_pose"] = defaults.start_pose
                            ? py::object(py::make_tuple(defaults.start_pose->x_m, defaults.start_pose->y_m,
                                                        defaults.start_pose->yaw_rad))
                            : py::none();
    out["time_limit_s"] = defaults.time_limit_s ? py::object(py::float_(*defaults.time_limit_s)) : py::none();
    if (defaults.thresholds)
    {
        const bool percent = defaults.thresholds->unit == nbv::CoverageThresholds::Unit::PercentOfObservable;
        out["thresholds"] =
            py::dict(py::arg("unit") = percent ? "percent" : "m2", py::arg("values") = defaults.thresholds->values);
    }
    else
        out["thresholds"] = py::none();
    out["cell_size_m"] = defaults.cell_size_m ? py::object(py::float_(*defaults.cell_size_m)) : py::none();
    return out;
}

py::array_t<std::int8_t> groundTruthOf(const WorldFile &world)
{
    const nbv::GridGeometry &grid = world.world.geometry();
    py::array_t<std::int8_t> out({grid.height(), grid.width()});
    auto cells = out.mutable_unchecked<2>();
    for (int row = 0; row < grid.height(); ++row)
        for (int column = 0; column < grid.width(); ++column)
            cells(row, column) = world.world.isWall(nbv::Index(column, row)) ? 100 : 0;
    return out;
}

/// The area the episode counts as observable from `start` (default: the map's start pose), with the default robot.
double observableAreaOf(const WorldFile &world, const py::object &start)
{
    std::optional<nbv::Pose2> pose = optionalPoseFrom(start, "start");
    if (!pose)
        pose = world.defaults.start_pose;
    if (!pose)
        throw std::invalid_argument("observable_area: " + world.path +
                                    " has no start_pose in its sidecar; give a start (x, y, yaw)");
    nbv::EpisodeOverrides overrides;
    overrides.start = pose;
    overrides.exact = true;
    const nbv::EpisodeConfig config = nbv::episodeConfigFor(world, 1, overrides);
    nbv::requireStartOnMap(world, config, "start");
    const nbv::ObservableArea area(world.world, nbv::episodeMapBounds(world.world, config.map_resolution_m),
                                   pose->position(), nbv::observabilityModelFor(config));
    return area.area();
}

}  // namespace

nbv::Pose2 poseFrom(const py::handle &value, const char *name)
{
    std::vector<double> numbers;
    try
    {
        numbers = value.cast<std::vector<double>>();
    }
    catch (const py::cast_error &)
    {
        throw std::invalid_argument(std::string(name) + " must be (x, y) or (x, y, yaw), a sequence of numbers, got " +
                                    py::repr(value).cast<std::string>().substr(0, 80));
    }
    if (numbers.size() != 3 && numbers.size() != 2)
        throw std::invalid_argument(std::string(name) + " must be (x, y) or (x, y, yaw), got " +
                                    std::to_string(numbers.size()) + " numbers");
    for (double number : numbers)
        if (!std::isfinite(number))
            throw std::invalid_argument(std::string(name) + " must hold finite numbers");
    return nbv::Pose2{numbers[0], numbers[1], numbers.size() == 3 ? numbers[2] : 0.0};
}

std::optional<nbv::Pose2> optionalPoseFrom(const py::handle &value, const char *name)
{
    if (value.is_none())
        return std::nullopt;
    return poseFrom(value, name);
}

nbv::GridGeometry gridOfArray(const py::array &occupancy, double resolution, const std::pair<double, double> &origin,
                              const std::string &caller)
{
    if (occupancy.ndim() != 2)
        throw std::invalid_argument(caller + ": occupancy must be a 2-D array (rows, columns), got " +
                                    std::to_string(occupancy.ndim()) + " dimensions");
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw std::invalid_argument(caller + ": resolution must be a positive number of metres, got " +
                                    std::to_string(resolution));
    if (!std::isfinite(origin.first) || !std::isfinite(origin.second))
        throw std::invalid_argument(caller + ": origin must be two finite numbers");
    if (occupancy.shape(0) < 1 || occupancy.shape(1) < 1)
        throw std::invalid_argument(caller + ": occupancy is empty");
    nbv::checkWorldCells(static_cast<double>(occupancy.shape(1)), static_cast<double>(occupancy.shape(0)),
                         caller + ": occupancy");
    return nbv::GridGeometry({origin.first, origin.second}, resolution, static_cast<int>(occupancy.shape(1)),
                             static_cast<int>(occupancy.shape(0)));
}

/// The path of a map argument: a World's, or a path (str or os.PathLike); anything else is refused by name.
std::string mapPathOf(const py::handle &map)
{
    if (py::isinstance<nbv::WorldFile>(map))
        return map.cast<const nbv::WorldFile &>().path;
    if (py::isinstance<py::str>(map) || py::hasattr(map, "__fspath__"))
        return py::module_::import("os").attr("fsdecode")(map).cast<std::string>();
    throw std::invalid_argument("map must be a map file's path or a World, got " +
                                py::str(map.get_type().attr("__name__")).cast<std::string>() +
                                " (make a World of an array with world_from_array)");
}

std::map<std::string, std::string> parametersFrom(const py::handle &params)
{
    std::map<std::string, std::string> parameters;
    if (params.is_none())
        return parameters;
    if (!py::isinstance<py::dict>(params))
        throw std::invalid_argument("params must be a dict of OMPL parameter names to values, got " +
                                    py::repr(params).cast<std::string>().substr(0, 80));
    for (const auto &[name, value] : params.cast<py::dict>())
    {
        // OMPL takes every value as text; a Python bool is a flag, 1 or 0.
        const std::string text =
            py::isinstance<py::bool_>(value) ? (value.cast<bool>() ? "1" : "0") : py::str(value).cast<std::string>();
        parameters[py::str(name).cast<std::string>()] = text;
    }
    return parameters;
}

unsigned int seedFrom(long long seed)
{
    if (seed < 0 || seed > static_cast<long long>(std::numeric_limits<unsigned int>::max()))
        throw std::invalid_argument("seed must be a whole number from 0 to " +
                                    std::to_string(std::numeric_limits<unsigned int>::max()) + ", got " +
                                    std::to_string(seed));
    return static_cast<unsigned int>(seed);
}

std::size_t teamSizeFrom(const py::handle &robots, const char *caller)
{
    const std::string expected =
        std::string(caller) + ": robots must be a whole number from 1 to " + std::to_string(nbv::kMaxTeamSize);
    // A bool is an int to Python: robots=True would be a team of one. Any other integer (numpy's too) will do.
    if (py::isinstance<py::bool_>(robots) || PyIndex_Check(robots.ptr()) == 0)
        throw std::invalid_argument(expected + ", got " + py::repr(robots).cast<std::string>().substr(0, 80));
    long long count = 0;
    try
    {
        count = py::reinterpret_steal<py::int_>(PyNumber_Index(robots.ptr())).cast<long long>();
    }
    catch (const py::cast_error &)
    {
        throw std::invalid_argument(expected + ", got " + py::repr(robots).cast<std::string>().substr(0, 80));
    }
    if (count < 1 || count > static_cast<long long>(nbv::kMaxTeamSize))
        throw std::invalid_argument(expected + ", got " + std::to_string(count));
    return static_cast<std::size_t>(count);
}

py::array_t<std::int8_t> occupancyGridOf(const nbv::OccupancyMap &map)
{
    const nbv::GridGeometry &grid = map.geometry();
    py::array_t<std::int8_t> out({grid.height(), grid.width()});
    std::int8_t *cells = out.mutable_data();
    const std::vector<std::uint8_t> &states = map.states();
    for (std::size_t cell = 0; cell < states.size(); ++cell)
    {
        const auto state = static_cast<nbv::CellState>(states[cell]);
        cells[cell] = state == nbv::CellState::Unknown ? -1 : state == nbv::CellState::Free ? 0 : 100;
    }
    return out;
}

void bindWorlds(py::module_ &module)
{
    py::class_<WorldFile, WorldHandle>(module, "World",
                                       "A ground-truth world: a grid of free cells and walls, with the exploration "
                                       "defaults of its sidecar. Made by load_world() or world_from_array().")
        .def_readonly("path", &WorldFile::path, "The file it was read from ('<array>' for an array).")
        .def_property_readonly(
            "resolution", [](const WorldFile &world) { return world.world.geometry().resolution(); }, "Cell size (m).")
        .def_property_readonly(
            "origin",
            [](const WorldFile &world)
            { return py::make_tuple(world.world.geometry().origin().x(), world.world.geometry().origin().y()); },
            "(x, y) of the corner of cell (row 0, column 0) (m).")
        .def_property_readonly(
            "shape",
            [](const WorldFile &world)
            { return py::make_tuple(world.world.geometry().height(), world.world.geometry().width()); },
            "(rows, columns).")
        .def_property_readonly("occupancy", &groundTruthOf,
                               "The ground truth in the ROS OccupancyGrid convention (int8: 0 free, 100 wall; the "
                               "truth has no unknown), shape (rows, columns), row 0 at the origin's y. A copy.")
        .def_property_readonly("defaults", &defaultsOf,
                               "The sidecar's defaults: start_pose, time_limit_s, thresholds, cell_size_m (None where "
                               "unset).")
        .def_property_readonly(
            "free_area",
            [](const WorldFile &world)
            { return static_cast<double>(world.world.freeCellCount()) * world.world.geometry().cellArea(); },
            "Area of the free cells (m^2).")
        .def("observable_area", &observableAreaOf, py::arg("start") = py::none(),
             "What an episode from `start` (x, y[, yaw]; default the sidecar's start_pose) counts as observable "
             "(m^2): the free area the default robot can reach with its navigation clearance, and see from there.")
        .def("__repr__",
             [](const WorldFile &world)
             {
                 const nbv::GridGeometry &grid = world.world.geometry();
                 return "<nbv_explore.World '" + world.path + "' " + std::to_string(grid.width()) + "x" +
                        std::to_string(grid.height()) + " cells of " + std::to_string(grid.resolution()) + " m>";
             });

    module.def("load_world", &loadWorldFile, py::arg("path"), py::arg("cell_size") = py::none(),
               py::arg("slice_z") = py::none(),
               ("Reads a world from any map file the tools read (" + nbv::supportedWorldFormats() +
                "), with its sidecar. cell_size (m) is for MovingAI and HouseExpo maps, slice_z = (min_z, max_z) for "
                "OctoMap worlds. Raises RuntimeError naming the file when it cannot be read.")
                   .c_str());
    module.def("default_map_path", &nbv::defaultMapPath,
               "The bundled maze, the tools' default map (in the installed package, else in the source tree).");
    module.def("world_from_array", &worldFromArray, py::arg("occupancy"), py::arg("resolution"),
               py::arg("origin") = std::make_pair(0.0, 0.0), py::arg("free_threshold") = 25,
               py::arg("start_pose") = py::none(), py::arg("time_limit") = py::none(), py::arg("name") = "<array>",
               "A world from a 2-D array in the ROS OccupancyGrid convention (row 0 at the origin's y): values 0 to "
               "free_threshold are free, anything else (occupied, unsure, -1 unknown) is wall, as map_server's "
               "trinary mode reads a map; a boolean array is True for a wall. start_pose and time_limit stand in "
               "for a sidecar; name is what outputs call the map.");
}

}  // namespace nbv_python
