#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy's checks) over every source file of build/ (configured by configure_and_build.sh).
# Fails on any finding.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cmake -S "$root" -B "$root/build" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > /dev/null
cd "$root"
mapfile -t sources < <(git ls-files 'src/*.cpp' 'ompl_plugins/*.cpp' 'apps/*.cpp')
run-clang-tidy-14 -quiet -p build -j "$(nproc 2>/dev/null || echo 2)" "${sources[@]}"
