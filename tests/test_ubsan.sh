#!/usr/bin/env bash
# tests/test_ubsan.sh - tests/ubsan_probe.c built with -fsanitize=undefined
# -fno-sanitize-recover=all by gcc at -O1 and by clang (where installed) at -O2, and run: any
# undefined operation in the sampler or the generators at their edges stops it with a runtime
# error. (make sanitize runs the whole suite under ASan+UBSan; this is the quick part of it
# that every make test runs.) Prints "#result P F". BUILD names the build dir.
set -u
cd "$(dirname "$0")/.." || exit 1
B=${BUILD:-build}/test_ubsan
mkdir -p "$B" || exit 1
unset MAKEFLAGS MFLAGS MAKELEVEL CFLAGS LDFLAGS CC GL
pass=0; fail=0
for cc_o in gcc:-O1 clang:-O2; do
  cc=${cc_o%%:*}
  command -v $cc >/dev/null 2>&1 || { [ $cc = gcc ] && { echo "FAIL gcc not found"; fail=$((fail + 1)); }; continue; }
  for o in ${cc_o#*:}; do
    out=$B/probe-$cc$o
    if ! $cc -std=c99 -Wall -Wextra -pedantic -Werror -I. $o -g -fsanitize=undefined -fno-sanitize-recover=all \
         -o "$out" tests/ubsan_probe.c -lm >"$out.log" 2>&1; then
      echo "FAIL $cc $o: the UBSan probe does not build"; head -n 5 "$out.log" | sed 's/^/     | /'; fail=$((fail + 1)); continue
    fi
    UBSAN_OPTIONS=print_stacktrace=1 "$out" >"$out.run" 2>&1; rc=$?
    line=$(grep '^#result ' "$out.run" | tail -n 1)
    if [ $rc = 0 ] && [ -n "$line" ] && ! grep -q 'runtime error' "$out.run"; then
      echo "ok   $cc $o -fsanitize=undefined: the probe runs clean (${line#\#result })"; pass=$((pass + 1))
    else
      echo "FAIL $cc $o -fsanitize=undefined: exit $rc"; grep -m 3 -A 4 'runtime error\|^FAIL' "$out.run" | sed 's/^/     | /'; fail=$((fail + 1))
    fi
  done
done
echo "#result $pass $fail"
[ "$fail" -eq 0 ]
