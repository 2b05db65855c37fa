#!/usr/bin/env bash
# tests/test_build.sh - the compile matrix (issue #2): the header must build clean everywhere the
# manual promises, and the bits must not depend on the compiler or its flags.
#   1. the header with STRATSAMP_IMPLEMENTATION, gcc and clang, -std=c99 -Wall -Wextra -pedantic
#      -Werror at -O2 (and -O0 for gcc), and with -fshort-enums -Wtype-limits; included twice in
#      one TU (plain, then implementation);
#   2. as C++: g++ and clang++ -Wall -Wextra -pedantic -Werror, -std=c++98, c++11 and c++17;
#   3. two translation units link: C impl + C user, C impl + C++ user, C++ + C++;
#      STRATSAMP_STATIC in two TUs (each its own copy), clean under -Werror too;
#   4. each STRATSAMP_NO_* alone (the five families, the sampler and SIMD), all together, and each family
#      alone (every other one opted out): compiles, the removed kinds give SS_ERR_DISABLED
#      from every entry point (tests/build_probe.c checks), and the kinds left give the same
#      bits as the full build;
#   5. STRATSAMP_MALLOC/FREE override (counting allocator: used, balanced); defining only one
#      of the two must stop the compile with the header's #error;
#   6. `make CC=tcc ssgen` builds;
#   7. ssgen at -O0, -O2, -O3, -O2 -ffast-math, -O3 -ffast-math -march=native (FMA), clang -O2
#      -ffast-math, -DSTRATSAMP_NO_SIMD (portable loops instead of AVX2), tcc, gcc -Os and
#      clang -Oz (STRATSAMP_SMALL: the short bodies): identical `ssgen X N --seed S --format F`
#      bytes for every available sampler, F = bin (floats), and f64 and u32 at n = 100 and 4097.
# Prints one line per check and "#result P F". BUILD names the build dir (default build);
# everything goes under $BUILD/test_build. Needs gcc, g++, clang, tcc, make, md5sum.
set -u
cd "$(dirname "$0")/.." || exit 1
root=$(pwd)
B=${BUILD:-build}/test_build
rm -rf "$B" && mkdir -p "$B" || exit 1
# Called from `make test CFLAGS=... CC=...`: those travel in the environment and MAKEFLAGS;
# every build here names its compiler and flags itself.
unset MAKEFLAGS MFLAGS MAKELEVEL CFLAGS LDFLAGS CPPFLAGS CC CXX GL
# Every build of this run compiles one copy of the sources, so that all of them see the same
# text even while the working tree is being edited.
mkdir -p "$B/tree/tests" "$B/tree/examples" &&
cp -R stratsamp*.h Makefile "$B/tree/" && cp examples/ssgen.c examples/raster.h "$B/tree/examples/" &&
cp tests/build_probe.c "$B/tree/tests/" || exit 1
B=$(cd "$B" && pwd)
cd "$B/tree" || exit 1
C99="-std=c99 -Wall -Wextra -pedantic -Werror"
CXXW="-Wall -Wextra -pedantic -Werror"
P=tests/build_probe.c
pass=0; fail=0
ok() { pass=$((pass + 1)); echo "ok   $*"; }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
show() { [ -s "$1" ] && head -n "${2:-25}" "$1" | sed 's/^/     | /'; }

# ---- jobs run two or three at a time; each leaves $B/NAME.log and $B/NAME.rc --------------
maxjobs=$(( $(nproc 2>/dev/null || echo 2) + 1 ))
job() { # NAME command...
  local name=$1; shift
  while [ "$(jobs -rp | wc -l)" -ge "$maxjobs" ]; do wait -n 2>/dev/null || sleep 0.05; done
  ( "$@" >"$B/$name.log" 2>&1; echo $? >"$B/$name.rc" ) &
}
rc() { cat "$B/$1.rc" 2>/dev/null || echo 99; }
expect_ok() { # NAME description
  if [ "$(rc "$1")" = 0 ]; then ok "$2"; else bad "$2"; show "$B/$1.log"; fi
}

