/* ssgen - write a stratsamp point set to stdout; analyse any points file; draw points, spectra
   and error curves.

   usage: ssgen SAMPLER N [--seed S] [--sets M] [--gl] [--format txt|bin|f64|u32]
                [--stats] [--spectrum] [--freq R] [--png FILE]
          ssgen analyse FILE|- [--format txt|bin|f64|u32] [--set-size N] [--spectrum]
                [--freq R] [--png FILE]
          ssgen converge KIND|FILE[,KIND|FILE...] [--integrand NAME[,NAME...]] [--n LO..HI]
                [--seeds S] [--format txt|bin|f64|u32] [--csv FILE] [--png FILE]
          ssgen --list | --help

   SAMPLER: a name from ss_kind_name (--list prints those compiled in, one a line).
   N, S, M, R: decimal, or hexadecimal with an explicit 0x; no sign, no whitespace, no octal.
   Formats (every one is what `analyse` reads back):
     txt (default): one point a line, "x y", each float printed with %.17g of its value widened
           to double, so that a double parser (strtod, numpy.loadtxt) reads back that float's
           exact value;
     bin:  little-endian float32 pairs, no header (ss_generate's floats);
     f64:  little-endian IEEE binary64 pairs, no header (ss_generate_d's doubles, u / 2^32);
     u32:  little-endian uint32 pairs, no header (ss_generate_u32's words u, meaning u / 2^32).
   (stdout in binary mode on Windows.)
   --sets M: the sets of the seeds S, S+1, ..., S+M-1, one after another. With M > 1 a txt
         output puts a line "# set K seed S+K n COUNT" before each set, so each set's count is
         known; in the binary formats every set has N points (poisson and bridson, whose counts
         vary, take txt there).
   --gl: generate on the GPU through stratsamp_gl.h on a headless context: OSMesa, else EGL,
         loaded only then; the output is bit-identical to the CPU path.
   --stats: instead of points, name=value lines (see README): n, l2star (the square root of the
         L2-star discrepancy, as scipy's 'L2-star'), centered and wraparound (squared, as
         scipy's 'CD' and 'WD'), min_distance, rho; with M > 1 each set's block starts with
         set=K. They are computed from the values --format writes: the floats for txt and bin,
         the exact doubles for f64 and u32, so `ssgen ... --format F | ssgen analyse -
         --format F` prints the same bytes.
   --spectrum: the mean periodogram of the sets (|fx|, |fy| <= R; R default 4 sqrt(n), at
         most 2048 and less for large n, --freq R sets it): nu_eff= and oscillation= lines,
         then the radial power table "bin f/sqrt(n) power anisotropy" (# comment lines above).
   --png FILE: a picture of the first set (with --spectrum, the periodogram and the radial
         power beside it); stdout then gets only what --stats and --spectrum ask for.
   analyse: the --stats lines of any points file (FILE, or - for stdin) in one of the formats.
         Sets: in txt, the runs of points between lines starting with '#'; --set-size N cuts
         the points (any format) into sets of N. Blank lines and a txt header line of '#' are
         ignored; "x y", "x,y" and tabs are accepted. Bad files (a value outside [0,1) or not
         a number, a line that is not two numbers, a size that is not whole pairs, no points):
         exit 2 and one line.
   converge: the RMSE of each integrand's estimate against n (ss_integrate; default disc)
         over S sets (seeds 1..S, default 64) at n = 2^LO .. 2^HI (default 4..14), with the
         least-squares slope of log RMSE on log n printed, for kinds and for points files. A
         FILE item is one curve: its txt sets (between '#' lines) grouped by the power of two
         nearest their size, or, without '#' lines (and in the binary formats), S sets of each
         n = 2^LO .. 2^HI one after another, as `ssgen KIND 2^k --sets S` writes them.
         --csv FILE (- for stdout, instead of the table): source,integrand,n,points,sets,rmse,
         slope, one row per point of a curve (n: 2^k, or a file's mean set size).
   Every option at most once. Bad input: exit status 2, one line on stderr, nothing on stdout.
   A failure after the arguments were accepted (out of memory, a write error): exit status 1,
   one line on stderr, and no --stats output. A closed pipe (EPIPE) ends it quietly. */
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
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <fcntl.h> /* _O_BINARY */
#include <io.h>    /* _setmode, _fileno */
#endif

#if defined(SSGEN_WITH_PNG) && defined(STRATSAMP_NO_ANALYSIS)
#undef SSGEN_WITH_PNG /* the pictures are of the analysis */
#endif
#ifdef SSGEN_WITH_PNG
/* --png through stb_image_write (libstb-dev). Its buffers grow without a check for failure, so
   its allocator ends the program with ssgen's one line instead (the file is written only
   after the whole image is encoded: no partial file). */
static void *png_alloc(void *p, size_t bytes)
{
    void *q = realloc(p, bytes ? bytes : 1);
    if (!q) {
        fputs("ssgen: out of memory for the picture\n", stderr);
        exit(1);
    }
    return q;
}
#define STBIW_MALLOC(sz) png_alloc(NULL, sz)
#define STBIW_REALLOC(p, sz) png_alloc(p, sz)
#define STBIW_FREE(p) free(p)
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#include "raster.h"
#endif

#ifndef STRATSAMP_NO_ANALYSIS
#define SSGEN_MAX_R SS_PERIODOGRAM_MAX_R /* --freq at most */
#else
#define SSGEN_MAX_R 2048
#endif

#define SSGEN_SYNOPSIS "ssgen SAMPLER N [--seed S] [--sets M] [--gl] [--format txt|bin|f64|u32] [--stats] [--spectrum] [--freq R] [--png FILE]"
#define SSGEN_SYNOPSIS_ANALYSE "ssgen analyse FILE|- [--format txt|bin|f64|u32] [--set-size N] [--spectrum] [--freq R] [--png FILE]"
#define SSGEN_SYNOPSIS_CONVERGE "ssgen converge KIND|FILE[,KIND|FILE...] [--integrand NAME[,NAME...]] [--n LO..HI] [--seeds S] [--format F] [--csv FILE] [--png FILE]"

/* ---- formats ----------------------------------------------------------------------------- */

enum { FMT_TXT, FMT_BIN, FMT_F64, FMT_U32 };
static const char *const format_names[4] = {"txt", "bin", "f64", "u32"};
/* bytes of one point in each format's buffer (txt and bin hold floats) */
static const unsigned format_pair[4] = {8, 8, 16, 8};

static int format_from_name(const char *s)
{
    int f;
    for (f = 0; f < 4; ++f)
        if (strcmp(s, format_names[f]) == 0) return f;
    return -1;
}

/* ---- messages ---------------------------------------------------------------------------- */

/* The names of the samplers compiled in, each after a space. */
static void put_names(FILE *f)
{
    int k;
    for (k = 0; k < (int)SS_KIND_COUNT; ++k)
        if (ss_kind_available((ss_kind)k)) fprintf(f, " %s", ss_kind_name((ss_kind)k));
}

static void usage_line(FILE *f)
{
    fputs("usage: ssgen SAMPLER N [options] | ssgen analyse FILE|- [options] | ssgen converge "
          "KIND[,KIND...] [options]; SAMPLER:", f);
    put_names(f);
    fputs(" (ssgen --help for more)\n", f);
}

/* The largest N this build can hold: ss_generate returns an int, and 2N values of `pair` / 2
   bytes each must be addressable (2^29 - 1 floats with a 32-bit size_t). */
static uint32_t max_n_pair(unsigned pair)
{
    size_t m = ((size_t)-1) / pair;
    return m < 0x7fffffffu ? (uint32_t)m : 0x7fffffffu;
}
static uint32_t max_n(void) { return max_n_pair(2u * sizeof(float)); }

