#!/usr/bin/env bash
# tests/cross_windows.sh (make cross-test runs it after tests/cross.sh) - the Windows builds.
#   1. mingw-w64 through the Makefile, as a user would:
#        make BUILD=build-win/mingw CC=x86_64-w64-mingw32-gcc ssgen
#      a second make has nothing to do (the .exe suffix), and under wine
#      `ssgen.exe SAMPLER N --seed S --format bin` is byte-identical to the native Linux build
#      (make BUILD=build-win/native CC=gcc GL=0 ssgen) for every sampler `ssgen --list` names,
#      N in 1 7 1000 4096 65536 (CROSS_NS overrides), seeds 0 1 0xFFFFFFFF; the txt output
#      reads back as the same numbers;
#   2. the C tests tests/test_*.c (not test_gl*: no OSMesa for Windows here) built the same way
#      and run under wine: exit 0, no failing check;
#   3. the MSVC ABI (_MSC_VER): stratsamp.h with its implementation compiled by clang-cl and by
#      clang --target=x86_64-pc-windows-msvc, with and without /arch:AVX2 (-mavx2), -W4 -WX:
#      it compiles, and the object needs no compiler-rt CPU detection (__cpu_model). This
#      machine has no MSVC C library headers: stand-ins in build-win/msvc-include declare the
#      few functions the header calls (memcpy, memset, strcmp, malloc, free, the math
#      functions); the compiler, its <immintrin.h> and the target are the real ones;
#   4. examples/bench.c and examples/glbench.c (POSIX only): the first error of a Windows
#      build is their #error saying so.
# Prints a table; exits non-zero on any difference or failure. WINEPREFIX defaults to
# build-win/wineprefix (made on the first run, about 10 s).
# Needs: make gcc gcc-mingw-w64-x86-64 wine64 wine clang llvm (llvm-nm), python3.
set -u
cd "$(dirname "$0")/.." || exit 1
root=$(pwd)
unset MAKEFLAGS MFLAGS MAKELEVEL CFLAGS LDFLAGS CC GL
NS=${CROSS_NS:-"1 7 1000 4096 65536"}
SEEDS="0 1 0xFFFFFFFF"
W=build-win
MINGW=x86_64-w64-mingw32-gcc
export WINEDEBUG=-all WINEPREFIX=${WINEPREFIX:-$root/$W/wineprefix}
mkdir -p "$W" && rm -rf "$W/out" "$W/mingw" "$W/native" "$W/msvc-include" && mkdir -p "$W/out" || exit 1
status=0
say() { echo "$*"; }
bad() { echo "FAIL: $*"; status=1; }

for tool in $MINGW wine make gcc; do
  command -v $tool >/dev/null 2>&1 || { bad "missing: $tool"; exit 1; }
done

# ---- 1. ssgen ------------------------------------------------------------------------------
make --no-print-directory BUILD=$W/native CC=gcc GL=0 ssgen >"$W/out/native.log" 2>&1 ||
  { bad "the native build failed"; sed 's/^/  | /' "$W/out/native.log" | head; exit 1; }
if ! make --no-print-directory BUILD=$W/mingw CC=$MINGW ssgen >"$W/out/mingw.log" 2>&1; then
  bad "make BUILD=$W/mingw CC=$MINGW ssgen failed"; sed 's/^/  | /' "$W/out/mingw.log" | head -20
  exit 1
fi
[ -f $W/mingw/ssgen.exe ] || bad "make CC=$MINGW ssgen did not write $W/mingw/ssgen.exe"
if make --no-print-directory -q BUILD=$W/mingw CC=$MINGW ssgen; then say "mingw: a second make ssgen has nothing to do"
else bad "make CC=$MINGW ssgen relinks every time"; fi

# a new prefix is made before the runs and waited for: made by the first run, its messages
# ("wine: created the configuration directory ...") can land in a later run's output
if [ ! -d "$WINEPREFIX" ]; then wineboot -i >/dev/null 2>&1; wineserver -w 2>/dev/null; fi
wineserver -p 120 2>/dev/null   # one server for all the runs below
trap 'wineserver -k 2>/dev/null' EXIT
wine $W/mingw/ssgen.exe random 1 >/dev/null 2>"$W/out/wine.err" ||
  { bad "wine cannot run ssgen.exe: $(head -3 "$W/out/wine.err")"; exit 1; }

