#!/usr/bin/env bash
# ssgen --gl: against the CPU path, byte for byte (cmp), on the path ssgen picks (OSMesa), on
# EGL where OSMesa does not load ($BUILD/tests/ssgen_egl_only), on GLs that Mesa's version
# overrides make older (GLES, no compute shaders, below 3.3); that ssgen without --gl maps no
# GL library (ldd, the dynamic loader's log, max RSS, a 150 MB address-space limit); its error
# behaviour. Prints "#result P F". Skips (0 failures) only when no headless GL context can be
# made (ssgen says "no GL context") and SSGL_TEST_REQUIRE is unset, or when ssgen was built
# without GL because $CC cannot link dlopen.
set -u
BUILD=${BUILD:-build}
ssgen=$BUILD/ssgen
egl_only=$BUILD/tests/ssgen_egl_only
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL test_gl.sh: $*"; }
lines() { wc -l <"$1" | tr -d ' '; }

if [ ! -x "$ssgen" ]; then
  echo "FAIL test_gl.sh: $ssgen is missing"; echo "#result 0 1"; exit 1
fi

# without --gl no GL library is mapped (checked before anything else: it holds with or without
# a GL context on this machine)
if ldd "$ssgen" 2>/dev/null | grep -Eq 'lib(OSMesa|EGL|GL|GLX|GLdispatch)[.]'; then
  bad "ssgen links a GL library: $(ldd "$ssgen" | grep -E 'OSMesa|EGL|GL' | tr '\n' ' ')"
else ok; fi
"$ssgen" sobol 1 --format bin >"$tmp/ref1" || bad "ssgen sobol 1 fails"
# the 150 MB address-space limit under which a build that linked libOSMesa failed to load,
# and the resident size: a plain build's footprint (a sanitizer's shadow memory takes
# terabytes of address space and tens of MB resident, so make sanitize, which sets
# SS_SANITIZE, leaves these two out)
if [ -n "${SS_SANITIZE:-}" ]; then
  echo "skipped the address-space and RSS limits: a sanitizer build (SS_SANITIZE)"
else
( ulimit -v 150000 && exec "$ssgen" sobol 1 --format bin ) >"$tmp/lim1" 2>"$tmp/lim1.err"; rc=$?
if [ $rc -eq 0 ] && cmp -s "$tmp/ref1" "$tmp/lim1"; then ok
else bad "ulimit -v 150000: ssgen sobol 1: exit $rc: $(head -c 300 "$tmp/lim1.err")"; fi
fi
if [ -n "${SS_SANITIZE:-}" ]; then :
elif [ -x /usr/bin/time ]; then
  /usr/bin/time -f %M -o "$tmp/rss" "$ssgen" sobol 1 >/dev/null 2>&1
  rss=$(tail -n 1 "$tmp/rss")
  if [ "$rss" -lt 16000 ]; then ok; else bad "ssgen sobol 1: max RSS $rss KB (16000 at most)"; fi
else
  echo "skipped the RSS check: no /usr/bin/time (Debian package time)"
fi

"$ssgen" pj 1 --gl --format bin >"$tmp/probe" 2>"$tmp/probe.err"; rc=$?
if [ $rc -ne 0 ]; then
  if grep -q "no GL context" "$tmp/probe.err" && [ -z "${SSGL_TEST_REQUIRE:-}" ]; then
    echo "skipped: no headless GL ($(cat "$tmp/probe.err"))"; echo "#result $pass $fail"
    [ "$fail" -eq 0 ]; exit
  fi
  if grep -q "built without GL" "$tmp/probe.err" &&
     ! printf '#include <dlfcn.h>\nint main(void){return dlopen("", RTLD_NOW) == 0;}\n' |
       ${CC:-cc} -x c - -o "$tmp/probe.bin" -ldl 2>/dev/null; then
    echo "skipped: ssgen has no GL path (\$CC cannot link dlopen)"; echo "#result $pass $fail"
    [ "$fail" -eq 0 ]; exit
  fi
  bad "ssgen pj 1 --gl: exit $rc: $(cat "$tmp/probe.err")"
  echo "#result $pass $fail"; exit 1
