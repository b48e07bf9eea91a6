find_package(benchmark REQUIRED)

add_executable(scan_integration_benchmark ScanIntegrationBenchmark.cpp)
target_link_libraries(scan_integration_benchmark PRIVATE nbv_io benchmark::benchmark)
target_compile_options(scan_integration_benchmark PRIVATE ${NBV_WARNINGS})
target_compile_definitions(scan_integration_benchmark PRIVATE NBV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")

add_executable(nbv_decision_benchmark DecisionBenchmark.cpp)
target_link_libraries(nbv_decision_benchmark PRIVATE nbv_app_support)
target_compile_options(nbv_decision_benchmark PRIVATE ${NBV_WARNINGS})
target_compile_definitions(nbv_decision_benchmark PRIVATE NBV_MAZE="${PROJECT_SOURCE_DIR}/maps/maze_20x20.yaml")

add_executable(map_load_benchmark MapLoadBenchmark.cpp)
target_link_libraries(map_load_benchmark PRIVATE nbv_app_support)
target_compile_options(map_load_benchmark PRIVATE ${NBV_WARNINGS})
