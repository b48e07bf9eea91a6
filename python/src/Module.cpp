#include <ompl/util/Console.h>

#include "Bindings.hpp"

PYBIND11_MODULE(_core, module)
{
    module.attr("__version__") = NBV_VERSION;
    module.doc() = "The compiled core of nbv_explore: worlds, planners, episodes and the environment's simulation.";
    // As the tools do: the planners' informational lines and OMPL's parameter echoes stay quiet.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    nbv_python::bindWorlds(module);
    nbv_python::bindPlanners(module);
    nbv_python::bindEpisodes(module);
    nbv_python::bindSimulation(module);
    nbv_python::bindBenchmark(module);
}
