#!/usr/bin/env bash
# tests/test_pathtrace.sh - the path tracer example: command line, determinism, convergence
# against the reference, the samplers' ranking at 16 spp, adaptive against uniform sampling.
# Prints "#result P F". BUILD names the build directory (default build); the binary is
# $BUILD/pathtrace (PATHTRACE overrides); the samplers are those `$BUILD/ssgen --list` names
# (SSGEN overrides). Renders into a fresh temporary directory, so no
# cached reference is reused: about 10 s on one core.
set -u
build=${BUILD:-build}
pt=${PATHTRACE:-$build/pathtrace}
pass=0; fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL pathtrace: $*"; }
check() { # condition-status message
  if [ "$1" -eq 0 ]; then ok; else bad "$2"; fi
}
if [ ! -x "$pt" ]; then
  bad "$pt not built"
  echo "#result $pass $fail"; exit 1
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# --- bad arguments: exit 2, exactly one line on stderr, nothing on stdout -------------------
bad_args() {
  local rc lines
  "$pt" "$@" >"$dir/out" 2>"$dir/err"; rc=$?
  lines=$(wc -l <"$dir/err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && [ ! -s "$dir/out" ]; then ok
  else bad "'$*': exit $rc, $lines stderr lines (want 2, 1)"; fi
}
bad_args --sampler nosuch
bad_args --sampler
bad_args --spp 0
bad_args --spp 12x
bad_args --spp -3
bad_args --size 0
bad_args --size 99999
bad_args --seed 4294967296
bad_args --frobnicate
bad_args --out
bad_args --compare --compare-adaptive
bad_args --compare --size 8
bad_args --bounces 0
bad_args --bounces 9
bad_args --sampler sobol+xy
bad_args --sampler jittered+bn
bad_args --frame-times
bad_args --frame-times "$dir/f.csv" --sampler sobol
bad_args --frame-times "$dir/f.csv" --compare

# --- a sampler name with +bn (ss_sampler_parse): blue noise at an spp not a power of two ---
"$pt" --sampler sobol+bn --size 16 --spp 3 --out "$dir/bn.png" --quiet; rc=$?
check $rc "--sampler sobol+bn --spp 3: exit $rc"

# --- a plain render: a PNG of the asked size --------------------------------------------
"$pt" --size 24 --spp 2 --out "$dir/a.png" --quiet; rc=$?
check $rc "plain render exit $rc"
sig=$(od -An -tx1 -N8 "$dir/a.png" 2>/dev/null | tr -d ' \n')
[ "$sig" = "89504e470d0a1a0a" ]; check $? "a.png is not a PNG ($sig)"
wh=$(od -An -tu1 -j16 -N8 "$dir/a.png" 2>/dev/null | tr -s ' ' | sed 's/^ //')
[ "$wh" = "0 0 0 24 0 0 0 24" ]; check $? "a.png is not 24 x 24 ($wh)"

# --- the progress bar only on a terminal: a log gets no bar frames ---------------------------
"$pt" --size 24 --spp 2 --out "$dir/b.png" 2>"$dir/bar.err"; rc=$?
[ $rc -eq 0 ] && ! grep -q $'\r' "$dir/bar.err" && ! grep -q '\[[#.]*\]' "$dir/bar.err"
check $? "stderr to a file holds progress bar frames ($(tr -cd '\r' <"$dir/bar.err" | wc -c) carriage returns)"
if command -v script >/dev/null 2>&1; then
  # stdin from /dev/null: with a closed stdin script(1) ends before the program writes
  script -qec "$(printf '%q ' "$pt" --size 24 --spp 2 --out "$dir/b.png")" /dev/null </dev/null >"$dir/tty.out" 2>&1
  grep -q '\[#\{30\}\] 100%' "$dir/tty.out"
  check $? "on a terminal (script) the progress bar is missing"
else
  echo "SKIP pathtrace: no script(1): the progress bar on a terminal is not checked"
fi

# --- determinism: the same seed gives the same picture, another seed another ----------------
kinds=""
all_kinds=$("${SSGEN:-$build/ssgen}" --list 2>/dev/null) # every sampler of the library
[ -n "$all_kinds" ]; check $? "${SSGEN:-$build/ssgen} --list names no sampler"
for k in $all_kinds; do
  if "$pt" --sampler "$k" --size 16 --spp 4 --seed 7 --out "$dir/d1.png" --quiet 2>/dev/null
  then
    kinds="$kinds $k"
    "$pt" --sampler "$k" --size 16 --spp 4 --seed 7 --out "$dir/d2.png" --quiet
    cmp -s "$dir/d1.png" "$dir/d2.png"; check $? "$k: two renders with seed 7 differ"
    "$pt" --sampler "$k" --size 16 --spp 4 --seed 8 --out "$dir/d3.png" --quiet
    ! cmp -s "$dir/d1.png" "$dir/d3.png"; check $? "$k: seeds 7 and 8 give the same picture"
  else
    echo "SKIP pathtrace: sampler $k not compiled in"
  fi
done
echo "pathtrace: samplers available:$kinds"
case " $kinds " in
  *" jittered "*) bad_args --compare-adaptive --size 16 --sampler jittered;; # not progressive
