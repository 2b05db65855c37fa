/* bench - run time against error for every sampler built into stratsamp.h.

   usage: bench [--quick] [--out DIR] [--npm NPM_DIR] [--renderer]
          (make bench, make bench QUICK=1; --renderer: the renderer section alone)

   For every available sampler (public API only: ss_kind_available, ss_generate_u32,
   ss_generate), n from 16 to 2^16 (2^18 for the fast ones; 2^12 with --quick), powers of two
   and the sizes halfway between them (round(2^(k + 1/2))), 256 seeds each:
   - the RMSE of the estimate of each test integrand of the analysis section (disc, Gaussian,
     bilinear, triangle, step), the points taken exactly as doubles (u / 2^32);
   - the generation time per sample of ss_generate_u32 (best of the timed passes);
   - fitted convergence slopes (least squares of log RMSE on log n, over the powers of two and
     over all n), and the time each sampler needs to reach a target RMSE per integrand, from
     the least-squares line of log RMSE on log time over the powers of two;
   - speed ratios at n = 2^22, one thread (its CPU time), ss_generate (floats), interleaved rounds, best of
     each: against the reference loop of peers.md (two lowbias32 hashes per point, top 24 bits
     to float, the pair stored), memset of the output, GSL's gsl_qrng_sobol and
     gsl_qrng_halton; PMJ, dartstrat and dartstrat-jittered against jittered at 2^20, pmj02bn
     against pmj02 at 2^16;
   - blue noise: the least relative radius over 8 seeds at n = 256 .. 2^18 for Poisson,
     Bridson, dartstrat and dartstrat-jittered, and their mean low-frequency power at n = 1024
     over jittered's; the largest radial mean over 1.5 .. 4 sqrt(n) (a lattice spike); pmj02bn
     against pmj02: the least relative radius of the power-of-4 prefixes up to 4096 and the
     low-frequency power (DIR/bluenoise.csv); the bias of small sets, n = 4, 16, 64, for every
     sampler (DIR/bias.csv); with --npm, Bridson at the radius of 2^20 points
     side by side with the npm package fast-2d-poisson-disk-sampling under node
     (DIR/peer_npm.csv);
   - every target of the samplers, each as measured in the run, met or missed (DIR/targets.csv);
   - a spectrum picture per sampler (a point set, the periodogram averaged over several sets,
     radial mean and anisotropy: Lagae and Dutre 2008) at n = 1024, with the effective
     Nyquist frequency and oscillation of Heck et al. 2013.
   Writes DIR/results.csv (sampler,n,integrand,rmse,ns_per_sample,points,seeds),
   DIR/slopes.csv, DIR/speed.csv, DIR/bluenoise.csv, DIR/bias.csv, DIR/targets.csv, DIR/error_vs_n.png,
   DIR/error_vs_time.png, DIR/spectrum_<sampler>.png.
   Progress goes to stderr. */
#if !defined(__unix__) && !defined(__unix) && !(defined(__APPLE__) && defined(__MACH__))
#error "examples/bench.c needs POSIX (clock_gettime, pthreads, popen, mkdir) and GSL: build it on Linux, macOS or Cygwin (ssgen, pathtrace and the tests also build for Windows)"
#endif
#define _POSIX_C_SOURCE 200809L
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <gsl/gsl_qrng.h>
#include <pthread.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define NINT SS_INT_COUNT
#define MAXN_LIST 64
#define NSEEDS 256

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double t_start;
static volatile uint32_t sink;

static void progress(const char *fmt, const char *s, double v)
{
    fprintf(stderr, "[bench %6.1fs] ", now() - t_start);
    fprintf(stderr, fmt, s, v);
    fputc('\n', stderr);
}

/* ============================== targets ============================== */

/* The targets of the samplers, collected as the run measures them, printed at the end and
   written to DIR/targets.csv (target,value,comparison,limit,met). */
typedef struct target {
    char name[112];
    double value, limit;
    int le; /* 1: met when value <= limit; 0: when value >= limit */
} target;
static target targets[64];
static int ntargets;

static int add_target(const char *name, double value, int le, double limit)
{
    int met = le ? value <= limit : value >= limit;
    if (ntargets < (int)(sizeof targets / sizeof targets[0])) {
        target *t = &targets[ntargets++];
        snprintf(t->name, sizeof t->name, "%s", name);
        t->value = value;
        t->limit = limit;
        t->le = le;
    }
    return met;
}

static void write_targets(const char *dir)
{
    char path[1024];
    FILE *csv;
    int i, missed = 0;
    printf("\ntargets (each as measured above in this run)\n");
    for (i = 0; i < ntargets; ++i) {
        const target *t = &targets[i];
        int met = t->le ? t->value <= t->limit : t->value >= t->limit;
        missed += !met;
        printf("  %-66s %9.3f %s %7.3f  %s\n", t->name, t->value, t->le ? "<=" : ">=", t->limit,
               met ? "met" : "MISSED");
    }
    printf("  %d of %d met\n", ntargets - missed, ntargets);
    snprintf(path, sizeof path, "%s/targets.csv", dir);
    csv = fopen(path, "w");
    if (!csv) return;
    fprintf(csv, "target,value,comparison,limit,met\n");
    for (i = 0; i < ntargets; ++i) {
        const target *t = &targets[i];
        int met = t->le ? t->value <= t->limit : t->value >= t->limit;
        fprintf(csv, "\"%s\",%.4f,%s,%.4f,%d\n", t->name, t->value, t->le ? "<=" : ">=", t->limit, met);
    }
    fclose(csv);
}

/* ============================== tiny raster: image, font, plots ============================== */

#include "raster.h"

static int write_png(const char *path, const image *im)
{
    if (!stbi_write_png(path, im->w, im->h, 3, im->px, im->w * 3)) {
        fprintf(stderr, "bench: cannot write %s\n", path);
        return 0;
    }
    return 1;
}

/* ============================== measurements ============================== */

typedef struct result {
    int kind;
    int nn;                   /* sizes measured */
    uint32_t n[MAXN_LIST];
    double rmse[MAXN_LIST][NINT];
    double ns[MAXN_LIST];     /* ns per sample, ss_generate_u32, best pass */
    double points[MAXN_LIST]; /* mean count returned */
    double slope_p2[NINT], slope_all[NINT];
    double tte_a[NINT], tte_b[NINT]; /* log rmse = a + b log(time in ns), powers of two */
    double nu_eff, osc, spec_n;
} result;

static int is_pow2(uint32_t n) { return n && !(n & (n - 1u)); }

/* Least squares y = a + b x; returns b, sets *a. */
static double lsq(const double *x, const double *y, int m, double *a)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0, d;
    int i;
    for (i = 0; i < m; ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    d = m * sxx - sx * sx;
    if (m < 2 || d == 0) {
        if (a) *a = m ? sy / m : 0;
        return 0;
    }
    if (a) *a = (sy - (m * sxy - sx * sy) / d * sx) / m;
    return (m * sxy - sx * sy) / d;
}

static void fit(result *r)
{
    double lx[MAXN_LIST], ly[MAXN_LIST], lt[MAXN_LIST];
    int f, i, m, mp;
    for (f = 0; f < NINT; ++f) {
        double lxp[MAXN_LIST], lyp[MAXN_LIST], ltp[MAXN_LIST];
        for (i = m = mp = 0; i < r->nn; ++i) {
            if (!(r->rmse[i][f] > 0)) continue;
            lx[m] = log(r->n[i]);
            ly[m] = log(r->rmse[i][f]);
            lt[m] = log(r->ns[i] * r->points[i]);
            if (is_pow2(r->n[i])) {
                lxp[mp] = lx[m];
                lyp[mp] = ly[m];
                ltp[mp] = lt[m];
                ++mp;
            }
            ++m;
        }
        r->slope_all[f] = lsq(lx, ly, m, NULL);
        r->slope_p2[f] = lsq(lxp, lyp, mp, NULL);
        r->tte_b[f] = lsq(ltp, lyp, mp, &r->tte_a[f]);
    }
}

/* The error pass runs on two threads, each over half of the seeds with its own buffers. */
#define NTHREADS 2
typedef struct job {
    int kind, s0, s1, err;
    uint32_t n;
    uint32_t *buf;
    double *dbl;
    double sq[NINT], cnt;
} job;

static void *error_pass(void *arg)
{
    job *jb = (job *)arg;
    double ref[NINT];
    int s, f;
    for (f = 0; f < NINT; ++f) {
        jb->sq[f] = 0;
        ss_integrand_reference((ss_integrand)f, &ref[f]);
    }
    jb->cnt = 0;
    jb->err = 0;
    for (s = jb->s0; s < jb->s1; ++s) {
        int m = ss_generate_u32((ss_kind)jb->kind, (uint32_t)s + 1u, jb->n, jb->buf), i;
        if (m <= 0) {
            jb->err = m;
            return NULL;
        }
        for (i = 0; i < 2 * m; ++i) jb->dbl[i] = ss_to_double(jb->buf[i]);
        jb->cnt += m;
        for (f = 0; f < NINT; ++f) {
            double est;
            ss_integrate((ss_integrand)f, jb->dbl, (uint32_t)m, &est);
            jb->sq[f] += (est - ref[f]) * (est - ref[f]);
        }
    }
    return NULL;
}

/* One (sampler, n) cell of the sweep: the RMSE over `seeds` seeds (two threads), and the
   generation time per sample, measured alone on one thread: calls back to back, as many as
   fit in about 0.2 s (at least one, at most all seeds), twice when cheap, best pass (the
   machine has two speeds). Returns 0 on error. */
static int measure(result *r, int idx, uint32_t n, uint32_t **bufs, double **dbls, int seeds)
{
    double t0, t1, best, sq[NINT], cnt = 0;
    int s, f, k = r->kind, pass, reps, m, t, started[NTHREADS];
    job jobs[NTHREADS];
    pthread_t th[NTHREADS];
    t0 = now();
    m = ss_generate_u32((ss_kind)k, 1u, n, bufs[0]);
    t1 = now() - t0;
    if (m <= 0) {
        fprintf(stderr, "bench: %s n=%u: %s\n", ss_kind_name((ss_kind)k), n, ss_strerror(m));
        return 0;
    }
    best = t1 / m;
    reps = t1 > 0 ? (int)(0.2 / t1) : seeds;
    if (reps > seeds) reps = seeds;
    for (pass = 0; reps >= 1 && pass < 2; ++pass) {
        double pts = 0;
        t0 = now();
        for (s = 0; s < reps; ++s) pts += ss_generate_u32((ss_kind)k, (uint32_t)s + 1u, n, bufs[0]);
        t0 = now() - t0;
        sink += bufs[0][0];
        if (t0 / pts < best) best = t0 / pts;
    }
    for (t = 0; t < NTHREADS; ++t) {
        jobs[t].kind = k;
        jobs[t].n = n;
        jobs[t].s0 = seeds * t / NTHREADS;
        jobs[t].s1 = seeds * (t + 1) / NTHREADS;
        jobs[t].buf = bufs[t];
        jobs[t].dbl = dbls[t];
        started[t] = t > 0 && pthread_create(&th[t], NULL, error_pass, &jobs[t]) == 0;
        if (t > 0 && !started[t]) error_pass(&jobs[t]); /* no thread: do it here */
    }
    error_pass(&jobs[0]);
    for (t = 1; t < NTHREADS; ++t)
        if (started[t]) pthread_join(th[t], NULL);
    for (f = 0; f < NINT; ++f) sq[f] = 0;
    for (t = 0; t < NTHREADS; ++t) {
        if (jobs[t].err < 0) {
            fprintf(stderr, "bench: %s n=%u: %s\n", ss_kind_name((ss_kind)k), n, ss_strerror(jobs[t].err));
            return 0;
        }
        cnt += jobs[t].cnt;
        for (f = 0; f < NINT; ++f) sq[f] += jobs[t].sq[f];
    }
    r->n[idx] = n;
    r->points[idx] = cnt / seeds;
    r->ns[idx] = best * 1e9;
    for (f = 0; f < NINT; ++f) r->rmse[idx][f] = sqrt(sq[f] / seeds);
    return 1;
}

