/* tests/test_stress.c - numerical stability and limits under stress (issue #8), for every
   sampler this build has, through the public API only.

   For each available kind, seeds 0, 0xFFFFFFFF and 12345, n from 1 up to 2^20 (2^MAX with
   --max-log2 MAX or STRESS_MAX_LOG2; tests/stress.sh runs 2^24; by default Poisson and
   Bridson, whose dart throwing costs microseconds a point, stop at 2^14):
   - ss_generate, ss_generate_d and ss_generate_u32 return the same count (exactly n, at most n
     for Poisson and Bridson), write nothing outside 2n elements (guard words both sides),
     float == ss_to_float(u32), double == ss_to_double(u32), every float and double finite
     and in [0,1) (checked on the bits, so -ffast-math cannot fold the test away);
   - the same call twice gives the same bits; sequences (random, PJ, PMJ, PMJ02) are prefixes
     of the largest set;
   - random access (ss_kind_random_access): ss_sample_u32 dimension 0 equals the batch, and
     ss_pad_u32 of dimension d equals ss_sample_u32 of dimension d point by point;
   - the exact invariants the header promises, re-checked at a few sizes: jittered one point
     per cell of the most square grid, N-rooks one per column and row, multi-jittered both,
     CMJ at squares, PJ / PMJ / PMJ02 / Sobol strata and (0,m,2)-nets of every 2^m prefix,
     Hammersley N-rooks at 2^m, dart-throw stratified exactly n points;
   - limits: n = 0 -> SS_ERR_COUNT, n = 2^31 and 2^32-1 -> SS_ERR_TOO_LARGE, NULL ->
     SS_ERR_NULL, bad kinds -> SS_ERR_KIND; ss_sample_u32 at n = 2^31-1, i = n-1 and dims up
     to 2^32-1 works (or gives the kind's documented SS_ERR_TOO_LARGE), i >= n is refused;
     the family functions' own limits (indices up to 2^32-1 for the sequences, grids whose
     product overflows, scratch too small) are refused without writing.
   Options: --max-log2 K (largest n = 2^K), --kind NAME (that kind only), --quiet. */
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <math.h>

#define GUARD 16u
#define GUARD_WORD 0xdeadbeefu

static int quiet;

/* A buffer of 2n elements of size elem with GUARD words on each side. */
typedef struct {
    unsigned char *base;
    void *data;
    size_t bytes;
} gbuf;

static int gb_alloc(gbuf *b, uint32_t n, size_t elem)
{
    size_t i, words;
    b->bytes = 2u * (size_t)n * elem;
    words = b->bytes / 4u + 2u * GUARD;
    b->base = (unsigned char *)malloc(words * 4u);
    if (!b->base) return 0;
    for (i = 0; i < GUARD; ++i) {
        uint32_t g = GUARD_WORD;
        memcpy(b->base + 4u * i, &g, 4);
        memcpy(b->base + 4u * GUARD + b->bytes + 4u * i, &g, 4);
    }
    b->data = b->base + 4u * GUARD;
    return 1;
}

static int gb_intact(const gbuf *b)
{
    size_t i;
    for (i = 0; i < GUARD; ++i) {
        uint32_t g1, g2;
        memcpy(&g1, b->base + 4u * i, 4);
        memcpy(&g2, b->base + 4u * GUARD + b->bytes + 4u * i, 4);
        if (g1 != GUARD_WORD || g2 != GUARD_WORD) return 0;
    }
    return 1;
}

static void gb_free(gbuf *b) { free(b->base); b->base = NULL; }

static uint32_t ld32(const void *p, size_t i)
{
    uint32_t v;
    memcpy(&v, (const unsigned char *)p + 4u * i, 4);
    return v;
}

static uint64_t ld64(const void *p, size_t i)
{
    uint64_t v;
    memcpy(&v, (const unsigned char *)p + 8u * i, 8);
    return v;
}

/* Bit tests, immune to -ffast-math: a float in [0,1) has bits below those of 1.0f (this
   excludes negatives, infinities and NaNs); likewise for doubles. */
static int float_bits_ok(uint32_t b) { return b < 0x3f800000u; }
static int double_bits_ok(uint64_t b) { return b < 0x3ff0000000000000ull; }

/* Bitmap of 'cells' flags: 1 when every cell got exactly one of the n points. */
static unsigned char *cellmap;
static size_t cellmap_size;

static unsigned char *cells_clear(size_t cells)
{
    size_t bytes = (cells + 7u) / 8u;
    if (bytes > cellmap_size) {
        free(cellmap);
        cellmap = (unsigned char *)malloc(bytes);
        cellmap_size = cellmap ? bytes : 0;
    }
    if (cellmap) memset(cellmap, 0, bytes);
    return cellmap;
}

static int cell_put(unsigned char *m, uint64_t c)
{
    if (m[c >> 3] & (1u << (c & 7))) return 0;
    m[c >> 3] |= (unsigned char)(1u << (c & 7));
    return 1;
}

/* The cell of coordinate u among m equal cells, on the grid the header defines
   (stratsamp.h, ss__cell_lo: 2^-24 grid for m <= 2^24). */
static uint32_t cell_of(uint32_t u, uint32_t m) { return ss__cell_of(u, m); }

/* One point per cell of the cx x cy grid (non-power-of-two counts allowed). */
static int one_per_cell(const uint32_t *xy, uint32_t n, uint32_t cx, uint32_t cy)
{
    unsigned char *m;
    uint32_t i;
    if ((uint64_t)cx * cy != n) return 0;
    m = cells_clear((size_t)cx * cy);
    if (!m) return 0;
    for (i = 0; i < n; ++i) {
        uint64_t c = (uint64_t)cell_of(xy[2u * (size_t)i + 1u], cy) * cx + cell_of(xy[2u * (size_t)i], cx);
        if (!cell_put(m, c)) return 0;
    }
    return 1;
}

static int nrooks_ok(const uint32_t *xy, uint32_t n)
{
    return one_per_cell(xy, n, n, 1) && one_per_cell(xy, n, 1, n);
}

/* The first 2^m points form a (0,m,2)-net in base 2: one point in every 2^a x 2^(m-a)
   elementary interval. */
