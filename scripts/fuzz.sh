#!/usr/bin/env bash
# Builds the loaders' libFuzzer harnesses with clang, ASan and UBSan into build-fuzz/, then runs each for SECONDS
# (default 20) over its committed seed corpus (tests/fuzz/corpus/<loader>/; tests/fuzz/harnesses.txt lists both).
# New inputs go to build-fuzz/corpus/, findings to build-fuzz/findings/; a finding fails the run. A crash worth
# keeping goes into the seed corpus once it is fixed.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=${1:-20}
shift || true
"$root/scripts/setup.sh"
build="$root/build-fuzz"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
      -DCMAKE_CXX_COMPILER=clang++-14 -DNBV_FUZZ=ON -DNBV_BUILD_TESTS=OFF -DNBV_BUILD_BENCHMARKS=OFF -DNBV_BUILD_PYTHON=OFF > /dev/null
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target fuzz_harnesses > "$build/fuzz_build.log"

# Every harness with its seed corpus, from the one list that the build reads too.
declare -A corpus=()
all=()
while read -r harness folder; do
    corpus[$harness]=$folder
    all+=("$harness")
done < <(grep '^Fuzz' "$root/tests/fuzz/harnesses.txt")
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=("${all[@]}")
for harness in "${harnesses[@]}"; do
    if [ -z "${corpus[$harness]:-}" ]; then
        echo "fuzz: unknown harness '$harness' (tests/fuzz/harnesses.txt lists: ${all[*]})" >&2
        exit 1
    fi
done
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
for harness in "${harnesses[@]}"; do
    work="$build/corpus/${corpus[$harness]}"
    findings="$build/findings/$harness"
    mkdir -p "$work" "$findings"
    log="$build/$harness.log"
    if "$build/bin/$harness" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
           -artifact_prefix="$findings/" "$work" "$root/tests/fuzz/corpus/${corpus[$harness]}" > "$log" 2>&1; then
        result="ok"
    else
        result="FINDING (see $log and $findings/)"
        failed=1
    fi
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    echo "fuzz: $harness: ${runs:-?} executions in ${seconds} s: $result"
done
exit $failed
