#!/bin/sh
# The soak of teams over 50 generated worlds (25 at 50 mm, 25 at 100 mm cells): nearest_frontier and tour_nbv, one
# trial each, with 2 and with 4 robots, 600 s. Usage: soak.sh BIN (the installed tools' folder) SCRATCH [OPTIONS...],
# from the folder that gets soak.md; OPTIONS go to every nbv_benchmark run (2026-12-25-team-maps/soak.sh's modes).
set -e
B=$1
S=$2
shift 2
here=$(dirname "$0")
/usr/bin/python3 "$here/../../../scripts/generate_worlds.py" $S/worlds --count 50 --seed 11 --resolutions 0.05,0.1 -j 1
maps=$(ls $S/worlds/*.yaml | grep -v exploration | paste -sd, -)
for robots in 2 4; do
    $B/nbv_benchmark --maps $maps --planners nearest_frontier,tour_nbv --trials 1 --robots $robots --time-limit 600 \
        -j 2 --quiet --no-reference --out $S/soak$robots "$@"
done
/usr/bin/python3 "$here/../../python/soak_check.py" $S/soak2 $S/soak4 | sed "s|$S/||" > soak.md
