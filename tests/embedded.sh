#!/usr/bin/env bash
# tests/embedded.sh (run by tests/cross.sh, make cross-test) - stratsamp on microcontrollers.
#   1. warnings: the implementation, all families and each family alone, is clean under
#        arm-none-eabi-gcc -mcpu=cortex-m0 -mthumb -std=c99 -Wall -Wextra -pedantic -Werror -Os,
#        the same for -mcpu=cortex-m4 -mfloat-abi=hard -mfpu=fpv4-sp-d16, and
#        avr-gcc -mmcu=atmega2560 -std=c99 -Wall -Wextra -Werror -Os (and -std=gnu99);
#      on AVR (32-bit double) the analysis is left out by the header itself (it defines
#      STRATSAMP_NO_ANALYSIS): every build is clean and none declares the analysis;
#   2. freestanding: with STRATSAMP_MALLOC/FREE, STRATSAMP_ASSERT, STRATSAMP_MEMCPY/MEMSET and
#      STRATSAMP_NO_ANALYSIS the implementation compiles under -ffreestanding -nostdinc
#      -isystem <the compiler's include dir> with arm-none-eabi-gcc (M0) and avr-gcc, and
#      includes no header but stdint.h and stddef.h;
#   3. stack: no frame above 1024 bytes and none unbounded (-fstack-usage, -Os) on Cortex-M0,
#      all families with the analysis and each family alone, and on AVR (without the analysis);
#   4. bits: tests/firmware.c prints every kind's u32 output (and a hash of its float output
#      and of the renderer sampler's) on Cortex-M0 (qemu-system-arm -M microbit, its SRAM
#      raised to 256 KB), Cortex-M4 (-M mps2-an386, hard float) and AVR (simavr, atmega2560:
#      8 KB of RAM, 16-bit int, 32-bit double); the lines must be byte for byte the host's
#      build of the same program: n = 64 and 1000 on Cortex-M, 64 on AVR, seeds 1 and
#      0xffffffff (the AVR and its host twin hand out blocks of at most 16 KB, FW_HEAP_CAP:
#      pmj02bn, whose 102395 bytes of scratch no 16-bit target can count, says SS_ERR_NOMEM
#      on both). The kinds come from the library (SS_KIND_COUNT). The Cortex-M firmware is
#      built without NDEBUG and must not link printf or assert's stdio;
#   5. figures: heap (peak bytes held from STRATSAMP_MALLOC) and stack (deepest write, from a
#      painted stack) of each kind's ss_generate_u32 at n = 64 and 1024 (AVR: 64), instructions
#      per point at n = 1024 on M0 and M4 (qemu -icount shift=0: a virtual nanosecond per
#      instruction, read through SysTick and turned into instructions by a calibration loop of
#      known length) and .text per family at -Os. EMBEDDED_FIGURES=1 also prints them as the
#      README's tables; EMBEDDED_FIGURES_FILE=FILE writes them to FILE (examples/results/embedded.md).
# Needs gcc-arm-none-eabi, libnewlib-arm-none-eabi, gcc-avr, avr-libc, simavr, qemu-system-arm.
# Exit status non-zero on any difference or failure; logs in $EMB_DIR (default build-embedded).
set -u
cd "$(dirname "$0")/.." || exit 1
unset MAKEFLAGS MFLAGS MAKELEVEL CFLAGS LDFLAGS CPPFLAGS CC GL
B=${EMB_DIR:-build-embedded}
rm -rf "$B" && mkdir -p "$B" || exit 1
status=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; status=1; }
show() { [ -s "$1" ] && head -n "${2:-12}" "$1" | sed 's/^/     | /'; }

ARM=arm-none-eabi-gcc
M0="-mcpu=cortex-m0 -mthumb"
M4="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
AVR="-mmcu=atmega2560"
have_arm=1; have_avr=1
for t in $ARM arm-none-eabi-size qemu-system-arm; do command -v $t >/dev/null || { echo "MISSING: $t"; have_arm=0; status=1; }; done
for t in avr-gcc simavr; do command -v $t >/dev/null || { echo "MISSING: $t"; have_avr=0; status=1; }; done
printf '#define STRATSAMP_IMPLEMENTATION\n#include "stratsamp.h"\n' >"$B/tu.c"
fams="STRATIFIED PROGRESSIVE QMC BLUENOISE ANALYSIS"
only() { # FAMILY -> the flags that leave FAMILY alone (all: nothing removed)
  local f o=""
  [ "$1" = all ] && return
  for f in $fams; do [ $f = "$1" ] || o="$o -DSTRATSAMP_NO_$f"; done
  echo "$o"
}

