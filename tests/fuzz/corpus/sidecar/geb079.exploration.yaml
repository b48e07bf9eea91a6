# nbv_explore's defaults for Freiburg building 079 (see maps/README.md): the 3D OctoMap cut at the robot's height.
slice_min_z_m: 0.2
slice_max_z_m: 0.5
coverage_thresholds_percent: [50, 70, 90]
time_limit_s: 1200
