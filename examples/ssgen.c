/* ssgen - write a stratsamp point set to stdout.

   usage: ssgen SAMPLER N [--seed S] [--gl] [--format txt|bin] [--stats]
          ssgen --list | --help

   SAMPLER: a name from ss_kind_name (--list prints those compiled in, one a line).
   N and S: decimal, or hexadecimal with an explicit 0x; no sign, no whitespace, no octal.
   txt (default): one point a line, "x y", each float printed with %.17g of its value widened
         to double, so that a double parser (strtod, numpy.loadtxt) reads back that float's
         exact value.
   bin: little-endian float32 pairs (stdout in binary mode on Windows).
   --gl: generate on the GPU through stratsamp_gl.h on a headless context: OSMesa, else EGL,
         loaded only then; the output is bit-identical to the CPU path.
   --stats: instead of points, name=value lines (see README).
   Bad input (an option given twice too): exit status 2, one line on stderr, nothing on
   stdout. A failure after the arguments were accepted (out of memory, a write error): exit
   status 1, one line on stderr, and no --stats output. A closed pipe (EPIPE) ends it quietly. */
#ifdef SSGEN_WITH_GL
#define _POSIX_C_SOURCE 200112L /* setenv (the GL path needs POSIX's dlopen anyway) */
#endif
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"

#ifdef SSGEN_WITH_GL
/* --gl: libOSMesa, else libEGL, loaded (dlopen) only when --gl is given */
#define STRATSAMP_GL_IMPLEMENTATION
#define STRATSAMP_GL_OSMESA
#define STRATSAMP_GL_EGL
#define STRATSAMP_GL_DLOPEN
#include "stratsamp_gl.h"
#endif

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <fcntl.h> /* _O_BINARY */
#include <io.h>    /* _setmode, _fileno */
#endif

#define SSGEN_SYNOPSIS "ssgen SAMPLER N [--seed S] [--gl] [--format txt|bin] [--stats]"

/* The names of the samplers compiled in, each after a space. */
static void put_names(FILE *f)
{
    int k;
    for (k = 0; k < (int)SS_KIND_COUNT; ++k)
        if (ss_kind_available((ss_kind)k)) fprintf(f, " %s", ss_kind_name((ss_kind)k));
}

static void usage_line(FILE *f)
{
    fputs("usage: " SSGEN_SYNOPSIS "; SAMPLER:", f);
    put_names(f);
    fputs(" (ssgen --help for more)\n", f);
}

/* The largest N this build can hold: ss_generate returns an int, and 2N floats must be
   addressable (2^29 - 1 with a 32-bit size_t). */
static uint32_t max_n(void)
{
    size_t m = ((size_t)-1) / (2u * sizeof(float));
    return m < 0x7fffffffu ? (uint32_t)m : 0x7fffffffu;
}

static void help(FILE *f)
{
    fputs("usage: " SSGEN_SYNOPSIS "\n"
          "       ssgen --list | --help\n"
          "  SAMPLER          one of:", f);
    put_names(f);
    fprintf(f, "\n"
               "  N                the number of points, 1 .. %lu\n"
               "  --seed S         a 32-bit seed (default 0); N and S are decimal, or hexadecimal\n"
               "                   with 0x (no sign, no whitespace, no octal)\n"
               "  --format txt     (default) one point a line, \"x y\", each float exactly (%%.17g)\n"
               "  --format bin     little-endian float32 pairs\n"
               "  --gl             generate on the GPU through stratsamp_gl.h%s\n"
               "  --stats          instead of points: n, l2star, centered, wraparound,\n"
               "                   min_distance, rho (one name=value a line)\n"
               "  --list           the samplers of this build, one a line\n",
            (unsigned long)max_n(),
#ifdef SSGEN_WITH_GL
            ""
#else
            " (not in this build)"
#endif
    );
}

/* One line on stderr, exit status 2. Control bytes of the argument are shown as \xNN (so a
   newline in it cannot make a second line), and a long one is cut. */
static int fail(const char *fmt, const char *arg)
{
    char shown[160];
    size_t j = 0;
    for (; *arg && j + 8 < sizeof shown; ++arg) {
        unsigned char c = (unsigned char)*arg;
        if (c < 0x20 || c == 0x7f) j += (size_t)snprintf(shown + j, sizeof shown - j, "\\x%02x", c);
        else shown[j++] = (char)c;
    }
    if (*arg) {
        memcpy(shown + j, "...", 3);
        j += 3;
    }
    shown[j] = 0;
    fputs("ssgen: ", stderr);
    fprintf(stderr, fmt, shown);
    fputc('\n', stderr);
    return 2;
}

/* After a failed write: one line on stderr (none for a closed pipe), exit status 1. */
static int write_error(int err)
{
    if (err != EPIPE) fprintf(stderr, "ssgen: write error: %s\n", err ? strerror(err) : "unknown");
    return 1;
}