# ---- 1. warnings ---------------------------------------------------------------------------
warn() { # NAME LABEL compiler flags...   (every family alone and all)
  local name=$1 label=$2 f n=0 nbad=0; shift 2
  for f in all $fams; do
    n=$((n + 1))
    if ! "$@" $(only $f) -I. -c "$B/tu.c" -o "$B/w.o" >"$B/warn-$name-$f.log" 2>&1; then
      nbad=$((nbad + 1)); bad "$label, $f: not clean"; show "$B/warn-$name-$f.log"
    fi
  done
  [ $nbad = 0 ] && ok "$label: clean, all families and each alone ($n builds)"
}
if [ $have_arm = 1 ]; then
  warn m0 "arm-none-eabi-gcc $M0 -std=c99 -Wall -Wextra -pedantic -Werror -Os" $ARM $M0 -std=c99 -Wall -Wextra -pedantic -Werror -Os
  warn m4 "arm-none-eabi-gcc $M4 -std=c99 -Wall -Wextra -pedantic -Werror -Os" $ARM $M4 -std=c99 -Wall -Wextra -pedantic -Werror -Os
fi
if [ $have_avr = 1 ]; then
  for std in c99 gnu99; do
    nbad=0
    for f in all $fams; do
      log="$B/warn-avr-$std-$f.log"
      avr-gcc $AVR -std=$std -Wall -Wextra -Werror -Os $(only $f) -I. -c "$B/tu.c" -o "$B/w.o" >"$log" 2>&1; rc=$?
      [ $rc = 0 ] || { nbad=$((nbad + 1)); bad "avr-gcc -std=$std, $f: not clean"; show "$log"; }
    done
    # a 32-bit double: the analysis left out, with no option given
    printf '#include "stratsamp.h"\n#ifndef STRATSAMP_NO_ANALYSIS\n#error the analysis is declared on a 32-bit double\n#endif\nint ss_probe(void) { return (int)SS_KIND_COUNT; }\n' >"$B/avr-an.c"
    if avr-gcc $AVR -std=$std -Wall -Wextra -Werror -Os -I. -c "$B/avr-an.c" -o "$B/w.o" >"$B/warn-avr-$std-an.log" 2>&1; then :
    else nbad=$((nbad + 1)); bad "avr-gcc -std=$std: the analysis is not left out on a 32-bit double"; show "$B/warn-avr-$std-an.log"; fi
    if avr-gcc $AVR -std=$std -Wall -Wextra -Werror -Os -DSTRATSAMP_NO_ANALYSIS -I. -c "$B/tu.c" -o "$B/w.o" >"$B/warn-avr-$std-noan.log" 2>&1; then :
    else nbad=$((nbad + 1)); bad "avr-gcc -std=$std, all but the analysis: not clean"; show "$B/warn-avr-$std-noan.log"; fi
    [ $nbad = 0 ] && ok "avr-gcc $AVR -std=$std -Wall -Wextra -Werror -Os: clean for all families and each alone; the analysis left out by the header (32-bit double)"
  done
fi

