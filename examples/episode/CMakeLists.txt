# A downstream project that runs whole episodes the way nbv_explore does, through the installed session layer.
cmake_minimum_required(VERSION 3.16)
project(nbv_explore_episode LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(nbv_explore 0.8 REQUIRED)

add_executable(episode episode.cpp)
target_link_libraries(episode PRIVATE nbv_explore::session)
