#!/usr/bin/env bash
# tests/test_prototyping.sh - ssgen as a prototyping tool (issue 27): formats, sets, analyse,
# spectrum, pictures and converge, for every sampler `ssgen --list` names:
#   1. formats: f64 is exactly u32 / 2^32, bin and txt the floats (the top 24 bits of each
#      word); --sets M is the M seeds' outputs one after another (txt: a "# set K seed S n C"
#      line before each set, C the set's count); poisson and bridson refuse binary --sets;
#   2. `ssgen K N --format F | ssgen analyse - --format F` prints byte for byte what
#      `ssgen K N --format F --stats` prints, in all four formats, from a file as from stdin,
#      with --sets (set=K blocks, each the single run of seed S+K), --set-size and
#      --spectrum; f64/u32 analyse doubles and txt/bin floats, which differ;
#   3. txt variants (commas, tabs, CR LF, comments, blank lines) read as the plain file; bad
#      files (one number, three, words, NaN, inf, 1, -0.1, no points, truncated bin/f64,
#      NaN and 1.0 in binary, a text file of binary bytes, a missing file, a directory,
#      --set-size not dividing the points) and bad or duplicated options of every command:
#      exit 2, one line on stderr, nothing on stdout;
#   4. --spectrum: R rows (default 4 sqrt(n)), white noise near power 1, a blue-noise kind's
#      low frequencies near 0; --png: a PNG whose pixels hold every point of the set (decoded
#      here), the periodogram's centre black, pmj02bn and dartstrat-jittered different; an
#      unwritable path: exit 1; analyse draws the same points panel;
#   5. converge: the CSV's RMSE equals the one computed here from the same f64 sets; a points
#      file of those sets gives the kind's figures exactly; txt sets grouped by size; slopes
#      of random and sobol where the theory puts them;
#   6. --gl gives the CPU path's f64 and u32 bytes, sets and --stats (where a GL context opens);
#   7. builds: STRATSAMP_NO_ANALYSIS (analyse, converge, --stats refused, points unchanged) and
#      PNG=0 (--png refused with its reason).
# Prints "#result P F". BUILD names the build directory (default build).
set -u
build=${BUILD:-build}
ssgen=$build/ssgen
PY=/usr/bin/python3
pass=0; fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL prototyping: $*"; }
check() { if [ "$1" -eq 0 ]; then ok; else bad "$2"; fi; }
if [ ! -x "$ssgen" ]; then
  bad "$ssgen is not built"; echo "#result $pass $fail"; exit 1
fi
if [ ! -x "$PY" ]; then
  bad "$PY is missing (it reads the binary formats here)"; echo "#result $pass $fail"; exit 1
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
kinds=$("$ssgen" --list | tr '\n' ' ')
[ -n "$kinds" ]; check $? "ssgen --list names no sampler"

# the two builds compile while the checks run
make --no-print-directory GL=0 BUILD="$T/noan" CFLAGS="-O0 -DSTRATSAMP_NO_ANALYSIS" ssgen >"$T/noan.log" 2>&1 &
noan_pid=$!

# ---- 1. formats ------------------------------------------------------------------------------
for k in $kinds; do
  for f in txt bin f64 u32; do "$ssgen" $k 300 --seed 5 --format $f >"$T/$k.$f" || bad "$k 300 --format $f failed"; done
  "$PY" - "$T/$k" <<'EOF'
import struct, sys
b = sys.argv[1]
u = open(b + ".u32", "rb").read(); n = len(u) // 4
w = struct.unpack("<%dI" % n, u)
d = struct.unpack("<%dd" % n, open(b + ".f64", "rb").read())
f = struct.unpack("<%df" % n, open(b + ".bin", "rb").read())
t = [float(v) for v in open(b + ".txt").read().split()]
ok = n > 0 and all(d[i] == w[i] / 4294967296.0 for i in range(n))
ok = ok and all(f[i] == (w[i] >> 8) / 16777216.0 for i in range(n)) and t == list(f)
sys.exit(0 if ok else 1)
EOF
  check $? "$k 300: f64 is not u32 / 2^32, or bin/txt not the words' top 24 bits"
