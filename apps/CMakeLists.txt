# The tools, and the adapter that runs an ompl::base::Planner as the episode's GoalPlanner.
set(NBV_APP_DEFINITIONS NBV_DEFAULT_MAP="${PROJECT_SOURCE_DIR}/maps/maze_20x20.yaml"
                        NBV_INSTALLED_MAPS="${CMAKE_INSTALL_DATADIR}/nbv_explore/maps")

add_library(nbv_ompl_adapter STATIC OmplGoalPlanner.cpp)
target_include_directories(nbv_ompl_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nbv_ompl_adapter PUBLIC nbv_ompl_plugins nbv_exploration)
target_compile_options(nbv_ompl_adapter PRIVATE ${NBV_WARNINGS})

# What the tools share: their options and how they are parsed (also by the tests), and the episode set up from a
# map and its sidecar.
add_library(nbv_app_support STATIC EpisodeSetup.cpp OptionParsing.cpp CommandLine.cpp BenchmarkOptions.cpp
                                   BenchmarkReference.cpp)
target_include_directories(nbv_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nbv_app_support PUBLIC nbv_io nbv_sim nbv_report nbv_ompl_adapter CLI11::CLI11 Threads::Threads)
target_compile_options(nbv_app_support PRIVATE ${NBV_WARNINGS})

add_executable(nbv_explore nbv_explore.cpp)
target_link_libraries(nbv_explore PRIVATE nbv_app_support nbv_ompl_adapter nbv_report)
target_compile_definitions(nbv_explore PRIVATE ${NBV_APP_DEFINITIONS})
target_compile_options(nbv_explore PRIVATE ${NBV_WARNINGS})

add_executable(nbv_benchmark nbv_benchmark.cpp BenchmarkLog.cpp)
target_link_libraries(nbv_benchmark PRIVATE nbv_app_support nbv_ompl_adapter nbv_report Threads::Threads)
target_compile_definitions(nbv_benchmark PRIVATE ${NBV_APP_DEFINITIONS})
target_compile_options(nbv_benchmark PRIVATE ${NBV_WARNINGS})

add_executable(nbv_reference_route nbv_reference_route.cpp)
target_link_libraries(nbv_reference_route PRIVATE nbv_app_support nbv_report)
target_compile_definitions(nbv_reference_route PRIVATE ${NBV_APP_DEFINITIONS})
target_compile_options(nbv_reference_route PRIVATE ${NBV_WARNINGS})
