# libFuzzer harnesses, one per loader (-DNBV_FUZZ=ON with clang; scripts/fuzz.sh builds and runs them), as listed in
# harnesses.txt. The library itself is built with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt) so the fuzzer sees its branches; each harness adds libFuzzer's main.
file(STRINGS harnesses.txt harness_lines REGEX "^Fuzz")
set(NBV_FUZZ_HARNESSES "")
foreach(line ${harness_lines})
    string(REGEX REPLACE " .*" "" target "${line}")
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE nbv_io)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    list(APPEND NBV_FUZZ_HARNESSES ${target})
endforeach()
add_custom_target(fuzz_harnesses DEPENDS ${NBV_FUZZ_HARNESSES})