/* The reference loop of peers.md. */
static uint32_t lowbias32(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

static void reference_loop(uint32_t seed, uint32_t n, float *xy)
{
    uint32_t i;
    for (i = 0; i < n; ++i) {
        uint32_t a = lowbias32(seed ^ (2u * i)), b = lowbias32(seed ^ (2u * i + 1u));
        xy[2 * (size_t)i] = (float)(a >> 8) * (1.0f / 16777216.0f);
        xy[2 * (size_t)i + 1] = (float)(b >> 8) * (1.0f / 16777216.0f);
    }
}

enum { C_REF = -1, C_MEMSET = -2, C_GSL_SOBOL = -3, C_GSL_HALTON = -4 };

/* The calling thread's CPU time: on a shared machine a run that the scheduler preempts loses
   its time slices in wall-clock time, and the longer runs lose more (which inflated the ratios
   of the slow samplers to jittered by up to 2x under load); CPU time does not count them. */
static double thread_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* One timed run of a contender at n points into xy; seconds of the thread's CPU time. */
static double run_once(int who, uint32_t n, float *xy, uint32_t seed)
{
    double t0 = thread_now(), t;
    if (who == C_REF) {
        reference_loop(seed, n, xy);
    } else if (who == C_MEMSET) {
        memset(xy, 0, 2 * sizeof(float) * (size_t)n);
    } else if (who == C_GSL_SOBOL || who == C_GSL_HALTON) {
        gsl_qrng *q = gsl_qrng_alloc(who == C_GSL_SOBOL ? gsl_qrng_sobol : gsl_qrng_halton, 2);
        double v[2];
        uint32_t i;
        for (i = 0; i < n; ++i) {
            gsl_qrng_get(q, v);
            xy[2 * (size_t)i] = (float)v[0];
            xy[2 * (size_t)i + 1] = (float)v[1];
        }
        gsl_qrng_free(q);
    } else {
        ss_generate((ss_kind)who, seed, n, xy);
    }
    t = thread_now() - t0;
    {
        uint32_t u;
        memcpy(&u, xy + 2 * ((size_t)n - 1), 4);
        sink += u;
    }
    return t;
}

static const char *who_name(int who)
{
    switch (who) {
    case C_REF: return "reference";
    case C_MEMSET: return "memset";
    case C_GSL_SOBOL: return "gsl_sobol";
    case C_GSL_HALTON: return "gsl_halton";
    default: return ss_kind_name((ss_kind)who);
    }
}

/* ============================== the renderer pattern ============================== */

/* The renderer sampler as a path tracer drives it (peers.md, "The renderer pattern"):
   RW x RW pixels, RSPP samples each, RDIM 2D slots per sample through ss_get2f, every value
   summed; against the floor loop of two lowbias32 hashes and two float conversions per 2D
   sample, summed the same way, in interleaved rounds (best of each). Also each kind's own
   batch cost per point at n = spp (ss_generate, many seeds: what a renderer would otherwise
   make per pixel), and the same pattern with pixels visited sample-major (one sample of every
   pixel, then the next: a progressive renderer). Each timed frame starts from a reseed (what a
   renderer does per frame), so a batch kind's frame pays for making its pool's patterns.
   Writes DIR/renderer.csv. */
#define RW 64u
#define RSPP 64u
#define RDIM 8u

static double floor_loop(uint32_t seed)
{
    double t0 = now();
    uint32_t c = seed, p, i, d;
    float acc = 0.0f;
    for (p = 0; p < RW * RW; ++p)
        for (i = 0; i < RSPP; ++i)
            for (d = 0; d < RDIM; ++d) {
                uint32_t a = lowbias32(c ^ 0x9e3779b9u), b = lowbias32(c ^ 0x85ebca6bu);
                ++c;
                acc += (float)(a >> 8) * (1.0f / 16777216.0f) + (float)(b >> 8) * (1.0f / 16777216.0f);
            }
    sink += (uint32_t)acc;
    return now() - t0;
}

/* pixel-major (order 0) or sample-major (order 1) */
static double sampler_loop(ss_sampler *s, int order)
{
    double t0;
    uint32_t px, py, i, d;
    float acc = 0.0f;
    ss_sampler_reseed(s, 7u); /* a new frame (the same seed: the same samples as init's) */
    t0 = now();
    if (order == 0) {
        for (py = 0; py < RW; ++py)
            for (px = 0; px < RW; ++px)
                for (i = 0; i < RSPP; ++i) {
                    ss_start_pixel_sample(s, px, py, i);
                    for (d = 0; d < RDIM; ++d) {
                        float f[2];
                        ss_get2f(s, f);
                        acc += f[0] + f[1];
                    }
                }
    } else {
        for (i = 0; i < RSPP; ++i)
            for (py = 0; py < RW; ++py)
                for (px = 0; px < RW; ++px) {
                    ss_start_pixel_sample(s, px, py, i);
                    for (d = 0; d < RDIM; ++d) {
                        float f[2];
                        ss_get2f(s, f);
                        acc += f[0] + f[1];
                    }
                }
    }
    sink += (uint32_t)acc;
    return now() - t0;
}

/* ss_generate at n = RSPP over many seeds: seconds per point */
static double batch_small(ss_kind k, float *buf, int reps)
{
    double t0 = now();
    int r;
    for (r = 0; r < reps; ++r) ss_generate(k, 1000u + (uint32_t)r, RSPP, buf);
    sink += (uint32_t)buf[1];
    return (now() - t0) / ((double)reps * RSPP);
}

/* The error image of a smooth integrand (a Gaussian bump of the 2D slot 1) at spp samples per
   pixel, W x W pixels; its periodogram's mean power at |f| < W/8 over the mean above. */
#define BNW 64
static double bn_bump(double x, double y)
{
    return exp(-3.0 * ((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6)));
}

/* The error image (estimate less the integral) of samples first .. first + count - 1 of
   every pixel of a W x W frame; 0 when the sampler refuses the arguments. */
static int bn_image(ss_kind k, uint32_t spp, unsigned flags, uint32_t seed, uint32_t first, uint32_t count,
                    double *img)
{
    static double ref = -1.0;
    uint32_t px, py, i, u;
    ss_sampler s;
    if (ref < 0.0) {
        double acc = 0.0;
        for (i = 0; i < 512; ++i)
            for (u = 0; u < 512; ++u) acc += bn_bump((i + 0.5) / 512.0, (u + 0.5) / 512.0);
        ref = acc / (512.0 * 512.0);
    }
    if (ss_sampler_init(&s, k, spp, seed, flags) != SS_OK) return 0;
    for (py = 0; py < BNW; ++py)
        for (px = 0; px < BNW; ++px) {
            double acc = 0.0;
            for (i = first; i < first + count; ++i) {
                float f[2];
                ss_start_pixel_sample(&s, px, py, i);
                ss_get2f(&s, f);
                ss_get2f(&s, f);
                acc += bn_bump(f[0], f[1]);
            }
            img[py * BNW + px] = acc / count - ref;
        }
    ss_sampler_release(&s);
    return 1;
}

/* An error image's periodogram: the mean power at 0 < |f| < W/8 over the mean above */
static double bn_lowhigh(const double *img)
{
    static double re[BNW * BNW], im[BNW * BNW];
    double lo = 0.0, hi = 0.0;
    uint32_t nlo = 0, nhi = 0, px, py, u, v;
    for (py = 0; py < BNW; ++py)
        for (u = 0; u < BNW; ++u) {
            double a = 0, b = 0;
            for (px = 0; px < BNW; ++px) {
                double ang = -2.0 * 3.14159265358979323846 * u * px / BNW;
                a += img[py * BNW + px] * cos(ang);
                b += img[py * BNW + px] * sin(ang);
            }
            re[py * BNW + u] = a;
            im[py * BNW + u] = b;
        }
    for (u = 0; u < BNW; ++u)
        for (v = 0; v < BNW; ++v) {
            double a = 0, b = 0, p;
            int fu = (int)u > BNW / 2 ? (int)u - BNW : (int)u, fv = (int)v > BNW / 2 ? (int)v - BNW : (int)v;
            if (u == 0 && v == 0) continue;
            for (py = 0; py < BNW; ++py) {
                double ang = -2.0 * 3.14159265358979323846 * v * py / BNW, c = cos(ang), sn = sin(ang);
                a += re[py * BNW + u] * c - im[py * BNW + u] * sn;
                b += re[py * BNW + u] * sn + im[py * BNW + u] * c;
            }
            p = a * a + b * b;
            if (fu * fu + fv * fv < (BNW / 8) * (BNW / 8)) {
                lo += p;
                ++nlo;
            } else {
                hi += p;
                ++nhi;
            }
        }
    return (lo / nlo) / (hi / nhi);
}

static double bn_error_ratio(ss_kind k, uint32_t spp, unsigned flags, uint32_t seed)
{
    static double img[BNW * BNW];
    if (!bn_image(k, spp, flags, seed, 0, spp, img)) return -1.0;
    return bn_lowhigh(img);
}

static double bn_rmse(const double *img)
{
    double e = 0.0;
    uint32_t i;
    for (i = 0; i < BNW * BNW; ++i) e += img[i] * img[i];
    return sqrt(e / (BNW * BNW));
}

/* The flag across frames (issue 26 item 7): frame f takes samples f spp .. (f + 1) spp - 1.
   With the flag those are round f, an independent blue-noise pattern: each frame's error is
   blue noise, and F frames average like F independent patterns. Printed: the worst frame's
   low/high ratio with the flag over the same frame's without; the RMSE of the average of the
   F frames with the flag, and of one frame of F spp without it (plain: the same samples as F
   plain frames), over the RMSE of F spp plain. */
#define BN_FRAMES 8u
static void bn_frames(FILE *csv, const ss_kind *ks, int nk)
{
    static double img[BNW * BNW], acc[BNW * BNW];
    static const uint32_t spps[2] = {1, 4};
    int a, b;
    printf("\nthe flag across %u frames (frame f: samples f spp .. (f + 1) spp - 1; rounds), 2 seeds:\n"
           "worst frame's low/high with the flag over without (target <= 0.5); RMSE of the %u frames' average\n"
           "with the flag over one frame of %u spp without it (target <= 1.10)\n",
           BN_FRAMES, BN_FRAMES, BN_FRAMES);
    for (a = 0; a < nk; ++a)
        for (b = 0; b < 2; ++b) {
            uint32_t spp = spps[b], f, i, sd;
            double worst = 0.0, rf = 0.0, rp = 0.0, q;
            for (sd = 0; sd < 2u; ++sd) {
                double w0 = 0.0;
                for (i = 0; i < BNW * BNW; ++i) acc[i] = 0.0;
                for (f = 0; f < BN_FRAMES; ++f) {
                    double with, without;
                    if (!bn_image(ks[a], spp, SS_SAMPLER_BLUE_NOISE, 100u + sd, f * spp, spp, img)) return;
                    with = bn_lowhigh(img);
                    for (i = 0; i < BNW * BNW; ++i) acc[i] += img[i] / BN_FRAMES;
                    if (!bn_image(ks[a], spp, 0, 100u + sd, f * spp, spp, img)) return;
                    without = bn_lowhigh(img);
                    if (with / without > w0) w0 = with / without;
                }
                rf += bn_rmse(acc);
                if (!bn_image(ks[a], BN_FRAMES * spp, 0, 100u + sd, 0, BN_FRAMES * spp, img)) return;
                rp += bn_rmse(img);
                worst += w0 / 2.0;
            }
            q = rf / rp;
            printf("%-6s spp %u: worst frame %.3f %s; %u frames' RMSE %.3g, %u spp plain %.3g: ratio %.3f %s\n",
                   ss_kind_name(ks[a]), spp, worst, worst <= 0.5 ? "met" : "NOT MET", BN_FRAMES, rf / 2.0,
                   BN_FRAMES * spp, rp / 2.0, q, q <= 1.10 ? "met" : "NOT MET");
            if (csv) {
                fprintf(csv, "%s,blue_noise_frames_worst_spp%u,%.4f,,,,,<= 0.5,%d\n", ss_kind_name(ks[a]), spp, worst,
                        worst <= 0.5);
                fprintf(csv, "%s,blue_noise_frames_rmse_ratio_spp%u,%.4f,,,,,<= 1.10,%d\n", ss_kind_name(ks[a]), spp, q,
                        q <= 1.10);
            }
        }
}

static void renderer_pattern(const char *dir, int quick, float *fbuf)
{
    enum { MAXR = 2 * SS_KIND_COUNT + 4 };
    ss_sampler smp[MAXR];
    int kind[MAXR], bn[MAXR], nr = 0, r, rd, rounds = quick ? 3 : 5;
    double best[MAXR], best_sm[MAXR], batch[MAXR], bfloor = HUGE_VAL, per = (double)RW * RW * RSPP * RDIM;
    uint32_t k;
    char path[1024];
    FILE *csv;
    progress("renderer pattern%s", "", 0);
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        if (!ss_kind_available((ss_kind)k)) continue;
        if (ss_sampler_init(&smp[nr], (ss_kind)k, RSPP, 7u, 0) != SS_OK) continue;
        kind[nr] = (int)k;
        bn[nr] = 0;
        ++nr;
        if (ss_sampler_init(&smp[nr], (ss_kind)k, RSPP, 7u, SS_SAMPLER_BLUE_NOISE) == SS_OK) {
            kind[nr] = (int)k;
            bn[nr] = 1;
            ++nr;
        }
    }
    for (r = 0; r < nr; ++r) {
        /* the batch: enough calls for about 20 ms */
        double t1 = batch_small((ss_kind)kind[r], fbuf, 4);
        int reps = (int)(0.02 / (t1 * RSPP + 1e-9));
        if (reps < 4) reps = 4;
        if (reps > 20000) reps = 20000;
        batch[r] = HUGE_VAL;
        best[r] = best_sm[r] = HUGE_VAL;
        for (rd = 0; rd < 3; ++rd) {
            double t = batch_small((ss_kind)kind[r], fbuf, reps);
            if (t < batch[r]) batch[r] = t;
        }
    }
    /* interleaved rounds; the slow kinds (batch-only, over 200 ns a sample in the first round)
       get one round of each order */
    for (rd = 0; rd < rounds; ++rd) {
        double t = floor_loop(12345u + (uint32_t)rd);
        if (t < bfloor) bfloor = t;
        for (r = 0; r < nr; ++r) {
            if (rd > 0 && best[r] / per > 200e-9) continue;
            t = sampler_loop(&smp[r], 0);
            if (t < best[r]) best[r] = t;
            /* sample-major: every kind (a batch kind's pixels draw from its pool, which a frame
               makes once in either order) */
            if (rd < 2) {
                t = sampler_loop(&smp[r], 1);
                if (t < best_sm[r]) best_sm[r] = t;
            }
            t = floor_loop(54321u + (uint32_t)(rd * 100 + r));
            if (t < bfloor) bfloor = t;
        }
    }
    snprintf(path, sizeof path, "%s/renderer.csv", dir);
    csv = fopen(path, "w");
    if (csv)
        fprintf(csv, "sampler,flags,ns_per_2d_sample,ratio_floor,batch_ns_per_point,ratio_batch,"
                     "sample_major_ns,target,met\n");
    printf("\nrenderer pattern: %ux%u pixels x %u spp x %u slots through ss_get2f, pixel-major, one thread\n", RW, RW,
           RSPP, RDIM);
    printf("floor loop (two lowbias32 hashes and two float conversions per 2D sample): %.2f ns per 2D sample\n",
           bfloor * 1e9 / per);
    printf("%-16s %9s %8s %11s %8s %12s  %s\n", "sampler", "ns/2D", "/floor", "batch ns/pt", "/batch", "sample-major",
           "target");
    for (r = 0; r < nr; ++r) {
        double ns = best[r] * 1e9 / per, rf = best[r] / bfloor, bt = batch[r] * 1e9, rb = ns / bt;
        char name[64], tgt[64], sm[32];
        int met = 1;
        ss_kind kd = (ss_kind)kind[r];
        const char *kn = ss_kind_name(kd) ? ss_kind_name(kd) : "?";
        snprintf(name, sizeof name, "%s%s", kn, bn[r] ? "+bn" : "");
        /* the targets: the kinds the floor bounds at 3x; every other kind with random access
           <= 6x the floor (aim 3x), CMJ and Halton also <= 1.5x their batch; the batch kinds
           <= 3x their batch and <= 10x the floor, but Poisson and Bridson, whose construction
           is the cost (their figure is reported) */
        if (!bn[r] && (kd == SS_RANDOM || kd == SS_JITTERED || kd == SS_SOBOL || kd == SS_PJ || kd == SS_PMJ02)) {
            snprintf(tgt, sizeof tgt, "<= 3x floor (aim 1.5x)");
            met = rf <= 3.0;
        } else if (!bn[r] && ss_kind_random_access(kd)) {
            int b15 = kd == SS_CMJ || kd == SS_HALTON;
            snprintf(tgt, sizeof tgt, "%s<= 6x floor (aim 3x)", b15 ? "<= 1.5x batch; " : "");
            met = rf <= 6.0 && (!b15 || rb <= 1.5);
        } else if (!ss_kind_random_access(kd)) {
            int pd = kd == SS_POISSON || kd == SS_BRIDSON;
            snprintf(tgt, sizeof tgt, "<= 3x batch%s", pd ? "" : "; <= 10x floor");
            met = rb <= 3.0 && (pd || rf <= 10.0);
        } else {
            tgt[0] = '\0';
        }
        if (best_sm[r] < HUGE_VAL)
            snprintf(sm, sizeof sm, "%12.2f", best_sm[r] * 1e9 / per);
        else
            snprintf(sm, sizeof sm, "%12s", "-");
        printf("%-16s %9.2f %8.2f %11.2f %8.2f %s  %s%s\n", name, ns, rf, bt, rb, sm, tgt,
               tgt[0] ? (met ? ": met" : ": NOT MET") : "");
        if (csv)
            fprintf(csv, "%s,%s,%.3f,%.3f,%.3f,%.4g,%.3f,%s,%d\n", kn, bn[r] ? "blue_noise" : "0", ns, rf, bt,
                    rb, best_sm[r] < HUGE_VAL ? best_sm[r] * 1e9 / per : -1.0, tgt, tgt[0] ? met : -1);
        ss_sampler_release(&smp[r]);
    }
    /* screen-space blue noise: the error image's low-frequency share, with the flag over without */
    {
        static const uint32_t spps[3] = {1, 4, 16};
        ss_kind ks[SS_KIND_COUNT]; /* the kinds the sampler takes the flag for */
        int a, b, nk = 0;
        for (r = 0; r < nr; ++r)
            if (bn[r]) ks[nk++] = (ss_kind)kind[r];
        printf("\nscreen-space blue-noise error (%dx%d error image of a Gaussian bump, periodogram power at |f| < %d over\n"
               "the power above it; 2 seeds): with SS_SAMPLER_BLUE_NOISE over without (target <= 0.5, aim 0.2)\n",
               BNW, BNW, BNW / 8);
        for (a = 0; a < nk; ++a) {
            for (b = 0; b < 3; ++b) {
                double r0 = 0, r1 = 0, q;
                uint32_t sd;
                for (sd = 0; sd < 2; ++sd) {
                    r0 += bn_error_ratio(ks[a], spps[b], 0, 100u + sd);
                    r1 += bn_error_ratio(ks[a], spps[b], SS_SAMPLER_BLUE_NOISE, 100u + sd);
                }
                q = r1 / r0;
                printf("%-6s spp %2u: low/high %.3f without, %.3f with: ratio %.3f %s\n", ss_kind_name(ks[a]), spps[b],
                       r0 / 2, r1 / 2, q, q <= 0.5 ? "met" : "NOT MET");
                if (csv)
                    fprintf(csv, "%s,blue_noise_error_ratio_spp%u,%.4f,,,,,<= 0.5,%d\n", ss_kind_name(ks[a]), spps[b], q,
                            q <= 0.5);
            }
        }
        bn_frames(csv, ks, nk);
    }
    if (csv) fclose(csv);
    fflush(stdout);
}