# build-and-run helpers ---------------------------------------------------------------------
probe() { # OUT compiler flags... : builds the probe from $P as one TU and runs it
  local out=$1; shift
  "$@" -I. -o "$B/$out" $P -lm && "$B/$out"
}
probe_cxx() { # OUT compiler flags...
  local out=$1; shift
  "$@" -I. -x c++ -o "$B/$out" $P -lm && "$B/$out"
}
two_tu() { # OUT CC_MAIN LANG_MAIN CC_USER LANG_USER LINKER flags...
  local out=$1 ccm=$2 lm=$3 ccu=$4 lu=$5 ld=$6; shift 6
  $ccm "$@" -I. -x $lm -DPROBE_TWO_TU -c $P -o "$B/$out.main.o" &&
  $ccu "$@" -I. -x $lu -DPROBE_USER -c $P -o "$B/$out.user.o" &&
  $ld -o "$B/$out" "$B/$out.main.o" "$B/$out.user.o" -lm && "$B/$out"
}
static_tu() { # OUT flags... : both TUs STRATSAMP_STATIC with their own implementation
  local out=$1; shift
  gcc "$@" -I. -DSTRATSAMP_STATIC -DPROBE_TWO_TU -c $P -o "$B/$out.main.o" &&
  gcc "$@" -I. -DSTRATSAMP_STATIC -DPROBE_USER -DPROBE_USER_IMPL -c $P -o "$B/$out.user.o" &&
  gcc -o "$B/$out" "$B/$out.main.o" "$B/$out.user.o" -lm && "$B/$out" &&
  ! nm "$B/$out.main.o" | grep -q ' T ss_' # no external ss_ symbol
}
twice() { # the header included plainly, then again with the implementation, in one TU
  printf '#include "stratsamp.h"\n#include "stratsamp.h"\n#define STRATSAMP_IMPLEMENTATION\n#include "stratsamp.h"\n#include "stratsamp.h"\nint main(void) { float f[2]; return ss_generate(SS_RANDOM, 1u, 1u, f) == 1 ? 0 : 1; }\n' >"$B/twice.c"
  gcc $C99 -O2 -I. -o "$B/twice" "$B/twice.c" -lm && "$B/twice"
}
must_not_compile() { # MACRO : defining only one allocator macro must hit the #error
  if gcc $C99 -I. -D$1 -c $P -o "$B/$1.o"; then echo "compiled although only one macro was defined"; return 1; fi
  return 0
}
mk_ssgen() { # DIR make-args... : builds ssgen into $B/DIR
  make --no-print-directory GL=0 BUILD="$B/$1" "${@:2}" ssgen
}

job c_gcc     probe full_gcc   gcc   $C99 -O2
job c_gcc_o0  probe full_gcc0  gcc   $C99 -O0
job c_clang   probe full_clang clang $C99 -O2
job c_short   probe full_short gcc   $C99 -O2 -fshort-enums -Wtype-limits
job c_shortc  probe full_shortc clang $C99 -O2 -fshort-enums -Wtype-limits
job twice     twice
job cxx98_g   probe_cxx cxx98_g   g++     -std=c++98 $CXXW -O2
job cxx98_c   probe_cxx cxx98_c   clang++ -std=c++98 $CXXW -O2
job cxx11_g   probe_cxx cxx11_g   g++     -std=c++11 $CXXW -O2
job cxx11_c   probe_cxx cxx11_c   clang++ -std=c++11 $CXXW -O2
job cxx17_g   probe_cxx cxx17_g   g++     -std=c++17 $CXXW -O2
job cxx17_c   probe_cxx cxx17_c   clang++ -std=c++17 $CXXW -O2
job tu_c      two_tu tu_c   gcc c gcc c   gcc $C99 -O2
job tu_mix    two_tu tu_mix gcc c g++ c++ g++ -Wall -Wextra -pedantic -Werror -O2
job tu_cxx    two_tu tu_cxx clang++ c++ clang++ c++ clang++ -std=c++11 $CXXW -O2
job static_w  static_tu static_w $C99 -O2
job static_l  static_tu static_l $C99 -O2 -Wno-unused-function
optouts="STRATIFIED PROGRESSIVE QMC BLUENOISE ANALYSIS SAMPLER SIMD"
fams="STRATIFIED PROGRESSIVE QMC BLUENOISE ANALYSIS"
for f in $optouts; do job "no_$f" probe "no_$f" gcc $C99 -O2 -DSTRATSAMP_NO_$f; done
allno=""; for f in $optouts; do allno="$allno -DSTRATSAMP_NO_$f"; done
for f in $fams; do # each family alone: every other family opted out
  only=""; for g in $fams; do [ $g = $f ] || only="$only -DSTRATSAMP_NO_$g"; done
  job "only_$f" probe "only_$f" gcc $C99 -O2 $only