static void help(FILE *f)
{
    int i;
    fputs("usage: " SSGEN_SYNOPSIS "\n"
          "       " SSGEN_SYNOPSIS_ANALYSE "\n"
          "       " SSGEN_SYNOPSIS_CONVERGE "\n"
          "       ssgen --list | --help\n"
          "  SAMPLER, KIND    one of:", f);
    put_names(f);
    fprintf(f, "\n"
               "  N                the number of points, 1 .. %lu\n"
               "  --seed S         a 32-bit seed (default 0); N, S, M and R are decimal, or\n"
               "                   hexadecimal with 0x (no sign, no whitespace, no octal)\n"
               "  --sets M         the sets of seeds S .. S+M-1, one after another; txt puts\n"
               "                   \"# set K seed S+K n COUNT\" before each when M > 1\n"
               "  --format txt     (default) one point a line, \"x y\", each float exactly (%%.17g)\n"
               "  --format bin     little-endian float32 pairs, no header (ss_generate)\n"
               "  --format f64     little-endian float64 pairs, no header (ss_generate_d, u/2^32)\n"
               "  --format u32     little-endian uint32 pairs, no header (ss_generate_u32)\n"
               "  --gl             generate on the GPU through stratsamp_gl.h%s\n"
               "  --stats          instead of points: n, l2star (a square root, as scipy's\n"
               "                   L2-star), centered and wraparound (squared, as scipy's CD and\n"
               "                   WD), min_distance, rho (one name=value a line; set=K first\n"
               "                   when M > 1), from the values --format writes (floats for txt\n"
               "                   and bin, exact doubles for f64 and u32)\n"
               "  --spectrum       the sets' mean periodogram: nu_eff=, oscillation=, then the\n"
               "                   radial power table (bin f/sqrt(n) power anisotropy)\n"
               "  --freq R         the periodogram's half-width, 1 .. %d (default 4 sqrt(n),\n"
               "                   less for large n)\n"
               "  --png FILE       a picture of the first set (with --spectrum its periodogram\n"
               "                   and radial power beside it) instead of the points%s\n"
               "analyse: the --stats lines of a points file (- for stdin) in any format above;\n"
               "  sets are the txt runs between '#' lines, or --set-size N points each\n"
               "converge: RMSE of the estimate against n over S sets (seeds 1..S) at n = 2^LO ..\n"
               "  2^HI, and the slope of log RMSE on log n, for kinds and points files\n"
               "  --integrand F    one or more of:",
            (unsigned long)max_n(),
#ifdef SSGEN_WITH_GL
            "",
#else
            " (not in this build)",
#endif
            SSGEN_MAX_R,
#ifdef SSGEN_WITH_PNG
            ""
#else
            " (not in this build: it needs stb_image_write.h, libstb-dev)"
#endif
    );
#ifndef STRATSAMP_NO_ANALYSIS
    for (i = 0; i < (int)SS_INT_COUNT; ++i) fprintf(f, " %s", ss_integrand_name((ss_integrand)i));
#else
    (void)i;
#endif
    fputs(" (default disc)\n"
          "  --n LO..HI       the sizes 2^LO .. 2^HI, 0 <= LO <= HI <= 30 (default 4..14)\n"
          "  --seeds S        sets per size (default 64)\n"
          "  --csv FILE       source,integrand,n,points,sets,rmse,slope (- : stdout)\n"
          "  a FILE curve: its txt sets grouped by the nearest power of two, or S sets of\n"
          "  each 2^LO .. 2^HI one after another (binary formats, txt without '#' lines)\n"
          "  --list           the samplers of this build, one a line\n",
          f);
}

/* The argument as shown in a message: control bytes as \xNN (so a newline in it cannot make a
   second line), and a long one cut. */
static const char *shown(const char *arg, char *buf, size_t cap)
{
    size_t j = 0;
    for (; *arg && j + 8 < cap; ++arg) {
        unsigned char c = (unsigned char)*arg;
        if (c < 0x20 || c == 0x7f) j += (size_t)snprintf(buf + j, cap - j, "\\x%02x", c);
        else buf[j++] = (char)c;
    }
    if (*arg) {
        memcpy(buf + j, "...", 3);
        j += 3;
    }
    buf[j] = 0;
    return buf;
}

/* One line on stderr; returns status. */
static int say(int status, const char *fmt, const char *arg)
{
    char buf[160];
    fputs("ssgen: ", stderr);
    fprintf(stderr, fmt, shown(arg, buf, sizeof buf));
    fputc('\n', stderr);
    return status;
}

/* One line on stderr, exit status 2. */
static int fail(const char *fmt, const char *arg) { return say(2, fmt, arg); }

static int out_of_memory(const char *what) { return say(1, "out of memory for %s", what); }

/* malloc(count * size), or NULL where the product does not fit a size_t (a 32-bit one) */
static void *alloc_array(size_t count, size_t size)
{
    return size && count > ((size_t)-1) / size ? NULL : malloc(count * size);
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

/* "LO..HI", two such numbers with LO <= HI <= 30 */
static int parse_range(const char *s, uint32_t *lo, uint32_t *hi)
{
    char a[24];
    const char *dots = strstr(s, "..");
    size_t k;
    if (!dots || (k = (size_t)(dots - s)) == 0 || k >= sizeof a) return 0;
    memcpy(a, s, k);
    a[k] = 0;
    return parse_u32(a, lo) && parse_u32(dots + 2, hi) && *lo <= *hi && *hi <= 30u;
}

static void put_le32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

#ifndef STRATSAMP_NO_ANALYSIS
static uint32_t get_le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}
#endif

/* ---- writing points ---------------------------------------------------------------------- */

/* n points of buf (floats for txt and bin, doubles for f64, words for u32) in the format; 0,
   or the exit status of a write error. */
static int write_points(const void *buf, int n, int fmt)
{
    size_t i, m = 2u * (size_t)n;
    if (fmt != FMT_TXT) {
        unsigned char out[4096];
        size_t fill = 0;
        for (i = 0; i < m; ++i) {
            if (fmt == FMT_F64) {
                uint64_t u;
                memcpy(&u, (const double *)buf + i, 8);
                put_le32(out + fill, (uint32_t)u);
                put_le32(out + fill + 4, (uint32_t)(u >> 32));
                fill += 8;
            } else {
                uint32_t u;
                memcpy(&u, (const uint32_t *)buf + i, 4); /* a float's bits, or a word */
                put_le32(out + fill, u);
                fill += 4;
            }
            if (fill == sizeof out) {
                if (fwrite(out, 1, fill, stdout) != fill) return write_error(errno);
                fill = 0;
            }
        }
        if (fill && fwrite(out, 1, fill, stdout) != fill) return write_error(errno);
    } else {
        const float *xy = (const float *)buf;
        for (i = 0; i < (size_t)n; ++i)
            if (printf("%.17g %.17g\n", (double)xy[2 * i], (double)xy[2 * i + 1]) < 0)
                return write_error(errno);
    }
    return 0;
}

#ifdef SSGEN_WITH_GL
/* --gl: a headless GL context, opened once for all the sets. On failure one stderr line: the
   error, then the context's explanation (which path failed how, the GL version found, a
   shader's log). */
static int gl_report(ssgl_context *gl, int r)
{
    const char *p;
    fprintf(stderr, "ssgen: --gl: %s", ssgl_strerror(r));
    if (ssgl_info_log(gl)[0]) fputs(": ", stderr);
    for (p = ssgl_info_log(gl); *p; ++p) fputc(*p == '\n' || *p == '\r' ? ' ' : *p, stderr);
    fputc('\n', stderr);
    return r;
}

static int gl_open(ssgl_context *gl, ss_kind kind)
{
    int r;
    memset(gl, 0, sizeof *gl);
    if (!ssgl_has_generator(kind)) {
        fprintf(stderr, "ssgen: --gl: %s\n", ssgl_strerror(SSGL_ERR_KIND));
        return SSGL_ERR_KIND;
    }
    /* Mesa's EGL prints its own warnings when a driver fails to load: ours is the one line */
    setenv("EGL_LOG_LEVEL", "fatal", 0);
    r = ssgl_init_headless(gl);
    if (r < 0) {
        gl_report(gl, r);
        ssgl_release(gl);
    }
    return r;
}
#endif

/* One set in the format's representation: floats (txt, bin), doubles (f64), words (u32).
   Returns the count or a negative error code (already reported for --gl). */
static int generate(void *gl, ss_kind kind, uint32_t seed, uint32_t n, int fmt, void *buf)
{
    int r;
#ifdef SSGEN_WITH_GL
    if (gl) {
        ssgl_context *ctx = (ssgl_context *)gl;
        size_t i;
        if (fmt == FMT_TXT || fmt == FMT_BIN) r = ssgl_generate(ctx, kind, seed, n, (float *)buf, SSGL_AUTO);
        else r = ssgl_generate_u32(ctx, kind, seed, n, (uint32_t *)buf, SSGL_AUTO);
        if (r < 0) return gl_report(ctx, r);
        if (fmt == FMT_F64) /* widen the words from the end, as ss_generate_d does */
            for (i = 2u * (size_t)r; i-- > 0;) ((double *)buf)[i] = ss_to_double(((uint32_t *)buf)[i]);
        return r;
    }
#else
    (void)gl;
#endif
    if (fmt == FMT_F64) r = ss_generate_d(kind, seed, n, (double *)buf);
    else if (fmt == FMT_U32) r = ss_generate_u32(kind, seed, n, (uint32_t *)buf);
    else r = ss_generate(kind, seed, n, (float *)buf);
    return r;
}

