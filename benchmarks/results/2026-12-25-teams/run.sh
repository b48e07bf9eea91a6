#!/bin/sh
# The maze with teams of 1, 2 and 4 robots, uncoordinated and coordinated, three planners, 5 trials each.
# Usage: run.sh BIN (the installed tools' folder), from this folder.
set -e
B=$1
P=nearest_frontier,tour_nbv,overshoot_rrt
common="--maps ../../../maps/maze_20x20.yaml --planners $P --trials 5 -j 2 --quiet --no-reference"
$B/nbv_benchmark $common --out robots1
for robots in 2 4; do
    for coordination in none reduce_utility; do
        $B/nbv_benchmark $common --robots $robots --coordination $coordination --out robots${robots}_$coordination
    done
done
for d in robots*; do ompl_benchmark_statistics $d/maze_20x20.log -d $d.db > /dev/null; done
/usr/bin/python3 ../../python/team_table.py 1=robots1.db 2/none=robots2_none.db 2/reduce_utility=robots2_reduce_utility.db \
    4/none=robots4_none.db 4/reduce_utility=robots4_reduce_utility.db > table.md