static int net_ok(const uint32_t *xy, uint32_t m)
{
    uint32_t a, i, n = 1u << m;
    for (a = 0; a <= m; ++a) {
        unsigned char *map = cells_clear(n);
        uint32_t b = m - a;
        if (!map) return 0;
        for (i = 0; i < n; ++i) {
            uint32_t cx = a ? xy[2u * i] >> (32u - a) : 0u;
            uint32_t cy = b ? xy[2u * i + 1u] >> (32u - b) : 0u;
            if (!cell_put(map, ((uint64_t)cy << a) | cx)) return 0;
        }
    }
    return 1;
}

static uint32_t isqrt32(uint32_t n)
{
    uint32_t r = 0;
    while ((uint64_t)(r + 1u) * (r + 1u) <= n) ++r;
    return r;
}

/* most square factorisation n = nx * ny, nx >= ny (stratified_api.h / the ss_kind comment) */
static void most_square(uint32_t n, uint32_t *nx, uint32_t *ny)
{
    uint32_t d = isqrt32(n);
    while (n % d) --d;
    *ny = d;
    *nx = n / d;
}

static int is_pow2(uint32_t n) { return n && !(n & (n - 1u)); }
static uint32_t log2_floor(uint32_t n) { uint32_t k = 0; while (n >> (k + 1u)) ++k; return k; }

/* the header's word for it, so that no sequence is left out of the prefix check */
static int is_sequence(ss_kind k)
{
    return ss_kind_progressive(k);
}

/* The exact squared distance of two fixed-point points as a 128-bit number (hi, lo), and
   whether it is at least d * d (d < 2^32): all integer, so the check is exact. */
static int far_enough(const uint32_t *a, const uint32_t *b, uint64_t d)
{
    uint64_t dx = a[0] > b[0] ? a[0] - b[0] : b[0] - a[0];
    uint64_t dy = a[1] > b[1] ? a[1] - b[1] : b[1] - a[1];
    uint64_t x2 = dx * dx, y2 = dy * dy, lo = x2 + y2, hi = lo < x2;
    uint64_t d2 = d * d; /* d < 2^32 */
    return hi || lo >= d2;
}

/* min distance of n points at least d / 2^32 (all pairs; n small) */
static int min_dist_ok(const uint32_t *xy, uint32_t n, uint64_t d)
{
    uint32_t i, j;
    for (i = 0; i < n; ++i)
        for (j = i + 1u; j < n; ++j)
            if (!far_enough(xy + 2u * i, xy + 2u * j, d)) return 0;
    return 1;
}

static double min_dist(const uint32_t *xy, uint32_t n)
{
    double best = 2.0;
    uint32_t i, j;
    for (i = 0; i < n; ++i)
        for (j = i + 1u; j < n; ++j) {
            double dx = (double)xy[2u * i] - (double)xy[2u * j], dy = (double)xy[2u * i + 1u] - (double)xy[2u * j + 1u];
            double d = (dx * dx + dy * dy) * (1.0 / 4294967296.0 / 4294967296.0);
            if (d < best) best = d;
        }
    return best; /* squared, in units of the domain */
}

/* The promised invariants of kind k on the n points xy (fixed point). Returns 1 when it
   checked something (so that a test of an unknown kind is visible). */
static int invariants(ss_kind k, uint32_t seed, const uint32_t *xy, uint32_t n, int count, uint32_t nreq)
{
    const char *name = ss_kind_name(k);
    uint32_t nx, ny, j;
    switch (k) {
    case SS_JITTERED:
        most_square(n, &nx, &ny);
        CHECK(count == (int)n, "%s n=%u seed=%u: count %d", name, n, seed, count);
        CHECK(one_per_cell(xy, n, nx, ny) || one_per_cell(xy, n, ny, nx),
              "%s n=%u seed=%u: one point per cell of the %ux%u grid", name, n, seed, nx, ny);
        return 1;
    case SS_NROOKS:
        CHECK(nrooks_ok(xy, n), "%s n=%u seed=%u: one point per column and row", name, n, seed);
        return 1;
    case SS_MULTIJITTERED:
        most_square(n, &nx, &ny);
        CHECK(one_per_cell(xy, n, nx, ny) || one_per_cell(xy, n, ny, nx),
              "%s n=%u seed=%u: one point per cell of the %ux%u grid", name, n, seed, nx, ny);
        CHECK(nrooks_ok(xy, n), "%s n=%u seed=%u: N-rooks", name, n, seed);
        return 1;
    case SS_CMJ:
        nx = isqrt32(n);
        if (nx * nx != n) return 0;
        CHECK(one_per_cell(xy, n, nx, nx), "%s n=%u seed=%u: one per cell of %ux%u", name, n, seed, nx, nx);
        CHECK(nrooks_ok(xy, n), "%s n=%u seed=%u: N-rooks", name, n, seed);
        return 1;
    case SS_PJ:
    case SS_PMJ:
        for (j = 0; (1u << j) <= n && j <= 24u; ++j) {
            uint32_t p = 1u << j, h = j / 2u;
            if (j % 2u == 0)
                CHECK(one_per_cell(xy, p, 1u << h, 1u << h), "%s seed=%u: prefix %u one per %ux%u cell",
                      name, seed, p, 1u << h, 1u << h);
            else
                CHECK(one_per_cell(xy, p, 2u << h, 1u << h) && one_per_cell(xy, p, 1u << h, 2u << h),
                      "%s seed=%u: prefix %u one per cell of both 2:1 grids", name, seed, p);
            if (k == SS_PMJ)
                CHECK(nrooks_ok(xy, p), "%s seed=%u: prefix %u N-rooks", name, seed, p);
        }
        return 1;
    case SS_PMJ02:
    case SS_SOBOL:
        for (j = 0; (1u << j) <= n && j <= 24u; ++j)
            CHECK(net_ok(xy, j), "%s seed=%u: prefix 2^%u is a (0,%u,2)-net", name, seed, j, j);
        return 1;
    case SS_HAMMERSLEY:
        if (!is_pow2(n)) return 0;
        CHECK(nrooks_ok(xy, n), "%s n=%u seed=%u: N-rooks", name, n, seed);
        CHECK(net_ok(xy, log2_floor(n)), "%s n=%u seed=%u: a (0,m,2)-net", name, n, seed);
        return 1;
    case SS_HALTON: {
        /* every prefix of 2^a 3^b points (b <= 15): one point per cell of the 2^a x 3^b grid */
        uint32_t p3, b, a;
        for (b = 0, p3 = 1; b <= 15u && p3 <= n; ++b, p3 *= 3u)
            for (a = 0; a <= 24u && ((uint64_t)p3 << a) <= n; ++a)
                CHECK(one_per_cell(xy, p3 << a, 1u << a, p3), "%s seed=%u: prefix 2^%u 3^%u one per cell",
                      name, seed, a, b);
        return 1;
    }
#ifndef STRATSAMP_NO_BLUENOISE
    case SS_POISSON:
    case SS_BRIDSON: {
        double r = k == SS_POISSON ? ss_poisson_radius(nreq) : ss_bridson_radius(nreq);
        uint64_t d = (uint64_t)(r * 4294967296.0); /* exact: the radius is a multiple of 2^-32 */
        CHECK(r > 0.0 && r < 0.5 && (double)d == r * 4294967296.0, "%s n=%u: radius %g on the 2^-32 grid", name, n, r);
        if (count <= 4096)
            CHECK(min_dist_ok(xy, (uint32_t)count, d), "%s n=%u seed=%u: no pair closer than the radius %g",
                  name, nreq, seed, r);
        return 1;
    }
    case SS_DARTSTRAT: {
        uint32_t L = 0, *again = (uint32_t *)malloc(8u * (size_t)n);
        ss_dartstrat_params prm;
        CHECK(count == (int)n, "%s n=%u seed=%u: exactly n points (%d)", name, n, seed, count);
        ss_dartstrat_defaults(&prm);
        if (again) {
            int r = ss_dartstrat_u32(seed, n, &prm, again, &L);
            CHECK(r == count && memcmp(again, xy, 8u * (size_t)n) == 0,
                  "%s n=%u seed=%u: ss_dartstrat_u32 with the defaults is ss_generate's set", name, n, seed);
            free(again);
        }
        if (count <= 4096 && count > 1 && L) {
            double bound = ss_dartstrat_bound(&prm, L);
            CHECK(bound > 0.0 && sqrt(min_dist(xy, (uint32_t)count)) >= bound * (1.0 - 1e-9),
                  "%s n=%u seed=%u: min distance %g >= the bound %g (L = %u)", name, n, seed,
                  sqrt(min_dist(xy, (uint32_t)count)), bound, L);
        }
        return 1;
    }
#endif
    case SS_RANDOM:
        return 0;
    default:
        return 0;
    }
}

