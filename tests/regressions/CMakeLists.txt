# The hostile inputs of issue 13 (tests/data/regressions/README.md says what each once did). Each runs nbv_explore as
# a user would and passes only on the expected exit status AND a message that names the file and the reason, within
# the TIMEOUT and under expect_run.sh's 2 GB address-space bound: a crash, a hang, an allocation of gigabytes or
# a misleading message fails it.
set(NBV_REGRESSION_DATA ${PROJECT_SOURCE_DIR}/tests/data/regressions)
set(NBV_REGRESSION_OUT ${CMAKE_BINARY_DIR}/test_out/regressions)

# nbv_add_regression(NAME EXPECTED_EXIT REGEX ARGS...): nbv_explore ARGS --time-limit 5 --quiet, checked.
function(nbv_add_regression name expected_exit regex)
    add_test(NAME regression.${name} COMMAND ${NBV_EXPECT_RUN} ${expected_exit} ${regex} -- $<TARGET_FILE:nbv_explore>
                                             ${ARGN} --time-limit 5 --quiet --out ${NBV_REGRESSION_OUT}/${name})
    set_tests_properties(regression.${name} PROPERTIES TIMEOUT 20 LABELS regression)
endfunction()

# "cannot load map '<...>/FILE': REASON" for a file of the data folder.
function(nbv_add_refused_file name file reason)
    string(REPLACE "." "\\." file_regex ${file})
    nbv_add_regression(${name} 1 "cannot (load|start on) map '[^']*/${file_regex}': .*${reason}" --map
                       ${NBV_REGRESSION_DATA}/${file})
endfunction()

set(over_cap "cells is larger than the cap of 25000000 cells on a world")

# Leaves at the edge of OctoMap's key space: the slice's iterator walked a null tree (segfault). The slice that is
# left is 1 m across.
nbv_add_refused_file(bt_edge_of_key_space bt_edge_of_key_space.bt "no room for the robot to start")
# Octrees of a few hundred bytes whose slices ask for up to 65536 x 65536 cells (17 GB).
nbv_add_refused_file(bt_far_leaves_giant_slice bt_far_leaves_giant_slice.bt "the slice of 65534 x 65534 ${over_cap}")
nbv_add_refused_file(bt_oversized_slice_237e47ca bt_oversized_slice_237e47ca.bt "the slice of 8192 x 8192 ${over_cap}")
nbv_add_refused_file(bt_oversized_slice_33de5384 bt_oversized_slice_33de5384.bt
                     "the slice of 16384 x 16384 ${over_cap}")
nbv_add_refused_file(bt_oversized_slice_6bb3f150 bt_oversized_slice_6bb3f150.bt "the slice of 4096 x 8192 ${over_cap}")
nbv_add_refused_file(bt_timeout_1 bt_timeout_1.bt "the slice of 24576 x 24576 ${over_cap}")
# A 43-byte MovingAI header asking for 10 G cells.
nbv_add_refused_file(movingai_huge_header movingai_huge_header.map "a map of 100000 x 100000 ${over_cap}")
# A 20000 x 20000 PGM header with 100 bytes of samples, read through its YAML: both files are named.
nbv_add_refused_file(
    pgm_20000x20000_truncated pgm_20000x20000_truncated.yaml
    "its image: cannot load map '[^']*/pgm_20000x20000_truncated\\.pgm': a PGM image of 20000 x 20000 ${over_cap}")
# 86 bytes of HouseExpo JSON describing a square kilometre at 5 cm per cell.
nbv_add_refused_file(houseexpo_999m_box houseexpo_999m_box.json
                     "a box of 999.* m per cell of 19983 x 19983 ${over_cap}")
# Origins and resolutions with no finite grid: NaN was cast to int, then "no room for the robot to start".
nbv_add_refused_file(yaml_fuzz_nan_covering_min yaml_fuzz_nan_covering_min.yaml
                     "'origin' and 'resolution' give no usable grid: no finite grid of 0\\.5 m cells")
nbv_add_refused_file(yaml_rotated_nan_covering yaml_rotated_nan_covering.yaml
                     "'origin' and 'resolution' give no usable grid: no finite grid of 1e-300 m cells")

# Start headings outside [-pi, pi) aborted in OMPL's SO2 assertion (exit 134); they are headings like any other and
# run, wrapped (3.2 rad is printed as 3.2 - 2 pi, pi as -pi). Exact, so that the start is not jittered.
nbv_add_regression(start_yaw_3_2 0 "start \\(1\\.25, 1\\.00, -3\\.08\\).* after 5 s simulated" --start 1.25,1.0,3.2
                   --exact)
nbv_add_regression(start_yaw_pi 0 "start \\(1\\.25, 1\\.00, -3\\.14\\).* after 5 s simulated" --start
                   1.25,1.0,3.141592653589793 --exact)
# At (0, 0) the maze's outer wall is what refuses the start, not its heading; the refusal names the map.
nbv_add_regression(
    start_yaw_pi_in_wall 1
    "--start \\(0\\.00, 0\\.00\\) puts the robot inside or against a wall of map '[^']*maze_20x20\\.yaml'" --start
    0,0,3.141592653589793)
# The sidecar's start_pose yaw of 4 rad, beside a copy of the maze.
set(yaw4_dir ${CMAKE_CURRENT_BINARY_DIR}/start_pose_yaw4)
file(COPY ${PROJECT_SOURCE_DIR}/maps/maze_20x20.yaml ${PROJECT_SOURCE_DIR}/maps/maze_20x20.pgm DESTINATION ${yaw4_dir})
configure_file(${NBV_REGRESSION_DATA}/start_pose_yaw4.exploration.yaml ${yaw4_dir}/maze_20x20.exploration.yaml COPYONLY)
nbv_add_regression(sidecar_start_yaw_4 0 "start \\(1\\.25, 1\\.00, -2\\.28\\).* after 5 s simulated" --map
                   ${yaw4_dir}/maze_20x20.yaml --exact)

# Height bands reaching beyond the octree's key range (segfault): sliced within the range, which holds every voxel.
nbv_add_regression(slice_z_below_key_range 0 "geb079\\.bt.* after 5 s simulated" --map
                   ${PROJECT_SOURCE_DIR}/maps/geb079.bt --slice-z -3000,0.5)
nbv_add_regression(slice_z_above_key_range 0 "geb079\\.bt.* after 5 s simulated" --map
                   ${PROJECT_SOURCE_DIR}/maps/geb079.bt --slice-z 0.2,5000)
