/* ssgen when memory runs out: examples/ssgen.c is compiled in with its main renamed, its
   stdout and stderr sent to files, and every allocation (its own and the library's) counted.
   For each command below, each allocation in turn is made to fail: ssgen must exit 1 with
   exactly one line on stderr naming the failure, write nothing to stdout (no partial --stats
   lines) and free everything it took. Also: the "out of memory" message names N (not another
   argument), and the limit message names the real cap of this build (2^29 - 1 with a 32-bit
   size_t), which ss_generate agrees with. */
#include "check.h"
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static long t_fail_at = -1, t_calls, t_live;

static void *t_malloc(size_t n)
{
    if (t_calls++ == t_fail_at) return NULL;
    ++t_live;
    return malloc(n);
}

static void t_free(void *p)
{
    if (p) --t_live;
    free(p);
}

static FILE *t_out, *t_err;
#define STRATSAMP_MALLOC(sz) t_malloc(sz)
#define STRATSAMP_FREE(p) t_free(p)
#define malloc(n) t_malloc(n)
#define free(p) t_free(p)
#undef stdout
#undef stderr
#define stdout t_out
#define stderr t_err
#define printf(...) fprintf(t_out, __VA_ARGS__)
#define main ssgen_main
#include "examples/ssgen.c"
#undef main
#undef printf
#undef stderr
#undef stdout
#undef free
#undef malloc

#define OUT_FILE "test_ssgen_nomem.out"
#define ERR_FILE "test_ssgen_nomem.err"
#define PTS_FILE "test_ssgen_nomem.pts"
#define PTS_FILE_F64 "test_ssgen_nomem.f64"

/* The whole of a file, NUL-terminated, in buf (at most cap - 1 bytes); returns its length. */
static size_t slurp(const char *path, char *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    size_t len = 0;
    if (f) {
        len = fread(buf, 1, cap - 1, f);
        fclose(f);
    }
    buf[len] = 0;
    return len;
}

static size_t lines(const char *s)
{
    size_t k = 0;
    for (; *s; ++s) k += *s == '\n';
    return k;
}

/* Runs ssgen with argv (NULL-terminated) failing allocation number fail_at (-1: none).
   Returns the exit status; *calls gets the number of allocations it asked for. */
static int run(const char *const *argv, long fail_at, long *calls, char *out, char *err,
               size_t cap)
{
    char *args[16];
    int argc = 0, rc;
    while (argv[argc]) {
        args[argc] = (char *)argv[argc];
        ++argc;
    }
    args[argc] = NULL;
    t_fail_at = fail_at;
    t_calls = 0;
    t_live = 0;
    t_out = fopen(OUT_FILE, "wb");
    t_err = fopen(ERR_FILE, "wb");
    if (!t_out || !t_err) {
        CHECK(0, "cannot open %s / %s", OUT_FILE, ERR_FILE);
        return -1;
    }
    rc = ssgen_main(argc, args);
    fclose(t_out);
    fclose(t_err);
    *calls = t_calls;
    slurp(OUT_FILE, out, cap);
    slurp(ERR_FILE, err, cap);
    return rc;
}

static char out_buf[1 << 16], err_buf[4096], ref_buf[1 << 16];

static void every_failure(const char *const *argv, const char *label)
{
    long calls, f, n_alloc;
    int rc = run(argv, -1, &n_alloc, ref_buf, err_buf, sizeof ref_buf);
    CHECK(rc == 0 && err_buf[0] == 0 && ref_buf[0] != 0, "%s: runs (exit %d, stderr '%s')",
          label, rc, err_buf);
    CHECK(t_live == 0, "%s: %ld allocations not freed", label, t_live);
    CHECK(n_alloc >= 1, "%s: allocates", label);
    for (f = 0; f < n_alloc; ++f) {
        rc = run(argv, f, &calls, out_buf, err_buf, sizeof out_buf);
        CHECK(rc == 1, "%s, allocation %ld of %ld failing: exit %d, not 1", label, f + 1,
              n_alloc, rc);
        CHECK(out_buf[0] == 0, "%s, allocation %ld failing: %u bytes on stdout ('%.40s')",
              label, f + 1, (unsigned)strlen(out_buf), out_buf);
        CHECK(lines(err_buf) == 1 && strncmp(err_buf, "ssgen: ", 7) == 0 &&
                  strstr(err_buf, "out of memory") != NULL,
              "%s, allocation %ld failing: stderr '%s' (want one 'ssgen: ... out of memory' line)",
              label, f + 1, err_buf);
        CHECK(t_live == 0, "%s, allocation %ld failing: %ld allocations not freed", label,
              f + 1, t_live);
    }
    /* and afterwards the same output again */
    rc = run(argv, -1, &calls, out_buf, err_buf, sizeof out_buf);
    CHECK(rc == 0 && strcmp(out_buf, ref_buf) == 0, "%s: same output after the failures", label);
}

