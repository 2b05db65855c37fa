/* tests/test_analysis.c - the analysis family: discrepancies (expected values of random sets,
   fast path = exact path), periodogram (brute force, white noise averages 1, a grid's peaks),
   spectral statistics (exact on grids' closed-form periodograms and as documented on a random
   set's), minimum distance, integrands, error codes.

   Statistical checks use a tolerance of 4 standard errors, the standard error measured from
   the same samples (so the bound follows the real variance), and each also checks that this
   tolerance is below a stated fraction of the value, so that the test would fail on a wrong
   formula (a 10% error in a discrepancy, for instance). Seeds are fixed: the outcome is
   deterministic. */
#include <stdlib.h>

/* Allocation failure on demand: t_fail_at counts down the allocations (-1: none fails). */
static long t_fail_at = -1, t_live;
static void *t_malloc(size_t n)
{
    if (t_fail_at >= 0 && t_fail_at-- == 0) return NULL;
    ++t_live;
    return malloc(n);
}
static void t_free(void *p)
{
    --t_live;
    free(p);
}
#define STRATSAMP_MALLOC(sz) t_malloc(sz)
#define STRATSAMP_FREE(p) t_free(p)
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"

#include <math.h>
#include <string.h>

static double *points(uint32_t seed, uint32_t n)
{
    double *xy = (double *)malloc(2 * sizeof(double) * (n ? n : 1));
    if (xy && n) ss_generate_d(SS_RANDOM, seed, n, xy);
    return xy;
}

static int rel_close(double a, double b, double rel, double abs_tol)
{
    return fabs(a - b) <= rel * fabs(b) + abs_tol;
}

/* E[D^2] of n uniform points: L2-star^2 5/(36n), CD 7/(18n), WD 17/(36n). */
static void test_expected_discrepancy(void)
{
    const uint32_t n = 64, sets = 6000;
    const double expect[3] = {5.0 / 36.0 / 64.0, 7.0 / 18.0 / 64.0, 17.0 / 36.0 / 64.0};
    static const char *const names[3] = {"L2-star^2", "CD^2", "WD^2"};
    double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
    uint32_t s;
    int k;
    for (s = 0; s < sets; ++s) {
        double *xy = points(1000u + s, n);
        for (k = 0; k < 3; ++k) {
            double d = 0.0;
            ss_discrepancy_exact((ss_discrepancy_kind)k, xy, n, &d);
            if (k == 0) d *= d; /* scipy's L2-star is the square root */
            sum[k] += d;
            sq[k] += d * d;
        }
        free(xy);
    }
    for (k = 0; k < 3; ++k) {
        double mean = sum[k] / sets;
        double var = (sq[k] - sets * mean * mean) / (sets - 1.0);
        double tol = 4.0 * sqrt(var / sets);
        CHECK(fabs(mean - expect[k]) <= tol, "%s mean over %u sets of %u random points %.6g, "
              "expected %.6g +- %.3g", names[k], sets, n, mean, expect[k], tol);
        /* meaningful: a formula 10% off would be outside the tolerance */
        CHECK(tol < 0.05 * expect[k], "%s tolerance %.3g is not below 5%% of %.3g", names[k], tol,
              expect[k]);
        CHECK(fabs(1.1 * mean - expect[k]) > tol, "%s: a 10%% error would pass", names[k]);
    }
}

static void compare_paths(const char *what, const double *xy, uint32_t n)
{
    int k;
    for (k = 0; k < 3; ++k) {
        double a = -1, b = -2, c = -3;
        int r1 = ss_discrepancy_exact((ss_discrepancy_kind)k, xy, n, &a);
        int r2 = ss_discrepancy_fast((ss_discrepancy_kind)k, xy, n, &b);
        int r3 = ss_discrepancy((ss_discrepancy_kind)k, xy, n, &c);
        CHECK(r1 == SS_OK && r2 == SS_OK && r3 == SS_OK, "%s n=%u kind %d: codes %d %d %d", what,
              n, k, r1, r2, r3);
        CHECK(rel_close(b, a, 1e-10, 2e-14), "%s n=%u kind %d: fast %.17g exact %.17g", what, n, k,
              b, a);
        CHECK(c == (n <= SS_DISCREPANCY_EXACT_MAX ? a : b), "%s n=%u kind %d: ss_discrepancy "
              "picked the wrong path", what, n, k);
    }
}

