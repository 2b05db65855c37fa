#!/usr/bin/env bash
# tests/stress.sh (make stress) - the long checks of issue #8. Usage: tests/stress.sh [BUILD]
#   1. big sets: tests/test_stress.c for every available sampler at n up to 2^24 (STRESS_LOG2),
#      one process per sampler with a time limit (STRESS_TIMEOUT s, default 900); Poisson dart
#      throwing is capped at 2^STRESS_POISSON_LOG2 (default 20: about 15 us a point here;
#      its last darts are the slow ones);
#   2. -ffast-math: `make test` built with CFLAGS='-O2 -ffast-math' into $BUILD-fastmath;
#   3. AddressSanitizer + UndefinedBehaviorSanitizer: `make test` with
#      CFLAGS='-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all'
#      LDFLAGS='-fsanitize=address,undefined' BUILD=$BUILD-asan;
#   4. valgrind (memcheck, leaks, --error-exitcode): every C test binary of $BUILD, with
#      test_stress capped at 2^16 (STRESS_MAX_LOG2) so that it ends in minutes;
#   5. libFuzzer: `make fuzz` (clang -fsanitize=fuzzer,address,undefined), then fuzz_api and
#      fuzz_ssgen for FUZZ_TIME s each (default 60), corpora in $BUILD/fuzz/corpus_*, crash
#      reproducers in $BUILD/fuzz/ (run `$BUILD/fuzz/fuzz_api FILE` to replay one).
# STRESS_SKIP="fastmath asan valgrind fuzz big" leaves parts out (make sanitize is part 3 alone). Prints a summary; exit
# status non-zero when any part fails. Needs (Debian): make gcc g++ clang tcc valgrind
# libclang-rt-14-dev (or the clang package's compiler-rt: libFuzzer and the sanitizers).
set -u
cd "$(dirname "$0")/.." || exit 1
B=${1:-${BUILD:-build}}
unset MAKEFLAGS MFLAGS MAKELEVEL CFLAGS LDFLAGS CC GL
LOG2=${STRESS_LOG2:-24}
PLOG2=${STRESS_POISSON_LOG2:-20}
TMO=${STRESS_TIMEOUT:-900}
FT=${FUZZ_TIME:-60}
SKIP=" ${STRESS_SKIP:-} "
L=$B/stress-logs
mkdir -p "$L"
declare -a SUMMARY
status=0
note() { SUMMARY+=("$*"); echo "== $*"; }
skip() { case "$SKIP" in *" $1 "*) echo "== $1: skipped (STRESS_SKIP)"; return 0;; esac; return 1; }
mk() { make --no-print-directory "$@"; }

# ---- 1. big sets ----------------------------------------------------------------------------
if ! skip big; then
  mk BUILD="$B" "$B/tests/test_stress" >"$L/big-build.log" 2>&1 || { note "big: FAIL test_stress does not build"; status=1; }
  if [ -x "$B/tests/test_stress" ]; then
    kinds=$("$B/ssgen" --list | tr '\n' ' ')   # every sampler of this build
    [ -n "$kinds" ] || { note "big: FAIL $B/ssgen --list names no sampler"; status=1; }
    run_big() { # kind
      local k=$1 lg=$LOG2 t0 rc
      [ $k = poisson ] && [ "$PLOG2" -lt "$lg" ] && lg=$PLOG2
      t0=$(date +%s)
      timeout "$TMO" "$B/tests/test_stress" --kind $k --max-log2 $lg --quiet >"$L/big-$k.log" 2>&1; rc=$?
      echo "$k $lg $rc $(( $(date +%s) - t0 )) $(grep '^#result' "$L/big-$k.log" | tail -1)" >"$L/big-$k.res"
    }
    for k in $kinds; do
      while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n 2>/dev/null || sleep 0.2; done
      run_big $k &
    done
    wait
    for k in $kinds; do
      set -- $(cat "$L/big-$k.res")
      if [ "$3" = 0 ]; then note "big: ok   $1 up to n = 2^$2 ($4 s, $6 checks)"
      elif [ "$3" = 124 ]; then note "big: FAIL $1 did not finish n = 2^$2 within ${TMO} s"; status=1
      else note "big: FAIL $1 n = 2^$2: exit $3, ${7:-?} failing checks (see $L/big-$k.log)"; grep -m 5 FAIL "$L/big-$k.log"; status=1; fi
    done
  fi
fi

# ---- 2. -ffast-math -------------------------------------------------------------------------
if ! skip fastmath; then
  if mk BUILD="$B-fastmath" CFLAGS='-O2 -ffast-math' test >"$L/fastmath.log" 2>&1; then
    note "fastmath: ok   make test with -O2 -ffast-math: $(tail -n 1 "$L/fastmath.log")"
  else note "fastmath: FAIL make test with -O2 -ffast-math: $(tail -n 1 "$L/fastmath.log") (see $L/fastmath.log)"
    grep -m 10 'FAIL' "$L/fastmath.log"; status=1; fi
