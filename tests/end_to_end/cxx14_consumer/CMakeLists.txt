# A downstream project that builds as C++14: the installed targets must raise it to C++17 themselves (they carry
# cxx_std_17), since the library's headers need it. install_and_examples.sh builds it against the install.
cmake_minimum_required(VERSION 3.16)
project(nbv_explore_cxx14_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(nbv_explore 0.8 REQUIRED)

# The core alone (no OMPL), through the umbrella target.
add_executable(bounded_map bounded_map.cpp)
target_link_libraries(bounded_map PRIVATE nbv_explore::core)

# The planners, with the downstream example's source.
add_executable(next_best_view_cxx14 ${NEXT_BEST_VIEW_SOURCE})
target_link_libraries(next_best_view_cxx14 PRIVATE nbv_explore::ompl_plugins)
target_compile_definitions(next_best_view_cxx14 PRIVATE NBV_MAPS_DIR="${nbv_explore_MAPS_DIR}")
