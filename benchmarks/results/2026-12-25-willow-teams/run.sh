#!/bin/sh
# Teams on Willow with tour_nbv, in every mode: 1 robot, and 2 and 4 robots coordinated by utility reduction on a
# shared map and on maps of their own merged within 10 m, and by assignment on a shared map; 3 trials (seeds 1 to
# 3), the same seeds for every team; the map's 7200 s, 3600 s for 4 robots (as in 2026-12-25-team-maps).
# Usage: run.sh BIN (the installed tools' folder), from this folder; tables.sh then makes the table.
set -e
B=$1
sweep() {  # sweep OUT [OPTIONS...]
    out=$1
    shift
    $B/nbv_benchmark --maps ../../../maps/willow-full.yaml --planners tour_nbv --trials 3 -j 2 --quiet \
        --no-reference --out willow-full/$out "$@"
    gzip -f willow-full/$out/willow-full.log
}
sweep robots1
for mode in "" _10m _assignment; do
    case $mode in
        _10m) options="--comm-range 10" ;;
        _assignment) options="--coordination assignment" ;;
        *) options="" ;;
    esac
    sweep robots2$mode --robots 2 $options
    sweep robots4$mode --robots 4 --time-limit 3600 $options
done
./tables.sh
