# nbv_explore's defaults for the Willow Garage floor (see maps/README.md). Start poses are drawn from the seed.
coverage_thresholds_percent: [50, 70, 90]
time_limit_s: 7200
