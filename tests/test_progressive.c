/* Progressive family: PJ, PMJ, PMJ02, PMJ02BN. Exact properties: strata of every prefix, nets, the
   parent/subquadrant rules, random access against the batch and against an independent
   transcription of the PJ specification, prefix consistency, float/double edges, pinned bits,
   error codes, the scratch API and the allocator. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A counting allocator that can be told to fail. */
static long t_allocs, t_frees;
static int t_fail_alloc;
static void *t_malloc(size_t n)
{
    if (t_fail_alloc) return NULL;
    ++t_allocs;
    return malloc(n);
}
static void t_free(void *p)
{
    ++t_frees;
    free(p);
}
#define STRATSAMP_MALLOC(sz) t_malloc(sz)
#define STRATSAMP_FREE(p) t_free(p)
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"

/* pmj02bn's renderer pattern (the sampler's make) with its scratch allocated here */
static int bc_pattern(uint32_t seed, uint32_t n, void *xy)
{
    void *scratch = malloc(ss__bestcand_scratch_size(n));
    int r = scratch ? ss__smp_make_pmj02bn(seed, n, xy, scratch) : SS_ERR_NOMEM;
    free(scratch);
    return r;
}

static uint32_t *t_words(size_t n)
{
    uint32_t *p = (uint32_t *)malloc(8u * n + 16u);
    if (!p) {
        printf("out of memory in the test\n");
        exit(1);
    }
    return p;
}

static uint32_t t_fnv(const uint32_t *w, size_t m)
{
    uint32_t h = 2166136261u;
    size_t i;
    for (i = 0; i < m; ++i) {
        h ^= w[i];
        h *= 16777619u;
    }
    return h;
}

/* Count of cells of the 2^a x 2^b grid hit more than once by points 0 .. 2^(a+b)-1 (so 0
   means one point per cell). Coordinates are taken from xy (u32) by their top bits. */
static unsigned char *t_hit;
static uint32_t t_grid_dups(const uint32_t *xy, uint32_t count, uint32_t a, uint32_t b)
{
    uint32_t i, dups = 0, cells = 1u << (a + b);
    memset(t_hit, 0, cells);
    for (i = 0; i < count; ++i) {
        uint32_t cx = a ? xy[2u * i] >> (32u - a) : 0u, cy = b ? xy[2u * i + 1u] >> (32u - b) : 0u;
        uint32_t c = (cx << b) | cy;
        if (t_hit[c]++) ++dups;
    }
    return dups;
}

/* The same from float output: the cell of f at resolution 2^a is floor(f * 2^a), exact. */
static uint32_t t_grid_dups_f(const float *xy, uint32_t count, uint32_t a, uint32_t b)
{
    uint32_t i, dups = 0, cells = 1u << (a + b);
    memset(t_hit, 0, cells);
    for (i = 0; i < count; ++i) {
        uint32_t cx = (uint32_t)(xy[2u * i] * (float)(1u << a));
        uint32_t cy = (uint32_t)(xy[2u * i + 1u] * (float)(1u << b));
        uint32_t c = (cx << b) | cy;
        if (c >= cells || t_hit[c]++) ++dups;
    }
    return dups;
}

/* PJ, transcribed independently (recursively) from the specification in the section comment. */
static void spec_pj(uint32_t S, uint32_t i, uint32_t out[2])
{
    uint32_t kx = ss_key(S, 0), ky = ss_key(S, 1), kc = ss_key(S, 2);
    uint32_t k = 0, N, b, s, p[2], hx, hy, hx2, hy2, M;
    if (i == 0) {
        out[0] = ss_rand(kx, 0);
        out[1] = ss_rand(ky, 0);
        return;
    }
    while (k < 15u && ((uint64_t)1 << (2u * (k + 1u))) <= i) ++k;
    N = 1u << (2u * k);
    b = i / N;
    s = i % N;
    spec_pj(S, s, p);
    hx = (p[0] >> (31u - k)) & 1u;
    hy = (p[1] >> (31u - k)) & 1u;
    if (b == 1u) {
        hx2 = 1u - hx;
        hy2 = 1u - hy;
    } else {
        uint32_t c = ss_rand(kc, N + s) >> 31;
        if (b == 2u) {
            hx2 = c ? 1u - hx : hx;
            hy2 = c ? hy : 1u - hy;
        } else {
            hx2 = c ? hx : 1u - hx;
            hy2 = c ? 1u - hy : hy;
        }
    }
    M = k ? ~0u << (32u - k) : 0u;
    out[0] = (p[0] & M) | (hx2 << (31u - k)) | (ss_rand(kx, i) >> (k + 1u));
    out[1] = (p[1] & M) | (hy2 << (31u - k)) | (ss_rand(ky, i) >> (k + 1u));
}

/* PJ's structure of point i against its parent s = i mod 4^k: the top k bits kept, the
   subquadrant (bit 31-k) moved as the rule says (b = 1 both flipped, b = 2 exactly one,
   b = 3 the fourth one, opposite to point 2*4^k + s's). Returns 1 if it holds. */
static int t_pj_rule(const uint32_t *xy, uint32_t i)
{
    uint32_t k = 0, N, b, s, keep, bit, fx, fy;
    while (k < 15u && ((uint64_t)1 << (2u * (k + 1u))) <= i) ++k;
    N = 1u << (2u * k);
    b = i / N;
    s = i % N;
    bit = 1u << (31u - k);
    keep = k ? ~0u << (32u - k) : 0u;
    if (((xy[2u * i] ^ xy[2u * s]) & keep) || ((xy[2u * i + 1u] ^ xy[2u * s + 1u]) & keep))
        return 0;
    fx = (xy[2u * i] ^ xy[2u * s]) & bit;
    fy = (xy[2u * i + 1u] ^ xy[2u * s + 1u]) & bit;
    if (b == 1u) return fx && fy;
    if (b == 2u) return (fx != 0) != (fy != 0);
    /* b = 3: the fourth subquadrant: differs from s and from 2N+s and from N+s */
    {
        uint32_t q = 2u * N + s;
        uint32_t gx = (xy[2u * i] ^ xy[2u * q]) & bit;
        uint32_t gy = (xy[2u * i + 1u] ^ xy[2u * q + 1u]) & bit;
        return ((fx != 0) != (fy != 0)) && gx && gy;
    }
}