done
job no_ALL     probe no_ALL   gcc     $C99 -O2 $allno
job no_ALL_cxx probe_cxx no_ALL_cxx g++ -std=c++11 $CXXW -O2 $allno
job alloc      probe alloc    gcc     $C99 -O2 -DPROBE_COUNT
job alloc_cxx  probe_cxx alloc_cxx clang++ -std=c++11 $CXXW -O2 -DPROBE_COUNT
job only_malloc must_not_compile PROBE_ONLY_MALLOC
job only_free   must_not_compile PROBE_ONLY_FREE
job ss_o2   mk_ssgen o2   CC=gcc CFLAGS=-O2
job ss_o0   mk_ssgen o0   CC=gcc CFLAGS=-O0
job ss_o3   mk_ssgen o3   CC=gcc CFLAGS=-O3
job ss_fm   mk_ssgen fm   CC=gcc "CFLAGS=-O2 -ffast-math"
job ss_fmn  mk_ssgen fmn  CC=gcc "CFLAGS=-O3 -ffast-math -march=native -ffp-contract=fast"
job ss_cl   mk_ssgen clang CC=clang "CFLAGS=-O2 -ffast-math"
job ss_nosimd mk_ssgen nosimd CC=gcc "CFLAGS=-O2 -DSTRATSAMP_NO_SIMD"
job ss_os   mk_ssgen os   CC=gcc CFLAGS=-Os
job ss_oz   mk_ssgen oz   CC=clang CFLAGS=-Oz
job ss_tcc  make --no-print-directory CC=tcc BUILD="$B/tcc" ssgen
wait

# ---- verdicts ------------------------------------------------------------------------------
expect_ok c_gcc    "gcc -std=c99 -Wall -Wextra -pedantic -Werror -O2: header + probe"
expect_ok c_gcc_o0 "gcc -std=c99 ... -O0: header + probe"
expect_ok c_clang  "clang -std=c99 -Wall -Wextra -pedantic -Werror -O2: header + probe"
expect_ok c_short  "gcc ... -O2 -fshort-enums -Wtype-limits (arm-none-eabi's default): header + probe"
expect_ok c_shortc "clang ... -O2 -fshort-enums -Wtype-limits: header + probe"
expect_ok twice    "header included twice, then twice with STRATSAMP_IMPLEMENTATION, in one TU"
for c in g c; do
  name=$([ $c = g ] && echo g++ || echo clang++)
  expect_ok cxx98_$c "$name -std=c++98 $CXXW (the manual promises C++98: no long long)"
  expect_ok cxx11_$c "$name -std=c++11 $CXXW"
  expect_ok cxx17_$c "$name -std=c++17 $CXXW"
done
expect_ok tu_c   "two TUs (C impl + C user) link and agree"
expect_ok tu_mix "two TUs (C impl + C++ user, g++ link) link and agree"
expect_ok tu_cxx "two TUs (both C++, clang++) link and agree"
expect_ok static_l "STRATSAMP_STATIC in two TUs, each with its implementation: links, no external ss_ symbol"
expect_ok static_w "STRATSAMP_STATIC in two TUs is clean under -Wall -Wextra -Werror (no unused-function)"
# the kinds a build keeps give the same bits as the full build
grep '^kind ' "$B/c_gcc.log" >"$B/full.kinds" 2>/dev/null
same_kinds() { # JOB LABEL: the kind lines of JOB's log all stand in the full build's
  local missing
  [ "$(rc $1)" = 0 ] || return
  missing=$(grep '^kind ' "$B/$1.log" | grep -vxF -f "$B/full.kinds")
  if [ -z "$missing" ]; then ok "$2: the kinds it keeps give the full build's bits"
  else bad "$2 changes the bits of a kind it keeps:"; echo "$missing" | sed 's/^/     | /'; fi
}
for f in $optouts ALL; do
  expect_ok "no_$f" "STRATSAMP_NO_$f: compiles, removed kinds give SS_ERR_DISABLED"
  same_kinds "no_$f" "STRATSAMP_NO_$f"
