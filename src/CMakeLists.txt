# The core: one shared library per layer, no OMPL. A layer links only the layers below it (docs/architecture.md).

# The package version as a header (nbv/Version.hpp), generated into the build tree and installed with the others.
configure_file(${PROJECT_SOURCE_DIR}/cmake/Version.hpp.in ${PROJECT_BINARY_DIR}/include/nbv/Version.hpp @ONLY)

# nbv_add_layer(NAME SOURCES... PUBLIC_DEPS deps... PRIVATE_DEPS deps...)
function(nbv_add_layer name)
    cmake_parse_arguments(LAYER "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
    add_library(nbv_${name} SHARED ${LAYER_SOURCES})
    target_include_directories(
        nbv_${name}
        PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(nbv_${name} PUBLIC ${LAYER_PUBLIC_DEPS} PRIVATE ${LAYER_PRIVATE_DEPS})
    target_compile_features(nbv_${name} PUBLIC cxx_std_17)
    target_compile_options(nbv_${name} PRIVATE ${NBV_WARNINGS})
    set_target_properties(nbv_${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                                 EXPORT_NAME ${name})
    add_library(nbv_explore::${name} ALIAS nbv_${name})
endfunction()

nbv_add_layer(
    common SOURCES common/AtomicFile.cpp common/DistanceTransform.cpp common/Footprint.cpp common/OutputLock.cpp
    common/GridGeometry.cpp common/GridSearch.cpp common/LoadError.cpp common/MinimumCostAssignment.cpp
    common/RobotModel.cpp PUBLIC_DEPS Eigen3::Eigen)

nbv_add_layer(
    map SOURCES map/ClearanceMap.cpp map/FootprintChecker.cpp map/MapChangeTracker.cpp map/FootprintVerdicts.cpp
    map/GridAlignment.cpp map/MapsFromMemory.cpp map/OccupancyMap.cpp map/OctreeFile.cpp map/OctreeSlice.cpp
    map/ScanMatcher.cpp map/ScanPointMap.cpp map/SliceOctreeWriter.cpp PUBLIC_DEPS nbv_common octomap octomath fcl)
target_include_directories(nbv_map SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})

nbv_add_layer(
    exploration
    SOURCES
    exploration/FrontierClusters.cpp
    exploration/FrontierReachability.cpp
    exploration/FrontierSearch.cpp
    exploration/ClusterAssignment.cpp
    exploration/KnownFreePaths.cpp
    exploration/TeammateGoals.cpp
    exploration/TourOrder.cpp
    exploration/TravelLattice.cpp
    exploration/VisibilityGain.cpp
    PUBLIC_DEPS
    nbv_map)

nbv_add_layer(navigation SOURCES navigation/AStarPlanner.cpp navigation/DwaController.cpp navigation/Navigator.cpp
              PUBLIC_DEPS nbv_map)

nbv_add_layer(
    sim
    SOURCES
    sim/Agent.cpp
    sim/CoverageThresholds.cpp
    sim/Episode.cpp
    sim/EpisodeChecks.cpp
    sim/EpisodeConfig.cpp
    sim/ExplorationMetrics.cpp
    sim/LaserScanner.cpp
    sim/LatticePaths.cpp
    sim/ReferenceRoute.cpp
    sim/RouteDriver.cpp
    sim/TrailBack.cpp
    sim/Localization.cpp
    sim/ViewpointCover.cpp
    sim/Robot.cpp
    sim/SeenCells.cpp
    sim/StartPose.cpp
    sim/TeamMaps.cpp
    sim/TeamScanRound.cpp
    sim/TeamTraffic.cpp
    sim/World.cpp
    PUBLIC_DEPS
    nbv_exploration
    nbv_navigation
    PRIVATE_DEPS
    Threads::Threads)

nbv_add_layer(
    io
    SOURCES
    io/GreyImage.cpp
    io/HouseExpoWorld.cpp
    io/LoaderSupport.cpp
    io/MapDefaults.cpp
    io/MapDefaultsParsing.cpp
    io/MapServerLoader.cpp
    io/MovingAiWorld.cpp
    io/OctoMapWorld.cpp
    io/PgmReader.cpp
    io/PngReader.cpp
    io/WorldFormats.cpp
    io/WorldLoader.cpp
    io/YamlFile.cpp
    PUBLIC_DEPS
    nbv_sim
    PRIVATE_DEPS
    PNG::PNG
    yaml-cpp
    nlohmann_json::nlohmann_json)

nbv_add_layer(
    report SOURCES report/Canvas.cpp report/EpisodeOutput.cpp report/Image.cpp report/MapRenderer.cpp
    report/OmplBenchmarkLog.cpp report/ReferenceRouteOutput.cpp PUBLIC_DEPS nbv_sim PRIVATE_DEPS PNG::PNG
    PkgConfig::CAIRO nlohmann_json::nlohmann_json)

# The umbrella of every core layer, for consumers that want them all (what nbv_explore::core always was).
add_library(nbv_core INTERFACE)
target_link_libraries(nbv_core INTERFACE nbv_common nbv_map nbv_exploration nbv_navigation nbv_sim nbv_io nbv_report)
set_target_properties(nbv_core PROPERTIES EXPORT_NAME core)
add_library(nbv_explore::core ALIAS nbv_core)

set(NBV_CORE_LAYERS nbv_common nbv_map nbv_exploration nbv_navigation nbv_sim nbv_io nbv_report nbv_core PARENT_SCOPE)