static void test_fast_equals_exact(void)
{
    static const uint32_t sizes[] = {1, 2, 3, 5, 17, 100, 257, 1000, 2500};
    size_t t;
    uint32_t i, n;
    int kind;
    for (t = 0; t < sizeof sizes / sizeof *sizes; ++t) {
        double *xy = points(77u + (uint32_t)t, sizes[t]);
        compare_paths("random", xy, sizes[t]);
        /* heavy ties: an 8 x 8 lattice of values, with 0, 1/2 and 1 among them */
        for (i = 0; i < 2 * sizes[t]; ++i) xy[i] = floor(xy[i] * 9.0) / 8.0;
        compare_paths("ties", xy, sizes[t]);
        free(xy);
    }
    /* all points equal; all on the line x = 1/2 */
    n = 300;
    {
        double *xy = (double *)malloc(2 * sizeof(double) * n);
        for (i = 0; i < n; ++i) {
            xy[2 * i] = 0.5;
            xy[2 * i + 1] = 0.25;
        }
        compare_paths("equal", xy, n);
        for (i = 0; i < n; ++i) xy[2 * i + 1] = (i + 0.5) / n;
        compare_paths("x=1/2", xy, n);
        free(xy);
    }
    /* every sampler built in */
    for (kind = 0; kind < (int)SS_KIND_COUNT; ++kind) {
        double *xy;
        int m;
        if (!ss_kind_available((ss_kind)kind)) continue;
        xy = (double *)malloc(2 * sizeof(double) * 1024);
        m = ss_generate_d((ss_kind)kind, 5u, 1024, xy);
        CHECK(m > 0, "%s: generate %d", ss_kind_name((ss_kind)kind), m);
        if (m > 0) compare_paths(ss_kind_name((ss_kind)kind), xy, (uint32_t)m);
        free(xy);
    }
}

static void test_periodogram_brute(void)
{
    const uint32_t n = 50;
    const int r = 6, w = 13;
    double *xy = points(9u, n), p[13 * 13], worst = 0.0;
    int fx, fy;
    uint32_t j;
    CHECK(ss_periodogram(xy, n, r, p) == SS_OK, "periodogram n=50 r=6");
    for (fy = -r; fy <= r; ++fy)
        for (fx = -r; fx <= r; ++fx) {
            double re = 0.0, im = 0.0, ref;
            for (j = 0; j < n; ++j) {
                double a = 2.0 * 3.14159265358979323846 * (fx * xy[2 * j] + fy * xy[2 * j + 1]);
                re += cos(a);
                im -= sin(a);
            }
            ref = (re * re + im * im) / n;
            if (fabs(p[(fy + r) * w + fx + r] - ref) > worst) worst = fabs(p[(fy + r) * w + fx + r] - ref);
        }
    CHECK(worst < 1e-10, "periodogram against the direct sum: worst difference %.3g", worst);
    CHECK(fabs(p[r * w + r] - n) < 1e-9, "P(0) = %.17g, expected n = %u", p[r * w + r], n);
    free(xy);
}

static void test_periodogram_white(void)
{
    const uint32_t n = 256, sets = 40;
    const int r = 16, w = 33;
    double *p = (double *)calloc((size_t)w * w, sizeof(double));
    double *one = (double *)malloc((size_t)w * w * sizeof(double));
    double mean[17], aniso[17], sum = 0.0, sq = 0.0, cnt[17], nu = -1.0, osc = -1.0;
    uint32_t s;
    int fx, fy, b, bad = 0;
    for (s = 0; s < sets; ++s) {
        double *xy = points(5000u + s, n), m = 0.0;
        ss_periodogram(xy, n, r, one);
        for (b = 0; b < w * w; ++b) {
            p[b] += one[b] / sets;
            if (b != r * w + r) m += one[b];
        }
        m /= (w * w - 1.0);
        sum += m;
        sq += m * m;
        free(xy);
    }
    {
        double mm = sum / sets, var = (sq - sets * mm * mm) / (sets - 1.0), tol = 4.0 * sqrt(var / sets);
        CHECK(fabs(mm - 1.0) <= tol, "white noise: mean periodogram %.5f, expected 1 +- %.3g", mm, tol);
        CHECK(tol < 0.05, "white-noise tolerance %.3g is not below 0.05", tol);
    }
    CHECK(ss_radial_power(p, r, mean, aniso) == SS_OK, "radial power");
    for (b = 0; b <= r; ++b) cnt[b] = 0;
    for (fy = -r; fy <= r; ++fy)
        for (fx = -r; fx <= r; ++fx) {
            b = (int)floor(sqrt((double)(fx * fx + fy * fy)) + 0.5);
            if (b <= r) cnt[b] += 1;
        }
    CHECK(fabs(mean[0] - n) < 1e-9, "radial bin 0 is the DC term: %.17g", mean[0]);
    for (b = 1; b <= r; ++b) {
        /* P(f) ~ Exp(1) for each f, P(-f) = P(f): cnt/2 independent values per set */
        double tol = 5.0 / sqrt(cnt[b] / 2.0 * sets);
        if (fabs(mean[b] - 1.0) > tol) ++bad;
    }
    CHECK(bad == 0, "white noise: %d radial bins outside 5 sigma of 1", bad);
    {
        double a = 0.0;
        for (b = 8; b <= r; ++b) a += aniso[b];
        a /= (r - 7);
        /* averaged over K = 40 periodograms the anisotropy floor is about 1/K */
        CHECK(a * sets > 0.7 && a * sets < 1.4, "white-noise anisotropy %.4f, expected ~1/%u", a, sets);
    }
    CHECK(ss_spectral_stats(p, r, n, &nu, &osc) == SS_OK, "spectral stats");
    CHECK(nu == 0.0, "white noise has no effective Nyquist frequency: %.4g", nu);
    CHECK(osc >= 0.0 && osc < 3.0, "white-noise oscillation %.4g", osc);
    free(p);
    free(one);
}