static uint32_t *seq_ref;       /* the largest set of a sequence kind, for prefix checks */
static uint32_t seq_ref_n;

/* Everything about one (kind, seed, n). */
static void one_set(ss_kind k, uint32_t seed, uint32_t n, int deep)
{
    const char *name = ss_kind_name(k);
    gbuf bu, bf, bd;
    int ru, rf, rd, r2;
    uint32_t i, bad_f = 0, bad_d = 0, conv_f = 0, conv_d = 0;
    int poisson = (k == SS_POISSON || k == SS_BRIDSON);
    const uint32_t *u;
    if (!gb_alloc(&bu, n, 4)) { CHECK(0, "%s n=%u: test could not allocate", name, n); return; }
    ru = ss_generate_u32(k, seed, n, (uint32_t *)bu.data);
    CHECK(gb_intact(&bu), "%s n=%u seed=%u: u32 path writes only its 2n words", name, n, seed);
    if (poisson)
        CHECK(ru >= 1 && (uint32_t)ru <= n, "%s n=%u seed=%u: 1..n points (got %d)", name, n, seed, ru);
    else
        CHECK(ru == (int)n, "%s n=%u seed=%u: returns n (got %d)", name, n, seed, ru);
    if (ru < 1 || (uint32_t)ru > n) { gb_free(&bu); return; }
    u = (const uint32_t *)bu.data;

    if (gb_alloc(&bf, n, 4)) {
        rf = ss_generate(k, seed, n, (float *)bf.data);
        CHECK(gb_intact(&bf), "%s n=%u seed=%u: float path writes only its 2n floats", name, n, seed);
        CHECK(rf == ru, "%s n=%u seed=%u: float count %d == u32 count %d", name, n, seed, rf, ru);
        if (rf == ru)
            for (i = 0; i < 2u * (uint32_t)ru; ++i) {
                uint32_t b = ld32(bf.data, i);
                float want = ss_to_float(u[i]);
                uint32_t wb;
                memcpy(&wb, &want, 4);
                bad_f += !float_bits_ok(b);
                conv_f += (b != wb);
            }
        CHECK(bad_f == 0, "%s n=%u seed=%u: %u floats not finite in [0,1)", name, n, seed, bad_f);
        CHECK(conv_f == 0, "%s n=%u seed=%u: %u floats differ from ss_to_float(u32)", name, n, seed, conv_f);
        gb_free(&bf);
    }
    if (gb_alloc(&bd, n, 8)) {
        rd = ss_generate_d(k, seed, n, (double *)bd.data);
        CHECK(gb_intact(&bd), "%s n=%u seed=%u: double path writes only its 2n doubles", name, n, seed);
        CHECK(rd == ru, "%s n=%u seed=%u: double count %d == u32 count %d", name, n, seed, rd, ru);
        if (rd == ru)
            for (i = 0; i < 2u * (uint32_t)ru; ++i) {
                uint64_t b = ld64(bd.data, i);
                double want = ss_to_double(u[i]);
                uint64_t wb;
                memcpy(&wb, &want, 8);
                bad_d += !double_bits_ok(b);
                conv_d += (b != wb);
            }
        CHECK(bad_d == 0, "%s n=%u seed=%u: %u doubles not finite in [0,1)", name, n, seed, bad_d);
        CHECK(conv_d == 0, "%s n=%u seed=%u: %u doubles differ from ss_to_double(u32)", name, n, seed, conv_d);
        gb_free(&bd);
    }
    if (deep) {
        /* determinism */
        uint32_t *again = (uint32_t *)malloc(8u * (size_t)n);
        if (again) {
            r2 = ss_generate_u32(k, seed, n, again);
            CHECK(r2 == ru && memcmp(again, u, 8u * (size_t)ru) == 0, "%s n=%u seed=%u: same bits twice", name, n, seed);
            free(again);
        }
    }
    /* prefixes of sequences */
    if (is_sequence(k) && seq_ref && n <= seq_ref_n)
        CHECK(memcmp(seq_ref, u, 8u * (size_t)n) == 0, "%s n=%u seed=%u: the first n points of the %u-point run",
              name, n, seed, seq_ref_n);
    /* random access, dimension 0 against the batch, and the padded dimensions */
    if (ss_kind_random_access(k)) {
        uint32_t step = n <= 4096u ? 1u : n / 4093u, bad = 0, badpad = 0, d;
        for (i = 0; i < n; i += step) {
            uint32_t o[2];
            int r = ss_sample_u32(k, seed, n, i, 0, o);
            bad += (r != SS_OK || o[0] != u[2u * (size_t)i] || o[1] != u[2u * (size_t)i + 1u]);
        }
        CHECK(bad == 0, "%s n=%u seed=%u: ss_sample_u32 dim 0 equals the batch (%u differ)", name, n, seed, bad);
        if (deep && n <= 65536u) {
            static const uint32_t dims[3] = {1u, 77u, 0xffffffffu};
            uint32_t *pad = (uint32_t *)malloc(8u * (size_t)n);
            for (d = 0; pad && d < 3u; ++d) {
                int r = ss_pad_u32(k, seed, n, dims[d], pad);
                CHECK(r == ru, "%s n=%u seed=%u dim=%u: ss_pad_u32 count", name, n, seed, dims[d]);
                for (i = 0; r == ru && i < (uint32_t)r; i += step) {
                    uint32_t o[2];
                    int rs = ss_sample_u32(k, seed, n, i, dims[d], o);
                    badpad += (rs != SS_OK || o[0] != pad[2u * i] || o[1] != pad[2u * i + 1u]);
                }
            }
            CHECK(badpad == 0, "%s n=%u seed=%u: ss_pad_u32 equals ss_sample_u32 per dim (%u differ)", name, n, seed, badpad);
            free(pad);
        }
    } else {
        uint32_t o[2];
        CHECK(ss_sample_u32(k, seed, n, 0, 0, o) == SS_ERR_NO_ACCESS, "%s: no random access -> SS_ERR_NO_ACCESS", name);
    }
    if (deep) invariants(k, seed, u, (uint32_t)ru, ru, n);
    gb_free(&bu);
}

