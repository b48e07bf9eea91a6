# libFuzzer harnesses, one per loader (-DNBV_FUZZ=ON with clang; scripts/fuzz.sh builds and runs them). The library
# itself is built with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt) so the fuzzer sees
# its branches; each harness adds libFuzzer's main.
foreach(target FuzzMapServerYaml FuzzPgm FuzzPng FuzzOctoMap FuzzOctoMapFull FuzzHouseExpo FuzzMovingAi FuzzSidecar)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE nbv_io)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