/* Flushes stdout; 0, or the exit status of a write error. */
static int finish(void)
{
    errno = 0;
    if (fflush(stdout) != 0 || ferror(stdout)) return write_error(errno);
    return 0;
}

/* A decimal (or 0x hexadecimal) 32-bit unsigned number, the whole string: digits only, so
   no sign, no whitespace, and a leading 0 does not mean octal. */
static int parse_u32(const char *s, uint32_t *out)
{
    uint64_t v = 0;
    unsigned base = 10;
    if (!s) return 0;
    if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        base = 16;
        s += 2;
    }
    if (!*s) return 0;
    for (; *s; ++s) {
        unsigned d;
        if (*s >= '0' && *s <= '9') d = (unsigned)(*s - '0');
        else if (base == 16 && *s >= 'a' && *s <= 'f') d = (unsigned)(*s - 'a') + 10u;
        else if (base == 16 && *s >= 'A' && *s <= 'F') d = (unsigned)(*s - 'A') + 10u;
        else return 0;
        v = v * base + d;
        if (v > 0xffffffffu) return 0;
    }
    *out = (uint32_t)v;
    return 1;
}

static void put_le32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

/* 0, or the exit status of a write error. */
static int write_points(const float *xy, int n, int bin)
{
    int i;
    if (bin) {
        unsigned char buf[4096];
        size_t fill = 0;
#ifdef _WIN32
        /* text mode would turn every 0x0A byte into 0D 0A */
        if (_setmode(_fileno(stdout), _O_BINARY) == -1) return write_error(errno);
#endif
        for (i = 0; i < 2 * n; ++i) {
            uint32_t u;
            memcpy(&u, xy + i, 4);
            put_le32(buf + fill, u);
            fill += 4;
            if (fill == sizeof buf) {
                if (fwrite(buf, 1, fill, stdout) != fill) return write_error(errno);
                fill = 0;
            }
        }
        if (fill && fwrite(buf, 1, fill, stdout) != fill) return write_error(errno);
    } else {
        for (i = 0; i < n; ++i)
            if (printf("%.17g %.17g\n", (double)xy[2 * i], (double)xy[2 * i + 1]) < 0)
                return write_error(errno);
    }
    return finish();
}

#ifndef STRATSAMP_NO_ANALYSIS
static int write_stats(const float *xy, int n);
#endif

#ifdef SSGEN_WITH_GL
/* The points on a headless GL context. On failure one stderr line: the error, then the
   context's explanation (which path failed how, the GL version found, a shader's log). */
static int gl_generate(ss_kind kind, uint32_t seed, uint32_t n, float *xy)
{
    ssgl_context gl;
    const char *p;
    int r;
    if (!ssgl_has_generator(kind)) {
        fprintf(stderr, "ssgen: --gl: %s\n", ssgl_strerror(SSGL_ERR_KIND));
        return SSGL_ERR_KIND;
    }
    /* Mesa's EGL prints its own warnings when a driver fails to load: ours is the one line */
    setenv("EGL_LOG_LEVEL", "fatal", 0);
    r = ssgl_init_headless(&gl);
    if (r == SS_OK) r = ssgl_generate(&gl, kind, seed, n, xy, SSGL_AUTO);
    if (r < 0) {
        fprintf(stderr, "ssgen: --gl: %s", ssgl_strerror(r));
        if (ssgl_info_log(&gl)[0]) fputs(": ", stderr);
        for (p = ssgl_info_log(&gl); *p; ++p) fputc(*p == '\n' || *p == '\r' ? ' ' : *p, stderr);
        fputc('\n', stderr);
    }
    ssgl_release(&gl);
    return r;
}
#endif

