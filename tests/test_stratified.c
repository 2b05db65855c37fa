/* Stratified family: jittered, N-rooks, multi-jittered, CMJ. Every stratum property is checked
   exactly: on the u32 in integer arithmetic (cell = floor(u * m / 2^32)), on the float with
   exact double arithmetic floor(f * m) (24-bit f times m <= 2^24), on the double likewise
   where the product is exact (m <= 2^21). */
#include <stdlib.h>
#include <string.h>
/* an allocator that can be told to fail: CMJ's batch must give the same bits without its
   scratch tables */
static int fail_alloc;
static void *test_malloc(size_t sz) { return fail_alloc ? NULL : malloc(sz); }
#define STRATSAMP_MALLOC(sz) test_malloc(sz)
#define STRATSAMP_FREE(p) free(p)
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"

#define GUARD 4u
#define GUARD_WORD 0xa5c3e1f7u

/* Output representations: 0 = u32, 1 = float, 2 = double. */
typedef struct outs {
    uint32_t n;
    uint32_t *u;
    float *f;
    double *d;
} outs;

static uint32_t cellof(const outs *o, int rep, size_t w, uint32_t m)
{
    if (rep == 0) return (uint32_t)(((uint64_t)o->u[w] * m) >> 32);
    if (rep == 1) return (uint32_t)((double)o->f[w] * (double)m);
    return (uint32_t)(o->d[w] * (double)m);
}

/* Whether representation rep can resolve m cells exactly (see the file comment). */
static int rep_ok(int rep, uint32_t m)
{
    if (rep == 0) return 1;
    if (rep == 1) return m <= (1u << 24);
    return m <= (1u << 21);
}

static const char *const rep_name[3] = {"u32", "float", "double"};

/* Counts of points per cell of an mx x my grid (x in columns of mx, y in rows of my).
   exact: every cell exactly once (needs n == mx * my); else at most once. Returns the
   number of bad cells, or -1 when rep cannot resolve the grid. */
static long strata(const outs *o, int rep, uint32_t mx, uint32_t my, int exact)
{
    unsigned char *cnt;
    uint64_t cells = (uint64_t)mx * my, c;
    uint32_t i;
    long bad = 0;
    if (!rep_ok(rep, mx) || !rep_ok(rep, my)) return -1;
    cnt = (unsigned char *)calloc((size_t)cells, 1);
    if (!cnt) return 1000000;
    for (i = 0; i < o->n; ++i) {
        uint32_t cx = cellof(o, rep, 2u * (size_t)i, mx), cy = cellof(o, rep, 2u * (size_t)i + 1u, my);
        if (cx >= mx || cy >= my) {
            ++bad;
            continue;
        }
        c = (uint64_t)cy * mx + cx;
        if (cnt[c] < 255) ++cnt[c];
    }
    for (c = 0; c < cells; ++c)
        if (exact ? cnt[c] != 1 : cnt[c] > 1) ++bad;
    free(cnt);
    return bad;
}

/* Generates kind/seed/n in all three representations into guarded buffers and checks what
   every sampler must hold: return value, [0,1), float/double equal to the u32's
   conversions, determinism, guard words, seeds differing. Returns 0 on failure to allocate. */