/* The limits every kind shares (ss_generate, ss_sample_u32, ss_pad_u32). */
static void limits(ss_kind k)
{
    const char *name = ss_kind_name(k);
    float f[2 * GUARD];
    uint32_t u[2 * GUARD], o[2], i, j;
    static const uint32_t past[3] = {0x80000000u, 0x80000001u, 0xffffffffu};
    static const uint32_t seeds[3] = {0u, 0xffffffffu, 12345u};
    for (i = 0; i < 2 * GUARD; ++i) u[i] = GUARD_WORD;
    CHECK(ss_generate(k, 1, 0, f) == SS_ERR_COUNT, "%s: n = 0 -> SS_ERR_COUNT", name);
    CHECK(ss_generate(k, 1, 5, NULL) == SS_ERR_NULL, "%s: NULL -> SS_ERR_NULL", name);
    CHECK(ss_generate(k, 1, SS__MAX_N, NULL) == SS_ERR_NULL, "%s: NULL at n = 2^31-1 -> SS_ERR_NULL", name);
    for (i = 0; i < 3; ++i) {
        CHECK(ss_generate_u32(k, 1, past[i], u) == SS_ERR_TOO_LARGE, "%s: n = %u -> SS_ERR_TOO_LARGE", name, past[i]);
        CHECK(ss_generate(k, 1, past[i], f) == SS_ERR_TOO_LARGE, "%s: float n = %u -> SS_ERR_TOO_LARGE", name, past[i]);
        CHECK(ss_pad_u32(k, 1, past[i], 3, u) == SS_ERR_TOO_LARGE, "%s: ss_pad_u32 n = %u -> SS_ERR_TOO_LARGE", name, past[i]);
    }
    for (i = 0; i < 2 * GUARD; ++i) CHECK(u[i] == GUARD_WORD, "%s: refused calls wrote nothing (word %u)", name, i);
    CHECK(ss_pad_u32(k, 1, 0, 3, u) == SS_ERR_COUNT, "%s: ss_pad_u32 n = 0 -> SS_ERR_COUNT", name);
    CHECK(ss_pad_u32(k, 1, 4, 3, NULL) == SS_ERR_NULL, "%s: ss_pad_u32 NULL -> SS_ERR_NULL", name);
    if (!ss_kind_random_access(k)) return;
    CHECK(ss_sample_u32(k, 1, 4, 0, 0, NULL) == SS_ERR_NULL, "%s: ss_sample_u32 NULL", name);
    CHECK(ss_sample_u32(k, 1, 0, 0, 0, o) == SS_ERR_COUNT, "%s: ss_sample_u32 n = 0", name);
    for (i = 0; i < 3; ++i) {
        CHECK(ss_sample_u32(k, 1, past[i], 0, 0, o) == SS_ERR_TOO_LARGE, "%s: ss_sample_u32 n = %u", name, past[i]);
        /* a sequence takes any index, a set refuses i >= n */
        CHECK(ss_sample_u32(k, 1, 1000, 1000 + i, 5, o) == (ss_kind_progressive(k) ? SS_OK : SS_ERR_TOO_LARGE),
              "%s: ss_sample_u32 i >= n", name);
    }
    CHECK(ss_sample_u32(k, 1, SS__MAX_N, SS__MAX_N, 0, o) == (ss_kind_progressive(k) ? SS_OK : SS_ERR_TOO_LARGE),
          "%s: i = n = 2^31-1", name);
    CHECK(ss_sample_u32(k, 1, 1000, 0xffffffffu, 3, o) == (ss_kind_progressive(k) ? SS_OK : SS_ERR_TOO_LARGE),
          "%s: i = 2^32-1", name);
    CHECK(ss_sample_u32(k, 1, 0xffffffffu, 0xfffffffeu, 0, o) == SS_ERR_TOO_LARGE, "%s: n = i+1 = 2^32-1", name);
    /* the largest set: indices near its end, every dimension, both extreme seeds */
    for (j = 0; j < 3; ++j) {
        static const uint32_t idx[6] = {0u, 1u, 0x3fffffffu, 0x40000000u, 0x7ffffffdu, 0x7ffffffeu};
        static const uint32_t dims[4] = {0u, 1u, 0x80000000u, 0xffffffffu};
        uint32_t d;
        for (i = 0; i < 6; ++i)
            for (d = 0; d < 4; ++d) {
                uint32_t o2[2] = {1, 2};
                int r = ss_sample_u32(k, seeds[j], SS__MAX_N, idx[i], dims[d], o);
                CHECK(r == SS_OK || r == SS_ERR_TOO_LARGE, "%s: n = 2^31-1, i = %u, dim %u: OK or the kind's limit (%d)",
                      name, idx[i], dims[d], r);
                if (r == SS_OK) {
                    CHECK(ss_sample_u32(k, seeds[j], SS__MAX_N, idx[i], dims[d], o2) == SS_OK &&
                              o2[0] == o[0] && o2[1] == o[1], "%s: n = 2^31-1 point %u dim %u deterministic", name, idx[i], dims[d]);
                    CHECK(ss_to_float(o[0]) < 1.0f && ss_to_float(o[1]) < 1.0f &&
                          ss_to_double(o[0]) < 1.0 && ss_to_double(o[1]) < 1.0, "%s: float/double below 1", name);
                } else if (i == 0 && d == 0 && j == 0 && !quiet) {
                    printf("note: %s random access refuses n = 2^31-1 (%s)\n", name, ss_strerror(r));
                }
            }
        /* the padding permutation stays a permutation at the largest n: distinct images */
        {
            static const ss_kind ks[2] = {SS_SOBOL, SS_JITTERED};
            int t;
            for (t = 0; t < 2; ++t) {
                uint32_t a = ss_pad_index(ks[t], seeds[j], SS__MAX_N, SS__MAX_N - 1u, 7u);
                uint32_t b = ss_pad_index(ks[t], seeds[j], SS__MAX_N, SS__MAX_N - 2u, 7u);
                CHECK(a < SS__MAX_N && b < SS__MAX_N && a != b, "ss_pad_index (%s) at n = 2^31-1 stays below n",
                      ss_kind_name(ks[t]));
            }
        }
    }
}