esac

# --- the picture does not depend on the optimisation level: -O0 and -O2 builds agree --------
cc=${CC:-cc}
if command -v "$cc" >/dev/null 2>&1 && [ -f examples/pathtrace.c ]; then
  k=random
  case " $kinds " in *" sobol "*) k=sobol;; esac
  for o in O0 O2; do
    "$cc" -std=c99 -I. -isystem /usr/include/stb -$o -o "$dir/pt$o" examples/pathtrace.c -lm
    check $? "cannot build pathtrace at -$o with $cc"
    "$dir/pt$o" --sampler $k --size 20 --spp 4 --out "$dir/o$o.png" --quiet
  done
  cmp -s "$dir/oO0.png" "$dir/oO2.png"; check $? "-O0 and -O2 renders differ"
else
  echo "SKIP pathtrace: no compiler ($cc) or no source: the -O0 / -O2 check skipped"
fi

# --- convergence: PSNR against the reference rises with spp ---------------------------------
size=64
prev=""
for spp in 4 16 64; do
  line=$("$pt" --compare --sampler random --size $size --spp $spp --render-dir "$dir" --quiet)
  p=$(printf '%s\n' "$line" | sed -n 's/^random psnr=\([0-9.]*\) .*/\1/p')
  if [ -z "$p" ]; then bad "no psnr in '$line'"; continue; fi
  echo "pathtrace: random $spp spp psnr=$p"
  if [ -n "$prev" ]; then
    awk -v a="$prev" -v b="$p" 'BEGIN { exit !(b >= a + 3.0) }'
    check $? "random psnr at $spp spp ($p) not 3 dB above the previous ($prev)"
  fi
  prev=$p
done

# --- every sampler at 16 spp (seed 1; the ranked ones with seed 2 as well) -------------------
"$pt" --compare --size $size --spp 16 --seed 1 --render-dir "$dir" --quiet >"$dir/cmp1.txt"
check $? "--compare failed"
: >"$dir/cmp2.txt"
for k in random jittered sobol pmj02; do
  case " $kinds " in *" $k "*) ;; *) continue;; esac
  "$pt" --compare --sampler $k --size $size --spp 16 --seed 2 --render-dir "$dir" --quiet \
    >>"$dir/cmp2.txt"
  check $? "--compare --sampler $k --seed 2 failed"
done
for k in $kinds; do
  grep -Eq "^$k psnr=[0-9]+\.[0-9]{2} ssim=0\.[0-9]{4} rmse=[0-9.]+ time=[0-9.]+s$" \
    "$dir/cmp1.txt"
  check $? "no well-formed line for $k in --compare"
  [ -s "$dir/$k.png" ]; check $? "$k.png not written"
