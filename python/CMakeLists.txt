# The Python module nbv_explore: its compiled core (nbv_explore._core, pybind11, binding the session layer) and the
# pure-Python package around it, laid out in the build tree as they are installed, so that PYTHONPATH=build/python
# imports it from the build tree.

# Debian's python3-pybind11 and python3-numpy belong to the system interpreter: prefer it to another python3 that
# comes first on the PATH (pyenv, a virtual environment), unless the caller names one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(NBV_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the nbv_explore Python package is installed, relative to the prefix")
set(NBV_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "the package in the build tree, for the tests")
set(NBV_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")

pybind11_add_module(nbv_python_core MODULE NO_EXTRAS src/Module.cpp src/BenchmarkBindings.cpp src/EpisodeBindings.cpp
                    src/PlannerBindings.cpp src/SimulationBindings.cpp src/WorldBindings.cpp)
target_link_libraries(nbv_python_core PRIVATE nbv_session)
target_compile_options(nbv_python_core PRIVATE ${NBV_WARNINGS})
target_compile_definitions(nbv_python_core PRIVATE NBV_VERSION="${PROJECT_VERSION}")
file(RELATIVE_PATH NBV_LIBDIR_FROM_PYTHON ${CMAKE_INSTALL_PREFIX}/${NBV_PYTHON_INSTALL_DIR}/nbv_explore
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(
    nbv_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${NBV_PYTHON_BUILD_DIR}/nbv_explore
                               INSTALL_RPATH "$ORIGIN/${NBV_LIBDIR_FROM_PYTHON}")

set(NBV_PYTHON_SOURCES __init__.py env.py spaces.py world_family.py worlds.py)
foreach(source IN LISTS NBV_PYTHON_SOURCES)
    configure_file(nbv_explore/${source} ${NBV_PYTHON_BUILD_DIR}/nbv_explore/${source} COPYONLY)
    list(APPEND NBV_PYTHON_FILES ${CMAKE_CURRENT_SOURCE_DIR}/nbv_explore/${source})
endforeach()

install(TARGETS nbv_python_core LIBRARY DESTINATION ${NBV_PYTHON_INSTALL_DIR}/nbv_explore)
install(FILES ${NBV_PYTHON_FILES} DESTINATION ${NBV_PYTHON_INSTALL_DIR}/nbv_explore)
