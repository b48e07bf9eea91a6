#!/bin/sh
# SIGTERM while a sweep computes its reference routes (the Willow floor's, one per seed: many seconds on one thread)
# stops it there, before any trial, within a route or two instead of after all eight (about 30 s on one thread):
# exit 143, the journal kept for --resume.
#   stops_during_references.sh NBV_BENCHMARK MAPS_DIR OUT_DIR
set -u
benchmark=$1
maps=$2
out=$3
rm -rf "$out"
"$benchmark" --maps "$maps/willow-full.yaml" --planners nearest_frontier --trials 8 --time-limit 30 -j 1 --quiet \
    --out "$out" > "$out.stdout" 2>&1 &
pid=$!
sleep 2
kill -TERM "$pid"
signalled=$(date +%s)
wait "$pid"
status=$?
waited=$(($(date +%s) - signalled))
[ "$waited" -le 15 ] || { echo "took $waited s to stop"; exit 1; }
[ "$status" -eq 143 ] || { echo "exit status $status, not 143"; cat "$out.stdout"; exit 1; }
grep -q "after 0 of 8 trials" "$out.stdout" || { cat "$out.stdout"; exit 1; }
test -f "$out/sweep.journal" || exit 1
echo "exit=$status before any trial"