done
# --sets: the seeds one after another
for f in bin f64 u32; do
  "$ssgen" pmj02 100 --seed 7 --sets 3 --format $f >"$T/sets.$f"
  cat <("$ssgen" pmj02 100 --seed 7 --format $f) <("$ssgen" pmj02 100 --seed 8 --format $f) \
      <("$ssgen" pmj02 100 --seed 9 --format $f) | cmp -s - "$T/sets.$f"
  check $? "pmj02 100 --seed 7 --sets 3 --format $f is not seeds 7, 8, 9 one after another"
done
"$ssgen" poisson 200 --seed 3 --sets 4 >"$T/ps.txt"
awk '/^#/ { if (NR > 1 && cnt != want) bad++; if ($2 != "set" || $3 != sets || $5 != 3 + sets) bad++; want = $7; cnt = 0; sets++; next }
     { cnt++ } END { if (cnt != want || sets != 4) bad++; exit bad > 0 }' "$T/ps.txt"
check $? "poisson 200 --sets 4: the '# set K seed S n COUNT' lines do not give each set's count"
"$ssgen" poisson 200 --seed 4 | cmp -s - <(awk '/^# set 1 /{on=1; next} /^#/{on=0} on' "$T/ps.txt")
check $? "poisson --seed 3 --sets 4: set 1 is not the set of seed 4"
"$ssgen" pmj02 100 --sets 1 | cmp -s - <("$ssgen" pmj02 100)
check $? "--sets 1 is not the plain output"

# ---- bad input: exit 2, one line on stderr, nothing on stdout --------------------------------
refuse() { # args...
  local rc lines
  "$ssgen" "$@" >"$T/out" 2>"$T/err" </dev/null; rc=$?
  lines=$(wc -l <"$T/err")
  if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ ! -s "$T/out" ]; then ok
  else bad "$(printf '%q ' "$@"): exit $rc, $lines stderr lines, $(wc -c <"$T/out") bytes on stdout (want 2, 1, 0)"; fi
}
refuse poisson 100 --sets 2 --format bin
refuse bridson 100 --sets 2 --format u32
refuse sobol 10 --sets 0
refuse sobol 10 --sets -1
refuse sobol 10 --seed 0xffffffff --sets 2
refuse sobol 10 --format f32
refuse sobol 10 --freq 8
refuse sobol 10 --spectrum --freq 0
refuse sobol 10 --spectrum --freq 2049
refuse sobol 10 --png -
refuse sobol 10 --png ''
refuse sobol 10 --set-size 5
refuse sobol 10 --integrand disc
# every option given twice, in each command that has it
dups=("--seed 1" "--sets 2" "--gl" "--format u32" "--stats" "--spectrum" "--png $T/d.png")
for a in "${dups[@]}"; do refuse sobol 10 $a $a; done
refuse sobol 10 --spectrum --freq 8 --freq 8
"$ssgen" sobol 64 >"$T/s64.txt"
for a in "--format txt" "--spectrum" "--set-size 8" "--png $T/d.png"; do refuse analyse "$T/s64.txt" $a $a; done
refuse analyse "$T/s64.txt" --spectrum --freq 8 --freq 8
for a in "--integrand disc" "--n 2..4" "--seeds 2" "--format txt" "--csv $T/d.csv" "--png $T/d.png"; do
  refuse converge random $a $a
done
refuse analyse
refuse analyse "$T/s64.txt" "$T/s64.txt"
refuse analyse "$T/s64.txt" --stats
refuse analyse "$T/s64.txt" --seed 1
refuse analyse "$T/s64.txt" --bogus
refuse analyse "$T/s64.txt" --set-size 0
refuse analyse "$T/s64.txt" --set-size 5
refuse converge
refuse converge random random
refuse converge random,random
refuse converge random,
refuse converge ,random
refuse converge random --integrand nosuch
refuse converge random --integrand disc,disc
refuse converge random --integrand disc,
refuse converge random --n 5..4
refuse converge random --n 0..31
refuse converge random --n 4
refuse converge random --n ..4
refuse converge random --n a..b
refuse converge random --seeds 0
refuse converge random --csv ''
refuse converge random --stats
refuse converge "$T/no-such-file"
refuse converge random --n 2..4 --seeds 2 --format bin --sets 3

