#!/usr/bin/env bash
# Runs the same episodes with two builds of nbv_explore, alternately, and prints each one's wall time, its speed
# against real time and the ratio; it also says whether the two builds drove the same episode (the same coverage
# log apart from the planning wall time, and the same map file).
#   scripts/compare_throughput.sh REFERENCE_NBV_EXPLORE NEW_NBV_EXPLORE [ROUNDS]
# Episodes: the default maze (seed 1, to its end) and Willow Garage (seed 1, 3600 s).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
reference=${1:?usage: compare_throughput.sh REFERENCE_NBV_EXPLORE NEW_NBV_EXPLORE [ROUNDS]}
new=${2:?usage: compare_throughput.sh REFERENCE_NBV_EXPLORE NEW_NBV_EXPLORE [ROUNDS]}
rounds=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

episodes=("maze:--map $root/maps/maze_20x20.yaml --seed 1"
          "willow:--map $root/maps/willow-full.yaml --seed 1 --time-limit 3600")

wall_time() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["wall_time_s"])' "$1"; }
simulated_time() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["simulated_time_s"])' "$1"; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

for episode in "${episodes[@]}"; do
    name=${episode%%:*}
    args=${episode#*:}
    for build in reference new; do : > "$work/$name.$build.times"; done
    for ((round = 1; round <= rounds; ++round)); do
        for build in reference new; do
            binary=$([ "$build" = reference ] && echo "$reference" || echo "$new")
            out="$work/$name.$build"
            # shellcheck disable=SC2086  # the episode's options are words
            "$binary" $args --quiet --out "$out" > "$out.log" 2>&1 || { cat "$out.log" >&2; exit 1; }
            wall_time "$out/summary.json" >> "$work/$name.$build.times"
        done
    done
    simulated=$(simulated_time "$work/$name.new/summary.json")
    ref_wall=$(median < "$work/$name.reference.times")
    new_wall=$(median < "$work/$name.new.times")
    same="different"
    if cmp -s <(cut -d, -f1-4 "$work/$name.reference/coverage.csv") <(cut -d, -f1-4 "$work/$name.new/coverage.csv") &&
        cmp -s "$work/$name.reference/map.bt" "$work/$name.new/map.bt"; then
        same="the same"
    fi
    awk -v n="$name" -v s="$simulated" -v r="$ref_wall" -v w="$new_wall" -v same="$same" -v k="$rounds" 'BEGIN {
        printf "%s: %.1f s simulated; reference %.2f s (%.0fx real time), new %.2f s (%.0fx), %.2fx faster; episode %s (median of %d)\n",
               n, s, r, s / r, w, s / w, r / w, same, k }'
done