#ifndef STRATSAMP_NO_ANALYSIS
/* The points of buf (in fmt's representation) as doubles in d; d may be buf for f64. */
static void to_doubles(const void *buf, size_t n, int fmt, double *d)
{
    size_t i;
    if (fmt == FMT_F64) {
        if ((const void *)d != buf) memcpy(d, buf, 16u * n);
    } else if (fmt == FMT_U32) {
        for (i = 0; i < 2u * n; ++i) d[i] = ss_to_double(((const uint32_t *)buf)[i]);
    } else {
        for (i = 0; i < 2u * n; ++i) d[i] = (double)((const float *)buf)[i];
    }
}


/* ---- analysis: --stats, --spectrum, --png ------------------------------------------------ */

typedef struct analysis {
    int stats, spectrum;   /* what stdout gets */
    const char *png;       /* the picture's file, or NULL */
    char title[160];       /* the picture's title */
    uint32_t nsets, added; /* sets expected, sets added */
    double *st;            /* per set: n, l2star, centered, wraparound, min_distance (-1: no pair), rho */
    int r;                 /* the periodogram's half-width */
    double *pg;            /* (2r+1)^2: the sum of the sets' periodograms */
    double count;          /* points of all sets */
    double *first;         /* the first set (the picture) */
    uint32_t first_n;
} analysis;

static void an_free(analysis *a) /* safe twice */
{
    free(a->st);
    free(a->pg);
    free(a->first);
    a->st = a->pg = a->first = NULL;
}

/* The periodogram's default half-width for sets of about n points: 4 sqrt(n), 8 .. 2048, and
   less where one set would cost more than 2^30 terms n (r+1)(2r+1). */
static int default_freq(double n)
{
    int r = (int)floor(4.0 * sqrt(n) + 0.5);
    if (r < 8) r = 8;
    if (r > SS_PERIODOGRAM_MAX_R) r = SS_PERIODOGRAM_MAX_R;
    while (r > 8 && n * (r + 1.0) * (2.0 * r + 1.0) > 1073741824.0) --r;
    return r;
}

/* Room for nsets sets of up to n_first points in the first; freq 0: the default for sets of
   n_mean points. 0, or the exit status of a failure (reported). */
static int an_begin(analysis *a, uint32_t nsets, uint32_t n_first, double n_mean, uint32_t freq)
{
    a->nsets = nsets;
    a->added = 0;
    a->count = 0;
    a->st = NULL;
    a->pg = NULL;
    a->first = NULL;
    a->first_n = 0;
    if (a->stats && !(a->st = (double *)alloc_array(nsets, 6u * sizeof(double))))
        return out_of_memory("the statistics");
    if (a->spectrum) {
        size_t w;
        a->r = freq ? (int)freq : default_freq(n_mean);
        w = 2u * (size_t)a->r + 1u;
        a->pg = (double *)malloc(w * w * sizeof(double)); /* malloc only: see grow() */
        if (!a->pg) {
            an_free(a);
            return out_of_memory("the spectrum");
        }
        memset(a->pg, 0, w * w * sizeof(double));
    }
    if (a->png && !(a->first = (double *)alloc_array(n_first, 16u))) {
        an_free(a);
        return out_of_memory("the picture");
    }
    return 0;
}

/* Adds one set of n points (doubles in [0,1)). 0, or the exit status of a failure. */
static int an_add(analysis *a, const double *xy, uint32_t n)
{
    int i, r = 0;
    if (a->st) {
        double *s = a->st + 6u * (size_t)a->added, md = 0.0;
        for (i = 0; i < 3 && r == 0; ++i) r = ss_discrepancy((ss_discrepancy_kind)i, xy, n, &s[1 + i]);
        if (r == 0) {
            r = ss_min_distance(xy, n, 0, &md);
            if (r == SS_ERR_COUNT) { /* one point: no pair */
                md = -1.0;
                r = 0;
            }
        }
        s[0] = n;
        s[4] = md;
        s[5] = md < 0.0 ? 0.0 : ss_rho(md, n);
    }
    if (r == 0 && a->pg) r = ss_periodogram_add(xy, n, a->r, a->pg);
    if (r) {
        if (r == SS_ERR_NOMEM) return out_of_memory("the statistics");
        return say(1, "%s", ss_strerror(r));
    }
    if (a->first && a->added == 0) {
        memcpy(a->first, xy, 16u * (size_t)n);
        a->first_n = n;
    }
    a->count += n;
    ++a->added;
    return 0;
}

#ifdef SSGEN_WITH_PNG
static unsigned grey(double v)
{
    int g = (int)(255.0 * (v < 0 ? 0 : v > 1 ? 1 : v));
    return (unsigned)(g << 16 | g << 8 | g);
}

/* Upper-case copy (the font has no lower case) cut to fit `cap` bytes. */
static void caption(char *dst, size_t cap, const char *src)
{
    size_t i;
    for (i = 0; src[i] && i + 1 < cap; ++i) dst[i] = src[i] >= 'a' && src[i] <= 'z' ? (char)(src[i] - 32) : src[i];
    dst[i] = 0;
}

static int png_write(const char *path, const image *im)
{
    errno = 0;
    if (!stbi_write_png(path, im->w, im->h, 3, im->px, 3 * im->w)) {
        char buf[160];
        fprintf(stderr, "ssgen: cannot write %s: %s\n", shown(path, buf, sizeof buf),
                errno ? strerror(errno) : "stb_image_write failed");
        return 1;
    }
    return 0;
}

/* The picture: the first set in a 512-pixel square; with the spectrum, the mean periodogram
   (DC removed, power 0..2 as black..white, so white noise is mid grey) and the radial power
   (clamped to 0..3, the line at 1: white noise) beside it. */
static int an_picture(const analysis *a, const double *mean, double nu, double osc)
{
    const int P = 512, X0 = 20, Y0 = 40;
    int w = a->pg ? 1554 : X0 + P + 20, h = Y0 + P + 40, i, j, dot;
    image im;
    char buf[200];
    if (!img_new(&im, w, h)) return out_of_memory("the picture");
    dot = (int)floor(P / sqrt((double)(a->first_n > 0 ? a->first_n : 1)) / 5.0);
    if (dot < 1) dot = 1;
    if (dot > 4) dot = 4;
    for (i = 0; i < (int)a->first_n; ++i) {
        int x = X0 + (int)(a->first[2 * i] * P), y = Y0 + P - 1 - (int)(a->first[2 * i + 1] * P);
        img_rect(&im, x - dot / 2, y - dot / 2, x - dot / 2 + dot - 1, y - dot / 2 + dot - 1, 0x000000);
    }
    img_line(&im, X0 - 1, Y0 - 1, X0 + P, Y0 - 1, 0x000000, 1);
    img_line(&im, X0 - 1, Y0 + P, X0 + P, Y0 + P, 0x000000, 1);
    img_line(&im, X0 - 1, Y0 - 1, X0 - 1, Y0 + P, 0x000000, 1);
    img_line(&im, X0 + P, Y0 - 1, X0 + P, Y0 + P, 0x000000, 1);
    caption(buf, sizeof buf, a->title);
    draw_text(&im, X0, Y0 - 20, buf, 0x000000, 1);
    if (a->pg) {
        const int R = a->r, W = 2 * R + 1, PX = X0 + P + 20;
        double n = a->count / a->added;
        axes ax;
        series s;
        double one[2] = {1.0, 1.0}, xs[2], *fx = (double *)malloc(2u * sizeof(double) * ((size_t)R + 1u)), *my;
        if (!fx) {
            free(im.px);
            return out_of_memory("the picture");
        }
        my = fx + R + 1;
        for (j = 0; j < P; ++j)
            for (i = 0; i < P; ++i) {
                int gx = i * W / P, gy = (P - 1 - j) * W / P;
                double v = (gx == R && gy == R) ? 0.0 : a->pg[(size_t)gy * W + gx] / a->added / 2.0;
                img_set(&im, PX + i, Y0 + j, grey(v));
            }
        snprintf(buf, sizeof buf, "PERIODOGRAM, %lu SET%s, |F| <= %d", (unsigned long)a->added,
                 a->added == 1 ? "" : "S", R);
        draw_text(&im, PX, Y0 - 20, buf, 0x000000, 1);
        ax.x = PX + P + 70;
        ax.y = Y0;
        ax.w = 400;
        ax.h = P - 40;
        ax.logx = ax.logy = 0;
        ax.x0 = 0;
        ax.x1 = R / sqrt(n);
        ax.y0 = 0;
        ax.y1 = 3;
        draw_axes(&im, &ax, "RADIAL POWER", "FREQUENCY / SQRT(N)", "POWER");
        xs[0] = 0;
        xs[1] = ax.x1;
        s.name = "white noise";
        s.color = 0x999999;
        s.n = 2;
        s.x = xs;
        s.y = one;
        draw_series(&im, &ax, &s);
        for (i = 0; i <= R; ++i) {
            fx[i] = i / sqrt(n);
            my[i] = mean[i] > 3 ? 3 : mean[i];
        }
        s.color = 0x1f77b4;
        s.n = R;
        s.x = fx + 1;
        s.y = my + 1;
        draw_series(&im, &ax, &s);
        snprintf(buf, sizeof buf, "NU_EFF %.3f  OSCILLATION %.2f", nu, osc);
        draw_text(&im, ax.x + 10, ax.y + 10, buf, 0x000000, 1);
        free(fx);
    }
    i = png_write(a->png, &im);
    free(im.px);
    return i;
}
#endif