/* ============================== npm peer ============================== */

/* Bridson at the radius ss_generate uses for 2^20 points, side by side with the npm package
   fast-2d-poisson-disk-sampling (tries = 30) at the same radius, run under node with the
   package from NPM_DIR/node_modules (make peers installs it there). Prints the ratio and
   writes DIR/peer_npm.csv; returns 0 when the peer is not there. */
static int npm_peer(const char *npm_dir, const char *dir, uint32_t *ubuf)
{
    double radius = ss_bridson_radius(1u << 20), ours = 1e30, theirs = 0;
    char cmd[2048], line[256], path[1024];
    unsigned long cnt = 0;
    int rep, m = 0;
    FILE *pp, *csv;
    snprintf(cmd, sizeof cmd,
             "NODE_PATH='%s/node_modules' node examples/peer_npm.js %.9g 30 2>/dev/null", npm_dir,
             radius);
    pp = popen(cmd, "r");
    if (!pp) return 0;
    if (!fgets(line, sizeof line, pp) || sscanf(line, "%lu %lf", &cnt, &theirs) != 2 || !cnt) {
        pclose(pp);
        printf("\nnpm peer: not run (node or fast-2d-poisson-disk-sampling missing: make peers)\n");
        return 0;
    }
    pclose(pp);
    for (rep = 0; rep < 3; ++rep) {
        double c0 = cpu_now(), t;
        m = ss_bridson_u32(1, radius, 12, 1u << 21, ubuf);
        t = cpu_now() - c0;
        if (m <= 0) return 0;
        if (t < ours) ours = t;
    }
    printf("\nBridson against the npm package fast-2d-poisson-disk-sampling (tries = 30), radius %.6g:\n"
           "  stratsamp %d points, %.1f ns/point; npm %lu points, %.1f ns/point: %.1fx faster per point\n",
           radius, m, ours * 1e9 / m, cnt, theirs * 1e9 / (double)cnt,
           (theirs / (double)cnt) / (ours / m));
    snprintf(path, sizeof path, "%s/peer_npm.csv", dir);
    csv = fopen(path, "w");
    if (csv) {
        fprintf(csv, "radius,ours_points,ours_ns_per_point,npm_points,npm_ns_per_point,ratio\n");
        fprintf(csv, "%.9g,%d,%.3f,%lu,%.3f,%.3f\n", radius, m, ours * 1e9 / m, cnt,
                theirs * 1e9 / (double)cnt, (theirs / (double)cnt) / (ours / m));
        fclose(csv);
    }
    fflush(stdout);
    return 1;
}

/* ============================== blue-noise quality ============================== */

/* Mean periodogram power over the integer frequencies 0 < |f| < sqrt(n)/2 of the sets of
   seeds 101 .. 100 + K (n points asked; the sets' own counts used), or -1 on failure. */
