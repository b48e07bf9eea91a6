#!/bin/sh
# Table II's maze sweep in the three localization modes: every planner, 20 trials, realistic sensing; the table of
# pose errors and map accuracy (table.md) and Table II per mode (report-MODE/table2.md).
# Usage, from this folder: sh run.sh BIN   (BIN holds the installed nbv_benchmark; about 9 minutes on 2 cores)
set -e
B=$1
for mode in exact odometry scan-matching; do
    "$B"/nbv_benchmark --maps ../../../maps/maze_20x20.yaml --trials 20 -j 2 --quiet --localization $mode --out $mode
    ompl_benchmark_statistics $mode/maze_20x20.log -d $mode.db
    /usr/bin/python3 ../../../scripts/report.py $mode.db report-$mode
done
/usr/bin/python3 ../../python/localization_table.py exact=exact.db odometry=odometry.db \
    scan-matching=scan-matching.db > table.md