/* After the last set: the picture, then stdout (nothing is printed when anything failed).
   Frees a. 0, or an exit status. */
static int an_finish(analysis *a)
{
    static const char *const names[3] = {"l2star", "centered", "wraparound"};
    double *mean = NULL, *an = NULL, nu = 0, osc = 0, n = a->added ? a->count / a->added : 1;
    uint32_t k;
    int i, r = 0;
    if (a->pg) {
        size_t w = 2u * (size_t)a->r + 1u, j;
        double *p = (double *)malloc(w * w * sizeof(double));
        mean = (double *)malloc(2u * ((size_t)a->r + 1u) * sizeof(double));
        if (!p || !mean) {
            free(p);
            free(mean);
            an_free(a);
            return out_of_memory("the spectrum");
        }
        an = mean + a->r + 1;
        for (j = 0; j < w * w; ++j) p[j] = a->pg[j] / a->added;
        r = ss_radial_power(p, a->r, mean, an);
        if (r == 0) r = ss_spectral_stats(p, a->r, (uint32_t)floor(n + 0.5), &nu, &osc);
        free(p);
        if (r) {
            free(mean);
            an_free(a);
            return r == SS_ERR_NOMEM ? out_of_memory("the spectrum") : say(1, "%s", ss_strerror(r));
        }
    }
#ifdef SSGEN_WITH_PNG
    if (a->png && (r = an_picture(a, mean, nu, osc)) != 0) {
        free(mean);
        an_free(a);
        return r;
    }
#endif
    for (k = 0; a->st && k < a->added; ++k) {
        const double *s = a->st + 6u * (size_t)k;
        if (a->nsets > 1) printf("set=%lu\n", (unsigned long)k);
        printf("n=%lu\n", (unsigned long)s[0]);
        for (i = 0; i < 3; ++i) printf("%s=%.17g\n", names[i], s[1 + i]);
        if (s[4] < 0.0) printf("min_distance=inf\nrho=inf\n");
        else printf("min_distance=%.17g\nrho=%.17g\n", s[4], s[5]);
    }
    if (a->pg) {
        printf("nu_eff=%.17g\noscillation=%.17g\n", nu, osc);
        printf("# radial power (ss_radial_power) of the mean periodogram of %lu set%s, mean n %.17g,"
               " |fx|, |fy| <= %d: bin b holds b - 1/2 <= |f| < b + 1/2\n"
               "# bin f/sqrt(n) power anisotropy\n",
               (unsigned long)a->added, a->added == 1 ? "" : "s", n, a->r);
        for (i = 1; i <= a->r; ++i) printf("%d %.9g %.9g %.9g\n", i, i / sqrt(n), mean[i], an[i]);
    }
    free(mean);
    an_free(a);
    return finish();
}
#endif /* STRATSAMP_NO_ANALYSIS */

/* ---- reading points files ---------------------------------------------------------------- */
#ifndef STRATSAMP_NO_ANALYSIS

typedef struct points {
    double *xy;       /* every point of the file, interleaved */
    size_t n;         /* points */
    size_t *start;    /* set k: points start[k] .. start[k+1]-1; start[nsets] = n */
    size_t nsets;
    int marked;       /* 1 when txt '#' lines cut the sets */
} points;

static void points_free(points *p)
{
    free(p->xy);
    free(p->start);
    p->xy = NULL;
    p->start = NULL;
}

/* A larger copy of a buffer (malloc, copy, free: every allocation stays a malloc); the old
   one is freed either way. */
static void *grow(void *old, size_t used, size_t bytes)
{
    void *p = malloc(bytes);
    if (p && used) memcpy(p, old, used);
    free(old);
    return p;
}

/* One line about a bad file, exit status 2: "ssgen: FILE[:LINE]: what". */
static int bad_file(const char *path, unsigned long line, const char *what)
{
    char buf[160];
    shown(path, buf, sizeof buf);
    if (line) fprintf(stderr, "ssgen: %s:%lu: %s\n", buf, line, what);
    else fprintf(stderr, "ssgen: %s: %s\n", buf, what);
    return 2;
}

/* A coordinate in [0,1) (or -0), decided on the bits so that -ffast-math cannot drop the NaN
   test. */
static int in_unit(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u < ((uint64_t)0x3ff00000u << 32) || u == ((uint64_t)0x80000000u << 32);
}

/* The whole file (or stdin) in *data, NUL-terminated; 0 or an exit status. */
static int read_whole(const char *path, char **data, size_t *len)
{
    FILE *f;
    size_t cap = 1 << 16, got;
    char *b;
    int err;
    if (strcmp(path, "-") == 0) {
        f = stdin;
#ifdef _WIN32
        _setmode(_fileno(stdin), _O_BINARY);
#endif
    } else {
        errno = 0;
        f = fopen(path, "rb");
        if (!f) return bad_file(path, 0, errno ? strerror(errno) : "cannot open");
    }
    b = (char *)malloc(cap);
    *len = 0;
    errno = 0;
    while (b) {
        got = fread(b + *len, 1, cap - 1 - *len, f);
        *len += got;
        if (*len < cap - 1) break;
        if (cap > ((size_t)-1) / 2) {
            free(b);
            b = NULL;
            break;
        }
        b = (char *)grow(b, *len, 2 * cap);
        cap *= 2;
    }
    err = ferror(f) ? (errno ? errno : -1) : 0;
    if (f != stdin) fclose(f);
    if (!b) return out_of_memory("the points file");
    if (err) {
        free(b);
        return bad_file(path, 0, err > 0 ? strerror(err) : "read error");
    }
    b[*len] = 0;
    *data = b;
    return 0;
}

/* Appends a point; 0 or an exit status. */
static int push_point(points *p, size_t *cap, double x, double y)
{
    if (p->n == *cap) {
        size_t c = *cap ? 2 * *cap : 4096;
        if (c > ((size_t)-1) / 16u) return out_of_memory("the points file");
        p->xy = (double *)grow(p->xy, 16u * p->n, 16u * c);
        if (!p->xy) return out_of_memory("the points file");
        *cap = c;
    }
    p->xy[2 * p->n] = x;
    p->xy[2 * p->n + 1] = y;
    ++p->n;
    return 0;
}

static int push_set(points *p, size_t *cap, size_t start)
{
    if (p->nsets + 1 >= *cap) {
        size_t c = *cap ? 2 * *cap : 64;
        p->start = (size_t *)grow(p->start, sizeof(size_t) * p->nsets, sizeof(size_t) * c);
        if (!p->start) return out_of_memory("the points file");
        *cap = c;
    }
    p->start[p->nsets++] = start;
    return 0;
}

