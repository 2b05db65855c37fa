#!/usr/bin/env bash
# tests/test_gl_build.sh - the compile matrix of stratsamp_gl.h (tests/test_build.sh does
# stratsamp.h's):
#   1. its implementation alone (the core's declarations only), every option set: none,
#      STRATSAMP_GL_OSMESA, STRATSAMP_GL_EGL, both, both with STRATSAMP_GL_DLOPEN, under gcc and
#      clang -std=c99 -Wall -Wextra -pedantic -Werror (-O0 and -O2, and -fshort-enums
#      -Wtype-limits), and (none, both, both with
#      STRATSAMP_GL_DLOPEN) under g++ / clang++ -std=c++98 / c++11 / c++17;
#   2. STRATSAMP_GL_DLOPEN reads no GL header (the dependency list has no GL/, EGL/ or KHR/) and
#      needs no GL library to link (only -ldl);
#   3. STRATSAMP_GL_STATIC with STRATSAMP_STATIC in two translation units, each its own copy,
#      clean under -Werror although each uses one function, no external ssgl_ or ss_ symbol;
#   4. no sprintf (MSVC's /sdl rejects it, C4996), no break_shader__ (the test knob left the
#      public struct for SSGL_TEST_HOOK);
#   5. where the tools are installed: the header under mingw-w64 (no GL options; with
#      STRATSAMP_GL_DLOPEN it stops at its #error), `make CC=x86_64-w64-mingw32-gcc ssgen`
#      builds without GL, and tcc builds ssgen's GL path (its --gl output is the CPU's where a
#      headless context can be made).
# Prints one line per check and "#result P F". Everything goes under $BUILD/test_gl_build.
set -u
cd "$(dirname "$0")/.." || exit 1
root=$(pwd)
B=${BUILD:-build}/test_gl_build
rm -rf "$B" && mkdir -p "$B/tree/examples" "$B/tree/tests" || exit 1
unset MAKEFLAGS MFLAGS MAKELEVEL CFLAGS LDFLAGS CPPFLAGS CC CXX GL
# one copy of the sources for every build of this run
cp stratsamp.h stratsamp_gl.h Makefile "$B/tree/" && cp examples/ssgen.c examples/raster.h "$B/tree/examples/" || exit 1
B=$(cd "$B" && pwd)
cd "$B/tree" || exit 1
C99="-std=c99 -Wall -Wextra -pedantic -Werror"
CXXW="-Wall -Wextra -pedantic -Werror"
pass=0; fail=0
ok() { pass=$((pass + 1)); echo "ok   $*"; }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
show() { [ -s "$1" ] && head -n "${2:-20}" "$1" | sed 's/^/     | /'; }
have() { command -v "$1" >/dev/null 2>&1; }

maxjobs=$(( $(nproc 2>/dev/null || echo 2) + 1 ))
job() { # NAME command...
  local name=$1; shift
  while [ "$(jobs -rp | wc -l)" -ge "$maxjobs" ]; do wait -n 2>/dev/null || sleep 0.05; done
  ( "$@" >"$B/$name.log" 2>&1; echo $? >"$B/$name.rc" ) &
}
rc() { cat "$B/$1.rc" 2>/dev/null || echo 99; }
expect_ok() { if [ "$(rc "$1")" = 0 ]; then ok "$2"; else bad "$2"; show "$B/$1.log"; fi; }

# the GL implementation alone: it needs the core's declarations, not its implementation
printf '#define STRATSAMP_GL_IMPLEMENTATION\n#include "stratsamp_gl.h"\nint use(void) { return ssgl_strerror(SSGL_ERR_KIND)[0]; }\n' >"$B/impl.c"
cp "$B/impl.c" "$B/impl.cpp"
compile() { "$@" -I. -c -o /dev/null; }

gl_ok=0; [ -f /usr/include/GL/osmesa.h ] && [ -f /usr/include/EGL/egl.h ] && gl_ok=1
modes="none"
[ $gl_ok = 1 ] && modes="$modes osmesa egl both"
modes="$modes dlopen"
mflags() {
  case $1 in
    none) ;; osmesa) echo -DSTRATSAMP_GL_OSMESA;; egl) echo -DSTRATSAMP_GL_EGL;;
    both) echo -DSTRATSAMP_GL_OSMESA -DSTRATSAMP_GL_EGL;;
    dlopen) echo -DSTRATSAMP_GL_OSMESA -DSTRATSAMP_GL_EGL -DSTRATSAMP_GL_DLOPEN;;
  esac
}
for m in $modes; do
  f=$(mflags $m)
  job "gcc_$m"     compile gcc $C99 -O2 -Wstack-usage=1024 $f "$B/impl.c"
  job "gcc0_$m"    compile gcc $C99 -O0 $f "$B/impl.c"
  job "clang_$m"   compile clang $C99 -O2 $f "$B/impl.c"
  # short enums (arm-none-eabi's default): no range check of an ss_kind may be always true
  job "gccse_$m"   compile gcc $C99 -O2 -fshort-enums -Wtype-limits $f "$B/impl.c"
  job "clangse_$m" compile clang $C99 -O2 -fshort-enums -Wtype-limits $f "$B/impl.c"
  case $m in osmesa|egl) continue;; esac
  job "gxx98_$m"   compile g++ -std=c++98 $CXXW -O2 $f "$B/impl.cpp"
  job "cxx11_$m"   compile clang++ -std=c++11 $CXXW -O2 $f "$B/impl.cpp"
  job "gxx17_$m"   compile g++ -std=c++17 $CXXW -O2 $f "$B/impl.cpp"
