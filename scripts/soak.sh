#!/usr/bin/env bash
# Explores a generated family of worlds with every planner and reports what happened: collisions, outcomes by
# kind, runs that said "complete" below 90 % of the observable area, and the share of runs that reached 90 %.
#   scripts/soak.sh OUT_DIR [WORLDS] [TRIALS] [EXTRA nbv_benchmark OPTIONS...]
# WORLDS (default 12) come from scripts/generate_worlds.py --seed 1 at 0.03, 0.05 and 0.1 m; TRIALS (default 2)
# seeds (1 to TRIALS) per planner and world, each run to its world's sidecar time limit: 4 times the full-knowledge
# reference route's time to 90 % from the slowest of those seeds' starts. The summary goes to OUT_DIR/summary.md.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out=${1:?usage: soak.sh OUT_DIR [WORLDS] [TRIALS] [nbv_benchmark options...]}
worlds=${2:-12}
trials=${3:-2}
shift $(( $# < 3 ? $# : 3 ))
benchmark="${NBV_BENCHMARK:-$root/build/bin/nbv_benchmark}"  # another build: NBV_BENCHMARK=PATH
reference_tool="$(dirname "$benchmark")/nbv_reference_route"
for tool in "$benchmark" "$reference_tool"; do
    [ -x "$tool" ] || { echo "soak: $tool not built: run scripts/configure_and_build.sh" >&2; exit 1; }
done

mkdir -p "$out"
/usr/bin/python3 "$root/scripts/generate_worlds.py" "$out/worlds" --count "$worlds" --seed 1 \
    --reference-tool "$reference_tool" --reference-seeds "$(seq -s, 1 "$trials")"
maps=$(paste -sd, "$out/worlds/worlds.txt")
"$benchmark" --maps "$maps" --trials "$trials" --out "$out/runs" --overwrite --quiet "$@" | tee "$out/benchmark.txt"
rm -f "$out/soak.db"
ompl_benchmark_statistics "$out"/runs/*.log -d "$out/soak.db" > /dev/null
/usr/bin/python3 "$root/scripts/soak_summary.py" "$out/soak.db" | tee "$out/summary.md"