static int value_error(const char *path, unsigned long line, size_t point, int axis, double v)
{
    char what[120];
    if (v != v) snprintf(what, sizeof what, "point %lu: %c is not a number", (unsigned long)point, axis ? 'y' : 'x');
    else snprintf(what, sizeof what, "point %lu: %c = %.17g is outside [0,1)", (unsigned long)point, axis ? 'y' : 'x', v);
    return bad_file(path, line, what);
}

/* txt: "x y" a line (spaces, tabs or one comma between; CR LF accepted); '#' lines cut sets. */
static int parse_txt(const char *path, const char *s, size_t len, points *p, int cut)
{
    size_t cap = 0, scap = 0, i = 0;
    unsigned long line = 0;
    size_t set_begin = 0;
    int r = 0;
    while (i < len && r == 0) {
        const char *l = s + i, *e = memchr(l, '\n', len - i), *q;
        size_t ll = e ? (size_t)(e - l) : len - i;
        double v[2];
        int c;
        char *end;
        i += ll + 1;
        ++line;
        q = l;
        while (q < l + ll && (*q == ' ' || *q == '\t')) ++q;
        if (q == l + ll || (*q == '\r' && q + 1 == l + ll)) continue; /* blank */
        if (*q == '#') {
            if (cut && p->n > set_begin) {
                r = push_set(p, &scap, set_begin);
                set_begin = p->n;
                p->marked = 1;
            }
            continue;
        }
        for (c = 0; c < 2; ++c) {
            if (c == 1) {
                while (q < l + ll && (*q == ' ' || *q == '\t')) ++q;
                if (q < l + ll && *q == ',') ++q;
                while (q < l + ll && (*q == ' ' || *q == '\t')) ++q;
            }
            /* strtod skips whitespace, newlines included: the number must start here */
            if (q >= l + ll || *q == ' ' || *q == '\t' || *q == '\r' || *q == '\n' || *q == '\v' || *q == '\f') break;
            v[c] = strtod(q, &end);
            if (end == q || end > l + ll) break;
            q = end;
            if (c == 0 && q < l + ll && *q != ' ' && *q != '\t' && *q != ',') break;
        }
        while (c == 2 && q < l + ll && (*q == ' ' || *q == '\t' || *q == '\r')) ++q;
        if (c < 2 || q != l + ll) {
            if (memchr(s, 0, len)) return bad_file(path, line, "not text: a binary points file needs --format bin, f64 or u32");
            return bad_file(path, line, "expected two numbers, \"x y\"");
        }
        for (c = 0; c < 2; ++c)
            if (!in_unit(v[c])) return value_error(path, line, p->n, c, v[c]);
        r = push_point(p, &cap, v[0], v[1]);
    }
    if (r == 0 && cut && p->n > set_begin) r = push_set(p, &scap, set_begin);
    if (r == 0) { /* the end mark, start[nsets] = n */
        r = push_set(p, &scap, p->n);
        --p->nsets;
    }
    return r;
}

/* The binary formats: whole pairs, every value in [0,1). */
static int parse_bin(const char *path, const unsigned char *s, size_t len, int fmt, points *p)
{
    size_t pair = format_pair[fmt], i, m;
    char what[160];
    if (len % pair) {
        snprintf(what, sizeof what, "%lu bytes is not a whole number of %s pairs (%u bytes each): truncated?",
                 (unsigned long)len, fmt == FMT_BIN ? "float32" : fmt == FMT_F64 ? "float64" : "uint32", (unsigned)pair);
        return bad_file(path, 0, what);
    }
    m = len / pair;
    if (m > ((size_t)-1) / 16u || !(p->xy = (double *)malloc(16u * (m ? m : 1)))) return out_of_memory("the points file");
    for (i = 0; i < 2 * m; ++i) {
        double v;
        if (fmt == FMT_U32) {
            v = ss_to_double(get_le32(s + 4 * i));
        } else if (fmt == FMT_BIN) {
            uint32_t u = get_le32(s + 4 * i);
            float f;
            memcpy(&f, &u, 4);
            v = (double)f;
        } else {
            uint64_t u = (uint64_t)get_le32(s + 8 * i) | (uint64_t)get_le32(s + 8 * i + 4) << 32;
            memcpy(&v, &u, 8);
        }
        if (!in_unit(v)) return value_error(path, 0, i / 2, (int)(i & 1), v);
        p->xy[i] = v;
    }
    p->n = m;
    p->start = (size_t *)malloc(2 * sizeof(size_t));
    if (!p->start) return out_of_memory("the points file");
    p->start[0] = 0;
    p->start[1] = m;
    p->nsets = 1;
    return 0;
}

/* Reads a points file into p: its sets cut by '#' lines (txt), or one set. set_size > 0 cuts
   every format into sets of that many points instead. 0 or an exit status. */
static int read_points(const char *path, int fmt, uint32_t set_size, points *p)
{
    char *data = NULL, what[160];
    size_t len = 0, k;
    int r;
    memset(p, 0, sizeof *p);
    r = read_whole(path, &data, &len);
    if (r) return r;
    if (fmt == FMT_TXT) r = parse_txt(path, data, len, p, set_size == 0);
    else r = parse_bin(path, (const unsigned char *)data, len, fmt, p);
    free(data);
    if (r == 0 && p->n == 0) r = bad_file(path, 0, "no points");
    if (r == 0 && set_size) {
        if (p->n % set_size) {
            snprintf(what, sizeof what, "%lu points are not a whole number of sets of --set-size %lu",
                     (unsigned long)p->n, (unsigned long)set_size);
            r = bad_file(path, 0, what);
        } else {
            size_t *st;
            p->nsets = p->n / set_size;
            st = (size_t *)alloc_array(p->nsets + 1, sizeof(size_t));
            if (!st) r = out_of_memory("the points file");
            else {
                for (k = 0; k <= p->nsets; ++k) st[k] = k * set_size;
                free(p->start);
                p->start = st;
            }
        }
    }
    for (k = 0; r == 0 && k < p->nsets; ++k)
        if (p->start[k + 1] - p->start[k] > 0x7fffffffu) r = bad_file(path, 0, "a set of more than 2^31 - 1 points");
    if (r) points_free(p);
    return r;
}

#endif /* STRATSAMP_NO_ANALYSIS */

/* ---- the options ------------------------------------------------------------------------- */

enum { CMD_GEN = 1, CMD_ANALYSE = 2, CMD_CONVERGE = 4 };
enum { O_SEED, O_SETS, O_GL, O_FORMAT, O_STATS, O_SPECTRUM, O_FREQ, O_PNG, O_SETSIZE,
       O_INTEGRAND, O_N, O_SEEDS, O_CSV, O_COUNT };
static const struct option_info {
    const char *name;
    int value;    /* takes a value */
    int commands; /* the commands it belongs to */
} option_table[O_COUNT] = {
    {"--seed", 1, CMD_GEN},
    {"--sets", 1, CMD_GEN},
    {"--gl", 0, CMD_GEN},
    {"--format", 1, CMD_GEN | CMD_ANALYSE | CMD_CONVERGE},
    {"--stats", 0, CMD_GEN},
    {"--spectrum", 0, CMD_GEN | CMD_ANALYSE},
    {"--freq", 1, CMD_GEN | CMD_ANALYSE},
    {"--png", 1, CMD_GEN | CMD_ANALYSE | CMD_CONVERGE},
    {"--set-size", 1, CMD_ANALYSE},
    {"--integrand", 1, CMD_CONVERGE},
    {"--n", 1, CMD_CONVERGE},
    {"--seeds", 1, CMD_CONVERGE},
    {"--csv", 1, CMD_CONVERGE},
};

typedef struct options {
    unsigned given; /* bit o: option o was given */
    uint32_t seed, sets, freq, set_size, lo, hi, seeds;
    int format;
    const char *png, *csv, *integrands;
    const char *pos[2]; /* the positional arguments */
    int npos;
} options;

/* Reads argv[first..]: each option at most once (a duplicate is bad input), only the options
   of the command. Returns -1 when all is well, else the exit status (after --help, --list or
   an error). */
