#!/bin/sh
# The simulator's speed with 1, 2 and 4 robots: one 900 s episode each on the maze, one at a time on an idle machine.
# Usage: speed.sh BIN (the installed tools' folder), from this folder.
set -e
B=$1
for planner in nearest_frontier tour_nbv; do
    for robots in 1 2 4; do
        $B/nbv_explore --map ../../../maps/maze_20x20.yaml --planner $planner --robots $robots --seed 1 \
            --time-limit 900 --quiet --out /tmp/nbv_team_speed | head -1
    done
done