static double low_power(int kind, uint32_t n, int K, uint32_t *ubuf, double *dbl)
{
    int r = (int)(sqrt((double)n) / 2.0), W = 2 * r + 1, k, fx, fy, cnt = 0;
    double *p = (double *)calloc((size_t)W * W, sizeof(double)), sum = 0;
    if (!p) return -1;
    for (k = 0; k < K; ++k) {
        int m = ss_generate_u32((ss_kind)kind, 101u + (uint32_t)k, n, ubuf), i;
        if (m <= 0) {
            free(p);
            return -1;
        }
        for (i = 0; i < 2 * m; ++i) dbl[i] = ss_to_double(ubuf[i]);
        ss_periodogram_add(dbl, (uint32_t)m, r, p);
    }
    for (fy = -r; fy <= r; ++fy)
        for (fx = -r; fx <= r; ++fx) {
            double f2 = (double)fx * fx + (double)fy * fy;
            if (f2 == 0 || f2 >= (double)r * r) continue;
            sum += p[(fy + r) * W + (fx + r)];
            ++cnt;
        }
    free(p);
    return sum / cnt / K;
}

/* The largest radially averaged periodogram power over lo sqrt(n) <= |f| < hi sqrt(n), in
   bins of width 0.05 sqrt(n), of K sets of n points (seeds 201 .. 200 + K): a lattice shows
   as a spike there. *where gets the bin's centre over sqrt(n); -1 on failure. */
static double radial_max(int kind, uint32_t n, int K, double lo, double hi, uint32_t *ubuf,
                         double *dbl, double *where)
{
    double sq = sqrt((double)n), best = 0, *p, sum[200], cnt[200];
    int R = (int)ceil(hi * sq) + 1, W = 2 * R + 1, k, fx, fy, b, nb = (int)(hi / 0.05) + 1;
    if (nb > 200) return -1;
    p = (double *)calloc((size_t)W * W, sizeof(double));
    if (!p) return -1;
    for (k = 0; k < K; ++k) {
        int m = ss_generate_u32((ss_kind)kind, 201u + (uint32_t)k, n, ubuf), i;
        if (m <= 0) {
            free(p);
            return -1;
        }
        for (i = 0; i < 2 * m; ++i) dbl[i] = ss_to_double(ubuf[i]);
        ss_periodogram_add(dbl, (uint32_t)m, R, p);
    }
    for (b = 0; b < nb; ++b) sum[b] = cnt[b] = 0;
    for (fy = -R; fy <= R; ++fy)
        for (fx = -R; fx <= R; ++fx) {
            b = (int)(sqrt((double)fx * fx + (double)fy * fy) / sq / 0.05);
            if (b < nb) {
                sum[b] += p[(fy + R) * W + (fx + R)] / K;
                cnt[b] += 1;
            }
        }
    for (b = (int)(lo / 0.05 + 0.5); b < (int)(hi / 0.05 + 0.5); ++b)
        if (cnt[b] > 0 && sum[b] / cnt[b] > best) {
            best = sum[b] / cnt[b];
            *where = (b + 0.5) * 0.05;
        }
    free(p);
    return best;
}

/* The blue-noise targets: relative radius rho (least over 8 seeds) at every n, the
   low-frequency power at n = 1024 (8 seeds) against jittered's, and for dartstrat-jittered no
   lattice spike; for pmj02bn the least rho of the power-of-4 prefixes up to 4096 and the
   low-frequency power against PMJ02's. Prints tables, writes DIR/bluenoise.csv and adds the
   targets. */
static void bluenoise_quality(const char *dir, int quick, uint32_t *ubuf, double *dbl)
{
    static const int kinds[4] = {SS_POISSON, SS_BRIDSON, SS_DARTSTRAT, SS_DARTSTRAT_JITTERED};
    static const double rho_min[4] = {0.70, 0.70, 0.40, 0.45}, low_max[4] = {0.4, 0.4, 0.6, 0.5};
    uint32_t ns[6] = {256, 1024, 4096, 16384, 65536, 262144}, nn = quick ? 4u : 6u, a;
    double jl = low_power(SS_JITTERED, 1024, 8, ubuf, dbl);
    int i;
    char path[1024], name[160];
    FILE *csv;
    snprintf(path, sizeof path, "%s/bluenoise.csv", dir);
    csv = fopen(path, "w");
    if (csv) fprintf(csv, "sampler,n,measure,value,target\n");
    printf("\nblue noise: least relative radius rho over 8 seeds at each n, and mean periodogram power at\n"
           "0 < |f| < sqrt(n)/2 (n = 1024, 8 seeds) over jittered's (jittered: %.3f)\n", jl);
    printf("%-19s", "sampler");
    for (a = 0; a < nn; ++a) {
        char lab[32];
        snprintf(lab, sizeof lab, "rho@%u", ns[a]);
        printf(" %-11s", lab);
    }
    printf(" %8s %s\n", "low/jit", "targets");
    for (i = 0; i < 4; ++i) {
        double worst = 1e9, low;
        int miss = 0;
        if (!ss_kind_available((ss_kind)kinds[i])) continue;
        progress("blue noise %s", ss_kind_name((ss_kind)kinds[i]), 0);
        printf("%-19s", ss_kind_name((ss_kind)kinds[i]));
        for (a = 0; a < nn; ++a) {
            double least = 1e9;
            uint32_t sd;
            for (sd = 0; sd < 8u; ++sd) {
                uint64_t d2 = 0;
                int m = ss_generate_u32((ss_kind)kinds[i], 101u + sd, ns[a], ubuf);
                double rho;
                if (m <= 1 || ss_min_distance_u32(ubuf, (uint32_t)m, &d2) != SS_OK) {
                    least = -1;
                    break;
                }
                rho = ss_rho(sqrt((double)d2) / 4294967296.0, (uint32_t)m);
                if (rho < least) least = rho;
            }
            printf(" %-11.3f", least);
            if (csv) fprintf(csv, "%s,%u,rho_min,%.4f,%.2f\n", ss_kind_name((ss_kind)kinds[i]), ns[a], least, rho_min[i]);
            if (least < worst) worst = least;
        }
        low = low_power(kinds[i], 1024, 8, ubuf, dbl) / jl;
        if (csv) fprintf(csv, "%s,1024,low_over_jittered,%.4f,%.2f\n", ss_kind_name((ss_kind)kinds[i]), low, low_max[i]);
        snprintf(name, sizeof name, "%s: least rho over 8 seeds, n = 256 .. %u", ss_kind_name((ss_kind)kinds[i]), ns[nn - 1]);
        miss += !add_target(name, worst, 0, rho_min[i]);
        snprintf(name, sizeof name, "%s: low-frequency power over jittered's (n = 1024)", ss_kind_name((ss_kind)kinds[i]));
        miss += !add_target(name, low, 1, low_max[i]);
        printf(" %8.3f rho >= %.2f, low <= %.1f: %s\n", low, rho_min[i], low_max[i], miss ? "MISSED" : "met");
    }
    /* lattice spikes: the radial mean over 1.5 .. 4 sqrt(n), 4 sets of 1024 */
    printf("\nlattice spikes: largest radially averaged power over 1.5 .. 4 sqrt(n) (bins of 0.05 sqrt(n),\n"
           "4 sets of n = 1024)\n");
    {
        static const int sk[4] = {SS_JITTERED, SS_POISSON, SS_DARTSTRAT, SS_DARTSTRAT_JITTERED};
        for (i = 0; i < 4; ++i) {
            double where = 0, v;
            if (!ss_kind_available((ss_kind)sk[i])) continue;
            v = radial_max(sk[i], 1024, 4, 1.5, 4.0, ubuf, dbl, &where);
            printf("  %-19s %.3f at %.3f sqrt(n)%s\n", ss_kind_name((ss_kind)sk[i]), v, where,
                   sk[i] == SS_DARTSTRAT_JITTERED ? " (target <= 1.5)" : "");
            if (csv) fprintf(csv, "%s,1024,radial_max_1.5_4,%.4f,%s\n", ss_kind_name((ss_kind)sk[i]), v,
                             sk[i] == SS_DARTSTRAT_JITTERED ? "1.50" : "");
            if (sk[i] == SS_DARTSTRAT_JITTERED)
                add_target("dartstrat-jittered: radial mean over 1.5 .. 4 sqrt(n), n = 1024", v, 1, 1.5);
        }
    }
    /* pmj02bn against pmj02: the prefixes of one sequence of 4096 points per seed */
    if (ss_kind_available(SS_PMJ02BN) && ss_kind_available(SS_PMJ02)) {
        static const int pk[2] = {SS_PMJ02, SS_PMJ02BN};
        double least[2][6], all[2] = {1e9, 1e9}, lowp[2];
        uint32_t pn;
        progress("blue noise %s", "pmj02bn", 0);
        for (i = 0; i < 2; ++i) {
            for (a = 0; a < 6u; ++a) least[i][a] = 1e9;
            for (a = 0; a < 8u; ++a) {
                uint32_t j = 0;
                ss_generate_u32((ss_kind)pk[i], 101u + a, 4096, ubuf);
                for (pn = 4; pn <= 4096u; pn *= 4u, ++j) {
                    uint64_t d2 = 0;
                    double rho;
                    ss_min_distance_u32(ubuf, pn, &d2);
                    rho = ss_rho(sqrt((double)d2) / 4294967296.0, pn);
                    if (rho < least[i][j]) least[i][j] = rho;
                    if (rho < all[i]) all[i] = rho;
                }
            }
            lowp[i] = low_power(pk[i], 1024, 8, ubuf, dbl);
        }
        printf("\npmj02bn against pmj02: least rho over 8 seeds of the prefixes of 4^k points, and the\n"
               "low-frequency power (n = 1024, 8 seeds)\n%-10s", "sampler");
        for (pn = 4; pn <= 4096u; pn *= 4u) printf("  rho@%-5u", pn);
        printf("  %-8s %s\n", "least", "low");
        for (i = 0; i < 2; ++i) {
            printf("%-10s", ss_kind_name((ss_kind)pk[i]));
            for (a = 0; a < 6u; ++a) {
                printf("  %-9.3f", least[i][a]);
                if (csv) fprintf(csv, "%s,%u,rho_min_prefix,%.4f,\n", ss_kind_name((ss_kind)pk[i]), 4u << (2u * a), least[i][a]);
            }
            printf("  %-8.3f %.4f\n", all[i], lowp[i]);
            if (csv) fprintf(csv, "%s,1024,low_power,%.4f,\n", ss_kind_name((ss_kind)pk[i]), lowp[i]);
        }
        add_target("pmj02bn: least rho of the 4^k prefixes <= 4096 over pmj02's", all[1] / all[0], 0, 2.0);
        for (a = 0; a < 6u; ++a) {
            char nm[64];
            snprintf(nm, sizeof nm, "pmj02bn: least rho of the %u-point prefix over pmj02's", 4u << (2u * a));
            add_target(nm, least[1][a] / least[0][a], 0, 2.0);
        }
        add_target("pmj02bn: low-frequency power over pmj02's (n = 1024)", lowp[1] / lowp[0], 1, 0.7);
    }
    if (csv) fclose(csv);
    fflush(stdout);
}

/* ============================== spectrum pictures ============================== */

typedef struct spec_job {
    int kind, k0, k1, r, err;
    uint32_t n;
    double *p, count;
    uint32_t *buf;
    double *dbl;
} spec_job;

/* Adds the periodograms of sets k0..k1-1 (seeds 101 + k) into p. */
static void *spec_pass(void *arg)
{
    spec_job *jb = (spec_job *)arg;
    int k, i;
    for (k = jb->k0; k < jb->k1; ++k) {
        int m = ss_generate_u32((ss_kind)jb->kind, 101u + (uint32_t)k, jb->n, jb->buf);
        if (m <= 0) {
            jb->err = m;
            return NULL;
        }
        for (i = 0; i < 2 * m; ++i) jb->dbl[i] = ss_to_double(jb->buf[i]);
        ss_periodogram_add(jb->dbl, (uint32_t)m, jb->r, jb->p);
        jb->count += m;
    }
    return NULL;
}

