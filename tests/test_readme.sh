#!/usr/bin/env bash
# tests/test_readme.sh - the README cannot rot: every ```c block of README.md is compiled, the
# complete programs are run, and the install line is the CI's.
#   1. Each ```c block is one translation unit, compiled as it stands with gcc and clang
#      -std=c99 -Wall -Wextra -pedantic -Werror (and g++ -std=c++11 with the same warnings),
#      with -I. for the headers. A block that includes neither header gets
#      `#include "stratsamp.h"` in front (the renderer loop, which continues the quick start).
#      A block with main() is linked (-lm) and run: it must exit 0 and print something.
#      A block that includes <GLFW/glfw3.h> compiles against the real header where it is
#      installed, else against a two-line stand-in with GLFW 3's declarations of GLFWglproc and
#      glfwGetProcAddress. A block after the line `<!-- readme-test: freestanding -->` is
#      compiled -ffreestanding -nostdinc with only the compiler's own headers.
#   2. The "Use in a renderer" block has at most 16 lines and ends within the first 50 lines
#      of the README (its first screen), after the quick start; it shows a double renderer's
#      loop (ss_get2d), a 1D draw (ss_get1d) and a new seed per frame (ss_sampler_reseed).
#   3. The install line is there once, as root (`apt-get update && apt-get install -y ...`),
#      with exactly the packages .ci/run installs (sudo is one word of prose before it), and
#      the README stays within 250 lines.
#   4. No placeholder (a word in capitals ending in _HERE) is left, and every relative link of
#      README.md and examples/results/README.md names a file of the tree
#      (examples/results/embedded.md, written by the embedded measurements, excepted while
#      absent).
# Prints one line per check and "#result P F". Work files go under $BUILD/test_readme.
set -u
cd "$(dirname "$0")/.." || exit 1
B=${BUILD:-build}/test_readme
rm -rf "$B" && mkdir -p "$B/stub/GLFW" || exit 1
pass=0; fail=0
ok() { pass=$((pass + 1)); echo "ok   $*"; }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
show() { [ -s "$1" ] && head -n 20 "$1" | sed 's/^/     | /'; }
have() { command -v "$1" >/dev/null 2>&1; }
W="-Wall -Wextra -pedantic -Werror"

# ---- 1. the C blocks: README.md -> $B/block_K.c (+ .mode: hosted | freestanding)
awk -v dir="$B" '
  /^<!-- readme-test: freestanding -->/ { mode = "freestanding"; next }
  /^```c[ \t]*$/ && !inside { inside = 1; k++; f = dir "/block_" k ".c";
                             printf "%s\n", (mode ? mode : "hosted") > (dir "/block_" k ".mode");
                             printf "" > f; start[k] = NR; next }
  /^```/ && inside { inside = 0; mode = ""; print NR > (dir "/block_" k ".end"); close(f); next }
  inside { print >> f; next }
' README.md
printf 'typedef void (*GLFWglproc)(void);\nGLFWglproc glfwGetProcAddress(const char *procname);\n' \
  >"$B/stub/GLFW/glfw3.h"
glfw_inc=""
[ -f /usr/include/GLFW/glfw3.h ] || glfw_inc="-I$B/stub"
nblocks=0
for src in "$B"/block_*.c; do
  [ -f "$src" ] || continue
  nblocks=$((nblocks + 1))
  k=${src##*/block_}; k=${k%.c}
  mode=$(cat "$B/block_$k.mode")
  tu="$B/tu_$k.c"
  if grep -Eq '#include "stratsamp(_gl)?\.h"' "$src"; then cp "$src" "$tu"
  else { echo '#include "stratsamp.h"'; cat "$src"; } >"$tu"; fi
  what="README C block $k (ends at line $(cat "$B/block_$k.end"))"
  if [ "$mode" = freestanding ]; then
    for cc in gcc clang; do
      have "$cc" || continue
      if "$cc" -std=c99 $W -ffreestanding -nostdinc -isystem "$("$cc" -print-file-name=include)" \
           -I. -c "$tu" -o "$B/tu_$k.$cc.o" 2>"$B/err"; then ok "$what: $cc freestanding"
      else bad "$what: $cc freestanding"; show "$B/err"; fi
    done
    continue
  fi
  inc="-I."
  grep -q '<GLFW/glfw3.h>' "$src" && inc="$inc $glfw_inc"
  for cc in gcc clang g++; do
    have "$cc" || continue
    case $cc in g++) flags="-x c++ -std=c++11";; *) flags="-std=c99";; esac
    if grep -q 'int main(' "$src"; then
      if "$cc" $flags $W $inc "$tu" -o "$B/tu_$k.$cc" -lm 2>"$B/err"; then
        if "$B/tu_$k.$cc" >"$B/out" 2>&1 && [ -s "$B/out" ]; then ok "$what: $cc, runs"
        else bad "$what: $cc, the program failed or printed nothing"; show "$B/out"; fi
      else bad "$what: $cc"; show "$B/err"; fi
    else
      if "$cc" $flags $W $inc -c "$tu" -o "$B/tu_$k.$cc.o" 2>"$B/err"; then ok "$what: $cc"
      else bad "$what: $cc"; show "$B/err"; fi
    fi
  done