static int make(outs *o, ss_kind kind, uint32_t seed, uint32_t n)
{
    size_t w = 2u * (size_t)n, i;
    uint32_t *again;
    int r, okg = 1, okf = 1, okd = 1, okr = 1;
    const char *nm = ss_kind_name(kind);
    o->n = n;
    o->u = (uint32_t *)malloc(sizeof(uint32_t) * (w + GUARD));
    o->f = (float *)malloc(sizeof(float) * (w + GUARD));
    o->d = (double *)malloc(sizeof(double) * (w + GUARD));
    again = (uint32_t *)malloc(sizeof(uint32_t) * w);
    if (!o->u || !o->f || !o->d || !again) return 0;
    for (i = 0; i < GUARD; ++i) {
        uint32_t g = GUARD_WORD + (uint32_t)i;
        o->u[w + i] = g;
        memcpy(o->f + w + i, &g, 4);
        memcpy(o->d + w + i, &g, 4);
        memcpy((unsigned char *)(o->d + w + i) + 4, &g, 4);
    }
    r = ss_generate_u32(kind, seed, n, o->u);
    CHECK(r == (int)n, "%s n=%u seed=%u: u32 returns n (got %d)", nm, n, seed, r);
    r = ss_generate(kind, seed, n, o->f);
    CHECK(r == (int)n, "%s n=%u: float returns n (got %d)", nm, n, r);
    r = ss_generate_d(kind, seed, n, o->d);
    CHECK(r == (int)n, "%s n=%u: double returns n (got %d)", nm, n, r);
    for (i = 0; i < GUARD; ++i) {
        uint32_t g = GUARD_WORD + (uint32_t)i, a, b, c;
        memcpy(&a, o->f + w + i, 4);
        memcpy(&b, o->d + w + i, 4);
        memcpy(&c, (unsigned char *)(o->d + w + i) + 4, 4);
        if (o->u[w + i] != g || a != g || b != g || c != g) okg = 0;
    }
    CHECK(okg, "%s n=%u: nothing written past the buffer (u32, float, double)", nm, n);
    for (i = 0; i < w; ++i) {
        float fv = ss_to_float(o->u[i]);
        double dv = ss_to_double(o->u[i]);
        if (memcmp(&fv, o->f + i, sizeof fv) != 0) okf = 0;
        if (memcmp(&dv, o->d + i, sizeof dv) != 0) okd = 0;
        if (!(o->f[i] >= 0.0f && o->f[i] < 1.0f && o->d[i] >= 0.0 && o->d[i] < 1.0)) okr = 0;
    }
    CHECK(okf, "%s n=%u: float == ss_to_float(u32) for every coordinate", nm, n);
    CHECK(okd, "%s n=%u: double == ss_to_double(u32) for every coordinate", nm, n);
    CHECK(okr, "%s n=%u: every float and double in [0,1)", nm, n);
    ss_generate_u32(kind, seed, n, again);
    CHECK(memcmp(again, o->u, sizeof(uint32_t) * w) == 0, "%s n=%u: same seed same bits", nm, n);
    ss_generate_u32(kind, seed + 1u, n, again);
    CHECK(memcmp(again, o->u, sizeof(uint32_t) * w) != 0, "%s n=%u: seeds %u and %u differ", nm,
          n, seed, seed + 1u);
    free(again);
    return 1;
}

static void unmake(outs *o)
{
    free(o->u);
    free(o->f);
    free(o->d);
}

/* Random access through the core's table and through the sampler's own function. */
static int access_ok(const outs *o, ss_kind kind, uint32_t seed, uint32_t nx, uint32_t ny,
                     uint32_t i, int own)
{
    uint32_t got[2] = {0, 0};
    int r;
    if (!own) r = ss_sample_u32(kind, seed, o->n, i, 0, got);
    else if (kind == SS_JITTERED) r = ss_jittered_at(seed, nx, ny, i, got);
    else if (kind == SS_NROOKS) r = ss_nrooks_at(seed, o->n, i, got);
    else r = ss_cmj_at(seed, o->n, i, got);
    return r == SS_OK && got[0] == o->u[2u * (size_t)i] && got[1] == o->u[2u * (size_t)i + 1u];
}

static void check_access(const outs *o, ss_kind kind, uint32_t seed, uint32_t step)
{
    uint32_t i, nx = 1, ny = 1, bad = 0, badown = 0, n = o->n;
    ss_jittered_grid(n, &nx, &ny);
    for (i = 0; i < n; i += step) {
        bad += !access_ok(o, kind, seed, nx, ny, i, 0);
        badown += !access_ok(o, kind, seed, nx, ny, i, 1);
    }
    bad += !access_ok(o, kind, seed, nx, ny, n - 1u, 0);
    badown += !access_ok(o, kind, seed, nx, ny, n - 1u, 1);
    CHECK(bad == 0, "%s n=%u: ss_sample_u32 dim 0 equals the batch (%u bad)", ss_kind_name(kind),
          n, bad);
    CHECK(badown == 0, "%s n=%u: its own _at equals the batch (%u bad)", ss_kind_name(kind), n,
          badown);
}