static int spectrum(result *r, const char *dir, int quick, double *pts_scratch, uint32_t *ubuf)
{
    const uint32_t n = 1024;
    const int R = quick ? 128 : 224, K = quick ? 4 : 8, W = 2 * R + 1;
    double *p = (double *)calloc((size_t)W * W, sizeof(double));
    double *mean = (double *)malloc((R + 1) * sizeof(double));
    double *an = (double *)malloc((R + 1) * sizeof(double));
    double *fx = (double *)malloc((R + 1) * sizeof(double));
    double count = 0;
    image im;
    int k, i, j, ok = 1, m = 0;
    char path[1024], buf[128];
    const char *name = ss_kind_name((ss_kind)r->kind);
    if (!p || !mean || !an || !fx || !img_new(&im, 1330, 380)) {
        free(p);
        free(mean);
        free(an);
        free(fx);
        return 0;
    }
    /* the K periodograms, half of them on a second thread */
    {
        spec_job jb[2];
        pthread_t th;
        int started;
        double *p2 = (double *)calloc((size_t)W * W, sizeof(double));
        for (k = 0; k < 2; ++k) {
            jb[k].kind = r->kind;
            jb[k].k0 = k ? K / 2 : 0;
            jb[k].k1 = k ? K : K / 2;
            jb[k].r = R;
            jb[k].n = n;
            jb[k].p = k ? p2 : p;
            jb[k].buf = (uint32_t *)malloc(2 * sizeof(uint32_t) * n);
            jb[k].dbl = (double *)malloc(2 * sizeof(double) * n);
            jb[k].err = (!jb[k].buf || !jb[k].dbl || !p2) ? SS_ERR_NOMEM : 0;
            jb[k].count = 0;
        }
        started = jb[1].err == 0 && pthread_create(&th, NULL, spec_pass, &jb[1]) == 0;
        if (jb[1].err == 0 && !started) spec_pass(&jb[1]);
        if (jb[0].err == 0) spec_pass(&jb[0]);
        if (started) pthread_join(th, NULL);
        ok = jb[0].err == 0 && jb[1].err == 0;
        if (ok)
            for (i = 0; i < W * W; ++i) p[i] += p2[i];
        count = jb[0].count + jb[1].count;
        for (k = 0; k < 2; ++k) {
            free(jb[k].buf);
            free(jb[k].dbl);
        }
        free(p2);
    }
    /* panel 1: the first set */
    m = ok ? ss_generate_u32((ss_kind)r->kind, 101u, n, ubuf) : 0;
    for (i = 0; i < 2 * m; ++i) pts_scratch[i] = ss_to_double(ubuf[i]);
    for (i = 0; i < m; ++i) {
        int x = 20 + (int)(pts_scratch[2 * i] * 300), y = 50 + (int)((1 - pts_scratch[2 * i + 1]) * 300);
        img_rect(&im, x - 1, y - 1, x, y, 0x000000);
    }
    if (!ok) {
        free(p);
        free(mean);
        free(an);
        free(fx);
        free(im.px);
        return 0;
    }
    for (i = 0; i < W * W; ++i) p[i] /= K;
    count /= K;
    r->spec_n = count;
    ss_radial_power(p, R, mean, an);
    ss_spectral_stats(p, R, (uint32_t)floor(count + 0.5), &r->nu_eff, &r->osc);
    /* frame of panel 1 */
    img_line(&im, 19, 49, 320, 49, 0x000000, 1);
    img_line(&im, 19, 350, 320, 350, 0x000000, 1);
    img_line(&im, 19, 49, 19, 350, 0x000000, 1);
    img_line(&im, 320, 49, 320, 350, 0x000000, 1);
    snprintf(buf, sizeof buf, "%s, %d POINTS", name, m);
    draw_text(&im, 20, 30, buf, 0x000000, 1);
    /* panel 2: the periodogram, DC removed, 0..2 mapped to black..white (3 x 1.0 = grey) */
    for (j = 0; j < 300; ++j)
        for (i = 0; i < 300; ++i) {
            int gx = i * W / 300, gy = (299 - j) * W / 300;
            double v = (gx == R && gy == R) ? 0.0 : p[(size_t)gy * W + gx] / 2.0;
            int g = (int)(255.0 * (v < 0 ? 0 : v > 1 ? 1 : v));
            img_set(&im, 340 + i, 50 + j, (unsigned)(g << 16 | g << 8 | g));
        }
    snprintf(buf, sizeof buf, "PERIODOGRAM, %d SETS, |F| <= %d", K, R);
    draw_text(&im, 340, 30, buf, 0x000000, 1);
    /* panel 3: radial mean; panel 4: anisotropy in dB */
    for (i = 0; i <= R; ++i) {
        fx[i] = i / sqrt(count);
        an[i] = an[i] > 0 ? 10.0 * log10(an[i]) : -30.0;
    }
    {
        axes a;
        series s;
        double one[2] = {1.0, 1.0}, xs[2];
        a.x = 710;
        a.y = 50;
        a.w = 280;
        a.h = 260;
        a.logx = a.logy = 0;
        a.x0 = 0;
        a.x1 = R / sqrt(count);
        a.y0 = 0;
        a.y1 = 3;
        snprintf(buf, sizeof buf, "NU_EFF %.3f  OSC %.2f", r->nu_eff, r->osc);
        draw_axes(&im, &a, "RADIAL MEAN", "FREQUENCY / SQRT(N)", "POWER");
        xs[0] = 0;
        xs[1] = a.x1;
        s.name = "one";
        s.color = 0x999999;
        s.n = 2;
        s.x = xs;
        s.y = one;
        draw_series(&im, &a, &s);
        for (i = 0; i <= R; ++i)
            if (mean[i] > 3) mean[i] = 3;
        s.color = 0x1f77b4;
        s.n = R;
        s.x = fx + 1;
        s.y = mean + 1;
        draw_series(&im, &a, &s);
        draw_text(&im, 720, 60, buf, 0x000000, 1);
        a.x = 1040;
        a.y0 = -20;
        a.y1 = 10;
        draw_axes(&im, &a, "ANISOTROPY", "FREQUENCY / SQRT(N)", "DB");
        for (i = 0; i <= R; ++i)
            if (an[i] > 10) an[i] = 10;
            else if (an[i] < -20) an[i] = -20;
        s.y = an + 1;
        s.color = 0xd62728;
        draw_series(&im, &a, &s);
    }
    snprintf(path, sizeof path, "%s/spectrum_%s.png", dir, name);
    ok = write_png(path, &im);
    free(p);
    free(mean);
    free(an);
    free(fx);
    free(im.px);
    return ok;
}

/* ============================== plots of the sweep ============================== */

/* The sweep's samplers by family (the family column of SS_KIND_LIST), one row of panels each
   (a panel per integrand), with the core's kinds (random) first in every row as the
   reference: sixteen curves in one panel cannot be told apart. A family of more kinds than a
   row has styles for takes more rows. */
#define PLOT_ROW 8 /* curves a row: the styles below */
#define PLOT_FAMILY(kind, id, name, family, fn, access, order, out, limit) #family,
static const char *const kind_family[SS_KIND_COUNT] = {SS_KIND_LIST(PLOT_FAMILY)};
#undef PLOT_FAMILY

typedef struct plot_group {
    const char *title; /* the family */
    ss_kind kinds[PLOT_ROW]; /* the core's kinds first, the reference */
    int nk;
} plot_group;

/* The rows, at most max; returns their count. */
static int plot_groups(plot_group *g, int max)
{
    int ng = 0, k, j, nref = 0;
    ss_kind ref[PLOT_ROW];
    for (k = 0; k < SS_KIND_COUNT && nref < PLOT_ROW - 1; ++k)
        if (strcmp(kind_family[k], "CORE") == 0) ref[nref++] = (ss_kind)k;
    for (k = 0; k < SS_KIND_COUNT; ++k) {
        int first = 1;
        if (strcmp(kind_family[k], "CORE") == 0) continue;
        for (j = 0; j < k; ++j) /* each family once, where it first appears */
            if (strcmp(kind_family[j], kind_family[k]) == 0) first = 0;
        if (!first) continue;
        for (j = k; j < SS_KIND_COUNT; ++j) {
            if (strcmp(kind_family[j], kind_family[k]) != 0) continue;
            if (ng == 0 || g[ng - 1].title != kind_family[k] || g[ng - 1].nk == PLOT_ROW) {
                if (ng == max) return ng;
                g[ng].title = kind_family[k];
                memcpy(g[ng].kinds, ref, sizeof ref[0] * (size_t)nref);
                g[ng].nk = nref;
                ++ng;
            }
            g[ng - 1].kinds[g[ng - 1].nk++] = (ss_kind)j;
        }
    }
    return ng;
}

/* Colours, markers and dashes by position in a group (0 = random: grey, crosses, dashed). */
static const unsigned group_colors[PLOT_ROW] = {0x808080, 0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e,
                                         0x9467bd, 0x8c564b, 0xe377c2};

/* A marker of the given shape centred on (x, y): 0 cross, 1 circle, 2 square, 3 triangle,
   4 diamond, 5 plus, 6 inverted triangle, 7 filled square. */
static void draw_marker(image *im, double x, double y, int shape, unsigned rgb)
{
    int cx = (int)floor(x + 0.5), cy = (int)floor(y + 0.5), r = 4, i, j;
    switch (shape) {
    case 0:
        img_line(im, cx - r, cy - r, cx + r, cy + r, rgb, 2);
        img_line(im, cx - r, cy + r, cx + r, cy - r, rgb, 2);
        break;
    case 1:
        for (j = -r - 1; j <= r + 1; ++j)
            for (i = -r - 1; i <= r + 1; ++i) {
                int d = i * i + j * j;
                if (d <= (r + 1) * (r + 1) && d >= (r - 1) * (r - 1)) img_set(im, cx + i, cy + j, rgb);
            }
        break;
    case 2:
        img_line(im, cx - r, cy - r, cx + r, cy - r, rgb, 2);
        img_line(im, cx - r, cy + r, cx + r, cy + r, rgb, 2);
        img_line(im, cx - r, cy - r, cx - r, cy + r, rgb, 2);
        img_line(im, cx + r, cy - r, cx + r, cy + r, rgb, 2);
        break;
    case 3:
    case 6: {
        int s = shape == 3 ? 1 : -1;
        img_line(im, cx, cy - s * r, cx - r, cy + s * r, rgb, 2);
        img_line(im, cx, cy - s * r, cx + r, cy + s * r, rgb, 2);
        img_line(im, cx - r, cy + s * r, cx + r, cy + s * r, rgb, 2);
        break;
    }
    case 4:
        img_line(im, cx, cy - r - 1, cx + r + 1, cy, rgb, 2);
        img_line(im, cx + r + 1, cy, cx, cy + r + 1, rgb, 2);
        img_line(im, cx, cy + r + 1, cx - r - 1, cy, rgb, 2);
        img_line(im, cx - r - 1, cy, cx, cy - r - 1, rgb, 2);
        break;
    case 5:
        img_line(im, cx - r - 1, cy, cx + r + 1, cy, rgb, 2);
        img_line(im, cx, cy - r - 1, cx, cy + r + 1, rgb, 2);
        break;
    default:
        img_rect(im, cx - r + 1, cy - r + 1, cx + r - 1, cy + r - 1, rgb);
        break;
    }
}

/* A polyline with a dash pattern (0 solid, 1 dashed, 2 dotted; the pattern runs on along the
   whole line) and a marker at every point. */
static const int dash_on[3] = {1000000, 9, 3}, dash_period[3] = {1000000, 14, 7};
static int dash_of(int j) { return j == 0 ? 1 : j % 3; }