static int parse_options(int argc, char **argv, int first, int cmd, int maxpos, options *o)
{
    int i, k;
    memset(o, 0, sizeof *o);
    o->sets = 1;
    o->lo = 4;
    o->hi = 14;
    o->seeds = 64;
    for (i = first; i < argc; ++i) {
        const char *a = argv[i], *v = NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            help(stdout);
            return finish();
        }
        if (strcmp(a, "--list") == 0) {
            for (k = 0; k < (int)SS_KIND_COUNT; ++k)
                if (ss_kind_available((ss_kind)k)) printf("%s\n", ss_kind_name((ss_kind)k));
            return finish();
        }
        if (!(a[0] == '-' && a[1] == '-')) {
            if (o->npos == maxpos) return fail("unexpected argument '%s'", a);
            o->pos[o->npos++] = a;
            continue;
        }
        for (k = 0; k < O_COUNT && strcmp(a, option_table[k].name) != 0; ++k) {}
        if (k == O_COUNT) return fail("unknown option '%s'", a);
        if (!(option_table[k].commands & cmd))
            return fail(cmd == CMD_GEN ? "%s is an option of ssgen analyse or ssgen converge, not of generation"
                                       : "%s does not apply to this command (ssgen --help)", a);
        if (o->given & (1u << k)) return fail("%s given twice", a);
        o->given |= 1u << k;
        if (option_table[k].value) {
            if (i + 1 >= argc) return fail("%s needs a value", a);
            v = argv[++i];
        }
        switch (k) {
        case O_SEED:
            if (!parse_u32(v, &o->seed)) return fail("bad seed '%s' (a 32-bit unsigned number: decimal, or hexadecimal with 0x)", v);
            break;
        case O_SETS:
            if (!parse_u32(v, &o->sets) || o->sets == 0) return fail("bad --sets '%s' (a positive 32-bit count)", v);
            break;
        case O_SEEDS:
            if (!parse_u32(v, &o->seeds) || o->seeds == 0) return fail("bad --seeds '%s' (a positive 32-bit count)", v);
            break;
        case O_SETSIZE:
            if (!parse_u32(v, &o->set_size) || o->set_size == 0 || o->set_size > 0x7fffffffu)
                return fail("bad --set-size '%s' (a count of points, 1 .. 2^31 - 1)", v);
            break;
        case O_FREQ:
            if (!parse_u32(v, &o->freq) || o->freq == 0 || o->freq > SSGEN_MAX_R)
                return fail("bad --freq '%s' (the periodogram's half-width, 1 .. 2048)", v);
            break;
        case O_FORMAT:
            if ((o->format = format_from_name(v)) < 0) return fail("bad format '%s' (txt, bin, f64 or u32)", v);
            break;
        case O_N:
            if (!parse_range(v, &o->lo, &o->hi)) return fail("bad --n '%s' (LO..HI: the sizes 2^LO .. 2^HI, 0 <= LO <= HI <= 30)", v);
            break;
        case O_PNG:
            if (!*v || strcmp(v, "-") == 0) return fail("--png needs a file name (not '%s')", v);
            o->png = v;
            break;
        case O_CSV:
            if (!*v) return fail("--csv needs a file name, or - for stdout", "");
            o->csv = v;
            break;
        case O_INTEGRAND:
            o->integrands = v;
            break;
        default:
            break;
        }
    }
#ifdef STRATSAMP_NO_ANALYSIS
    if ((o->given & ((1u << O_STATS) | (1u << O_SPECTRUM) | (1u << O_FREQ) | (1u << O_PNG))) || cmd != CMD_GEN)
        return fail("the analysis is not available in this build (STRATSAMP_NO_ANALYSIS)", "");
#endif
#ifndef SSGEN_WITH_PNG
    if (o->png) return fail("--png: this ssgen was built without stb_image_write.h (install libstb-dev and rebuild, or PNG=1)", "");
#endif
    if ((o->given & (1u << O_FREQ)) && !(o->given & (1u << O_SPECTRUM)))
        return fail("--freq sets the periodogram of --spectrum; give --spectrum too", "");
    return -1;
}

#define GIVEN(o, k) (((o)->given >> (k)) & 1u)

/* ---- ssgen analyse ----------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_ANALYSIS
static int cmd_analyse(const options *o)
{
    points p;
    analysis a;
    size_t k, first;
    int r;
    if (o->npos != 1) {
        usage_line(stderr);
        return 2;
    }
    r = read_points(o->pos[0], o->format, o->set_size, &p);
    if (r) return r;
    if (p.nsets > 0xffffffffu) {
        points_free(&p);
        return bad_file(o->pos[0], 0, "more than 2^32 - 1 sets");
    }
    memset(&a, 0, sizeof a);
    a.stats = 1;
    a.spectrum = GIVEN(o, O_SPECTRUM);
    a.png = o->png;
    first = p.start[1] - p.start[0];
    snprintf(a.title, sizeof a.title, "%.100s, %lu points%s", strcmp(o->pos[0], "-") ? o->pos[0] : "stdin",
             (unsigned long)first, p.nsets > 1 ? ", set 0" : "");
    r = an_begin(&a, (uint32_t)p.nsets, (uint32_t)first, (double)p.n / (double)p.nsets, o->freq);
    for (k = 0; r == 0 && k < p.nsets; ++k)
        r = an_add(&a, p.xy + 2 * p.start[k], (uint32_t)(p.start[k + 1] - p.start[k]));
    points_free(&p);
    if (r) {
        an_free(&a);
        return r;
    }
    return an_finish(&a);
}
#endif

/* ---- ssgen converge ---------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_ANALYSIS
#define CV_MAX_ITEMS 64
#define CV_MAX_SIZES 64

typedef struct curve {
    char name[1024];      /* the kind, or the file's path */
    int kind;                 /* -1: a file */
    int nn;                   /* points of the curve */
    double n[CV_MAX_SIZES];   /* 2^k, or a file group's mean set size */
    double pts[CV_MAX_SIZES]; /* mean points of a set */
    uint32_t sets[CV_MAX_SIZES];
    double rmse[SS_INT_COUNT][CV_MAX_SIZES];
    double slope[SS_INT_COUNT];
} curve;

/* Least-squares slope of log y on log x over the points with y > 0 (NaN with fewer than 2). */
static double log_slope(const double *x, const double *y, int m)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0, d;
    int i, k = 0;
    for (i = 0; i < m; ++i) {
        double lx, ly;
        if (!(y[i] > 0) || !(x[i] > 0)) continue;
        lx = log(x[i]);
        ly = log(y[i]);
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
        ++k;
    }
    d = k * sxx - sx * sx;
    if (k < 2 || d <= 0) return NAN;
    return (k * sxy - sx * sy) / d;
}

/* Adds the squared errors of one set to the curve's point j. */
static int cv_set(curve *c, int j, const int *ints, int nint, const double *ref, const double *xy, uint32_t m)
{
    int f, r;
    for (f = 0; f < nint; ++f) {
        double est;
        r = ss_integrate((ss_integrand)ints[f], xy, m, &est);
        if (r) return r;
        c->rmse[f][j] += (est - ref[f]) * (est - ref[f]);
    }
    c->pts[j] += m;
    ++c->sets[j];
    return 0;
}

/* The sums to RMSE and mean points, then the slopes (at_mean: each point at its sets' mean
   size instead of its 2^k). */
static void cv_close(curve *c, int nint, int at_mean)
{
    int j, f;
    for (j = 0; j < c->nn; ++j) {
        for (f = 0; f < nint; ++f) c->rmse[f][j] = sqrt(c->rmse[f][j] / c->sets[j]);
        c->pts[j] /= c->sets[j];
        if (at_mean) c->n[j] = c->pts[j];
    }
    for (f = 0; f < nint; ++f) c->slope[f] = log_slope(c->n, c->rmse[f], c->nn);
}

/* A kind's curve: S sets (seeds 1..S) of each 2^k. 0 or an exit status. */
static int cv_kind(curve *c, const options *o, const int *ints, int nint, const double *ref)
{
    uint32_t k, s, n = (uint32_t)1 << o->hi;
    double *xy = (double *)alloc_array(n, 16u);
    char what[64];
    int r = 0;
    if (!xy) {
        snprintf(what, sizeof what, "%lu points", (unsigned long)n);
        return out_of_memory(what);
    }
    for (k = o->lo; k <= o->hi && r == 0; ++k) {
        int j = c->nn++;
        c->n[j] = (double)((uint32_t)1 << k);
        for (s = 1; s <= o->seeds && r == 0; ++s) {
            int m = ss_generate_d((ss_kind)c->kind, s, (uint32_t)1 << k, xy);
            r = m < 0 ? m : cv_set(c, j, ints, nint, ref, xy, (uint32_t)m);
        }
    }
    free(xy);
    if (r) return r == SS_ERR_NOMEM ? out_of_memory("the sets") : say(1, "%s", ss_strerror(r));
    cv_close(c, nint, 0);
    return 0;
}