/* GF(2) helpers for the PMJ02 matrices: column c of a 32 x 32 matrix as a bitmask of rows. */
static int t_stir[34][34];
static void t_stirling(void)
{
    int r, c;
    memset(t_stir, 0, sizeof t_stir);
    for (c = 0; c < 34; ++c)
        for (r = 0; r <= c; ++r) {
            if (r == 0 && c == 0) t_stir[r][c] = 1;
            else if (r == 0) t_stir[r][c] = ((c - 1) * t_stir[0][c - 1]) & 1;
            else t_stir[r][c] = (t_stir[r - 1][c - 1] + (c - 1) * t_stir[r][c - 1]) & 1;
        }
}
/* row r of generator matrix d as a bitmask over index digits c */
static uint32_t t_row(int d, int r)
{
    uint32_t m = 0;
    int c;
    for (c = 0; c < 32; ++c)
        if (t_stir[r + d][c + d]) m |= 1u << c;
    return m;
}
static int t_rank(uint32_t *v, int count)
{
    int rank = 0, bitpos, i;
    for (bitpos = 31; bitpos >= 0; --bitpos) {
        int piv = -1;
        for (i = rank; i < count; ++i)
            if ((v[i] >> bitpos) & 1u) { piv = i; break; }
        if (piv < 0) continue;
        { uint32_t t = v[piv]; v[piv] = v[rank]; v[rank] = t; }
        for (i = 0; i < count; ++i)
            if (i != rank && ((v[i] >> bitpos) & 1u)) v[i] ^= v[rank];
        ++rank;
    }
    return rank;
}

static void test_pins(void)
{
    uint32_t o[2], b[24], h;
    static const uint32_t pj1[8] = {0xe22a1c96u, 0x88b2f587u, 0x247a3745u, 0x3b44df45u,
                                    0x4a9905bdu, 0x92b278ffu, 0xfa2cf1a7u, 0x39b5a89du};
    static const uint32_t pmj1[8] = {0xb764d74fu, 0xa2701b11u, 0x6f51c079u, 0x04df814au,
                                     0xfee2b51fu, 0x580136e9u, 0x34011a87u, 0xc69f99c8u};
    static const uint32_t pmj021[8] = {0xe22a1c96u, 0x88b2f587u, 0x247a3745u, 0x3b44df45u,
                                       0xa54c82deu, 0x49593c7fu, 0x7d1678d3u, 0xdcdad44eu};
    uint32_t i, *w = t_words(10000);
    for (i = 0; i < 4u; ++i) {
        ss_pj_at(1, i, o);
        CHECK(o[0] == pj1[2u * i] && o[1] == pj1[2u * i + 1u],
              "PJ seed 1 point %u pinned (got 0x%08x 0x%08x)", i, o[0], o[1]);
        ss_pmj02_at(1, i, o);
        CHECK(o[0] == pmj021[2u * i] && o[1] == pmj021[2u * i + 1u],
              "PMJ02 seed 1 point %u pinned (got 0x%08x 0x%08x)", i, o[0], o[1]);
    }
    CHECK(ss_pmj_u32(1, 12, b) == 12 && memcmp(b + 16, pmj1, sizeof pmj1) == 0 &&
              memcmp(b, pmj021, sizeof pmj021) == 0,
          "PMJ seed 1 points 8..11 pinned (points 0..3 happen to be PMJ02's)");
    ss_pj_at(1, 0xffffffffu, o);
    CHECK(o[0] == 0x8d4b43bbu && o[1] == 0x1d1d2fedu, "PJ seed 1 point 2^32-1 pinned");
    ss_pmj02_at(1, 0xffffffffu, o);
    CHECK(o[0] == 0x09a36886u && o[1] == 0xe0e11940u, "PMJ02 seed 1 point 2^32-1 pinned");
    /* whole-run checksums: the same at every -O level, compiler and platform */
    ss_pj_u32(7, 10000, w);
    h = t_fnv(w, 20000);
    CHECK(h == 0xde55c0d8u, "PJ seed 7 n 10000 checksum (got 0x%08x)", h);
    ss_pmj_u32(7, 10000, w);
    h = t_fnv(w, 20000);
    CHECK(h == 0x439490a5u, "PMJ seed 7 n 10000 checksum (got 0x%08x)", h);
    ss_pmj02_u32(7, 10000, w);
    h = t_fnv(w, 20000);
    CHECK(h == 0x5c3c90a5u, "PMJ02 seed 7 n 10000 checksum (got 0x%08x)", h);
    free(w);
}

