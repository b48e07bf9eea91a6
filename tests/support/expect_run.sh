#!/usr/bin/env bash
# expect_run.sh EXPECTED_EXIT REGEX -- COMMAND [ARGS...]
#
# Runs COMMAND with its address space bounded and passes only when it exits with EXPECTED_EXIT *and* its output
# (stdout and stderr together) matches the extended regular expression REGEX. ctest's PASS_REGULAR_EXPRESSION
# alone ignores the exit code, so a crash after the right words, or a refusal that should have been a run, would
# pass; the time bound is the test's ctest TIMEOUT.
#
# The bound is NBV_TEST_MEMORY_KB kilobytes of virtual memory (default 2 GB), so that a file which makes the tool
# allocate gigabytes fails here instead of slowing the machine; 0 lifts it (a sanitizer build reserves terabytes of
# shadow memory).
set -u

if [ $# -lt 4 ] || [ "$3" != "--" ]; then
    echo "usage: $0 EXPECTED_EXIT REGEX -- COMMAND [ARGS...]" >&2
    exit 2
fi
expected_exit=$1
pattern=$2
shift 3

memory_kb=${NBV_TEST_MEMORY_KB:-2097152}
# A file, not a variable: a hostile header echoed by a library may hold NUL bytes.
output=$(mktemp)
trap 'rm -f "$output"' EXIT
(
    if [ "$memory_kb" != 0 ]; then ulimit -v "$memory_kb" || exit 125; fi
    exec "$@"
) >"$output" 2>&1
status=$?

cat -v "$output"
echo "--- exit status $status (expected $expected_exit)"
if [ "$status" -ne "$expected_exit" ]; then
    echo "FAIL: exit status $status, expected $expected_exit"
    exit 1
fi
if ! grep -aEq -- "$pattern" "$output"; then
    echo "FAIL: the output does not match: $pattern"
    exit 1
fi
echo "PASS"
