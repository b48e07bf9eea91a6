#!/usr/bin/env bash
# The main job: installs what is needed, builds, and explores the bundled 20 x 20 m maze with the paper's
# overshoot RRT (seed 1, 900 simulated seconds). Outputs go to results/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/configure_and_build.sh"
"$root/build/bin/nbv_explore" --out "$root/results/demo" "$@"
echo "demo: pictures and figures in results/demo/: map.png coverage.png coverage.csv summary.json map.bt"
