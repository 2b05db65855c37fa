#!/usr/bin/env bash
# examples/results/update.sh - regenerates examples/results/ in one run: every measured figure
# of the project, the command that measured it and the machine it ran on.
#
#   usage: bash examples/results/update.sh [--quick]      (make results, make results QUICK=1)
#
# Runs `make bench` (its CSVs, plots, the GPU tables and the Python module against scipy:
# build/bench/python.csv, examples/bench_python.py), `make demo` (with the GPU path tracer's
# build/render/gpu/gpu_pathtrace.csv where OSMesa links) and the adaptive render
# (pathtrace --compare-adaptive), draws the README's Prototyping pictures with ssgen, times
# the implementation's compile, runs tests/size.sh,
# runs the GPU tests for their counts, then writes examples/results/README.md from what they
# wrote (examples/results/render.py, its summary table first) and copies the plots and renders
# beside it. --quick runs `make bench QUICK=1` (fewer sizes and seeds; the page then says so).
# Honours BUILD (default build).
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${BUILD:-build}
quick=
case "${1:-}" in
  --quick) quick=1 ;;
  "") ;;
  *) echo "usage: bash examples/results/update.sh [--quick]" >&2; exit 2 ;;
esac
PY=${PYTHON:-/usr/bin/python3}
out=examples/results
raw=$B/results-raw
rm -rf "$raw" && mkdir -p "$raw"

echo "== make bench ${quick:+QUICK=1}" >&2
make --no-print-directory BUILD="$B" bench ${quick:+QUICK=1} >"$raw/bench.txt"
echo "== make demo" >&2
make --no-print-directory BUILD="$B" demo >"$raw/demo.txt"
echo "== pathtrace --compare-adaptive" >&2
"$B/pathtrace" --compare-adaptive --size 128 --spp 16 --render-dir "$B/render" --quiet >"$raw/adaptive.txt"

echo "== the pictures of the README's Prototyping section (its commands)" >&2
make --no-print-directory BUILD="$B" ssgen >/dev/null
for k in pmj02bn dartstrat-jittered; do
  "$B/ssgen" $k 1024 --sets 16 --spectrum --png "$out/proto_$k.png" >/dev/null
done
"$B/ssgen" converge random,sobol,pmj02bn --integrand disc,gaussian --png "$out/proto_converge.png" >/dev/null

echo "== the implementation's build cost" >&2
tu=$raw/impl.c
printf '#define STRATSAMP_IMPLEMENTATION\n#include "stratsamp.h"\n' >"$tu"
best=
for r in 1 2 3; do
  t=$( { /usr/bin/time -f '%U %e' gcc -std=c99 -O2 -I. -c "$tu" -o "$raw/impl.o"; } 2>&1 | tail -n 1)
  u=${t%% *}
  if [ -z "$best" ] || awk -v a="$u" -v b="${best%% *}" 'BEGIN { exit !(a < b) }'; then best=$t; fi
done
text=$(size -A "$raw/impl.o" | awk 'index($1, ".text") == 1 { s += $2 } END { print s + 0 }')
printf 'gcc_O2_user_s=%s\ngcc_O2_wall_s=%s\ntext_bytes=%s\n' "${best%% *}" "${best##* }" "$text" >"$raw/buildcost.txt"

echo "== tests/size.sh" >&2
bash tests/size.sh gcc >"$raw/size.md"

{
  echo "cpu=$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: *//')"
  echo "cores=$(nproc)"
  echo "mem_gib=$(awk '/MemTotal/ { printf "%.0f", $2 / 1048576 }' /proc/meminfo)"
  echo "os=$(. /etc/os-release 2>/dev/null && echo "$PRETTY_NAME")"
  echo "cc=$(gcc --version | head -n 1)"
  echo "date=$(date -u +%Y-%m-%d)"
  echo "quick=${quick:-0}"
} >"$raw/machine.txt"

echo "== $out/README.md" >&2
rm -f "$out"/spectrum_*.png # the spectra make bench drew this time (it picks the kinds)
for f in "$B"/bench/error_vs_n.png "$B"/bench/error_vs_time.png "$B"/bench/spectrum_*.png; do
  cp "$f" "$out/"
done
for f in compare.png compare_crops.png errors.png bn_errors.png; do
  [ -f "$B/render/$f" ] && cp "$B/render/$f" "$out/$f"
done
# examples/gpu_pathtrace.c's table and picture, where this run's make demo wrote them (OSMesa)
rm -f "$out/gpu_pathtrace.png"
if grep -q "^wrote $B/render/gpu/gpu_pathtrace.csv" "$raw/demo.txt"; then
  cp "$B/render/gpu/gpu_pathtrace.csv" "$raw/gpu_pathtrace.csv"
  if [ -f "$B/render/gpu/gpu_pathtrace.png" ]; then cp "$B/render/gpu/gpu_pathtrace.png" "$out/"; fi
fi
"$B/ssgen" --list >"$raw/kinds.txt"
if [ -x "$B/tests/test_gl" ]; then "$B/tests/test_gl" >"$raw/gltest.txt" 2>&1 || true; fi
"$PY" "$out/render.py" "$B/bench" "$raw" "$out/README.md"
echo "wrote $out/README.md" >&2