static void check_grid_sampler(const outs *o, const char *nm, uint32_t nx, uint32_t ny, int mj)
{
    int rep;
    uint32_t n = o->n, i, badorder = 0;
    for (rep = 0; rep < 3; ++rep) {
        long b = strata(o, rep, nx, ny, 1);
        if (b >= 0) CHECK(b == 0, "%s %ux%u %s: one point per cell (%ld bad)", nm, nx, ny, rep_name[rep], b);
        if (mj) {
            b = strata(o, rep, n, 1, 1);
            if (b >= 0) CHECK(b == 0, "%s %ux%u %s: one point per 1/n column (%ld bad)", nm, nx, ny, rep_name[rep], b);
            b = strata(o, rep, 1, n, 1);
            if (b >= 0) CHECK(b == 0, "%s %ux%u %s: one point per 1/n row (%ld bad)", nm, nx, ny, rep_name[rep], b);
        }
    }
    for (i = 0; i < n; ++i)
        if (cellof(o, 0, 2u * (size_t)i, nx) != i % nx || cellof(o, 0, 2u * (size_t)i + 1u, ny) != i / nx)
            ++badorder;
    CHECK(badorder == 0, "%s %ux%u: point i in cell (i %% nx, i / nx) (%u bad)", nm, nx, ny, badorder);
}

static void check_nrooks(const outs *o)
{
    int rep;
    for (rep = 0; rep < 3; ++rep) {
        long b = strata(o, rep, o->n, 1, 1);
        if (b >= 0) CHECK(b == 0, "nrooks n=%u %s: one point per 1/n column (%ld bad)", o->n, rep_name[rep], b);
        b = strata(o, rep, 1, o->n, 1);
        if (b >= 0) CHECK(b == 0, "nrooks n=%u %s: one point per 1/n row (%ld bad)", o->n, rep_name[rep], b);
    }
}

/* CMJ: the guarantees stated in the implementation, for every n. */
static void check_cmj(const outs *o)
{
    uint32_t n = o->n, m = 0, n2, M, i, k;
    int rep;
    while ((uint64_t)(m + 1u) * (m + 1u) <= n) ++m;
    n2 = (n + m - 1u) / m;
    M = m * n2;
    for (rep = 0; rep < 3; ++rep) {
        long b;
        unsigned char *cell;
        uint32_t *band, *colc, bad = 0;
        if (!rep_ok(rep, n) || !rep_ok(rep, M)) continue;
        b = strata(o, rep, 1, n, 1);
        CHECK(b == 0, "cmj n=%u %s: one point per 1/n row (%ld bad)", n, rep_name[rep], b);
        b = strata(o, rep, M, 1, 0);
        CHECK(b == 0, "cmj n=%u %s: at most one point per 1/%u column (%ld bad)", n, rep_name[rep], M, b);
        /* bands of m rows of the n: one point per 1/m column; counts m, last n - m(n2-1) */
        cell = (unsigned char *)calloc((size_t)m * n2, 1);
        band = (uint32_t *)calloc(n2, sizeof(uint32_t));
        colc = (uint32_t *)calloc(m, sizeof(uint32_t));
        for (i = 0; i < n; ++i) {
            uint32_t c = cellof(o, rep, 2u * (size_t)i, m), r = cellof(o, rep, 2u * (size_t)i + 1u, n) / m;
            if (c >= m || r >= n2 || cell[(size_t)r * m + c]) {
                ++bad;
                continue;
            }
            cell[(size_t)r * m + c] = 1;
            ++band[r];
            ++colc[c];
        }
        for (k = 0; k < n2; ++k)
            if (band[k] != (k + 1u < n2 ? m : n - m * (n2 - 1u))) ++bad;
        for (k = 0; k < m; ++k)
            if (colc[k] != n2 && colc[k] != n2 - 1u) ++bad;
        CHECK(bad == 0, "cmj n=%u %s: %ux%u bands hold one point per column, counts right (%u bad)", n,
              rep_name[rep], m, n2, bad);
        free(cell);
        free(band);
        free(colc);
        if (M == n) {
            b = strata(o, rep, m, n2, 1);
            CHECK(b == 0, "cmj n=%u=%ux%u %s: one point per grid cell (%ld bad)", n, m, n2, rep_name[rep], b);
            b = strata(o, rep, n, 1, 1);
            CHECK(b == 0, "cmj n=%u %s: one point per 1/n column (%ld bad)", n, rep_name[rep], b);
        }
    }
}

static void check_kind(ss_kind kind, uint32_t seed, uint32_t n)
{
    outs o;
    uint32_t nx = 1, ny = 1, step = n > 70000u ? 997u : 1u;
    if (!make(&o, kind, seed, n)) {
        CHECK(0, "out of memory at n=%u", n);
        return;
    }
    ss_jittered_grid(n, &nx, &ny);
    switch (kind) {
    case SS_JITTERED: check_grid_sampler(&o, "jittered", nx, ny, 0); break;
    case SS_MULTIJITTERED: check_grid_sampler(&o, "mj", nx, ny, 1); break;
    case SS_NROOKS: check_nrooks(&o); break;
    case SS_CMJ: check_cmj(&o); break;
    default: break;
    }
    if (kind != SS_MULTIJITTERED) check_access(&o, kind, seed, step);
    unmake(&o);
}