static void test_pj(void)
{
    const uint32_t n = 1u << 18; /* 4^9 */
    uint32_t *w = t_words(n), seed, i, k, o[2], bad;
    for (seed = 0; seed < 6u; ++seed) {
        uint32_t s = seed * 0x9e3779b9u + 1u;
        CHECK(ss_pj_u32(s, n, w) == (int)n, "PJ returns n");
        for (k = 0; k <= 9u; ++k) {
            CHECK(t_grid_dups(w, 1u << (2u * k), k, k) == 0,
                  "PJ seed %u: the first 4^%u points, one per cell of the 2^%u grid", s, k, k);
            if (k < 9u) {
                CHECK(t_grid_dups(w, 2u << (2u * k), k + 1u, k) == 0 &&
                          t_grid_dups(w, 2u << (2u * k), k, k + 1u) == 0,
                      "PJ seed %u: the first 2*4^%u points, one per 2^(k+1) x 2^k cell", s, k);
            }
        }
        for (bad = 0, i = 1; i < n; ++i) bad += !t_pj_rule(w, i);
        CHECK(bad == 0, "PJ seed %u: every point keeps its parent's cell and takes the rule's "
                        "subquadrant (%u bad)", s, bad);
        if (seed < 2u) {
            for (bad = 0, i = 0; i < (1u << 16); ++i) {
                ss_pj_at(s, i, o);
                if (o[0] != w[2u * i] || o[1] != w[2u * i + 1u]) ++bad;
            }
            CHECK(bad == 0, "PJ seed %u: ss_pj_at equals the batch for all i < 2^16", s);
        }
        for (bad = 0, i = 0; i < 4096u; ++i) {
            uint32_t j = (i < 2048u) ? ss_hash(i * 7u + s) % n : i * 61u;
            uint32_t r[2];
            spec_pj(s, j, r);
            if (r[0] != w[2u * j] || r[1] != w[2u * j + 1u]) ++bad;
        }
        CHECK(bad == 0, "PJ seed %u: the batch equals the transcribed specification", s);
    }
    /* random access far out, against the specification; and its structure there */
    for (bad = 0, i = 0; i < 20000u; ++i) {
        uint32_t j = (i < 10000u) ? 0xffffffffu - i : ss_hash(i), r[2], p[2], sd = i % 5u;
        uint32_t k2 = 15u, s2;
        ss_pj_at(sd, j, o);
        spec_pj(sd, j, r);
        if (o[0] != r[0] || o[1] != r[1]) ++bad;
        if (ss_to_float(o[0]) >= 1.0f || ss_to_double(o[1]) >= 1.0) ++bad;
        while (k2 > 0u && ((uint64_t)1 << (2u * k2)) > j) --k2;
        s2 = j & ((1u << (2u * k2)) - 1u);
        ss_pj_at(sd, s2, p);
        if (k2 && ((o[0] ^ p[0]) >> (32u - k2) || (o[1] ^ p[1]) >> (32u - k2))) ++bad;
    }
    CHECK(bad == 0,
          "ss_pj_at up to 2^32-1 equals the specification, in [0,1), in its parent's cell");
    {
        uint32_t r[2];
        CHECK(ss_pj_at(3, 5, NULL) == SS_ERR_NULL && ss_pj_at(3, 5, r) == SS_OK, "ss_pj_at codes");
    }
    free(w);
}

static void test_pmj(void)
{
    const uint32_t n = 1u << 18;
    uint32_t *w = t_words(n), *w2 = t_words(n), seed, i, j, k, bad;
    for (seed = 0; seed < 5u; ++seed) {
        uint32_t s = seed * 0x68e31da4u + 3u;
        uint32_t m = (seed == 4u) ? n : (1u << 16);
        CHECK(ss_pmj_u32(s, m, w) == (int)m, "PMJ returns n");
        for (j = 0; (1u << j) <= m; ++j)
            CHECK(t_grid_dups(w, 1u << j, j, 0) == 0 && t_grid_dups(w, 1u << j, 0, j) == 0,
                  "PMJ seed %u: the first 2^%u points, one per 1/2^%u column and row", s, j, j);
        for (k = 0; (1u << (2u * k)) <= m; ++k) {
            CHECK(t_grid_dups(w, 1u << (2u * k), k, k) == 0,
                  "PMJ seed %u: the first 4^%u points, one per cell of the 2^%u grid", s, k, k);
            if ((2u << (2u * k)) <= m)
                CHECK(t_grid_dups(w, 2u << (2u * k), k + 1u, k) == 0 &&
                          t_grid_dups(w, 2u << (2u * k), k, k + 1u) == 0,
                      "PMJ seed %u: the first 2*4^%u points, one per 2^(k+1) x 2^k cell", s, k);
        }
        for (bad = 0, i = 1; i < m; ++i) bad += !t_pj_rule(w, i);
        CHECK(bad == 0, "PMJ seed %u: PJ's parent/subquadrant rule holds (%u bad)", s, bad);
    }
    /* one choice bit per level: all points 2*4^k + s flip the same axis, c_k = draw k of dim 2 */
    ss_pmj_u32(11, 1u << 16, w);
    for (bad = 0, i = 2; i < (1u << 16); ++i) {
        uint32_t s2, bit, fx, ck;
        k = 0;
        while (((uint64_t)1 << (2u * (k + 1u))) <= i) ++k;
        if ((i >> (2u * k)) != 2u) continue;
        s2 = i & ((1u << (2u * k)) - 1u);
        bit = 1u << (31u - k);
        fx = (w[2u * i] ^ w[2u * s2]) & bit;
        ck = ss_rand(ss_key(11, 2), k) >> 31;
        if ((fx != 0) != (ck != 0)) ++bad;
    }
    CHECK(bad == 0, "PMJ: the points 2*4^k + s of a level all flip the axis chosen by c_k");
    /* which balances the prefixes of 3*4^k points: 3*2^(k-1) per column and row of 2^-(k+1) */
    for (seed = 0; seed < 4u; ++seed) {
        uint32_t cnt[1024], ax;
        ss_pmj_u32(seed + 40u, 3u << 16, w);
        for (bad = 0, k = 1; k <= 8u; ++k)
            for (ax = 0; ax < 2u; ++ax) {
                memset(cnt, 0, sizeof cnt);
                for (i = 0; i < (3u << (2u * k)); ++i) ++cnt[w[2u * i + ax] >> (31u - k)];
                for (i = 0; i < (2u << k); ++i) bad += (cnt[i] != (3u << (k - 1u)));
            }
        CHECK(bad == 0, "PMJ seed %u: prefixes of 3*4^k points have 3*2^(k-1) points in each "
                        "column and row of width 2^-(k+1)", seed + 40u);
    }
    /* odd sizes, tiny sizes: the strata of every complete power-of-two prefix */
    {
        static const uint32_t sizes[] = {1, 2, 3, 5, 6, 7, 9, 17, 31, 33, 100, 127, 129, 1000,
                                         2047, 2049, 3000, 4095, 4097, 12345};
        uint32_t q;
        for (q = 0; q < sizeof sizes / sizeof sizes[0]; ++q) {
            uint32_t m = sizes[q];
            CHECK(ss_pmj_u32(5, m, w) == (int)m, "PMJ n = %u returns n", m);
            CHECK(ss_pmj_u32(5, 16384, w2) == 16384 && memcmp(w, w2, 8u * m) == 0,
                  "PMJ n = %u is the prefix of n = 16384", m);
            for (bad = 0, j = 0; (1u << j) <= m; ++j)
                bad += t_grid_dups(w, 1u << j, j, 0) + t_grid_dups(w, 1u << j, 0, j);
            CHECK(bad == 0, "PMJ n = %u: rows and columns of its power-of-two prefixes", m);
        }
    }
    /* the caller's scratch: any alignment, same bits; too small, NULL */
    {
        uint32_t m = 5000;
        size_t need = ss_pmj_scratch_size(m);
        unsigned char *sc = (unsigned char *)malloc(need + 8u);
        CHECK(need > 0 && need < 3u * (size_t)m + (1u << 19) + 64u, "scratch size %lu is O(n)",
              (unsigned long)need);
        CHECK(ss_pmj_scratch_size(0) == 0 && ss_pmj_scratch_size(0x80000000u) == 0 &&
                  ss_pmj_scratch_size(1) > 0,
              "scratch size of bad counts is 0");
        ss_pmj_u32(9, m, w);
        for (i = 0; i < 4u; ++i) {
            memset(w2, 0, 8u * m);
            memset(sc, 0xa5, need + 8u);
            CHECK(ss_pmj_u32_scratch(9, m, w2, sc + i, need) == (int)m &&
                      memcmp(w, w2, 8u * m) == 0,
                  "PMJ with the caller's scratch at offset %u gives the same points", i);
        }
        CHECK(ss_pmj_u32_scratch(9, m, w2, sc, need - 1u) == SS_ERR_ARG,
              "scratch too small -> ARG");
        CHECK(ss_pmj_u32_scratch(9, m, w2, NULL, need) == SS_ERR_NULL, "NULL scratch -> NULL");
        CHECK(ss_pmj_u32_scratch(9, m, NULL, sc, need) == SS_ERR_NULL, "NULL xy -> NULL");
        CHECK(ss_pmj_u32_scratch(9, 0, w2, sc, need) == SS_ERR_COUNT, "n = 0 -> COUNT");
        CHECK(ss_pmj_u32_scratch(9, 0x80000000u, w2, sc, need) == SS_ERR_TOO_LARGE,
              "n = 2^31 -> TOO_LARGE");
        free(sc);
    }
    /* the allocator: paired, and its failure reported */
    {
        long a0 = t_allocs, f0 = t_frees;
        CHECK(ss_pmj_u32(2, 3000, w) == 3000 && t_allocs - a0 == 1 && t_frees - f0 == 1,
              "PMJ allocates once and frees what it allocated");
        t_fail_alloc = 1;
        CHECK(ss_pmj_u32(2, 3000, w) == SS_ERR_NOMEM, "a failing allocator -> SS_ERR_NOMEM");
        CHECK(ss_generate_u32(SS_PMJ, 2, 3000, w) == SS_ERR_NOMEM, "ss_generate passes NOMEM on");
        t_fail_alloc = 0;
    }
    free(w);
    free(w2);
}