static void test_periodogram_grid(void)
{
    const uint32_t k = 8, n = 64;
    const int r = 20, w = 41;
    double xy[2 * 64], p[41 * 41], worst_peak = 0.0, worst_zero = 0.0, nu = 0.0, osc = 0.0;
    double osc_white = 0.0;
    uint32_t i, j;
    int fx, fy;
    for (j = 0; j < k; ++j)
        for (i = 0; i < k; ++i) {
            xy[2 * (j * k + i)] = (i + 0.5) / k;
            xy[2 * (j * k + i) + 1] = (j + 0.5) / k;
        }
    CHECK(ss_periodogram(xy, n, r, p) == SS_OK, "grid periodogram");
    for (fy = -r; fy <= r; ++fy)
        for (fx = -r; fx <= r; ++fx) {
            double v = p[(fy + r) * w + fx + r];
            if (fx % (int)k == 0 && fy % (int)k == 0) {
                if (fabs(v - n) > worst_peak) worst_peak = fabs(v - n);
            } else if (fabs(v) > worst_zero) {
                worst_zero = fabs(v);
            }
        }
    CHECK(worst_peak < 1e-9, "grid: P = n at multiples of the grid frequency (worst %.3g)", worst_peak);
    CHECK(worst_zero < 1e-9, "grid: P = 0 elsewhere (worst %.3g)", worst_zero);
    CHECK(ss_spectral_stats(p, r, n, &nu, &osc) == SS_OK, "grid spectral stats");
    CHECK(fabs(nu - 1.0) < 1e-12, "grid: effective Nyquist %.17g, expected 1", nu);
    {
        double *wx = points(3u, n), pw[41 * 41];
        ss_periodogram(wx, n, r, pw);
        ss_spectral_stats(pw, r, n, NULL, &osc_white);
        free(wx);
    }
    CHECK(osc > 3.0 * osc_white, "grid oscillation %.4g should dwarf white noise's %.4g", osc, osc_white);
}

/* Spectral statistics against exact values. The radial bin of (fx, fy) by the documented
   rule b - 1/2 <= |f| < b + 1/2, in integers: (2b - 1)^2 <= 4 |f|^2 < (2b + 1)^2 (never equal:
   odd squares against an even number). */
static int ref_bin(int fx, int fy)
{
    long q4 = 4L * ((long)fx * fx + (long)fy * fy), b = 0;
    while ((2 * b + 1) * (2 * b + 1) <= q4) ++b;
    return (int)b;
}

/* The documented figures of a periodogram p of half-width r (radial mean, anisotropy =
   unbiased variance over the annulus / mean^2, oscillation = 10 sqrt(sum (mean_b - 1)^2 b /
   sum b) over bins x0 = the first with mean >= 0.98 .. x0 + round(5 sqrt(n)) clamped to r),
   computed here with two passes over each annulus. */
static double ref_figures(const double *p, int r, uint32_t n, double *mean, double *aniso)
{
    int w = 2 * r + 1, fx, fy, b, x0 = -1, x1;
    long cnt[64];
    double num = 0.0, den = 0.0;
    for (b = 0; b <= r; ++b) {
        cnt[b] = 0;
        mean[b] = aniso[b] = 0.0;
    }
    for (fy = -r; fy <= r; ++fy)
        for (fx = -r; fx <= r; ++fx)
            if ((b = ref_bin(fx, fy)) <= r) {
                ++cnt[b];
                mean[b] += p[(fy + r) * w + fx + r];
            }
    for (b = 0; b <= r; ++b) mean[b] /= (double)cnt[b];
    for (fy = -r; fy <= r; ++fy)
        for (fx = -r; fx <= r; ++fx)
            if ((b = ref_bin(fx, fy)) <= r) {
                double d = p[(fy + r) * w + fx + r] - mean[b];
                aniso[b] += d * d;
            }
    for (b = 0; b <= r; ++b)
        aniso[b] = cnt[b] > 1 && mean[b] != 0.0 ? aniso[b] / (double)(cnt[b] - 1) / (mean[b] * mean[b]) : 0.0;
    for (b = 1; b <= r && x0 < 0; ++b)
        if (mean[b] >= 0.98) x0 = b;
    if (x0 < 0) return 0.0;
    x1 = x0 + (int)floor(5.0 * sqrt((double)n) + 0.5);
    if (x1 > r) x1 = r;
    for (b = x0; b <= x1; ++b) {
        num += (mean[b] - 1.0) * (mean[b] - 1.0) * b;
        den += b;
    }
    return 10.0 * sqrt(num / den);
}

static int close12(double a, double b)
{
    return fabs(a - b) <= 1e-12 * (fabs(b) > 1.0 ? fabs(b) : 1.0);
}