/* The explicit-grid batch functions against the checker, guard words included. */
static void check_explicit_grid(int mj, uint32_t seed, uint32_t nx, uint32_t ny)
{
    outs o;
    size_t w = 2u * (size_t)nx * ny, i;
    int r, ok = 1;
    o.n = nx * ny;
    o.u = (uint32_t *)malloc(sizeof(uint32_t) * (w + GUARD));
    o.f = (float *)malloc(sizeof(float) * w);
    o.d = (double *)malloc(sizeof(double) * w);
    for (i = 0; i < GUARD; ++i) o.u[w + i] = GUARD_WORD;
    r = mj ? ss_mj_u32(seed, nx, ny, o.u) : ss_jittered_u32(seed, nx, ny, o.u);
    CHECK(r == (int)(nx * ny), "%s_u32 %ux%u returns nx*ny (got %d)", mj ? "mj" : "jittered", nx, ny, r);
    for (i = 0; i < GUARD; ++i)
        if (o.u[w + i] != GUARD_WORD) ok = 0;
    CHECK(ok, "%s_u32 %ux%u: guard words intact", mj ? "mj" : "jittered", nx, ny);
    for (i = 0; i < w; ++i) {
        o.f[i] = ss_to_float(o.u[i]);
        o.d[i] = ss_to_double(o.u[i]);
    }
    check_grid_sampler(&o, mj ? "mj_u32" : "jittered_u32", nx, ny, mj);
    if (!mj) {
        uint32_t got[2], bad = 0;
        for (i = 0; i < nx * ny; ++i)
            if (ss_jittered_at(seed, nx, ny, (uint32_t)i, got) != SS_OK || got[0] != o.u[2 * i] ||
                got[1] != o.u[2 * i + 1])
                ++bad;
        CHECK(bad == 0, "ss_jittered_at equals ss_jittered_u32 on %ux%u (cell_point bits)", nx, ny);
    }
    free(o.u);
    free(o.f);
    free(o.d);
}

/* The fast cells must give the reference ss__cell_point's bits; the reference cells lie in
   the exact cell and in the core's 2^-24-grid cell, and start at ss__cell_lo. */
static void check_fcell(void)
{
    static const uint32_t ms[] = {1u, 2u, 3u, 5u, 7u, 12u, 97u, 255u, 256u, 1000u, 1009u, 4095u,
                                  4096u, 65535u, 65537u, 1000003u, 16777215u, 16777216u,
                                  16777217u, 30000001u, 1073741824u, 2147483647u, 2147483648u,
                                  2147516280u, 4294967295u};
    static const uint32_t rs[] = {0u, 1u, 255u, 256u, 0x7fffffffu, 0x80000000u, 0xfffffeffu,
                                  0xffffffffu};
    size_t t, k;
    uint32_t bad = 0, badstep = 0, badcell = 0, j;
    for (t = 0; t < sizeof ms / sizeof ms[0]; ++t) {
        uint32_t m = ms[t];
        ss__fcell f;
        ss__fcell_init(&f, m);
        for (j = 0; j < 4000u; ++j) {
            uint32_t c, r = ss_hash(j * 7u + m), lo, top;
            if (j < 8u) c = j < m ? j : m - 1u;
            else if (j < 16u) c = m - 1u - (j - 8u < m ? j - 8u : 0u);
            else c = (uint32_t)(((uint64_t)ss_hash(j ^ m) * m) >> 32);
            for (k = 0; k < sizeof rs / sizeof rs[0]; ++k)
                if (ss__fcell_point(&f, c, rs[k]) != ss__cell_point(c, m, rs[k])) ++bad;
            if (ss__fcell_point(&f, c, r) != ss__cell_point(c, m, r)) ++bad;
            lo = ss__cell_point(c, m, 0);
            top = ss__cell_point(c, m, 0xffffffffu);
            if (lo > top || (uint32_t)(((uint64_t)lo * m) >> 32) != c ||
                (uint32_t)(((uint64_t)top * m) >> 32) != c)
                ++badcell;
            if (m <= (1u << 24) && (lo != ss__cell_lo(c, m) || ss__cell_of(lo, m) != c ||
                                    ss__cell_of(top, m) != c ||
                                    (uint32_t)((double)ss_to_float(top) * m) != c))
                ++badcell;
        }
        /* stepping from cell 0 gives every bound */
        if (m <= 70000u) {
            uint64_t q = 0, rem = 0;
            for (j = 0; j < m; ++j) {
                uint64_t lo = ss__fcell_lo(&f, q, rem), hi;
                ss__fcell_step(&f, &q, &rem);
                hi = ss__fcell_hi(q, rem);
                if (lo != ss__cell_point(j, m, 0)) ++badstep;
                if (lo + ((0xffffffffu * (hi - lo)) >> 32) != ss__cell_point(j, m, 0xffffffffu)) ++badstep;
            }
            if (ss__fcell_hi(q, rem) != ((uint64_t)1 << 32)) ++badstep;
        }
    }
    CHECK(bad == 0, "fast cells give ss__cell_point's bits (%u bad)", bad);
    CHECK(badstep == 0, "stepped cell bounds equal the reference's, the last ending at 2^32 (%u bad)",
          badstep);
    CHECK(badcell == 0, "cells inside the exact cell and the core's 2^-24 cell (%u bad)", badcell);
}