# ---- 2. freestanding -----------------------------------------------------------------------
cat >"$B/free.c" <<'EOF'
#define STRATSAMP_MALLOC(sz) ((void)(sz), (void *)0)
#define STRATSAMP_FREE(p) ((void)(p))
#define STRATSAMP_ASSERT(x) ((void)0)
#define STRATSAMP_MEMCPY(d, s, n) __builtin_memcpy(d, s, n)
#define STRATSAMP_MEMSET(d, c, n) __builtin_memset(d, c, n)
#define STRATSAMP_NO_ANALYSIS
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
EOF
freestanding() { # NAME LABEL compiler flags...
  local name=$1 label=$2 inc others; shift 2
  inc=$("$@" -print-file-name=include)
  if "$@" -Os -ffreestanding -nostdinc -isystem "$inc" -I. -c "$B/free.c" -o "$B/free.o" >"$B/free-$name.log" 2>&1 &&
     "$@" -ffreestanding -nostdinc -isystem "$inc" -I. -M "$B/free.c" >"$B/free-$name.dep" 2>>"$B/free-$name.log"; then
    others=$(tr ' \\' '\n\n' <"$B/free-$name.dep" | grep '\.h$' | grep -v '^stratsamp\.h$' |
             xargs -n1 basename 2>/dev/null | grep -vx 'stdint.h\|stddef.h\|stdint-gcc.h' | sort -u | tr '\n' ' ')
    if [ -z "$others" ]; then ok "$label -ffreestanding -nostdinc -isystem $inc: compiles, includes only stdint.h and stddef.h"
    else bad "$label freestanding build includes $others"; fi
  else bad "$label freestanding build fails"; show "$B/free-$name.log"; fi
}
[ $have_arm = 1 ] && freestanding m0 "arm-none-eabi-gcc $M0" $ARM $M0 -std=c99 -Wall -Wextra -pedantic -Werror
[ $have_avr = 1 ] && freestanding avr "avr-gcc $AVR" avr-gcc $AVR -std=c99 -Wall -Wextra -Werror

# ---- 3. stack frames -----------------------------------------------------------------------
frames() { # LABEL OUTNAME compiler flags...   -> checks OUTNAME.su
  local label=$1 out=$2 big top; shift 2
  if "$@" -Os -fstack-usage -I. -c "$B/tu.c" -o "$B/$out.o" >"$B/$out.log" 2>&1; then
    big=$(awk -F'\t' '$2 > 1024 || $3 == "dynamic" { print $1 " " $2 " " $3 }' "$B/$out.su")
    top=$(sort -t"$(printf '\t')" -k2 -n -r "$B/$out.su" | head -3 | awk -F'\t' '{ n = split($1, a, ":"); printf "%s%s %s", (NR > 1 ? ", " : ""), a[n], $2 }')
    if [ -z "$big" ]; then ok "$label: no frame above 1024 bytes (largest: $top)"; echo "$top" >"$B/$out.top"
    else bad "$label: frames above 1024 bytes or unbounded:"; echo "$big" | sed 's/^/     | /'; fi
  else bad "$label: -fstack-usage build fails"; show "$B/$out.log"; fi
}
if [ $have_arm = 1 ]; then
  for f in all $fams; do
    frames "Cortex-M0 -Os, $(echo $f | tr 'A-Z' 'a-z')$([ $f = all ] && echo ' families, the analysis included' || echo ' alone')" "su-m0-$f" $ARM $M0 -std=c99 $(only $f)
  done
fi
[ $have_avr = 1 ] && frames "AVR -Os, every family but the analysis" su-avr avr-gcc $AVR -std=gnu99 -DSTRATSAMP_NO_ANALYSIS

