#!/usr/bin/env bash
# Runs a group of GoogleTest tests (one program, usually with a --gtest_filter) as one CTest
# entry, so that the entry tells what happened inside it:
#   - a failing test (or a crash) fails the entry with the program's exit code;
#   - a filter that selects no test fails it (exit 1): a renamed test must not vanish unseen;
#   - when every test that ran passed but some were skipped (GTEST_SKIP), it exits 77, which
#     the CMake helper rotlab_gtest_group() declares as the entry's SKIP_RETURN_CODE, so CTest
#     shows it as skipped, and the skipped tests are listed.
# Usage: gtest-group.sh COMMAND [ARGS...]   (COMMAND may be a launcher such as xvfb-run -a PROG)
set -uo pipefail
[ $# -ge 1 ] || { echo "usage: $0 COMMAND [ARGS...]" >&2; exit 2; }
log=$(mktemp "${TMPDIR:-/tmp}/gtest-group.XXXXXX") || exit 1
trap 'rm -f "$log"' EXIT

# Under xvfb-run -e FILE: what the X server says (a lost display shows up there), this run's
# only (xvfb-run appends to FILE).
xvfb_log=""
if [ "$(basename "$1")" = xvfb-run ]; then
  prev=""
  for arg in "$@"; do
    [ "$prev" = "-e" ] && xvfb_log=$arg
    prev=$arg
  done
fi

run_once() {
  [ -n "$xvfb_log" ] && : > "$xvfb_log"
  "$@" 2>&1 | tee "$log"
  rc=${PIPESTATUS[0]}
}
run_once "$@"
# Under the sanitizers the leak check runs at exit, and LeakSanitizer's own tracer can crash
# ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error"): a nonzero exit
# that is neither a failed test nor a leak. When every test passed and no sanitizer reported
# anything else, the group runs once more (tests/gui/process_run.hpp has the same rule for the
# programs a test starts).
if [ "$rc" -ne 0 ] && grep -q 'LeakSanitizer has encountered a fatal error' "$log" \
    && grep -q '^\[  PASSED  \] [0-9]' "$log" && ! grep -q '^\[  FAILED  \]' "$log" \
    && ! grep -q -E '^==[0-9]+==ERROR: |runtime error: ' "$log"; then
  echo "gtest-group: LeakSanitizer's tracer failed after every test passed; running the group once more"
  run_once "$@"
fi
if [ "$rc" -ne 0 ]; then
  if [ -n "$xvfb_log" ] && [ -s "$xvfb_log" ]; then
    echo "gtest-group: the end of Xvfb's log $xvfb_log:"
    tail -n 20 "$xvfb_log"
  fi
  exit "$rc"
fi

# GoogleTest's summary: "[==========] 12 tests from 3 test suites ran. (345 ms total)".
ran=$(sed -n 's/^\[==========\] \([0-9][0-9]*\) tests\{0,1\} from .* ran\..*/\1/p' "$log" | tail -n 1)
if [ -z "$ran" ]; then
  echo "gtest-group: no GoogleTest summary in the output" >&2
  exit 1
fi
if [ "$ran" -eq 0 ]; then
  echo "gtest-group: the filter selected no test: $*" >&2
  exit 1
fi
if grep -q '^\[  SKIPPED \] [0-9][0-9]* tests\{0,1\}, listed below' "$log"; then
  echo "gtest-group: $ran tests ran; skipped:"
  sed -n 's/^\[  SKIPPED \] \([A-Za-z_][A-Za-z0-9_]*\.[A-Za-z0-9_/]*\).*/  \1/p' "$log" | sort -u
  exit 77
fi
exit 0
