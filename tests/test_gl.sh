#!/usr/bin/env bash
# ssgen --gl against the CPU path, byte for byte (cmp), and its error behaviour. Prints
# "#result P F". Skips (0 failures) only when OSMesa cannot make a GL context: ssgen then
# says "no GL context", or it was built without GL on a machine where -lOSMesa does not link.
set -u
BUILD=${BUILD:-build}
ssgen=$BUILD/ssgen
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL test_gl.sh: $*"; }

if [ ! -x "$ssgen" ]; then
  echo "FAIL test_gl.sh: $ssgen is missing"; echo "#result 0 1"; exit 1
fi
"$ssgen" pj 1 --gl --format bin >"$tmp/probe" 2>"$tmp/probe.err"; rc=$?
if [ $rc -ne 0 ]; then
  if grep -q "no GL context" "$tmp/probe.err"; then
    echo "skipped: no OSMesa ($(cat "$tmp/probe.err"))"; echo "#result 0 0"; exit 0
  fi
  if grep -q "built without GL" "$tmp/probe.err" &&
     ! printf 'int main(void){return 0;}\n' | ${CC:-cc} -x c - -o "$tmp/probe.bin" -lOSMesa 2>/dev/null; then
    echo "skipped: no OSMesa (libOSMesa does not link)"; echo "#result 0 0"; exit 0
  fi
  bad "ssgen pj 1 --gl: exit $rc: $(cat "$tmp/probe.err")"
  echo "#result $pass $fail"; exit 1
fi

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