done
for f in $fams; do
  expect_ok "only_$f" "$f alone (every other family opted out): compiles, the others give SS_ERR_DISABLED"
  same_kinds "only_$f" "$f alone"
done
expect_ok no_ALL_cxx "all STRATSAMP_NO_* together, as C++ (g++ -std=c++11)"
expect_ok alloc     "STRATSAMP_MALLOC/FREE override: used and balanced (C)"
expect_ok alloc_cxx "STRATSAMP_MALLOC/FREE override: used and balanced (clang++)"
for m in malloc free; do
  if [ "$(rc only_$m)" = 0 ] && grep -q 'define both STRATSAMP_MALLOC and STRATSAMP_FREE' "$B/only_$m.log"; then
    ok "defining only STRATSAMP_${m^^} stops the compile with the header's #error"
  else bad "defining only STRATSAMP_${m^^} must stop the compile with the header's #error"; show "$B/only_$m.log"; fi
done
expect_ok ss_tcc "make CC=tcc ssgen"

# ---- ssgen bits across compilers and flags -------------------------------------------------
ref="$B/o2/ssgen"
if [ "$(rc ss_o2)" != 0 ] || [ ! -x "$ref" ]; then
  bad "reference ssgen (gcc -O2) did not build"; show "$B/ss_o2.log"
else
  kinds=$("$ref" --list | tr '\n' ' ')   # every sampler of the full build
  [ -n "$kinds" ] || bad "the reference ssgen --list names no sampler"
  echo "     available samplers: $kinds"
  digest() { # SSGEN -> one line per (kind, n, seed)
    local k n s
    for k in $kinds; do for n in 1 100 4097 65536; do for s in 0 0xFFFFFFFF; do
      fs=bin; [ $n = 100 ] || [ $n = 4097 ] && fs="bin f64 u32"
      for f in $fs; do
        printf '%s %s %s %s %s\n' $k $n $s $f "$("$1" $k $n --seed $s --format $f 2>&1 | md5sum | cut -c1-32)"
      done
    done; done; done
  }
  digest "$ref" >"$B/ref.md5"
  for b in o0:ss_o0:"gcc -O0" o3:ss_o3:"gcc -O3" fm:ss_fm:"gcc -O2 -ffast-math" \
           fmn:ss_fmn:"gcc -O3 -ffast-math -march=native" clang:ss_cl:"clang -O2 -ffast-math" \
           nosimd:ss_nosimd:"gcc -O2 -DSTRATSAMP_NO_SIMD" tcc:ss_tcc:"tcc" \
           os:ss_os:"gcc -Os (STRATSAMP_SMALL's short bodies)" oz:ss_oz:"clang -Oz"; do
    dir=${b%%:*}; rest=${b#*:}; j=${rest%%:*}; label=${rest#*:}
    if [ "$(rc $j)" != 0 ]; then bad "ssgen $label did not build"; show "$B/$j.log"; continue; fi
    digest "$B/$dir/ssgen" >"$B/$dir.md5"
    d=$(diff "$B/ref.md5" "$B/$dir.md5" | grep '^>' | cut -c3- | cut -d' ' -f1-4 | tr '\n' ';')
    if [ -z "$d" ]; then ok "ssgen $label: same bytes as gcc -O2 for every sampler, n 1 100 4097 65536 (the power-of-two block paths), seeds 0 0xFFFFFFFF, floats (doubles and words at n 100 4097)"
    else bad "ssgen $label differs from gcc -O2 at: $d"; fi
  done
fi
echo "#result $pass $fail"
[ "$fail" -eq 0 ]
