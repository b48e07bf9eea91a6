# The session layer: builds and runs episodes the way the tools do. It owns the OMPL adapter (an
# ompl::base::Planner as the episode's GoalPlanner), the episode set up from a map, its sidecar and the caller's
# settings, and the trial sweep of nbv_benchmark with its logs. It sits above the core and ompl_plugins.
file(RELATIVE_PATH NBV_MAPS_FROM_LIBDIR ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/nbv_explore/maps)

add_library(nbv_session SHARED BundledMaps.cpp EpisodeSetup.cpp ExplorationSession.cpp OmplGoalPlanner.cpp SweepLog.cpp
                               TeamPlanners.cpp TrialJournal.cpp TrialReferences.cpp TrialSweep.cpp)
target_include_directories(nbv_session PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(nbv_session PUBLIC nbv_ompl_plugins nbv_io nbv_sim nbv_report
                      PRIVATE Threads::Threads nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_features(nbv_session PUBLIC cxx_std_17)
target_compile_options(nbv_session PRIVATE ${NBV_WARNINGS})
set_source_files_properties(
    BundledMaps.cpp
    PROPERTIES
        COMPILE_DEFINITIONS
        "NBV_SOURCE_DEFAULT_MAP=\"${PROJECT_SOURCE_DIR}/maps/maze_20x20.yaml\";NBV_MAPS_FROM_LIBDIR=\"${NBV_MAPS_FROM_LIBDIR}\""
)
set_target_properties(nbv_session PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME
                                                                                                           session)
add_library(nbv_explore::session ALIAS nbv_session)
