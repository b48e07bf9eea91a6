# A downstream project: our planners beside OMPL's RRT in ompl::tools::Benchmark, against the installed package.
cmake_minimum_required(VERSION 3.16)
project(nbv_explore_benchmark_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(nbv_explore 0.8 REQUIRED)

add_executable(decision_benchmark decision_benchmark.cpp)
target_link_libraries(decision_benchmark PRIVATE nbv_explore::ompl_plugins)
target_compile_definitions(decision_benchmark PRIVATE NBV_MAPS_DIR="${nbv_explore_MAPS_DIR}")