int main(void)
{
    static const char *const stats_random[] = {"ssgen", "random", "300", "--stats", NULL};
    static const char *const stats_fast[] = {"ssgen", "sobol", "1000", "--stats", NULL};
    static const char *const stats_poisson[] = {"ssgen", "poisson", "500", "--stats", NULL};
    static const char *const pts_halton[] = {"ssgen", "--seed", "9", "halton", "400", NULL};
    static const char *const pts_dartstrat[] = {"ssgen", "dartstrat", "700", NULL};
    static const char *const pts_pmj[] = {"ssgen", "pmj", "600", "--format", "txt", NULL};
    long calls;
    int rc;
    ss_kind k;

#ifndef STRATSAMP_NO_ANALYSIS
    every_failure(stats_random, "random 300 --stats");
    if (ss_kind_from_name("sobol", &k) == SS_OK && ss_kind_available(k))
        every_failure(stats_fast, "sobol 1000 --stats (the O(n log n) discrepancies)");
    if (ss_kind_from_name("poisson", &k) == SS_OK && ss_kind_available(k))
        every_failure(stats_poisson, "poisson 500 --stats");
#else
    (void)stats_random;
    (void)stats_fast;
    (void)stats_poisson;
#endif
    if (ss_kind_from_name("halton", &k) == SS_OK && ss_kind_available(k))
        every_failure(pts_halton, "--seed 9 halton 400");
    if (ss_kind_from_name("dartstrat", &k) == SS_OK && ss_kind_available(k))
        every_failure(pts_dartstrat, "dartstrat 700");
    if (ss_kind_from_name("pmj", &k) == SS_OK && ss_kind_available(k))
        every_failure(pts_pmj, "pmj 600");
#ifndef STRATSAMP_NO_ANALYSIS
    /* the prototyping paths: exact doubles, sets, the spectrum, analyse of a txt file with
       '# set' lines (70 sets: its buffers grow several times) and of a binary one, converge
       of kinds and of that file */
    {
        static const char *const f64_stats[] = {"ssgen", "random", "300", "--format", "f64", "--stats", NULL};
        static const char *const sets_spec[] = {"ssgen", "random", "200", "--sets", "3", "--stats",
                                                "--spectrum", "--freq", "16", NULL};
        static const char *const make_txt[] = {"ssgen", "random", "80", "--sets", "70", NULL};
        static const char *const make_f64[] = {"ssgen", "random", "300", "--format", "f64", NULL};
        static const char *const an_txt[] = {"ssgen", "analyse", PTS_FILE, "--spectrum", "--freq", "8", NULL};
        static const char *const an_f64[] = {"ssgen", "analyse", PTS_FILE_F64, "--format", "f64",
                                             "--set-size", "100", NULL};
        static const char *const cv_kinds[] = {"ssgen", "converge", "random", "--n", "2..6", "--seeds",
                                               "3", "--integrand", "disc,step", NULL};
        static const char *const cv_file[] = {"ssgen", "converge", PTS_FILE, "--csv", "-", NULL};
        every_failure(f64_stats, "random 300 --format f64 --stats");
        every_failure(sets_spec, "random 200 --sets 3 --stats --spectrum");
        rc = run(make_txt, -1, &calls, out_buf, err_buf, sizeof out_buf);
        CHECK(rc == 0 && rename(OUT_FILE, PTS_FILE) == 0, "random 80 --sets 70 > %s", PTS_FILE);
        rc = run(make_f64, -1, &calls, out_buf, err_buf, sizeof out_buf);
        CHECK(rc == 0 && rename(OUT_FILE, PTS_FILE_F64) == 0, "random 300 --format f64 > %s", PTS_FILE_F64);
        every_failure(an_txt, "analyse (70 txt sets) --spectrum");
        every_failure(an_f64, "analyse --format f64 --set-size 100");
        every_failure(cv_kinds, "converge random");
        every_failure(cv_file, "converge FILE");
        remove(PTS_FILE);
        remove(PTS_FILE_F64);
    }
#endif

    /* the message names N, wherever it stands among the arguments */
    {
        static const char *const a[] = {"ssgen", "--seed", "1", "random", "12345", NULL};
        rc = run(a, 0, &calls, out_buf, err_buf, sizeof out_buf);
        CHECK(rc == 1 && strstr(err_buf, "12345 points") != NULL && out_buf[0] == 0,
              "--seed 1 random 12345 without memory: exit %d, '%s'", rc, err_buf);
    }

    /* the limit: the number in the message is this build's cap, and ss_generate agrees */
    {
        size_t m = ((size_t)-1) / (2u * sizeof(float));
        unsigned long cap = m < 0x7fffffffu ? (unsigned long)m : 0x7fffffffUL, got = 0;
        char num[16];
        const char *p;
        const char *a[] = {"ssgen", "random", num, NULL};
        float probe[2];
        snprintf(num, sizeof num, "%lu", cap + 1u);
        rc = run(a, -1, &calls, out_buf, err_buf, sizeof out_buf);
        p = strstr(err_buf, "at most ");
        if (p) got = strtoul(p + 8, NULL, 10);
        CHECK(rc == 2 && out_buf[0] == 0 && lines(err_buf) == 1 && got == cap,
              "random %s: exit %d, '%s' (want exit 2 and 'at most %lu')", num, rc, err_buf, cap);
        CHECK(ss_generate(SS_RANDOM, 0, (uint32_t)(cap + 1u), probe) == SS_ERR_TOO_LARGE,
              "ss_generate refuses n = %lu", cap + 1u);
        CHECK(calls == 0, "the limit is checked before anything is allocated");
        printf("[ssgen_nomem] this build's cap: %lu points (size_t of %u bytes)\n", cap,
               (unsigned)sizeof(size_t));
    }
    remove(OUT_FILE);
    remove(ERR_FILE);
    return check_done("ssgen_nomem");
}