# ---- 4. bits on the targets ----------------------------------------------------------------
CM_DEFS="-DSTRATSAMP_NO_ANALYSIS -DFW_NS={64,1000} -DFW_MEM_NS={64,1024} -DFW_TIME_N=1024 -DFW_SPP=16u"
AVR_DEFS="-DSTRATSAMP_NO_ANALYSIS -DFW_NS={64} -DFW_MEM_NS={64} -DFW_BUF_N=64 -DFW_SPP=8u -DFW_HEAP_CAP=16384u"
host_ref() { # NAME defs...
  local name=$1; shift
  gcc -std=c99 -Wall -Wextra -pedantic -Werror -O2 -I. "$@" -o "$B/host-$name" tests/firmware.c -lm >"$B/host-$name.log" 2>&1 &&
    "$B/host-$name" >"$B/host-$name.out" 2>&1
}
# the firmware's lines: data (compared) and '#' measurements; simavr's own lines dropped
clean_avr() { sed -e 's/\x1b\[[0-9;]*m//g' -e 's/\.$//' "$1" | grep -E '^(# |[0-9a-f]{8}( |$)|float [0-9a-f]{8}$|sampler |[a-z0-9-]+ [0-9]+ [0-9a-f]{8} (count|error))'; }
targets=""
run_cm() { # NAME qemu-machine-args cpu-flags
  local name=$1 mach=$2 flags=$3 elf=$B/fw-$1.elf
  if ! $ARM $flags -std=c99 -Wall -Wextra -pedantic -Werror -Os -ffunction-sections -fdata-sections -I. $CM_DEFS \
       -nostartfiles --specs=nano.specs -T tests/firmware_cm.ld -Wl,--gc-sections tests/firmware.c -o "$elf" >"$B/fw-$name.log" 2>&1; then
    bad "$name: the firmware does not build"; show "$B/fw-$name.log"; return
  fi
  if arm-none-eabi-nm "$elf" | grep -qE ' (printf|iprintf|fiprintf|_printf_i|__assert_func|__sfvwrite_r)$'; then
    bad "$name: the firmware links stdio (printf or assert's output)"
  else ok "$name: the firmware (default assert, no NDEBUG) links no stdio: $(arm-none-eabi-size "$elf" | awk 'NR == 2 { print $1 " bytes of text" }')"; fi
  timeout "${EMB_TIMEOUT:-600}" qemu-system-arm $mach -nographic -semihosting-config enable=on,target=native \
    -icount shift=0 -kernel "$elf" >"$B/out-$name.raw" 2>&1
  echo "qemu exit status $?" >>"$B/out-$name.raw"
  grep -E '^(# |[0-9a-f]{8}( |$)|float |sampler |[a-z0-9-]+ [0-9]+ [0-9a-f]{8} (count|error))' "$B/out-$name.raw" >"$B/out-$name.txt"
  cp "$B/host-cm.out" "$B/ref-$name.txt"
  targets="$targets $name"
}
if [ $have_arm = 1 ] || [ $have_avr = 1 ]; then
  host_ref cm $CM_DEFS || { bad "the host build of tests/firmware.c fails"; show "$B/host-cm.log"; }
  host_ref avr $AVR_DEFS || { bad "the host build of tests/firmware.c (AVR counts) fails"; show "$B/host-avr.log"; }
fi
if [ $have_arm = 1 ]; then
  run_cm m0 "-M microbit -global nrf51-soc.sram-size=262144" "$M0"
  run_cm m4 "-M mps2-an386" "$M4"
fi
if [ $have_avr = 1 ]; then
  # the GNU dialect (avr-gcc's default) keeps the tables in flash (__flash)
  if avr-gcc $AVR -std=gnu99 -Wall -Wextra -Werror -Os -ffunction-sections -fdata-sections -Wl,--gc-sections -I. $AVR_DEFS \
       tests/firmware.c -o "$B/fw-avr.elf" >"$B/fw-avr.log" 2>&1; then
    timeout "${EMB_TIMEOUT:-600}" simavr -m atmega2560 -f 16000000 "$B/fw-avr.elf" >"$B/out-avr.raw" 2>&1
    clean_avr "$B/out-avr.raw" >"$B/out-avr.txt"
    cp "$B/host-avr.out" "$B/ref-avr.txt"
    targets="$targets avr"
  else bad "avr: the firmware does not build"; show "$B/fw-avr.log"; fi
fi

