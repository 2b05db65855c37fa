/* bluenoise: Poisson disk (dart throwing), Bridson, dart-throw stratified, dart-throw jittered,
   min distance. */
#include <stddef.h>
/* A counting allocator whose k-th call can be made to fail (0: never), which also keeps the
   live and peak bytes and refuses to go over t_budget bytes (0: no budget). */
static long t_allocs, t_frees, t_calls, t_fail_at;
static size_t t_bytes, t_peak, t_budget;
static void *t_malloc(size_t n);
static void t_free(void *p);
#define STRATSAMP_MALLOC(sz) t_malloc(sz)
#define STRATSAMP_FREE(p) t_free(p)
/* The test-only hook of dartstrat's bit rows: while t_dsb_set, the loop (AVX2 or portable),
   the place of the priority list and the window are the test's; t_dsb_seen counts the runs. */
static int t_dsb_set, t_dsb_avx2, t_dsb_scratch;
static unsigned t_dsb_band;
static size_t t_dsb_rows;
static long t_dsb_seen;
#define STRATSAMP_TEST_DARTSTRAT(avx2, scratch, band, rows)                                      \
    do {                                                                                         \
        ++t_dsb_seen;                                                                            \
        if (t_dsb_set) {                                                                         \
            (avx2) = t_dsb_avx2;                                                                 \
            (scratch) = t_dsb_scratch;                                                           \
            (band) = t_dsb_band;                                                                 \
            (rows) = t_dsb_rows;                                                                 \
        }                                                                                        \
    } while (0)
/* The test-only hook of Bridson's AVX2 prefilters: counts the tests they leave to exact
   arithmetic. */
static long t_bri_exact;
#define STRATSAMP_TEST_BRIDSON_EXACT() (++t_bri_exact)
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"
#include <stdlib.h>
#include <string.h>
#include <math.h>

/* the bit-row dartstrat with the test's loop, list place and window */
static int t_dsb_run(uint32_t seed, uint32_t n, uint32_t e2, uint32_t jit, uint32_t lat, void *xy,
                     uint32_t *chosen, int avx2, int scratch, unsigned band, size_t rows)
{
    int r;
    t_dsb_set = 1;
    t_dsb_avx2 = avx2;
    t_dsb_scratch = scratch;
    t_dsb_band = band;
    t_dsb_rows = rows;
    r = ss__dartrow_run(seed, n, e2, jit, lat, xy, chosen);
    t_dsb_set = 0;
    return r;
}

static void *t_malloc(size_t n)
{
    size_t *p;
    if (t_fail_at && ++t_calls == t_fail_at) return NULL;
    if (t_budget && t_bytes + n > t_budget) return NULL;
    p = (size_t *)malloc(n + 2u * sizeof(size_t));
    if (!p) return NULL;
    ++t_allocs;
    p[0] = n;
    t_bytes += n;
    if (t_bytes > t_peak) t_peak = t_bytes;
    return p + 2;
}

static void t_free(void *q)
{
    size_t *p = (size_t *)q - 2;
    ++t_frees;
    t_bytes -= p[0];
    free(p);
}

static uint64_t brute_d2(const uint32_t *xy, uint32_t n)
{
    uint64_t best = ~(uint64_t)0;
    uint32_t i, j;
    for (i = 0; i < n; ++i)
        for (j = i + 1u; j < n; ++j) {
            uint64_t ax = xy[2 * i] > xy[2 * j] ? xy[2 * i] - xy[2 * j] : xy[2 * j] - xy[2 * i];
            uint64_t ay = xy[2 * i + 1] > xy[2 * j + 1] ? xy[2 * i + 1] - xy[2 * j + 1]
                                                        : xy[2 * j + 1] - xy[2 * i + 1];
            uint64_t s;
            ax *= ax;
            ay *= ay;
            s = ax + ay;
            if (s < ax) s = ~(uint64_t)0;
            if (s < best) best = s;
        }
    return best;
}

static uint64_t grid_d2(const uint32_t *xy, uint32_t n)
{
    uint64_t d2 = 0;
    int r = ss_min_distance_u32(xy, n, &d2);
    return r == SS_OK ? d2 : 0;
}

/* FNV-1a of the words: pins the bits on every platform. */
static uint32_t fnv(const uint32_t *xy, uint32_t words)
{
    uint32_t h = 2166136261u, i;
    for (i = 0; i < words; ++i) {
        h ^= xy[i];
        h *= 16777619u;
    }
    return h;
}

/* Fraction of random probes farther than d from every point (a dart that would land). */
static double uncovered(const uint32_t *xy, uint32_t n, uint32_t d, uint32_t probes,
                        uint32_t seed)
{
    ss__pdisk_grid gr;
    uint32_t i, free_ = 0, hx, hy;
    uint32_t *copy = (uint32_t *)malloc(8u * (size_t)n);
    if (!copy || ss__pdisk_grid_init(&gr, d, n, copy, NULL) != SS_OK) {
        free(copy);
        return 1.0;
    }
    for (i = 0; i < n; ++i) ss__pdisk_add(&gr, xy[2 * i], xy[2 * i + 1]);
    for (i = 0; i < probes; ++i)
        if (!ss__pdisk_hit(&gr, ss_rand(seed, 2 * i), ss_rand(seed, 2 * i + 1), &hx, &hy)) ++free_;
    ss__pdisk_grid_free(&gr, NULL);
    free(copy);
    return (double)free_ / probes;
}

static int cmp_u64(const void *x, const void *y)
{
    uint64_t a = *(const uint64_t *)x, b = *(const uint64_t *)y;
    return a < b ? -1 : a > b;
}

/* 1 when the two n-point sets hold the same points (in any order) */
static int same_set(const uint32_t *p, const uint32_t *q, uint32_t n)
{
    uint64_t *x = (uint64_t *)malloc(8u * (size_t)n + 8u), *y = (uint64_t *)malloc(8u * (size_t)n + 8u);
    uint32_t i;
    int ok = x && y;
    for (i = 0; ok && i < n; ++i) {
        x[i] = (uint64_t)p[2u * i + 1u] << 32 | p[2u * i];
        y[i] = (uint64_t)q[2u * i + 1u] << 32 | q[2u * i];
    }
    if (ok) {
        qsort(x, n, 8, cmp_u64);
        qsort(y, n, 8, cmp_u64);
        ok = memcmp(x, y, 8u * (size_t)n) == 0;
    }
    free(x);
    free(y);
    return ok;
}

static int is_prime(uint32_t n)
{
    uint32_t d;
    if (n < 2) return 0;
    for (d = 2; d * d <= n; ++d)
        if (n % d == 0) return 0;
    return 1;
}

/* Poisson's scratch, exactly as the manual's section 10 states it: 8 (g + 4)^2 + 8 (g + 1) +
   14 g^2 bytes (the grid and the work block; the block's first part rounded up to 4 bytes),
   g from the radius, all taken before the first dart, so a budget below it fails at once
   (nothing written to the buffer) and one at it suffices; and the figures the manual gives
   (63 n, 75 n at n = 64, 64 n at 1024). */
