#!/usr/bin/env bash
# tests/size.sh - the code size of each family, for the README table.
# Measurement: one object file, `CC -std=c99 -Os -c` of a TU that only defines
# STRATSAMP_IMPLEMENTATION and includes stratsamp.h, on this machine's target (x86-64).
#   core     = every family and the renderer sampler opted out (STRATSAMP_NO_STRATIFIED ...
#              STRATSAMP_NO_ANALYSIS, STRATSAMP_NO_SAMPLER): the hash, conversions, random
#              sampling, padding, the warps, ss_generate's dispatch;
#   FAMILY   = every family but FAMILY opted out, and the sampler; its size is that object
#              minus core;
#   all      = every family, no sampler; all+sampler = nothing opted out (the sampler's kernels
#              for every kind: all+sampler minus all is what the sampler costs);
#   qmc-nosimd = qmc only with STRATSAMP_NO_SIMD (no AVX2 paths).
# text = the sum of the sizes of every section whose name starts with .text (as `size -A`
# lists them); rodata = likewise for .rodata (tables, strings). Prints a markdown table.
# The parts: the core and the qmc-only build (the Sobol-only build of the manual: every family
# but QMC and the sampler opted out) split by the implementation part (the header's >>anchor)
# each function is defined in, from `nm -S -l` of the same object built with -g (which changes
# no code); a helper the compiler inlined counts in the part of the function it went into.
# Usage: tests/size.sh [CC...]   (default: gcc clang); SIZE_OUT=FILE also writes
# "cc family text rodata" lines (absolute sizes, bytes) and "cc part:NAME core qmc" lines to
# FILE; SIZE_FLAGS adds flags to every compile (e.g. SIZE_FLAGS="-mcpu=cortex-m0 -mthumb" with
# arm-none-eabi-gcc); SIZE_NM names the nm (default: the compiler's own, CC with gcc or clang
# replaced by nm, else nm).
set -u
cd "$(dirname "$0")/.." || exit 1
ccs=${*:-"gcc clang"}
fams="stratified progressive qmc bluenoise analysis"
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
printf '#define STRATSAMP_IMPLEMENTATION\n#include "stratsamp.h"\n' >"$W/tu.c"
secsum() { # object section-prefix -> bytes
  size -A "$1" | awk -v p="$2" 'index($1, p) == 1 { s += $2 } END { print s + 0 }'
}
measure() { # cc name flags... -> "text rodata" or "error"
  local cc=$1 name=$2; shift 2
  if "$cc" -std=c99 -Os ${SIZE_FLAGS:-} -I. "$@" -c "$W/tu.c" -o "$W/$name.o" 2>"$W/$name.err"; then
    echo "$(secsum "$W/$name.o" .text) $(secsum "$W/$name.o" .rodata)"
  else echo "error"; fi
}
# part -> .text bytes of an object built with -g, by the anchor above each function's line
anchors=$(grep -n '^/\* >>' stratsamp.h | sed 's/^\([0-9]*\):\/\* >>\([a-z0-9-]*\).*/\1 \2/')
parts() { # cc object
  local nmc=${SIZE_NM:-} a s t name loc line
  if [ -z "$nmc" ]; then nmc=$(echo "$1" | sed 's/\(gcc\|clang\)$/nm/'); command -v "$nmc" >/dev/null || nmc=nm; fi
  "$nmc" -S -l --defined-only "$2" | while read -r a s t name loc; do
    case $t in t|T) ;; *) continue;; esac
    line=${loc##*:}
    echo "$line $((16#$s))"
  done | awk -v anchors="$anchors" 'BEGIN { n = split(anchors, w, /[ \n]/); for (k = 1; k < n; k += 2) { na++; al[na] = w[k] + 0; an[na] = w[k + 1] } }
    { p = "?"; for (k = 1; k <= na; ++k) if (al[k] <= $1 + 0) p = an[k]; sz[p] += $2 }
    END { for (p in sz) print p, sz[p] }'
}
status=0
for cc in $ccs; do
  command -v "$cc" >/dev/null || { echo "no $cc"; continue; }
  allno="-DSTRATSAMP_NO_SAMPLER"; for f in $fams; do allno="$allno -DSTRATSAMP_NO_${f^^}"; done
  set -- $(measure "$cc" core $allno); core_t=$1; core_r=${2:-0}
  [ "$core_t" = error ] && { echo "$cc: the core does not compile"; cat "$W/core.err"; status=1; continue; }
  echo "### $cc -Os ${SIZE_FLAGS:-} ($("$cc" ${SIZE_FLAGS:-} -dumpmachine 2>/dev/null || uname -m)), bytes"
  echo
  echo "| build | .text | .rodata | .text over the core | .rodata over the core |"
  echo "| --- | ---: | ---: | ---: | ---: |"
  echo "| core (every family and the sampler opted out) | $core_t | $core_r | 0 | 0 |"
  [ -n "${SIZE_OUT:-}" ] && echo "$cc core $core_t $core_r" >>"$SIZE_OUT"
  for f in $fams all all+sampler qmc-nosimd; do
    flags="-DSTRATSAMP_NO_SAMPLER"
    [ $f = qmc-nosimd ] && flags="$flags -DSTRATSAMP_NO_SIMD"
    [ $f = all+sampler ] && flags=""
    for g in $fams; do [ $g = ${f%-nosimd} ] || [ ${f%+sampler} = all ] || flags="$flags -DSTRATSAMP_NO_${g^^}"; done
    set -- $(measure "$cc" $f $flags)
    if [ "$1" = error ]; then echo "| $f | does not compile | | | |"; status=1; continue; fi
    case $f in all) label="all families";; all+sampler) label="all families and the renderer sampler";; all+sampler) label="all families and the renderer sampler";; qmc-nosimd) label="qmc only, STRATSAMP_NO_SIMD";; *) label="$f only";; esac
    echo "| $label | $1 | $2 | $(( $1 - core_t )) | $(( $2 - core_r )) |"
    [ -n "${SIZE_OUT:-}" ] && echo "$cc $f $1 $2" >>"$SIZE_OUT"
  done
  echo
  # the core and the qmc-only build by part
  qmcno="-DSTRATSAMP_NO_SAMPLER"; for g in $fams; do [ $g = qmc ] || qmcno="$qmcno -DSTRATSAMP_NO_${g^^}"; done
  if "$cc" -std=c99 -Os -g ${SIZE_FLAGS:-} -I. $allno -c "$W/tu.c" -o "$W/core-g.o" 2>>"$W/parts.err" &&
     "$cc" -std=c99 -Os -g ${SIZE_FLAGS:-} -I. $qmcno -c "$W/tu.c" -o "$W/qmc-g.o" 2>>"$W/parts.err"; then
    parts "$cc" "$W/core-g.o" >"$W/core.parts"; parts "$cc" "$W/qmc-g.o" >"$W/qmc.parts"
    echo "| part (the header's >>anchor) | core .text | qmc only (Sobol, Halton, Hammersley) .text |"
    echo "| --- | ---: | ---: |"
    for pt in $(awk '{ print $1 }' "$W/core.parts" "$W/qmc.parts" | sort -u); do
      c=$(awk -v p=$pt '$1 == p { print $2 }' "$W/core.parts"); q=$(awk -v p=$pt '$1 == p { print $2 }' "$W/qmc.parts")
      echo "| $pt | ${c:-0} | ${q:-0} |"
      [ -n "${SIZE_OUT:-}" ] && echo "$cc part:$pt ${c:-0} ${q:-0}" >>"$SIZE_OUT"
    done
    echo "| sum | $(awk '{ s += $2 } END { print s + 0 }' "$W/core.parts") | $(awk '{ s += $2 } END { print s + 0 }' "$W/qmc.parts") |"
    echo
  else echo "$cc: the -g builds of the parts do not compile"; cat "$W/parts.err"; status=1; fi
done
exit $status
