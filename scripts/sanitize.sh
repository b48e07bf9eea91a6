#!/usr/bin/env bash
# Builds the library and its unit tests with AddressSanitizer and UndefinedBehaviorSanitizer into build-sanitize/,
# then runs the unit tests (ctest label "unit"). Any report fails the run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNBV_SANITIZE=ON -DNBV_BUILD_PYTHON=OFF
cmake --build "$root/build-sanitize" -j "$(nproc 2>/dev/null || echo 2)"
cd "$root/build-sanitize"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$root/tests/support/lsan.supp"
ctest -L unit --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
