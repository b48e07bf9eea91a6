cmake_minimum_required(VERSION 3.16)
project(nbv_explore VERSION 0.1.0 LANGUAGES C CXX)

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

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

set(NBV_WARNINGS -Wall -Wextra -Wpedantic)

# Core library: map, world, sensor, collision, navigation, episode, metrics, rendering. No OMPL.
add_library(nbv_core SHARED
    src/AStarPlanner.cpp
    src/BitmapFont.cpp
    src/ClearanceMap.cpp
    src/DistanceTransform.cpp
    src/DwaController.cpp
    src/Episode.cpp
    src/EpisodeOutput.cpp
    src/ExplorationMetrics.cpp
    src/FootprintChecker.cpp
    src/FrontierReachability.cpp
    src/FrontierSearch.cpp
    src/GreyImage.cpp
    src/GridGeometry.cpp
    src/HouseExpoWorld.cpp
    src/Image.cpp
    src/Json.cpp
    src/LaserScanner.cpp
    src/LoaderSupport.cpp
    src/MapDefaults.cpp
    src/MapDefaultsParsing.cpp
    src/MapRenderer.cpp
    src/MapServerLoader.cpp
    src/MapsFromMemory.cpp
    src/MovingAiWorld.cpp
    src/Navigator.cpp
    src/OccupancyMap.cpp
    src/OctoMapWorld.cpp
    src/OctreeFile.cpp
    src/OctreeSlice.cpp
    src/OmplBenchmarkLog.cpp
    src/PgmReader.cpp
    src/PngReader.cpp
    src/Robot.cpp
    src/SliceOctreeWriter.cpp
    src/StartPose.cpp
    src/VisibilityGain.cpp
    src/World.cpp
    src/WorldLoader.cpp
)
target_include_directories(nbv_core PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_include_directories(nbv_core SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(nbv_core PUBLIC Eigen3::Eigen octomap octomath fcl PRIVATE PNG::PNG)
target_compile_options(nbv_core PRIVATE ${NBV_WARNINGS})
set_target_properties(nbv_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                          EXPORT_NAME core)
add_library(nbv_explore::core ALIAS nbv_core)

# Everything that includes OMPL: planners, gain objective, validity checker, registry, episode adapter.
add_library(nbv_ompl_plugins SHARED
    ompl_plugins/src/CandidateGoals.cpp
    ompl_plugins/src/ExplorationGainObjective.cpp
    ompl_plugins/src/ExplorationPlanner.cpp
    ompl_plugins/src/ExplorationSpace.cpp
    ompl_plugins/src/ExplorationTreePlanner.cpp
    ompl_plugins/src/FrontierGoal.cpp
    ompl_plugins/src/MapMotionValidator.cpp
    ompl_plugins/src/MapValidityChecker.cpp
    ompl_plugins/src/NearestFrontier.cpp
    ompl_plugins/src/OmplGoalPlanner.cpp
    ompl_plugins/src/OvershootRRT.cpp
    ompl_plugins/src/PlannerRegistry.cpp
    ompl_plugins/src/Plugin.cpp
    ompl_plugins/src/RhNbv.cpp
    ompl_plugins/src/RrtFrontier.cpp
    ompl_plugins/src/StatePosition.cpp
)
target_include_directories(nbv_ompl_plugins PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ompl_plugins/include>
    $<INSTALL_INTERFACE:include>)
target_include_directories(nbv_ompl_plugins SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(nbv_ompl_plugins PUBLIC nbv_core ${OMPL_LIBRARIES})
target_compile_options(nbv_ompl_plugins PRIVATE ${NBV_WARNINGS})
target_compile_definitions(nbv_ompl_plugins PRIVATE NBV_EXPLORE_VERSION="${PROJECT_VERSION}")
set_target_properties(nbv_ompl_plugins PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                                  EXPORT_NAME ompl_plugins)
target_link_libraries(nbv_ompl_plugins PUBLIC ${CMAKE_DL_LIBS})  # for hosts of nbv_ompl/PluginLoader.hpp
add_library(nbv_explore::ompl_plugins ALIAS nbv_ompl_plugins)

add_executable(nbv_benchmark apps/nbv_benchmark.cpp apps/BenchmarkOptions.cpp apps/EpisodeSetup.cpp apps/OptionParsing.cpp)
target_link_libraries(nbv_benchmark PRIVATE nbv_ompl_plugins Threads::Threads)
target_compile_options(nbv_benchmark PRIVATE ${NBV_WARNINGS})
target_compile_definitions(nbv_benchmark PRIVATE NBV_DEFAULT_MAP="${CMAKE_CURRENT_SOURCE_DIR}/maps/maze_20x20.yaml"
                                                 NBV_INSTALLED_MAPS="${CMAKE_INSTALL_DATADIR}/nbv_explore/maps")

add_executable(nbv_explore apps/nbv_explore.cpp apps/CommandLine.cpp apps/EpisodeSetup.cpp apps/OptionParsing.cpp)
target_link_libraries(nbv_explore PRIVATE nbv_ompl_plugins)
target_compile_definitions(nbv_explore PRIVATE NBV_DEFAULT_MAP="${CMAKE_CURRENT_SOURCE_DIR}/maps/maze_20x20.yaml"
                                               NBV_INSTALLED_MAPS="${CMAKE_INSTALL_DATADIR}/nbv_explore/maps")
target_compile_options(nbv_explore PRIVATE ${NBV_WARNINGS})

include(cmake/Install.cmake)

if(NBV_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

if(NBV_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