static void draw_styled(image *im, const axes *a, const series *s, int dash, int marker)
{
    double run = 0;
    int i;
    for (i = 0; i + 1 < s->n; ++i) {
        double x0, y0, x1, y1, len;
        int k, steps;
        if (!(s->y[i] > 0 && s->y[i + 1] > 0)) continue;
        x0 = ax_px(a, s->x[i]);
        y0 = ax_py(a, s->y[i]);
        x1 = ax_px(a, s->x[i + 1]);
        y1 = ax_py(a, s->y[i + 1]);
        len = sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
        steps = (int)ceil(len) + 1;
        for (k = 0; k < steps; ++k) {
            double t0 = (double)k / steps, t1 = (double)(k + 1) / steps;
            if ((int)fmod(run + t0 * len, dash_period[dash]) < dash_on[dash])
                img_line(im, x0 + t0 * (x1 - x0), y0 + t0 * (y1 - y0), x0 + t1 * (x1 - x0),
                         y0 + t1 * (y1 - y0), s->color, 2);
        }
        run += len;
    }
    for (i = 0; i < s->n; ++i)
        if (s->y[i] > 0) draw_marker(im, ax_px(a, s->x[i]), ax_py(a, s->y[i]), marker, s->color);
}

static int sweep_plot(const result *res, int nres, int vs_time, const char *path)
{
    image im;
    static const int pw = 300, ph = 230, gx = 100, gy = 110, legend = 330;
    plot_group groups[SS_KIND_COUNT];
    int NG = plot_groups(groups, SS_KIND_COUNT);
    int f, g, i, j, ok, m;
    double xb[PLOT_ROW][MAXN_LIST], yb[PLOT_ROW][MAXN_LIST];
    series s[PLOT_ROW];
    if (!img_new(&im, 70 + NINT * (pw + gx) + legend, 60 + NG * (ph + gy)))
        return 0;
    draw_text(&im, 70, 14,
              vs_time ? "RMSE AGAINST THE TIME TO MAKE THE SET, 256 SEEDS, N A POWER OF 2"
                      : "RMSE AGAINST N, 256 SEEDS, N A POWER OF 2",
              0x000000, 2);
    for (g = 0; g < NG; ++g) {
        const plot_group *pg = &groups[g];
        int ns = 0, idx[PLOT_ROW];
        for (j = 0; j < pg->nk; ++j)
            for (i = 0; i < nres; ++i)
                if (res[i].kind == (int)pg->kinds[j]) {
                    idx[ns] = j;
                    s[ns].name = ss_kind_name(pg->kinds[j]);
                    s[ns].color = group_colors[j];
                    s[ns].n = 0;
                    s[ns].x = xb[ns];
                    s[ns].y = yb[ns];
                    ++ns;
                    break;
                }
        for (f = 0; f < NINT; ++f) {
            axes a;
            char title[96];
            for (j = 0; j < ns; ++j) {
                const result *r = NULL;
                for (i = 0; i < nres; ++i)
                    if (strcmp(ss_kind_name((ss_kind)res[i].kind), s[j].name) == 0) r = &res[i];
                /* the powers of two only, so that the lines are readable */
                for (m = i = 0; r && i < r->nn; ++i)
                    if (is_pow2(r->n[i])) {
                        xb[j][m] = vs_time ? r->ns[i] * r->points[i] * 1e-3 : r->n[i];
                        yb[j][m] = r->rmse[i][f];
                        ++m;
                    }
                s[j].n = m;
            }
            fit_log_axes(&a, s, ns);
            a.x = 70 + f * (pw + gx);
            a.y = 60 + 30 + g * (ph + gy);
            a.w = pw;
            a.h = ph;
            snprintf(title, sizeof title, "%s", ss_integrand_name((ss_integrand)f));
            draw_axes(&im, &a, title, vs_time ? "MICROSECONDS PER SET" : "N (POINTS)", "RMSE");
            for (j = ns - 1; j >= 0; --j) draw_styled(&im, &a, &s[j], dash_of(idx[j]), idx[j]);
        }
        /* the row's legend at its right */
        {
            int x = 70 + NINT * (pw + gx) - 30, y = 60 + 30 + g * (ph + gy);
            draw_text(&im, x, y - 4, pg->title, 0x000000, 2);
            for (j = 0; j < ns; ++j) {
                int ly = y + 24 + j * 26, k;
                for (k = 0; k < 40; ++k)
                    if (k % dash_period[dash_of(idx[j])] < dash_on[dash_of(idx[j])])
                        img_rect(&im, x + k, ly, x + k, ly + 1, s[j].color);
                draw_marker(&im, x + 20, ly, idx[j], s[j].color);
                draw_text(&im, x + 52, ly - 7, s[j].name, s[j].color == 0x808080 ? 0x606060 : s[j].color, 2);
            }
        }
    }
    ok = write_png(path, &im);
    free(im.px);
    return ok;
}

/* ============================== main ============================== */

/* What the manual says the blue-noise methods cost, measured (DIR/bluenoise_costs.csv:
   measure,n,value): dartstrat's two resolutions (bit rows, its default exclusion2 = 4, and
   site by site, which exclusion2 = 5 needs) against jittered, best of 3 in one run; Bridson's
   uncovered fraction (random probes farther than the radius from every point: darts a maximal
   set would still take) per k at n = 4096, with Poisson, maximal, as the control; Poisson's
   count and time per point as n grows. */
static double uncovered(const uint32_t *xy, int m, double r, uint32_t seed)
{
    /* cells of side >= r: a point within r of a probe is in the probe's 3 x 3 cells */
    int g = (int)(1.0 / r), i, free_ = 0, probes = 1 << 16;
    int *head, *next;
    if (g < 1) g = 1;
    if (g > 2048) g = 2048;
    head = (int *)malloc(sizeof(int) * (size_t)g * (size_t)g);
    next = (int *)malloc(sizeof(int) * (size_t)(m > 0 ? m : 1));
    if (!head || !next) {
        free(head);
        free(next);
        return -1;
    }
    for (i = 0; i < g * g; ++i) head[i] = -1;
    for (i = 0; i < m; ++i) {
        int cx = (int)(ss_to_double(xy[2 * i]) * g), cy = (int)(ss_to_double(xy[2 * i + 1]) * g);
        next[i] = head[cy * g + cx];
        head[cy * g + cx] = i;
    }
    for (i = 0; i < probes; ++i) {
        double px = ss_to_double(ss_rand(ss_key(seed, 0x51u), (uint32_t)i));
        double py = ss_to_double(ss_rand(ss_key(seed, 0x52u), (uint32_t)i));
        int cx = (int)(px * g), cy = (int)(py * g), dx, dy, hit = 0;
        for (dy = -1; dy <= 1 && !hit; ++dy)
            for (dx = -1; dx <= 1 && !hit; ++dx) {
                int x = cx + dx, y = cy + dy, j;
                if (x < 0 || y < 0 || x >= g || y >= g) continue;
                for (j = head[y * g + x]; j >= 0 && !hit; j = next[j]) {
                    double ex = ss_to_double(xy[2 * j]) - px, ey = ss_to_double(xy[2 * j + 1]) - py;
                    hit = ex * ex + ey * ey < r * r;
                }
            }
        free_ += !hit;
    }
    free(head);
    free(next);
    return (double)free_ / probes;
}

static double best_of_3(ss_kind kind, uint32_t n, const ss_dartstrat_params *dp, uint32_t *ubuf, int *got)
{
    double best = 1e30;
    int t;
    for (t = 0; t < 3; ++t) {
        double t0 = now(), dt;
        *got = kind == SS_DARTSTRAT && dp ? ss_dartstrat_u32(7u + (uint32_t)t, n, dp, ubuf, NULL)
                                          : ss_generate_u32(kind, 7u + (uint32_t)t, n, ubuf);
        dt = now() - t0;
        if (dt < best) best = dt;
    }
    return best;
}

/* Bias of small sets: for every sampler, over 1024 seeds at n = 4, 16 and 64 (a sequence's:
   the prefixes of one 64-point set), the mean error of the estimates of two integrands of
   mean 1, 144 (x - 1/2)^2 (y - 1/2)^2 (weighted to the corners) and 3 (x^2 + y^2) / 2, over
   their RMS error; a set uniform over the seeds gives noise of about 1/32 (tests/test_core.c
   holds every kind outside the blue-noise family to 0.15). DIR/bias.csv. */
static void bias_small(const char *dir, uint32_t *ubuf)
{
    static const uint32_t ns[3] = {4, 16, 64};
    char path[1024];
    FILE *csv;
    int k;
    snprintf(path, sizeof path, "%s/bias.csv", dir);
    csv = fopen(path, "w");
    if (csv) fprintf(csv, "sampler,n,integrand,bias_over_rms\n");
    printf("\nbias of small sets: mean error over RMS error of the estimates over 1024 seeds (noise about 0.03)\n"
           "%-19s %-24s %s\n", "sampler", "corners, n = 4, 16, 64", "x^2 + y^2, n = 4, 16, 64");
    for (k = 0; k < (int)SS_KIND_COUNT; ++k) {
        double sum[3][2] = {{0, 0}, {0, 0}, {0, 0}}, sq[3][2] = {{0, 0}, {0, 0}, {0, 0}};
        int seq = ss_kind_progressive((ss_kind)k), ok = 1, m = 0, f;
        uint32_t s, a, i;
        if (!ss_kind_available((ss_kind)k)) continue;
        progress("bias %s", ss_kind_name((ss_kind)k), 0);
        for (s = 0; s < 1024u && ok; ++s) {
            double e[2] = {0, 0};
            for (a = 0, i = 0; a < 3u && ok; ++a) {
                if (!seq || a == 0u) {
                    m = ss_generate_u32((ss_kind)k, 0x5eed0000u + s, seq ? 64u : ns[a], ubuf);
                    ok = m > 0;
                    e[0] = e[1] = 0;
                    i = 0;
                }
                for (; ok && i < (uint32_t)m && i < ns[a]; ++i) {
                    double x = ss_to_double(ubuf[2u * i]), y = ss_to_double(ubuf[2u * i + 1u]);
                    e[0] += 144.0 * (x - 0.5) * (x - 0.5) * (y - 0.5) * (y - 0.5);
                    e[1] += 1.5 * (x * x + y * y);
                }
                for (f = 0; ok && f < 2; ++f) {
                    double v = e[f] / (double)i - 1.0; /* i: the points summed (a set may hold fewer) */
                    sum[a][f] += v;
                    sq[a][f] += v * v;
                }
            }
        }
        if (!ok) {
            printf("%-19s failed (%d)\n", ss_kind_name((ss_kind)k), m);
            continue;
        }
        printf("%-19s", ss_kind_name((ss_kind)k));
        for (f = 0; f < 2; ++f) {
            for (a = 0; a < 3u; ++a) {
                double r = sum[a][f] / sqrt(1024.0 * sq[a][f]);
                printf(" %+7.3f", r);
                if (csv) fprintf(csv, "%s,%u,%s,%.4f\n", ss_kind_name((ss_kind)k), ns[a], f ? "quadratic" : "corners", r);
            }
            printf(" ");
        }
        printf("\n");
    }
    if (csv) fclose(csv);
    fflush(stdout);
}

