#!/usr/bin/env bash
# tests/test_ssgen.sh - ssgen's command line as a hostile user tries it:
#   - bad input (signs, whitespace, octal, overflow, missing values, unknown words): exit 2,
#     one line on stderr, nothing on stdout; N and S decimal or explicit 0x;
#   - no arguments: one usage line naming the samplers; --help (stdout, exit 0) and --list
#     (one name a line) give the library's names: a build without the QMC family lists none
#     of its samplers;
#   - write errors (a full disk, a closed stdout): exit 1 and one "write error" line; a closed
#     pipe stays quiet, with SIGPIPE ignored too;
#   - out of memory (under ulimit -v): exit 1, the message names N;
#   - txt prints each float so that a double parser reads back the float's exact value: the
#     same numbers as --format bin, and Hammersley's x stays one point per 1/n column;
#   - x87 (i686-linux-gnu-gcc, run by qemu-i386, when both are there): the same point bits,
#     min_distance and rho; the squared discrepancies within 2e-15 (the manual: 6e-16 measured).
# Prints "#result P F". BUILD names the build directory (default build).
set -u
build=${BUILD:-build}
ssgen=$build/ssgen
PY=/usr/bin/python3
pass=0; fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL ssgen: $*"; }
check() { if [ "$1" -eq 0 ]; then ok; else bad "$2"; fi; }
if [ ! -x "$ssgen" ]; then
  bad "$ssgen is not built"; echo "#result $pass $fail"; exit 1
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

# the x87 build compiles while the other checks run
x87=$T/ssgen-x87; x87_pid=""
if command -v i686-linux-gnu-gcc >/dev/null 2>&1 && command -v qemu-i386 >/dev/null 2>&1; then
  i686-linux-gnu-gcc -std=c99 -O2 -mfpmath=387 -I. -static -o "$x87" examples/ssgen.c -lm >"$T/x87.log" 2>&1 &
  x87_pid=$!
fi

# ---- the samplers of this build ------------------------------------------------------------
"$ssgen" --list >"$T/list" 2>"$T/err"; rc=$?
kinds=$(tr '\n' ' ' <"$T/list")
[ $rc -eq 0 ] && [ ! -s "$T/err" ] && grep -qx random "$T/list"
check $? "--list: exit $rc, stderr '$(cat "$T/err")', names '$kinds'"
[ "$(sort "$T/list" | uniq -d)" = "" ] && ! grep -qv '^[a-z0-9-]*$' "$T/list"
check $? "--list: one distinct name a line ('$kinds')"
for k in $kinds; do
  "$ssgen" $k 1 >/dev/null 2>"$T/err"; rc=$?
  check $rc "$k (from --list) is not accepted: exit $rc, $(cat "$T/err")"
done
echo "ssgen: samplers: $kinds"

# ---- bad input: exit 2, one line on stderr, nothing on stdout --------------------------------
refuse() { # args...
  local rc lines
  "$ssgen" "$@" >"$T/out" 2>"$T/err"; rc=$?
  lines=$(wc -l <"$T/err")
  if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ ! -s "$T/out" ]; then ok
  else bad "$(printf '%q ' "$@"): exit $rc, $lines stderr lines, $(wc -c <"$T/out") bytes on stdout (want 2, 1, 0)"; fi
}
refuse
refuse sobol
refuse nosuch 5
refuse sobol 0
refuse sobol 0x0
refuse sobol $'\t5'
refuse sobol $'\n5'
refuse sobol ' 5'
refuse sobol '5 '
refuse sobol +5
refuse sobol -5
refuse sobol $'\t-18446744073709551615'
refuse sobol -18446744073709551615
refuse sobol 4294967296
refuse sobol 0x100000000
refuse sobol 18446744073709551617
refuse sobol 0x
refuse sobol 0x1g
refuse sobol 1e3
refuse sobol 5.0
refuse sobol ''
refuse sobol 0o7
refuse sobol 5 --seed
refuse sobol 5 --seed -1
refuse sobol 5 --seed +3
refuse sobol 5 --seed ' 3'
refuse sobol 5 --seed $'\t3'
refuse sobol 5 --seed 4294967296
refuse sobol 5 --seed 0x
refuse sobol 5 --format
refuse sobol 5 --format xml
refuse sobol 5 6
refuse sobol 5 --bogus
refuse random 10 --stats --format xml
refuse sobol 2147483648
# an option given twice is bad input, whichever the option
refuse sobol 5 --seed 1 --seed 2
refuse sobol 5 --seed 1 --seed 1
refuse sobol 5 --format bin --format txt
refuse sobol 5 --stats --stats
refuse sobol 5 --gl --gl
# the limit message names this build's cap as a number
"$ssgen" sobol 2147483648 2>&1 >/dev/null | grep -q 'at most 2147483647'
check $? "sobol 2147483648: the message does not name the cap 2147483647: $("$ssgen" sobol 2147483648 2>&1)"