done
[ -s "$dir/compare.png" ] && [ -s "$dir/compare_crops.png" ] && [ -s "$dir/reference.png" ]
check $? "compare.png / compare_crops.png / reference.png not written"
# mean PSNR of a sampler over the two seeds
mp() {
  cat "$dir/cmp1.txt" "$dir/cmp2.txt" |
    awk -v k="$1" '$1 == k { sub("psnr=", "", $2); s += $2; n++ }
                   END { if (n == 2) printf "%.2f", s / 2 }'
}
pr=$(mp random)
echo "pathtrace: 16 spp psnr, seed 1:"
sed 's/^/  /' "$dir/cmp1.txt"
echo "pathtrace: 16 spp mean psnr over seeds 1, 2:"
for k in random jittered sobol pmj02; do echo "  $k $(mp $k)"; done
ranked() { # kind margin_dB
  local p
  p=$(mp "$1")
  if [ -z "$p" ]; then echo "SKIP pathtrace: $1 not available, its 16 spp check skipped"; return; fi
  awk -v a="$pr" -v b="$p" -v m="$2" 'BEGIN { exit !(b >= a + m) }'
  check $? "$1 psnr $p not $2 dB above random's $pr at 16 spp"
}
ranked pmj02 1.0
ranked sobol 1.0
ranked jittered 0.0001

# --- direct lighting only (--bounces 1): the pixel and light dimensions alone, where
#     stratification shows most: sobol 3 dB above random -----------------------------------------
case " $kinds " in
  *" sobol "*)
    pb() { "$pt" --compare --bounces 1 --sampler $1 --size $size --spp 16 --render-dir "$dir" \
             --quiet | sed -n 's/^[a-z0-9]* psnr=\([0-9.]*\) .*/\1/p'; }
    r1=$(pb random); s1=$(pb sobol)
    echo "pathtrace: --bounces 1, 16 spp: random psnr=$r1 sobol psnr=$s1"
    awk -v a="$r1" -v b="$s1" 'BEGIN { exit !(a != "" && b >= a + 3.0) }'
    check $? "--bounces 1: sobol psnr $s1 not 3 dB above random's $r1";;
  *) echo "SKIP pathtrace: sobol not available, the --bounces 1 check skipped";;
esac

# --- adaptive: no more samples than uniform, PSNR at least as high ---------------------------
out=$("$pt" --compare-adaptive --size $size --spp 16 --render-dir "$dir" --quiet)
echo "$out" | sed 's/^/pathtrace: /'
us=$(printf '%s\n' "$out" | sed -n 's/^uniform samples=\([0-9]*\) psnr=\([0-9.]*\)$/\1/p')
up=$(printf '%s\n' "$out" | sed -n 's/^uniform samples=\([0-9]*\) psnr=\([0-9.]*\)$/\2/p')
as=$(printf '%s\n' "$out" | sed -n 's/^adaptive samples=\([0-9]*\) psnr=\([0-9.]*\)$/\1/p')
ap=$(printf '%s\n' "$out" | sed -n 's/^adaptive samples=\([0-9]*\) psnr=\([0-9.]*\)$/\2/p')
if [ -z "$us" ] || [ -z "$as" ]; then
  bad "--compare-adaptive output malformed: $out"
else
  want=$((size * size * 16))
  [ "$us" -eq "$want" ]; check $? "uniform took $us samples, not $want"
  [ "$as" -le "$us" ]; check $? "adaptive took $as samples, more than uniform's $us"
  awk -v a="$up" -v b="$ap" 'BEGIN { exit !(b >= a) }'
  check $? "adaptive psnr $ap below uniform's $up"
fi

# --- --frame-times: one row per sampler of the library, random's ratio 1, every time positive --
"$pt" --frame-times "$dir/frames.csv" --size 8 --spp 2 >"$dir/ft.out"; rc=$?
check $rc "--frame-times exit $rc"
got=$(tail -n +2 "$dir/frames.csv" 2>/dev/null | cut -d, -f1 | tr '\n' ' ' | sed 's/ $//')
want=$(printf '%s ' $all_kinds | sed 's/ $//')
[ "$got" = "$want" ]; check $? "--frame-times rows '$got', not the samplers '$want'"
awk -F, 'NR > 1 { if (!($4 > 0) || !($5 > 0)) bad = 1; if ($1 == "random" && $5 != 1) bad = 1 }
         END { exit bad }' "$dir/frames.csv"
check $? "--frame-times: a time or ratio not positive, or random's ratio not 1: $(cat "$dir/frames.csv")"
[ "$(grep -c '^frame ' "$dir/ft.out")" -eq "$(printf '%s\n' $all_kinds | wc -l)" ]
check $? "--frame-times prints one line per sampler"

echo "#result $pass $fail"
[ "$fail" -eq 0 ]