static uint64_t t_isqrt(uint64_t x)
{
    uint64_t r = (uint64_t)sqrt((double)x);
    while (r * r > x) --r;
    while ((r + 1u) * (r + 1u) <= x) ++r;
    return r;
}
static void test_poisson_memory(uint32_t *b)
{
    static const uint32_t ns[] = {2, 64, 100, 1000, 1024, 65536, 300000};
    uint32_t t;
    for (t = 0; t < sizeof ns / sizeof ns[0]; ++t) {
        uint32_t n = ns[t], i;
        uint64_t d = (uint64_t)(ss_poisson_radius(n) * 4294967296.0), v, g, need;
        size_t peak;
        int r, r2;
        v = t_isqrt((d * d - 1u) / 2u);
        g = (((uint64_t)1 << 32) + v) / (v + 1u);
        if (g < 3u) g = 3u;
        need = 8u * (g + 4u) * (g + 4u) + 8u * (g + 1u) + ((5u * g * g + 3u) & ~(uint64_t)3) + 9u * g * g;
        t_peak = t_bytes = 0;
        r = ss_generate_u32(SS_POISSON, 3, n, b);
        peak = t_peak;
        CHECK(r > 0 && (uint64_t)peak == need, "poisson n=%u: %lu bytes of scratch (the manual's formula: %lu)",
              n, (unsigned long)peak, (unsigned long)need);
        if (n == 64u) CHECK(fabs((double)peak / n - 75.0) < 1.0, "poisson n=64: %.1f bytes a point (the manual: 75)", (double)peak / n);
        if (n == 1024u) CHECK(fabs((double)peak / n - 64.0) < 1.0, "poisson n=1024: %.1f bytes a point (the manual: 64)", (double)peak / n);
        if (n >= 65536u) CHECK(fabs((double)peak / n - 63.0) < 1.0, "poisson n=%u: %.1f bytes a point (the manual: 63)", n, (double)peak / n);
        /* a budget just below the need: SS_ERR_NOMEM before the first dart */
        for (i = 0; i < 2u * n; ++i) b[i] = 0xa5a5a5a5u;
        t_bytes = 0;
        t_budget = peak - 1u;
        r2 = ss_generate_u32(SS_POISSON, 3, n, b);
        t_budget = 0;
        for (i = 0; i < 2u * n && b[i] == 0xa5a5a5a5u; ++i) {
        }
        CHECK(r2 == SS_ERR_NOMEM && i == 2u * n && t_bytes == 0,
              "poisson n=%u, budget %lu bytes below the need: %d, %u words written (fails at once: none)",
              n, (unsigned long)(peak - 1u), r2, 2u * n - i);
        t_budget = peak;
        r2 = ss_generate_u32(SS_POISSON, 3, n, b);
        t_budget = 0;
        CHECK(r2 == r, "poisson n=%u: the measured need suffices (%d, %d)", n, r2, r);
    }
}

/* A sampler's block of `bytes` (and one more, to start it at an odd address), or NULL (a
   failed check) */
static unsigned char *test_block(const char *what, uint32_t n, size_t bytes)
{
    unsigned char *blk = (unsigned char *)malloc(bytes + 1u);
    CHECK(blk != NULL, "%s block n=%u: %lu bytes", what, n, (unsigned long)bytes);
    return blk;
}

/* dartstrat in a block of memory (the renderer sampler's patterns): the same points as with
   STRATSAMP_MALLOC, nothing allocated, within ss__dartstrat_scratch_size; a set kept whole
   when it falls short (a lattice too coarse on purpose): every chosen area, one point each */
static void test_dartstrat_block(uint32_t *a, uint32_t *b)
{
    static const uint32_t ns[] = {1, 2, 7, 16, 64, 100, 1000, 4096, 20000};
    uint32_t t, bad = 0, badshort = 0, allocs = 0, tight = 0, runs = 0;
    for (t = 0; t < sizeof ns / sizeof ns[0]; ++t) {
        uint32_t n = ns[t], s;
        size_t bytes = ss__dartstrat_scratch_size(n);
        unsigned char *blk = test_block("dartstrat", n, bytes);
        if (!blk) continue;
        for (s = 0; s < 6u; ++s) {
            long before;
            uint32_t L, M = 0, M2 = 0, lat = ss__dart_lattice(n, 4u);
            ss__arena ar;
            int r1 = ss_generate_u32(SS_DARTSTRAT, s, n, a), r2, r3;
            before = t_allocs;
            r2 = ss__smp_make_dartstrat(s, n, b, blk + (s & 1u)); /* (any alignment) */
            allocs += t_allocs != before;
            bad += r1 != r2 || (r1 > 0 && memcmp(a, b, 8u * (size_t)n) != 0);
            /* the memory is the block's: an eighth of it fails, cleanly */
            if (n == 20000u && s == 0u) {
                ar.at = blk;
                ar.left = bytes / 8u;
                before = t_allocs;
                r3 = ss__dartrow_build(s, n, 4u, 128u, lat, b, &M, &ar, 1);
                tight += r3 == SS_ERR_NOMEM && t_allocs == before;
            }
            /* a lattice too coarse for n: kept whole, M points of M areas */
            L = lat / 2u > 1u ? lat / 2u : 1u;
            ar.at = blk;
            ar.left = bytes;
            r3 = ss__dart_words(s, n, 4u, 128u, L, b, &M2, &ar, 1);
            if (M2 < n) {
                uint32_t q, dup = 0;
                ++runs;
                for (q = 1; q < M2; ++q) /* raster order of their areas: distinct areas ascend */
                    dup += ((b[2u * q + 1u] / (0xffffffffu / L + 1u)) * L + b[2u * q] / (0xffffffffu / L + 1u)) <=
                           ((b[2u * q - 1u] / (0xffffffffu / L + 1u)) * L + b[2u * q - 2u] / (0xffffffffu / L + 1u));
                badshort += r3 != (int)M2 || dup != 0;
            }
        }
        free(blk);
    }
    CHECK(bad == 0 && allocs == 0, "dartstrat in the sampler's block: ss_generate's points (%u differ), no allocation (%u did)",
          bad, allocs);
    CHECK(tight == 1, "dartstrat in a block of an eighth of the bound: SS_ERR_NOMEM, nothing allocated (n = 20000)");
    CHECK(runs > 0 && badshort == 0, "dartstrat short of n in a block: every chosen area kept, once (%u of %u runs not)",
          badshort, runs);
}

/* Poisson in the renderer sampler's block (ss__poisson_scratch_size): ss_generate's points,
   no allocation; a block that holds only the grid and the work block (too little for the
   subdivision of some sets) ends such a set early: its points are the first of the full set,
   every two still the radius apart, nothing allocated. */
static void test_poisson_block(uint32_t *a, uint32_t *b)
{
    static const uint32_t ns[] = {1, 2, 3, 7, 10, 16, 64, 100, 256, 1000, 4096};
    uint32_t t, bad = 0, allocs = 0, shorts = 0, badshort = 0;
    for (t = 0; t < sizeof ns / sizeof ns[0]; ++t) {
        uint32_t n = ns[t], s, d = ss__pdisk_target_radius(n, SS__PDISK_POI_A, SS__PDISK_POI_B, SS__PDISK_POI_S);
        uint32_t g = ss__pdisk_grid_dim(d);
        size_t bytes = ss__poisson_scratch_size(n), lean = bytes - 8u * (size_t)g * g - SS__PDISK_ROOM;
        unsigned char *blk = test_block("poisson", n, bytes);
        if (!blk) continue;
        for (s = 0; s < 24u; ++s) {
            long before;
            int r1 = ss_generate_u32(SS_POISSON, s, n, a), r2, r3;
            ss__arena ar;
            before = t_allocs;
            r2 = ss__smp_make_poisson(s, n, b, blk + (s & 1u)); /* (any alignment) */
            allocs += t_allocs != before;
            bad += r1 != r2 || (r1 > 0 && memcmp(a, b, 8u * (size_t)r1) != 0);
            ar.at = blk;
            ar.left = lean;
            before = t_allocs;
            r3 = ss__pdisk_gen_target(0, s, n, b, &ar);
            allocs += t_allocs != before;
            if (r3 > 0 && r3 < r1) {
                int i, j;
                ++shorts;
                badshort += memcmp(a, b, 8u * (size_t)r3) != 0;
                for (i = 0; i < r3; ++i)
                    for (j = 0; j < i; ++j) {
                        double dx = (double)b[2 * i] - (double)b[2 * j], dy = (double)b[2 * i + 1] - (double)b[2 * j + 1];
                        badshort += dx * dx + dy * dy < (double)d * (double)d;
                    }
            } else {
                bad += r3 != r1;
            }
        }
        free(blk);
    }
    CHECK(bad == 0 && allocs == 0, "poisson in the sampler's block: ss_generate's points (%u differ), no allocation (%u did)",
          bad, allocs);
    CHECK(shorts > 0 && badshort == 0,
          "poisson in a block without room for its subdivision: %u sets end early, their points the full set's first and "
          "the radius apart (%u wrong)", shorts, badshort);
}

/* The largest d whose grid has at least g cells a side, by bisection (the cells per axis fall
   as d grows). */