done
[ "$nblocks" -ge 4 ] && ok "README has $nblocks C blocks" || bad "README has $nblocks C blocks (expected the quick start, the renderer loop, the GPU snippet, the freestanding recipe)"

# the quick start (the first block with main) prints its 256 points
qs=$(grep -l 'int main(' "$B"/block_*.c 2>/dev/null | sort -V | head -n 1)
k=${qs##*/block_}; k=${k%.c}
if [ -n "$qs" ] && [ -x "$B/tu_$k.gcc" ] && [ "$("$B/tu_$k.gcc" | wc -l)" -eq 256 ]; then
  ok "the quick start prints 256 points"
else bad "the quick start does not print 256 points"; fi

# ---- 2. the renderer loop on the first screen
r=$(awk '/^## Use in a renderer/ { on = 1; next } on && /^```c/ { s = NR; next }
         on && s && /^```/ { print s, NR; exit }' README.md)
q=$(grep -n '^## Quick start' README.md | head -n 1 | cut -d: -f1)
if [ -n "$r" ] && [ -n "$q" ]; then
  set -- $r
  len=$(($2 - $1 - 1))
  [ "$len" -le 16 ] && ok "the renderer loop has $len lines (<= 16)" || bad "the renderer loop has $len lines (> 16)"
  [ "$2" -le 50 ] && [ "$q" -lt "$1" ] && ok "quick start, then the renderer loop, within the first 50 lines (ends at $2)" \
    || bad "the renderer loop ends at line $2 (quick start at $q): not on the first screen"
  sed -n "$(($1 + 1)),$(($2 - 1))p" README.md >"$B/renderer.c"
  fns="ss_sampler_init ss_start_pixel_sample ss_get2d ss_get1d ss_sampler_reseed ss_sampler_release"
  miss=; for f in $fns; do grep -q "$f" "$B/renderer.c" || miss="$miss $f"; done
  [ -z "$miss" ] && ok "the renderer block uses $fns" || bad "the renderer block lacks$miss"
else
  bad "no '## Quick start' or no C block under '## Use in a renderer'"
fi

# ---- 3. the install line
ci=$(awk '/apt-get install/ { on = 1 } on { print } on && !/\\$/ { exit }' .ci/run |
     tr ' \\' '\n\n' | grep -Ev '^(|apt-get|install|-y|--no-install-recommends)$' | sort -u)
for form in root; do
  line=$(grep -E '^apt-get update && apt-get install -y ' README.md | head -n 1)
  if [ -z "$line" ]; then bad "no install line as $form in the README"; continue; fi
  pk=$(echo "${line#*install -y }" | tr ' ' '\n' | grep -v '^$' | sort -u)
  if [ "$pk" = "$ci" ]; then ok "install line ($form) = .ci/run's $(echo "$ci" | wc -l) packages"
  else bad "install line ($form) differs from .ci/run:"; diff <(echo "$ci") <(echo "$pk") | sed 's/^/     | /'; fi
done

n=$(grep -c 'apt-get install' README.md)
if [ "$n" = 1 ]; then ok "one install line in the README"; else bad "$n install lines in the README (one is enough)"; fi
n=$(wc -l <README.md)
if [ "$n" -le 250 ]; then ok "README.md has $n lines (at most 250)"; else bad "README.md has $n lines, over 250"; fi

# ---- 4. placeholders and links
if grep -nE '\b[A-Z][A-Z_]*_HERE\b' README.md examples/results/README.md 2>/dev/null >"$B/ph"; then
  bad "placeholders left:"; show "$B/ph"
else ok "no placeholder left"; fi
for doc in README.md examples/results/README.md; do
  [ -f "$doc" ] || { bad "$doc missing"; continue; }
  d=$(dirname "$doc"); missing=0
  for l in $(grep -oE '\]\([^)#: ]+' "$doc" | sed 's/^](//' | sort -u); do
    case $l in http*|mailto*) continue;; esac
    [ -e "$d/$l" ] && continue
    case "$d/$l" in */examples/results/embedded.md|examples/results/embedded.md) continue;; esac
    bad "$doc links $l, which does not exist"; missing=1
  done
  [ "$missing" = 0 ] && ok "$doc: every relative link names a file"
done

echo "#result $pass $fail"
[ "$fail" -eq 0 ]
