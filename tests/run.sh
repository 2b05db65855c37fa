#!/usr/bin/env bash
# Runs every test program and script, adds up their "#result P F" lines and ends with the
# line "N passed, M failed". A program that exits without its #result line, or non-zero with
# no failure counted, counts as one failure. Usage: tests/run.sh BUILD_DIR
set -u
build=${1:-build}
pass=0; fail=0
log=$(mktemp)
run_one() { # name, command...
  local name=$1; shift
  "$@" >"$log" 2>&1; local rc=$?
  local line; line=$(grep '^#result ' "$log" | tail -n 1)
  grep -v '^#result ' "$log"
  if [ -z "$line" ]; then
    echo "FAIL $name: exit $rc without a #result line"; fail=$((fail + 1)); return
  fi
  set -- $line
  pass=$((pass + $2)); fail=$((fail + $3))
  if [ "$rc" -ne 0 ] && [ "$3" -eq 0 ]; then echo "FAIL $name: exit $rc"; fail=$((fail + 1)); fi
}
for t in "$build"/tests/test_*; do
  [ -x "$t" ] && [ -f "$t" ] || continue
  case "$t" in *.sh|*.py) continue;; esac
  run_one "$(basename "$t")" "$t"
done
for t in tests/test_*.sh; do
  [ -f "$t" ] || continue
  run_one "$(basename "$t")" env BUILD="$build" bash "$t"
done
# under the sanitizers (SS_SANITIZE, make sanitize) Python loads an instrumented
# libstratsamp.so: the runtimes must come first in the process, and Python's own memory at
# exit is not the library's leak
pyenv=
if [ "${SS_SANITIZE:-0}" = 1 ]; then
  pyenv="LD_PRELOAD=$(${CC:-cc} -print-file-name=libasan.so):$(${CC:-cc} -print-file-name=libubsan.so) ASAN_OPTIONS=detect_leaks=0"
fi
for t in tests/test_*.py; do
  [ -f "$t" ] || continue
  run_one "$(basename "$t")" env BUILD="$build" $pyenv /usr/bin/python3 "$t"
done
rm -f "$log"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