static uint32_t bri_d_of_cells(uint32_t g)
{
    uint32_t lo = SS__PDISK_DMIN, hi = SS__PDISK_DMAX;
    while (lo + 1u < hi) {
        uint32_t mid = lo + (hi - lo) / 2u;
        if (ss__pdisk_grid_dim(mid) >= g) lo = mid;
        else hi = mid;
    }
    return lo;
}

/* Bridson's forms give the same set (ss__pdisk_bridson_at's level: 0 the grid walk for every
   candidate, 1 the gathered neighbours, 2 their AVX2 prefilter and the small sets' AVX2 path):
   at radii on both sides of 20 cells a side (where gathering starts) and of 18 (the small
   sets' path), small sets up to radius 0.3, up to about 10^5 points, for k = 1 .. 1024, and
   with a buffer that fills; and the prefilters leave some candidates to the exact test. */
static void test_bridson_forms(uint32_t *a, uint32_t *b)
{
    static const uint32_t ks[] = {12, 30, 1, 5, 7, 1024};
    uint32_t d[11], t, i, seed, bad = 0, runs = 0, nd = 11;
    long gathered = 0, small = 0;
    d[0] = bri_d_of_cells(20);
    d[1] = d[0] + 1u; /* 19 cells: the grid walk */
    d[2] = bri_d_of_cells(18);
    d[3] = d[2] + 1u;
    d[4] = ss__pdisk_radius_fixed(0.3);
    d[5] = ss__pdisk_radius_fixed(0.1);
    d[6] = ss__pdisk_radius_fixed(0.0625);
    d[7] = bri_d_of_cells(64);
    d[8] = ss__pdisk_radius_fixed(0.01);
    d[9] = ss__pdisk_radius_fixed(0.003);
    d[10] = ss__pdisk_target_radius(20000, SS__PDISK_BRI_A, SS__PDISK_BRI_B, SS__PDISK_BRI_S);
    CHECK(ss__pdisk_grid_dim(d[0]) == 20u && ss__pdisk_grid_dim(d[1]) == 19u && ss__pdisk_grid_dim(d[2]) == 18u &&
              ss__pdisk_grid_dim(d[3]) == 17u,
          "bridson forms: the radii of 20 and 18 cells a side found (%u %u %u %u)", ss__pdisk_grid_dim(d[0]),
          ss__pdisk_grid_dim(d[1]), ss__pdisk_grid_dim(d[2]), ss__pdisk_grid_dim(d[3]));
    t_bri_exact = 0;
    for (t = 0; t < nd; ++t)
        for (i = 0; i < sizeof ks / sizeof ks[0]; ++i)
            for (seed = 1; seed <= (t < 8u ? 24u : 2u); ++seed) {
                uint32_t cap = 1u << 19, lev, g = ss__pdisk_grid_dim(d[t]);
                int r0, trunc = 0;
                if (ks[i] == 1024u && t == 9u) continue; /* the slowest, and k = 1024 runs at the others */
                if (seed == 2u) { /* a buffer that fills: an error, or the first points kept */
                    cap = t < 7u ? 20u : 300u;
                    trunc = (int)(i & 1u);
                }
                r0 = ss__pdisk_bridson_at(seed, d[t], ks[i], cap, trunc, a, NULL, 0);
                for (lev = 1; lev <= 2u; ++lev) {
                    int r = ss__pdisk_bridson_at(seed, d[t], ks[i], cap, trunc, b, NULL, (int)lev);
                    ++runs;
                    if (r != r0 || (r > 0 && memcmp(a, b, 8u * (size_t)r) != 0)) {
                        if (bad++ < 4)
                            printf("  bridson form %u differs: d %u, k %u, seed %u: %d against %d points\n", lev,
                                   d[t], ks[i], seed, r, r0);
                    }
                }
                if (r0 > 0 && g >= 20u) gathered += r0;
                if (r0 > 0 && g <= 18u && d[t] >= (1u << 28)) small += r0;
            }
    CHECK(bad == 0 && runs > 500u && gathered > 500000 && small > 10000,
          "bridson: its forms give the same set (%u runs; %ld points gathered, %ld in small sets; %u differ)", runs,
          gathered, small, bad);
    if (ss__avx2())
        CHECK(t_bri_exact > 100, "bridson AVX2: the prefilters left %ld candidates to the exact test", t_bri_exact);
}

/* The rest of section 10's scratch lines for the blue-noise kinds, as measured peaks: Bridson
   about 27 n + 110 sqrt(n) + 140, plus 16 KB from n = 2048 (within 5 %); dartstrat 3.5 KB at
   n = 64, 13 KB at 1024, 5.2 n at 10^5 (within 5 %). */
static void test_scratch_manual(uint32_t *b)
{
    static const uint32_t bn[] = {64, 1024, 2048, 65536, 300000};
    uint32_t t;
    for (t = 0; t < sizeof bn / sizeof bn[0]; ++t) {
        uint32_t n = bn[t];
        double want = 27.0 * n + 110.0 * sqrt((double)n) + 140.0 + (n >= 2048u ? 16384.0 : 0.0);
        int r;
        t_peak = t_bytes = 0;
        r = ss_generate_u32(SS_BRIDSON, 5, n, b);
        CHECK(r > 0 && fabs((double)t_peak / want - 1.0) < 0.05,
              "bridson n=%u: %lu bytes of scratch, the manual's formula %.0f", n, (unsigned long)t_peak, want);
    }
    {
        static const uint32_t dn[] = {64, 1024, 100000};
        static const double dw[] = {4776.0, 13272.0, 5.2 * 100000.0};
        for (t = 0; t < 3u; ++t) {
            int r;
            t_peak = t_bytes = 0;
            r = ss_generate_u32(SS_DARTSTRAT, 5, dn[t], b);
            CHECK(r > 0 && fabs((double)t_peak / dw[t] - 1.0) < 0.05,
                  "dartstrat n=%u: %lu bytes of scratch, the manual says %.0f", dn[t], (unsigned long)t_peak, dw[t]);
        }
    }
}

/* ---- dartstrat-jittered ------------------------------------------------------------------- */

/* Points not in their own cell of the nx x ny grid (point i in cell (i % nx, i / nx)). */
static uint32_t dj_cells_bad(const uint32_t *xy, uint32_t nx, uint32_t ny)
{
    uint32_t i, bad = 0, n = nx * ny;
    for (i = 0; i < n; ++i)
        if ((uint32_t)(((uint64_t)xy[2u * i] * nx) >> 32) != i % nx ||
            (uint32_t)(((uint64_t)xy[2u * i + 1u] * ny) >> 32) != i / nx)
            ++bad;
    return bad;
}