fi
# on success nothing on stderr (which path was taken is said only on error)
if [ -s "$tmp/probe.err" ]; then bad "ssgen pj 1 --gl wrote to stderr: $(head -c 300 "$tmp/probe.err")"; else ok; fi
# --gl loads the library (the control for the checks above) ...
if LD_DEBUG=files "$ssgen" sobol 1 --gl 2>&1 >/dev/null | grep -q 'file=libOSMesa'; then ok
else bad "ssgen sobol 1 --gl: the dynamic loader's log shows no libOSMesa"; fi
# ... and without --gl it does not
if LD_DEBUG=files "$ssgen" sobol 1 2>&1 >/dev/null | grep -Eq 'file=lib(OSMesa|EGL)'; then
  bad "ssgen sobol 1 (no --gl) loads libOSMesa or libEGL"
else ok; fi
# --gl under the address-space limit: the points, or exit 2 with one line naming both paths
if [ -n "${SS_SANITIZE:-}" ]; then rc=0; cp "$tmp/ref1" "$tmp/lim2"; : >"$tmp/lim2.err"
else ( ulimit -v 150000 && exec "$ssgen" sobol 1 --gl --format bin ) >"$tmp/lim2" 2>"$tmp/lim2.err"; rc=$?; fi
if [ -n "${SS_SANITIZE:-}" ]; then :
elif [ $rc -eq 0 ] && cmp -s "$tmp/ref1" "$tmp/lim2" && [ ! -s "$tmp/lim2.err" ]; then ok
elif [ $rc -eq 2 ] && [ ! -s "$tmp/lim2" ] && [ "$(lines "$tmp/lim2.err")" = 1 ] &&
     grep -q 'OSMesa: .*EGL: ' "$tmp/lim2.err"; then ok
else bad "ulimit -v 150000: ssgen sobol 1 --gl: exit $rc, $(lines "$tmp/lim2.err") stderr lines: $(head -c 300 "$tmp/lim2.err")"; fi

# bit identity: pj, sobol, pmj02 at several sizes and seeds
for kind in pj sobol pmj02; do
  for n in 1 16 1000 65536 1048576; do
    for seed in 1 3735928559; do
      [ "$n" = 1048576 ] && [ "$seed" != 1 ] && continue # (~0.25 s a run: context, compile)
      # the CPU run beside the GPU one (most of a --gl run is context creation and compiles)
      "$ssgen" "$kind" "$n" --seed "$seed" --format bin >"$tmp/cpu" 2>"$tmp/cerr" & cpid=$!
      "$ssgen" "$kind" "$n" --seed "$seed" --gl --format bin >"$tmp/gpu" 2>"$tmp/gerr"; grc=$?
      wait $cpid; crc=$?
      if [ $crc -ne 0 ]; then bad "cpu $kind $n $seed: $(cat "$tmp/cerr")"; continue; fi
      if [ $grc -ne 0 ]; then bad "gpu $kind $n $seed: $(cat "$tmp/gerr")"; continue; fi
      size=$(wc -c <"$tmp/gpu")
      if [ "$size" -ne $((8 * n)) ]; then bad "$kind $n seed $seed: $size bytes, not $((8 * n))"
      elif cmp -s "$tmp/cpu" "$tmp/gpu"; then ok
      else bad "$kind $n seed $seed: --gl output differs: $(cmp "$tmp/cpu" "$tmp/gpu" | head -n 1)"; fi
    done
  done
done
# text output too
"$ssgen" pj 777 --seed 5 >"$tmp/cpu.txt" && "$ssgen" pj 777 --seed 5 --gl >"$tmp/gpu.txt" &&
  cmp -s "$tmp/cpu.txt" "$tmp/gpu.txt" && ok || bad "pj 777 txt differs"