fi

# ---- 3. ASan + UBSan ------------------------------------------------------------------------
if ! skip asan; then
  # libOSMesa's own leaks (tests/osmesa.lsan names them; stratsamp_gl.h leaks nothing)
  # SS_SANITIZE tells the scripts that limit address space or resident size to leave those
  # limits out (the sanitizers' shadow memory does not fit them)
  # intercept_tls_get_addr=0: LeakSanitizer's own tracer segfaults at exit on a bogus range it
  # takes for dynamic TLS, after Mesa's LLVM (loaded at run time) has compiled a shader with an
  # empty shader cache (google/sanitizers issue 1322); the leak check itself stays on
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1 \
     LSAN_OPTIONS=suppressions="$PWD/tests/osmesa.lsan":print_suppressions=0 SS_SANITIZE=1 \
     mk BUILD="$B-asan" CFLAGS='-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all' \
        LDFLAGS='-fsanitize=address,undefined' test >"$L/asan.log" 2>&1; then
    note "asan: ok   make test under ASan+UBSan: $(tail -n 1 "$L/asan.log")"
  else note "asan: FAIL make test under ASan+UBSan: $(tail -n 1 "$L/asan.log") (see $L/asan.log)"
    grep -m 10 -A 6 'ERROR: \|runtime error\|FAIL' "$L/asan.log"; status=1; fi
  if grep -q 'runtime error:\|ERROR: AddressSanitizer\|ERROR: LeakSanitizer' "$L/asan.log"; then
    note "asan: FAIL a sanitizer report appears in $L/asan.log"; status=1; fi
fi

# ---- 4. valgrind ----------------------------------------------------------------------------
if ! skip valgrind; then
  if ! command -v valgrind >/dev/null; then note "valgrind: FAIL not installed"; status=1
  else
    mk BUILD="$B" tests >"$L/vg-build.log" 2>&1
    vg_one() { # binary
      local t=$1 name rc
      name=$(basename "$t")
      STRESS_MAX_LOG2=16 timeout "$TMO" valgrind -q --error-exitcode=99 --leak-check=full --suppressions=tests/osmesa.supp \
        --errors-for-leak-kinds=definite,indirect "$t" >"$L/vg-$name.log" 2>&1; rc=$?
      echo "$name $rc $(grep '^#result' "$L/vg-$name.log" | tail -1)" >"$L/vg-$name.res"
    }
    for t in "$B"/tests/test_*; do
      [ -x "$t" ] && [ -f "$t" ] || continue
      case "$t" in *.sh|*.py) continue;; esac
      while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n 2>/dev/null || sleep 0.2; done
      vg_one "$t" &
    done
    wait
    for r in "$L"/vg-*.res; do
      [ -f "$r" ] || continue
      set -- $(cat "$r")
      if [ "$2" = 0 ]; then note "valgrind: ok   $1 ($4 passed)"
      elif [ "$2" = 99 ]; then note "valgrind: FAIL $1: memcheck errors (see $L/vg-$1.log)"; grep -m 12 '==[0-9]*==' "$L/vg-$1.log"; status=1
      elif [ "$2" = 124 ]; then note "valgrind: FAIL $1 did not finish within ${TMO} s"; status=1
      else note "valgrind: FAIL $1: exit $2 (${5:-?} failing checks)"; status=1; fi
    done
  fi
fi

# ---- 5. fuzz --------------------------------------------------------------------------------
if ! skip fuzz; then
  if mk BUILD="$B" fuzz >"$L/fuzz-build.log" 2>&1; then
    for f in fuzz_api fuzz_ssgen; do
      mkdir -p "$B/fuzz/corpus_$f"
      ( cd "$B/fuzz" && timeout $((FT * 2 + 60)) ./$f -max_total_time="$FT" -timeout=20 -rss_limit_mb=4096 \
          -print_final_stats=1 "corpus_$f" >"../stress-logs/$f.log" 2>&1 ); rc=$?
      runs=$(grep -o 'Done [0-9]* runs' "$L/$f.log" | tail -1)
      if [ $rc = 0 ]; then note "fuzz: ok   $f ${FT} s: ${runs:-?}, no crash, no sanitizer report"
      else note "fuzz: FAIL $f exit $rc (see $L/$f.log; reproducer: $(ls -t "$B"/fuzz/crash-* "$B"/fuzz/timeout-* "$B"/fuzz/oom-* 2>/dev/null | head -1))"
        grep -m 1 -A 12 'ERROR\|check failed' "$L/$f.log"; status=1; fi
    done
  else note "fuzz: FAIL make fuzz (see $L/fuzz-build.log)"; tail -n 15 "$L/fuzz-build.log"; status=1; fi
fi

echo
echo "stress summary:"
for s in "${SUMMARY[@]}"; do echo "  $s"; done
[ $status = 0 ] && echo "stress: all passed" || echo "stress: FAILURES"
exit $status