/* Mean periodogram power over 0 < |f| < sqrt(n)/2 of the n-point sets of seeds s0 .. s0+K-1. */
static double dj_low(ss_kind kind, uint32_t n, uint32_t s0, int K, uint32_t *u, double *d)
{
    int r = (int)(sqrt((double)n) / 2.0), W = 2 * r + 1, k, fx, fy, cnt = 0;
    double *p = (double *)calloc((size_t)W * W, sizeof(double)), sum = 0;
    uint32_t i;
    if (!p) return 1e9;
    for (k = 0; k < K; ++k) {
        ss_generate_u32(kind, s0 + (uint32_t)k, n, u);
        for (i = 0; i < 2u * n; ++i) d[i] = ss_to_double(u[i]);
        ss_periodogram_add(d, n, r, p);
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

static void test_dartstrat_jittered(void)
{
    static const uint32_t grids[][2] = {{1, 1},   {1, 7},   {7, 1},    {3, 5},   {5, 3},
                                        {2, 2},   {64, 32}, {32, 64},  {2, 1000}, {1000, 3},
                                        {33, 17}, {17, 33}, {101, 99}, {256, 256},
                                        /* the vector loops' blocks of 16 and 32 cells, whole and
                                           cut short at the row's end */
                                        {34, 5},  {65, 9},  {66, 9},   {96, 7},  {127, 13},
                                        {130, 40}, {333, 21}, {640, 6},
                                        /* rows of 5 to 33 cells: from 7 one block, short of its
                                           lanes (a renderer pixel's 8 x 8) */
                                        {5, 5},   {6, 4},   {7, 7},    {8, 8},   {9, 3},
                                        {12, 12}, {16, 16}, {23, 5},   {31, 31}, {32, 8}};
    static const uint32_t ns[] = {997, 1000, 4096, 10007, 65536, 65537};
    const uint32_t big = 1u << 20;
    uint32_t *a = (uint32_t *)malloc(8u * big), *b = (uint32_t *)malloc(8u * big);
    float *f = (float *)malloc(8u * 65536u);
    double *d = (double *)malloc(16u * 65536u);
    uint32_t i, n, s, nx, ny, bad, badd, g;
    long allocs;
    if (!a || !b || !f || !d) {
        CHECK(0, "dartstrat-jittered test buffers");
        free(a);
        free(b);
        free(f);
        free(d);
        return;
    }
    /* exactly one point per cell of the most square grid, never closer than the bound */
    for (bad = badd = 0, n = 1; n <= 400u; ++n)
        for (s = 0; s < 3u; ++s) {
            uint32_t seed = s == 2u ? 0xffffffffu : s + 1u;
            uint64_t rg;
            ss_jittered_grid(n, &nx, &ny);
            rg = ss__dartjit_rg(nx, ny);
            if (ss_generate_u32(SS_DARTSTRAT_JITTERED, seed, n, a) != (int)n) ++bad;
            bad += dj_cells_bad(a, nx, ny);
            if (n > 1u && brute_d2(a, n) < rg * rg) ++badd;
        }
    CHECK(bad == 0, "dartstrat-jittered n = 1..400, 3 seeds: one point in each cell of the most "
                    "square grid (%u wrong)", bad);
    CHECK(badd == 0, "dartstrat-jittered n = 1..400: no pair closer than the bound (%u sets)", badd);
    for (i = 0; i < sizeof ns / sizeof ns[0]; ++i) {
        uint64_t rg;
        n = ns[i];
        ss_jittered_grid(n, &nx, &ny);
        rg = ss__dartjit_rg(nx, ny);
        CHECK(ss_generate_u32(SS_DARTSTRAT_JITTERED, 7u + i, n, a) == (int)n &&
                  dj_cells_bad(a, nx, ny) == 0 && grid_d2(a, n) >= rg * rg,
              "dartstrat-jittered n = %u (%u x %u): one point per cell, above the bound", n, nx, ny);
    }
    {
        uint64_t rg = ss__dartjit_rg(1024, 1024);
        CHECK(ss_generate_u32(SS_DARTSTRAT_JITTERED, 5, big, a) == (int)big &&
                  dj_cells_bad(a, 1024, 1024) == 0 && grid_d2(a, big) >= rg * rg,
              "dartstrat-jittered n = 2^20: one point per cell, above the bound");
    }
    /* any grid through the public function; the same bits as ss_generate on its grid */
    for (bad = badd = 0, g = 0; g < sizeof grids / sizeof grids[0]; ++g) {
        uint64_t rg;
        nx = grids[g][0];
        ny = grids[g][1];
        rg = ss__dartjit_rg(nx, ny);
        if (ss_dartstrat_jittered_u32(3, nx, ny, a) != (int)(nx * ny)) ++bad;
        bad += dj_cells_bad(a, nx, ny);
        if (nx * ny > 1u && grid_d2(a, nx * ny) < rg * rg) ++badd;
        if ((double)rg != ss_dartstrat_jittered_bound(nx, ny) * 4294967296.0) ++badd;
    }
    CHECK(bad == 0, "ss_dartstrat_jittered_u32: one point per cell of every grid (%u wrong)", bad);
    CHECK(badd == 0, "ss_dartstrat_jittered_u32: every grid above ss_dartstrat_jittered_bound (%u)",
          badd);
    ss_jittered_grid(10007, &nx, &ny);
    CHECK(ss_dartstrat_jittered_u32(9, nx, ny, a) == 10007 &&
              ss_generate_u32(SS_DARTSTRAT_JITTERED, 9, 10007, b) == 10007 &&
              memcmp(a, b, 8u * 10007u) == 0,
          "ss_generate(SS_DARTSTRAT_JITTERED) is ss_dartstrat_jittered_u32 on the jittered grid");
    /* the AVX2 and AVX-512 loops (16 and 32 lanes, their own layouts of the pools) give the
       portable loops' bits */
    {
        int simd;
        for (simd = 1; simd <= 2; ++simd) {
            if (!(simd == 1 ? ss__avx2() : ss__avx512())) continue;
            for (bad = 0, g = 0; g < sizeof grids / sizeof grids[0]; ++g) {
                nx = grids[g][0];
                ny = grids[g][1];
                ss__dartjit_run(11, nx, ny, a, 0);
                ss__dartjit_run(11, nx, ny, b, simd);
                if (memcmp(a, b, 8u * (size_t)nx * ny) != 0) ++bad;
            }
            ss__dartjit_run(12, 1024, 1024, a, 0);
            ss__dartjit_run(12, 1024, 1024, b, simd);
            if (memcmp(a, b, 8u * big) != 0) ++bad;
            CHECK(bad == 0, "dartstrat-jittered: %s and portable loops give the same bits (%u differ)",
                  simd == 1 ? "AVX2" : "AVX-512", bad);
        }
    }
    /* float and double: the rounded u32, in the cell */
    ss_jittered_grid(10007, &nx, &ny);
    ss_generate_u32(SS_DARTSTRAT_JITTERED, 4, 10007, a);
    CHECK(ss_generate(SS_DARTSTRAT_JITTERED, 4, 10007, f) == 10007 &&
              ss_generate_d(SS_DARTSTRAT_JITTERED, 4, 10007, d) == 10007,
          "dartstrat-jittered float and double return n");
    for (bad = 0, i = 0; i < 10007u; ++i) {
        if (f[2u * i] != ss_to_float(a[2u * i]) || f[2u * i + 1u] != ss_to_float(a[2u * i + 1u])) ++bad;
        if (d[2u * i] != ss_to_double(a[2u * i]) || d[2u * i + 1u] != ss_to_double(a[2u * i + 1u])) ++bad;
        if ((uint32_t)(f[2u * i] * (float)nx) != i % nx || (uint32_t)(f[2u * i + 1u] * (float)ny) != i / nx)
            ++bad;
    }
    CHECK(bad == 0, "dartstrat-jittered: float and double are the rounded u32 and keep the cells (%u)",
          bad);
    /* pinned bits */
    ss_generate_u32(SS_DARTSTRAT_JITTERED, 1, 1000, a);
    CHECK(fnv(a, 2000u) == 0xec1efcf1u, "dartstrat-jittered pinned bits, n = 1000 (%08x)", fnv(a, 2000u));
    ss_dartstrat_jittered_u32(7, 33, 17, a);
    CHECK(fnv(a, 2u * 33u * 17u) == 0x88e369eeu, "dartstrat-jittered pinned bits, 33 x 17 (%08x)",
          fnv(a, 2u * 33u * 17u));
    /* no memory beyond the output */
    allocs = t_allocs;
    ss_generate_u32(SS_DARTSTRAT_JITTERED, 1, 65536, a);
    CHECK(t_allocs == allocs, "dartstrat-jittered allocates nothing");
    /* the offsets inside the cells stay uniform: the candidates left in the pools keep the
       marginal (a best candidate of fresh draws would lean to the cell centres: mean cos about
       -0.19, the lattice showing at sqrt(n) in the spectrum) */
    {
        double c1 = 0, c2 = 0, c3 = 0;
        const double tau = 6.283185307179586;
        for (s = 0; s < 4u; ++s) {
            ss_generate_u32(SS_DARTSTRAT_JITTERED, 40u + s, 65536, a);
            for (i = 0; i < 65536u; ++i) {
                double ox = ss_to_double(a[2u * i]) * 256.0 - (double)(i % 256u);
                double oy = ss_to_double(a[2u * i + 1u]) * 256.0 - (double)(i / 256u);
                c1 += cos(tau * ox);
                c2 += cos(tau * oy);
                c3 += cos(tau * (ox + oy));
            }
        }
        c1 /= 4.0 * 65536.0;
        c2 /= 4.0 * 65536.0;
        c3 /= 4.0 * 65536.0;
        CHECK(fabs(c1) < 0.01 && fabs(c2) < 0.01 && fabs(c3) < 0.01,
              "dartstrat-jittered: the offsets in the cells are uniform (mean cos %.4f %.4f %.4f)",
              c1, c2, c3);
    }
    /* blue noise, on fixed seeds (so exact): low-frequency power at n = 1024 (8 sets) at most
       half of jittered's, and no lattice spike: the radial mean over 1.5 .. 4 sqrt(n) in bins
       of 0.05 sqrt(n) (4 sets) at most 1.5 */
    {
        double lj = dj_low(SS_JITTERED, 1024, 101, 8, a, d), ld = dj_low(SS_DARTSTRAT_JITTERED, 1024, 101, 8, a, d);
        CHECK(ld <= 0.5 * lj, "dartstrat-jittered low-frequency power %.4f <= 0.5 x jittered's %.4f",
              ld, lj);
    }
    {
        const int R = 136, W = 2 * R + 1, nb = 100;
        double *p = (double *)calloc((size_t)W * W, sizeof(double)), sum[100], cnt[100], worst = 0;
        int fx, fy, bn;
        if (p) {
            for (s = 0; s < 4u; ++s) {
                ss_generate_u32(SS_DARTSTRAT_JITTERED, 201u + s, 1024, a);
                for (i = 0; i < 2048u; ++i) d[i] = ss_to_double(a[i]);
                ss_periodogram_add(d, 1024, R, p);
            }
            for (bn = 0; bn < nb; ++bn) sum[bn] = cnt[bn] = 0;
            for (fy = -R; fy <= R; ++fy)
                for (fx = -R; fx <= R; ++fx) {
                    int q = (int)(sqrt((double)fx * fx + (double)fy * fy) / 32.0 / 0.05);
                    if (q < nb) {
                        sum[q] += p[(fy + R) * W + (fx + R)] / 4.0;
                        cnt[q] += 1;
                    }
                }
            for (bn = 30; bn < 80; ++bn)
                if (sum[bn] / cnt[bn] > worst) worst = sum[bn] / cnt[bn];
            free(p);
        }
        CHECK(p && worst <= 1.5, "dartstrat-jittered: no lattice spike, radial mean at most %.3f <= 1.5 "
                                 "over 1.5 .. 4 sqrt(n)", worst);
    }
    for (bad = 0, n = 256; n <= 65536u; n *= 4u) {
        uint32_t q = (uint32_t)sqrt((double)n);
        if (ss_rho(ss_dartstrat_jittered_bound(q, q), n) < 0.45) ++bad;
    }
    CHECK(bad == 0, "dartstrat-jittered: the bound's rho is at least 0.45 on square grids 2^8 .. 2^16");
    /* error codes */
    CHECK(ss_dartstrat_jittered_u32(1, 4, 4, NULL) == SS_ERR_NULL, "dartstrat-jittered NULL");
    CHECK(ss_dartstrat_jittered_u32(1, 0, 4, a) == SS_ERR_COUNT &&
              ss_dartstrat_jittered_u32(1, 4, 0, a) == SS_ERR_COUNT,
          "dartstrat-jittered empty grid -> COUNT");
    CHECK(ss_dartstrat_jittered_u32(1, 65536, 65536, a) == SS_ERR_TOO_LARGE &&
              ss_dartstrat_jittered_u32(1, 0x80000000u, 1, a) == SS_ERR_TOO_LARGE,
          "dartstrat-jittered grid past 2^31 - 1 -> TOO_LARGE");
    CHECK(ss_dartstrat_jittered_bound(0, 3) < 0 && ss_dartstrat_jittered_bound(65536, 65536) < 0 &&
              ss_dartstrat_jittered_bound(4, 4) > 0,
          "ss_dartstrat_jittered_bound rejects bad grids");
    CHECK(ss_generate(SS_DARTSTRAT_JITTERED, 1, 0, f) == SS_ERR_COUNT &&
              ss_generate(SS_DARTSTRAT_JITTERED, 1, 10, NULL) == SS_ERR_NULL &&
              ss_generate_u32(SS_DARTSTRAT_JITTERED, 1, 0x80000000u, a) == SS_ERR_TOO_LARGE,
          "ss_generate(SS_DARTSTRAT_JITTERED) codes");
    CHECK(ss_kind_random_access(SS_DARTSTRAT_JITTERED) == 0, "dartstrat-jittered: batch only");
    free(a);
    free(b);
    free(f);
    free(d);
}

int main(void)
{
    static const ss_kind kinds[3] = {SS_POISSON, SS_BRIDSON, SS_DARTSTRAT};
    uint32_t nmax = 1u << 16, *a = (uint32_t *)malloc(8u * (1u << 22));
    uint32_t *b = (uint32_t *)malloc(8u * (1u << 20));
    float *f = (float *)malloc(8u * nmax);
    double *dd = (double *)malloc(16u * nmax);
    uint32_t i, k, n, s;
    int r;
    if (!a || !b || !f || !dd) {
        CHECK(0, "test buffers");
        return check_done("bluenoise");
    }

    test_poisson_memory(b);
    test_bridson_forms(a, b);
    test_scratch_manual(b);
    test_dartstrat_block(a, b);
    test_poisson_block(a, b);

    /* ---- the minimum distance checker against brute force ---- */
    for (s = 0; s < 40; ++s) {
        uint32_t m = 2 + s * 13, ok = 1;
        for (i = 0; i < m; ++i) {
            a[2 * i] = ss_rand(s, 2 * i);
            a[2 * i + 1] = ss_rand(s, 2 * i + 1);
            if (s % 4 == 1) a[2 * i] >>= 20;             /* a thin strip */
            if (s % 4 == 2) a[2 * i + 1] = a[2 * i] >> 8; /* points on a line */
        }
        if (s % 4 == 3) a[2 * (m - 1)] = a[0], a[2 * (m - 1) + 1] = a[1]; /* a duplicate */
        ok = grid_d2(a, m) == brute_d2(a, m);
        CHECK(ok, "grid min distance = brute force (set %u, %u points)", s, m);
        for (i = 0; i < 2 * m; ++i) dd[i] = ss_to_double(a[i]);
        {
            double dm = -1;
            CHECK(m < 2 || (ss_min_distance(dd, m, 0, &dm) == SS_OK &&
                            fabs(dm - sqrt((double)brute_d2(a, m)) / 4294967296.0) <= 1e-12),
                  "double min distance matches (set %u)", s);
        }
    }
    {
        uint64_t d2 = 0;
        double dm = 0;
        a[0] = 0;
        a[1] = 0;
        a[2] = 0xffffffffu;
        a[3] = 0xffffffffu;
        CHECK(ss_min_distance_u32(a, 2, &d2) == SS_OK && d2 == ~(uint64_t)0,
              "a far pair saturates at UINT64_MAX");
        CHECK(ss_min_distance_u32(a, 1, &d2) == SS_OK && d2 == ~(uint64_t)0, "one point");
        CHECK(ss_min_distance_u32(a, 0, &d2) == SS_ERR_COUNT, "n = 0");
        CHECK(ss_min_distance_u32(NULL, 3, &d2) == SS_ERR_NULL, "NULL points");
        CHECK(ss_min_distance_u32(a, 3, NULL) == SS_ERR_NULL, "NULL result");
        dd[0] = 0.5;
        dd[1] = 0.0 / 1.0;
        dd[2] = 0.25;
        dd[3] = sqrt(-1.0);
        CHECK(ss_min_distance(dd, 2, 0, &dm) == SS_ERR_ARG, "NaN coordinate");
        CHECK(fabs(ss_rho(sqrt(2.0 / (sqrt(3.0) * 1000.0)), 1000) - 1.0) < 1e-12,
              "rho of the hexagonal spacing is 1");
    }

    /* ---- every kind: in [0,1) as float and double, same bits, seeds matter ---- */
    for (k = 0; k < 3; ++k) {
        static const uint32_t ns[6] = {1, 2, 3, 17, 1000, 4096};
        for (i = 0; i < 6; ++i) {
            uint32_t j, ok = 1, m;
            n = ns[i];
            r = ss_generate_u32(kinds[k], 5, n, a);
            CHECK(r >= 1 && (uint32_t)r <= n, "%s n=%u: 1 <= count <= n (%d)",
                  ss_kind_name(kinds[k]), n, r);
            if (r < 1) continue;
            m = (uint32_t)r;
            CHECK(ss_generate(kinds[k], 5, n, f) == r && ss_generate_d(kinds[k], 5, n, dd) == r,
                  "%s n=%u: float and double give the same count", ss_kind_name(kinds[k]), n);
            for (j = 0; j < 2 * m; ++j) {
                if (!(f[j] >= 0.0f && f[j] < 1.0f && dd[j] >= 0.0 && dd[j] < 1.0)) ok = 0;
                if (dd[j] != ss_to_double(a[j]) || f[j] != ss_to_float(a[j])) ok = 0;
            }
            CHECK(ok, "%s n=%u: float and double in [0,1), the rounding of the u32",
                  ss_kind_name(kinds[k]), n);
            r = ss_generate_u32(kinds[k], 5, n, b);
            CHECK(r == (int)m && memcmp(a, b, 8u * m) == 0, "%s n=%u: deterministic",
                  ss_kind_name(kinds[k]), n);
            if (n >= 17) {
                r = ss_generate_u32(kinds[k], 6, n, b);
                CHECK(r > 0 && memcmp(a, b, 8u * (m < (uint32_t)r ? m : (uint32_t)r)) != 0,
                      "%s n=%u: another seed, another set", ss_kind_name(kinds[k]), n);
            }
        }
    }
    /* bits pinned (the same on every platform, compiler and -O level) */
    r = ss_generate_u32(SS_POISSON, 1, 1000, a);
    CHECK(r == 990 && fnv(a, 2u * (uint32_t)r) == 0xfe015920u, "poisson pinned bits (%d, %08x)", r,
          fnv(a, 2u * (uint32_t)(r > 0 ? r : 0)));
    r = ss_generate_u32(SS_BRIDSON, 1, 1000, a);
    CHECK(r == 990 && fnv(a, 2u * (uint32_t)r) == 0xb65df6e1u, "bridson pinned bits (%d, %08x)", r,
          fnv(a, 2u * (uint32_t)(r > 0 ? r : 0)));
    r = ss_generate_u32(SS_DARTSTRAT, 1, 1000, a);
    CHECK(r == 1000 && fnv(a, 2000u) == 0xf0abcf49u, "dartstrat pinned bits (%08x)", fnv(a, 2000u));

    /* ---- Poisson and Bridson: never closer than the radius, at most n, maximal ---- */
    for (k = 0; k < 2; ++k) {
        static const uint32_t ns[7] = {1, 2, 5, 64, 1000, 10007, 65536};
        for (i = 0; i < 7; ++i) {
            double rad = k ? ss_bridson_radius(ns[i]) : ss_poisson_radius(ns[i]);
            uint32_t d = (uint32_t)(rad * 4294967296.0);
            n = ns[i];
            r = ss_generate_u32(kinds[k], 11 + i, n, a);
            CHECK(r >= 1 && (uint32_t)r <= n, "%s n=%u: count %d <= n", ss_kind_name(kinds[k]),
                  n, r);
            if (r < 1) continue;
            CHECK(d > 0 && (double)d == rad * 4294967296.0, "%s n=%u: radius on the 2^-32 grid",
                  ss_kind_name(kinds[k]), n);
            CHECK(grid_d2(a, (uint32_t)r) >= (uint64_t)d * d,
                  "%s n=%u: no pair closer than the radius", ss_kind_name(kinds[k]), n);
            if (r <= 1000)
                CHECK(brute_d2(a, (uint32_t)r) >= (uint64_t)d * d,
                      "%s n=%u: brute force agrees", ss_kind_name(kinds[k]), n);
            if (n >= 1000)
                CHECK((uint32_t)r >= n - n / 10u, "%s n=%u: count %d close to n",
                      ss_kind_name(kinds[k]), n, r);
        }
    }
    /* explicit radius */
    {
        static const double rads[4] = {0.3, 0.05, 0.011, 0.003};
        for (i = 0; i < 4; ++i) {
            uint32_t d = ss__pdisk_radius_fixed(rads[i]), cap = ss_poisson_capacity(rads[i]);
            double u;
            CHECK(cap > 0 && cap <= 8u * nmax, "capacity bound for r=%g (%u)", rads[i], cap);
            r = ss_poisson_u32(3 + i, rads[i], cap, a);
            CHECK(r > 0 && grid_d2(a, (uint32_t)r) >= (uint64_t)d * d,
                  "poisson r=%g: %d points, none closer than r", rads[i], r);
            if (r > 0 && r <= 2000)
                CHECK(brute_d2(a, (uint32_t)r) >= (uint64_t)d * d, "poisson r=%g: brute force",
                      rads[i]);
            u = r > 0 ? uncovered(a, (uint32_t)r, d, 200000, 99 + i) : 1.0;
            CHECK(u == 0.0, "poisson r=%g: maximal (uncovered fraction %g)", rads[i], u);
            if (r > 1) CHECK(ss_poisson_u32(3 + i, rads[i], (uint32_t)r - 1u, b) == SS_ERR_TOO_LARGE,
                             "poisson r=%g: capacity one short", rads[i]);
            r = ss_bridson_u32(3 + i, rads[i], 30, cap, a);
            CHECK(r > 0 && grid_d2(a, (uint32_t)r) >= (uint64_t)d * d,
                  "bridson r=%g: %d points, none closer than r", rads[i], r);
            if (r > 0 && r <= 2000)
                CHECK(brute_d2(a, (uint32_t)r) >= (uint64_t)d * d, "bridson r=%g: brute force",
                      rads[i]);
            u = r > 0 ? uncovered(a, (uint32_t)r, d, 200000, 77 + i) : 1.0;
            CHECK(u <= 0.0005, "bridson k=30 r=%g: uncovered fraction %g <= 0.05%%", rads[i], u);
            r = ss_bridson_u32(3 + i, rads[i], 12, cap, a);
            CHECK(r > 0 && grid_d2(a, (uint32_t)r) >= (uint64_t)d * d,
                  "bridson k=12 r=%g: %d points, none closer than r", rads[i], r);
            u = r > 0 ? uncovered(a, (uint32_t)r, d, 200000, 55 + i) : 1.0;
            CHECK(u <= 0.0005, "bridson k=12 r=%g: uncovered fraction %g <= 0.05%%", rads[i], u);
            if (r > 0 && rads[i] < 0.02)
                CHECK(ss_rho(sqrt((double)grid_d2(a, (uint32_t)r)) / 4294967296.0, (uint32_t)r) >= 0.80,
                      "bridson k=12 r=%g: rho >= 0.80", rads[i]);
        }
        r = ss_bridson_u32(1, 0.01, 5, 20000, a);
        CHECK(r > 0 && grid_d2(a, (uint32_t)r) >= (uint64_t)ss__pdisk_radius_fixed(0.01) * ss__pdisk_radius_fixed(0.01),
              "bridson k=5 keeps the radius");
    }

    /* ---- dartstrat: exactly n, never below the bound ---- */
    {
        ss_dartstrat_params p;
        uint32_t L = 0, bad = 0, badd = 0;
        ss_dartstrat_defaults(&p);
        CHECK(p.exclusion2 == 4 && p.jitter == 128, "defaults");
        for (n = 1; n <= 50; ++n) {
            r = ss_dartstrat_u32(n, n, &p, a, &L);
            if (r != (int)n) ++bad;
            else if (grid_d2(a, n) < ss__dart_bound2(p.exclusion2, p.jitter, L)) ++badd;
        }
        CHECK(bad == 0, "dartstrat n = 1..50: exactly n points (%u wrong)", bad);
        CHECK(badd == 0, "dartstrat n = 1..50: no pair below the bound (%u wrong)", badd);
        bad = badd = 0;
        for (n = 51; n < 600; ++n) {
            if (!is_prime(n)) continue;
            r = ss_dartstrat_u32(9, n, &p, a, &L);
            if (r != (int)n) ++bad;
            else if (grid_d2(a, n) < ss__dart_bound2(4, 128, L)) ++badd;
        }
        CHECK(bad == 0 && badd == 0, "dartstrat primes 53..599: exact (%u wrong), above the bound (%u)",
              bad, badd);
        {
            static const uint32_t ns[6] = {997, 1000, 7919, 65521, 65536, 1u << 22};
            for (i = 0; i < 6; ++i) {
                uint64_t bound;
                n = ns[i];
                r = ss_dartstrat_u32(21, n, NULL, a, &L);
                bound = ss__dart_bound2(4, 128, L);
                CHECK(r == (int)n, "dartstrat n=%u: exactly n (%d)", n, r);
                CHECK(L == ss__dart_lattice(n, 4), "dartstrat n=%u: the first lattice was enough (%u)", n, L);
                CHECK(r == (int)n && grid_d2(a, n) >= bound,
                      "dartstrat n=%u: min distance >= bound %.3g", n,
                      sqrt((double)bound) / 4294967296.0);
                CHECK(ss_rho(ss_dartstrat_bound(NULL, L), n) >= 0.5,
                      "dartstrat n=%u: the bound's rho %.3f >= 0.5", n,
                      ss_rho(ss_dartstrat_bound(NULL, L), n));
                if (n <= nmax) {
                    CHECK(ss_generate_u32(SS_DARTSTRAT, 21, n, b) == (int)n &&
                              memcmp(a, b, 8u * n) == 0,
                          "ss_generate(SS_DARTSTRAT) is ss_dartstrat_u32 with the defaults");
                }
            }
        }
        /* exclusion2 <= 4 runs on bit rows: the same set as the site-by-site resolution (the
           one for larger exclusions), with either loop (portable, AVX2), any band and any
           starting window (a window of 4 rows and bands of 1 make it grow while it runs);
           the points come in raster order of their areas */
        {
            static const uint32_t ns[9] = {1, 2, 3, 10, 17, 100, 1000, 10007, 65536};
            uint32_t bad_set = 0, bad_var = 0, bad_order = 0, bad_hook = 0, runs = 0, e2, s, M1, M2;
            for (i = 0; i < 9; ++i)
                for (e2 = 1; e2 <= 4; ++e2)
                    for (s = 1; s <= (ns[i] < 5000u ? 12u : 2u); ++s) {
                        uint32_t jit = (s * 37u) % 256u + 1u, q, cx, cy, px = 0, py = 0;
                        int r1, r2;
                        n = ns[i];
                        L = ss__dart_lattice(n, e2);
                        r1 = ss__dart_run(s, n, e2, jit, L, a, &M1);
                        r2 = ss__dartrow_run(s, n, e2, jit, L, b, &M2);
                        ++runs;
                        if (r1 != r2 || M1 != M2 || (r1 > 0 && !same_set(a, b, n))) ++bad_set;
                        if (r2 <= 0) continue;
                        for (q = 0; q < n; ++q) { /* area (cx, cy) of each point, raster order */
                            cx = (uint32_t)(((uint64_t)b[2u * q] * L) >> 32);
                            cy = (uint32_t)(((uint64_t)b[2u * q + 1u] * L) >> 32);
                            if (q && (cy < py || (cy == py && cx <= px))) ++bad_order;
                            px = cx;
                            py = cy;
                        }
                        {
                            static const uint32_t bands[4] = {1, 7, 64, 3}, rows[4] = {4, 16, 256, 8};
                            uint32_t v;
                            for (v = 0; v < 4; ++v) { /* v: bit 0 AVX2, bit 1 the list in scratch */
                                long seen = t_dsb_seen;
                                r1 = t_dsb_run(s, n, e2, jit, L, a, &M1, (int)(v & 1u), (int)(v >> 1),
                                               bands[v], rows[v]);
                                if (t_dsb_seen != seen + 1) ++bad_hook;
                                if (r1 != r2 || M1 != M2 || memcmp(a, b, 8u * n) != 0) ++bad_var;
                            }
                        }
                    }
            CHECK(bad_set == 0, "dartstrat bit rows == site by site, E2 = 1..4 (%u of %u differ)",
                  bad_set, runs);
            CHECK(bad_var == 0, "dartstrat bit rows: same bits for every loop, band, window, list place (%u differ)",
                  bad_var);
            CHECK(bad_order == 0, "dartstrat: points in raster order of their areas (%u out of order)",
                  bad_order);
            CHECK(bad_hook == 0 && runs > 0, "dartstrat: the test hook STRATSAMP_TEST_DARTSTRAT runs once a bit-row run (%u missed)",
                  bad_hook);
        }
        /* lattices up to SS__DARTW_LMAX a side run on one word a row (ss__dart_generate's path
           for them): the set of the site-by-site resolution and the bit rows' points in their
           order, on every such lattice, with either loop (portable, AVX2), also when the set
           falls short (-100 and the count; with short_ok every chosen area kept, in raster
           order) */
        {
            uint32_t *c = (uint32_t *)malloc(8u * 4000u), bad_set = 0, bad_bits = 0, bad_simd = 0, bad_short = 0;
            uint32_t runs = 0, shorts = 0, e2, s, M1, M2, M3;
            for (L = 2; c && L <= SS__DARTW_LMAX; ++L)
                for (e2 = 1; e2 <= 4; ++e2)
                    for (s = 1; s <= 3u; ++s) {
                        /* about the set's size (most: a checkerboard or 2 x 2 blocks), above it
                           for one seed */
                        uint32_t most = (uint32_t)ss__dart_most(L, e2), jit = (s * 97u + L) % 256u + 1u, q;
                        int r1, r2, r3;
                        n = s == 3u ? most : e2 <= 1u ? most / 2u + 1u : (most * 3u) / 5u + 1u;
                        if (e2 >= 3u && s == 2u) n = (most * 3u) / 4u + 1u;
                        r1 = ss__dart_run(s, n, e2, jit, L, a, &M1);
                        r2 = ss__dartw_build(s, n, e2, jit, L, b, &M2, NULL, 0, 0);
                        ++runs;
                        if (r1 != r2 || M1 != M2 || (r1 > 0 && !same_set(a, b, n))) ++bad_set;
                        r1 = ss__dartrow_run(s, n, e2, jit, L, a, &M1);
                        r3 = ss__dartw_build(s, n, e2, jit, L, c, &M3, NULL, 0, 1);
                        if (r1 != r2 || M1 != M2 || (r1 > 0 && memcmp(a, b, 8u * n) != 0)) ++bad_bits;
                        if (r2 != r3 || M2 != M3 || (r2 > 0 && memcmp(b, c, 8u * n) != 0)) ++bad_simd;
                        if (r1 != -100) continue;
                        ++shorts;
                        r3 = ss__dartw_build(s, n, e2, jit, L, c, &M3, NULL, 1, 1);
                        if (r3 != (int)M1 || M3 != M1) ++bad_short;
                        for (q = 1; r3 > 0 && q < (uint32_t)r3; ++q) {
                            uint32_t c0 = (uint32_t)(((uint64_t)c[2u * q - 2u] * L) >> 32),
                                     r0 = (uint32_t)(((uint64_t)c[2u * q - 1u] * L) >> 32),
                                     c1 = (uint32_t)(((uint64_t)c[2u * q] * L) >> 32),
                                     r1q = (uint32_t)(((uint64_t)c[2u * q + 1u] * L) >> 32);
                            if (r1q * L + c1 <= r0 * L + c0) ++bad_short;
                        }
                    }
            CHECK(c && bad_set == 0, "dartstrat one word a row == site by site, L = 2..%u, E2 = 1..4 (%u of %u differ)",
                  (unsigned)SS__DARTW_LMAX, bad_set, runs);
            CHECK(bad_bits == 0, "dartstrat one word a row: the bit rows' points, in their order (%u differ)", bad_bits);
            CHECK(bad_simd == 0, "dartstrat one word a row: the same bits portable and AVX2 (%u differ)", bad_simd);
            CHECK(shorts >= 20u && bad_short == 0,
                  "dartstrat one word a row, short sets: -100 and the count, kept whole in raster order with short_ok (%u of %u wrong)",
                  bad_short, shorts);
            free(c);
        }
        /* writing the points over the list they are made from, when most early entries are
           dropped (no real set does that: the words set aside are then needed): an 8 x 8
           lattice, every area chosen, the first 31 of the 64 dropped */
        {
            ss__dartrow d, e;
            uint64_t bits[8];
            uint32_t list[64], q;
            int r1, r2;
            memset(&d, 0, sizeof d);
            d.lat = 8;
            d.words = 1;
            d.stride = 3;
            d.wpad = 8u + 2u * SS__DART_PAD;
            d.nacc = 64;
            d.bits = bits;
            for (q = 0; q < 8u; ++q) bits[q] = 0xffu;
            for (q = 0; q < 64u; ++q) list[q] = q < 31u ? 0xf0000000u + q : q;
            e = d;
            e.pr = list;
            e.xy = b;
            d.xy = a;
            memcpy(a, list, sizeof list);
            r1 = ss__dartrow_emit(&d, 33, 128, 7, 63, 1, 1);
            r2 = ss__dartrow_emit(&e, 33, 128, 7, 63, 1, 1);
            CHECK(r1 == 33 && r2 == 33 && memcmp(a, b, 8u * 33u) == 0,
                  "dartstrat: points written over their own list = from a separate list (%d %d)", r1, r2);
            /* and the counts that cannot meet give an error, never a write beyond n */
            memcpy(a, list, sizeof list);
            a[66] = 0x5eed;
            CHECK(ss__dartrow_emit(&d, 33, 128, 7, 0xffffffffu, 1, 1) == SS_ERR_ARG && a[66] == 0x5eed,
                  "dartstrat: inconsistent counts -> error, nothing beyond n written");
        }
        /* every allocation that can fail, failing in turn: SS_ERR_NOMEM, nothing leaked, and the
           run after it the same bits (bit rows with a growing window and the list moving to
           scratch, the site-by-site resolution, Poisson, Bridson, one word a row) */
        {
            uint32_t v, bad_code = 0, bad_leak = 0, bad_bits = 0, fails = 0;
            for (v = 0; v < 6u; ++v) {
                long k;
                int ref = 0, r;
                uint32_t M = 0, nn = v == 1u ? 5u : 3000u, Lv = ss__dart_lattice(nn, v == 2u ? 9u : 4u);
                for (k = 0;; ++k) {
                    long before = t_allocs - t_frees;
                    t_calls = 0;
                    t_fail_at = k;
                    switch (v) {
                    case 0: r = t_dsb_run(5, nn, 4, 128, Lv, b, &M, 1, 0, 1, 4); break;
                    case 1: r = t_dsb_run(5, nn, 4, 128, Lv, b, &M, 0, 0, 2, 8); break;
                    case 2: r = ss__dart_run(5, nn, 9, 128, Lv, b, &M); break;
                    case 3: r = ss_poisson_u32(5, 0.02, 4000, b); break;
                    case 5: r = ss__dartw_build(5, 300, 4, 128, ss__dart_lattice(300, 4), b, &M, NULL, 0, 1); break;
                    default: r = ss_bridson_u32(5, 0.02, 12, 4000, b); break;
                    }
                    t_fail_at = 0;
                    if (t_allocs - t_frees != before) ++bad_leak;
                    if (k == 0) {
                        ref = r;
                        memcpy(a, b, 8u * 4000u);
                        continue;
                    }
                    if (t_calls < k) break; /* no k-th allocation: every one has failed once */
                    ++fails;
                    if (r != SS_ERR_NOMEM) ++bad_code;
                }
                if (ref <= 0 || memcmp(a, b, 8u * (size_t)ref) != 0) ++bad_bits;
            }
            CHECK(fails >= 20u && bad_code == 0, "blue noise: each failing allocation -> SS_ERR_NOMEM "
                  "(%u of %u wrong)", bad_code, fails);
            CHECK(bad_leak == 0, "blue noise: nothing leaked on any path (%u leaks)", bad_leak);
            CHECK(bad_bits == 0, "blue noise: the same bits once the allocator works again");
        }
        /* other parameters keep their own bound */
        {
            static const uint32_t e2s[5] = {1, 2, 5, 13, 64}, js[5] = {256, 64, 1, 200, 128};
            for (i = 0; i < 5; ++i) {
                p.exclusion2 = e2s[i];
                p.jitter = js[i];
                r = ss_dartstrat_u32(4, 3000, &p, a, &L);
                CHECK(r == 3000 && grid_d2(a, 3000) >= ss__dart_bound2(e2s[i], js[i], L),
                      "dartstrat E2=%u J=%u: exact, above its bound", e2s[i], js[i]);
            }
            CHECK(ss_dartstrat_bound(&p, 0) < 0, "bound: lattice 0");
        }
        p.exclusion2 = 0;
        CHECK(ss_dartstrat_u32(1, 10, &p, a, NULL) == SS_ERR_ARG, "exclusion2 = 0");
        p.exclusion2 = 65;
        CHECK(ss_dartstrat_u32(1, 10, &p, a, NULL) == SS_ERR_ARG, "exclusion2 = 65");
        p.exclusion2 = 4;
        p.jitter = 0;
        CHECK(ss_dartstrat_u32(1, 10, &p, a, NULL) == SS_ERR_ARG, "jitter = 0");
        p.jitter = 257;
        CHECK(ss_dartstrat_u32(1, 10, &p, a, NULL) == SS_ERR_ARG, "jitter = 257");
        CHECK(ss_dartstrat_u32(1, 0, NULL, a, NULL) == SS_ERR_COUNT, "dartstrat n = 0");
        CHECK(ss_dartstrat_u32(1, 10, NULL, NULL, NULL) == SS_ERR_NULL, "dartstrat NULL");
        CHECK(ss_dartstrat_u32(1, (1u << 26) + 1u, NULL, a, NULL) == SS_ERR_TOO_LARGE,
              "dartstrat n > 2^26");
    }

    /* ---- error codes ---- */
    CHECK(ss_poisson_u32(1, 0.0, 10, a) == SS_ERR_ARG, "radius 0");
    CHECK(ss_poisson_u32(1, -0.1, 10, a) == SS_ERR_ARG, "radius < 0");
    CHECK(ss_poisson_u32(1, sqrt(-1.0), 10, a) == SS_ERR_ARG, "radius NaN");
    CHECK(ss_poisson_u32(1, 0.5, 10, a) == SS_ERR_ARG, "radius 0.5");
    CHECK(ss_poisson_u32(1, 1e-5, 10, a) == SS_ERR_TOO_LARGE, "radius below 2^-14");
    CHECK(ss_poisson_u32(1, 0.1, 0, a) == SS_ERR_COUNT, "capacity 0");
    CHECK(ss_poisson_u32(1, 0.1, 10, NULL) == SS_ERR_NULL, "NULL buffer");
    CHECK(ss_bridson_u32(1, -1.0, 30, 10, a) == SS_ERR_ARG, "bridson radius < 0");
    CHECK(ss_bridson_u32(1, 0.1, 0, 10, a) == SS_ERR_ARG, "bridson k = 0");
    CHECK(ss_bridson_u32(1, 0.1, 1025, 10, a) == SS_ERR_ARG, "bridson k = 1025");
    CHECK(ss_bridson_u32(1, 0.1, 30, 0, a) == SS_ERR_COUNT, "bridson capacity 0");
    CHECK(ss_bridson_u32(1, 0.1, 30, 10, NULL) == SS_ERR_NULL, "bridson NULL");
    CHECK(ss_bridson_u32(1, 0.01, 30, 100, a) == SS_ERR_TOO_LARGE, "bridson capacity short");
    CHECK(ss_poisson_capacity(0.0) == 0 && ss_poisson_radius(0) == 0.0 &&
              ss_poisson_radius((1u << 27) + 1u) == 0.0 && ss_bridson_radius(0) == 0.0,
          "radius and capacity helpers reject bad input");
    for (k = 0; k < 3; ++k) {
        CHECK(ss_generate(kinds[k], 1, 0, f) == SS_ERR_COUNT, "%s n = 0", ss_kind_name(kinds[k]));
        CHECK(ss_generate(kinds[k], 1, 10, NULL) == SS_ERR_NULL, "%s NULL",
              ss_kind_name(kinds[k]));
    }
    CHECK(ss_generate_u32(SS_POISSON, 1, (1u << 27) + 1u, a) == SS_ERR_TOO_LARGE,
          "poisson n > 2^27");

    test_dartstrat_jittered();

    free(a);
    free(b);
    free(f);
    free(dd);
    return check_done("bluenoise");
}
