#!/bin/sh
# The decision benchmark's snapshots, made anew in a folder of their own, are the committed ones byte for byte.
#   reproduces_snapshots.sh NBV_DECISION_BENCHMARK MAPS_DIR WORK_DIR
set -eu
benchmark=$1 maps=$2 work=$3
rm -rf "$work"
"$benchmark" --make-snapshots "$work"
[ "$(ls "$work" | wc -l)" -eq 6 ]
for made in "$work"/*; do
    cmp "$made" "$maps/$(basename "$made")"
done
echo "the committed snapshots, byte for byte"
