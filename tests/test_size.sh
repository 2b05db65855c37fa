#!/usr/bin/env bash
# tests/test_size.sh - the QMC family alone adds at most 4 KB of code: .text of the gcc -Os
# object with every family but QMC opted out, minus .text of the object with every family
# opted out (tests/size.sh defines the measurement). Also checks that every family's
# object builds at -Os. Prints "#result P F".
set -u
cd "$(dirname "$0")/.." || exit 1
LIMIT=4096
out=$(mktemp); trap 'rm -f "$out"' EXIT
pass=0; fail=0
if SIZE_OUT="$out" bash tests/size.sh gcc; then pass=$((pass + 1)); else echo "FAIL a size build does not compile"; fail=$((fail + 1)); fi
core=$(awk '$2 == "core" { print $3 }' "$out"); qmc=$(awk '$2 == "qmc" { print $3 }' "$out")
if [ -n "$core" ] && [ -n "$qmc" ]; then
  d=$((qmc - core))
  if [ "$d" -le "$LIMIT" ]; then echo "ok   QMC adds $d bytes of .text at gcc -Os (limit $LIMIT; absolute $qmc)"; pass=$((pass + 1))
  else echo "FAIL QMC adds $d bytes of .text at gcc -Os, over the $LIMIT-byte limit (absolute $qmc, core $core)"; fail=$((fail + 1)); fi
else echo "FAIL no QMC size measured"; fail=$((fail + 1)); fi
echo "#result $pass $fail"
[ "$fail" -eq 0 ]
