# The tools: argument parsing and main. What they run lives in the session layer (src/session/).

# How the tools read their command lines (also tested by tests/apps/).
add_library(nbv_app_support STATIC OptionParsing.cpp CommandLine.cpp BenchmarkOptions.cpp)
target_include_directories(nbv_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nbv_app_support PUBLIC nbv_session CLI11::CLI11)
target_compile_options(nbv_app_support PRIVATE ${NBV_WARNINGS})

foreach(tool nbv_explore nbv_benchmark nbv_reference_route)
    add_executable(${tool} ${tool}.cpp)
    target_link_libraries(${tool} PRIVATE nbv_app_support)
    target_compile_options(${tool} PRIVATE ${NBV_WARNINGS})
endforeach()