# ---- 3. bad files ----------------------------------------------------------------------------
badfile() { # description, content (printf format), [analyse options...]
  local what=$1 content=$2; shift 2
  printf -- "$content" >"$T/badfile"
  refuse analyse "$T/badfile" "$@"
  [ "$(cat "$T/err")" != "" ] || bad "$what: no message"
}
badfile "one number" '0.5 0.25\n0.5\n'
badfile "three numbers" '0.5 0.25 0.125\n'
badfile "words" 'x y\n0.5 0.5\n'
badfile "nan" '0.5 0.5\nnan 0.5\n'
badfile "inf" '0.5 inf\n'
badfile "1" '1 0.5\n'
badfile "1.0" '0.5 1.0\n'
badfile "negative" '-0.1 0.5\n'
badfile "two commas" '0.5,,0.5\n'
badfile "a number glued to a word" '0.5x 0.5\n'
badfile "no points" ''
badfile "comments only" '# a comment\n\n'
badfile "numbers across lines" '0.5\n0.25\n'
badfile "bin of 7 bytes" '\x00\x00\x00\x3f\x00\x00\x00' --format bin
badfile "bin of 12 bytes" '\x00\x00\x00\x3f\x00\x00\x00\x3f\x00\x00\x00\x3f' --format bin
badfile "u32 of 9 bytes" '\x01\x02\x03\x04\x05\x06\x07\x08\x09' --format u32
badfile "f64 of 15 bytes" '\x00\x00\x00\x00\x00\x00\xe0\x3f\x00\x00\x00\x00\x00\x00\xe0' --format f64
badfile "bin NaN" '\x00\x00\x00\x3f\x00\x00\xc0\x7f' --format bin
badfile "bin 1.0" '\x00\x00\x80\x3f\x00\x00\x00\x3f' --format bin
badfile "bin -0.5" '\x00\x00\x00\xbf\x00\x00\x00\x3f' --format bin
badfile "f64 1.0" '\x00\x00\x00\x00\x00\x00\xf0\x3f\x00\x00\x00\x00\x00\x00\xe0\x3f' --format f64
badfile "an empty bin" '' --format bin
refuse analyse "$T/no-such-file"
refuse analyse "$T"
"$ssgen" sobol 64 --format bin >"$T/s64.bin"
refuse analyse "$T/s64.bin"
grep -q -- '--format' "$T/err"; check $? "a binary file read as txt: the message does not name --format: $(cat "$T/err")"
"$ssgen" sobol 64 --format u32 | "$ssgen" analyse - --format f64 --set-size 5 >"$T/out" 2>"$T/err"
[ $? -eq 2 ] && [ ! -s "$T/out" ]; check $? "--set-size 5 on 32 pairs: accepted"
# the message names the file and the line
printf '0.5 0.5\n0.25 2\n' >"$T/line2.txt"
"$ssgen" analyse "$T/line2.txt" 2>&1 >/dev/null | grep -q "line2.txt:2: point 1: y = 2 is outside \[0,1)"
check $? "the message of a bad value: $("$ssgen" analyse "$T/line2.txt" 2>&1)"

# ---- 2. analyse = --stats --------------------------------------------------------------------
differs=0
for k in $kinds; do
  for f in txt bin f64 u32; do
    "$ssgen" $k 300 --seed 5 --format $f --stats >"$T/st.$f" 2>"$T/err"
    check $? "$k 300 --format $f --stats: $(cat "$T/err")"
    "$ssgen" analyse - --format $f <"$T/$k.$f" | cmp -s - "$T/st.$f"
    check $? "$k 300 --format $f: analyse - differs from --stats"
  done
  "$ssgen" analyse "$T/$k.u32" --format u32 | cmp -s - "$T/st.u32"
  check $? "$k 300: analyse FILE --format u32 differs from --stats"
  cmp -s "$T/st.txt" "$T/st.bin" && cmp -s "$T/st.f64" "$T/st.u32"
  check $? "$k 300: --stats of txt and bin (floats), or of f64 and u32 (doubles), differ"
  cmp -s "$T/st.txt" "$T/st.f64" || differs=$((differs + 1))
  grep -q '^n=' "$T/st.txt" && [ "$(wc -l <"$T/st.txt")" -eq 6 ]
  check $? "$k 300 --stats: not the six lines"