/* A file's curve (see the top comment). 0 or an exit status. */
static int cv_file(curve *c, const char *path, const options *o, const int *ints, int nint, const double *ref)
{
    points p;
    size_t k, at = 0;
    int r = read_points(path, o->format, 0, &p), j;
    char what[200];
    if (r) return r;
    if (p.marked) { /* txt sets grouped by the nearest power of two */
        for (k = 0; k < p.nsets && r == 0; ++k) {
            size_t m = p.start[k + 1] - p.start[k];
            double key = floor(log2((double)m) + 0.5);
            for (j = 0; j < c->nn && c->n[j] != key; ++j) {}
            if (j == c->nn) {
                if (c->nn == CV_MAX_SIZES) {
                    r = bad_file(path, 0, "sets of more than 64 sizes");
                    break;
                }
                c->n[c->nn++] = key;
            }
            r = cv_set(c, j, ints, nint, ref, p.xy + 2 * p.start[k], (uint32_t)m);
        }
    } else { /* S sets of each 2^LO .. 2^HI, one after another */
        uint64_t want = 0;
        uint32_t e, s;
        for (e = o->lo; e <= o->hi; ++e) want += (uint64_t)o->seeds << e;
        if ((uint64_t)p.n != want) {
            snprintf(what, sizeof what, "%lu points; the sets of --n %lu..%lu --seeds %lu (S sets of each 2^k, one after another) are %.0f points",
                     (unsigned long)p.n, (unsigned long)o->lo, (unsigned long)o->hi, (unsigned long)o->seeds, (double)want);
            r = bad_file(path, 0, what);
        }
        for (e = o->lo; e <= o->hi && r == 0; ++e) {
            j = c->nn++;
            c->n[j] = (double)((uint32_t)1 << e);
            for (s = 0; s < o->seeds && r == 0; ++s) {
                r = cv_set(c, j, ints, nint, ref, p.xy + 2 * at, (uint32_t)1 << e);
                at += (size_t)1 << e;
            }
        }
    }
    if (r == 0 && p.marked) { /* in order of size, each at its mean set size */
        int a, b;
        for (a = 0; a < c->nn; ++a)
            for (b = a + 1; b < c->nn; ++b)
                if (c->n[b] < c->n[a]) {
                    int f;
                    double t = c->n[a];
                    uint32_t u = c->sets[a];
                    c->n[a] = c->n[b], c->n[b] = t;
                    t = c->pts[a], c->pts[a] = c->pts[b], c->pts[b] = t;
                    c->sets[a] = c->sets[b], c->sets[b] = u;
                    for (f = 0; f < nint; ++f) t = c->rmse[f][a], c->rmse[f][a] = c->rmse[f][b], c->rmse[f][b] = t;
                }
    }
    points_free(&p);
    if (r > 0) return r;
    if (r) return say(1, "%s", ss_strerror(r));
    cv_close(c, nint, p.marked);
    return 0;
}

#ifdef SSGEN_WITH_PNG
static const unsigned cv_colors[16] = {0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x8c564b,
                                       0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x000080, 0x800000,
                                       0x008000, 0xff00ff, 0x00a0a0, 0x404040};

/* One panel per integrand: log-log RMSE against n, a legend of coloured boxes with each
   curve's name and slope. */
static int cv_picture(const char *path, const curve *c, int nc, const int *ints, int nint)
{
    const int PW = 720, PH = 420;
    image im;
    int f, i, j;
    char buf[160];
    if (!img_new(&im, PW * nint, PH)) return out_of_memory("the picture");
    for (f = 0; f < nint; ++f) {
        axes a;
        series s[CV_MAX_ITEMS];
        for (i = 0; i < nc; ++i) {
            s[i].name = c[i].name;
            s[i].color = cv_colors[i % 16];
            s[i].n = c[i].nn;
            s[i].x = c[i].n;
            s[i].y = c[i].rmse[f];
        }
        a.x = f * PW + 70;
        a.y = 40;
        a.w = 420;
        a.h = PH - 100;
        fit_log_axes(&a, s, nc);
        snprintf(buf, sizeof buf, "RMSE, %s", ss_integrand_name((ss_integrand)ints[f]));
        caption(buf, sizeof buf, buf);
        draw_axes(&im, &a, buf, "N", "RMSE");
        for (i = 0; i < nc; ++i) {
            draw_series(&im, &a, &s[i]);
            for (j = 0; j < s[i].n; ++j)
                if (s[i].y[j] > 0) {
                    int x = (int)floor(ax_px(&a, s[i].x[j]) + 0.5), y = (int)floor(ax_py(&a, s[i].y[j]) + 0.5);
                    img_rect(&im, x - 2, y - 2, x + 2, y + 2, s[i].color);
                }
            img_rect(&im, a.x + a.w + 16, a.y + 12 * i, a.x + a.w + 24, a.y + 12 * i + 8, s[i].color);
            snprintf(buf, sizeof buf, "%.22s %+.2f", c[i].name, c[i].slope[f]);
            caption(buf, sizeof buf, buf);
            draw_text(&im, a.x + a.w + 30, a.y + 12 * i + 1, buf, 0x000000, 1);
        }
    }
    i = png_write(path, &im);
    free(im.px);
    return i;
}
#endif

static int cmd_converge(const options *o)
{
    int ints[SS_INT_COUNT], nint = 0, nc = 0, f, i, j, r = 0;
    double ref[SS_INT_COUNT];
    const char *iname[SS_INT_COUNT]; /* the integrands' names */
    curve *c;
    const char *s;
    char item[1024];
    FILE *csv = NULL;
    if (o->npos != 1) {
        usage_line(stderr);
        return 2;
    }
    /* the integrands */
    s = o->integrands ? o->integrands : ss_integrand_name(SS_INT_DISC);
    while (*s) {
        size_t k = strcspn(s, ",");
        const char *nm = NULL;
        for (f = 0; f < (int)SS_INT_COUNT; ++f)
            if ((nm = ss_integrand_name((ss_integrand)f)) != NULL && strlen(nm) == k && strncmp(s, nm, k) == 0) break;
        if (f == (int)SS_INT_COUNT || k >= sizeof item) {
            memcpy(item, s, k < sizeof item ? k : sizeof item - 1);
            item[k < sizeof item ? k : sizeof item - 1] = 0;
            return fail("unknown integrand '%s' (ssgen --help names them)", item);
        }
        for (i = 0; i < nint && ints[i] != f; ++i) {}
        if (i < nint) return fail("integrand '%s' named twice", nm);
        ints[nint] = f;
        iname[nint] = nm;
        ss_integrand_reference((ss_integrand)f, &ref[nint]);
        ++nint;
        s += k;
        if (*s == ',' && *++s == 0) return fail("--integrand ends with a comma", "");
    }
    if (nint == 0) return fail("--integrand names no integrand", "");
    c = (curve *)malloc(CV_MAX_ITEMS * sizeof *c);
    if (!c) return out_of_memory("the curves");
    memset(c, 0, CV_MAX_ITEMS * sizeof *c);
    /* the items: kinds first by name, then files */
    for (s = o->pos[0]; *s && r == 0;) {
        size_t k = strcspn(s, ",");
        ss_kind kind;
        if (k == 0 || k >= sizeof item) r = fail("bad item in '%s' (KIND or FILE, separated by commas)", o->pos[0]);
        else if (nc == CV_MAX_ITEMS) r = fail("more than 64 curves in '%s'", o->pos[0]);
        else {
            memcpy(item, s, k);
            item[k] = 0;
            for (i = 0; i < nc && strcmp(c[i].name, item) != 0; ++i) {}
            if (i < nc) r = fail("'%s' named twice", item);
            else if (ss_kind_from_name(item, &kind) == SS_OK) {
                if (!ss_kind_available(kind)) r = fail("sampler '%s' is not compiled into this build", item);
                c[nc].kind = (int)kind;
            } else {
                FILE *t = strcmp(item, "-") ? fopen(item, "rb") : stdin;
                if (!t) r = fail("'%s' is neither a sampler (ssgen --list names them) nor a file that can be read", item);
                else if (t != stdin) fclose(t);
                c[nc].kind = -1;
            }
            memcpy(c[nc].name, item, k + 1);
            ++nc;
            s += k;
            if (*s == ',' && *++s == 0) r = fail("'%s' ends with a comma", o->pos[0]);
        }
    }
    for (i = 0; i < nc && r == 0; ++i) r = c[i].kind >= 0 ? cv_kind(&c[i], o, ints, nint, ref) : cv_file(&c[i], c[i].name, o, ints, nint, ref);
#ifdef SSGEN_WITH_PNG
    if (r == 0 && o->png) r = cv_picture(o->png, c, nc, ints, nint);
#endif
    if (r == 0 && o->csv) {
        if (strcmp(o->csv, "-") == 0) csv = stdout;
        else if (!(csv = fopen(o->csv, "w"))) {
            char buf[160];
            fprintf(stderr, "ssgen: cannot write %s: %s\n", shown(o->csv, buf, sizeof buf), strerror(errno));
            r = 1;
        }
    }
    if (r == 0 && csv) {
        fprintf(csv, "source,integrand,n,points,sets,rmse,slope\n");
        for (i = 0; i < nc; ++i)
            for (f = 0; f < nint; ++f)
                for (j = 0; j < c[i].nn; ++j)
                    fprintf(csv, "%s,%s,%.17g,%.17g,%lu,%.17g,%.17g\n", c[i].name, iname[f],
                            c[i].n[j], c[i].pts[j], (unsigned long)c[i].sets[j], c[i].rmse[f][j], c[i].slope[f]);
        if (csv != stdout) {
            errno = 0;
            if (fclose(csv) != 0) r = write_error(errno);
        }
    }
    if (r == 0 && csv != stdout) {
        printf("# RMSE of the estimate of each integrand against n; slope: least squares of log RMSE on log n\n");
        printf("%-24s %-10s %8s %10s %12s %10s %12s %6s\n", "source", "integrand", "slope", "n_min", "rmse_n_min", "n_max", "rmse_n_max", "sets");
        for (i = 0; i < nc; ++i)
            for (f = 0; f < nint; ++f)
                printf("%-24s %-10s %8.3f %10.6g %12.6g %10.6g %12.6g %6lu\n", c[i].name, iname[f],
                       c[i].slope[f], c[i].n[0], c[i].rmse[f][0], c[i].n[c[i].nn - 1], c[i].rmse[f][c[i].nn - 1],
                       (unsigned long)c[i].sets[0]);
    }
    free(c);
    return r ? r : finish();
}
#endif