int main(int argc, char **argv)
{
    ss_kind kind;
    uint32_t n = 0, seed = 0;
    int use_gl = 0, bin = 0, stats = 0, have_n = 0, i, r;
    unsigned seen = 0; /* the options given, one bit each: a second one is bad input */
    const char *sampler = NULL;
    float *xy;

    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        static const char *const once[] = {"--seed", "--format", "--gl", "--stats"};
        unsigned o;
        for (o = 0; o < sizeof once / sizeof once[0]; ++o)
            if (strcmp(a, once[o]) == 0) {
                if (seen & (1u << o)) return fail("%s is given twice", a);
                seen |= 1u << o;
            }
        if (strcmp(a, "--seed") == 0) {
            if (i + 1 >= argc) return fail("--seed needs a value", "");
            if (!parse_u32(argv[++i], &seed)) return fail("bad seed '%s' (a 32-bit unsigned number: decimal, or hexadecimal with 0x)", argv[i]);
        } else if (strcmp(a, "--format") == 0) {
            if (i + 1 >= argc) return fail("--format needs a value (txt or bin)", "");
            ++i;
            if (strcmp(argv[i], "txt") == 0) bin = 0;
            else if (strcmp(argv[i], "bin") == 0) bin = 1;
            else return fail("bad format '%s' (txt or bin)", argv[i]);
        } else if (strcmp(a, "--gl") == 0) {
            use_gl = 1;
        } else if (strcmp(a, "--stats") == 0) {
            stats = 1;
        } else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help(stdout);
            return finish();
        } else if (strcmp(a, "--list") == 0) {
            int k;
            for (k = 0; k < (int)SS_KIND_COUNT; ++k)
                if (ss_kind_available((ss_kind)k)) printf("%s\n", ss_kind_name((ss_kind)k));
            return finish();
        } else if (a[0] == '-' && a[1] == '-') {
            return fail("unknown option '%s'", a);
        } else if (!sampler) {
            sampler = a;
        } else if (!have_n) {
            if (!parse_u32(a, &n) || n == 0) return fail("bad N '%s' (a positive 32-bit count: decimal, or hexadecimal with 0x)", a);
            have_n = 1;
        } else {
            return fail("unexpected argument '%s'", a);
        }
    }
    if (!sampler || !have_n) {
        usage_line(stderr);
        return 2;
    }
    if (ss_kind_from_name(sampler, &kind) != SS_OK) return fail("unknown sampler '%s' (ssgen --list names them)", sampler);
    if (!ss_kind_available(kind)) return fail("sampler '%s' is not compiled into this build", sampler);
    if (stats && bin) return fail("--stats prints text; it cannot be combined with --format bin", "");
#ifdef STRATSAMP_NO_ANALYSIS
    if (stats) return fail("--stats is not available in this build", "");
#endif
#ifndef SSGEN_WITH_GL
    if (use_gl) return fail("--gl: this ssgen was built without GL (rebuild with GL=1; it needs dlopen)", "");
#endif
    /* the kind's own limit (ss_kind_max_n) and the build's before any allocation, so that the
       answer does not depend on the memory there is */
    if (n > ss_kind_max_n(kind) || n > max_n()) {
        uint32_t lim = ss_kind_max_n(kind) < max_n() ? ss_kind_max_n(kind) : max_n();
        fprintf(stderr, "ssgen: N is beyond the limit of %s%s (at most %lu)\n", sampler,
                lim == ss_kind_max_n(kind) ? "" : " in this build", (unsigned long)lim);
        return 2;
    }

    xy = (float *)malloc(2 * sizeof(float) * (size_t)n);
    if (!xy) {
        fprintf(stderr, "ssgen: out of memory for %lu points\n", (unsigned long)n);
        return 1;
    }
#ifdef SSGEN_WITH_GL
    if (use_gl) r = gl_generate(kind, seed, n, xy);
    else
#endif
        r = ss_generate(kind, seed, n, xy);
    if (r < 0) {
        free(xy);
#ifdef SSGEN_WITH_GL
        if (use_gl) return 2; /* gl_generate said why */
#endif
        fail("%s", ss_strerror(r));
        return r == SS_ERR_NOMEM ? 1 : 2; /* out of memory is not bad input */
    }
#ifndef STRATSAMP_NO_ANALYSIS
    if (stats) r = write_stats(xy, r);
    else
#endif
        r = write_points(xy, r, bin);
    free(xy);
    return r;
}

#ifndef STRATSAMP_NO_ANALYSIS
/* --stats: the discrepancies (as scipy.stats.qmc.discrepancy), the minimum distance in the
   unit square (not wrapping) and rho = min distance / sqrt(2 / (sqrt(3) n)). Every value is
   computed before the first line is printed, so a failure leaves stdout empty. */
static int write_stats(const float *xy, int n)
{
    static const char *const names[3] = {"l2star", "centered", "wraparound"};
    double *d = (double *)malloc(2 * sizeof(double) * (size_t)n), disc[3], md = 0.0;
    int i, r = 0;
    if (!d) {
        fprintf(stderr, "ssgen: out of memory for the statistics of %d points\n", n);
        return 1;
    }
    for (i = 0; i < 2 * n; ++i) d[i] = (double)xy[i];
    for (i = 0; i < 3 && r == 0; ++i) r = ss_discrepancy((ss_discrepancy_kind)i, d, (uint32_t)n, &disc[i]);
    if (r == 0) {
        r = ss_min_distance(d, (uint32_t)n, 0, &md);
        if (r == SS_ERR_COUNT) { /* one point: no pair */
            md = -1.0;
            r = 0;
        }
    }
    free(d);
    if (r) {
        fprintf(stderr, "ssgen: %s\n", ss_strerror(r));
        return 1;
    }
    printf("n=%d\n", n);
    for (i = 0; i < 3; ++i) printf("%s=%.17g\n", names[i], disc[i]);
    if (md < 0.0) printf("min_distance=inf\nrho=inf\n");
    else printf("min_distance=%.17g\nrho=%.17g\n", md, ss_rho(md, (uint32_t)n));
    return finish();
}
#endif
