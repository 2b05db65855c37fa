#!/usr/bin/env bash
# examples/gpu_pathtrace.c: the compute-shader path tracer on the GLSL sampler runs a tiny
# configuration (32 x 32 pixels, 4 and 16 spp), writes its CSV (a row per kind and spp, PCG's
# time ratio 1) and its PNG (where built with stb_image_write), every kind's PSNR rises from 4
# to 16 spp, the stratified kinds' PSNR beats PCG's at 16 spp on average, and bad arguments
# exit 2 with one line on stderr and nothing on stdout. Prints "#result P F". Skips (0
# failures) only when OSMesa cannot make a context, or the example was not built on a machine
# where -lOSMesa does not link.
set -u
BUILD=${BUILD:-build}
bin=$BUILD/gpu_pathtrace
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL test_gpu_pathtrace.sh: $*"; }

if [ ! -x "$bin" ]; then
  if ! printf 'int main(void){return 0;}\n' | ${CC:-cc} -x c - -o "$tmp/probe" -lOSMesa 2>/dev/null; then
    echo "skipped: no OSMesa (libOSMesa does not link)"; echo "#result 0 0"; exit 0
  fi
  echo "FAIL test_gpu_pathtrace.sh: $bin is missing"; echo "#result 0 1"; exit 1
fi

kinds="sobol pmj02 cmj jittered"
"$bin" --size 32 --spp 4,16 --ref-spp 1024 --repeat 1 --out "$tmp/o" >"$tmp/out" 2>"$tmp/err"; rc=$?
if [ $rc -ne 0 ] && grep -q "no GL context" "$tmp/err"; then
  echo "skipped: no GL context ($(cat "$tmp/err"))"; echo "#result 0 0"; exit 0
fi
csv=$tmp/o/gpu_pathtrace.csv
if [ $rc -eq 0 ] && [ -s "$csv" ]; then ok; else bad "exit $rc: $(cat "$tmp/out" "$tmp/err")"; fi
# a row per variant and spp, PCG's time ratio 1, every frame time positive
rows=$(awk -F, 'NR > 1' "$csv" 2>/dev/null | wc -l)
[ "$rows" -eq 10 ] && ok || bad "$rows CSV rows, not 10 (5 variants x 2 spp)"
awk -F, 'NR > 1 && ($5 <= 0 || ($1 == "pcg" && $6 != "1.000") || $6 <= 0) { bad = 1 }
         END { exit bad }' "$csv" && ok || bad "frame times or ratios: $(cat "$csv")"
# the PNG where the build has stb_image_write (the Makefile's probe: libstb-dev's header)
if grep -q "^wrote $tmp/o/gpu_pathtrace.png" "$tmp/out" || [ -f /usr/include/stb/stb_image_write.h ]; then
  [ "$(head -c 4 "$tmp/o/gpu_pathtrace.png" 2>/dev/null | tail -c 3)" = PNG ] && ok || bad "no PNG written"
fi
psnr() { awk -F, -v k="$1" -v s="$2" '$1 == k && $2 == s { print $3 }' "$csv"; }
for k in pcg $kinds; do
  a=$(psnr "$k" 4); b=$(psnr "$k" 16)
  awk -v a="$a" -v b="$b" 'BEGIN { exit !(a > 0 && b > a) }' && ok ||
    bad "$k: PSNR $a dB at 4 spp, $b dB at 16 spp (should rise)"
done
# the stratified kinds beat PCG at 16 spp on average
mean=$(awk -F, -v ks=" $kinds " '$2 == 16 && index(ks, " " $1 " ") { s += $3; n++ }
                                  END { if (n) printf "%.3f", s / n }' "$csv")
pcg=$(psnr pcg 16)
awk -v m="$mean" -v p="$pcg" 'BEGIN { exit !(m > p) }' && ok ||
  bad "the stratified kinds' mean PSNR at 16 spp, $mean dB, not above PCG's $pcg dB"
# the table on stdout has the same rows
[ "$(grep -cE '^(pcg|sobol|pmj02|cmj|jittered) +(4|16) ' "$tmp/out")" -eq 10 ] && ok ||
  bad "the printed table: $(cat "$tmp/out")"
# one kind, an spp that is not a power of two, a --kinds list naming pcg, on EGL where built
"$bin" --egl --size 16 --spp 6 --ref-spp 64 --repeat 1 --kinds pcg,halton --out "$tmp/e" \
  >"$tmp/out" 2>"$tmp/err"; rc=$?
if grep -q "built without EGL" "$tmp/err"; then echo "skipped --egl: built without EGL"
elif [ $rc -ne 0 ] && grep -q "no GL context" "$tmp/err"; then echo "skipped --egl: $(cat "$tmp/err")"
elif [ $rc -eq 0 ] && grep -q ", EGL)" "$tmp/out" &&
     [ "$(awk -F, 'NR > 1 { print $1 }' "$tmp/e/gpu_pathtrace.csv" | tr '\n' ' ')" = "pcg halton " ]; then ok
else bad "--egl --kinds pcg,halton: exit $rc: $(cat "$tmp/out" "$tmp/err")"; fi
# bad arguments: exit 2, one line on stderr, nothing on stdout, no directory made
for args in "--kinds mj" "--kinds poisson" "--kinds nosuch" "--kinds sobol,sobol" "--kinds ," \
            "--kinds sobol," "--kinds=sobol" "--spp 0" "--spp 4097" "--spp 4,4" "--spp 4,,16" \
            "--spp x" "--size 7" "--size 1025" "--ref-spp 8" "--repeat 0" "--seed -1" "--bogus" \
            "--size"; do
  "$bin" $args --out "$tmp/x" >"$tmp/out" 2>"$tmp/err"; rc=$?
  lines=$(wc -l <"$tmp/err"); bytes=$(wc -c <"$tmp/out")
  if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ "$bytes" -eq 0 ] && [ ! -e "$tmp/x" ]; then ok
  else bad "$args: exit $rc, $lines stderr lines, $bytes stdout bytes: $(cat "$tmp/err")"; fi
done
"$bin" --kinds "" --out "$tmp/x" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && ok || bad "--kinds '': exit $rc"
# an --out that cannot be a directory: exit 1 with a message
: >"$tmp/file"
"$bin" --size 8 --spp 1 --ref-spp 16 --out "$tmp/file" >"$tmp/out" 2>"$tmp/err"; rc=$?
[ $rc -eq 1 ] && grep -q "cannot create" "$tmp/err" && ok || bad "--out a file: exit $rc: $(cat "$tmp/err")"
echo "#result $pass $fail"
[ "$fail" -eq 0 ]