kinds=$($W/native/ssgen --list | tr '\n' ' ')
[ -n "$kinds" ] || { bad "ssgen --list names no sampler"; exit 1; }
one_kind() { # K: every (N, seed); writes $W/out/K.res "same total", differences to K.err
  local k=$1 n s same=0 total=0
  for n in $NS; do for s in $SEEDS; do
    total=$((total + 1))
    $W/native/ssgen $k $n --seed $s --format bin >"$W/out/$k.ref" 2>&1
    wine $W/mingw/ssgen.exe $k $n --seed $s --format bin >"$W/out/$k.win" 2>&1
    if ! cmp -s "$W/out/$k.ref" "$W/out/$k.win" && [ ! -s "$W/out/$k.win" ]; then
      # an empty output is wine failing to start the program (seen under heavy load): once more
      echo "note: wine gave no output for ssgen.exe $k $n --seed $s; ran it again" >>"$W/out/notes"
      wine $W/mingw/ssgen.exe $k $n --seed $s --format bin >"$W/out/$k.win" 2>&1
    fi
    if cmp -s "$W/out/$k.ref" "$W/out/$k.win"; then same=$((same + 1))
    else echo "ssgen.exe $k $n --seed $s --format bin: $(wc -c <"$W/out/$k.win") bytes, Linux $(wc -c <"$W/out/$k.ref") ($(cmp "$W/out/$k.ref" "$W/out/$k.win" 2>&1 | head -c 80))" >>"$W/out/$k.err"; fi
  done; done
  # txt: the same numbers (Windows ends its lines with CR LF)
  $W/native/ssgen $k 1000 --seed 3 >"$W/out/$k.reft"
  wine $W/mingw/ssgen.exe $k 1000 --seed 3 | tr -d '\r' >"$W/out/$k.wint"
  if ! awk 'NR == FNR { a[FNR] = $0; m = FNR; next }
            { split(a[FNR], r, " "); if (r[1] + 0 != $1 + 0 || r[2] + 0 != $2 + 0) bad++ }
            END { exit bad || FNR != m || m == 0 }' "$W/out/$k.reft" "$W/out/$k.wint"; then
    echo "ssgen.exe $k 1000 --seed 3 (txt): other numbers than Linux" >>"$W/out/$k.err"
  fi
  echo "$same $total" >"$W/out/$k.res"
  rm -f "$W/out/$k.ref" "$W/out/$k.win" "$W/out/$k.reft" "$W/out/$k.wint"
}
maxjobs=$(nproc 2>/dev/null || echo 2)
for k in $kinds; do
  while [ "$(jobs -rp | wc -l)" -ge "$maxjobs" ]; do wait -n 2>/dev/null || sleep 0.1; done
  one_kind $k &
done
wait
printf '\n%-20s %s\n' sampler "mingw-w64 + wine (--format bin against x86-64 Linux)"
for k in $kinds; do
  set -- $(cat "$W/out/$k.res" 2>/dev/null || echo "0 0")
  if [ "$1" = "$2" ] && [ "$2" != 0 ] && [ ! -s "$W/out/$k.err" ]; then printf '%-20s same %s/%s\n' $k $1 $2
  else printf '%-20s DIFF %s/%s\n' $k $1 $2; status=1; fi