/* A kx x ky grid of n = kx ky points has P(f) = n where kx | fx and ky | fy, else 0 (exactly:
   test_periodogram_grid checks ss_periodogram's). An annulus of c frequencies holding m of
   those peaks then has mean n m / c and anisotropy c (c - m) / ((c - 1) m) (0 for m = 0):
   the unbiased variance n^2 m (c - m) / (c (c - 1)) over mean^2. The header's radial mean,
   anisotropy, effective Nyquist frequency (1 for a square grid) and oscillation (from those
   exact means) must match to 1e-12; so must its figures of a random set's periodogram,
   computed here by the direct double sum, against ref_figures. */
static void test_spectral_exact(void)
{
    static const uint32_t grids[3][2] = {{8, 8}, {16, 4}, {4, 4}};
    static const int rs[2] = {20, 60};
    int t, u;
    for (t = 0; t < 3; ++t)
        for (u = 0; u < 2; ++u) {
            const uint32_t kx = grids[t][0], ky = grids[t][1], n = kx * ky;
            const int r = rs[u], w = 2 * r + 1;
            double *p = (double *)malloc(sizeof(double) * (size_t)w * (size_t)w);
            double mean[61], aniso[61], em[61], ea[61], osc = -1.0, nu = -1.0, eosc, num = 0.0, den = 0.0;
            long c[61], m[61];
            int fx, fy, b, x0 = -1, x1, bad = 0;
            for (b = 0; b <= r; ++b) c[b] = m[b] = 0;
            for (fy = -r; fy <= r; ++fy)
                for (fx = -r; fx <= r; ++fx) {
                    int peak = fx % (int)kx == 0 && fy % (int)ky == 0;
                    p[(fy + r) * w + fx + r] = peak ? (double)n : 0.0;
                    if ((b = ref_bin(fx, fy)) <= r) {
                        ++c[b];
                        m[b] += peak;
                    }
                }
            for (b = 0; b <= r; ++b) {
                em[b] = (double)n * (double)m[b] / (double)c[b];
                ea[b] = c[b] > 1 && m[b] > 0 ? (double)(c[b] * (c[b] - m[b])) / (double)((c[b] - 1) * m[b]) : 0.0;
            }
            for (b = 1; b <= r && x0 < 0; ++b)
                if (em[b] >= 0.98) x0 = b;
            x1 = x0 + (int)floor(5.0 * sqrt((double)n) + 0.5);
            if (x1 > r) x1 = r;
            for (b = x0; b <= x1; ++b) {
                num += (em[b] - 1.0) * (em[b] - 1.0) * b;
                den += b;
            }
            eosc = 10.0 * sqrt(num / den);
            CHECK(ss_radial_power(p, r, mean, aniso) == SS_OK && ss_spectral_stats(p, r, n, &nu, &osc) == SS_OK,
                  "%ux%u grid, r = %d: spectral figures", kx, ky, r);
            for (b = 0; b <= r; ++b) bad += !close12(mean[b], em[b]) || !close12(aniso[b], ea[b]);
            CHECK(bad == 0, "%ux%u grid, r = %d: radial mean n m / c and anisotropy c (c - m) / ((c - 1) m) exact (%d bins off)",
                  kx, ky, r, bad);
            CHECK(close12(osc, eosc), "%ux%u grid, r = %d: oscillation %.17g, exactly %.17g (bins %d .. %d)", kx, ky, r, osc,
                  eosc, x0, x1);
            CHECK(x0 > 0 && eosc > 1.0, "%ux%u grid, r = %d: the oscillation is over the peaks (bins %d ..; %.4g)", kx, ky, r,
                  x0, eosc);
            if (kx == ky) CHECK(close12(nu, 1.0), "%ux%u grid, r = %d: effective Nyquist %.17g, exactly 1", kx, ky, r, nu);
            free(p);
        }
    /* a random set's periodogram by the direct double sum: every figure against ref_figures */
    {
        const uint32_t n = 64;
        const int r = 48, w = 97;
        double *xy = points(77u, n), *p = (double *)malloc(sizeof(double) * w * w);
        double mean[49], aniso[49], em[49], ea[49], osc = -1.0, eosc;
        int fx, fy, b, bad = 0;
        uint32_t j;
        for (fy = -r; fy <= r; ++fy)
            for (fx = -r; fx <= r; ++fx) {
                double re = 0.0, im = 0.0;
                for (j = 0; j < n; ++j) {
                    double a = 2.0 * 3.14159265358979323846 * (fx * xy[2 * j] + fy * xy[2 * j + 1]);
                    re += cos(a);
                    im -= sin(a);
                }
                p[(fy + r) * w + fx + r] = (re * re + im * im) / n;
            }
        eosc = ref_figures(p, r, n, em, ea);
        CHECK(ss_radial_power(p, r, mean, aniso) == SS_OK && ss_spectral_stats(p, r, n, NULL, &osc) == SS_OK,
              "random set: spectral figures");
        for (b = 0; b <= r; ++b) bad += !close12(mean[b], em[b]) || !close12(aniso[b], ea[b]);
        CHECK(bad == 0, "random set: radial mean and anisotropy as documented, to 1e-12 (%d bins off)", bad);
        CHECK(close12(osc, eosc) && eosc > 0.0, "random set: oscillation %.17g, as documented %.17g", osc, eosc);
        free(xy);
        free(p);
    }
}