done

# 2. STRATSAMP_GL_DLOPEN: no GL header read, no GL library linked
printf '#define STRATSAMP_IMPLEMENTATION\n#define STRATSAMP_GL_IMPLEMENTATION\n#define STRATSAMP_GL_OSMESA\n#define STRATSAMP_GL_EGL\n#define STRATSAMP_GL_DLOPEN\n#include "stratsamp_gl.h"\nint main(void) { ssgl_context c; int r = ssgl_init_headless(&c); ssgl_release(&c); return r == SS_OK || r == SSGL_ERR_NO_CONTEXT || r == SSGL_ERR_VERSION ? 0 : 1; }\n' >"$B/dl.c"
job deps gcc $C99 -I. -M "$B/dl.c" -o "$B/dl.d"
job dl_link gcc $C99 -O0 -I. -o "$B/dl" "$B/dl.c" -ldl -lm

# 3. STRATSAMP_GL_STATIC in two TUs, each its own copy of both headers' implementations
printf '#define STRATSAMP_STATIC\n#define STRATSAMP_IMPLEMENTATION\n#define STRATSAMP_GL_STATIC\n#define STRATSAMP_GL_IMPLEMENTATION\n#ifdef WITH_GL\n#define STRATSAMP_GL_OSMESA\n#define STRATSAMP_GL_EGL\n#endif\n#include "stratsamp_gl.h"\n#include <string.h>\nint FN(void) { return strcmp(ssgl_strerror(SSGL_ERR_KIND), ssgl_strerror(SS_ERR_COUNT)) != 0; }\n#ifdef MAIN\nint other(void);\nint main(void) { return FN() && other() ? 0 : 1; }\n#endif\n' >"$B/st.c"
static_tus() { # CC flags...
  local cc=$1; shift
  $cc $C99 "$@" -I. -DMAIN -DFN=first -c "$B/st.c" -o "$B/st_a_$cc.o" &&
  $cc $C99 "$@" -I. -DFN=other -c "$B/st.c" -o "$B/st_b_$cc.o" &&
  $cc -o "$B/st_$cc" "$B/st_a_$cc.o" "$B/st_b_$cc.o" $([ $gl_ok = 1 ] && echo -lOSMesa -lEGL) -lm &&
  "$B/st_$cc" && ! nm "$B/st_a_$cc.o" "$B/st_b_$cc.o" | grep -E ' [TDB] (ssgl?_)'
}
job static_gcc static_tus gcc -O0 $([ $gl_ok = 1 ] && echo -DWITH_GL)
job static_clang static_tus clang -O0 $([ $gl_ok = 1 ] && echo -DWITH_GL)

# 5. mingw-w64 and tcc
if have x86_64-w64-mingw32-gcc; then
  job mingw_hdr compile x86_64-w64-mingw32-gcc $C99 -O2 "$B/impl.c"
  job mingw_dl compile x86_64-w64-mingw32-gcc $C99 -O0 -DSTRATSAMP_GL_OSMESA -DSTRATSAMP_GL_DLOPEN "$B/impl.c"
  job mingw_ssgen make --no-print-directory CC=x86_64-w64-mingw32-gcc CFLAGS=-O0 BUILD="$B/mingw" ssgen
