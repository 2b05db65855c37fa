#!/usr/bin/env python3
# tests/test_source.py - rules of stratsamp.h's source that no compiler checks (the code with
# its comments and strings blanked, unless a rule is about comments):
#   1. one definition of each idea: SS__MAX_N defined once, the count limit 2^31 - 1 written
#      as a literal only there (0x7fffffff elsewhere only as a hash key, or as Poisson's
#      largest radius), one integer square root, one minimum-distance grid, each public
#      prototype declared once;
#   2. no dead code: nothing tests a macro that is defined nowhere (SS__STRERROR_EXTRA), no
#      SS_HAVE_STATS (it said the same as !STRATSAMP_NO_ANALYSIS) in the header, examples or
#      tests;
#   3. no test knobs in production signatures: ss__dartrow_run takes only what ss__dart_run takes,
#      and each test-only macro (STRATSAMP_TEST_DARTSTRAT, which replaces them, and the
#      others) is documented in the manual's options and has a default;
#   4. names: the dartstrat state's fields say what they hold; no function-like macro that
#      reads a name its caller must have in scope (a macro that defines a function has names of
#      its own): every lower-case
#      identifier in a macro's body is a parameter, a member (after . or ->), a library name
#      (ss_..., ss__...), a type, a keyword or a compiler builtin, unless the macro is a helper
#      of one function (#undef'd before the function ends);
#   5. comments describe the code, not its history (a list of diary phrases), and the thesis
#      is cited in full once, in the manual's references;
#   6. the manual's CONTENTS names each part's anchor line (/* >>name), once each, in the
#      file's order, which is the spine's, then the families' as SS_KIND_LIST first names them;
#   7. no measured figure in a comment of either header (a time, %, dB, a ratio, KB/MB after a
#      number) outside the manual's section 11, which sends the reader to examples/results;
#   8. the manual's and the README's tables of kinds name every kind of SS_KIND_LIST, by family
#      in the list's order (the two rows "Adding a sampler" says a new kind adds).
# Prints one line per rule and "#result P F". Run with /usr/bin/python3 from the repository.
import os, re, sys

os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
src = open('stratsamp.h').read()
passed = failed = 0


def report(ok, what, details=()):
    global passed, failed
    if ok:
        passed += 1
        print('ok   ' + what)
    else:
        failed += 1
        print('FAIL ' + what)
        for d in list(details)[:12]:
            print('     | ' + d)


def blank(m):
    return re.sub(r'[^\n]', ' ', m.group(0))


def strip_comments(text):
    text = re.sub(r'/\*.*?\*/|//[^\n]*', blank, text, flags=re.S)
    return re.sub(r'"(\\.|[^"\\\n])*"' + r"|'(\\.|[^'\\\n])*'", blank, text)


code = strip_comments(src)
lines = code.split('\n')

# ---- 1. one of each ---------------------------------------------------------------------------
defs = [i + 1 for i, l in enumerate(lines) if re.match(r'\s*#\s*define\s+SS__MAX_N\b', l)]
report(len(defs) == 1, 'SS__MAX_N is defined once (lines %s)' % defs)
lit = []
for i, l in enumerate(lines):
    if not re.search(r'0x7fffffff', l, re.I):
        continue
    if re.match(r'\s*#\s*define\s+(SS__MAX_N|SS__PDISK_DMAX)\s', l):
        continue
    if re.search(r'key\w*\([^;]*0x7fffffff', l):
        continue  # a hash key (the renderer sampler's padding keys), not a count
    lit.append('%d: %s' % (i + 1, l.strip()))
report(not lit, 'the count limit 0x7fffffff is written only in SS__MAX_N (%d other places)' % len(lit), lit)
report(not re.search(r'\bSS__PG_MAX_N\b', code), 'no second name for the count limit (SS__PG_MAX_N)')
isq = re.findall(r'^\s*(?:SS__INLINE|static)[^;{(]*\b(ss__\w*isqrt\w*)\s*\(', code, re.M)
report(len(isq) == 1, 'one integer square root (%s)' % ', '.join(isq))
grids = []
for fn in ('ss_min_distance_u32', 'ss_min_distance'):
    mm = re.search(r'SSDEF int %s\([^)]*\)\s*\{(.*?)\n\}' % fn, code, re.S)
    if not mm or 'ss__mindist_search' not in mm.group(1):
        grids.append('%s does not search the shared grid' % fn)