static double brute_min(const double *xy, uint32_t n, int torus)
{
    double best = HUGE_VAL;
    uint32_t i, j;
    for (i = 0; i < n; ++i)
        for (j = i + 1; j < n; ++j) {
            double dx = fabs(xy[2 * i] - xy[2 * j]), dy = fabs(xy[2 * i + 1] - xy[2 * j + 1]);
            if (torus) {
                dx = dx > 0.5 ? 1.0 - dx : dx;
                dy = dy > 0.5 ? 1.0 - dy : dy;
            }
            if (sqrt(dx * dx + dy * dy) < best) best = sqrt(dx * dx + dy * dy);
        }
    return best;
}

static void test_min_distance(void)
{
    double xy[2 * 100], d = -1.0, *r;
    uint32_t i, j, n;
    int torus;
    for (j = 0; j < 10; ++j)
        for (i = 0; i < 10; ++i) {
            xy[2 * (j * 10 + i)] = (i + 0.5) / 10.0;
            xy[2 * (j * 10 + i) + 1] = (j + 0.5) / 10.0;
        }
    for (torus = 0; torus < 2; ++torus) {
        CHECK(ss_min_distance(xy, 100, torus, &d) == SS_OK && fabs(d - 0.1) < 1e-15,
              "10x10 grid (torus %d): %.17g", torus, d);
    }
    xy[0] = 0.1; xy[1] = 0.1; xy[2] = 0.95; xy[3] = 0.1;
    ss_min_distance(xy, 2, 0, &d);
    CHECK(fabs(d - 0.85) < 1e-15, "two points in the square: %.17g, expected 0.85", d);
    ss_min_distance(xy, 2, 1, &d);
    CHECK(fabs(d - 0.15) < 1e-15, "two points on the torus: %.17g, expected 0.15", d);
    xy[0] = 0.0; xy[1] = 0.0; xy[2] = 1.0; xy[3] = 1.0;
    ss_min_distance(xy, 2, 1, &d);
    CHECK(d == 0.0, "(0,0) and (1,1) coincide on the torus: %.17g", d);
    ss_min_distance(xy, 2, 0, &d);
    CHECK(fabs(d - sqrt(2.0)) < 1e-15, "(0,0) and (1,1) in the square: %.17g", d);
    /* every n up to 60 (grids of 1 to 5 cells a side, where the torus's offsets wrap onto
       one another and onto the cell itself), plain and torus: against the brute force */
    {
        uint32_t bad = 0;
        for (n = 2; n <= 60; ++n) {
            r = points(9000u + n, n);
            for (torus = 0; torus < 2; ++torus)
                if (ss_min_distance(r, n, torus, &d) != SS_OK || d != brute_min(r, n, torus)) ++bad;
            free(r);
        }
        CHECK(bad == 0, "small sets n = 2..60, square and torus: the brute force (%u differ)", bad);
    }
    /* random sets, a clustered set, duplicates: against the brute force */
    for (n = 2; n <= 3000; n = n * 3 + 1) {
        r = points(600u + n, n);
        for (torus = 0; torus < 2; ++torus) {
            ss_min_distance(r, n, torus, &d);
            CHECK(d == brute_min(r, n, torus), "random n=%u torus %d: %.17g vs %.17g", n, torus, d,
                  brute_min(r, n, torus));
        }
        for (i = 0; i < n; ++i) { /* a cluster near (0.3, 0.3) and near the corner (1, 1) */
            r[2 * i] = (i & 1) ? 0.3 + 1e-3 * r[2 * i] : 1.0 - 1e-3 * r[2 * i];
            r[2 * i + 1] = (i & 1) ? 0.3 + 1e-3 * r[2 * i + 1] : 1.0 - 1e-3 * r[2 * i + 1];
        }
        for (torus = 0; torus < 2; ++torus) {
            ss_min_distance(r, n, torus, &d);
            CHECK(d == brute_min(r, n, torus), "clustered n=%u torus %d: %.17g vs %.17g", n, torus,
                  d, brute_min(r, n, torus));
        }
        if (n > 2) {
            r[2 * (n - 1)] = r[0];
            r[2 * (n - 1) + 1] = r[1];
            ss_min_distance(r, n, 0, &d);
            CHECK(d == 0.0, "a duplicate point gives 0 (n=%u): %.17g", n, d);
        }
        free(r);
    }
    CHECK(fabs(ss_rho(sqrt(2.0 / (sqrt(3.0) * 1000.0)), 1000) - 1.0) < 1e-15,
          "rho of the hexagonal-packing distance is 1");
    CHECK(ss_rho(0.01, 0) == 0.0, "rho with n = 0");
}

