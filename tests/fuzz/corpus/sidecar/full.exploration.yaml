start_pose: [1.0, 2.0, 0.5]
coverage_thresholds_percent: [50, 90]
time_limit_s: 600
cell_size_m: 0.1
