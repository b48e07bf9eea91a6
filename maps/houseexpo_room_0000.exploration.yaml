# nbv_explore's defaults for the HouseExpo floor plan (see maps/README.md), rasterised at 5 cm.
cell_size_m: 0.05
coverage_thresholds_percent: [50, 70, 90]
time_limit_s: 600