# EGL where OSMesa does not load: the same bits, nothing on stderr
if [ ! -x "$egl_only" ]; then bad "$egl_only is missing"
else
  "$egl_only" pj 1 --gl --format bin >"$tmp/probe" 2>"$tmp/probe.err"; rc=$?
  if [ $rc -ne 0 ] && grep -q "no GL context" "$tmp/probe.err" &&
     ! echo "${SSGL_TEST_REQUIRE:-}" | grep -q egl; then
    echo "skipped ssgen on EGL: $(cat "$tmp/probe.err")"
  else
    for kind in pj sobol pmj02; do
      for n in 1 1000 65536; do
        "$ssgen" "$kind" "$n" --seed 9 --format bin >"$tmp/cpu" 2>&1
        "$egl_only" "$kind" "$n" --seed 9 --gl --format bin >"$tmp/gpu" 2>"$tmp/gerr"; grc=$?
        if [ $grc -eq 0 ] && [ ! -s "$tmp/gerr" ] && cmp -s "$tmp/cpu" "$tmp/gpu"; then ok
        else bad "EGL: $kind $n: exit $grc, $(wc -c <"$tmp/gpu") bytes: $(head -c 300 "$tmp/gerr")"; fi
      done
    done
    # no libOSMesa (its name does not exist), libEGL instead
    if LD_DEBUG=files "$egl_only" pj 1 --gl 2>&1 >/dev/null | grep -q 'file=libEGL'; then ok
    else bad "ssgen_egl_only --gl: the dynamic loader's log shows no libEGL"; fi
  fi
fi

# Mesa's version overrides (MESA_GL_VERSION_OVERRIDE, MESA_GLES_VERSION_OVERRIDE) make the GL
# older: the points stay the CPU's or the error names the version. (A driver other than Mesa
# ignores them: then the points must be the CPU's.)
gl_old() { # NAME GL-VERSION GLES-VERSION (empty: unchanged)
  local name=$1 v=$2 es=$3 kind n
  for kind in pj sobol pmj02; do
    n=3000
    "$ssgen" "$kind" $n --seed 4 --format bin >"$tmp/cpu" 2>&1
    env ${v:+MESA_GL_VERSION_OVERRIDE=$v} ${es:+MESA_GLES_VERSION_OVERRIDE=$es} \
      "$ssgen" "$kind" $n --seed 4 --gl --format bin >"$tmp/gpu" 2>"$tmp/gerr"; rc=$?
    if [ $rc -eq 0 ] && cmp -s "$tmp/cpu" "$tmp/gpu"; then ok
    else bad "$name: $kind $n --gl: exit $rc: $(head -c 400 "$tmp/gerr")"; fi
  done
}
gl_old "GL 4.2 (no compute shaders: the fragment path)" 4.2 ""
gl_old "GL 2.1 (OSMesa fails; EGL's GLES)" 2.1 ""
gl_old "GL 2.1 and GLES 3.0 (EGL's GLES 3.0: the fragment path)" 2.1 3.0
MESA_GL_VERSION_OVERRIDE=2.1 MESA_GLES_VERSION_OVERRIDE=2.0 \
  "$ssgen" pj 10 --gl --format bin >"$tmp/gpu" 2>"$tmp/gerr"; rc=$?
if [ $rc -eq 0 ]; then
  "$ssgen" pj 10 --format bin >"$tmp/cpu"
  cmp -s "$tmp/cpu" "$tmp/gpu" && ok || bad "GL 2.1, GLES 2.0: --gl output differs"
elif [ $rc -eq 2 ] && [ ! -s "$tmp/gpu" ] && [ "$(lines "$tmp/gerr")" = 1 ] &&
     grep -q '"2[.]1 ' "$tmp/gerr" && grep -q 'OSMesa: .*EGL: ' "$tmp/gerr"; then ok
else bad "GL 2.1, GLES 2.0: exit $rc, $(lines "$tmp/gerr") lines, no version named: $(head -c 400 "$tmp/gerr")"; fi

# kinds without a GPU generator: exit 2, one line on stderr, nothing on stdout
for kind in random halton cmj pmj poisson; do
  "$ssgen" "$kind" 100 --gl --format bin >"$tmp/out" 2>"$tmp/err"; rc=$?
  lines=$(wc -l <"$tmp/err"); bytes=$(wc -c <"$tmp/out")
  if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ "$bytes" -eq 0 ]; then ok
  else bad "$kind --gl: exit $rc, $lines stderr lines, $bytes stdout bytes"; fi
done
# bad input still exits 2 with --gl
"$ssgen" pj 0 --gl >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && [ ! -s "$tmp/out" ] && ok || bad "pj 0 --gl: exit $rc"
"$ssgen" nosuch 10 --gl >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && [ ! -s "$tmp/out" ] && ok || bad "nosuch --gl: exit $rc"

echo "#result $pass $fail"
[ "$fail" -eq 0 ]