static void check_helpers(void)
{
    uint32_t i, bad = 0, l;
    /* integer square root */
    for (i = 0; i < 200000u; ++i) {
        uint32_t v = i < 100000u ? i : ss_hash(i), r = ss__isqrt(v);
        if ((uint64_t)r * r > v || (uint64_t)(r + 1u) * (r + 1u) <= v) ++bad;
    }
    for (i = 1; i < 65536u; ++i) {
        uint32_t sq = i * i;
        if (ss__isqrt(sq) != i || ss__isqrt(sq - 1u) != i - 1u) ++bad;
    }
    if (ss__isqrt(0xffffffffu) != 65535u) ++bad;
    CHECK(bad == 0, "integer square root exact (%u bad)", bad);
    /* most square grid */
    bad = 0;
    for (i = 1; i <= 5000u; ++i) {
        uint32_t nx, ny, d;
        if (ss_jittered_grid(i, &nx, &ny) != SS_OK || nx * ny != i || nx < ny) ++bad;
        for (d = ny + 1u; d * d <= i; ++d)
            if (i % d == 0) ++bad;
    }
    {
        uint32_t nx, ny;
        ss_jittered_grid(1009u, &nx, &ny);
        if (nx != 1009u || ny != 1u) ++bad;
        ss_jittered_grid(12u, &nx, &ny);
        if (nx != 4u || ny != 3u) ++bad;
        ss_jittered_grid(2147483647u, &nx, &ny); /* a prime */
        if (nx != 2147483647u || ny != 1u) ++bad;
        ss_jittered_grid(1u << 30, &nx, &ny);
        if (nx != 32768u || ny != 32768u) ++bad;
    }
    CHECK(bad == 0, "ss_jittered_grid: most square nx >= ny, primes n x 1 (%u bad)", bad);
    /* Kensler's permutation: a bijection of [0, l) */
    bad = 0;
    for (l = 1; l < 1100u; l += (l < 300u ? 1u : 97u)) {
        unsigned char seen[1100];
        uint32_t s;
        for (s = 0; s < 3u; ++s) {
            ss__perm q;
            ss__perm_init(&q, l, ss_hash(l * 3u + s));
            memset(seen, 0, sizeof seen);
            for (i = 0; i < l; ++i) {
                uint32_t v = ss__permute(&q, i);
                if (v >= l || seen[v]) ++bad;
                else seen[v] = 1;
            }
        }
    }
    {
        static const uint32_t ls[] = {4096u, 4097u, 65537u, 100003u};
        size_t t;
        for (t = 0; t < 4; ++t) {
            unsigned char *seen = (unsigned char *)calloc(ls[t], 1);
            ss__perm q;
            ss__perm_init(&q, ls[t], 0x12345u + (uint32_t)t);
            for (i = 0; i < ls[t]; ++i) {
                uint32_t v = ss__permute(&q, i);
                if (v >= ls[t] || seen[v]) ++bad;
                else seen[v] = 1;
            }
            free(seen);
        }
    }
    CHECK(bad == 0, "Kensler permute is a bijection of [0, l) (%u bad)", bad);
    /* CMJ's multiplicative inverse: s / m for s < 2^31, every m CMJ can use */
    bad = 0;
    for (l = 1; l <= 46340u; l += (l < 2000u ? 1u : 37u)) {
        ss__cmj g;
        uint32_t j;
        ss__cmj_init(&g, 1u, l * l);
        if (g.m != l) ++bad;
        for (j = 0; j < 64u; ++j) {
            uint32_t s = j < 32u ? 0x7fffffffu - j : ss_hash(j + l) >> 1;
            uint32_t q = (uint32_t)(((uint64_t)s * g.inv) >> g.ish);
            if (q != s / g.m) ++bad;
            s = (s / g.m) * g.m; /* multiples and their neighbours */
            if ((uint32_t)(((uint64_t)s * g.inv) >> g.ish) != s / g.m) ++bad;
            if (s && (uint32_t)(((uint64_t)(s - 1u) * g.inv) >> g.ish) != (s - 1u) / g.m) ++bad;
        }
    }
    CHECK(bad == 0, "CMJ's division by m through the inverse is exact (%u bad)", bad);
}

