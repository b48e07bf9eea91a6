#!/bin/sh
# Teams on the maze, nav2_depot and Willow: 1 robot, and 2 and 4 robots coordinated by utility reduction on one
# shared map and on maps of their own merged within 10 m, and by assignment on one shared map; the same seeds for
# every team.
# Usage: run.sh BIN (the installed tools' folder), from this folder.
set -e
B=$1
M=../../../maps
sweep() {  # sweep MAP TRIALS PLANNERS OUT [OPTIONS...]
    map=$1 trials=$2 planners=$3 out=$4
    shift 4
    $B/nbv_benchmark --maps $M/$map.yaml --planners $planners --trials $trials -j 2 --quiet --no-reference \
        --out $map/$out "$@"
    ompl_benchmark_statistics $map/$out/$map.log -d $map/$out.db > /dev/null
}
team_sweeps() {  # team_sweeps MAP TRIALS PLANNERS
    sweep $1 $2 $3 robots1
    for robots in 2 4; do
        sweep $1 $2 $3 robots${robots} --robots $robots
        sweep $1 $2 $3 robots${robots}_10m --robots $robots --comm-range 10
        sweep $1 $2 $3 robots${robots}_assignment --robots $robots --coordination assignment
    done
    (cd $1 && /usr/bin/python3 ../../../python/team_table.py --plot ../$1.png 1=robots1.db 2/reduce_utility=robots2.db \
        2/reduce_utility/10=robots2_10m.db 2/assignment=robots2_assignment.db 4/reduce_utility=robots4.db \
        4/reduce_utility/10=robots4_10m.db 4/assignment=robots4_assignment.db) > $1.md
}
team_sweeps maze_20x20 5 nearest_frontier,tour_nbv,overshoot_rrt
team_sweeps nav2_depot 5 nearest_frontier,tour_nbv,overshoot_rrt
team_sweeps willow-full 3 nearest_frontier,tour_nbv
