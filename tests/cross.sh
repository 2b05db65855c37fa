#!/usr/bin/env bash
# tests/cross.sh (make cross-test) - the same bits on every platform and compiler.
# Builds ssgen five ways, through the Makefile as the README says:
#   native  make BUILD=build-native CC=gcc ssgen                      (the reference)
#   arm     make BUILD=build-arm CC=arm-linux-gnueabihf-gcc LDFLAGS=-static ssgen, run by qemu-arm
#           (32-bit ARM, hard float: 32-bit size_t and long)
#   ppc     make BUILD=build-ppc CC=powerpc-linux-gnu-gcc LDFLAGS=-static ssgen, run by qemu-ppc
#           (32-bit big-endian PowerPC)
#   tcc     make BUILD=build-tcc CC=tcc ssgen
#   clang   make BUILD=build-clang CC=clang CFLAGS='-O2 -ffast-math' ssgen
# and compares `ssgen SAMPLER N --seed S --format bin` byte for byte with the native output for
# every sampler the native build has, N in 1 7 1000 4096 65536 (CROSS_NS overrides), seeds 0 1
# 0xFFFFFFFF. Then (unless CROSS_TESTS=0) it cross-builds the C tests tests/test_*.c that do
# not need extra libraries and runs them under qemu (big-endian and 32-bit checks of every
# family's exact invariants). Prints a table; exits non-zero on any difference or failure.
# Then (unless CROSS_EMBEDDED=0) tests/embedded.sh: the same bits on Cortex-M0 and M4
# (qemu-system-arm, semihosting) and on an ATmega2560 (simavr: 16-bit int, 8 KB of RAM), the
# -Werror builds, the freestanding build and the stack frames there (see that script).
# The sampler names come from the library (ssgen --list, or SS_KIND_COUNT's names).
# Needs: gcc, clang, tcc, make, gcc-arm-linux-gnueabihf, gcc-powerpc-linux-gnu (they bring
# libc6-dev-armhf-cross, libc6-dev-powerpc-cross), qemu-user (or qemu-user-static), and for
# the microcontrollers gcc-arm-none-eabi, libnewlib-arm-none-eabi, gcc-avr, avr-libc, simavr,
# qemu-system-arm.
set -u
cd "$(dirname "$0")/.." || exit 1
unset MAKEFLAGS MFLAGS MAKELEVEL CFLAGS LDFLAGS CC GL
NS=${CROSS_NS:-"1 7 1000 4096 65536"}
SEEDS="0 1 0xFFFFFFFF"
W=build-cross            # outputs and logs
rm -rf "$W" && mkdir -p "$W" || exit 1
# every kind the library has: ssgen --list where ssgen has it, else SS_KIND_COUNT's names
kind_list() {
  local l
  if [ -x build-native/ssgen ] && l=$(build-native/ssgen --list 2>/dev/null) && [ -n "$l" ]; then echo $l; return; fi
  printf '#define STRATSAMP_IMPLEMENTATION\n#include "stratsamp.h"\n#include <stdio.h>\nint main(void) { int k; for (k = 0; k < (int)SS_KIND_COUNT; ++k) puts(ss_kind_name((ss_kind)k)); return 0; }\n' >"$W/kinds.c"
  gcc -std=c99 -I. -o "$W/kinds" "$W/kinds.c" -lm && "$W/kinds" | tr '\n' ' '
}
qemu_for() { # arm|ppc -> the qemu-user binary
  local q
  for q in qemu-$1 qemu-$1-static; do command -v $q >/dev/null 2>&1 && { echo $q; return; }; done
}
QARM=$(qemu_for arm); QPPC=$(qemu_for ppc)
status=0

# ---- builds --------------------------------------------------------------------------------
declare -A RUN BUILT
build() { # name "runner" make-args...
  local name=$1 runner=$2; shift 2
  if make --no-print-directory "$@" ssgen >"$W/build-$name.log" 2>&1; then
    BUILT[$name]=1
  else
    BUILT[$name]=0; echo "BUILD FAILED: $name (make $*)"; sed 's/^/  | /' "$W/build-$name.log" | head -20
    status=1
  fi
  RUN[$name]=$runner
}
build native "" BUILD=build-native CC=gcc
targets=""
if command -v arm-linux-gnueabihf-gcc >/dev/null && [ -n "$QARM" ]; then
  build arm "$QARM" BUILD=build-arm CC=arm-linux-gnueabihf-gcc LDFLAGS=-static; targets="$targets arm"
else echo "MISSING: arm-linux-gnueabihf-gcc or qemu-arm"; status=1; fi
if command -v powerpc-linux-gnu-gcc >/dev/null && [ -n "$QPPC" ]; then
  build ppc "$QPPC" BUILD=build-ppc CC=powerpc-linux-gnu-gcc LDFLAGS=-static; targets="$targets ppc"
else echo "MISSING: powerpc-linux-gnu-gcc or qemu-ppc"; status=1; fi
build tcc "" BUILD=build-tcc CC=tcc; targets="$targets tcc"
build clang "" BUILD=build-clang CC=clang "CFLAGS=-O2 -ffast-math"; targets="$targets clang"
[ "${BUILT[native]}" = 1 ] || { echo "the native build failed"; exit 1; }
ALL=$(kind_list)
bin() { case $1 in native) echo build-native/ssgen;; arm) echo build-arm/ssgen;; ppc) echo build-ppc/ssgen;;
        tcc) echo build-tcc/ssgen;; clang) echo build-clang/ssgen;; esac; }