static void test_integrands(void)
{
    static const char *const names[SS_INT_COUNT] = {"disc", "gaussian", "bilinear", "triangle",
                                                    "step"};
    const double pi = 3.14159265358979323846;
    const double refs[SS_INT_COUNT] = {0.5, 0.5577462853510335, 0.25, 0.5, 1.0 / 3.14159265358979323846};
    /* Var f for one uniform point: E f^2 - (E f)^2 */
    const double var[SS_INT_COUNT] = {0.25, 0.35777625270483815 - 0.5577462853510335 * 0.5577462853510335,
                                      1.0 / 9.0 - 1.0 / 16.0, 0.25,
                                      1.0 / 3.14159265358979323846 * (1.0 - 1.0 / 3.14159265358979323846)};
    const double quad_tol[SS_INT_COUNT] = {1e-3, 1e-7, 1e-7, 1e-3, 1e-3};
    const uint32_t g = 1024, n = 64, sets = 6000;
    int f;
    (void)pi;
    for (f = 0; f < (int)SS_INT_COUNT; ++f) {
        double ref = -1, sum = 0.0, v, mse = 0.0, sq = 0.0;
        uint32_t i, j, s;
        CHECK(ss_integrand_name((ss_integrand)f) && strcmp(ss_integrand_name((ss_integrand)f), names[f]) == 0,
              "integrand %d name", f);
        CHECK(ss_integrand_reference((ss_integrand)f, &ref) == SS_OK && fabs(ref - refs[f]) < 1e-15,
              "%s reference %.17g, expected %.17g", names[f], ref, refs[f]);
        /* midpoint rule on a 1024^2 grid */
        for (j = 0; j < g; ++j)
            for (i = 0; i < g; ++i) {
                ss_integrand_eval((ss_integrand)f, (i + 0.5) / g, (j + 0.5) / g, &v);
                sum += v;
            }
        sum /= (double)g * g;
        CHECK(fabs(sum - ref) < quad_tol[f], "%s: midpoint rule %.10f, reference %.10f", names[f], sum, ref);
        /* ss_integrate on random points: n E[(I_n - I)^2] = Var f */
        for (s = 0; s < sets; ++s) {
            double *xy = points(90000u + s, n), est, e2;
            ss_integrate((ss_integrand)f, xy, n, &est);
            e2 = (est - ref) * (est - ref) * n;
            mse += e2;
            sq += e2 * e2;
            free(xy);
        }
        mse /= sets;
        {
            double sd = sqrt((sq / sets - mse * mse) / (sets - 1.0)), tol = 4.0 * sd;
            CHECK(fabs(mse - var[f]) <= tol, "%s: n MSE of random points %.5f, expected Var f = %.5f +- %.3g",
                  names[f], mse, var[f], tol);
            CHECK(tol < 0.1 * var[f], "%s: tolerance %.3g too loose", names[f], tol);
        }
    }
    CHECK(ss_integrand_name(SS_INT_COUNT) == NULL, "name of a non-integrand");
}

static void test_errors(void)
{
    double xy[4] = {0.1, 0.2, 0.3, 0.4}, d, p[9], m[2];
    int k;
    for (k = 0; k < 3; ++k) {
        CHECK(ss_discrepancy((ss_discrepancy_kind)k, NULL, 2, &d) == SS_ERR_NULL, "NULL points");
        CHECK(ss_discrepancy_fast((ss_discrepancy_kind)k, xy, 2, NULL) == SS_ERR_NULL, "NULL out");
        CHECK(ss_discrepancy_exact((ss_discrepancy_kind)k, xy, 0, &d) == SS_ERR_COUNT, "n = 0");
    }
    CHECK(ss_discrepancy((ss_discrepancy_kind)3, xy, 2, &d) == SS_ERR_ARG, "bad discrepancy kind");
    CHECK(ss_discrepancy((ss_discrepancy_kind)-1, xy, 2, &d) == SS_ERR_ARG, "negative kind");
    xy[3] = 1.5;
    CHECK(ss_discrepancy(SS_DISC_L2STAR, xy, 2, &d) == SS_ERR_ARG, "a point above 1");
    CHECK(ss_min_distance(xy, 2, 0, &d) == SS_ERR_ARG, "min distance: a point above 1");
    xy[3] = -0.25;
    CHECK(ss_discrepancy_fast(SS_DISC_WRAPAROUND, xy, 2, &d) == SS_ERR_ARG, "a negative point");
    xy[3] = sqrt(-1.0);
    CHECK(ss_discrepancy_fast(SS_DISC_CENTERED, xy, 2, &d) == SS_ERR_ARG, "NaN");
    CHECK(ss_periodogram(xy, 2, 1, p) == SS_ERR_ARG, "periodogram of NaN");
    CHECK(ss_integrate(SS_INT_DISC, xy, 2, &d) == SS_ERR_ARG, "integrate NaN");
    xy[3] = 1.0; /* 1 is allowed (closed cube, as scipy) */
    CHECK(ss_discrepancy(SS_DISC_L2STAR, xy, 2, &d) == SS_OK, "1.0 is in the closed cube");
    CHECK(ss_min_distance(xy, 1, 0, &d) == SS_ERR_COUNT, "min distance of one point");
    CHECK(ss_min_distance(xy, 2, 0, NULL) == SS_ERR_NULL, "min distance NULL out");
    CHECK(ss_periodogram(xy, 2, 0, p) == SS_ERR_ARG, "periodogram r = 0");
    CHECK(ss_periodogram(xy, 2, SS_PERIODOGRAM_MAX_R + 1, p) == SS_ERR_TOO_LARGE, "periodogram r too big");
    CHECK(ss_periodogram(xy, 2, 1, NULL) == SS_ERR_NULL, "periodogram NULL out");
    CHECK(ss_periodogram(xy, 0, 1, p) == SS_ERR_COUNT, "periodogram n = 0");
    ss_periodogram(xy, 2, 1, p);
    CHECK(ss_radial_power(p, 1, NULL, NULL) == SS_ERR_NULL, "radial power NULL mean");
    CHECK(ss_radial_power(p, 0, m, NULL) == SS_ERR_ARG, "radial power r = 0");
    CHECK(ss_radial_power(p, 1, m, NULL) == SS_OK, "radial power without anisotropy");
    CHECK(ss_spectral_stats(p, 1, 0, &d, &d) == SS_ERR_COUNT, "spectral stats n = 0");
    CHECK(ss_spectral_stats(NULL, 1, 2, &d, &d) == SS_ERR_NULL, "spectral stats NULL");
    CHECK(ss_integrand_reference(SS_INT_COUNT, &d) == SS_ERR_ARG, "bad integrand");
    CHECK(ss_integrand_eval((ss_integrand)-1, 0.5, 0.5, &d) == SS_ERR_ARG, "bad integrand eval");
    CHECK(ss_integrate(SS_INT_DISC, xy, 0, &d) == SS_ERR_COUNT, "integrate n = 0");
    CHECK(ss_integrate(SS_INT_DISC, NULL, 2, &d) == SS_ERR_NULL, "integrate NULL");
    CHECK(ss_integrate(SS_INT_DISC, xy, 2, NULL) == SS_ERR_NULL, "integrate NULL out");
}