done
cat "$W"/out/*.err "$W"/out/notes 2>/dev/null | head -20
echo "(each cell: identical outputs / runs; N in $NS; seeds $SEEDS)"

# ---- 2. the C tests under wine --------------------------------------------------------------
echo
for src in tests/test_*.c; do
  name=$(basename "$src" .c)
  case $name in test_gl*) continue;; esac
  if ! make --no-print-directory BUILD=$W/mingw CC=$MINGW GL=0 $W/mingw/tests/$name.exe >"$W/out/$name.build" 2>&1; then
    bad "$name: does not build with $MINGW"; sed 's/^/  | /' "$W/out/$name.build" | head -10; continue
  fi
  cp stratsamp.h $W/mingw/tests/ # test_api reads the header's declarations from its directory
  (cd $W/mingw/tests && timeout "${CROSS_TEST_TIMEOUT:-900}" wine ./$name.exe) >"$W/out/$name.log" 2>&1; rc=$?
  res=$(tr -d '\r' <"$W/out/$name.log" | grep '^#result' | tail -1)
  set -- $res
  if [ $rc = 0 ] && [ -n "$res" ] && [ "${3:-1}" = 0 ]; then say "wine $name: $res"
  else bad "wine $name: exit $rc, ${res:-no #result line}"; tr -d '\r' <"$W/out/$name.log" | grep -m 10 FAIL | sed 's/^/  | /'; fi
done

# ---- 3. the MSVC ABI --------------------------------------------------------------------------
echo
I=$W/msvc-include
mkdir -p $I
printf '#pragma once\n#include <stddef.h>\nvoid *memcpy(void *, const void *, size_t);\nvoid *memset(void *, int, size_t);\nint strcmp(const char *, const char *);\n' >$I/string.h
printf '#pragma once\n#include <stddef.h>\nvoid *malloc(size_t);\nvoid free(void *);\nvoid abort(void);\n' >$I/stdlib.h
printf '#pragma once\n#include <stddef.h>\nvoid *_aligned_malloc(size_t, size_t);\nvoid _aligned_free(void *);\n' >$I/malloc.h
printf '#pragma once\n#include <stddef.h>\n#define assert(x) ((void)0)\n' >$I/assert.h
printf '#pragma once\ndouble sqrt(double);\ndouble floor(double);\ndouble ceil(double);\ndouble fabs(double);\ndouble exp(double);\ndouble erf(double);\ndouble cos(double);\ndouble sin(double);\ndouble round(double);\n#define HUGE_VAL __builtin_huge_val()\n' >$I/math.h
printf '#define STRATSAMP_IMPLEMENTATION\n#include "stratsamp.h"\nint probe(float *xy);\nint probe(float *xy) { return ss_generate(SS_SOBOL, 1u, 64u, xy) + ss_generate(SS_HAMMERSLEY, 1u, 64u, xy) + ss_generate(SS_DARTSTRAT, 1u, 64u, xy); }\n' >$W/out/msvc.c
CLANG_CL=$(command -v clang-cl || ls /usr/lib/llvm-*/bin/clang-cl 2>/dev/null | tail -1)
NM=$(command -v llvm-nm || ls /usr/lib/llvm-*/bin/llvm-nm 2>/dev/null | tail -1)
msvc() { # label, compiler and flags...
  local label=$1; shift
  rm -f "$W/out/msvc.obj"
  if ! "$@" >"$W/out/msvc.log" 2>&1; then
    bad "$label: stratsamp.h does not compile"; sed 's/^/  | /' "$W/out/msvc.log" | head -8; return
  fi
  if [ -z "$NM" ]; then say "$label: compiles (no llvm-nm: symbols not checked)"
  elif "$NM" "$W/out/msvc.obj" | grep -q '__cpu_model\|__cpu_indicator_init'; then
    bad "$label: the object needs compiler-rt's __cpu_model (no MSVC runtime has it)"
  else say "$label: compiles, no compiler-rt CPU detection needed"; fi
}
if command -v clang >/dev/null 2>&1; then
  for a in "" "-mavx2"; do
    msvc "clang --target=x86_64-pc-windows-msvc -O2 $a" clang --target=x86_64-pc-windows-msvc \
      -std=c99 -Wall -Wextra -pedantic -Werror -O2 $a -isystem $I -I. -c $W/out/msvc.c -o $W/out/msvc.obj
  done
else bad "missing: clang"; fi
if [ -n "$CLANG_CL" ]; then
  for a in "" "/arch:AVX2"; do
    msvc "clang-cl /W4 /WX /O2 $a" "$CLANG_CL" /nologo /c /W4 /WX /O2 $a -imsvc $I -I. $W/out/msvc.c /Fo$W/out/msvc.obj
  done
else bad "missing: clang-cl"; fi

# ---- 4. the POSIX-only examples say so ----------------------------------------------------
for f in bench glbench; do
  $MINGW -std=c99 -I. -isystem /usr/include/stb -c examples/$f.c -o $W/out/$f.o >"$W/out/$f.log" 2>&1
  # the first error is the example's own #error (the compiler goes on to the includes)
  if grep -m 1 'error' "$W/out/$f.log" | grep -q "#error \"examples/$f.c needs POSIX"; then
    say "$MINGW examples/$f.c: stops first at its #error (needs POSIX)"
  else bad "$MINGW examples/$f.c: the first error is not its #error"; head -4 "$W/out/$f.log" | sed 's/^/  | /'; fi
done

echo
[ $status = 0 ] && echo "cross-test windows: all identical" || echo "cross-test windows: DIFFERENCES OR FAILURES (see above, logs in $W/out)"
exit $status