# ---- numbers: decimal or 0x, a leading zero is not octal --------------------------------------
cnt() { "$ssgen" "$@" 2>/dev/null | wc -l; }
[ "$(cnt sobol 010)" -eq 10 ]; check $? "sobol 010 gives $(cnt sobol 010) points, not 10"
[ "$(cnt sobol 08)" -eq 8 ]; check $? "sobol 08 gives $(cnt sobol 08) points, not 8"
[ "$(cnt sobol 0x10)" -eq 16 ] && [ "$(cnt sobol 0X10)" -eq 16 ]
check $? "sobol 0x10 / 0X10 do not give 16 points"
cmp -s <("$ssgen" pj 50 --seed 0xFFFFFFFF) <("$ssgen" pj 50 --seed 4294967295)
check $? "--seed 0xFFFFFFFF and 4294967295 differ"
cmp -s <("$ssgen" pj 50 --seed 017) <("$ssgen" pj 50 --seed 17)
check $? "--seed 017 is not 17"

# ---- usage, --help, --list -------------------------------------------------------------------
"$ssgen" >"$T/out" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && [ ! -s "$T/out" ]
check $? "no arguments: exit $rc, $(wc -l <"$T/err") lines on stderr (want 2 and one line)"
"$ssgen" --help >"$T/help" 2>"$T/err"; rc=$?
[ $rc -eq 0 ] && [ -s "$T/help" ] && [ ! -s "$T/err" ]
check $? "--help: exit $rc, stderr '$(cat "$T/err")'"
"$ssgen" 2>"$T/usage"
for k in $kinds; do
  grep -qw -- "$k" "$T/usage"; check $? "the usage line does not name $k"
  grep -qw -- "$k" "$T/help"; check $? "--help does not name $k"
done
# the names come from the library: a build without the QMC family does not offer them
if make --no-print-directory GL=0 BUILD="$T/noqmc" CFLAGS="-O0 -DSTRATSAMP_NO_QMC" ssgen >"$T/noqmc.log" 2>&1; then
  nq=$T/noqmc/ssgen
  ! "$nq" --list | grep -Eqx 'halton|hammersley|sobol' && "$nq" --list | grep -qx random
  check $? "STRATSAMP_NO_QMC build lists: $("$nq" --list | tr '\n' ' ')"
  ! "$nq" 2>&1 | grep -Eqw 'halton|hammersley|sobol' && ! "$nq" --help | grep -Eqw 'halton|hammersley|sobol'
  check $? "STRATSAMP_NO_QMC build: usage / --help still name the QMC samplers"
  [ "$("$nq" --list | wc -l)" -eq $(( $(wc -l <"$T/list") - 3 )) ]
  check $? "STRATSAMP_NO_QMC build lists $("$nq" --list | wc -l) samplers, the full one $(wc -l <"$T/list")"
else
  bad "cannot build ssgen with -DSTRATSAMP_NO_QMC"; sed 's/^/  | /' "$T/noqmc.log" | head
fi