/* Family functions with limits of their own (declared in their sections of stratsamp.h). */
static void family_limits(void)
{
    uint32_t g[2 * GUARD], o[2], o2[2], i, nx, ny;
    for (i = 0; i < 2 * GUARD; ++i) g[i] = GUARD_WORD;
#ifndef STRATSAMP_NO_STRATIFIED
    CHECK(ss_jittered_grid(0, &nx, &ny) == SS_ERR_COUNT, "ss_jittered_grid(0)");
    CHECK(ss_jittered_grid(0x80000000u, &nx, &ny) == SS_ERR_TOO_LARGE, "ss_jittered_grid(2^31)");
    CHECK(ss_jittered_grid(0x7fffffffu, &nx, &ny) == SS_OK && nx == 0x7fffffffu && ny == 1u,
          "ss_jittered_grid(2^31-1, a prime) = (2^31-1) x 1");
    CHECK(ss_jittered_grid(4u, NULL, &ny) == SS_ERR_NULL, "ss_jittered_grid NULL");
    CHECK(ss_jittered_u32(1, 65536u, 65536u, g) == SS_ERR_TOO_LARGE, "jittered 65536 x 65536 (2^32 wraps to 0)");
    CHECK(ss_jittered_u32(1, 65536u, 32768u, g) == SS_ERR_TOO_LARGE, "jittered 65536 x 32768 = 2^31");
    CHECK(ss_jittered_u32(1, 0x10001u, 0xffffu, g) == SS_ERR_TOO_LARGE, "jittered (2^16+1)(2^16-1) = 2^32-1");
    CHECK(ss_jittered_u32(1, 0xffffffffu, 0xffffffffu, g) == SS_ERR_TOO_LARGE, "jittered (2^32-1)^2 wraps to 1");
    CHECK(ss_jittered_u32(1, 0, 5, g) == SS_ERR_COUNT && ss_jittered_u32(1, 5, 0, g) == SS_ERR_COUNT, "jittered 0 x 5");
    CHECK(ss_jittered_u32(1, 2, 2, NULL) == SS_ERR_NULL, "jittered NULL");
    CHECK(ss_mj_u32(1, 65536u, 65536u, g) == SS_ERR_TOO_LARGE, "mj 65536 x 65536 (wraps to 0)");
    CHECK(ss_mj_u32(1, 0xffffffffu, 0xffffffffu, g) == SS_ERR_TOO_LARGE, "mj (2^32-1)^2 wraps to 1");
    CHECK(ss_mj_u32(1, 46341u, 46341u, g) == SS_ERR_TOO_LARGE, "mj 46341^2 > 2^31-1");
    CHECK(ss_nrooks_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE, "nrooks 2^31");
    CHECK(ss_cmj_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE, "cmj 2^31");
    CHECK(ss_cmj_u32(1, 0xffffffffu, g) == SS_ERR_TOO_LARGE, "cmj 2^32-1");
    CHECK(ss_jittered_at(1, 0x7fffffffu, 1u, 0x7ffffffeu, o) == SS_OK, "jittered_at last point of (2^31-1) x 1");
    CHECK(ss_jittered_at(1, 0x7fffffffu, 1u, 0x7fffffffu, o) == SS_ERR_TOO_LARGE, "jittered_at i = n");
    CHECK(ss_jittered_at(1, 65536u, 65536u, 0u, o) == SS_ERR_TOO_LARGE, "jittered_at wrapping grid");
    CHECK(ss_jittered_at(1, 0xffffffffu, 0xffffffffu, 0u, o) == SS_ERR_TOO_LARGE, "jittered_at (2^32-1)^2 wraps to 1");
    CHECK(ss_jittered_at(1, 46340u, 46340u, 46340u * 46340u - 1u, o) == SS_OK, "jittered_at 46340^2 last point");
    CHECK(ss_nrooks_at(1, 0x7fffffffu, 0x7ffffffeu, o) == SS_OK && ss_nrooks_at(1, 0x7fffffffu, 0x7ffffffeu, o2) == SS_OK &&
          o[0] == o2[0] && o[1] == o2[1], "nrooks_at n = 2^31-1, last point, deterministic");
    CHECK(ss_nrooks_at(1, 0x7fffffffu, 0x7fffffffu, o) == SS_ERR_TOO_LARGE, "nrooks_at i = n");
    CHECK(ss_nrooks_at(1, 0x80000000u, 0u, o) == SS_ERR_TOO_LARGE, "nrooks_at n = 2^31");
    CHECK(ss_cmj_at(1, 0x7fffffffu, 0x7ffffffeu, o) == SS_OK && ss_cmj_at(1, 0x7fffffffu, 0x7ffffffeu, o2) == SS_OK &&
          o[0] == o2[0] && o[1] == o2[1], "cmj_at n = 2^31-1, last point, deterministic");
    CHECK(ss_cmj_at(1, 0x7fffffffu, 0x7fffffffu, o) == SS_ERR_TOO_LARGE, "cmj_at i = n");
    CHECK(ss_cmj_at(1, 0xffffffffu, 0u, o) == SS_ERR_TOO_LARGE, "cmj_at n = 2^32-1");
    CHECK(ss_cmj_at(1, 16u, 3u, NULL) == SS_ERR_NULL, "cmj_at NULL");
#endif
#ifndef STRATSAMP_NO_PROGRESSIVE
    {
        /* the sequences give any index below 2^32; the last aligned blocks are still
           stratified: a (0,2)-sequence's every aligned block of 2^m points is a (0,m,2)-net */
        uint32_t blk[2 * 256], seed, s;
        for (s = 0; s < 2; ++s) {
            int okp = 1, oka = 1;
            seed = s ? 0xffffffffu : 0u;
            for (i = 0; i < 256u; ++i) {
                okp &= ss_pmj02_at(seed, 0xffffff00u + i, blk + 2u * i) == SS_OK;
                oka &= ss_pj_at(seed, 0xffffffffu - i, o) == SS_OK;
            }
            CHECK(okp, "pmj02_at up to 2^32-1 returns SS_OK");
            CHECK(oka, "pj_at up to 2^32-1 returns SS_OK");
            CHECK(okp && net_ok(blk, 8), "pmj02 points 2^32-256 .. 2^32-1 form a (0,8,2)-net (seed %u)", seed);
            CHECK(ss_pj_at(seed, 0xffffffffu, o) == SS_OK && ss_pj_at(seed, 0xffffffffu, o2) == SS_OK &&
                  o[0] == o2[0] && o[1] == o2[1], "pj_at 2^32-1 deterministic");
        }
        CHECK(ss_pj_at(1, 5, NULL) == SS_ERR_NULL && ss_pmj02_at(1, 5, NULL) == SS_ERR_NULL, "pj/pmj02_at NULL");
        CHECK(ss_pj_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE && ss_pmj_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE &&
              ss_pmj02_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE, "progressive batches refuse 2^31");
        CHECK(ss_pmj_scratch_size(0) == 0 && ss_pmj_scratch_size(0x80000000u) == 0, "pmj scratch size of 0 and 2^31 is 0");
        CHECK(ss_pmj_scratch_size(0x7fffffffu) > 0, "pmj scratch size at 2^31-1");
        {
            unsigned char small[64];
            size_t need = ss_pmj_scratch_size(8);
            CHECK(need > 0 && ss_pmj_u32_scratch(1, 8, g, small, need - 1u) == SS_ERR_ARG,
                  "pmj with one byte too little scratch -> SS_ERR_ARG");
            CHECK(ss_pmj_u32_scratch(1, 8, g, NULL, need) == SS_ERR_NULL || ss_pmj_u32_scratch(1, 8, g, NULL, need) == SS_ERR_ARG,
                  "pmj with NULL scratch refused");
        }
    }
#endif
#ifndef STRATSAMP_NO_QMC
    {
        uint32_t blk[2 * 256], seed, s;
        for (s = 0; s < 2; ++s) {
            int oks = 1, okh = 1, okx = 1;
            seed = s ? 0xffffffffu : 0u;
            for (i = 0; i < 256u; ++i) {
                oks &= ss_sobol_at(seed, 0xffffff00u + i, blk + 2u * i) == SS_OK;
                okh &= ss_halton_at(seed, 0xffffffffu - i, o) == SS_OK;
                okx &= ss_sobol_shuffled_at(seed, 0xffffffffu - i, o) == SS_OK;
            }
            CHECK(oks && net_ok(blk, 8), "sobol points 2^32-256 .. 2^32-1 form a (0,8,2)-net (seed %u)", seed);
            CHECK(okh && okx, "halton_at / sobol_shuffled_at up to 2^32-1 return SS_OK");
        }
        CHECK(ss_sobol_at(1, 3, NULL) == SS_ERR_NULL && ss_halton_at(1, 3, NULL) == SS_ERR_NULL &&
              ss_sobol_shuffled_at(1, 3, NULL) == SS_ERR_NULL, "qmc _at NULL");
        CHECK(ss_hammersley_at(1, 0, 0, o) == SS_ERR_COUNT, "hammersley_at n = 0");
        CHECK(ss_hammersley_at(1, 0x80000000u, 0, o) == SS_ERR_TOO_LARGE, "hammersley_at n = 2^31 -> SS_ERR_TOO_LARGE");
        CHECK(ss_hammersley_at(1, 0xffffffffu, 5, o) == SS_ERR_TOO_LARGE, "hammersley_at n = 2^32-1 -> SS_ERR_TOO_LARGE");
        CHECK(ss_hammersley_at(1, 0x7fffffffu, 0x7ffffffeu, o) == SS_OK, "hammersley_at n = 2^31-1, last point");
        CHECK(ss_hammersley_at(1, 0x7fffffffu, 0x7fffffffu, o) == SS_ERR_TOO_LARGE, "hammersley_at i = n");
        CHECK(ss_hammersley_at(1, 5, 1, NULL) == SS_ERR_NULL, "hammersley_at NULL");
        CHECK(ss_sobol_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE && ss_halton_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE &&
              ss_hammersley_u32(1, 0x80000000u, g) == SS_ERR_TOO_LARGE && ss_sobol_shuffled_u32(1, 0xffffffffu, g) == SS_ERR_TOO_LARGE,
              "qmc batches refuse n >= 2^31");
        CHECK(ss_sobol_u32(1, 0, g) == SS_ERR_COUNT && ss_hammersley_u32(1, 0, g) == SS_ERR_COUNT, "qmc batches n = 0");
    }
#endif
#ifndef STRATSAMP_NO_BLUENOISE
    {
        double nan = 0.0;
        ss_dartstrat_params prm;
        uint32_t L;
        nan = nan / nan;
        CHECK(ss_poisson_u32(1, 0.0, 8, g) == SS_ERR_ARG, "poisson radius 0 -> SS_ERR_ARG");
        CHECK(ss_poisson_u32(1, -0.25, 8, g) == SS_ERR_ARG, "poisson radius < 0 -> SS_ERR_ARG");
        CHECK(ss_poisson_u32(1, 0.5, 8, g) == SS_ERR_ARG, "poisson radius 0.5 -> SS_ERR_ARG");
        CHECK(ss_poisson_u32(1, nan, 8, g) == SS_ERR_ARG, "poisson radius NaN -> SS_ERR_ARG");
        CHECK(ss_poisson_u32(1, 1.0 / 32768.0, 8, g) == SS_ERR_TOO_LARGE, "poisson radius 2^-15 -> SS_ERR_TOO_LARGE");
        {
            /* a capacity too small: the content of the capacity's words is unspecified on
               this error (bluenoise_api.h), but nothing past them may be written */
            uint32_t c[2 + 2 * GUARD];
            for (i = 0; i < 2 + 2 * GUARD; ++i) c[i] = GUARD_WORD;
            CHECK(ss_poisson_u32(1, 0.1, 1, c) == SS_ERR_TOO_LARGE, "poisson capacity 1 for radius 0.1 -> SS_ERR_TOO_LARGE");
            CHECK(ss_bridson_u32(1, 0.1, 30, 1, c) == SS_ERR_TOO_LARGE, "bridson capacity 1 for radius 0.1 -> SS_ERR_TOO_LARGE");
            for (i = 2; i < 2 + 2 * GUARD; ++i) CHECK(c[i] == GUARD_WORD, "poisson/bridson wrote past the capacity (word %u)", i);
        }
        CHECK(ss_poisson_u32(1, 0.1, 0, g) == SS_ERR_COUNT && ss_poisson_u32(1, 0.1, 8, NULL) == SS_ERR_NULL, "poisson 0 / NULL");
        CHECK(ss_bridson_u32(1, 0.1, 0, 8, g) == SS_ERR_ARG && ss_bridson_u32(1, 0.1, 1025, 8, g) == SS_ERR_ARG, "bridson k 0 / 1025");
        CHECK(ss_bridson_u32(1, nan, 30, 8, g) == SS_ERR_ARG, "bridson radius NaN -> SS_ERR_ARG");
        CHECK(ss_poisson_capacity(0.0) == 0 && ss_poisson_capacity(nan) == 0 && ss_poisson_capacity(0.1) > 0, "poisson capacity");
        CHECK(ss_poisson_radius(0) == 0.0 && ss_poisson_radius((1u << 27) + 1u) == 0.0 && ss_bridson_radius(0xffffffffu) == 0.0,
              "radius of n = 0 and n > 2^27 is 0");
        CHECK(ss_poisson_radius(1u << 27) > 0.0, "radius of n = 2^27");
        ss_dartstrat_defaults(&prm);
        prm.exclusion2 = 0;
        CHECK(ss_dartstrat_u32(1, 4, &prm, g, &L) == SS_ERR_ARG, "dartstrat exclusion2 0 -> SS_ERR_ARG");
        prm.exclusion2 = 65;
        CHECK(ss_dartstrat_u32(1, 4, &prm, g, &L) == SS_ERR_ARG, "dartstrat exclusion2 65 -> SS_ERR_ARG");
        ss_dartstrat_defaults(&prm);
        prm.jitter = 257;
        CHECK(ss_dartstrat_u32(1, 4, &prm, g, &L) == SS_ERR_ARG, "dartstrat jitter 257 -> SS_ERR_ARG");
        prm.jitter = 0;
        CHECK(ss_dartstrat_u32(1, 4, &prm, g, &L) == SS_ERR_ARG, "dartstrat jitter 0 -> SS_ERR_ARG");
        CHECK(ss_dartstrat_u32(1, (1u << 26) + 1u, NULL, g, &L) == SS_ERR_TOO_LARGE, "dartstrat n = 2^26+1 -> SS_ERR_TOO_LARGE");
        CHECK(ss_dartstrat_u32(1, 0, NULL, g, &L) == SS_ERR_COUNT && ss_dartstrat_u32(1, 4, NULL, NULL, &L) == SS_ERR_NULL, "dartstrat 0 / NULL");
        CHECK(ss_dartstrat_bound(&prm, 8) < 0.0, "dartstrat bound of bad parameters is -1");
    }
    {
        /* ss_generate past the blue-noise limits (n > 2^26 dartstrat, n > 2^27 Poisson and
           Bridson): refused before writing. The buffers are big enough for the count (so a
           sampler that ignored its limit would not overflow) but never touched otherwise. */
        static const int kinds[3] = {SS_DARTSTRAT, SS_POISSON, SS_BRIDSON};
        static const uint32_t past_n[3] = {(1u << 26) + 1u, (1u << 27) + 1u, (1u << 27) + 1u};
        uint32_t q;
        for (q = 0; q < 3; ++q) {
            uint32_t *big;
            if (!ss_kind_available((ss_kind)kinds[q]) || !ss__fits(past_n[q], 4)) continue;
            big = (uint32_t *)malloc(8u * (size_t)past_n[q]);
            if (!big) continue;
            for (i = 0; i < 16u; ++i) big[i] = GUARD_WORD;
            CHECK(ss_generate_u32((ss_kind)kinds[q], 1, past_n[q], big) == SS_ERR_TOO_LARGE,
                  "%s n = %u (past its limit) -> SS_ERR_TOO_LARGE", ss_kind_name((ss_kind)kinds[q]), past_n[q]);
            for (i = 0; i < 16u; ++i) CHECK(big[i] == GUARD_WORD, "refused %s wrote nothing", ss_kind_name((ss_kind)kinds[q]));
            free(big);
        }
    }
#endif
    for (i = 0; i < 2 * GUARD; ++i) CHECK(g[i] == GUARD_WORD, "refused family calls wrote nothing (word %u)", i);
    (void)nx; (void)ny; (void)o; (void)o2;
}