# per kind: the kind's own lines ("KIND N SEED ...", its data, "float", "sampler KIND ...")
split_kinds() { # FILE DIR
  mkdir -p "$2"
  awk -v d="$2" '
    /^#/ { next }
    /^sampler / { print >> (d "/" $2); next }
    $4 == "count" || $4 == "error" { k = $1 }
    { if (k != "") print >> (d "/" k) }' "$1"
}
kinds=$(awk '$1 != "#" && $1 != "sampler" && ($4 == "count" || $4 == "error") { if (!s[$1]++) printf "%s ", $1 }' "$B/host-cm.out" 2>/dev/null)
if [ -n "$targets" ]; then
  for t in $targets; do
    split_kinds "$B/ref-$t.txt" "$B/ref-$t.d"
    split_kinds "$B/out-$t.txt" "$B/out-$t.d"
  done
  printf '\n%-20s' "kind"; for t in $targets; do printf ' %-8s' $t; done; printf '\n'
  for k in $kinds; do
    printf '%-20s' $k
    for t in $targets; do
      if [ -s "$B/ref-$t.d/$k" ] && cmp -s "$B/ref-$t.d/$k" "$B/out-$t.d/$k" 2>/dev/null; then printf ' %-8s' same
      else printf ' %-8s' DIFF; status=1; fi
    done
    printf '\n'
  done
  for t in $targets; do
    if grep -q '^# end OK' "$B/out-$t.txt" && cmp -s <(grep -v '^#' "$B/ref-$t.txt") <(grep -v '^#' "$B/out-$t.txt"); then
      ok "$t: every line the host's ($(grep -vc '^#' "$B/out-$t.txt") lines: u32 output, float and sampler hashes)"
    else
      bad "$t: differs from the host or did not finish (logs in $B/out-$t.raw)"
      diff <(grep -v '^#' "$B/ref-$t.txt") <(grep -v '^#' "$B/out-$t.txt") | head -6 | sed 's/^/     | /'
      grep -E '^# (fault|end)' "$B/out-$t.txt" | sed 's/^/     | /'
    fi
  done
  echo "(each cell: the kind's lines on that target byte for byte the host's: u32 output of ss_generate_u32 at n = 64 and 1000 on Cortex-M, 64 on AVR, seeds 1 and 0xffffffff; a hash of the float output; the renderer sampler's hash)"
fi

# ---- 5. figures ----------------------------------------------------------------------------
mem() { # TARGET KIND N [sampler] -> "heap stack"
  if [ "${4:-}" = sampler ]; then
    awk -v k="$2" '$1 == "#" && $2 == "mem" && $3 == k && $5 == "sampler" { sub("heap=", "", $6); sub("stack=", "", $7); print $6 " " $7 }' "$B/out-$1.txt"
  else
    awk -v k="$2" -v n="$3" '$1 == "#" && $2 == "mem" && $3 == k && $4 == n && $5 != "sampler" { sub("heap=", "", $5); sub("stack=", "", $6); print $5 " " $6 }' "$B/out-$1.txt"
  fi
}
ipp() { # TARGET KIND -> instructions per point at n = 1024
  awk -v k="$2" '$2 == "calib" { sub("ticks=", "", $3); sub("insns=", "", $4); c = $4 / $3 }
                 $2 == "time" && $3 == k { sub("ticks=", "", $5); t = $5; n = $4 }
                 END { if (c && n) printf "%.0f", t * c / n }' "$B/out-$1.txt"
}
famof() { awk -v k="$1" '$1 == "#" && $2 == "family" && $3 == k { print tolower($4) }' "$B/host-cm.out"; }
if [ $have_arm = 1 ] && [ -s "$B/out-m0.txt" ]; then
  echo
  echo "figures: heap (bytes of STRATSAMP_MALLOC held at once) / stack (deepest write) of ss_generate_u32, instructions per point at n = 1024 (qemu icount)"
  printf '%-18s %-12s %-20s %-20s %-9s %-9s %-15s %s\n' kind family "M0 heap 64/1024" "M4 heap 64/1024" "M0 stack" "M4 stack" "instr/pt M0/M4" "AVR heap/stack at 64"
  for k in $kinds; do
    set -- $(mem m0 $k 64) $(mem m0 $k 1024); m0h64=${1:-?}; m0s=${2:-?}; m0h1k=${3:-?}
    set -- $(mem m4 $k 64) $(mem m4 $k 1024); m4h64=${1:-?}; m4s=${2:-?}; m4h1k=${3:-?}
    set -- $( [ -s "$B/out-avr.txt" ] && mem avr $k 64); av="${1:-?} / ${2:-?}"
    printf '%-18s %-12s %-20s %-20s %-9s %-9s %-15s %s\n' $k "$(famof $k)" "$m0h64 / $m0h1k" "$m4h64 / $m4h1k" "$m0s" "$m4s" "$(ipp m0 $k) / $(ipp m4 $k)" "$av"
  done
  if [ -s "$B/out-avr.txt" ]; then
    set -- $(awk '$2 == "static" { sub("data=", "", $3); sub("bss=", "", $4); print $3, $4 }' "$B/out-avr.txt")
    worst=$(awk '$1 == "#" && $2 == "mem" && $5 != "sampler" { sub("heap=", "", $5); sub("stack=", "", $6); if ($5 + $6 > w) { w = $5 + $6; k = $3 } } END { print w " (" k ")" }' "$B/out-avr.txt")
    echo "AVR: the firmware's own data ${1:-?} + bss ${2:-?} bytes; the largest heap + stack of a kind at n = 64: $worst of the 8192 bytes"
  fi
  # .text per family at -Os (tests/size.sh's measure: each family alone minus the core)
  for c in m0 m4; do
    fl=$([ $c = m0 ] && echo "$M0" || echo "$M4")
    SIZE_FLAGS="$fl" SIZE_OUT="$B/size-$c.txt" bash tests/size.sh $ARM >"$B/size-$c.log" 2>&1 || { bad "tests/size.sh for $c fails"; show "$B/size-$c.log"; }
  done
  # the Sobol-only build (every family but QMC and the sampler opted out): at most 4 KB on M0
  q0=$(awk '$2 == "qmc" { print $3 }' "$B/size-m0.txt" 2>/dev/null)
  if [ -n "$q0" ] && [ "$q0" -le 4096 ]; then ok "the Sobol-only build (qmc only, no sampler) is $q0 bytes of .text on Cortex-M0 -Os (limit 4096)"
  else bad "the Sobol-only build is ${q0:-?} bytes of .text on Cortex-M0 -Os (limit 4096)"; fi
  printf '\n%-14s %-16s %-16s\n' family ".text M0" ".text M4"
  for f in core stratified progressive qmc bluenoise analysis all; do
    a=$(awk -v f=$f '$2 == f { print $3 }' "$B/size-m0.txt" 2>/dev/null); c0=$(awk '$2 == "core" { print $3 }' "$B/size-m0.txt" 2>/dev/null)
    b=$(awk -v f=$f '$2 == f { print $3 }' "$B/size-m4.txt" 2>/dev/null); c4=$(awk '$2 == "core" { print $3 }' "$B/size-m4.txt" 2>/dev/null)
    if [ $f = core ] || [ $f = all ]; then printf '%-14s %-16s %-16s\n' $f "${a:-?}" "${b:-?}"
    else printf '%-14s %-16s %-16s\n' $f "+$(( ${a:-0} - ${c0:-0} ))" "+$(( ${b:-0} - ${c4:-0} ))"; fi
  done