static void check_errors(void)
{
    uint32_t u[16], o[2], nx, ny, i;
    float f[16];
    int k, ok = 1;
    static const ss_kind kinds[4] = {SS_JITTERED, SS_NROOKS, SS_MULTIJITTERED, SS_CMJ};
    for (i = 0; i < 16; ++i) u[i] = GUARD_WORD;
    for (k = 0; k < 4; ++k) {
        CHECK(ss_kind_available(kinds[k]), "%s is available", ss_kind_name(kinds[k]));
        CHECK(ss_generate(kinds[k], 1, 0, f) == SS_ERR_COUNT, "%s n=0", ss_kind_name(kinds[k]));
        CHECK(ss_generate(kinds[k], 1, 4, NULL) == SS_ERR_NULL, "%s NULL", ss_kind_name(kinds[k]));
        CHECK(ss_generate_u32(kinds[k], 1, 0x80000000u, u) == SS_ERR_TOO_LARGE, "%s 2^31",
              ss_kind_name(kinds[k]));
        CHECK(ss_kind_random_access(kinds[k]) == (kinds[k] != SS_MULTIJITTERED),
              "%s random access flag", ss_kind_name(kinds[k]));
    }
    CHECK(ss_sample_u32(SS_MULTIJITTERED, 1, 16, 0, 0, o) == SS_ERR_NO_ACCESS, "mj has no random access");
    CHECK(ss_sample_u32(SS_CMJ, 1, 16, 16, 0, o) == SS_ERR_TOO_LARGE, "cmj i >= n via the core");
    /* jittered and mj grids */
    CHECK(ss_jittered_u32(1, 4, 4, NULL) == SS_ERR_NULL, "jittered_u32 NULL");
    CHECK(ss_jittered_u32(1, 0, 4, u) == SS_ERR_COUNT, "jittered_u32 nx=0");
    CHECK(ss_jittered_u32(1, 4, 0, u) == SS_ERR_COUNT, "jittered_u32 ny=0");
    CHECK(ss_jittered_u32(1, 65536u, 65536u, u) == SS_ERR_TOO_LARGE, "jittered_u32 2^32 wraps to 0");
    CHECK(ss_jittered_u32(1, 65537u, 65537u, u) == SS_ERR_TOO_LARGE, "jittered_u32 overflow");
    CHECK(ss_jittered_u32(1, 65536u, 32768u, u) == SS_ERR_TOO_LARGE, "jittered_u32 2^31 points");
    CHECK(ss_jittered_u32(1, 0xffffffffu, 1u, u) == SS_ERR_TOO_LARGE, "jittered_u32 2^32-1 x 1");
    CHECK(ss_mj_u32(1, 4, 4, NULL) == SS_ERR_NULL, "mj_u32 NULL");
    CHECK(ss_mj_u32(1, 0, 4, u) == SS_ERR_COUNT && ss_mj_u32(1, 4, 0, u) == SS_ERR_COUNT, "mj_u32 0");
    CHECK(ss_mj_u32(1, 65537u, 65537u, u) == SS_ERR_TOO_LARGE, "mj_u32 overflow");
    CHECK(ss_mj_u32(1, 65536u, 65536u, u) == SS_ERR_TOO_LARGE, "mj_u32 2^32 wraps to 0");
    CHECK(ss_jittered_at(1, 4, 4, 0, NULL) == SS_ERR_NULL, "jittered_at NULL");
    CHECK(ss_jittered_at(1, 0, 4, 0, o) == SS_ERR_COUNT, "jittered_at nx=0");
    CHECK(ss_jittered_at(1, 65537u, 65537u, 0, o) == SS_ERR_TOO_LARGE, "jittered_at overflow");
    CHECK(ss_jittered_at(1, 4, 4, 16, o) == SS_ERR_TOO_LARGE, "jittered_at i >= n");
    CHECK(ss_jittered_at(1, 4, 4, 15, o) == SS_OK, "jittered_at last index");
    CHECK(ss_jittered_grid(0, &nx, &ny) == SS_ERR_COUNT, "grid n=0");
    CHECK(ss_jittered_grid(4, NULL, &ny) == SS_ERR_NULL && ss_jittered_grid(4, &nx, NULL) == SS_ERR_NULL,
          "grid NULL");
    CHECK(ss_jittered_grid(0x80000000u, &nx, &ny) == SS_ERR_TOO_LARGE, "grid 2^31");
    /* n-rooks and cmj */
    CHECK(ss_nrooks_u32(1, 4, NULL) == SS_ERR_NULL && ss_cmj_u32(1, 4, NULL) == SS_ERR_NULL, "NULL");
    CHECK(ss_nrooks_u32(1, 0, u) == SS_ERR_COUNT && ss_cmj_u32(1, 0, u) == SS_ERR_COUNT, "n = 0");
    CHECK(ss_nrooks_u32(1, 0x80000000u, u) == SS_ERR_TOO_LARGE &&
              ss_cmj_u32(1, 0xffffffffu, u) == SS_ERR_TOO_LARGE,
          "n >= 2^31");
    CHECK(ss_nrooks_at(1, 4, 0, NULL) == SS_ERR_NULL && ss_cmj_at(1, 4, 0, NULL) == SS_ERR_NULL, "at NULL");
    CHECK(ss_nrooks_at(1, 0, 0, o) == SS_ERR_COUNT && ss_cmj_at(1, 0, 0, o) == SS_ERR_COUNT, "at n = 0");
    CHECK(ss_nrooks_at(1, 4, 4, o) == SS_ERR_TOO_LARGE && ss_cmj_at(1, 4, 4, o) == SS_ERR_TOO_LARGE,
          "at i >= n");
    CHECK(ss_nrooks_at(1, 0x80000000u, 0, o) == SS_ERR_TOO_LARGE &&
              ss_cmj_at(1, 0x80000000u, 0, o) == SS_ERR_TOO_LARGE,
          "at n >= 2^31");
    /* random access at the largest n works and lands in the right strata */
    CHECK(ss_cmj_at(7, 0x7fffffffu, 0x7ffffffeu, o) == SS_OK && ss_nrooks_at(7, 0x7fffffffu, 5, o) == SS_OK,
          "random access at n = 2^31 - 1");
    for (i = 0; i < 16; ++i)
        if (u[i] != GUARD_WORD) ok = 0;
    CHECK(ok, "failing calls write nothing");
}

