find_package(GTest REQUIRED)
include(GoogleTest)

# One gtest binary per layer (each links OMPL and FCL once, not once per test file), named after its folder.
add_library(nbv_test_support STATIC support/TestMaps.cpp)
target_include_directories(nbv_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(nbv_test_support PUBLIC nbv_sim GTest::gtest)

# nbv_add_layer_tests(LAYER LIBRARIES...): every *Test.cpp in tests/LAYER/ as one binary, test_LAYER.
function(nbv_add_layer_tests layer)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*Test.cpp)
    list(FILTER sources EXCLUDE REGEX "PluginLoaderTest.cpp$")
    add_executable(test_${layer} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/PrivateTempDir.cpp)
    target_link_libraries(test_${layer} PRIVATE ${ARGN} nbv_test_support GTest::gtest_main)
    target_compile_options(test_${layer} PRIVATE ${NBV_WARNINGS})
    target_compile_definitions(test_${layer} PRIVATE NBV_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

nbv_add_layer_tests(common nbv_common)
nbv_add_layer_tests(map nbv_map)
nbv_add_layer_tests(exploration nbv_exploration)
nbv_add_layer_tests(navigation nbv_navigation)
nbv_add_layer_tests(sim nbv_sim nbv_io) # some tests load the bundled maze
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/src/sim) # the reference route's parts
nbv_add_layer_tests(io nbv_io nbv_report) # PNG test images are written with the report layer
nbv_add_layer_tests(report nbv_report nlohmann_json::nlohmann_json) # the test reads summary.json back
# The pictures on a machine without fonts: fontconfig finds none, and they must still be drawn, with their labels.
add_test(NAME report.pictures_without_fonts COMMAND test_report --gtest_filter=MapRenderer.*)
set_tests_properties(
    report.pictures_without_fonts PROPERTIES LABELS unit ENVIRONMENT
                                             FONTCONFIG_FILE=${CMAKE_CURRENT_SOURCE_DIR}/report/no_fonts.conf)
nbv_add_layer_tests(ompl_plugins nbv_ompl_plugins)
nbv_add_layer_tests(end_to_end nbv_session)
nbv_add_layer_tests(apps nbv_app_support)

# The command-line tool, as a user runs it. nbv_add_run_test(NAME EXIT REGEX COMMAND...) passes only when COMMAND
# exits with EXIT and its output matches the extended regular expression REGEX (ctest's PASS_REGULAR_EXPRESSION
# alone ignores the exit status, so a collision, exit 2, after the right words would pass).
set(NBV_EXPECT_RUN ${CMAKE_CURRENT_SOURCE_DIR}/support/expect_run.sh)
function(nbv_add_run_test name exit_code regex)
    add_test(NAME ${name} COMMAND ${NBV_EXPECT_RUN} ${exit_code} ${regex} -- ${ARGN})
endfunction()
set(NBV_TEST_OUT ${CMAKE_BINARY_DIR}/test_out)

nbv_add_run_test(nbv_explore.help 0 "--map" $<TARGET_FILE:nbv_explore> --help)
# Bad input must be refused with exit 1 and a message that names it.
nbv_add_run_test(nbv_explore.rejects_unknown_planner 1 "unknown planner 'no_such_planner' \\(available: overshoot_rrt"
                 $<TARGET_FILE:nbv_explore> --planner no_such_planner --out ${NBV_TEST_OUT})
nbv_add_run_test(nbv_explore.rejects_bad_parameter 1 "invalid value '-1' for parameter 'range'"
                 $<TARGET_FILE:nbv_explore> --param range=-1 --out ${NBV_TEST_OUT})
nbv_add_run_test(
    nbv_explore.rejects_a_flag_that_is_not_0_or_1 1
    "invalid value '2' for parameter 'lattice_fallback' of planner overshoot_rrt: it must be one of 0,1"
    $<TARGET_FILE:nbv_explore> --param lattice_fallback=2 --out ${NBV_TEST_OUT})