kinds=""
for k in $ALL; do build-native/ssgen $k 1 --format bin >/dev/null 2>&1 && kinds="$kinds $k"; done
echo "samplers in the native build:$kinds"

# ---- one sampler: every (N, seed) on every target; writes $W/K.res lines "target same total"
one_kind() {
  local k=$1 t n s ref out same total
  for n in $NS; do for s in $SEEDS; do
    build-native/ssgen $k $n --seed $s --format bin >"$W/$k.$n.$s.native" 2>&1 || echo "native failed: $k $n $s" >>"$W/$k.err"
  done; done
  for t in $targets; do
    same=0; total=0
    if [ "${BUILT[$t]}" = 1 ]; then
      for n in $NS; do for s in $SEEDS; do
        total=$((total + 1))
        out="$W/$k.$n.$s.$t"
        ${RUN[$t]} $(bin $t) $k $n --seed $s --format bin >"$out" 2>&1
        if cmp -s "$W/$k.$n.$s.native" "$out"; then same=$((same + 1)); rm -f "$out"
        else echo "$t differs: ssgen $k $n --seed $s --format bin ($(cmp "$W/$k.$n.$s.native" "$out" 2>&1 | head -c 120))" >>"$W/$k.err"; fi
      done; done
    fi
    echo "$t $same $total" >>"$W/$k.res"
  done
  rm -f "$W/$k".*.native
}
maxjobs=$(nproc 2>/dev/null || echo 2)
for k in $kinds; do
  while [ "$(jobs -rp | wc -l)" -ge "$maxjobs" ]; do wait -n 2>/dev/null || sleep 0.1; done
  one_kind $k &
done
wait

# ---- table ---------------------------------------------------------------------------------
printf '\n%-11s' sampler; for t in $targets; do printf ' %-12s' "$t"; done; printf '\n'
for k in $kinds; do
  printf '%-11s' $k
  for t in $targets; do
    set -- $(grep "^$t " "$W/$k.res" 2>/dev/null || echo "$t 0 0")
    if [ "${BUILT[$t]}" != 1 ]; then printf ' %-12s' "no build"
    elif [ "$2" = "$3" ] && [ "$3" != 0 ]; then printf ' %-12s' "same $2/$3"
    else printf ' %-12s' "DIFF $2/$3"; status=1; fi
  done
  printf '\n'
done
missing=""
for k in $ALL; do case " $kinds " in *" $k "*) ;; *) missing="$missing $k";; esac; done
[ -n "$missing" ] && echo "not in this build (skipped):$missing"
cat "$W"/*.err 2>/dev/null | head -40 && [ -s "$(ls "$W"/*.err 2>/dev/null | head -1)" ] && status=1
echo "(each cell: identical outputs / runs; N in $NS; seeds $SEEDS)"

# ---- the C tests on the emulated targets ---------------------------------------------------
if [ "${CROSS_TESTS:-1}" != 0 ]; then
  echo
  for t in arm ppc; do
    [ "${BUILT[$t]}" = 1 ] || continue
    cc=$([ $t = arm ] && echo arm-linux-gnueabihf-gcc || echo powerpc-linux-gnu-gcc)
    mkdir -p build-$t/tests
    for src in tests/test_*.c; do
      name=$(basename "$src" .c)
      case $name in test_gl*) continue;; esac   # needs OSMesa: no cross build
      if ! $cc -std=c99 -Wall -Wextra -pedantic -Werror -I. -O2 -static -o build-$t/tests/$name "$src" -lm >"$W/$t.$name.build" 2>&1; then
        echo "$t $name: does not cross-build"; sed 's/^/  | /' "$W/$t.$name.build" | head -10; status=1; continue
      fi
      # (the limit catches a hang; under qemu on a loaded 2-core machine test_sampler
      # alone has taken over half of the former limit)
      timeout "${CROSS_TEST_TIMEOUT:-1500}" ${RUN[$t]} build-$t/tests/$name >"$W/$t.$name.log" 2>&1; rc=$?
      if [ $rc = 0 ]; then
        echo "$t $name: $(grep '^#result' "$W/$t.$name.log" | tail -1)"
      elif [ $t = ppc ] && [ $rc = 132 ]; then
        # Debian's static powerpc libm (sincos) executes mffscrni (ISA 3.0), which qemu-ppc's
        # 32-bit CPUs do not have: an emulator limit, not a stratsamp result.
        echo "$t $name: SKIPPED: SIGILL under qemu-ppc (glibc libm's mffscrni); $(grep '^#result' "$W/$t.$name.log" | tail -1)"
      else
        echo "$t $name: FAILED (exit $rc): $(grep '^#result' "$W/$t.$name.log" | tail -1)"
        grep -m 10 'FAIL' "$W/$t.$name.log" | sed 's/^/  | /'; status=1
      fi
    done
  done
  # a test stopped by the emulator leaves the files it writes in the working directory
  rm -f test_ssgen_nomem.out test_ssgen_nomem.err test_ssgen_nomem.pts test_ssgen_nomem.f64
fi
# ---- microcontrollers: Cortex-M0/M4 under qemu-system-arm, AVR under simavr --------------
if [ "${CROSS_EMBEDDED:-1}" != 0 ]; then
  echo
  EMB_DIR="$W/embedded" bash tests/embedded.sh || status=1
fi
[ $status = 0 ] && echo "cross-test: all identical" || echo "cross-test: DIFFERENCES OR FAILURES (see above, logs in $W)"
exit $status