/* ---- ssgen SAMPLER N --------------------------------------------------------------------- */

static int cmd_generate(const options *o)
{
    ss_kind kind;
    uint32_t n = 0, k;
    int fmt = o->format, r = 0, analyse;
    const char *sampler;
    void *buf, *gl = NULL;
    double *d = NULL;
    char what[64];
#ifdef SSGEN_WITH_GL
    ssgl_context glc;
#endif
    if (o->npos < 2) {
        usage_line(stderr);
        return 2;
    }
    sampler = o->pos[0];
    if (!parse_u32(o->pos[1], &n) || n == 0) { /* (past the sampler's limit: the message below) */
        char buf[160];
        fprintf(stderr, "ssgen: bad N '%s' (a count, 1 .. %lu: decimal, or hexadecimal with 0x)\n",
                shown(o->pos[1], buf, sizeof buf), (unsigned long)max_n());
        return 2;
    }
    if (ss_kind_from_name(sampler, &kind) != SS_OK) return fail("unknown sampler '%s' (ssgen --list names them)", sampler);
    if (!ss_kind_available(kind)) return fail("sampler '%s' is not compiled into this build", sampler);
#ifndef SSGEN_WITH_GL
    if (GIVEN(o, O_GL)) return fail("--gl: this ssgen was built without GL (rebuild with GL=1; it needs dlopen)", "");
#endif
    if (o->sets > 1 && o->seed > 0xffffffffu - (o->sets - 1u))
        return fail("--seed and --sets: the seeds S .. S+M-1 pass 2^32 - 1", "");
    analyse = GIVEN(o, O_STATS) || GIVEN(o, O_SPECTRUM) || o->png;
    if (o->sets > 1 && !analyse && fmt != FMT_TXT && (kind == SS_POISSON || kind == SS_BRIDSON))
        return fail("%s's sets vary in size: --sets with a binary format would hide each set's count (use --format txt)", sampler);
    /* the kind's own limit (ss_kind_max_n) and the build's before any allocation, so that the
       answer does not depend on the memory there is */
    if (n > ss_kind_max_n(kind) || n > max_n_pair(format_pair[fmt])) {
        uint32_t lim = ss_kind_max_n(kind), cap = max_n_pair(format_pair[fmt]);
        fprintf(stderr, "ssgen: N is beyond the limit of %s%s (at most %lu)\n", sampler,
                lim <= cap ? "" : " in this build", (unsigned long)(lim <= cap ? lim : cap));
        return 2;
    }

    buf = alloc_array(n, format_pair[fmt]);
    if (!buf) {
        snprintf(what, sizeof what, "%lu points", (unsigned long)n);
        return out_of_memory(what);
    }
#ifdef SSGEN_WITH_GL
    if (GIVEN(o, O_GL)) {
        if (gl_open(&glc, kind) < 0) {
            free(buf);
            return 2;
        }
        gl = &glc;
    }
#endif
#ifndef STRATSAMP_NO_ANALYSIS
    if (analyse) {
        analysis a;
        memset(&a, 0, sizeof a);
        a.stats = GIVEN(o, O_STATS);
        a.spectrum = GIVEN(o, O_SPECTRUM);
        a.png = o->png;
        snprintf(a.title, sizeof a.title, "%s, %lu points, seed %lu", sampler, (unsigned long)n, (unsigned long)o->seed);
        d = fmt == FMT_F64 ? (double *)buf : (double *)alloc_array(n, 16u);
        r = d ? an_begin(&a, o->sets, n, n, o->freq) : out_of_memory("the statistics");
        for (k = 0; k < o->sets && r == 0; ++k) {
            int m = generate(gl, kind, o->seed + k, n, fmt, buf);
            if (m < 0) {
                r = gl ? 2 : m == SS_ERR_NOMEM ? out_of_memory("the points") : fail("%s", ss_strerror(m));
                break;
            }
            if (k == 0 && a.png) snprintf(a.title, sizeof a.title, "%s, %d points, seed %lu", sampler, m, (unsigned long)o->seed);
            to_doubles(buf, (size_t)m, fmt, d);
            r = an_add(&a, d, (uint32_t)m);
        }
        if (r) an_free(&a);
        else r = an_finish(&a);
    } else
#endif
    {
#ifdef _WIN32
        /* text mode would turn every 0x0A byte into 0D 0A */
        if (fmt != FMT_TXT && _setmode(_fileno(stdout), _O_BINARY) == -1) r = write_error(errno);
#endif
        for (k = 0; k < o->sets && r == 0; ++k) {
            int m = generate(gl, kind, o->seed + k, n, fmt, buf);
            if (m < 0) {
                /* out of memory is not bad input; --gl has said why */
                r = gl ? 2 : m == SS_ERR_NOMEM ? say(1, "%s", ss_strerror(m)) : fail("%s", ss_strerror(m));
                break;
            }
            if (o->sets > 1 && fmt == FMT_TXT &&
                printf("# set %lu seed %lu n %d\n", (unsigned long)k, (unsigned long)(o->seed + k), m) < 0)
                r = write_error(errno);
            if (r == 0) r = write_points(buf, m, fmt);
        }
        if (r == 0) r = finish();
    }
#ifdef SSGEN_WITH_GL
    if (gl) ssgl_release(&glc);
#endif
    if (d != (double *)buf) free(d);
    free(buf);
    return r;
}

int main(int argc, char **argv)
{
    options o;
    int cmd = CMD_GEN, first = 1, r;
    if (argc > 1 && strcmp(argv[1], "analyse") == 0) cmd = CMD_ANALYSE, first = 2;
    else if (argc > 1 && strcmp(argv[1], "converge") == 0) cmd = CMD_CONVERGE, first = 2;
    r = parse_options(argc, argv, first, cmd, cmd == CMD_GEN ? 2 : 1, &o);
    if (r >= 0) return r;
    if (cmd == CMD_GEN) return cmd_generate(&o);
#ifndef STRATSAMP_NO_ANALYSIS
    if (cmd == CMD_ANALYSE) return cmd_analyse(&o);
    return cmd_converge(&o);
#else
    return 2;
#endif
}