report(not grids and len(re.findall(r'static void ss__mindist_search\(', code)) == 1,
       'one minimum-distance grid (ss__mindist_search) for the u32 and the double minimum distance', grids)
protos = {}
for m in re.finditer(r'^SSDEF\s[^;{]*?\b(ss_\w+)\s*\([^;{]*\)\s*;', code, re.M):
    protos.setdefault(m.group(1), []).append(code.count('\n', 0, m.start()) + 1)
twice = ['%s declared at lines %s' % (k, v) for k, v in sorted(protos.items()) if len(v) > 1]
report(protos and not twice, 'each public function is declared once (%d prototypes)' % len(protos), twice)

# ---- 2. dead code -----------------------------------------------------------------------------
tested = set(re.findall(r'#\s*(?:ifdef|ifndef|if\s+defined|elif\s+defined)\s*\(?\s*(SS_\w+|SS__\w+)', code))
tested |= set(re.findall(r'defined\s*\(\s*(SS_\w+|SS__\w+)\s*\)', code))
defined = set(re.findall(r'#\s*define\s+(\w+)', code))
# macros a user or a test may define (documented): SS_..., and what the manual lists
documented = set(re.findall(r'\b(SS\w*|STRATSAMP_\w+)\b', src[:src.find('#ifndef STRATSAMP_H')]))
orphans = sorted(t for t in tested if t not in defined and t not in documented)
report(not orphans, 'no #ifdef of an SS_ macro that is defined nowhere', orphans)
stats = []
for root in ('stratsamp.h', 'stratsamp_gl.h', 'examples', 'tests'):
    paths = [root] if os.path.isfile(root) else [os.path.join(d, f) for d, _, fs in os.walk(root) for f in fs]
    for p in paths:
        if p.endswith(('.c', '.h', '.sh', '.cpp')):
            for no, l in enumerate(open(p, errors='replace'), 1):
                if 'SS_HAVE_STATS' in l:
                    stats.append('%s:%d' % (p, no))
report(not stats, 'no SS_HAVE_STATS (STRATSAMP_NO_ANALYSIS says it)', stats)

# ---- 3. test knobs ----------------------------------------------------------------------------
m = re.search(r'(?:static|SS__INLINE) int ss__dartrow_run\(([^)]*)\)', code)
m2 = re.search(r'static int ss__dart_run\(([^)]*)\)', code)
norm = lambda s: re.sub(r'\s+', ' ', s).strip()
report(m and m2 and norm(m.group(1)) == norm(m2.group(1)),
       'ss__dartrow_run takes the arguments of ss__dart_run, no test knobs',
       [norm(m.group(1)) if m else 'ss__dartrow_run not found'])
opts = src[src.find('1. OPTIONS'):src.find('2. THE ONE IDEA')]
hooks = sorted(set(re.findall(r'\bSTRATSAMP_TEST_\w+', code)))
report('STRATSAMP_TEST_DARTSTRAT' in hooks and
       all(h in opts and re.search(r'#\s*ifndef\s+' + h + r'\b', code) for h in hooks),
       'each test-only macro (%s) is documented in OPTIONS and has a default' % ', '.join(hooks),
       [h for h in hooks if h not in opts or not re.search(r'#\s*ifndef\s+' + h + r'\b', code)])

