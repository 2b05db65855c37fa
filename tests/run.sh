#!/usr/bin/env bash
# Runs every test program and script, adds up their "#result P F" lines and ends with the
# line "N passed, M failed". A program that exits without its #result line, or non-zero with
# no failure counted, counts as one failure. Usage: tests/run.sh BUILD_DIR
# The tests run SS_TEST_JOBS at a time (default: one per CPU; none of them times itself or
# shares a work file with another), each into its own log; the logs are printed in the order
# below, each as soon as it and those before it are done, so the output does not depend on
# the number of jobs.
set -u
build=${1:-build}
jobs_max=${SS_TEST_JOBS:-$(nproc 2>/dev/null || echo 1)}
case $jobs_max in ''|*[!0-9]*|0) jobs_max=1;; esac
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
# under the sanitizers (SS_SANITIZE, make sanitize) Python loads an instrumented
# libstratsamp.so: the runtimes must come first in the process, and Python's own memory at
# exit is not the library's leak
pyenv=
if [ "${SS_SANITIZE:-0}" = 1 ]; then
  pyenv="LD_PRELOAD=$(${CC:-cc} -print-file-name=libasan.so):$(${CC:-cc} -print-file-name=libubsan.so) ASAN_OPTIONS=detect_leaks=0"
fi
# every test as "how:path": the compiled programs, the scripts, the Python tests
tasks=()
for t in "$build"/tests/test_*; do
  [ -x "$t" ] && [ -f "$t" ] || continue
  case "$t" in *.sh|*.py) continue;; esac
  tasks+=("bin:$t")
done
for t in tests/test_*.sh; do [ -f "$t" ] && tasks+=("sh:$t"); done
for t in tests/test_*.py; do [ -f "$t" ] && tasks+=("py:$t"); done
n=${#tasks[@]}

start() { # index: runs the task in the background into $dir/INDEX.log and .rc
  local spec=${tasks[$1]}
  local how=${spec%%:*} path=${spec#*:}
  (
    case $how in
      bin) "$path" ;;
      sh) env BUILD="$build" bash "$path" ;;
      py) env BUILD="$build" $pyenv /usr/bin/python3 "$path" ;;
    esac >"$dir/$1.log" 2>&1
    echo $? >"$dir/$1.tmp" && mv "$dir/$1.tmp" "$dir/$1.rc"
  ) &
}
pass=0; fail=0
report() { # index: prints the task's log and adds up its result
  local name; name=$(basename "${tasks[$1]#*:}")
  local rc; rc=$(cat "$dir/$1.rc")
  local line; line=$(grep '^#result ' "$dir/$1.log" | tail -n 1)
  grep -v '^#result ' "$dir/$1.log"
  if [ -z "$line" ]; then
    echo "FAIL $name: exit $rc without a #result line"; fail=$((fail + 1)); return
  fi
  set -- $line
  pass=$((pass + $2)); fail=$((fail + $3))
  if [ "$rc" -ne 0 ] && [ "$3" -eq 0 ]; then echo "FAIL $name: exit $rc"; fail=$((fail + 1)); fi
}
next=0; shown=0; running=0
while [ "$shown" -lt "$n" ]; do
  while [ "$next" -lt "$n" ] && [ "$running" -lt "$jobs_max" ]; do
    start "$next"; next=$((next + 1)); running=$((running + 1))
  done
  progress=0
  for ((i = shown; i < next; ++i)); do   # count the finished ones still running in $running
    if [ -f "$dir/$i.rc" ] && [ ! -f "$dir/$i.counted" ]; then
      : >"$dir/$i.counted"; running=$((running - 1)); progress=1
    fi
  done
  while [ "$shown" -lt "$next" ] && [ -f "$dir/$shown.counted" ]; do
    report "$shown"; shown=$((shown + 1)); progress=1
  done
  [ "$progress" = 1 ] || sleep 0.2
done
wait
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