fi
# ---- the README's tables (EMBEDDED_FIGURES=1 prints them; EMBEDDED_FIGURES_FILE=FILE also
#      writes them to FILE with a header: the command and the toolchains) -------------------
tables() {
  local c0 c4 f a b k h64 h1k s0 s4 sa
  c0=$(awk '$2 == "core" { print $3 }' "$B/size-m0.txt"); c4=$(awk '$2 == "core" { print $3 }' "$B/size-m4.txt")
  echo "| family | .text M0 | .text M4 |"
  echo "|---|---:|---:|"
  echo "| core (hash, conversions, random, ss_generate, padding, warps; no renderer sampler) | $c0 | $c4 |"
  for f in stratified progressive qmc bluenoise analysis; do
    a=$(awk -v f=$f '$2 == f { print $3 }' "$B/size-m0.txt"); b=$(awk -v f=$f '$2 == f { print $3 }' "$B/size-m4.txt")
    echo "| $f | +$((a - c0)) | +$((b - c4)) |"
  done
  echo "| all | $(awk '$2 == "all" { print $3 }' "$B/size-m0.txt") | $(awk '$2 == "all" { print $3 }' "$B/size-m4.txt") |"
  echo
  echo "The core and the Sobol-only build (every family but QMC, and the sampler, opted out) by"
  echo "part of the header (the >>anchor a function is defined in; inlined helpers count where"
  echo "they went):"
  echo
  echo "| part | core M0 | core M4 | Sobol-only M0 | Sobol-only M4 |"
  echo "|---|---:|---:|---:|---:|"
  for f in $(awk '$2 ~ /^part:/ { sub("part:", "", $2); print $2 }' "$B/size-m0.txt"); do
    echo "| $f | $(awk -v p=part:$f '$2 == p { print $3 }' "$B/size-m0.txt") | $(awk -v p=part:$f '$2 == p { print $3 }' "$B/size-m4.txt") | $(awk -v p=part:$f '$2 == p { print $4 }' "$B/size-m0.txt") | $(awk -v p=part:$f '$2 == p { print $4 }' "$B/size-m4.txt") |"
  done
  echo "| total | $c0 | $c4 | $(awk '$2 == "qmc" { print $3 }' "$B/size-m0.txt") | $(awk '$2 == "qmc" { print $3 }' "$B/size-m4.txt") |"
  echo
  echo "| kind | family | heap n = 64 | heap n = 1024 | stack M0 / M4 / AVR | instructions per point M0 / M4 |"
  echo "|---|---|---:|---:|---:|---:|"
  for k in $kinds; do
    set -- $(mem m0 $k 64) $(mem m0 $k 1024); h64=${1:-?}; s0=${2:-?}; h1k=${3:-?}
    set -- $(mem m4 $k 64); s4=${2:-?}
    set -- $( [ -s "$B/out-avr.txt" ] && mem avr $k 64); sa=${2:-?}
    echo "| $k | $(famof $k) | $h64 | $h1k | $s0 / $s4 / $sa | $(ipp m0 $k) / $(ipp m4 $k) |"
  done
  if [ -s "$B/out-avr.txt" ]; then
    set -- $(awk '$2 == "static" { sub("data=", "", $3); sub("bss=", "", $4); print $3, $4 }' "$B/out-avr.txt")
    echo
    echo "EMBEDDED_AVR_STATIC: $((${1:-0} + ${2:-0})) (data ${1:-?} + bss ${2:-?})"
    echo "EMBEDDED_AVR_WORST: $(awk '$1 == "#" && $2 == "mem" && $5 != "sampler" { sub("heap=", "", $5); sub("stack=", "", $6); if ($5 + $6 > w) { w = $5 + $6; k = $3; h = $5; s = $6 } } END { print k ", heap " h " + stack " s " = " w " bytes at n = 64" }' "$B/out-avr.txt")"
  fi
}
if [ "${EMBEDDED_FIGURES:-0}" = 1 ] || [ -n "${EMBEDDED_FIGURES_FILE:-}" ]; then
  if [ -s "$B/out-m0.txt" ] && [ -s "$B/size-m0.txt" ]; then
    [ "${EMBEDDED_FIGURES:-0}" = 1 ] && { echo; tables; }
    if [ -n "${EMBEDDED_FIGURES_FILE:-}" ]; then
      {
        echo "<!-- generated by: EMBEDDED_FIGURES_FILE=${EMBEDDED_FIGURES_FILE} bash tests/embedded.sh"
        echo "     (commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')$(git diff --quiet HEAD -- stratsamp.h tests 2>/dev/null || echo ', with local changes'))"
        echo "     $($ARM --version | head -1); $(avr-gcc --version | head -1); newlib-nano;"
        echo "     $(qemu-system-arm --version | head -1); simavr $(dpkg-query -W -f='${Version}' simavr 2>/dev/null || echo '?') -->"
        echo
        echo "# Embedded figures"
        echo
        echo "Cortex-M0 (qemu-system-arm -M microbit), Cortex-M4 (-M mps2-an386, hard float), -Os, newlib-nano;"
        echo "ATmega2560 (simavr, avr-gcc -Os -std=gnu99). Bytes; heap: the most bytes held from"
        echo "STRATSAMP_MALLOC at once by ss_generate_u32; stack: its deepest write (a painted stack);"
        echo "instructions per point: ss_generate_u32 at n = 1024 with qemu -icount shift=0. The"
        echo ".text rows: tests/size.sh (each family alone minus the core)."
        echo
        tables
      } >"$EMBEDDED_FIGURES_FILE" && ok "figures written to $EMBEDDED_FIGURES_FILE"
    fi
  else bad "no figures: the Cortex-M0 run or the size measurement is missing"; fi
fi
[ $status = 0 ] && echo "embedded: all identical" || echo "embedded: DIFFERENCES OR FAILURES (see above, logs in $B)"
exit $status