nbv_add_run_test(nbv_explore.rejects_missing_map 1 "cannot load map '/nonexistent.yaml': file not found"
                 $<TARGET_FILE:nbv_explore> --map /nonexistent.yaml --out ${NBV_TEST_OUT})
nbv_add_run_test(
    nbv_explore.rejects_a_directory_as_map
    1
    "cannot load map '[^']*/not_a_map.yaml': is a directory"
    sh
    -c
    "mkdir -p ${NBV_TEST_OUT}/not_a_map.yaml && exec $<TARGET_FILE:nbv_explore> --map ${NBV_TEST_OUT}/not_a_map.yaml --out ${NBV_TEST_OUT}"
)
# An output directory that cannot be made is refused before the episode, not after it.
nbv_add_run_test(nbv_explore.rejects_unwritable_out 1 "--out '/proc/nbv_explore_out': cannot create the directory"
                 $<TARGET_FILE:nbv_explore> --out /proc/nbv_explore_out)
nbv_add_run_test(nbv_explore.rejects_mixed_thresholds 1 "--thresholds expects" $<TARGET_FILE:nbv_explore> --thresholds
                 10%,20 --out ${NBV_TEST_OUT})

# The full-knowledge reference route of the maze, and of a map whose start is drawn; a missing map is refused.
nbv_add_run_test(nbv_reference_route.maze 0 "90 %: seen after [0-9.]+ m and [0-9.]+ s"
                 $<TARGET_FILE:nbv_reference_route> --out ${NBV_TEST_OUT}/reference_route)
nbv_add_run_test(nbv_reference_route.drawn_start 0 "share.: 0.9, .reached.: true" $<TARGET_FILE:nbv_reference_route>
                 --map ${PROJECT_SOURCE_DIR}/maps/tb3_world.yaml --seed 3 --json)
nbv_add_run_test(nbv_reference_route.rejects_missing_map 1 "cannot load map '/nonexistent.yaml'"
                 $<TARGET_FILE:nbv_reference_route> --map /nonexistent.yaml)

# Short episodes of every planner end normally (exit 0; 2 would be a collision).
nbv_add_run_test(nbv_explore.short_episode 0 "overshoot_rrt on .* after 60 s simulated" $<TARGET_FILE:nbv_explore>
                 --time-limit 60 --quiet --out ${NBV_TEST_OUT}/short_episode)
foreach(planner rh_nbv rrt_frontier nearest_frontier tour_nbv)
    nbv_add_run_test(nbv_explore.short_episode.${planner} 0 "${planner} on .* simulated" $<TARGET_FILE:nbv_explore>
                     --planner ${planner} --time-limit 60 --quiet --out ${NBV_TEST_OUT}/short_episode_${planner})
endforeach()

# Every bundled real map runs from its sidecar's defaults (seeded start pose, relative thresholds) without touching
# a wall, and reports its thresholds as percentages of the observable area.
foreach(map willow-full.yaml tb3_world.yaml nav2_depot.yaml geb079.bt houseexpo_room_0000.json)
    nbv_add_run_test(nbv_explore.bundled_map.${map} 0 "50 % \\([0-9.]+ m\\^2\\)" $<TARGET_FILE:nbv_explore> --map
                     ${PROJECT_SOURCE_DIR}/maps/${map} --time-limit 30 --quiet --out ${NBV_TEST_OUT}/bundled_${map})
endforeach()
# Starting from the shipped half-explored maze map, the robot knows some 200 m^2 at once.
nbv_add_run_test(
    nbv_explore.initial_map 0 "explored 2[0-9][0-9]\\.[0-9] of 40" $<TARGET_FILE:nbv_explore> --initial-map
    ${PROJECT_SOURCE_DIR}/maps/maze_coverage_50.bt --start 10.5,12.45,0 --time-limit 5 --quiet --out
    ${NBV_TEST_OUT}/initial_map)
