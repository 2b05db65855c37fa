/* tests/fuzz_ssgen.c - libFuzzer target for ssgen's command line (issue #8).
   examples/ssgen.c is compiled unchanged into this file with its main renamed ssgen_main;
   each input is split into up to 8 arguments at 0 bytes (a one-byte argument below 0x20
   stands for a word of the dictionary below: sampler names, options, edge numbers), and
   ssgen_main runs on them with stdout sent to /dev/null (freopen) and ssgen's own stderr
   messages to /dev/null too (its stderr is renamed, so sanitizer reports still reach fd 2).
   `analyse` and `converge` read their FILE from FUZZ_FILE, which holds the bytes of the last
   argument (fuzz_prepare). Checks: no crash, no sanitizer report, no leak, exit status 0, 1
   or 2. Inputs asking for more work than FUZZ_POINTS and FUZZ_WORK allow are skipped (valid
   but too big for a fuzz loop). A failed check aborts.
   Build: clang -std=c99 -g -O1 -I. -fsanitize=fuzzer,address,undefined tests/fuzz_ssgen.c */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <stdint.h>
#include <math.h>

static FILE *fuzz_err;
#undef stderr
#define stderr fuzz_err
#define main ssgen_main
#include "examples/ssgen.c"
#undef main
#undef stderr


/* The dictionary: every sampler name of the library (filled in by LLVMFuzzerInitialize from
   ss_kind_name), then options and edge numbers. */
static const char *const words[] = {
    "--seed", "--format", "bin", "txt", "--stats", "--gl", "--help", "--list", "0", "1", "7",
    "1000", "0xFFFFFFFF", "2147483647", "2147483648", "-1", " 5", "\t5", "0x", "010",
    "f64", "u32", "--sets", "--spectrum", "--freq", "--png", "analyse", "converge",
    "--set-size", "--integrand", "--n", "--seeds", "--csv", "disc,gaussian", "2..5", "0.5 0.25\n",
    "# set\n", "0.1,0.2\r\n", "nan 1\n",
};
#define NWORDS (sizeof words / sizeof words[0])
static const char *dict[SS_KIND_COUNT + NWORDS];
static size_t ndict;

#define FUZZ_FILE "fuzz_ssgen.points" /* analyse's and converge's file: the last argument's bytes */
#define FUZZ_POINTS 30000.0            /* the most points an input may ask for */
#define FUZZ_WORK 30000000.0           /* the most periodogram terms (points x frequencies) */

/* Makes the arguments safe to run, reading them as ssgen's own parser does (its option table
   and number parsers): a FILE of analyse or converge becomes FUZZ_FILE, holding the bytes of
   the last argument; --csv writes to /dev/null. Returns 0 for an input to skip: valid but too
   much work for a fuzz loop (points, sets, sizes or seeds past FUZZ_POINTS, a periodogram past
   FUZZ_WORK). */
static int fuzz_prepare(int *argc, char **argv)
{
    int i, k, pos = 0, cmd = 0, spectrum = 0;
    double n = 0, sets = 1, seeds = 64, hi = 14, freq = 0;
    FILE *f;
    if (*argc > 1 && strcmp(argv[1], "analyse") == 0) cmd = 1;
    if (*argc > 1 && strcmp(argv[1], "converge") == 0) cmd = 2;
    if (cmd) { /* the last argument is the file's content */
        if (*argc < 3) return 1;
        f = fopen(FUZZ_FILE, "wb");
        if (!f) abort();
        fputs(argv[*argc - 1], f);
        fclose(f);
        argv[--*argc] = NULL;
    }
    for (i = cmd ? 2 : 1; i < *argc; ++i) {
        const char *a = argv[i];
        uint32_t v, lo, h;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0 || strcmp(a, "--list") == 0) return 1;
        for (k = 0; k < O_COUNT && strcmp(a, option_table[k].name) != 0; ++k) {}
        if (k < O_COUNT) {
            if (k == O_SPECTRUM) spectrum = 1;
            if (!option_table[k].value || i + 1 >= *argc) continue;
            ++i;
            if (k == O_CSV) argv[i] = (char *)"/dev/null";
            if (k == O_SETS && parse_u32(argv[i], &v)) sets = v;
            if (k == O_SEEDS && parse_u32(argv[i], &v)) seeds = v;
            if (k == O_FREQ && parse_u32(argv[i], &v)) freq = v;
            if (k == O_N && parse_range(argv[i], &lo, &h)) hi = h;
            continue;
        }
        if (a[0] == '-' && a[1] == '-') return 1; /* an unknown option stops it */
        ++pos;
        if (cmd == 0 && pos == 2 && parse_u32(a, &v)) n = v;
        if (cmd == 1 && pos == 1) argv[i] = (char *)FUZZ_FILE;
        if (cmd == 2 && pos == 1) {
            ss_kind kind;
            if (ss_kind_from_name(a, &kind) != SS_OK) argv[i] = (char *)FUZZ_FILE;
        }
    }
    if (cmd == 0) {
        double r = freq ? freq : 4.0 * sqrt(n) + 8;
        return n * sets <= FUZZ_POINTS && (!spectrum || n * sets * (r + 1) * (2 * r + 1) <= FUZZ_WORK);
    }
    if (cmd == 1) return !spectrum || (freq ? freq : 64) <= 64; /* the file: at most 511 bytes */
    return seeds * pow(2.0, hi + 1) <= FUZZ_POINTS;
}

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    int k;
    size_t w;
    (void)argc;
    (void)argv;
    for (k = 0; k < (int)SS_KIND_COUNT; ++k)
        if (ss_kind_name((ss_kind)k)) dict[ndict++] = ss_kind_name((ss_kind)k);
    for (w = 0; w < NWORDS; ++w) dict[ndict++] = words[w];
    fuzz_err = fopen("/dev/null", "w");
    if (!fuzz_err || !freopen("/dev/null", "w", stdout)) abort();
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char buf[512], *args[10];
    int argc = 1, r;
    size_t i, start = 0, len = size < sizeof buf - 1 ? size : sizeof buf - 1;
    memcpy(buf, data, len);
    buf[len] = 0;
    args[0] = (char *)"ssgen";
    for (i = 0; i <= len && argc < 9; ++i) {
        if (i == len || buf[i] == 0) {
            char *tok = buf + start;
            if (i - start == 1 && (unsigned char)tok[0] < 0x20) tok = (char *)dict[(unsigned char)tok[0] % ndict];
            args[argc++] = tok;
            start = i + 1;
        }
    }
    args[argc] = NULL;
    if (!fuzz_prepare(&argc, args)) return 0;
    r = ssgen_main(argc, args);
    if (r != 0 && r != 1 && r != 2) {
        fprintf(stderr, "fuzz_ssgen: exit status %d\n", r);
        abort();
    }
    return 0;
}