fi
if have tcc; then
  job tcc_ssgen tcc -DSSGEN_WITH_GL -I. -o "$B/ssgen_tcc" examples/ssgen.c -ldl -lm
  # the CPU reference: the build's ssgen (make test builds it first), else one made here
  ref=${BUILD:-build}; case $ref in /*) ;; *) ref=$root/$ref;; esac
  if [ -x "$ref/ssgen" ]; then cp "$ref/ssgen" "$B/ssgen_cpu"; echo 0 >"$B/gcc_ssgen.rc"
  else job gcc_ssgen gcc -std=c99 -O0 -I. -o "$B/ssgen_cpu" examples/ssgen.c -lm; fi
fi
wait

# ---- verdicts ------------------------------------------------------------------------------
for m in $modes; do
  f=$(mflags $m); f=${f:-"(no option)"}
  expect_ok "gcc_$m"   "gcc -std=c99 -Werror -O2 -Wstack-usage=1024 (no frame over 1 KB): GL implementation, $f"
  expect_ok "gcc0_$m"  "gcc -std=c99 -Werror -O0: GL implementation, $f"
  expect_ok "clang_$m" "clang -std=c99 -Werror -O2: GL implementation, $f"
  expect_ok "gccse_$m" "gcc -std=c99 -Werror -fshort-enums -Wtype-limits: GL implementation, $f"
  expect_ok "clangse_$m" "clang -std=c99 -Werror -fshort-enums -Wtype-limits: GL implementation, $f"
  case $m in osmesa|egl) continue;; esac
  expect_ok "gxx98_$m" "g++ -std=c++98 -Werror: GL implementation, $f"
  expect_ok "cxx11_$m" "clang++ -std=c++11 -Werror: GL implementation, $f"
  expect_ok "gxx17_$m" "g++ -std=c++17 -Werror: GL implementation, $f"
done
[ $gl_ok = 1 ] || echo "note: no GL/osmesa.h or EGL/egl.h here: the linked OSMesa and EGL builds were not tried"
if [ "$(rc deps)" = 0 ] && ! grep -Eq '(^|[ /])(GL|EGL|KHR)/' "$B/dl.d"; then
  ok "STRATSAMP_GL_DLOPEN reads no GL, EGL or KHR header"
else bad "STRATSAMP_GL_DLOPEN reads a GL header"; grep -Eo '[^ ]*(GL|EGL|KHR)/[^ ]*' "$B/dl.d" | head -5; show "$B/deps.log"; fi
if [ "$(rc dl_link)" = 0 ] && "$B/dl" && ! ldd "$B/dl" | grep -Eq 'lib(OSMesa|EGL|GL)'; then
  ok "STRATSAMP_GL_DLOPEN links with -ldl alone and runs (ssgl_init_headless)"
else bad "STRATSAMP_GL_DLOPEN: link or run failed"; show "$B/dl_link.log"; fi
expect_ok static_gcc   "STRATSAMP_GL_STATIC + STRATSAMP_STATIC, two TUs, gcc -O0 -Werror: own copies, no external symbol"
expect_ok static_clang "STRATSAMP_GL_STATIC + STRATSAMP_STATIC, two TUs, clang -O0 -Werror: own copies, no external symbol"
if grep -n '[^n]sprintf\|^sprintf' stratsamp_gl.h; then bad "stratsamp_gl.h calls sprintf"; else ok "no sprintf in stratsamp_gl.h"; fi
if grep -n 'break_shader' stratsamp_gl.h; then bad "the test knob break_shader is still in stratsamp_gl.h"
else ok "no test knob in the public ssgl_context"; fi
if have x86_64-w64-mingw32-gcc; then
  expect_ok mingw_hdr "x86_64-w64-mingw32-gcc -std=c99 -Werror: GL implementation"
  if [ "$(rc mingw_dl)" != 0 ] && grep -q 'STRATSAMP_GL_DLOPEN loads' "$B/mingw_dl.log"; then
    ok "mingw with STRATSAMP_GL_DLOPEN: the header's #error"
  else bad "mingw with STRATSAMP_GL_DLOPEN: no #error"; show "$B/mingw_dl.log"; fi
  if [ "$(rc mingw_ssgen)" = 0 ] && ! grep -q 'SSGEN_WITH_GL' "$B/mingw_ssgen.log"; then
    ok "make CC=x86_64-w64-mingw32-gcc ssgen: builds, without GL"
  else bad "make CC=x86_64-w64-mingw32-gcc ssgen"; show "$B/mingw_ssgen.log"; fi
else echo "note: no x86_64-w64-mingw32-gcc: the Windows builds were not tried"; fi
if have tcc; then
  if [ "$(rc tcc_ssgen)" = 0 ] && [ "$(rc gcc_ssgen)" = 0 ]; then
    "$B/ssgen_cpu" pmj02 5000 --seed 8 --format bin >"$B/cpu.bin" 2>&1
    "$B/ssgen_tcc" pmj02 5000 --seed 8 --gl --format bin >"$B/tcc.bin" 2>"$B/tcc.err"; r=$?
    if [ $r = 0 ] && cmp -s "$B/cpu.bin" "$B/tcc.bin"; then ok "tcc: ssgen --gl builds and gives the CPU's bytes"
    elif [ $r = 2 ] && grep -q 'no GL context' "$B/tcc.err"; then ok "tcc: ssgen --gl builds (no headless context here to run it)"
    else bad "tcc: ssgen --gl: exit $r: $(head -c 300 "$B/tcc.err")"; fi
  else bad "tcc: ssgen with its GL path does not build"; show "$B/tcc_ssgen.log"; fi
fi
echo "#result $pass $fail"
[ "$fail" -eq 0 ]