# An initial map of another cell size is refused with its file's name.
nbv_add_run_test(
    nbv_explore.initial_map_of_another_cell_size 1 "initial map .*geb079.bt: initial_map has cells of 0.08"
    $<TARGET_FILE:nbv_explore> --initial-map ${PROJECT_SOURCE_DIR}/maps/geb079.bt --time-limit 5 --quiet --out
    ${NBV_TEST_OUT}/initial_map_other_size)
# Relative thresholds are reached, not just printed.
nbv_add_run_test(nbv_explore.relative_thresholds 0 "2 % \\([0-9.]+ m\\^2\\) reached at" $<TARGET_FILE:nbv_explore>
                 --time-limit 30 --thresholds 1%,2% --quiet --out ${NBV_TEST_OUT}/relative)

# The micro-benchmark builds and runs (its figures in the docs come from benchmarks/results/2026-12-25-scan-integration/,
# through scripts/doc_figures.py).
if(TARGET scan_integration_benchmark)
    add_test(NAME scan_integration_benchmark.smoke COMMAND scan_integration_benchmark --benchmark_min_time=0.01
                                                           --benchmark_filter=Steady)
endif()

# The scripts' own tests (the report's statistics, scripts/trial_stats.py, and the docs' figures, scripts/doc_figures.py),
# with Debian's Python and its pytest (scripts/setup.sh).
find_program(NBV_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME scripts.pytest COMMAND ${NBV_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider
                                     ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
set_tests_properties(scripts.pytest PROPERTIES LABELS unit)
# Every measured figure in the docs is what the committed results say.
add_test(NAME docs.figures COMMAND ${NBV_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/doc_figures.py --check)
set_tests_properties(docs.figures PROPERTIES LABELS unit)

# The Python module (python/tests), from the build tree, with the interpreter it was built for.
if(NBV_BUILD_PYTHON)
    add_test(NAME python.module COMMAND ${NBV_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                        ${PROJECT_SOURCE_DIR}/python/tests)
    set_tests_properties(
        python.module
        PROPERTIES ENVIRONMENT "PYTHONPATH=${NBV_PYTHON_BUILD_DIR};NBV_EXPLORE=$<TARGET_FILE:nbv_explore>" TIMEOUT 300)
endif()

# nbv_benchmark end to end: OMPL logs into ompl_benchmark_statistics' SQLite tables, -j independence, shards.
add_test(
    NAME nbv_benchmark.smoke
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/benchmark_smoke.py $<TARGET_FILE:nbv_benchmark>
            ${PROJECT_SOURCE_DIR}/scripts/report.py ${CMAKE_BINARY_DIR}/test_out/benchmark_smoke
            ${PROJECT_SOURCE_DIR}/maps)

# The soak over generated worlds, small: three worlds (an office, a maze, an open hall), two planners, 20 s each; the
# summary counts the three runs of overshoot_rrt, with no collision.
nbv_add_run_test(
    soak.smoke 0 "\\| overshoot_rrt \\| 3 \\| 0 \\|" sh -c
    "NBV_BENCHMARK=$<TARGET_FILE:nbv_benchmark> ${PROJECT_SOURCE_DIR}/scripts/soak.sh \
${NBV_TEST_OUT}/soak 3 1 --time-limit 20 --planners overshoot_rrt,nearest_frontier -j 2")

# The decision benchmark's tests, when it is built (NBV_BUILD_BENCHMARKS).
if(NBV_BUILD_BENCHMARKS)
    # --make-snapshots never replaces the committed snapshots the decision tests pin, nor writes where it cannot;
    # made in a folder of its own, they are the committed ones byte for byte.
    file(STRINGS ${PROJECT_SOURCE_DIR}/maps/maze_coverage_50.pose snapshot_pose)
    separate_arguments(snapshot_pose)
    string(REPLACE ";" " " snapshot_pose_text "${snapshot_pose}")
    nbv_add_run_test(
        nbv_decision_benchmark.reproduces_committed_snapshots 0 "the committed snapshots, byte for byte" sh
        ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/reproduces_snapshots.sh $<TARGET_FILE:nbv_decision_benchmark>
        ${PROJECT_SOURCE_DIR}/maps ${NBV_TEST_OUT}/snapshots)
    nbv_add_run_test(
        nbv_decision_benchmark.keeps_committed_snapshots 1 "maze_coverage_10.bt' exists: give another folder"
        $<TARGET_FILE:nbv_decision_benchmark> --make-snapshots ${PROJECT_SOURCE_DIR}/maps)
    nbv_add_run_test(
        nbv_decision_benchmark.names_an_unwritable_log 1 "cannot write '/proc/decision.log'"
        $<TARGET_FILE:nbv_decision_benchmark> ${PROJECT_SOURCE_DIR}/maps/maze_coverage_50.bt ${snapshot_pose} --runs 1
        --time 0.2 --out /proc/decision.log)
    # The decision benchmark: every planner solves one decision on a shipped partial map; the log loads into SQLite.
    nbv_add_run_test(
        nbv_decision_benchmark.smoke
        0
        "Parsing data for geometric_nearest_frontier"
        sh
        -c
        "$<TARGET_FILE:nbv_decision_benchmark> ${PROJECT_SOURCE_DIR}/maps/maze_coverage_50.bt \
${snapshot_pose_text} --runs 2 --time 1 --out ${NBV_TEST_OUT}/decision.log && \
rm -f ${NBV_TEST_OUT}/decision.db && \
ompl_benchmark_statistics ${NBV_TEST_OUT}/decision.log -d ${NBV_TEST_OUT}/decision.db")
endif()

# A host's own ompl::tools::Benchmark with our planners beside OMPL's: no crash, every answer of ours correct, their
# properties and progress in the database ompl_benchmark_statistics builds.
add_executable(host_benchmark end_to_end/host_benchmark.cpp)
target_link_libraries(host_benchmark PRIVATE nbv_ompl_plugins)
target_compile_options(host_benchmark PRIVATE ${NBV_WARNINGS})
nbv_add_run_test(
    ompl_benchmark.host_problem
    0
    "host benchmark: ours"
    sh
    -c
    "$<TARGET_FILE:host_benchmark> ${NBV_TEST_OUT}/host.log 5 && \
rm -f ${NBV_TEST_OUT}/host.db && \
ompl_benchmark_statistics ${NBV_TEST_OUT}/host.log -d ${NBV_TEST_OUT}/host.db && \
python3 ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/check_host_benchmark.py ${NBV_TEST_OUT}/host.db")

# The plugin loaded by path: a C++ host that links nbv_core and OMPL but not the plugin, and a plain C host.
add_executable(PluginLoaderTest ompl_plugins/PluginLoaderTest.cpp support/PrivateTempDir.cpp)
target_include_directories(PluginLoaderTest PRIVATE ${PROJECT_SOURCE_DIR}/ompl_plugins/include)
target_include_directories(PluginLoaderTest SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(PluginLoaderTest PRIVATE nbv_map nbv_exploration nbv_test_support ${OMPL_LIBRARIES}
                                               ${CMAKE_DL_LIBS} GTest::gtest_main)
target_compile_options(PluginLoaderTest PRIVATE ${NBV_WARNINGS})
# A plugin of an older ABI version, which the loader must refuse.
add_library(nbv_test_old_abi_plugin MODULE support/old_abi_plugin.c)
target_include_directories(nbv_test_old_abi_plugin PRIVATE ${PROJECT_SOURCE_DIR}/ompl_plugins/include)
target_compile_definitions(
    PluginLoaderTest PRIVATE NBV_PLUGIN_PATH="$<TARGET_FILE:nbv_ompl_plugins>" NBV_CORE_PATH="$<TARGET_FILE:nbv_map>"
                             NBV_OLD_ABI_PLUGIN_PATH="$<TARGET_FILE:nbv_test_old_abi_plugin>")
add_dependencies(PluginLoaderTest nbv_ompl_plugins nbv_test_old_abi_plugin)
gtest_discover_tests(PluginLoaderTest DISCOVERY_TIMEOUT 60)

add_executable(plugin_c_host end_to_end/plugin_c_host.c)
target_include_directories(plugin_c_host PRIVATE ${PROJECT_SOURCE_DIR}/ompl_plugins/include)
target_link_libraries(plugin_c_host PRIVATE ${CMAKE_DL_LIBS})
nbv_add_run_test(plugin.c_host 0 "nearest_frontier: " $<TARGET_FILE:plugin_c_host> $<TARGET_FILE:nbv_ompl_plugins>)

# cmake --install into a temporary prefix; the examples build against it alone and run.
add_test(NAME install.examples COMMAND ${PROJECT_SOURCE_DIR}/tests/end_to_end/install_and_examples.sh
                                       ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_out/install)
set_tests_properties(install.examples PROPERTIES TIMEOUT 600)

# The docs as tests (tests/docs/doc_test.py): every code block of every page is run, compiled against a scratch
# install of the package, or marked as an illustration with the reason. One test per page, after one install.
set(NBV_DOCS_PREFIX ${NBV_TEST_OUT}/docs/prefix)
add_test(NAME docs.install COMMAND sh -c "rm -rf ${NBV_DOCS_PREFIX} && \
${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${NBV_DOCS_PREFIX} > /dev/null")
set_tests_properties(docs.install PROPERTIES FIXTURES_SETUP docs_prefix)
file(GLOB_RECURSE nbv_doc_pages RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
# The results' READMEs record the commands of their measurements (hours of sweeps): their blocks must be marked, and
# are not run.
file(GLOB_RECURSE nbv_result_pages RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
                                                                  ${PROJECT_SOURCE_DIR}/benchmarks/results/*.md)
string(REPLACE ";" " " nbv_result_pages "${nbv_result_pages}")
add_test(
    NAME docs.blocks.results_are_marked
    COMMAND sh -c
            "for page in ${nbv_result_pages}; do ${NBV_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_test.py \\
$page --source ${PROJECT_SOURCE_DIR} --build . --prefix . --scratch . --only-markers || exit 1; done")
set_tests_properties(docs.blocks.results_are_marked PROPERTIES LABELS unit)
foreach(page README.md CHANGELOG.md maps/README.md maps/SOURCES.md benchmarks/README.md
             tests/data/regressions/README.md ${nbv_doc_pages})
    string(REGEX REPLACE "[/.]" "_" page_name ${page})
    add_test(
        NAME docs.blocks.${page_name}
        COMMAND ${NBV_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_test.py ${page} --source
                ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR} --prefix ${NBV_DOCS_PREFIX} --scratch
                ${NBV_TEST_OUT}/docs/${page_name})
    set_tests_properties(docs.blocks.${page_name} PROPERTIES FIXTURES_REQUIRED docs_prefix TIMEOUT 1800)
endforeach()
add_test(NAME docs.doc_test COMMAND ${NBV_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider
                                    ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_doc_test.py)
set_tests_properties(docs.doc_test PROPERTIES LABELS unit)

# The API reference builds without a single warning (scripts/setup.sh installs doxygen), and a folder it cannot
# write is an error.
add_test(NAME docs.doxygen COMMAND ${PROJECT_SOURCE_DIR}/scripts/api_docs.sh ${CMAKE_BINARY_DIR}/docs)
nbv_add_run_test(docs.doxygen_names_a_folder_it_cannot_make 1 "cannot make the output folder '/proc/api'"
                 ${PROJECT_SOURCE_DIR}/scripts/api_docs.sh /proc/api)

# The tools' options as CLI11 parses them: --name=value, attached short values, generated help, unknown options named.
nbv_add_run_test(nbv_explore.equals_form 0 "seed 3, start .* after 5 s simulated" $<TARGET_FILE:nbv_explore> --seed=3
                 --time-limit=5 --quiet --out=${NBV_TEST_OUT}/equals_form)
nbv_add_run_test(nbv_explore.rejects_unknown_option 1 "unknown option '--no-such-option' \\(see --help\\)"
                 $<TARGET_FILE:nbv_explore> --no-such-option=1)
nbv_add_run_test(
    nbv_explore.rejects_unknown_localization 1
    "--localization: localization must be one of exact, odometry, scan-matching. got 'gps'" $<TARGET_FILE:nbv_explore>
    --localization gps)
# SIGTERM stops a sweep: it writes the logs of the trials that finished, marked stopped_early, and exits 143.
nbv_add_run_test(
    nbv_benchmark.stops_on_sigterm_with_its_logs 0 "exit=143 loaded" sh
    ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/stops_on_sigterm.sh $<TARGET_FILE:nbv_benchmark> ${NBV_TEST_OUT}/stopped)
# SIGTERM while the reference routes are computed stops the sweep there, before its trials.
nbv_add_run_test(
    nbv_benchmark.stops_while_computing_references 0 "exit=143 before any trial" sh
    ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/stops_during_references.sh $<TARGET_FILE:nbv_benchmark>
    ${PROJECT_SOURCE_DIR}/maps ${NBV_TEST_OUT}/stopped_in_references)
# Killed ten times at random moments (SIGKILL), stopped once by SIGTERM and resumed each time, a sweep ends with the
# logs of an uninterrupted one but for the wall clock; a folder with an unfinished sweep's journal is refused.
nbv_add_run_test(
    nbv_benchmark.resumes_after_kills 0 "logs identical but for the wall clock" ${NBV_SYSTEM_PYTHON}
    ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/resume_after_kills.py $<TARGET_FILE:nbv_benchmark> ${NBV_TEST_OUT}/resumed
    10)
set_tests_properties(nbv_benchmark.resumes_after_kills PROPERTIES TIMEOUT 300)
nbv_add_run_test(nbv_benchmark.help 0 "-j N +parallel trials, 0: one per core" $<TARGET_FILE:nbv_benchmark> --help)
nbv_add_run_test(nbv_benchmark.rejects_bad_jobs 1 "-j expects a whole number of at least 0, got 'x'"
                 $<TARGET_FILE:nbv_benchmark> -jx)
nbv_add_run_test(nbv_benchmark.rejects_an_empty_map_list 1 "--maps expects A,B,... with at least one item" sh -c
                 "exec $<TARGET_FILE:nbv_benchmark> --maps ''")
nbv_add_run_test(nbv_benchmark.rejects_seeds_that_wrap 1 "--seed 4294967295 with --trials 2 runs past the largest seed"
                 $<TARGET_FILE:nbv_benchmark> --seed 4294967295 --trials 2)
# Maps from elsewhere (issue 12): a map_server YAML without sidecar keys (the maze's image), a broken YAML, and a
# bundled map that a start good on the maze misses. Without --keep-going the first unusable map stops the run,
# named, before any trial; with it the map is skipped, named, the rest run and the exit status is 3.
set(NBV_BENCHMARK_MAPS ${CMAKE_CURRENT_BINARY_DIR}/benchmark_maps)
set(plain_maze_yaml "image: ${PROJECT_SOURCE_DIR}/maps/maze_20x20.pgm\nmode: trinary\nresolution: 0.05\n"
                    "origin: [-0.15, -0.15, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
file(WRITE ${NBV_BENCHMARK_MAPS}/plain_maze.yaml ${plain_maze_yaml})
file(WRITE ${NBV_BENCHMARK_MAPS}/broken.yaml "image: [unclosed\n")
set(plain_maze ${NBV_BENCHMARK_MAPS}/plain_maze.yaml)
set(broken_map ${NBV_BENCHMARK_MAPS}/broken.yaml)
set(short_sweep "$<TARGET_FILE:nbv_benchmark> --planners nearest_frontier --trials 1 --time-limit 20 -j 1 --quiet")
# nbv_add_benchmark_maps_test(NAME EXIT REGEX OPTIONS CHECK): the short sweep with OPTIONS into a fresh
# test_out/NAME (OUT in CHECK), then the shell condition CHECK; passes on EXIT, REGEX and CHECK.
function(nbv_add_benchmark_maps_test name exit_code regex options check)
    set(out ${NBV_TEST_OUT}/${name})
    string(REPLACE "OUT" ${out} check "${check}")
    nbv_add_run_test(
        nbv_benchmark.${name} ${exit_code} ${regex} sh -c
        "rm -rf ${out} && ${short_sweep} ${options} --out ${out}; status=$?; ${check} || exit 99; exit $status")
    set_tests_properties(nbv_benchmark.${name} PROPERTIES TIMEOUT 120)
endfunction()
nbv_add_benchmark_maps_test(stops_at_a_broken_map 1 "^nbv_benchmark: cannot load map '[^']*/broken\\.yaml': .+"
                            "--maps ${plain_maze},${broken_map}" "test ! -e OUT/plain_maze.log")
nbv_add_benchmark_maps_test(
    keep_going_skips_a_broken_map 3 "^nbv_benchmark: skipping map: cannot load map '[^']*/broken\\.yaml': .+"
    "--maps ${broken_map},${plain_maze} --keep-going"
    "grep -q 'time_limit_source VARCHAR(16) = command line' OUT/plain_maze.log")
# A shard's trials follow from the maps' places in --maps, not from which loaded: the plain maze, second in the
# list, is trial 2 of 2 and runs in shard 2/2 although the broken map before it was skipped.
nbv_add_benchmark_maps_test(
    shards_keep_their_trials_when_a_map_is_skipped 3 "^nbv_benchmark: skipping map: .+"
    "--maps ${broken_map},${plain_maze} --keep-going --shard 2/2 --no-reference"
    "grep -q '^1 runs$' OUT/plain_maze.shard2-of-2.log")
# A start in the maze's outer wall: the maze's own start_pose wins over it, the map without one refuses it by name.
nbv_add_benchmark_maps_test(
    start_is_checked_per_map
    3
    "^nbv_benchmark: skipping map: --start \\(0\\.00, 0\\.00\\) puts the robot inside or against a wall of map '[^']*/plain_maze\\.yaml'$"
    "--maps ${PROJECT_SOURCE_DIR}/maps/maze_20x20.yaml,${plain_maze} --start 0,0,0 --keep-going"
    "grep -q 'start_source VARCHAR(16) = sidecar' OUT/maze_20x20.log")
# What the log must carry is checked before any trial runs (no journal is left): a map whose name is two words, and
# two maps that would write one log.
file(WRITE "${NBV_BENCHMARK_MAPS}/two words.yaml" ${plain_maze_yaml})
file(WRITE ${NBV_BENCHMARK_MAPS}/again/plain_maze.yaml ${plain_maze_yaml})
nbv_add_benchmark_maps_test(
    refuses_a_map_name_the_log_cannot_hold 1 "'two words' must be one word for the OMPL benchmark log"
    "--maps '${NBV_BENCHMARK_MAPS}/two words.yaml'" "test ! -e OUT/sweep.journal")
nbv_add_benchmark_maps_test(
    refuses_two_maps_that_would_write_one_log 1 "it would be logged as 'plain_maze', as map '[^']*' is"
    "--maps ${plain_maze},${NBV_BENCHMARK_MAPS}/again/plain_maze.yaml" "test ! -e OUT/sweep.journal")
# --resume on a finished sweep's folder does nothing only when the logs are of the same sweep; with other options it is
# refused, since the logs would pass for its results.
nbv_add_run_test(
    nbv_benchmark.resume_refuses_the_logs_of_another_sweep
    1
    "holds the logs of another sweep"
    sh
    -c
    "rm -rf ${NBV_TEST_OUT}/resume_other && ${short_sweep} --maps ${plain_maze} --no-reference \
--out ${NBV_TEST_OUT}/resume_other > /dev/null && ${short_sweep} --maps ${plain_maze} --no-reference \
--out ${NBV_TEST_OUT}/resume_other --resume | grep -q 'nothing to resume' && exec ${short_sweep} --maps ${plain_maze} \
--no-reference --out ${NBV_TEST_OUT}/resume_other --resume --seed 2")
add_subdirectory(regressions)