/* CMJ at the largest n: random access only (the set would need 16 GiB); the points of the
   first band and of rows picked at random are in their strata, exactly, in u32. */
static void check_cmj_huge(void)
{
    uint32_t n = 0x7fffffffu, m = 46340u, n2 = (n + m - 1u) / m, i, bad = 0;
    uint64_t M = (uint64_t)m * n2;
    unsigned char seen[46340];
    memset(seen, 0, sizeof seen);
    /* the points whose row s lies in band 0 are those with P0(i) < m: find them through the
       stratum of y instead; check row and column bounds for a sample of i */
    for (i = 0; i < 20000u; ++i) {
        uint32_t idx = ss_hash(i) >> 1, o[2] = {0, 0};
        ss__cmj g;
        uint32_t s, a, b, c, d;
        ss__cmj_init(&g, 7u, n);
        s = ss__permute(&g.ps, idx);
        b = s / m;
        a = s % m;
        c = ss__permute(&g.pc, a);
        d = ss__permute(&g.pd, b);
        ss_cmj_at(7u, n, idx, o);
        if ((uint32_t)(((uint64_t)o[1] * n) >> 32) != s) ++bad;
        if ((uint64_t)(((uint64_t)o[0] * M) >> 32) != (uint64_t)c * n2 + d) ++bad;
        if ((uint32_t)(((uint64_t)o[0] * m) >> 32) != c) ++bad;
    }
    CHECK(bad == 0, "cmj n=2^31-1: rows, sub-columns and columns exact in u32 (%u bad)", bad);
}

/* Bits pinned: a checksum of every sampler's output, the same on every platform, compiler
   and -O level (the generators use integer arithmetic only). */
