find_package(benchmark REQUIRED)

add_executable(scan_integration_benchmark ScanIntegrationBenchmark.cpp)
target_link_libraries(scan_integration_benchmark PRIVATE nbv_core benchmark::benchmark)
target_compile_options(scan_integration_benchmark PRIVATE ${NBV_WARNINGS})
target_compile_definitions(scan_integration_benchmark PRIVATE NBV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