done
[ $differs -gt 0 ]; check $? "no sampler's --stats differ between floats (txt) and doubles (f64): the rule is untested"
# sets
"$ssgen" sobol 200 --seed 11 --sets 3 --stats >"$T/st3"
"$ssgen" sobol 200 --seed 11 --sets 3 | "$ssgen" analyse - | cmp -s - "$T/st3"
check $? "--sets 3 --stats differs from analyse of the txt with '# set' lines"
"$ssgen" sobol 200 --seed 11 --sets 3 --format f64 --stats >"$T/st3d"
"$ssgen" sobol 200 --seed 11 --sets 3 --format f64 | "$ssgen" analyse - --format f64 --set-size 200 | cmp -s - "$T/st3d"
check $? "--sets 3 --format f64 --stats differs from analyse --set-size 200"
awk '/^set=/ { k = substr($0, 5) } k == 1 && !/^set=/' "$T/st3" | cmp -s - <("$ssgen" sobol 200 --seed 12 --stats)
check $? "--seed 11 --sets 3 --stats: block set=1 is not the --stats of seed 12"
[ "$(grep -c '^set=' "$T/st3")" -eq 3 ]; check $? "--sets 3 --stats: not three set= lines"
"$ssgen" poisson 300 --sets 2 --stats | cmp -s - <("$ssgen" poisson 300 --sets 2 | "$ssgen" analyse -)
check $? "poisson --sets 2: --stats differs from analyse"
# spectrum
"$ssgen" dartstrat-jittered 256 --sets 4 --stats --spectrum >"$T/sp"
"$ssgen" dartstrat-jittered 256 --sets 4 | "$ssgen" analyse - --spectrum | cmp -s - "$T/sp"
check $? "--stats --spectrum differs from analyse --spectrum"
"$ssgen" dartstrat-jittered 256 --sets 4 --spectrum | cmp -s - <(grep -v -e '^set=' -e '^n=' -e '^l2star=' -e '^centered=' -e '^wraparound=' -e '^min_distance=' -e '^rho=' "$T/sp")
check $? "--spectrum alone is not --stats --spectrum without the statistics"

# ---- txt variants read as the plain file -----------------------------------------------------
"$ssgen" halton 50 --seed 2 >"$T/h.txt"
"$ssgen" analyse "$T/h.txt" >"$T/h.st"
variant() { # description, awk program turning h.txt into the variant
  awk "$2" "$T/h.txt" >"$T/hv.txt"
  "$ssgen" analyse "$T/hv.txt" 2>"$T/err" | cmp -s - "$T/h.st"
  check $? "txt variant ($1) does not read as the plain file: $(cat "$T/err")"
}
variant "x,y" '{ print $1 "," $2 }'
variant "x, y" '{ print $1 ", " $2 }'
variant "tabs" '{ print "\t" $1 "\t" $2 "\t" }'
variant "CR LF" '{ printf "%s %s\r\n", $1, $2 }'
variant "a header comment and blank lines" 'NR == 1 { print "# x y"; print "" } { print; print "" }'
variant "no newline at the end" '{ printf "%s%s %s", (NR > 1 ? "\n" : ""), $1, $2 }'

# ---- 4. spectrum figures and pictures --------------------------------------------------------
"$ssgen" random 1024 --sets 16 --spectrum >"$T/rs"
rows=$(grep -cv -e '^#' -e '=' "$T/rs")
[ "$rows" -eq 128 ]; check $? "random 1024 --spectrum: $rows table rows, not 4 sqrt(n) = 128"
awk '!/^#/ && !/=/ { s += $3; m++ } END { s /= m; exit !(s > 0.9 && s < 1.1) }' "$T/rs"
check $? "random 1024 --sets 16: the mean radial power is not near 1 (white noise)"
"$ssgen" dartstrat-jittered 1024 --sets 16 --spectrum | awk '!/^#/ && !/=/ && $2 < 0.5 { s += $3; m++ } END { exit !(m > 0 && s / m < 0.2) }'
check $? "dartstrat-jittered: the mean power below 0.5 sqrt(n) is not below 0.2"
[ "$("$ssgen" sobol 100 --spectrum --freq 20 | grep -cv -e '^#' -e '=')" -eq 20 ]
check $? "--freq 20: not 20 rows"
if "$ssgen" sobol 4 --png "$T/probe.png" >/dev/null 2>"$T/err"; then
  cat >"$T/png.py" <<'EOF'