# ---- write errors ----------------------------------------------------------------------------
write_err() { # description, then the command's args; stdout is /dev/full
  local what=$1 rc; shift
  "$ssgen" "$@" >/dev/full 2>"$T/err"; rc=$?
  [ $rc -eq 1 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && grep -q 'write error' "$T/err"
  check $? "$what > /dev/full: exit $rc, stderr '$(cat "$T/err")' (want 1 and 'write error')"
}
if [ -w /dev/full ]; then
  write_err "sobol 1000000" sobol 1000000
  write_err "sobol 10 (a few bytes)" sobol 10
  write_err "sobol 1000 --format bin" sobol 1000 --format bin
  write_err "random 50 --stats" random 50 --stats
  write_err "--list" --list
  write_err "--help" --help
else
  echo "SKIP ssgen: no /dev/full"
fi
"$ssgen" sobol 1000 --format bin >&- 2>"$T/err"; rc=$?
[ $rc -eq 1 ] && [ "$(wc -l <"$T/err")" -eq 1 ] && grep -q 'write error' "$T/err"
check $? "sobol 1000 --format bin with stdout closed: exit $rc, stderr '$(cat "$T/err")'"
"$ssgen" sobol 5 >&- 2>"$T/err"; rc=$?
[ $rc -eq 1 ] && grep -q 'write error' "$T/err"
check $? "sobol 5 with stdout closed: exit $rc, stderr '$(cat "$T/err")'"
# a reader that goes away: no message, with SIGPIPE's default action and with it ignored
"$ssgen" sobol 1000000 2>"$T/err" | head -c 10 >/dev/null
[ ! -s "$T/err" ]; check $? "| head: stderr '$(cat "$T/err")'"
(trap '' PIPE; "$ssgen" sobol 1000000 2>"$T/err" | head -c 10 >/dev/null)
[ ! -s "$T/err" ]; check $? "| head with SIGPIPE ignored: stderr '$(cat "$T/err")'"

# ---- out of memory ---------------------------------------------------------------------------
# 1.5 GB of address space: enough to start, too little for 2^31 - 1 points (16 GB)
if (ulimit -v 1500000 && "$ssgen" random 1 >/dev/null 2>&1); then
  (ulimit -v 1500000; exec "$ssgen" --seed 7 sobol 2147483647) >"$T/out" 2>"$T/err"; rc=$?
  [ $rc -eq 1 ] && [ ! -s "$T/out" ] && [ "$(wc -l <"$T/err")" -eq 1 ] &&
    grep -q 'out of memory for 2147483647 points' "$T/err"
  check $? "--seed 7 sobol 2147483647 under ulimit -v: exit $rc, stderr '$(cat "$T/err")'"
else
  echo "SKIP ssgen: ssgen does not start under ulimit -v 1500000 (a sanitizer build?)"
fi

# ---- a kind's limit comes before the allocation --------------------------------------------
# N past a kind's own limit (ss_kind_max_n: Poisson and Bridson 2^27, dartstrat 2^26) is bad
# input whatever the memory: the same exit 2 and line under 4 GB and 1.5 GB of address space
# as with none; N within it but too large for the memory is exit 1
if (ulimit -v 1500000 && "$ssgen" random 1 >/dev/null 2>&1); then
  limited=0
  for k in $kinds; do
    (ulimit -v 4000000; exec "$ssgen" "$k" 2147483647) >"$T/o4" 2>"$T/e4"; r4=$?
    (ulimit -v 1500000; exec "$ssgen" "$k" 2147483647) >"$T/o1" 2>"$T/e1"; r1=$?
    if [ $r4 -eq 2 ]; then
      limited=$((limited + 1))
      [ $r1 -eq 2 ] && cmp -s "$T/e4" "$T/e1" && [ ! -s "$T/o4" ] && [ ! -s "$T/o1" ] &&
        grep -q "beyond the limit of $k (at most [0-9]*)" "$T/e4" && [ "$(wc -l <"$T/e4")" -eq 1 ]
      check $? "$k 2147483647: exit $r4 / $r1 under 4 GB / 1.5 GB, stderr '$(cat "$T/e4")' / '$(cat "$T/e1")'"
    else
      [ $r4 -eq 1 ] && [ $r1 -eq 1 ] && grep -q 'out of memory for 2147483647 points' "$T/e4"
      check $? "$k 2147483647 under 4 GB: exit $r4 / $r1, stderr '$(cat "$T/e4")' (want 1, out of memory)"
    fi
  done
  [ $limited -ge 3 ]; check $? "only $limited kinds refuse 2147483647 by their own limit (Poisson, Bridson, dartstrat)"
  for a in "poisson 134217729" "bridson 134217729" "dartstrat 67108865"; do
    (ulimit -v 1500000; exec "$ssgen" $a) >"$T/o1" 2>"$T/e1"; rc=$?
    [ $rc -eq 2 ] && grep -q "beyond the limit of ${a% *} (at most $(( ${a#* } - 1 )))" "$T/e1"
    check $? "$a (one past the limit) under 1.5 GB: exit $rc, stderr '$(cat "$T/e1")'"
  done
else
  echo "SKIP ssgen: ssgen does not start under ulimit -v 1500000 (a sanitizer build?)"
fi

# ---- txt: a double parser reads each float's exact value ---------------------------------------
"$ssgen" hammersley 4096 --seed 3 >"$T/h.txt"
# every value is k / 2^24 exactly, and x is one point per 1/4096 column
awk '{ for (c = 1; c <= 2; ++c) { v = $c * 16777216; if (v != int(v)) bad++ }
       col = int($1 * 4096); if (seen[col]++) dup++ }
     END { exit (bad || dup || NR != 4096) }' "$T/h.txt"