static void test_pmj02(void)
{
    const uint32_t big = 1u << 20;
    uint32_t *w = t_words(big), seed, i, m, a, bad, o[2];
    /* the tables are the columns of the inverse Stirling matrices without their diagonal */
    t_stirling();
    for (bad = 0, a = 0; a < 2u; ++a) {
        int c;
        for (c = 0; c < 32; ++c) {
            /* solve C x = e_c by back-substitution: x is column c of C^-1 */
            uint32_t x = 0;
            int r;
            for (r = 31; r >= 0; --r) {
                uint32_t row = t_row((int)a, r), par = 0, y = (r == c), t = row & x;
                while (t) { par ^= 1u; t &= t - 1u; }
                if ((y ^ par) & 1u) x |= 1u << r;
            }
            if ((x & ~(1u << c)) != ss__pmj02_xor[a][c]) ++bad;
        }
    }
    CHECK(bad == 0, "PMJ02 xor tables = columns of the inverse generator matrices (%u bad)", bad);
    for (bad = 0, a = 0; a < 2u; ++a) { /* the digital form's columns: the matrices' own */
        int c, r;
        for (c = 0; c < 32; ++c) {
            uint32_t col = 0;
            for (r = 0; r < 32; ++r) col |= ((t_row((int)a, r) >> c) & 1u) << r;
            if (ss__pmj02_digital((uint32_t)1 << c, a) != col) ++bad;
        }
    }
    CHECK(bad == 0, "PMJ02's digital form takes the generator matrices' columns (%u bad)", bad);
    /* (0,2)-sequence: for every m <= 32 and a + b = m, the first a rows of C_x's and the first
       b rows of C_y's m x m blocks are independent */
    for (bad = 0, m = 1; m <= 32u; ++m)
        for (a = 0; a <= m; ++a) {
            uint32_t v[32], r, mask = (m == 32u) ? ~0u : (1u << m) - 1u;
            for (r = 0; r < a; ++r) v[r] = t_row(0, (int)r) & mask;
            for (r = 0; r < m - a; ++r) v[a + r] = t_row(1, (int)r) & mask;
            if (t_rank(v, (int)m) != (int)m) ++bad;
        }
    CHECK(bad == 0, "the PMJ02 matrices generate a (0,2)-sequence (all 32 levels)");
    /* ... and keep PJ's subquadrant moves: column 2k of both matrices has rows < k zero and row
       k one (point 4^k + s diagonally opposite to s); column 2k+1 rows < k zero (2*4^k + s in
       s's cell), its row k flips exactly one of x, y */
    for (bad = 0, m = 0; m < 16u; ++m) {
        uint32_t d, flips = 0;
        for (d = 0; d < 2u; ++d) {
            uint32_t r;
            for (r = 0; r < m; ++r)
                if (t_stir[r + d][2u * m + d] || t_stir[r + d][2u * m + 1u + d]) ++bad;
            if (!t_stir[m + d][2u * m + d]) ++bad;
            flips += (uint32_t)t_stir[m + d][2u * m + 1u + d];
        }
        if (flips != 1u) ++bad;
    }
    CHECK(bad == 0, "the PMJ02 matrices keep PJ's subquadrant structure (k < 16)");
    /* nets of every power-of-two prefix, exhaustively */
    for (seed = 0; seed < 24u; ++seed) {
        uint32_t s = seed * 0x2545f491u + 5u, top = (seed == 0u) ? 20u : 16u;
        CHECK(ss_pmj02_u32(s, 1u << top, w) == (int)(1u << top), "PMJ02 returns n");
        for (bad = 0, m = 0; m <= top; ++m)
            for (a = 0; a <= m; ++a) bad += t_grid_dups(w, 1u << m, a, m - a);
        CHECK(bad == 0, "PMJ02 seed %u: every prefix 2^m (m <= %u) has one point per elementary "
                        "interval of every shape (%u duplicates)", s, top, bad);
        if (seed < 3u) {
            for (bad = 0, i = 1; i < (1u << 16); ++i) {
                uint32_t k = 0, s2;
                while (((uint64_t)1 << (2u * (k + 1u))) <= i) ++k;
                s2 = i & ((1u << (2u * k)) - 1u);
                bad += !t_pj_rule(w, i);
                /* c = 0: point 2*4^k + s keeps the parent's x half and flips y's */
                if ((i >> (2u * k)) == 2u && ((w[2u * i] ^ w[2u * s2]) >> (31u - k)) != 0u) ++bad;
            }
            CHECK(bad == 0, "PMJ02 seed %u: PJ's parent/subquadrant rule holds, with c = 0", s);
            {
                uint32_t cnt[256], ax, k;
                for (bad = 0, k = 1; k <= 7u; ++k)
                    for (ax = 0; ax < 2u; ++ax) {
                        memset(cnt, 0, sizeof cnt);
                        for (i = 0; i < (3u << (2u * k)); ++i) ++cnt[w[2u * i + ax] >> (31u - k)];
                        for (i = 0; i < (2u << k); ++i) bad += (cnt[i] != (3u << (k - 1u)));
                    }
                CHECK(bad == 0, "PMJ02 seed %u: prefixes of 3*4^k points are balanced as PMJ's", s);
            }
            for (bad = 0, m = 1; m <= 12u; ++m) {
                uint32_t blk;
                for (blk = 1; blk < (1u << (16u - m)); ++blk)
                    for (a = 0; a <= m; ++a)
                        bad += t_grid_dups(w + 2u * ((size_t)blk << m), 1u << m, a, m - a);
            }
            CHECK(bad == 0, "PMJ02 seed %u: every aligned block of 2^m points (m <= 12) of the "
                            "first 2^16 is a (0,m,2)-net", s);
            for (bad = 0, i = 0; i < (1u << 16); ++i) {
                ss_pmj02_at(s, i, o);
                if (o[0] != w[2u * i] || o[1] != w[2u * i + 1u]) ++bad;
            }
            CHECK(bad == 0, "PMJ02 seed %u: ss_pmj02_at equals the batch for all i < 2^16", s);
        }
    }
    /* far out: every aligned block of 2^m indices of a (0,2)-sequence is a (0,m,2)-net, so the
       last 2^12 points before 2^32 (and a block at 2^31 + 2^30) must be nets too */
    {
        static const uint32_t starts[] = {0xfffff000u, 0xc0000000u, 0x80001000u, 0x12345000u};
        uint32_t q;
        for (q = 0; q < 4u; ++q) {
            for (i = 0; i < 4096u; ++i) {
                ss_pmj02_at(q + 1u, starts[q] + i, o);
                w[2u * i] = o[0];
                w[2u * i + 1u] = o[1];
            }
            for (bad = 0, a = 0; a <= 12u; ++a) bad += t_grid_dups(w, 4096u, a, 12u - a);
            CHECK(bad == 0, "PMJ02 points 0x%08x + [0, 4096) form a (0,12,2)-net", starts[q]);
        }
    }
    CHECK(ss_pmj02_at(3, 5, NULL) == SS_ERR_NULL && ss_pmj02_at(3, 5, o) == SS_OK,
          "ss_pmj02_at codes");
    free(w);
}