import struct, sys, zlib
def png(path):
    b = open(path, "rb").read()
    assert b[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    i, idat, w = 8, b"", None
    while i < len(b):
        ln, t = struct.unpack(">I4s", b[i:i + 8])
        if t == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", b[i + 8:i + 18])
            assert depth == 8 and ctype == 2, "not 8-bit RGB"
        elif t == b"IDAT":
            idat += b[i + 8:i + 8 + ln]
        i += 12 + ln
    raw, stride, rows, prev = zlib.decompress(idat), 3 * w, [], bytearray(3 * w)
    for y in range(h):  # undo the PNG filters
        ft, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - 3] if x >= 3 else 0
            c = prev[x - 3] if x >= 3 else 0
            p = a + prev[x] - c
            pa, pb, pc = abs(p - a), abs(p - prev[x]), abs(p - c)
            pr = a if pa <= pb and pa <= pc else prev[x] if pb <= pc else c
            line[x] = (line[x] + (0, a, prev[x], (a + prev[x]) // 2, pr)[ft]) & 255
        rows.append(line)
        prev = line
    return w, h, rows
what = sys.argv[1]
if what == "points":  # every point of the set is a black pixel of the 512-pixel panel at (20, 40)
    w, h, rows = png(sys.argv[2])
    want_w = int(sys.argv[4])
    pts = [float(v) for v in open(sys.argv[3]).read().split()]
    miss = 0
    for i in range(0, len(pts), 2):
        x, y = 20 + int(pts[i] * 512), 40 + 511 - int(pts[i + 1] * 512)
        miss += rows[y][3 * x:3 * x + 3] != b"\0\0\0"
    sys.exit(0 if (w, h) == (want_w, 592) and miss == 0 and len(pts) > 0 else 1)
if what == "centre":  # the periodogram panel's centre (DC removed) is black, its mean mid grey
    w, h, rows = png(sys.argv[2])
    c = rows[40 + 255][3 * (552 + 256):3 * (552 + 256) + 3]  # f = (0, 0) at R = 128
    sys.exit(0 if w == 1554 and c == b"\0\0\0" else 1)
if what == "panel":  # the same points panel in two pictures
    a, b = png(sys.argv[2]), png(sys.argv[3])
    sys.exit(0 if a[2][30:560] == b[2][30:560] else 1)
if what == "size":
    w, h, rows = png(sys.argv[2])
    sys.exit(0 if (w, h) == (int(sys.argv[3]), int(sys.argv[4])) else 1)
EOF
  for k in pmj02bn dartstrat-jittered poisson; do
    "$ssgen" $k 1024 --png "$T/$k.png" >"$T/out" && [ ! -s "$T/out" ]
    check $? "$k 1024 --png: failed or printed"
    "$ssgen" $k 1024 >"$T/$k.pts"
    "$PY" "$T/png.py" points "$T/$k.png" "$T/$k.pts" 552
    check $? "$k 1024 --png: not 552 x 592, or a point of the set is not drawn"
  done
  ! cmp -s "$T/pmj02bn.png" "$T/dartstrat-jittered.png"; check $? "pmj02bn and dartstrat-jittered give the same picture"
  "$ssgen" pmj02bn 1024 --sets 4 --spectrum --png "$T/sp.png" >"$T/sp.out"
  "$PY" "$T/png.py" centre "$T/sp.png" && "$PY" "$T/png.py" points "$T/sp.png" "$T/pmj02bn.pts" 1554
  check $? "pmj02bn --spectrum --png: not 1554 wide, a point missing or the DC not removed"
  cmp -s "$T/sp.out" <("$ssgen" pmj02bn 1024 --sets 4 --spectrum)
  check $? "--spectrum --png prints other lines than --spectrum"
  "$ssgen" pmj02bn 1024 | "$ssgen" analyse - --png "$T/an.png" >"$T/an.out"
  "$PY" "$T/png.py" panel "$T/an.png" "$T/pmj02bn.png" && cmp -s "$T/an.out" <("$ssgen" pmj02bn 1024 --stats)
  check $? "analyse --png: another points panel than ssgen's, or other lines than --stats"
  "$ssgen" sobol 100 --stats --png "$T/s.png" | cmp -s - <("$ssgen" sobol 100 --stats)
  check $? "--stats --png prints other lines than --stats"
  "$ssgen" sobol 100 --stats --png "$T/no-dir/a.png" >"$T/out" 2>"$T/err"; rc=$?
  [ $rc -eq 1 ] && [ ! -s "$T/out" ] && [ "$(wc -l <"$T/err")" -eq 1 ]
  check $? "--png into a missing directory: exit $rc, stdout $(wc -c <"$T/out") bytes, stderr '$(cat "$T/err")' (want 1, 0, one line)"
  have_png=1
else
  grep -q 'stb_image_write' "$T/err"; check $? "--png refused without naming stb_image_write: $(cat "$T/err")"
  echo "SKIP prototyping: this ssgen has no --png (built without stb_image_write.h)"
  have_png=0
fi

# ---- 5. converge -----------------------------------------------------------------------------
"$ssgen" converge random,sobol --integrand gaussian,disc --n 4..9 --seeds 16 --csv "$T/c.csv" >"$T/c.out" 2>"$T/err"
check $? "converge random,sobol: $(cat "$T/err")"
[ "$(head -n 1 "$T/c.csv")" = "source,integrand,n,points,sets,rmse,slope" ] && [ "$(wc -l <"$T/c.csv")" -eq $((1 + 2 * 2 * 6)) ]
check $? "converge --csv: not the header and 24 rows"
[ "$(grep -vc '^#' "$T/c.out")" -eq 5 ]; check $? "converge: not a header and four lines (2 sources x 2 integrands)"
for e in 4 7; do "$ssgen" sobol $((1 << e)) --seed 1 --sets 16 --format f64 >"$T/sob.$e"; done
"$PY" - "$T" <<'EOF'
import csv, math, struct, sys
t = sys.argv[1]
rows = {(r["source"], r["integrand"], int(float(r["n"]))): r for r in csv.DictReader(open(t + "/c.csv"))}
ref = (0.5 * math.sqrt(math.pi) * math.erf(1.0)) ** 2
bad = 0
for e in (4, 7):
    n = 1 << e
    raw = open("%s/sob.%d" % (t, e), "rb").read()
    d = struct.unpack("<%dd" % (len(raw) // 8), raw)
    sq = 0.0
    for s in range(16):
        pts = d[2 * n * s:2 * n * (s + 1)]
        est = math.fsum(math.exp(-(pts[2 * i] ** 2 + pts[2 * i + 1] ** 2)) for i in range(n)) / n
        sq += (est - ref) ** 2
    got = float(rows[("sobol", "gaussian", n)]["rmse"])
    if abs(got - math.sqrt(sq / 16)) > 1e-9 * got:
        print("  sobol n=%d: csv %r, here %r" % (n, got, math.sqrt(sq / 16))); bad += 1
sl = {k[0]: float(r["slope"]) for k, r in rows.items() if k[1] == "gaussian"}
if not (-0.7 < sl["random"] < -0.3 and sl["sobol"] < -1.2):
    print("  slopes", sl); bad += 1
sys.exit(bad > 0)
EOF
check $? "converge: the CSV's RMSE is not the one of the f64 sets, or the slopes are off"
# a points file of the same sets gives the same figures
for e in 4 5 6 7 8 9; do "$ssgen" sobol $((1 << e)) --seed 1 --sets 16 --format f64; done >"$T/mine.f64"
"$ssgen" converge "$T/mine.f64" --integrand gaussian,disc --n 4..9 --seeds 16 --format f64 --csv - >"$T/f.csv"
cmp -s <(grep '^sobol,' "$T/c.csv" | cut -d, -f2-) <(tail -n +2 "$T/f.csv" | cut -d, -f2-)
check $? "converge of a file of sobol's f64 sets differs from converge sobol"
"$ssgen" converge "$T/mine.f64" --n 4..8 --seeds 16 --format f64 >"$T/out" 2>"$T/err"; rc=$?
[ $rc -eq 2 ] && [ ! -s "$T/out" ] && [ "$(wc -l <"$T/err")" -eq 1 ]
check $? "converge of a file with the wrong layout: exit $rc, '$(cat "$T/err")'"
# txt sets ('# set' lines) grouped by size, in any order of sizes
for e in 6 4 5; do "$ssgen" jittered $((1 << e)) --seed 1 --sets 8; done >"$T/mine.txt"
"$ssgen" converge "$T/mine.txt" --csv - | awk -F, 'NR > 1 { print $3, $4, $5 }' >"$T/g"
printf '16 16 8\n32 32 8\n64 64 8\n' | cmp -s - "$T/g"
check $? "converge of txt sets: not the sizes 16, 32, 64 with 8 sets each: $(tr '\n' ';' <"$T/g")"
if [ "$have_png" = 1 ]; then
  "$ssgen" converge random,pmj02 --integrand disc,gaussian,step --n 4..8 --seeds 4 --png "$T/cv.png" >/dev/null &&
    "$PY" "$T/png.py" size "$T/cv.png" $((3 * 720)) 420
  check $? "converge --png: not one 720 x 420 panel per integrand"
fi

# ---- --gl: the same words, doubles, sets and figures as the CPU path ---------------------------
if "$ssgen" pj 1 --gl >/dev/null 2>&1; then
  for f in f64 u32; do
    cmp -s <("$ssgen" pmj02 777 --seed 3 --sets 2 --gl --format $f) <("$ssgen" pmj02 777 --seed 3 --sets 2 --format $f) &&
      cmp -s <("$ssgen" pj 500 --sets 2 --gl --format $f --stats) <("$ssgen" pj 500 --sets 2 --format $f --stats)
    check $? "--gl --format $f (--sets 2, --stats) differs from the CPU path"
  done
else
  echo "SKIP prototyping: no GL context here: --gl with f64, u32 and --sets untested"
fi

# ---- usage and help name the commands --------------------------------------------------------
"$ssgen" --help >"$T/help"
for w in analyse converge f64 u32 --sets --png --spectrum --set-size --integrand --seeds --csv; do
  grep -q -- "$w" "$T/help"; check $? "--help does not name $w"
done
"$ssgen" 2>&1 | grep -q 'analyse' && [ "$("$ssgen" 2>&1 | wc -l)" -eq 1 ]
check $? "the usage line does not name analyse, or is not one line"

# ---- 6. builds -------------------------------------------------------------------------------
if wait $noan_pid; then
  na=$T/noan/ssgen
  "$na" sobol 300 --seed 5 --format u32 | cmp -s - "$T/sobol.u32"
  check $? "STRATSAMP_NO_ANALYSIS: ssgen's u32 points differ"
  for a in "analyse $T/s64.txt" "converge random" "sobol 10 --stats" "sobol 10 --spectrum"; do
    "$na" $a >"$T/out" 2>"$T/err"; rc=$?
    [ $rc -eq 2 ] && [ ! -s "$T/out" ] && [ "$(wc -l <"$T/err")" -eq 1 ]
    check $? "STRATSAMP_NO_ANALYSIS: ssgen $a: exit $rc, '$(cat "$T/err")'"
  done
else
  bad "ssgen does not build with -DSTRATSAMP_NO_ANALYSIS"; sed 's/^/  | /' "$T/noan.log" | head
fi
if make --no-print-directory GL=0 PNG=0 BUILD="$T/nopng" CFLAGS=-O0 ssgen >"$T/nopng.log" 2>&1; then
  "$T/nopng/ssgen" sobol 10 --png "$T/x.png" >"$T/out" 2>"$T/err"; rc=$?
  [ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q 'stb_image_write' "$T/err" && [ ! -e "$T/x.png" ]
  check $? "PNG=0: --png: exit $rc, '$(cat "$T/err")'"
  "$T/nopng/ssgen" sobol 300 --seed 5 --format f64 --stats | cmp -s - <("$ssgen" sobol 300 --seed 5 --format f64 --stats)
  check $? "PNG=0: --stats differ"
else
  bad "ssgen does not build with PNG=0"; sed 's/^/  | /' "$T/nopng.log" | head
fi

echo "#result $pass $fail"
[ "$fail" -eq 0 ]
