# Everything that includes OMPL: base/ (objective, validity, motion validator, spaces, goal), planners/, and the
# registry with the plugin entry. It links the map and exploration layers only: no simulator, loader or image code.
add_library(
    nbv_ompl_plugins SHARED
    src/base/ExplorationGainObjective.cpp
    src/base/ExplorationSpace.cpp
    src/base/FrontierGoal.cpp
    src/base/MapMotionValidator.cpp
    src/base/MapValidityChecker.cpp
    src/base/MotionCurve.cpp
    src/base/StatePosition.cpp
    src/planners/CandidateGoals.cpp
    src/planners/ExplorationPlanner.cpp
    src/planners/ExplorationTreePlanner.cpp
    src/planners/LatticeRoute.cpp
    src/planners/NearestFrontier.cpp
    src/planners/OvershootRRT.cpp
    src/planners/ParameterRange.cpp
    src/planners/RhNbv.cpp
    src/planners/RrtFrontier.cpp
    src/planners/TourNbv.cpp
    src/PlannerRegistry.cpp
    src/Plugin.cpp)
target_include_directories(nbv_ompl_plugins PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(nbv_ompl_plugins SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
# CMAKE_DL_LIBS for the hosts of nbv_ompl/PluginLoader.hpp.
target_link_libraries(nbv_ompl_plugins PUBLIC nbv_map nbv_exploration ${OMPL_LIBRARIES} ${CMAKE_DL_LIBS})
target_compile_features(nbv_ompl_plugins PUBLIC cxx_std_17)
target_compile_options(nbv_ompl_plugins PRIVATE ${NBV_WARNINGS})
set_target_properties(nbv_ompl_plugins PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                                  EXPORT_NAME ompl_plugins)
add_library(nbv_explore::ompl_plugins ALIAS nbv_ompl_plugins)
