# 20 x 20 m maze after the paper's Gazebo maze; see maps/README.md. Written by scripts/make_maze.py.
image: maze_20x20.pgm
mode: trinary
resolution: 0.05
origin: [-0.15, -0.15, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
# nbv_explore sidecar keys (map_server ignores them):
start_pose: [1.25, 1.00, 0.0]
coverage_thresholds_m2: [120, 240, 360]