/* Shared: prefix consistency, float/double, determinism, seeds, dispatch, errors. */

/* PMJ02BN's renderer patterns (ss_sampler's): the best-candidate variation. Nets of every
   prefix, PMJ02's parents, prefixes, the AVX2 pick against the portable loops, and that the
   candidates move the points (least rho of 16 points over 8 seeds above PMJ02's). */
static void test_pmj02bn_patterns(void)
{
    const uint32_t top = 14;
    uint32_t *w = t_words(1u << top), *w2 = t_words(1u << top), seed, m, a, i, bad;
    void *scr = malloc(ss__bestcand_scratch_size(1u << top));
    double bn = 9, pm = 9;
    for (bad = 0, seed = 0; seed < 3u; ++seed) {
        CHECK(bc_pattern(seed * 977u + 5u, 1u << top, w) == (int)(1u << top), "best candidate returns n");
        for (m = 0; m <= top; ++m)
            for (a = 0; a <= m; ++a) bad += t_grid_dups(w, 1u << m, a, m - a);
        for (i = 1; i < (1u << top); ++i) bad += !t_pj_rule(w, i);
    }
    CHECK(bad == 0, "PMJ02BN renderer patterns: every prefix 2^m (m <= %u) a (0,m,2)-net, PJ's rule (%u bad)", top, bad);
    bc_pattern(77u, 5000u, w2);
    for (bad = 0, m = 1; m < 5000u; m = m * 3u + 1u)
        if (bc_pattern(77u, m, w) != (int)m || memcmp(w, w2, 8u * m) != 0) ++bad;
    CHECK(bad == 0, "PMJ02BN renderer patterns: every n is the prefix of n = 5000 (%u differ)", bad);
    if (ss__avx2() && scr) {
        for (bad = 0, seed = 0; seed < 4u; ++seed) {
            uint32_t nn = seed == 0u ? 1u << top : 777u * seed + 5u;
            ss__bestcand_run(seed + 60u, nn, w, scr, 0);
            ss__bestcand_run(seed + 60u, nn, w2, scr, 1);
            if (memcmp(w, w2, 8u * nn) != 0) ++bad;
        }
        CHECK(bad == 0, "PMJ02BN renderer patterns: AVX2 and portable loops give the same bits (%u differ)", bad);
    }
    for (seed = 0; seed < 8u; ++seed) {
        uint64_t d2;
        double r;
        bc_pattern(101u + seed, 16, w);
        ss_min_distance_u32(w, 16, &d2);
        r = ss_rho(sqrt((double)d2) / 4294967296.0, 16);
        if (r < bn) bn = r;
        ss_pmj02_u32(101u + seed, 16, w);
        ss_min_distance_u32(w, 16, &d2);
        r = ss_rho(sqrt((double)d2) / 4294967296.0, 16);
        if (r < pm) pm = r;
    }
    CHECK(bn > 1.5 * pm, "PMJ02BN renderer patterns: least rho of 16 points %.3f (PMJ02 %.3f)", bn, pm);
    free(scr);
    free(w);
    free(w2);
}