#define PIN_A 0xc91a9742u, 0x06a6cb09u, 0x543e6b0bu, 0xfd1a10f2u
#define PIN_B 0x34957f19u, 0x099b0cd0u, 0xa38f78c5u, 0x5c7bb716u
static uint32_t digest(ss_kind kind, uint32_t seed, uint32_t n)
{
    uint32_t *u = (uint32_t *)malloc(sizeof(uint32_t) * 2u * n), h = 2166136261u, i;
    ss_generate_u32(kind, seed, n, u);
    for (i = 0; i < 2u * n; ++i) h = (h ^ u[i]) * 16777619u;
    free(u);
    return h;
}

int main(void)
{
    static const uint32_t ns[] = {1u, 2u, 3u, 4u, 5u, 7u, 8u, 12u, 16u, 97u, 100u, 256u, 1000u,
                                  1009u, 1024u, 4095u, 4096u, 10007u, 65536u, 1u << 20};
    static const ss_kind kinds[4] = {SS_JITTERED, SS_NROOKS, SS_MULTIJITTERED, SS_CMJ};
    size_t t;
    int k;
    uint32_t seed;
    check_helpers();
    check_fcell();
    check_errors();
    for (k = 0; k < 4; ++k)
        for (t = 0; t < sizeof ns / sizeof ns[0]; ++t)
            check_kind(kinds[k], 1u + (uint32_t)t * 77u, ns[t]);
    /* many seeds and sizes */
    for (seed = 0; seed < 40u; ++seed)
        for (k = 0; k < 4; ++k) check_kind(kinds[k], ss_hash(seed), 1u + ss_hash(seed * 4u + (uint32_t)k) % 3000u);
    /* explicit grids, including the degenerate ones */
    {
        static const uint32_t g[][2] = {{1, 1}, {1, 7}, {7, 1}, {3, 5}, {5, 3}, {1000, 3}, {3, 1000},
                                        {64, 64}, {1, 4096}, {4096, 1}, {33, 31},
                                        {1, 65536}, {255, 257}, {256, 3}, {257, 2}, {513, 9}};
        for (t = 0; t < sizeof g / sizeof g[0]; ++t) {
            check_explicit_grid(0, 3u + (uint32_t)t, g[t][0], g[t][1]);
            check_explicit_grid(1, 3u + (uint32_t)t, g[t][0], g[t][1]);
        }
    }
    check_cmj_huge();
    /* CMJ and the others without scratch memory: the same bits */
    {
        static const uint32_t nn[] = {1u, 12u, 1000u, 4096u, 30011u};
        for (t = 0; t < sizeof nn / sizeof nn[0]; ++t)
            for (k = 0; k < 4; ++k) {
                uint32_t a = digest(kinds[k], 99u, nn[t]), b;
                fail_alloc = 1;
                b = digest(kinds[k], 99u, nn[t]);
                fail_alloc = 0;
                CHECK(a == b, "%s n=%u: same bits when STRATSAMP_MALLOC fails", ss_kind_name(kinds[k]), nn[t]);
            }
    }
    /* no two samplers (nor independent random) share draws under one seed: their n = 1
       points, pure jitter, all differ */
    {
        uint32_t bad = 0;
        for (seed = 0; seed < 200u; ++seed) {
            uint32_t pt[5][2];
            int a, b;
            ss_generate_u32(SS_RANDOM, seed, 1, pt[4]);
            for (k = 0; k < 4; ++k) ss_generate_u32(kinds[k], seed, 1, pt[k]);
            for (a = 0; a < 5; ++a)
                for (b = a + 1; b < 5; ++b)
                    if (pt[a][0] == pt[b][0] || pt[a][1] == pt[b][1]) ++bad;
        }
        CHECK(bad == 0, "samplers draw from their own streams (%u shared)", bad);
    }
    /* pinned bits: a different compiler, -O level, -ffast-math or platform must agree */
    {
        static const uint32_t pin[2][4] = {{PIN_A}, {PIN_B}};
        for (k = 0; k < 4; ++k) {
            uint32_t a = digest(kinds[k], 12345u, 1000u), b = digest(kinds[k], 7u, 65537u);
            CHECK(a == pin[0][k], "%s n=1000 seed 12345 digest 0x%08x pinned", ss_kind_name(kinds[k]), a);
            CHECK(b == pin[1][k], "%s n=65537 seed 7 digest 0x%08x pinned", ss_kind_name(kinds[k]), b);
        }
    }
    return check_done("stratified");
}