static void bluenoise_costs(const char *dir, int quick, uint32_t *ubuf)
{
    static const uint32_t ks[6] = {1, 2, 4, 12, 30, 100};
    uint32_t n = quick ? 16384u : 65536u, a, sd;
    char path[1024];
    FILE *csv;
    int got = 0;
    snprintf(path, sizeof path, "%s/bluenoise_costs.csv", dir);
    csv = fopen(path, "w");
    if (csv) fprintf(csv, "measure,n,value\n");
    if (ss_kind_available(SS_DARTSTRAT) && ss_kind_available(SS_JITTERED)) {
        ss_dartstrat_params bits, sites;
        double tj, tb, ts;
        ss_dartstrat_defaults(&bits);
        sites = bits;
        sites.exclusion2 = 5u;
        progress("blue noise %s", "dartstrat's resolutions", 0);
        tj = best_of_3(SS_JITTERED, n, NULL, ubuf, &got);
        tb = best_of_3(SS_DARTSTRAT, n, &bits, ubuf, &got);
        ts = best_of_3(SS_DARTSTRAT, n, &sites, ubuf, &got);
        printf("\ndartstrat at n = %u, time over jittered's (best of 3): bit rows (exclusion2 4) %.2f, "
               "site by site (exclusion2 5) %.2f; site by site over bit rows %.2f\n", n, tb / tj, ts / tj, ts / tb);
        if (csv)
            fprintf(csv, "dartstrat_bitrows_over_jittered,%u,%.4f\ndartstrat_sites_over_jittered,%u,%.4f\n"
                         "dartstrat_sites_over_bitrows,%u,%.4f\n", n, tb / tj, n, ts / tj, n, ts / tb);
    }
    if (ss_kind_available(SS_BRIDSON)) {
        double r = ss_bridson_radius(4096), pu = 0;
        uint32_t cap = ss_poisson_capacity(r);
        printf("uncovered fraction at n = 4096 (2^16 random probes farther than the radius from every point, mean of 4 seeds):");
        for (sd = 0; sd < 4u; ++sd) {
            int m = ss_poisson_u32(11u + sd, r, cap, ubuf);
            pu += m > 0 ? uncovered(ubuf, m, r, 90u + sd) / 4 : 0;
        }
        printf(" poisson %.5f;", pu);
        if (csv) fprintf(csv, "poisson_uncovered,4096,%.6f\n", pu);
        for (a = 0; a < 6u; ++a) {
            double u = 0;
            for (sd = 0; sd < 4u; ++sd) {
                int m = ss_bridson_u32(11u + sd, r, ks[a], cap, ubuf);
                u += m > 0 ? uncovered(ubuf, m, r, 90u + sd) / 4 : 0;
            }
            printf(" bridson k=%u %.5f", ks[a], u);
            if (csv) fprintf(csv, "bridson_uncovered_k%u,4096,%.6f\n", ks[a], u);
        }
        printf("\n");
    }
    if (ss_kind_available(SS_POISSON)) {
        uint32_t pn[3] = {1024u, 16384u, 262144u}, np = quick ? 2u : 3u;
        double t0n = 0;
        printf("poisson (ss_generate): points returned and time per point over the time per point at n = 1024:");
        for (a = 0; a < np; ++a) {
            double t = best_of_3(SS_POISSON, pn[a], NULL, ubuf, &got), per = got > 0 ? t / got : 0;
            if (a == 0) t0n = per;
            printf(" n %u: %d points, %.2f;", pn[a], got, t0n > 0 ? per / t0n : 0);
            if (csv) fprintf(csv, "poisson_points,%u,%d\npoisson_time_per_point_over_1024,%u,%.4f\n", pn[a], got, pn[a],
                             t0n > 0 ? per / t0n : 0);
        }
        printf("\n");
    }
    if (csv) fclose(csv);
    fflush(stdout);
}