/* A quiet NaN and an infinity, made from their bits (-ffast-math cannot fold them away). */
static double nan_value(void)
{
    uint64_t u = (uint64_t)0x7ff80000u << 32;
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* Every analysis function that takes data refuses NaN (and what the manual excludes). */
static void test_nan_refused(void)
{
    double p[25], m[3], a[3], d = 0.0, nan = nan_value(), inf = HUGE_VAL, pts[8];
    int i, k;
    for (i = 0; i < 8; ++i) pts[i] = 0.125 * i;
    CHECK(ss_periodogram(pts, 4, 2, p) == SS_OK, "periodogram of 4 points");
    CHECK(ss_radial_power(p, 2, m, a) == SS_OK && ss_spectral_stats(p, 2, 4, &d, &d) == SS_OK,
          "radial power and spectral stats of a periodogram");
    for (k = 0; k < 25; k += 6) {
        double v = p[k];
        p[k] = nan;
        CHECK(ss_radial_power(p, 2, m, a) == SS_ERR_ARG, "radial power: NaN at %d accepted", k);
        CHECK(ss_radial_power(p, 2, m, NULL) == SS_ERR_ARG, "radial power (no anisotropy): NaN at %d", k);
        CHECK(ss_spectral_stats(p, 2, 4, &d, NULL) == SS_ERR_ARG, "spectral stats (nu): NaN at %d", k);
        CHECK(ss_spectral_stats(p, 2, 4, NULL, &d) == SS_ERR_ARG, "spectral stats (osc): NaN at %d", k);
        CHECK(ss_spectral_stats(p, 2, 4, NULL, NULL) == SS_ERR_ARG, "spectral stats (no output): NaN at %d", k);
        p[k] = inf;
        CHECK(ss_radial_power(p, 2, m, a) == SS_ERR_ARG, "radial power: infinity at %d", k);
        CHECK(ss_spectral_stats(p, 2, 4, &d, &d) == SS_ERR_ARG, "spectral stats: infinity at %d", k);
        p[k] = -inf;
        CHECK(ss_radial_power(p, 2, m, a) == SS_ERR_ARG, "radial power: -infinity at %d", k);
        p[k] = v;
    }
    for (k = 0; k < (int)SS_INT_COUNT; ++k) {
        ss_integrand f = (ss_integrand)k;
        d = -1.0;
        CHECK(ss_integrand_eval(f, nan, 0.5, &d) == SS_ERR_ARG && d == -1.0, "integrand %d: NaN x", k);
        CHECK(ss_integrand_eval(f, 0.5, nan, &d) == SS_ERR_ARG, "integrand %d: NaN y", k);
        CHECK(ss_integrand_eval(f, -0.25, 0.5, &d) == SS_ERR_ARG, "integrand %d: x < 0", k);
        CHECK(ss_integrand_eval(f, 0.5, 1.5, &d) == SS_ERR_ARG, "integrand %d: y > 1", k);
        CHECK(ss_integrand_eval(f, inf, 0.5, &d) == SS_ERR_ARG, "integrand %d: x infinite", k);
        CHECK(ss_integrand_eval(f, 0.0, 1.0, &d) == SS_OK && ss_integrand_eval(f, 1.0, 0.0, &d) == SS_OK,
              "integrand %d: the closed square's corners", k);
    }
    pts[5] = nan;
    CHECK(ss_discrepancy(SS_DISC_L2STAR, pts, 4, &d) == SS_ERR_ARG, "discrepancy: NaN");
    CHECK(ss_min_distance(pts, 4, 1, &d) == SS_ERR_ARG, "min distance: NaN");
    CHECK(ss_periodogram_add(pts, 4, 2, p) == SS_ERR_ARG, "periodogram_add: NaN");
    CHECK(ss_integrate(SS_INT_GAUSSIAN, pts, 4, &d) == SS_ERR_ARG, "integrate: NaN");
}

/* The rule of the manual's ERRORS for every analysis function that allocates: each
   allocation failing in turn gives SS_ERR_NOMEM, writes nothing outside the caller's
   arrays, leaks nothing; then the call gives its result again. */
static void test_nomem(void)
{
    enum { N = 600, R = 6, W = 2 * R + 1, GUARD = 8 };
    double *xy = points(5, N), ref[W * W + GUARD], out[W * W + GUARD], p[W * W];
    int fn, k;
    ss_periodogram(xy, N, R, p);
    for (fn = 0; fn < 6; ++fn) {
        long f, allocs;
        int r0 = 0, r;
        size_t len = fn == 3 ? (size_t)W * W : fn == 4 ? (size_t)R + 1u : 1u;
        for (k = 0; k < W * W + GUARD; ++k) ref[k] = out[k] = -7.0;
        t_live = 0;
        t_fail_at = 1000000; /* counts the allocations of one call */
        switch (fn) {
        case 0: r0 = ss_discrepancy_fast(SS_DISC_L2STAR, xy, N, ref); break;
        case 1: r0 = ss_discrepancy_fast(SS_DISC_WRAPAROUND, xy, N, ref); break;
        case 2: r0 = ss_min_distance(xy, N, 1, ref); break;
        case 3: r0 = ss_periodogram(xy, N, R, ref); break;
        case 4: r0 = ss_radial_power(p, R, ref, NULL); break;
        default: r0 = ss_spectral_stats(p, R, N, ref, ref + 1); len = 2; break;
        }
        allocs = 1000000 - t_fail_at;
        CHECK(r0 == SS_OK && allocs >= 1 && t_live == 0, "function %d: OK (%d), %ld allocations, %ld live",
              fn, r0, allocs, t_live);
        for (f = 0; f < allocs; ++f) {
            t_fail_at = f;
            t_live = 0;
            for (k = 0; k < W * W + GUARD; ++k) out[k] = -7.0;
            switch (fn) {
            case 0: r = ss_discrepancy_fast(SS_DISC_L2STAR, xy, N, out); break;
            case 1: r = ss_discrepancy_fast(SS_DISC_WRAPAROUND, xy, N, out); break;
            case 2: r = ss_min_distance(xy, N, 1, out); break;
            case 3: r = ss_periodogram(xy, N, R, out); break;
            case 4: r = ss_radial_power(p, R, out, NULL); break;
            default: r = ss_spectral_stats(p, R, N, out, out + 1); break;
            }
            CHECK(r == SS_ERR_NOMEM, "function %d, allocation %ld failing: %d, not SS_ERR_NOMEM", fn, f, r);
            CHECK(t_live == 0, "function %d, allocation %ld failing: %ld blocks leaked", fn, f, t_live);
            for (k = (int)len; k < W * W + GUARD; ++k)
                if (out[k] != -7.0) break;
            CHECK(k == W * W + GUARD, "function %d, allocation %ld failing: wrote past its output (%d)", fn, f, k);
        }
        t_fail_at = -1;
        switch (fn) {
        case 0: r = ss_discrepancy_fast(SS_DISC_L2STAR, xy, N, out); break;
        case 1: r = ss_discrepancy_fast(SS_DISC_WRAPAROUND, xy, N, out); break;
        case 2: r = ss_min_distance(xy, N, 1, out); break;
        case 3: r = ss_periodogram(xy, N, R, out); break;
        case 4: r = ss_radial_power(p, R, out, NULL); break;
        default: r = ss_spectral_stats(p, R, N, out, out + 1); break;
        }
        CHECK(r == SS_OK && memcmp(out, ref, len * sizeof *out) == 0, "function %d: same result after the failures", fn);
    }
    free(xy);
}

int main(void)
{
    test_expected_discrepancy();
    test_fast_equals_exact();
    test_periodogram_brute();
    test_periodogram_white();
    test_periodogram_grid();
    test_spectral_exact();
    test_min_distance();
    test_integrands();
    test_errors();
    test_nan_refused();
    test_nomem();
    return check_done("analysis");
}