/* PMJ02BN: PMJ02's structure (the forced bits from the parents), nets, prefixes, the scratch
   API and the allocator, pinned bits, and the blue noise the tree brings. */
static void test_pmj02bn(void)
{
    const uint32_t big = 1u << 18;
    uint32_t *w = t_words(big), *w2 = t_words(big), seed, i, m, a, bad;
    unsigned char *scr;
    size_t need;
    /* PMJ02's structure: point 2^k + i takes the top k + 1 bits of point i ^ t_d[k] (per axis)
       with the last of them flipped */
    ss_pmj02bn_u32(3, 1u << 16, w);
    for (bad = 0, i = 1; i < (1u << 16); ++i) {
        uint32_t k = 0, j, top, bit;
        while ((2u << k) <= i) ++k;
        j = i - (1u << k);
        bit = 1u << (31u - k);
        top = ~0u << (31u - k);
        if (((w[2u * i] ^ w[2u * (j ^ ss__pmj02_xor[0][k])] ^ bit) & top) != 0) ++bad;
        if (((w[2u * i + 1u] ^ w[2u * (j ^ ss__pmj02_xor[1][k]) + 1u] ^ bit) & top) != 0) ++bad;
    }
    CHECK(bad == 0, "PMJ02BN: every point's top bits follow PMJ02's parents (%u bad)", bad);
    /* nets of every power-of-two prefix and of every aligned block, exhaustively */
    for (seed = 0; seed < 12u; ++seed) {
        uint32_t s = seed * 0x9e3779b9u + 1u, top = (seed == 0u) ? 18u : 16u;
        CHECK(ss_pmj02bn_u32(s, 1u << top, w) == (int)(1u << top), "PMJ02BN returns n");
        for (bad = 0, m = 0; m <= top; ++m)
            for (a = 0; a <= m; ++a) bad += t_grid_dups(w, 1u << m, a, m - a);
        CHECK(bad == 0, "PMJ02BN seed %u: every prefix 2^m (m <= %u) has one point per elementary "
                        "interval of every shape (%u duplicates)", s, top, bad);
        if (seed < 2u) {
            for (bad = 0, m = 1; m <= 12u; ++m) {
                uint32_t blk;
                for (blk = 1; blk < (1u << (16u - m)); ++blk)
                    for (a = 0; a <= m; ++a)
                        bad += t_grid_dups(w + 2u * ((size_t)blk << m), 1u << m, a, m - a);
            }
            CHECK(bad == 0, "PMJ02BN seed %u: every aligned block of 2^m points (m <= 12) of the "
                            "first 2^16 is a (0,m,2)-net", s);
            for (bad = 0, i = 1; i < (1u << 16); ++i) bad += !t_pj_rule(w, i);
            CHECK(bad == 0, "PMJ02BN seed %u: PJ's parent/subquadrant rule holds", s);
        }
    }
    /* prefix-consistent at every kind of size */
    {
        static const uint32_t sizes[] = {1, 2, 3, 5, 7, 9, 17, 31, 33, 100, 127, 129, 1000, 2047,
                                         2049, 4097, 12345, 65535, 65537};
        uint32_t q;
        ss_pmj02bn_u32(21, 70000, w2);
        for (bad = 0, q = 0; q < sizeof sizes / sizeof sizes[0]; ++q) {
            m = sizes[q];
            if (ss_pmj02bn_u32(21, m, w) != (int)m || memcmp(w, w2, 8u * m) != 0) ++bad;
        }
        CHECK(bad == 0, "PMJ02BN: every n is the prefix of n = 70000 (%u sizes differ)", bad);
    }
    /* blue noise: over 8 seeds the least relative radius of each prefix of 4^k <= 4096 points
       is at least 0.2 (the tree's repair asks for 0.25, and more of the small prefixes, on
       positions of 16 bits) and twice PMJ02's from 16 points on; the 4-point prefix at least
       PMJ02's (twice would put its points on the square's edges: ss__pmj02bn_repair) */
    {
        double bn[6], pm[6];
        uint32_t pn, k, low = 0, ratio = 0;
        for (k = 0; k < 6u; ++k) bn[k] = pm[k] = 9;
        for (seed = 0; seed < 8u; ++seed) {
            uint64_t d2;
            ss_pmj02bn_u32(101u + seed, 4096, w);
            ss_pmj02_u32(101u + seed, 4096, w2);
            for (pn = 4, k = 0; pn <= 4096u; pn *= 4u, ++k) {
                double r;
                ss_min_distance_u32(w, pn, &d2);
                r = ss_rho(sqrt((double)d2) / 4294967296.0, pn);
                if (r < bn[k]) bn[k] = r;
                ss_min_distance_u32(w2, pn, &d2);
                r = ss_rho(sqrt((double)d2) / 4294967296.0, pn);
                if (r < pm[k]) pm[k] = r;
            }
        }
        for (k = 0; k < 6u; ++k) {
            low += bn[k] < 0.2;
            ratio += bn[k] < (k == 0u ? 1.0 : 2.0) * pm[k];
        }
        CHECK(low == 0 && ratio == 0,
              "PMJ02BN: least rho over 8 seeds of the prefixes 4 .. 4096: %.3f %.3f %.3f %.3f %.3f %.3f "
              "(PMJ02 %.3f %.3f %.3f %.3f %.3f %.3f)", bn[0], bn[1], bn[2], bn[3], bn[4], bn[5], pm[0],
              pm[1], pm[2], pm[3], pm[4], pm[5]);
    }
    /* the AVX2 energies give the portable loops' bits */
    if (ss__avx2()) {
        void *scr2 = malloc(ss_pmj02bn_scratch_size(1u << 16));
        for (bad = 0, seed = 0; scr2 && seed < 4u; ++seed) {
            uint32_t nn = seed == 0u ? 1u << 16 : 777u * seed + 5u;
            ss__pmj02bn_run(seed + 60u, nn, w, scr2, 0);
            ss__pmj02bn_run(seed + 60u, nn, w2, scr2, 1);
            if (memcmp(w, w2, 8u * nn) != 0) ++bad;
        }
        CHECK(scr2 && bad == 0, "PMJ02BN: AVX2 and portable loops give the same bits (%u differ)", bad);
        free(scr2);
    }
    /* pinned bits */
    ss_pmj02bn_u32(1, 4096, w);
    CHECK(t_fnv(w, 8192) == 0x46fbc1c8u, "PMJ02BN pinned bits (%08x)", t_fnv(w, 8192));
    /* the scratch: its size, the caller's buffer at any alignment, too small, no memory */
    need = ss_pmj02bn_scratch_size(5000);
    CHECK(need == SS__PMJ02BN_BYTES + 3u && ss_pmj02bn_scratch_size(1) == need &&
              ss_pmj02bn_scratch_size(0) == 0 && ss_pmj02bn_scratch_size(0x80000000u) == 0 &&
              ss_pmj02bn_scratch_size(0x7fffffffu) == need && need == 102395u,
          "ss_pmj02bn_scratch_size: the same %u bytes for every n", (unsigned)need);
    scr = (unsigned char *)malloc(need + 8u);
    ss_pmj02bn_u32(5, 5000, w);
    for (bad = 0, a = 0; scr && a < 4u; ++a) {
        memset(w2, 0xab, 8u * 5001u);
        if (ss_pmj02bn_u32_scratch(5, 5000, w2, scr + a, need) != 5000 ||
            memcmp(w, w2, 8u * 5000u) != 0 || w2[10000] != 0xababababu)
            ++bad;
    }
    CHECK(scr && bad == 0, "ss_pmj02bn_u32_scratch at 4 alignments: the same bits, nothing past n");
    memset(w2, 0xab, 8u * 16u);
    CHECK(scr && ss_pmj02bn_u32_scratch(5, 5000, w2, scr, need - 1u) == SS_ERR_ARG &&
              w2[0] == 0xababababu,
          "ss_pmj02bn_u32_scratch: too small -> SS_ERR_ARG, nothing written");
    CHECK(ss_pmj02bn_u32_scratch(5, 5000, w2, NULL, need) == SS_ERR_NULL &&
              ss_pmj02bn_u32_scratch(5, 5000, NULL, scr, need) == SS_ERR_NULL &&
              ss_pmj02bn_u32_scratch(5, 0, w2, scr, need) == SS_ERR_COUNT &&
              ss_pmj02bn_u32_scratch(5, 0x80000000u, w2, scr, need) == SS_ERR_TOO_LARGE,
          "ss_pmj02bn_u32_scratch codes");
    free(scr);
    {
        long al = t_allocs, fr = t_frees;
        CHECK(ss_pmj02bn_u32(5, 5000, w2) == 5000 && t_allocs == al + 1 && t_frees == fr + 1,
              "PMJ02BN: one allocation, freed");
        t_fail_alloc = 1;
        memset(w2, 0xab, 16u);
        CHECK(ss_pmj02bn_u32(5, 5000, w2) == SS_ERR_NOMEM &&
                  ss_generate_u32(SS_PMJ02BN, 5, 5000, w2) == SS_ERR_NOMEM && w2[0] == 0xababababu,
              "PMJ02BN: allocation failure -> SS_ERR_NOMEM, nothing written");
        t_fail_alloc = 0;
    }
    CHECK(ss_pmj02bn_u32(1, 0, w) == SS_ERR_COUNT && ss_pmj02bn_u32(1, 4, NULL) == SS_ERR_NULL &&
              ss_pmj02bn_u32(1, 0x80000000u, w) == SS_ERR_TOO_LARGE,
          "ss_pmj02bn_u32 codes");
    CHECK(ss_generate_u32(SS_PMJ02BN, 9, 3000, w) == 3000 && ss_pmj02bn_u32(9, 3000, w2) == 3000 &&
              memcmp(w, w2, 8u * 3000u) == 0,
          "ss_generate(SS_PMJ02BN) is ss_pmj02bn_u32");
    free(w);
    free(w2);
}