# ---- 4. macros that read their caller's locals ------------------------------------------------
keywords = set('''if else for while do return sizeof int unsigned signed char short long void
const static inline volatile struct union enum typedef size_t ptrdiff_t uint8_t uint16_t uint32_t
uint64_t int8_t int16_t int32_t int64_t uintptr_t double float defined break continue switch case
default goto extern register restrict bool true false asm'''.split())
bad_macros = []
for i, l in enumerate(lines):
    mm = re.match(r'\s*#\s*define\s+(\w+)\(([^)]*)\)(.*)', l)
    if not mm:
        continue
    body, j = mm.group(3), i
    while body.rstrip().endswith('\\') and j + 1 < len(lines):
        j += 1
        body = body.rstrip()[:-1] + ' ' + lines[j]
    params = set(p.strip() for p in mm.group(2).split(',')) - {'...'}
    if mm.group(1) == 'SS_KIND_LIST':
        continue  # the kind list: its words are pasted (##), never read
    end = next((k for k in range(j + 1, len(lines)) if lines[k].startswith('}')), len(lines))
    if any(re.match(r'\s*#\s*undef\s+%s\b' % mm.group(1), lines[k]) for k in range(j + 1, end)):
        continue  # a helper of one function, #undef'd before that function ends
    if re.match(r'\s*(?:[A-Za-z_]\w*\s+)+\**\s*[A-Za-z_]\w*(?:##\w+)*\s*\([^;{}]*\)\s*\{', body):
        continue  # defines a function at file scope: its parameters and locals are its own
    if re.match(r'\s*typedef\s+struct\b', body):
        continue  # defines types: the members are its own
    for t in re.finditer(r'(?<![\w.>#])(?<!->)([a-z_][a-z0-9_]*)\b', body):
        w = t.group(1)
        if w in params or w in keywords or w.startswith(('ss_', '_', 'ss__')):
            continue
        if re.match(r'\s*\(', body[t.end():]) and w in ('assert', 'memcpy', 'memset', 'malloc', 'free'):
            continue  # the standard functions behind the options
        bad_macros.append('%d: %s reads %s' % (i + 1, mm.group(1), w))
        break
report(not bad_macros, 'no function-like macro reads a name it is not given (%d)' % len(bad_macros), bad_macros)

# the dartstrat state: no field of the cryptic names it had (one or two letters, no note)
cryptic = {'P', 'Q', 'S', 'NW', 'L', 'Wd', 'M', 'kp', 'nb', 'hs', 'nw'}
fields = []
for st in ('ss__dart_ctx', 'ss__dartrow'):
    mm = re.search(r'typedef struct %s \{(.*?)\} %s;' % (st, st), code, re.S)
    names = set(re.findall(r'\**\s*\b([A-Za-z_]\w*)\s*(?=[,;])', mm.group(1))) if mm else set()
    fields += ['%s.%s' % (st, f) for f in sorted(names & cryptic)]
report(not fields, 'the dartstrat state has no cryptic field names', fields)

# ---- 5. comments --------------------------------------------------------------------------------
diary = [r'\b\d[\d.]*\s*(?:us|ns|ms)?\s+before(?:[,;:.)]|\s+\()', r'\bbefore:', r'\bthe old\b', r'\bmeasured again\b',
         r'\bused to\b', r'\bprevious (?:run|version)\b', r'\bthe issue\b', r'\bBridson now\b',
         r'\bbefore that\b', r'\bmeasured no better\b', r'\bdefined after the families\b',
         r'\bin the last run\b', r'\bthe margin is thin\b', r'\bnow (?:gives|uses|runs)\b']
hist = []
for no, l in enumerate(src.split('\n'), 1):
    for p in diary:
        if re.search(p, l):
            hist.append('%d: %s' % (no, l.strip()))
            break
report(not hist, 'no comment tells the history of the code (%d lines)' % len(hist), hist)
title = 'Efficient and Effective Stratification-Based Technique for Stochastic Sampling'
flat = re.sub(r'\s+', ' ', re.sub(r'\n\s*', ' ', src))
refs = flat[flat.find('9. REFERENCES'):flat.find('10. EMBEDDED')]
gl = re.sub(r'\s+', ' ', open('stratsamp_gl.h').read())
report(flat.count(title) == 1 and title in refs and 'Sungkyunkwan University' in refs and title not in gl,
       'the thesis is cited in full once, in the manual\'s references (%d citations)' % flat.count(title))

# ---- 6. the contents ----------------------------------------------------------------------------
# the manual's CONTENTS names every part's anchor (a line that starts "/* >>name"), each once,
# in the order of the file
toc = src[src.find('   CONTENTS'):src.find('   1. OPTIONS')]
toc_names = re.findall(r'>>([a-z-]+)', toc)
anchors = re.findall(r'^/\* >>([a-z-]+)', src, re.M)
dups = sorted(set(a for a in anchors if anchors.count(a) > 1))
report(toc_names and toc_names == anchors and not dups,
       'the manual\'s CONTENTS lists the %d anchors of the parts, in order, each once' % len(anchors),
       ['contents: ' + ' '.join(toc_names), 'anchors:  ' + ' '.join(anchors)] + ['twice: ' + d for d in dups])
