# A downstream project: finds the installed nbv_explore package and nothing else of it.
cmake_minimum_required(VERSION 3.16)
project(nbv_explore_next_best_view LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(nbv_explore 0.8 REQUIRED)

add_executable(next_best_view next_best_view.cpp)
target_link_libraries(next_best_view PRIVATE nbv_explore::ompl_plugins)
target_compile_definitions(next_best_view PRIVATE NBV_MAPS_DIR="${nbv_explore_MAPS_DIR}")
