#!/bin/sh
# A sweep stopped by SIGTERM writes the logs of the trials that finished, marked stopped_early, which
# ompl_benchmark_statistics loads, and exits 143 (128 + SIGTERM).
#   stops_on_sigterm.sh NBV_BENCHMARK OUT_DIR
set -u
benchmark=$1
out=$2
rm -rf "$out" "$out.db"
"$benchmark" --planners nearest_frontier --trials 200 --time-limit 60 -j 1 --quiet --no-reference --out "$out" &
pid=$!
sleep 3
kill -TERM "$pid"
wait "$pid"
status=$?
[ "$status" -eq 143 ] || { echo "exit status $status, not 143"; exit 1; }
ompl_benchmark_statistics "$out/maze_20x20.log" -d "$out.db" > /dev/null || exit 1
grep -q 'stopped_early BOOLEAN' "$out/maze_20x20.log" || exit 1
echo "exit=$status loaded"
