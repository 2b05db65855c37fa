#!/usr/bin/env bash
# tests/test_size.sh - what a scene that needs little pays (tests/size.sh defines the measure):
#   1. host gcc -Os: the QMC family alone adds at most 4 KB of .text over the core (every
#      family opted out), and every family's object builds at -Os;
#   2. Cortex-M0 (arm-none-eabi-gcc -mcpu=cortex-m0 -mthumb -Os): the Sobol-only build (every
#      family but QMC, and the renderer sampler, opted out) is at most 4096 bytes of .text.
#      Needs gcc-arm-none-eabi and either its newlib or Debian's libnewlib-dev headers
#      (/usr/include/newlib); without the compiler the check is reported as not run, and is a
#      failure when SS_REQUIRE_M0=1 (CI sets it).
# Prints "#result P F".
set -u
cd "$(dirname "$0")/.." || exit 1
LIMIT=4096
out=$(mktemp); out0=$(mktemp); trap 'rm -f "$out" "$out0"' EXIT
pass=0; fail=0
ok() { echo "ok   $*"; pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }
if SIZE_OUT="$out" bash tests/size.sh gcc >/dev/null; then ok "every size build compiles at gcc -Os"; else bad "a size build does not compile"; fi
core=$(awk '$2 == "core" { print $3 }' "$out"); qmc=$(awk '$2 == "qmc" { print $3 }' "$out")
if [ -n "$core" ] && [ -n "$qmc" ]; then
  d=$((qmc - core))
  if [ "$d" -le "$LIMIT" ]; then ok "QMC adds $d bytes of .text at gcc -Os (limit $LIMIT; absolute $qmc)"
  else bad "QMC adds $d bytes of .text at gcc -Os, over the $LIMIT-byte limit (absolute $qmc, core $core)"; fi
else bad "no QMC size measured"; fi
if command -v arm-none-eabi-gcc >/dev/null; then
  fl="-mcpu=cortex-m0 -mthumb"
  # the compiler's own newlib, else the target-independent headers of libnewlib-dev
  printf '#include <stdint.h>\n' | arm-none-eabi-gcc $fl -x c -fsyntax-only - 2>/dev/null ||
    fl="$fl --sysroot=/nonexistent -isystem /usr/include/newlib"
  if SIZE_FLAGS="$fl" SIZE_OUT="$out0" bash tests/size.sh arm-none-eabi-gcc >/dev/null; then
    q0=$(awk '$2 == "qmc" { print $3 }' "$out0")
    if [ -n "$q0" ] && [ "$q0" -le "$LIMIT" ]; then ok "the Sobol-only build is $q0 bytes of .text on Cortex-M0 -Os (limit $LIMIT)"
    else bad "the Sobol-only build is ${q0:-?} bytes of .text on Cortex-M0 -Os, over $LIMIT"; fi
  else bad "the Cortex-M0 size builds do not compile"; fi
elif [ "${SS_REQUIRE_M0:-0}" = 1 ]; then bad "no arm-none-eabi-gcc: the Cortex-M0 size is not measured (SS_REQUIRE_M0=1)"
else echo "not run: the Cortex-M0 size (no arm-none-eabi-gcc; install gcc-arm-none-eabi libnewlib-dev)"; fi
echo "#result $pass $fail"
[ "$fail" -eq 0 ]