static void test_common(void)
{
    static const ss_kind kinds[4] = {SS_PJ, SS_PMJ, SS_PMJ02, SS_PMJ02BN};
    const uint32_t n = 4096;
    uint32_t *a = t_words(n), *b = t_words(n), q, i, bad;
    float *f = (float *)malloc(8u * n);
    double *d = (double *)malloc(16u * n);
    for (q = 0; q < 4u; ++q) {
        ss_kind kd = kinds[q];
        const char *nm = ss_kind_name(kd);
        CHECK(ss_kind_available(kd), "%s is compiled in", nm);
        CHECK(ss_generate_u32(kd, 77, n, a) == (int)n, "%s returns n", nm);
        CHECK(ss_generate_u32(kd, 77, 1000, b) == 1000 && memcmp(a, b, 8u * 1000u) == 0,
              "%s: n = 1000 is the prefix of n = 4096", nm);
        CHECK(ss_generate_u32(kd, 77, 1, b) == 1 && memcmp(a, b, 8u) == 0,
              "%s: n = 1 is the prefix", nm);
        CHECK(ss_generate_u32(kd, 77, 4095, b) == 4095 && memcmp(a, b, 8u * 4095u) == 0,
              "%s: n = 4095 is the prefix", nm);
        CHECK(ss_generate_u32(kd, 77, n, b) == (int)n && memcmp(a, b, 8u * n) == 0,
              "%s: the same seed gives the same bits", nm);
        ss_generate_u32(kd, 78, n, b);
        for (bad = 0, i = 0; i < 2u * n; ++i) bad += (a[i] == b[i]);
        CHECK(bad < 8u, "%s: seeds 77 and 78 differ (%u equal words)", nm, bad);
        CHECK(ss_generate(kd, 77, n, f) == (int)n && ss_generate_d(kd, 77, n, d) == (int)n,
              "%s float and double return n", nm);
        for (bad = 0, i = 0; i < 2u * n; ++i) {
            if (!(f[i] >= 0.0f && f[i] < 1.0f) || f[i] != ss_to_float(a[i])) ++bad;
            if (!(d[i] >= 0.0 && d[i] < 1.0) || d[i] != ss_to_double(a[i])) ++bad;
        }
        CHECK(bad == 0, "%s: float and double are the rounded u32, in [0,1)", nm);
        /* strata at the float output (float keeps 24 bits; these strata are coarser) */
        for (bad = 0, i = 0; (1u << i) <= n; ++i) {
            if (kd != SS_PJ)
                bad += t_grid_dups_f(f, 1u << i, i, 0) + t_grid_dups_f(f, 1u << i, 0, i);
            if (kd == SS_PMJ02 || kd == SS_PMJ02BN) {
                uint32_t aa;
                for (aa = 0; aa <= i; ++aa) bad += t_grid_dups_f(f, 1u << i, aa, i - aa);
            }
            if (!(i & 1u)) bad += t_grid_dups_f(f, 1u << i, i / 2u, i / 2u);
        }
        CHECK(bad == 0, "%s: the strata hold for the float output", nm);
        CHECK(ss_generate(kd, 1, 0, f) == SS_ERR_COUNT, "%s n = 0 -> COUNT", nm);
        CHECK(ss_generate(kd, 1, 8, NULL) == SS_ERR_NULL, "%s NULL -> NULL", nm);
        CHECK(ss_generate(kd, 1, 0x80000000u, f) == SS_ERR_TOO_LARGE, "%s 2^31 -> TOO_LARGE", nm);
    }
    CHECK(ss_kind_random_access(SS_PJ) && ss_kind_random_access(SS_PMJ02) &&
              !ss_kind_random_access(SS_PMJ) && !ss_kind_random_access(SS_PMJ02BN),
          "random access: PJ and PMJ02 yes, PMJ and PMJ02BN no");
    {
        uint32_t o[2], r[2];
        CHECK(ss_sample_u32(SS_PMJ, 1, 16, 3, 0, o) == SS_ERR_NO_ACCESS, "PMJ: no access");
        CHECK(ss_sample_u32(SS_PJ, 9, 100, 37, 0, o) == SS_OK && ss_pj_at(9, 37, r) == SS_OK &&
                  o[0] == r[0] && o[1] == r[1],
              "ss_sample_u32 dim 0 is ss_pj_at");
        CHECK(ss_sample_u32(SS_PMJ02, 9, 100, 37, 0, o) == SS_OK &&
                  ss_pmj02_at(9, 37, r) == SS_OK &&
                  o[0] == r[0] && o[1] == r[1],
              "ss_sample_u32 dim 0 is ss_pmj02_at");
    }
    CHECK(ss_pj_u32(1, 0, a) == SS_ERR_COUNT && ss_pj_u32(1, 4, NULL) == SS_ERR_NULL &&
              ss_pj_u32(1, 0x80000000u, a) == SS_ERR_TOO_LARGE,
          "ss_pj_u32 codes");
    CHECK(ss_pmj_u32(1, 0, a) == SS_ERR_COUNT && ss_pmj_u32(1, 4, NULL) == SS_ERR_NULL &&
              ss_pmj_u32(1, 0x80000000u, a) == SS_ERR_TOO_LARGE,
          "ss_pmj_u32 codes");
    CHECK(ss_pmj02_u32(1, 0, a) == SS_ERR_COUNT && ss_pmj02_u32(1, 4, NULL) == SS_ERR_NULL &&
              ss_pmj02_u32(1, 0x80000000u, a) == SS_ERR_TOO_LARGE,
          "ss_pmj02_u32 codes");
    free(a);
    free(b);
    free(f);
    free(d);
}

int main(void)
{
    t_hit = (unsigned char *)malloc(1u << 20);
    if (!t_hit) return 1;
    test_pins();
    test_pj();
    test_pmj();
    test_pmj02();
    test_pmj02bn();
    test_pmj02bn_patterns();
    test_common();
    free(t_hit);
    return check_done("progressive");
}