# the implementation in the manual's order: the spine first, then the families as they first
# appear in SS_KIND_LIST, the analysis last
lst = src[src.find('#define SS_KIND_LIST(X)'):src.find('typedef enum ss_kind')]
fam_order = []
kinds = re.findall(r'X\(\s*(\w+),\s*\d+,\s*"([^"]*)",\s*(\w+),', lst)  # (KIND, name, FAMILY)
for _, _, f in kinds:
    f = 'random' if f == 'CORE' else f.lower()
    if f not in fam_order:
        fam_order.append(f)
# (the warps are inline, with the declarations: before the implementation)
impl = [a for a in anchors if not a.startswith('api') and not a.startswith('sampler-') and a != 'warps']
spine = ['config', 'core', 'simd', 'dispatch', 'padding', 'sampler']
fams = [a for a in impl if a in fam_order]
report(len(kinds) >= 16 and impl[:len(spine)] == spine and fams == fam_order and impl[-2:] == ['analysis', 'licence'],
       'the implementation: the spine, the families in the list\'s order (%s), analysis last' % ' '.join(fam_order),
       ['parts: ' + ' '.join(impl)])
decl_end = src.find('#endif /* STRATSAMP_H */')
report(0 < src.find('/* >>warps') < decl_end, 'the warps are with the declarations (inline: a build pays only for those it calls)')

# ---- 8. the tables of kinds ------------------------------------------------------------------------
# the manual's section 4 and the README's table name every kind of SS_KIND_LIST once, under (or
# with) its family, the families in the list's order and the kinds of a family in list order:
# the two rows a new kind adds, and the only hand-written lists of kinds ("Adding a sampler")
want = []
for fam in fam_order:
    want += [(k, n, fam) for k, n, f in kinds if ('random' if f == 'CORE' else f.lower()) == fam]
man = src[src.find('   4. SAMPLERS'):src.find('      Adding a sampler')]
got_man, cur = [], None
for line in man.split('\n'):
    m = re.match(r'    (\w+) \(', line)
    if m:
        cur = 'random' if m.group(1) == 'core' else m.group(1)
    m = re.match(r'      SS_(\w+) / (\S+)', line)
    if m:
        got_man.append((m.group(1), m.group(2), cur))
readme = open('README.md').read()
got_rd = [(k, n, 'random' if f == 'core' else f)
          for k, n, f in re.findall(r'^\| `SS_(\w+)` \(([^)]+)\) \| (\w+) \|', readme, re.M)]
report(got_man == want, 'the manual\'s table of kinds: every kind of the list under its family, in order (%d)' % len(want),
       ['want: ' + ' '.join(k for k, _, _ in want), 'got:  ' + ' '.join('%s(%s)' % (k, f) for k, _, f in got_man)])
report(got_rd == want, 'the README\'s table of kinds: every kind of the list with its family, in order (%d)' % len(want),
       ['want: ' + ' '.join(k for k, _, _ in want), 'got:  ' + ' '.join('%s(%s)' % (k, f) for k, _, f in got_rd)])

# ---- 7. no measured figures in comments ----------------------------------------------------------
# a time, a percentage, decibels, a ratio ("6x", "x faster") or a size in KB/MB/GB after a
# number is a measurement: it lives in examples/results (make results), and the manual's
# section 11 says so; facts of the code are written in plain numbers (bytes, bounds, counts)
unit = re.compile(r'(?<![\w.^])\d+(?:\.\d+)?(?:\s?(?:ns|us|ms|s|dB|KB|kB|MB|GB)\b|\s?%|x\b(?!\s*[-+*/=^(\d]))'
                  r'|\bx (?:faster|slower)\b')
figs = []
for fn in ('stratsamp.h', 'stratsamp_gl.h'):
    text = open(fn).read()
    lo = text.find('   11. FIGURES') if fn == 'stratsamp.h' else -1
    hi = text.find('*/', lo) if lo >= 0 else -1
    for m in re.finditer(r'/\*.*?\*/|//[^\n]*', text, re.S):
        off = m.start()
        for line in m.group(0).split('\n'):
            if not (lo <= off <= hi) and unit.search(line):
                figs.append('%s:%d: %s' % (fn, text.count('\n', 0, off) + 1, line.strip()))
            off += len(line) + 1
report(not figs, 'no measured figure in a comment (a unit after a number: %d lines)' % len(figs), figs)

print('#result %d %d' % (passed, failed))
sys.exit(1 if failed else 0)
