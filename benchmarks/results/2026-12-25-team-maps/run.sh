#!/bin/sh
# Teams on the maze, nav2_depot and Willow: 1 robot, and 2 and 4 robots coordinated by utility reduction on one
# shared map and on maps of their own merged within 10 m, and by assignment on one shared map; the same seeds for
# every team. Willow, whose episodes are long, has three teams in this session's time: one robot and 2 robots with
# the map's 7200 s, 4 robots with 3600 s (one robot reached 90 % by 3306 s at the latest), all on a shared map.
# Usage: run.sh BIN (the installed tools' folder), from this folder; tables.sh then makes the tables.
set -e
B=$1
M=../../../maps
sweep() {  # sweep MAP TRIALS PLANNERS OUT [OPTIONS...]
    map=$1 trials=$2 planners=$3 out=$4
    shift 4
    $B/nbv_benchmark --maps $M/$map.yaml --planners $planners --trials $trials -j 2 --quiet --no-reference \
        --out $map/$out "$@"
    gzip -f $map/$out/$map.log
}
for map in maze_20x20 nav2_depot; do
    P=nearest_frontier,tour_nbv,overshoot_rrt
    sweep $map 5 $P robots1
    for robots in 2 4; do
        sweep $map 5 $P robots${robots} --robots $robots
        sweep $map 5 $P robots${robots}_10m --robots $robots --comm-range 10
        sweep $map 5 $P robots${robots}_assignment --robots $robots --coordination assignment
    done
done
P=nearest_frontier,tour_nbv
sweep willow-full 3 $P robots1
sweep willow-full 3 $P robots2 --robots 2
sweep willow-full 3 $P robots4 --robots 4 --time-limit 3600
./tables.sh