check $? "hammersley 4096 --seed 3: the txt values read as doubles are not k/2^24, or x leaves a column twice"
if [ -x "$PY" ]; then
  for k in $kinds; do
    "$ssgen" $k 3000 --seed 11 >"$T/t.txt" && "$ssgen" $k 3000 --seed 11 --format bin >"$T/t.bin"
    "$PY" - "$T/t.txt" "$T/t.bin" <<'EOF'
import struct, sys
txt = [float(v) for v in open(sys.argv[1]).read().split()]
raw = open(sys.argv[2], "rb").read()
b = list(struct.unpack("<%df" % (len(raw) // 4), raw))
sys.exit(0 if txt == b and len(b) > 0 else 1)
EOF
    check $? "$k 3000: txt read as doubles is not exactly the bin floats"
  done
else
  echo "SKIP ssgen: no $PY, the txt/bin comparison skipped"
fi

# ---- x87 (32-bit x86 without SSE): the same points; the statistics to rounding ---------------
if [ -n "$x87_pid" ]; then
  if wait $x87_pid; then
    for k in $kinds; do
      for n in 257 3000; do
        cmp -s <(qemu-i386 "$x87" $k $n --seed 5 --format bin) <("$ssgen" $k $n --seed 5 --format bin)
        check $? "x87: $k $n --seed 5 --format bin differs from this build"
      done
      qemu-i386 "$x87" $k 3000 --seed 5 --stats >"$T/s87" && "$ssgen" $k 3000 --seed 5 --stats >"$T/s64"
      paste -d= "$T/s87" "$T/s64" | awk -F= '
        $1 == "n" || $1 == "min_distance" || $1 == "rho" { if ($2 != $4) { print "  " $0; bad++ } next }
        { a = $2; b = $4; if ($1 == "l2star") { a *= a; b *= b }   # compare D*^2
          d = a - b; if (d < 0) d = -d; if (d > 2e-15) { print "  " $0; bad++ } }
        END { exit bad > 0 }'
      check $? "x87: $k 3000 --stats beyond the documented rounding"
    done
  else
    bad "i686-linux-gnu-gcc cannot build ssgen"; sed 's/^/  | /' "$T/x87.log" | head
  fi
else
  echo "SKIP ssgen: no i686-linux-gnu-gcc or qemu-i386: the x87 check skipped"
fi

echo "#result $pass $fail"
[ "$fail" -eq 0 ]