int main(int argc, char **argv)
{
    const char *dir = "build/bench", *npm_dir = NULL;
    int only_renderer = 0;
    int quick = 0, i, j, f, nres = 0, kinds[SS_KIND_COUNT];
    result *res;
    uint32_t *ubuf, *ubufs[NTHREADS];
    double *dbl, *dbls[NTHREADS];
    float *fbuf;
    FILE *csv;
    char path[1024];
    uint32_t nlist[MAXN_LIST];
    int nn = 0, k, maxk;
    static const double target[NINT] = {1e-3, 1e-4, 1e-4, 1e-3, 1e-3};

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--quick") == 0) quick = 1;
        else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) dir = argv[++i];
        else if (strcmp(argv[i], "--npm") == 0 && i + 1 < argc) npm_dir = argv[++i];
        else if (strcmp(argv[i], "--renderer") == 0) only_renderer = 1;
        else {
            fprintf(stderr, "usage: bench [--quick] [--out DIR] [--npm NPM_DIR] [--renderer]\n");
            return 2;
        }
    }
    t_start = now();
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "bench: cannot create %s\n", dir);
        return 1;
    }
    maxk = quick ? 12 : 18;
    for (k = 4; k <= maxk; ++k) {
        nlist[nn++] = 1u << k;
        if (k < maxk) nlist[nn++] = (uint32_t)floor(pow(2.0, k + 0.5) + 0.5);
    }
    res = (result *)calloc(SS_KIND_COUNT, sizeof *res);
    ubuf = (uint32_t *)malloc(sizeof(uint32_t) * 2 * ((size_t)1 << 22));
    dbl = (double *)malloc(sizeof(double) * 2 * ((size_t)1 << maxk));
    ubufs[0] = ubuf;
    dbls[0] = dbl;
    for (i = 1; i < NTHREADS; ++i) {
        ubufs[i] = (uint32_t *)malloc(sizeof(uint32_t) * 2 * ((size_t)1 << maxk));
        dbls[i] = (double *)malloc(sizeof(double) * 2 * ((size_t)1 << maxk));
        if (!ubufs[i] || !dbls[i]) {
            fprintf(stderr, "bench: out of memory\n");
            return 1;
        }
    }
    fbuf = (float *)malloc(sizeof(float) * 2 * ((size_t)1 << 22));
    if (!res || !ubuf || !dbl || !fbuf) {
        fprintf(stderr, "bench: out of memory\n");
        return 1;
    }
    memset(fbuf, 0, sizeof(float) * 2 * ((size_t)1 << 22));
    memset(ubuf, 0, sizeof(uint32_t) * 2 * ((size_t)1 << 22));
    for (k = 0; k < (int)SS_KIND_COUNT; ++k)
        if (ss_kind_available((ss_kind)k)) kinds[nres++] = k;
    if (only_renderer) { /* bench --renderer: that section alone */
        renderer_pattern(dir, quick, fbuf);
        return 0;
    }

    /* ---- the sweep ---- */
    {
        /* Per-sampler budget in CPU seconds (both threads), so the scope does not depend on
           what else the machine runs: the sweep stops before a size whose predicted cost would
           exceed it. Above n = 4096 a sampler slower than 300 ns/sample measures only the
           powers of two. Each sampler also gets its share of a wall-clock budget for the sweep,
           which keeps the whole run bounded on a busy machine. */
        double budget = quick ? 8.0 : 150.0, wall_cap = quick ? 50.0 : 420.0;
        for (i = 0; i < nres; ++i) {
            result *r = &res[i];
            double c0 = cpu_now(), last = 0, last_n = 0;
            /* this sampler's share of the wall-clock time left (the fast ones use little of
               it, which leaves more to the slow ones that come later) */
            double w0 = now(), wall_share = (wall_cap - (w0 - t_start)) / (nres - i);
            r->kind = kinds[i];
            progress("sweep %s", ss_kind_name((ss_kind)r->kind), 0);
            for (j = 0; j < nn; ++j) {
                double used = cpu_now() - c0;
                uint32_t n = nlist[j];
                if (r->nn > 0) {
                    double cost_pt = last / (last_n * NSEEDS), ns_now = r->ns[r->nn - 1];
                    if (!is_pow2(n) && n > 4096 && ns_now > 300) continue;
                    double wall_used = now() - w0, wall_pred = wall_used / (used > 0 ? used : 1e-9) *
                                                                  cost_pt * (double)n * NSEEDS * 1.3;
                    int over_cpu = used + cost_pt * (double)n * NSEEDS * 1.3 > budget;
                    /* up to 2^16 only the slow samplers (> 300 ns/sample) are held to the
                       wall-clock share; the others always get there */
                    int over_wall = (n > 65536 || ns_now > 300) && wall_used + wall_pred > wall_share;
                    if (n > 1024 && (over_cpu || over_wall)) {
                        fprintf(stderr, "[bench] %s: stopping before n = %u (%s)\n", ss_kind_name((ss_kind)r->kind),
                                n, over_cpu ? "CPU budget" : "share of the wall-clock budget");
                        break;
                    }
                }
                if (!measure(r, r->nn, n, ubufs, dbls, NSEEDS)) break; /* said on stderr */
                r->nn++;
                last = cpu_now() - c0 - used;
                last_n = n;
                if (n >= 16384) progress("  %s n=%.0f", ss_kind_name((ss_kind)r->kind), n);
            }
            fit(r);
        }
    }

    /* ---- results.csv ---- */
    snprintf(path, sizeof path, "%s/results.csv", dir);
    csv = fopen(path, "w");
    if (!csv) {
        fprintf(stderr, "bench: cannot write %s\n", path);
        return 1;
    }
    fprintf(csv, "sampler,n,integrand,rmse,ns_per_sample,points,seeds\n");
    for (i = 0; i < nres; ++i)
        for (j = 0; j < res[i].nn; ++j)
            for (f = 0; f < NINT; ++f)
                fprintf(csv, "%s,%u,%s,%.6e,%.4f,%.2f,%d\n", ss_kind_name((ss_kind)res[i].kind), res[i].n[j],
                        ss_integrand_name((ss_integrand)f), res[i].rmse[j][f], res[i].ns[j], res[i].points[j],
                        NSEEDS);
    fclose(csv);

    /* ---- tables ---- */
    printf("\nRMSE over %d seeds (points as exact doubles); ns/sample of ss_generate_u32\n", NSEEDS);
    printf("%-18s %8s %10s %10s %10s %10s %10s %9s\n", "sampler", "n", "disc", "gaussian", "bilinear",
           "triangle", "step", "ns/sample");
    for (i = 0; i < nres; ++i)
        for (j = 0; j < res[i].nn; ++j) {
            uint32_t n = res[i].n[j];
            if (!(n == 64 || n == 1024 || n == 4096 || n == 65536 || (n == 262144))) continue;
            printf("%-18s %8u", ss_kind_name((ss_kind)res[i].kind), n);
            for (f = 0; f < NINT; ++f) printf(" %10.3e", res[i].rmse[j][f]);
            printf(" %9.2f\n", res[i].ns[j]);
        }
    printf("\nconvergence slopes of RMSE: least squares over powers of two 16..max (over all n in brackets)\n");
    printf("%-18s %8s", "sampler", "max n");
    for (f = 0; f < NINT; ++f) printf(" %16s", ss_integrand_name((ss_integrand)f));
    printf("\n");
    for (i = 0; i < nres; ++i) {
        printf("%-18s %8u", ss_kind_name((ss_kind)res[i].kind), res[i].nn ? res[i].n[res[i].nn - 1] : 0);
        for (f = 0; f < NINT; ++f) printf("    %5.2f (%5.2f)", res[i].slope_p2[f], res[i].slope_all[f]);
        printf("\n");
    }
    printf("\ntime to reach a target RMSE (microseconds per set, from the fitted log RMSE vs log time\n"
           "line over the powers of two; * = extrapolated beyond the largest n measured)\n");
    printf("%-18s", "sampler");
    for (f = 0; f < NINT; ++f) {
        char h[40];
        snprintf(h, sizeof h, "%s %.0e", ss_integrand_name((ss_integrand)f), target[f]);
        printf(" %15s", h);
    }
    printf("\n");
    for (i = 0; i < nres; ++i) {
        printf("%-18s", ss_kind_name((ss_kind)res[i].kind));
        for (f = 0; f < NINT; ++f) {
            double b = res[i].tte_b[f], t;
            if (b >= 0) {
                printf(" %15s", "never");
                continue;
            }
            t = exp((log(target[f]) - res[i].tte_a[f]) / b) * 1e-3;
            {
                double tmax = res[i].nn ? res[i].ns[res[i].nn - 1] * res[i].points[res[i].nn - 1] * 1e-3 : 0;
                printf(" %14.4g%s", t, t > tmax ? "*" : " ");
            }
        }
        printf("\n");
    }
    fflush(stdout);
    snprintf(path, sizeof path, "%s/slopes.csv", dir);
    csv = fopen(path, "w");
    if (csv) {
        fprintf(csv, "sampler,integrand,slope_pow2,slope_all,max_n,target_rmse,time_to_target_us\n");
        for (i = 0; i < nres; ++i)
            for (f = 0; f < NINT; ++f) {
                double b = res[i].tte_b[f];
                fprintf(csv, "%s,%s,%.4f,%.4f,%u,%.0e,%.6g\n", ss_kind_name((ss_kind)res[i].kind),
                        ss_integrand_name((ss_integrand)f), res[i].slope_p2[f], res[i].slope_all[f],
                        res[i].nn ? res[i].n[res[i].nn - 1] : 0, target[f],
                        b < 0 ? exp((log(target[f]) - res[i].tte_a[f]) / b) * 1e-3 : HUGE_VAL);
            }
        fclose(csv);
    }

    /* the convergence targets of the stratified blue-noise samplers (powers of two) */
    for (i = 0; i < nres; ++i) {
        if (res[i].kind == SS_DARTSTRAT_JITTERED) {
            add_target("dartstrat-jittered: disc RMSE slope (powers of two)", res[i].slope_p2[SS_INT_DISC], 1, -0.72);
            add_target("dartstrat-jittered: gaussian RMSE slope (powers of two)", res[i].slope_p2[SS_INT_GAUSSIAN], 1, -0.95);
        }
        if (res[i].kind == SS_PMJ02BN)
            add_target("pmj02bn: gaussian RMSE slope (powers of two)", res[i].slope_p2[SS_INT_GAUSSIAN], 1, -1.35);
    }

    /* ---- plots ---- */
    snprintf(path, sizeof path, "%s/error_vs_n.png", dir);
    sweep_plot(res, nres, 0, path);
    snprintf(path, sizeof path, "%s/error_vs_time.png", dir);
    sweep_plot(res, nres, 1, path);

    /* ---- speed ratios ---- */
    {
        /* contenders: reference, memset, GSL peers, every sampler; at 2^22 unless a sampler is
           too slow for it (then the largest power of two that fits ~1.5 s, said in the csv),
           plus jittered, PMJ and dartstrat at 2^20 */
        enum { MAXC = 64 };
        int who[MAXC], nc = 0, rounds = quick ? 3 : 5, c, rd;
        uint32_t cn[MAXC];
        double best[MAXC];
        double cap = quick ? 0.5 : 1.5;
        int jit = -1, pmj = -1, dart = -1, dj = -1, sob = -1, hal = -1, gs = -1, gh = -1;
        int p16 = -1, bn16 = -1;
        FILE *sp;
        progress("speed ratios%s", "", 0);
        who[nc] = C_REF; cn[nc++] = 1u << 22;
        who[nc] = C_MEMSET; cn[nc++] = 1u << 22;
        who[nc] = C_REF; cn[nc++] = 1u << 20;
        who[nc] = C_MEMSET; cn[nc++] = 1u << 20;
        gs = nc; who[nc] = C_GSL_SOBOL; cn[nc++] = 1u << 22;
        gh = nc; who[nc] = C_GSL_HALTON; cn[nc++] = 1u << 22;
        for (i = 0; i < nres; ++i) {
            int kd = res[i].kind;
            /* the largest n <= 2^22 whose run fits the cap, found by doubling from 2^16 with
               real runs (the cost per point of some samplers grows with n) */
            uint32_t n = 1u << 16;
            double t = run_once(kd, n, fbuf, 777u);
            while (n < (1u << 22) && t * 2.2 <= cap) {
                n <<= 1;
                t = run_once(kd, n, fbuf, 777u);
            }
            who[nc] = kd;
            cn[nc] = n;
            if (kd == SS_SOBOL) sob = nc;
            if (kd == SS_HALTON) hal = nc;
            ++nc;
            if (kd == SS_JITTERED || kd == SS_PMJ || kd == SS_DARTSTRAT || kd == SS_DARTSTRAT_JITTERED) {
                if (n != (1u << 20)) {
                    who[nc] = kd;
                    cn[nc] = 1u << 20;
                    ++nc;
                }
                if (kd == SS_JITTERED) jit = nc - 1;
                if (kd == SS_PMJ) pmj = nc - 1;
                if (kd == SS_DARTSTRAT) dart = nc - 1;
                if (kd == SS_DARTSTRAT_JITTERED) dj = nc - 1;
            }
            if (kd == SS_PMJ02 || kd == SS_PMJ02BN) { /* and at 2^16, the size of the pmj02bn target */
                if (n != (1u << 16)) {
                    who[nc] = kd;
                    cn[nc] = 1u << 16;
                    ++nc;
                }
                if (kd == SS_PMJ02) p16 = nc - 1;
                else bn16 = nc - 1;
            }
        }
        for (c = 0, rd = nc; c < rd; ++c) {
            best[c] = HUGE_VAL;
            if (cn[c] != (1u << 20) && cn[c] != (1u << 22)) { /* timed alongside a reference */
                who[nc] = C_REF;
                cn[nc] = cn[c];
                best[nc] = HUGE_VAL;
                ++nc;
            }
        }
        /* rounds interleave the contenders; within a round a run under 50 ms is repeated
           three times back to back (the cheap ones are the most exposed to the machine's
           speed changes and to other load) */
        for (rd = 0; rd < rounds; ++rd)
            for (c = 0; c < nc; ++c) {
                int rep, nrep = (rd > 0 && best[c] < 0.05) ? 3 : 1;
                for (rep = 0; rep < nrep; ++rep) {
                    double t = run_once(who[c], cn[c], fbuf, 12345u + (uint32_t)rd);
                    if (t < best[c]) best[c] = t;
                }
            }
        snprintf(path, sizeof path, "%s/speed.csv", dir);
        sp = fopen(path, "w");
        if (sp) fprintf(sp, "subject,baseline,n,subject_ns_per_point,baseline_ns_per_point,ratio\n");
        printf("\nspeed at n = 2^22 unless said, one thread, ss_generate (floats), best of %d interleaved rounds (thread CPU time)\n",
               rounds);
        printf("%-18s %8s %10s %10s %10s\n", "generator", "n", "ns/point", "/reference", "/memset");
        for (c = 0; c < nc; ++c) {
            int rf = -1, ms = -1, d;
            if (who[c] == C_REF) continue;
            for (d = 0; d < nc; ++d) {
                if (who[d] == C_REF && cn[d] == cn[c] && rf < 0) rf = d;
                if (who[d] == C_MEMSET && cn[d] == cn[c] && ms < 0) ms = d;
            }
            if (who[c] == C_MEMSET) {
                printf("%-18s %8u %10.3f %10.3f %10s\n", "memset", cn[c], best[c] * 1e9 / cn[c],
                       best[c] / best[rf], "1");
                if (sp) fprintf(sp, "memset,reference,%u,%.4f,%.4f,%.4f\n", cn[c], best[c] * 1e9 / cn[c],
                                best[rf] * 1e9 / cn[c], best[c] / best[rf]);
                continue;
            }
            printf("%-18s %8u %10.3f %10.3f", who_name(who[c]), cn[c], best[c] * 1e9 / cn[c], best[c] / best[rf]);
            if (ms >= 0) printf(" %10.2f", best[c] / best[ms]);
            printf("\n");
            if (sp) {
                fprintf(sp, "%s,reference,%u,%.4f,%.4f,%.4f\n", who_name(who[c]), cn[c], best[c] * 1e9 / cn[c],
                        best[rf] * 1e9 / cn[c], best[c] / best[rf]);
                if (ms >= 0)
                    fprintf(sp, "%s,memset,%u,%.4f,%.4f,%.4f\n", who_name(who[c]), cn[c], best[c] * 1e9 / cn[c],
                            best[ms] * 1e9 / cn[c], best[c] / best[ms]);
            }
        }
        {
            int pairs[6][2];
            const char *pn[6] = {"sobol / gsl_sobol", "halton / gsl_halton", "pmj / jittered", "dartstrat / jittered",
                                 "dartstrat-jittered / jittered", "pmj02bn / pmj02"};
            pairs[0][0] = sob; pairs[0][1] = gs;
            pairs[1][0] = hal; pairs[1][1] = gh;
            pairs[2][0] = pmj; pairs[2][1] = jit;
            pairs[3][0] = dart; pairs[3][1] = jit;
            pairs[4][0] = dj; pairs[4][1] = jit;
            pairs[5][0] = bn16; pairs[5][1] = p16;
            printf("\n");
            if (dj >= 0 && jit >= 0)
                add_target("dartstrat-jittered: time per point over jittered's at 2^20",
                           (best[dj] / cn[dj]) / (best[jit] / cn[jit]), 1, 10.0);
            if (bn16 >= 0)
                add_target("pmj02bn: ns per point at 2^16", best[bn16] * 1e9 / cn[bn16], 1, 200.0);
            for (c = 0; c < 6; ++c) {
                int a = pairs[c][0], b = pairs[c][1];
                if (a < 0 || b < 0) {
                    printf("%-30s (not available)\n", pn[c]);
                    continue;
                }
                printf("%-30s n=%-8u %8.3f\n", pn[c], cn[a], (best[a] / cn[a]) / (best[b] / cn[b]));
                if (sp)
                    fprintf(sp, "%s,%s,%u,%.4f,%.4f,%.4f\n", who_name(who[a]), who_name(who[b]), cn[a],
                            best[a] * 1e9 / cn[a], best[b] * 1e9 / cn[b], (best[a] / cn[a]) / (best[b] / cn[b]));
            }
        }
        if (sp) fclose(sp);
        fflush(stdout);
    }

    /* ---- the renderer sampler ---- */
    renderer_pattern(dir, quick, fbuf);

    /* ---- blue noise ---- */
    bluenoise_quality(dir, quick, ubuf, dbl);
    bluenoise_costs(dir, quick, ubuf);
    bias_small(dir, ubuf);
    if (npm_dir) npm_peer(npm_dir, dir, ubuf);

    /* ---- spectra ---- */
    printf("\nspectral statistics at n = 1024 (Heck et al. 2013), min distance and discrepancies of one set\n");
    printf("%-18s %8s %8s %8s %10s %10s %10s\n", "sampler", "points", "nu_eff", "oscill.", "rho", "l2star",
           "wrap^2");
    for (i = 0; i < nres; ++i) {
        double d = 0, l2 = 0, wd = 0;
        int m;
        progress("spectrum %s", ss_kind_name((ss_kind)res[i].kind), 0);
        if (!spectrum(&res[i], dir, quick, dbl, ubuf)) {
            fprintf(stderr, "bench: spectrum of %s failed\n", ss_kind_name((ss_kind)res[i].kind));
            continue;
        }
        m = ss_generate_u32((ss_kind)res[i].kind, 101u, 1024, ubuf);
        for (j = 0; j < 2 * m; ++j) dbl[j] = ss_to_double(ubuf[j]);
        ss_min_distance(dbl, (uint32_t)m, 0, &d);
        ss_discrepancy(SS_DISC_L2STAR, dbl, (uint32_t)m, &l2);
        ss_discrepancy(SS_DISC_WRAPAROUND, dbl, (uint32_t)m, &wd);
        printf("%-18s %8.1f %8.3f %8.2f %10.3f %10.3e %10.3e\n", ss_kind_name((ss_kind)res[i].kind), res[i].spec_n,
               res[i].nu_eff, res[i].osc, ss_rho(d, (uint32_t)m), l2, wd);
    }
    write_targets(dir);
    printf("\nwrote %s/results.csv, speed.csv, bluenoise.csv, targets.csv, error_vs_n.png, error_vs_time.png, spectrum_*.png (%.1f s)\n", dir,
           now() - t_start);
    free(res);
    free(ubuf);
    free(dbl);
    free(fbuf);
    for (i = 1; i < NTHREADS; ++i) {
        free(ubufs[i]);
        free(dbls[i]);
    }
    return 0;
}
