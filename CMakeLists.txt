cmake_minimum_required(VERSION 3.16)
project(nbv_explore VERSION 0.8.0 LANGUAGES C CXX)

# Release unless the user asks otherwise: the simulator and benchmarks are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
# Installed tools find the installed libraries wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

option(NBV_BUILD_TESTS "Build the unit tests" ON)
option(NBV_BUILD_BENCHMARKS "Build the micro-benchmarks" ON)
option(NBV_BUILD_PYTHON "Build the Python module nbv_explore (pybind11, numpy)" ON)
option(NBV_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)

option(NBV_FUZZ "Build the loaders' libFuzzer harnesses (tests/fuzz/, clang only; scripts/fuzz.sh)" OFF)

if(NBV_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "NBV_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
    endif()
    set(NBV_SANITIZE ON)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(NBV_SANITIZE)
    # Every target, so that no uninstrumented code passes pointers around; undefined behaviour stops the test.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(PNG REQUIRED)
# Cairo draws the pictures (anti-aliased lines, real fonts); Debian ships no CMake package for it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

set(NBV_WARNINGS -Wall -Wextra -Wpedantic)

add_subdirectory(src) # the core layers, no OMPL
add_subdirectory(ompl_plugins) # the planners and what they share
add_subdirectory(src/session) # episodes and sweeps as the tools run them, the OMPL adapter
add_subdirectory(apps) # the tools: argument parsing and main
if(NBV_BUILD_PYTHON)
    add_subdirectory(python) # the Python module, binding the session layer
endif()

include(cmake/Install.cmake)

if(NBV_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

if(NBV_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

if(NBV_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