int main(int argc, char **argv)
{
    uint32_t max_log2 = 20, k, s, e;
    int explicit_max = 0;
    const char *only = NULL, *env = getenv("STRESS_MAX_LOG2");
    static const uint32_t seeds[3] = {0u, 0xffffffffu, 12345u};
    int a;
    if (env && *env) { max_log2 = (uint32_t)atoi(env); explicit_max = 1; }
    for (a = 1; a < argc; ++a) {
        if (strcmp(argv[a], "--max-log2") == 0 && a + 1 < argc) { max_log2 = (uint32_t)atoi(argv[++a]); explicit_max = 1; }
        else if (strcmp(argv[a], "--kind") == 0 && a + 1 < argc) only = argv[++a];
        else if (strcmp(argv[a], "--quiet") == 0) quiet = 1;
        else { fprintf(stderr, "usage: test_stress [--max-log2 K] [--kind NAME] [--quiet]\n"); return 2; }
    }
    if (max_log2 > 30) max_log2 = 30;

    /* kinds that are not kinds */
    {
        float f[4];
        uint32_t o[2];
        CHECK(ss_generate((ss_kind)SS_KIND_COUNT, 1, 1, f) == SS_ERR_KIND, "SS_KIND_COUNT is not a kind");
        CHECK(ss_generate((ss_kind)-1, 1, 1, f) == SS_ERR_KIND, "-1 is not a kind");
        CHECK(ss_sample_u32((ss_kind)1000, 1, 1, 0, 0, o) == SS_ERR_KIND, "1000 is not a kind");
        CHECK(ss_pad_u32((ss_kind)-7, 1, 1, 0, o) == SS_ERR_KIND, "-7 is not a kind");
        CHECK(!ss_kind_available((ss_kind)SS_KIND_COUNT) && !ss_kind_random_access((ss_kind)-1), "availability of non-kinds");
        CHECK(ss_kind_name((ss_kind)SS_KIND_COUNT) == NULL, "no name for a non-kind");
        CHECK(ss_random_u32(1, 0x80000000u, o) == SS_ERR_TOO_LARGE && ss_random_u32(1, 0xffffffffu, o) == SS_ERR_TOO_LARGE,
              "ss_random_u32 refuses n >= 2^31");
        CHECK(ss_random_u32(1, 0, o) == SS_ERR_COUNT && ss_random_u32(1, 1, NULL) == SS_ERR_NULL, "ss_random_u32 0 / NULL");
    }
    if (!only) family_limits();

    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        ss_kind kind = (ss_kind)k;
        clock_t t0 = clock();
        /* Poisson and Bridson cost far more per point (dart throwing: 4 s for 2^20 here), so
           the default run (make test) takes them to 2^14 with small sets to 2^12; an explicit
           --max-log2 (make stress) takes them as far as asked. */
        int slow = (kind == SS_POISSON || kind == SS_BRIDSON);
        uint32_t lg = (slow && !explicit_max && max_log2 > 14u) ? 14u : max_log2;
        uint32_t small_max = slow ? 12u : 16u;
        if (!ss_kind_available(kind)) {
            if (!quiet && !only) printf("skip %s: not in this build\n", ss_kind_name(kind));
            continue;
        }
        if (only && strcmp(only, ss_kind_name(kind)) != 0) continue;
        limits(kind);
        for (s = 0; s < 3; ++s) {
            /* the largest set first (the reference for prefix checks), for seed 0 and 2^32-1 */
            uint32_t big = 1u << lg;
            free(seq_ref);
            seq_ref = NULL;
            seq_ref_n = 0;
            if (s < 2) {
                if (is_sequence(kind)) {
                    seq_ref = (uint32_t *)malloc(8u * (size_t)big);
                    if (seq_ref && ss_generate_u32(kind, seeds[s], big, seq_ref) == (int)big) seq_ref_n = big;
                }
                one_set(kind, seeds[s], big, 1);
            }
            for (e = 0; e < lg && e <= small_max; ++e) {
                uint32_t n = 1u << e;
                one_set(kind, seeds[s], n, 1);
                if (n > 2) one_set(kind, seeds[s], n - 1u, 1);
                if (n > 2) one_set(kind, seeds[s], n + 1u, e <= 12u);
                if (e % 2u == 1u && n > 2) one_set(kind, seeds[s], 3u * n, e <= 12u);
            }
            if (s == 0) { one_set(kind, 0, 1000, 1); one_set(kind, 0, 36, 1); one_set(kind, 0, 4096u * 9u, 1); }
        }
        if (!quiet)
            printf("%-10s checked up to n = 2^%u (%.2f s)\n", ss_kind_name(kind), lg,
                   (double)(clock() - t0) / CLOCKS_PER_SEC);
        fflush(stdout);
    }
    free(seq_ref);
    free(cellmap);
    return check_done("stress");
}
