/* Core: the hash, conversions, random sampling, ss_generate's error codes and buffers, and
   the manual's rule for the caller's buffer after an error, for every kind; the Owen
   scramble's levels, each fair and nested, and every scrambling kind's points uniform over
   the seeds level by level. */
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
#include <string.h>
#include <math.h>

/* entry point e of the dispatch: 0 ss_generate_u32, 1 ss_generate, 2 ss_generate_d,
   3 ss_pad_u32 (dimension 3) */
static int call(int e, ss_kind k, uint32_t seed, uint32_t n, void *buf)
{
    switch (e) {
    case 0: return ss_generate_u32(k, seed, n, (uint32_t *)buf);
    case 1: return ss_generate(k, seed, n, (float *)buf);
    case 2: return ss_generate_d(k, seed, n, (double *)buf);
    default: return ss_pad_u32(k, seed, n, 3, (uint32_t *)buf);
    }
}

#define GUARD 64

static int untouched(const unsigned char *b, size_t from, size_t to)
{
    size_t i;
    for (i = from; i < to; ++i)
        if (b[i] != 0xa5) return 0;
    return 1;
}

/* ERRORS in the manual: a refused argument leaves the buffer as it was; each allocation
   failing in turn gives SS_ERR_NOMEM (or, for an allocation a generator can do without, the
   same set), writes nothing past the buffer and leaks nothing; afterwards the same set. */
static void test_buffer_rule(void)
{
    static const uint32_t ns[] = {1, 300, 5000};
    int kk, e, t;
    for (kk = 0; kk < (int)SS_KIND_COUNT; ++kk) {
        ss_kind k = (ss_kind)kk;
        if (!ss_kind_available(k)) continue;
        for (e = 0; e < 4; ++e)
            for (t = 0; t < 3; ++t) {
                uint32_t n = ns[t];
                size_t elem = e == 2 ? 8u : 4u, bytes = 2u * n * elem;
                unsigned char *buf = (unsigned char *)malloc(bytes + GUARD);
                unsigned char *ref = (unsigned char *)malloc(bytes);
                long allocs, f, bad_rc = 0, bad_guard = 0, bad_leak = 0;
                int r0, r;
                if (!buf || !ref) {
                    CHECK(0, "test buffers");
                    return;
                }
                /* refused arguments: the buffer as it was */
                memset(buf, 0xa5, bytes + GUARD);
                CHECK(call(e, k, 1, 0, buf) == SS_ERR_COUNT && call(e, k, 1, 0x80000000u, buf) == SS_ERR_TOO_LARGE &&
                          call(e, SS_KIND_COUNT, 1, n, buf) == SS_ERR_KIND && call(e, k, 1, n, NULL) == SS_ERR_NULL,
                      "%s, entry %d: error codes of refused arguments", ss_kind_name(k), e);
                CHECK(untouched(buf, 0, bytes + GUARD), "%s, entry %d, n %u: a refused argument changed the buffer",
                      ss_kind_name(k), e, n);
                /* the reference and its allocations */
                t_live = 0;
                t_fail_at = 1000000;
                r0 = call(e, k, 7, n, buf);
                allocs = 1000000 - t_fail_at;
                t_fail_at = -1;
                CHECK(r0 > 0 && t_live == 0 && untouched(buf, bytes, bytes + GUARD),
                      "%s, entry %d, n %u: %d, %ld blocks live", ss_kind_name(k), e, n, r0, t_live);
                memcpy(ref, buf, bytes);
                for (f = 0; f < allocs; ++f) {
                    memset(buf, 0xa5, bytes + GUARD);
                    t_live = 0;
                    t_fail_at = f;
                    r = call(e, k, 7, n, buf);
                    t_fail_at = -1;
                    if (!(r == SS_ERR_NOMEM || (r == r0 && memcmp(buf, ref, 2u * (size_t)r0 * elem) == 0))) ++bad_rc;
                    if (!untouched(buf, bytes, bytes + GUARD)) ++bad_guard;
                    if (t_live != 0) ++bad_leak;
                }
                CHECK(bad_rc == 0 && bad_guard == 0 && bad_leak == 0,
                      "%s, entry %d, n %u, each of %ld allocations failing: %ld wrong results, %ld writes past the buffer, %ld leaks",
                      ss_kind_name(k), e, n, allocs, bad_rc, bad_guard, bad_leak);
                memset(buf, 0xa5, bytes + GUARD);
                r = call(e, k, 7, n, buf);
                CHECK(r == r0 && memcmp(buf, ref, 2u * (size_t)r0 * elem) == 0,
                      "%s, entry %d, n %u: the same set after the failures", ss_kind_name(k), e, n);
                free(buf);
                free(ref);
            }
    }
}

/* Every level of the scrambles. For one word per seed (or pixel), the number of (level,
   prefix) cells where the bit is not fair: each of the top `levels` bits alone, and for each
   level l < L each prefix of the l bits above it met by at least 64 words, must have its count
   of ones within 6 sigma (sigma = sqrt(count) / 2) of half, as for uniform points (every dyadic
   digit a fair coin given the ones above). A level that is never flipped (always the input's
   bit, or always the same) misses by the whole count. With 4096 words a level-5 prefix holds
   about 128, its band 30 .. 98; with 256 words a bit alone has the band 80 .. 176. */
static uint32_t unfair_levels(const uint32_t *v, uint32_t cnt, uint32_t levels, uint32_t L)
{
    uint32_t l, p, i, bad = 0;
    for (l = 0; l < levels; ++l) {
        uint32_t np = l < L ? 1u << l : 1u; /* the prefixes of l bits, or the bit alone */
        for (p = 0; p < np; ++p) {
            uint32_t n = 0, ones = 0;
            for (i = 0; i < cnt; ++i)
                if (np == 1u || v[i] >> (32u - l) == p) {
                    ++n;
                    ones += (v[i] >> (31u - l)) & 1u;
                }
            if (n >= 64u) bad += fabs(ones - n / 2.0) > 3.0 * sqrt((double)n);
        }
    }
    return bad;
}

/* SS_KIND_LIST's family and order columns */
#define KIND_FAMILY(kind, id, name, family, fn, access, order, out, limit) #family,
#define KIND_ORDER(kind, id, name, family, fn, access, order, out, limit) #order,
static const char *const kind_family[SS_KIND_COUNT] = {SS_KIND_LIST(KIND_FAMILY)};
static const char *const kind_order[SS_KIND_COUNT] = {SS_KIND_LIST(KIND_ORDER)};
#undef KIND_FAMILY
#undef KIND_ORDER

/* Each level scrambled. ss_owen (4096 seeds, inputs 0, 2^31, 0x12345678, 2^32 - 1): every
   level fair, the top 6 given the levels above; two inputs that share their top j bits share
   the flips of those levels (nested) and flip the levels below independently. The families
   that scramble (QMC: Sobol, Halton, Hammersley; PROGRESSIVE: PJ, PMJ, PMJ02, PMJ02BN, whose
   index orders for dim > 0 are Owen scrambles too): a point alone is uniform over the seeds,
   which an Owen scramble that never flips a level fails: the 1-point set's point, and a
   sequence's points 0, 1, 2, 3 and 37 of its 64-point batch (256 seeds, the top 24 bits
   alone: the batch kernels, AVX2 included, and pmj02bn's tree, a fixed optimisation a
   call, with its Owen-scrambled digits below); ss_sample_u32's point 0
   of 1 and 3 of 16 (sequences) in dims 0, 1 and 9 (4096 seeds, the top 6 levels given the
   ones above); ss_pad_index of a SEQ kind (its index scramble, 4 bits), and of a PRE kind
   (within the index's octave, all its bits); and the sampler's
   sample 0 at 1 spp over the pixels of a 64 x 64 block, slots 0 .. 2, with and without blue
   noise (PMJ02's digital form among them). (Dart-thrown sets promise no uniform point:
   dartstrat places each in the central half of a lattice area.) */
static void test_owen_levels(void)
{
    enum { NS = 4096, NB = 256 };
    uint32_t *v = (uint32_t *)malloc(4u * 6u * NS), *pts = (uint32_t *)malloc(8u * 64u), s, k, t;
    if (!v || !pts) {
        CHECK(0, "owen levels: out of memory");
        free(v);
        free(pts);
        return;
    }
    {
        static const uint32_t xs[4] = {0u, 0x80000000u, 0x12345678u, 0xffffffffu};
        uint32_t bad = 0, nest = 0, indep = 0, j;
        for (t = 0; t < 4u; ++t) {
            for (s = 0; s < NS; ++s) v[s] = ss_owen(xs[t], s);
            bad += unfair_levels(v, NS, 24, 6);
        }
        CHECK(bad == 0, "ss_owen: each of the top 24 levels fair over %u seeds, the top 6 given the levels above (%u cells off)",
              (unsigned)NS, bad);
        /* x = 0 and x' = 2^(31 - j): the same flips above level j, independent ones below */
        for (j = 0; j < 8u; ++j) {
            for (s = 0; s < NS; ++s) {
                uint32_t f0 = ss_owen(0u, s), f1 = ss_owen(0x80000000u >> j, s) ^ (0x80000000u >> j);
                nest += j && (f0 ^ f1) >> (32u - j) != 0u;
                v[s] = (f0 ^ f1) << (j + 1u); /* whether the flips below level j agree */
            }
            indep += unfair_levels(v, NS, 16, 1);
        }
        CHECK(nest == 0, "ss_owen: inputs with the same top bits take the same flips there (%u differ)", nest);
        CHECK(indep == 0, "ss_owen: below the first level where two inputs differ their flips are independent (%u levels off)",
              indep);
    }
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        static const uint32_t pick[5] = {0, 1, 2, 3, 37}, dims[3] = {0, 1, 9};
        uint32_t bad = 0, runs = 0, d, i, q;
        int seq = ss_kind_progressive((ss_kind)k);
        unsigned flags;
        if (!ss_kind_available((ss_kind)k) ||
            (strcmp(kind_family[k], "QMC") != 0 && strcmp(kind_family[k], "PROGRESSIVE") != 0))
            continue;
        for (s = 0; s < NB; ++s) {
            uint32_t n = seq ? 64u : 1u;
            bad += ss_generate_u32((ss_kind)k, s, n, pts) != (int)n;
            for (t = 0; t < (seq ? 5u : 1u); ++t) {
                v[2u * t * NB + s] = pts[2u * pick[t]];
                v[(2u * t + 1u) * NB + s] = pts[2u * pick[t] + 1u];
            }
        }
        for (t = 0; t < (seq ? 10u : 2u); ++t) bad += unfair_levels(v + t * NB, NB, 24, 0);
        runs += seq ? 10u : 2u;
        if (ss_kind_random_access((ss_kind)k))
            for (d = 0; d < 3u; ++d)
                for (t = 0; t < (seq ? 2u : 1u); ++t) {
                    for (s = 0; s < NS; ++s) {
                        uint32_t o[2] = {0, 0};
                        bad += ss_sample_u32((ss_kind)k, s, t ? 16u : 1u, t ? 3u : 0u, dims[d], o) != SS_OK;
                        v[s] = o[0];
                        v[NS + s] = o[1];
                    }
                    bad += unfair_levels(v, NS, 24, 6) + unfair_levels(v + NS, NS, 24, 6);
                    runs += 2;
                }
        if (strcmp(kind_order[k], "SEQ") == 0)
            for (i = 0; i < 16u; i += 5u) {
                for (s = 0; s < NS; ++s) v[s] = ss_pad_index((ss_kind)k, s, 16, i, 1) << 28;
                bad += unfair_levels(v, NS, 4, 4);
                ++runs;
            }
        if (strcmp(kind_order[k], "PRE") == 0) /* within i's octave [2^b, 2^(b+1)); 0, 1 stay */
            for (i = 0; i < 32u; i += 5u) {
                uint32_t b = 0, off = 0;
                while (i >> (b + 1u)) ++b;
                for (s = 0; s < NS; ++s) {
                    uint32_t j = ss_pad_index((ss_kind)k, s, 32, i, 1);
                    off += i < 2u ? j != i : (j >> b) != 1u;
                    v[s] = b ? (j ^ (1u << b)) << (32u - b) : 0u;
                }
                bad += off + (b ? unfair_levels(v, NS, b, b) : 0u);
                ++runs;
            }
#ifndef STRATSAMP_NO_SAMPLER
        for (flags = 0; flags <= SS_SAMPLER_BLUE_NOISE; flags += SS_SAMPLER_BLUE_NOISE) {
            ss_sampler sm;
            int r = ss_sampler_init(&sm, (ss_kind)k, 1, 5, flags);
            if (r == SS_OK) {
                for (s = 0; s < NS; ++s) {
                    ss_start_pixel_sample(&sm, s % 64u, s / 64u, 0);
                    for (q = 0; q < 3u; ++q) ss_get2u(&sm, pts + 2u * q);
                    for (q = 0; q < 6u; ++q) v[q * NS + s] = pts[q];
                }
                for (q = 0; q < 6u; ++q) bad += unfair_levels(v + q * NS, NS, 24, 6);
                runs += 6;
            } else {
                bad += !(flags && r == SS_ERR_UNSUPPORTED);
            }
            ss_sampler_release(&sm);
        }
#endif
        CHECK(bad == 0, "%s: a point alone is uniform over the seeds, every level scrambled (%u cells off in %u coordinates)",
              ss_kind_name((ss_kind)k), bad, runs);
    }
    free(v);
    free(pts);
}

/* Unbiased estimates. Every kind whose points are uniform over the seeds (all but the
   blue-noise family, which promises no uniform point) estimates a smooth integral without
   bias: over 1024 seeds, at n = 4, 16 and 64 (a sequence's: the prefixes of one 64-point
   set), the mean error of two integrands of mean 1, 144 (x - 1/2)^2 (y - 1/2)^2 (weighted to
   the corners) and 3 (x^2 + y^2) / 2, is at most 0.15 of their root mean square error (the
   noise of that mean is about 1/32 of it). A construction that chooses points, as pmj02bn's
   tree does, keeps to it only if it favours no place: one that pushes its first points to
   the square's edges for larger plain distances misses at every n. The blue-noise family's
   figures are printed, not checked. */
static void test_unbiased(void)
{
    static const uint32_t ns[3] = {4, 16, 64};
    uint32_t *pts = (uint32_t *)malloc(8u * 64u), k, s, a, i, f;
    for (k = 0; pts && k < (uint32_t)SS_KIND_COUNT; ++k) {
        int seq = ss_kind_progressive((ss_kind)k), bn = strcmp(kind_family[k], "BLUENOISE") == 0, bad = 0;
        double sum[3][2] = {{0, 0}, {0, 0}, {0, 0}}, sq[3][2] = {{0, 0}, {0, 0}, {0, 0}}, worst = 0;
        if (!ss_kind_available((ss_kind)k)) continue;
        for (s = 0; s < 1024u; ++s) {
            double e[2] = {0, 0};
            int m = 0;
            for (a = 0, i = 0; a < 3u; ++a) {
                if (!seq || a == 0u) {
                    m = ss_generate_u32((ss_kind)k, 0x5eed0000u + s, seq ? 64u : ns[a], pts);
                    if (m <= 0) { ++bad; break; }
                    if (!seq) {
                        e[0] = e[1] = 0;
                        i = 0;
                    }
                }
                for (; i < (uint32_t)m && i < ns[a]; ++i) {
                    double x = ss_to_double(pts[2u * i]), y = ss_to_double(pts[2u * i + 1u]);
                    e[0] += 144.0 * (x - 0.5) * (x - 0.5) * (y - 0.5) * (y - 0.5);
                    e[1] += 1.5 * (x * x + y * y);
                }
                for (f = 0; f < 2u; ++f) {
                    double v = e[f] / (double)i - 1.0; /* i: the points summed (a set may hold fewer than asked) */
                    sum[a][f] += v;
                    sq[a][f] += v * v;
                }
            }
        }
        for (a = 0; a < 3u; ++a)
            for (f = 0; f < 2u; ++f) {
                double r = fabs(sum[a][f]) / sqrt(1024.0 * sq[a][f]);
                if (r > worst) worst = r;
            }
        if (bn) printf("info %s: mean error over RMS error of the smooth integrands, n = 4 .. 64: up to %.3f (the blue-noise family: not uniform, not checked)\n",
                       ss_kind_name((ss_kind)k), worst);
        else CHECK(bad == 0 && worst <= 0.15, "%s: unbiased, mean error at most %.3f of the RMS error at n = 4, 16, 64 (1024 seeds; limit 0.15)",
                   ss_kind_name((ss_kind)k), worst);
    }
    CHECK(pts != NULL, "test_unbiased: its buffer");
    free(pts);
}

int main(void)
{
    uint32_t i, n;
    /* conversions round down and never reach 1 */
    CHECK(ss_to_float(0xffffffffu) < 1.0f, "float of 2^32-1 is below 1");
    CHECK(ss_to_double(0xffffffffu) < 1.0, "double of 2^32-1 is below 1");
    CHECK(ss_to_float(0) == 0.0f && ss_to_double(0) == 0.0, "zero maps to zero");
    CHECK(ss_to_float(0x80000000u) == 0.5f, "2^31 maps to 0.5");
    CHECK(ss_to_float(0x000000ffu) == 0.0f, "the low 8 bits are dropped, not rounded up");
    for (i = 0; i < 100000; ++i) {
        uint32_t u = ss_hash(i);
        float f = ss_to_float(u);
        double d = ss_to_double(u);
        if (!((double)f <= d && d - (double)f < 1.0 / 16777216.0 && d < 1.0)) {
            CHECK(0, "float is the round-down of the double at u=%u", u);
            break;
        }
    }
    CHECK(i == 100000, "float/double agree on 100000 values");
    /* the one integer square root: floor(sqrt(v)) over the whole 64-bit range (the 32-bit
       counts of the grids and CMJ, the 64-bit squared distances of the blue-noise family) */
    {
        static const uint64_t big[] = {0, 1, 2, 3, 4, 15, 16, 17, 0xfffffffeu, 0xffffffffu,
                                       (uint64_t)1 << 32, ((uint64_t)1 << 40) + 12345u,
                                       ((uint64_t)0xffffffffu) * 0xffffffffu,
                                       ((uint64_t)0xffffffffu) * 0xffffffffu - 1u,
                                       ~(uint64_t)0, ~(uint64_t)0 - 1u};
        uint32_t bad = 0, k;
        for (k = 0; k < sizeof big / sizeof big[0]; ++k) {
            uint64_t v = big[k], r = ss__isqrt(v);
            /* r^2 <= v < (r + 1)^2, without overflow: r < 2^32 */
            if (r > 0xffffffffu || r * r > v || (r < 0xffffffffu && (r + 1u) * (r + 1u) <= v)) ++bad;
        }
        for (k = 0; k < 200000u; ++k) {
            uint64_t v = ((uint64_t)ss_hash(k) << 32 | ss_hash(k + 0x9e37u)) >> (k % 64u),
                     r = ss__isqrt(v);
            if (r > 0xffffffffu || r * r > v || (r < 0xffffffffu && (r + 1u) * (r + 1u) <= v)) ++bad;
        }
        CHECK(bad == 0, "ss__isqrt is floor(sqrt(v)) for 64-bit v (%u wrong)", bad);
    }
    /* hash: known values pin the bits on every platform */
    CHECK(ss_hash(0) == 0u, "lowbias32(0) = 0");
    CHECK(ss_hash(1) == 0x688990c0u, "lowbias32(1) = 0x688990c0");
    CHECK(ss_key(0, 0) == 0x64e0dc1cu && ss_rand(ss_key(0, 0), 0) == 0x7f1eeb10u,
          "stream key and first draw pinned");
    {
        uint32_t h = 0;
        for (i = 0; i < 1000; ++i) h = ss_hash(h + i);
        CHECK(h == 0xf907f485u, "hash chain pinned (got 0x%08x)", h);
    }
    /* keys: different dims and seeds give different keys */
    CHECK(ss_key(1, 0) != ss_key(1, 1) && ss_key(1, 0) != ss_key(2, 0), "keys differ");
    /* error codes */
    {
        float f[8];
        double d[8];
        uint32_t u[8];
        CHECK(ss_generate(SS_RANDOM, 1, 0, f) == SS_ERR_COUNT, "n = 0 -> SS_ERR_COUNT");
        CHECK(ss_generate(SS_RANDOM, 1, 4, NULL) == SS_ERR_NULL, "NULL -> SS_ERR_NULL");
        CHECK(ss_generate((ss_kind)99, 1, 4, f) == SS_ERR_KIND, "bad kind -> SS_ERR_KIND");
        CHECK(ss_generate((ss_kind)-1, 1, 4, f) == SS_ERR_KIND, "negative kind -> SS_ERR_KIND");
        CHECK(ss_generate(SS_RANDOM, 1, 0x80000000u, f) == SS_ERR_TOO_LARGE, "2^31 -> TOO_LARGE");
        CHECK(ss_generate_d(SS_RANDOM, 1, 4, d) == 4 && ss_generate_u32(SS_RANDOM, 1, 4, u) == 4,
              "double and u32 paths return n");
        for (i = 0; i < 8; ++i)
            CHECK(d[i] == ss_to_double(u[i]), "double[%u] is the exact u32", i);
        CHECK(ss_generate(SS_RANDOM, 1, 4, f) == 4, "float path returns n");
        for (i = 0; i < 8; ++i)
            CHECK(f[i] == ss_to_float(u[i]), "float[%u] is the rounded u32", i);
        for (i = 0; i < 2 * 4; ++i) {
            uint32_t r[2];
            ss_random_at(1, i / 2, r);
            CHECK(r[i % 2] == u[i], "random access equals the batch at %u", i);
        }
        CHECK(strcmp(ss_strerror(SS_ERR_NULL), "unknown error code") != 0, "strerror names codes");
        CHECK(strcmp(ss_strerror(-12345), "unknown error code") == 0, "strerror of a non-code");
    }
    /* names */
    {
        int k;
        for (k = 0; k < SS_KIND_COUNT; ++k) {
            ss_kind back;
            CHECK(ss_kind_name((ss_kind)k) != NULL, "kind %d has a name", k);
            CHECK(ss_kind_from_name(ss_kind_name((ss_kind)k), &back) == SS_OK && back == (ss_kind)k,
                  "name of kind %d round-trips", k);
        }
        CHECK(ss_kind_from_name("nosuch", (ss_kind *)&k) == SS_ERR_KIND, "unknown name");
    }
    /* random: in [0,1), deterministic, seeds differ, nothing past the buffer */
    for (n = 1; n <= 4097; n = n * 3 + 1) {
        float *a = (float *)malloc(sizeof(float) * (2 * n + 2));
        float *b = (float *)malloc(sizeof(float) * (2 * n));
        a[2 * n] = a[2 * n + 1] = -7.0f;
        CHECK(ss_generate(SS_RANDOM, 5, n, a) == (int)n, "random returns n=%u", n);
        ss_generate(SS_RANDOM, 5, n, b);
        CHECK(memcmp(a, b, sizeof(float) * 2 * n) == 0, "same seed same bits n=%u", n);
        ss_generate(SS_RANDOM, 6, n, b);
        CHECK(n < 2 || memcmp(a, b, sizeof(float) * 2 * n) != 0, "different seed differs n=%u", n);
        CHECK(a[2 * n] == -7.0f && a[2 * n + 1] == -7.0f, "nothing written past 2n n=%u", n);
        for (i = 0; i < 2 * n; ++i)
            if (!(a[i] >= 0.0f && a[i] < 1.0f)) break;
        CHECK(i == 2 * n, "random in [0,1) n=%u", n);
        free(a);
        free(b);
    }
    /* padding: a bijection of [0,n); aligned blocks for powers of two; dim 0 is the batch */
    {
        static const uint32_t ns[] = {1, 2, 3, 7, 16, 100, 256, 1000, 4096};
        unsigned char seen[4096];
        size_t t;
        for (t = 0; t < sizeof ns / sizeof ns[0]; ++t) {
            uint32_t nn = ns[t], d, bad = 0;
            for (d = 1; d < 4; ++d) {
                memset(seen, 0, sizeof seen);
                for (i = 0; i < nn; ++i) {
                    uint32_t j = ss_pad_index(SS_SOBOL, 9, nn, i, d);
                    if (j >= nn || seen[j]) ++bad;
                    else seen[j] = 1;
                }
                if ((nn & (nn - 1)) == 0) {
                    uint32_t b;
                    for (b = 1; b < nn; b *= 2)
                        for (i = 0; i < nn; i += b) {
                            uint32_t j0 = ss_pad_index(SS_SOBOL, 9, nn, i, d) / b, k;
                            for (k = 1; k < b; ++k)
                                if (ss_pad_index(SS_SOBOL, 9, nn, i + k, d) / b != j0) ++bad;
                        }
                }
            }
            CHECK(bad == 0, "pad index is a bijection keeping aligned blocks, n=%u (%u bad)", nn, bad);
            for (d = 1, bad = 0; d < 4; ++d) {
                memset(seen, 0, sizeof seen);
                for (i = 0; i < nn; ++i) {
                    uint32_t j = ss_pad_index(SS_JITTERED, 9, nn, i, d);
                    if (j >= nn || seen[j]) ++bad;
                    else seen[j] = 1;
                }
            }
            CHECK(bad == 0, "SET pad index is a bijection of [0,n), n=%u (%u bad)", nn, bad);
            /* every sequence (SEQ, PRE; IID keeps its order): each power-of-two prefix of the
               indices maps onto itself (PRE at every n, SEQ where n is not a power of two: a
               walk to n must not break one up), or for SEQ at n = 2^m onto an aligned block */
            {
                uint32_t k, sd;
                for (k = 0, bad = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
                    int self = strcmp(kind_order[k], "PRE") == 0 || (nn & (nn - 1u)) != 0u;
                    if (!ss_kind_progressive((ss_kind)k) || strcmp(kind_order[k], "IID") == 0) continue;
                    for (d = 1; d < 6; ++d)
                        for (sd = 0; sd < 4; ++sd) {
                            uint32_t p = 1, lo = nn, hi = 0;
                            memset(seen, 0, sizeof seen);
                            for (i = 0; i < nn; ++i) {
                                uint32_t j = ss_pad_index((ss_kind)k, sd, nn, i, d);
                                if (j >= nn || seen[j]) ++bad;
                                else seen[j] = 1;
                                lo = j < lo ? j : lo;
                                hi = j > hi ? j : hi;
                                if (i + 1u == p) { /* distinct, so [lo, hi] is the prefix's set */
                                    bad += self ? hi != p - 1u : lo % p != 0u || hi - lo != p - 1u;
                                    p *= 2u;
                                }
                            }
                        }
                }
                CHECK(bad == 0, "sequences: every power-of-two prefix of a pad order maps onto itself (SEQ at 2^m: an aligned block), n=%u (%u bad)",
                      nn, bad);
            }
            CHECK(ss_pad_index(SS_SOBOL, 9, nn, 0, 0) == 0 && ss_pad_index(SS_SOBOL, 9, nn, nn - 1, 0) == nn - 1,
                  "dimension 0 is not permuted, n=%u", nn);
        }
        {
            uint32_t a[2 * 100], b[2];
            int bad = 0;
            ss_generate_u32(SS_RANDOM, 3, 100, a);
            for (i = 0; i < 100; ++i) {
                ss_sample_u32(SS_RANDOM, 3, 100, i, 0, b);
                if (b[0] != a[2 * i] || b[1] != a[2 * i + 1]) ++bad;
            }
            CHECK(bad == 0, "ss_sample_u32 dim 0 equals the batch");
            ss_pad_u32(SS_RANDOM, 3, 100, 5, a);
            for (i = 0; i < 100; ++i) {
                ss_sample_u32(SS_RANDOM, 3, 100, i, 5, b);
                if (b[0] != a[2 * i] || b[1] != a[2 * i + 1]) ++bad;
            }
            CHECK(bad == 0, "ss_pad_u32 equals ss_sample_u32 point by point (dim 5)");
            CHECK(ss_sample_u32(SS_RANDOM, 3, 100, 100, 0, b) == SS_OK, "a sequence takes i >= n");
            CHECK(ss_sample_u32(SS_RANDOM, 3, 0, 0, 0, b) == SS_ERR_COUNT, "n = 0 refused");
            CHECK(ss_sample_u32(SS_RANDOM, 3, 4, 0, 0, NULL) == SS_ERR_NULL, "NULL refused");
            CHECK(ss_sample_u32((ss_kind)77, 3, 4, 0, 0, b) == SS_ERR_KIND, "bad kind refused");
        }
    }
    /* SEQ indices past n: n <= i < 2^m stay; from 2^m on, blocks of 2^m go to blocks, and every
       power-of-two prefix of at least 2^m indices onto itself; two dimensions differ there */
    {
        static const uint32_t ns[] = {1, 3, 16, 100, 256};
        size_t t;
        uint32_t bad = 0, same = 0;
        unsigned char *seen = (unsigned char *)malloc(1u << 14);
        for (t = 0; t < sizeof ns / sizeof ns[0]; ++t) {
            uint32_t nn = ns[t], m = 0, blk, pre;
            while ((1u << m) < nn) ++m;
            blk = 1u << m;
            for (i = nn; i < blk; ++i)
                if (ss_pad_index(SS_SOBOL, 5, nn, i, 2) != i) ++bad;
            for (pre = blk; pre <= (1u << 14); pre *= 2) {
                memset(seen, 0, 1u << 14);
                for (i = 0; i < pre; ++i) {
                    uint32_t j = ss_pad_index(SS_SOBOL, 5, nn, i, 2);
                    if (j >= pre || seen[j]) ++bad;
                    else seen[j] = 1;
                    if (i % blk && j / blk != ss_pad_index(SS_SOBOL, 5, nn, i - 1, 2) / blk) ++bad;
                }
            }
            for (i = 64u * blk; i < 128u * blk; i += blk)
                same += ss_pad_index(SS_SOBOL, 5, nn, i, 2) / blk == ss_pad_index(SS_SOBOL, 5, nn, i, 3) / blk;
        }
        free(seen);
        CHECK(same < 20, "SEQ pad: two dimensions take the blocks past 2^m in different orders (%u of 320 equal)", same);
        CHECK(bad == 0, "SEQ pad index past n: identity below 2^m, blocks of 2^m permuted within (%u bad)", bad);
        {
            uint32_t o[2], r[2];
            CHECK(ss_sample_u32(SS_SOBOL, 3, 64, 1000, 2, o) == SS_OK &&
                      ss_sobol_at(ss_pad_seed(3, 2), ss_pad_index(SS_SOBOL, 3, 64, 1000, 2), r) == SS_OK &&
                      o[0] == r[0] && o[1] == r[1],
                  "ss_sample_u32 of a sequence accepts i >= n");
            CHECK(ss_sample_u32(SS_JITTERED, 3, 64, 64, 2, o) == SS_ERR_TOO_LARGE, "a set refuses i >= n");
        }
    }
    /* The pairing of two padded dimensions fills the cells of a 16 x 16 grid as independently
       drawn ones would (about 162-165 of 256 for 256 pairs), for every kind: no kind may pair
       the rows of one dimension with the rows of another (jittered's raster order did: 16). */
    {
        uint32_t *a = (uint32_t *)malloc(2 * 256 * sizeof *a), *b = (uint32_t *)malloc(2 * 256 * sizeof *b);
        uint32_t k, t;
        for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
            int pair;
            if (!ss_kind_available((ss_kind)k)) continue;
            for (pair = 0; pair < 3; ++pair) {
                uint32_t s, tot = 0, lo = 256, runs = 0;
                for (s = 0; s < 12; ++s) {
                    unsigned char cell[256];
                    int ra = ss_pad_u32((ss_kind)k, 100 + s, 256, 1, a);
                    int rb = ss_pad_u32((ss_kind)k, 100 + s, 256, 3, b);
                    uint32_t n2 = (uint32_t)(ra < rb ? ra : rb), c = 0;
                    if (ra <= 0 || rb <= 0) break;
                    memset(cell, 0, sizeof cell);
                    for (i = 0; i < n2; ++i) {
                        /* pair 0: y against y; 1: x against x; 2: x against y */
                        uint32_t u = pair == 1 ? a[2 * i] : a[2 * i + 1];
                        uint32_t v = pair == 0 ? b[2 * i + 1] : b[2 * i];
                        cell[(u >> 28) * 16 + (v >> 28)] = 1;
                    }
                    for (i = 0; i < 256; ++i) c += cell[i];
                    /* scale a short set (Poisson, Bridson) to 256 pairs: E[cells] ~ 256 (1 - e^(-n2/256)) */
                    tot += c;
                    if (c < lo) lo = c;
                    ++runs;
                }
                CHECK(runs == 12 && tot >= 12 * 140 && tot <= 12 * 185 && lo >= 120,
                      "%s: padded dims 1 and 3 pair like independent ones (pair %d: mean %.1f, least %u of 256 cells)",
                      ss_kind_name((ss_kind)k), pair, runs ? (double)tot / runs : 0.0, lo);
            }
            /* and dims past 8, past the sampler's 32 cached slots, 32 and 256 apart, far out:
               the mean over 8 seeds of each coordinate pairing (a SEQ kind's Owen-scrambled
               index order pairs two dims degenerately for about one seed in 400, at every pair
               of dims, so no floor per seed) */
            for (t = 0; t < 9u; ++t) {
                static const uint32_t dp[9][2] = {{8, 9}, {15, 16}, {31, 32}, {1, 33}, {33, 40}, {0, 100},
                                                  {2, 258}, {1000, 1001}, {3, 65539}};
                uint32_t s, c3, runs = 0, badp = 0;
                double mean[3] = {0, 0, 0};
                for (s = 0; s < 8; ++s) {
                    int ra = ss_pad_u32((ss_kind)k, 100 + s, 256, dp[t][0], a);
                    int rb = ss_pad_u32((ss_kind)k, 100 + s, 256, dp[t][1], b);
                    uint32_t n2 = (uint32_t)(ra < rb ? ra : rb);
                    if (ra <= 0 || rb <= 0) break;
                    for (c3 = 0; c3 < 3u; ++c3) {
                        unsigned char cell[256];
                        uint32_t c = 0;
                        memset(cell, 0, sizeof cell);
                        for (i = 0; i < n2; ++i) {
                            uint32_t u = c3 == 1 ? a[2 * i] : a[2 * i + 1], v = c3 == 0 ? b[2 * i + 1] : b[2 * i];
                            cell[(u >> 28) * 16 + (v >> 28)] = 1;
                        }
                        for (i = 0; i < 256; ++i) c += cell[i];
                        mean[c3] += c / 8.0;
                    }
                    ++runs;
                }
                for (c3 = 0; c3 < 3u; ++c3) badp += mean[c3] < 140 || mean[c3] > 185;
                CHECK(runs == 8 && badp == 0,
                      "%s: padded dims %u and %u pair like independent ones (mean cells y-y %.1f, x-x %.1f, x-y %.1f of 256)",
                      ss_kind_name((ss_kind)k), dp[t][0], dp[t][1], mean[0], mean[1], mean[2]);
            }
        }
        free(a);
        free(b);
    }
    /* every kind: ss_generate's floats (written by the kind itself where it can, else
       converted from the words) are the words rounded down, ss_generate_d's exact, and nothing
       is written past the 2n values */
    {
        static const uint32_t ns[] = {1, 7, 1000, 4097, 65539};
        uint32_t k, t;
        for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
            uint32_t bad = 0;
            if (!ss_kind_available((ss_kind)k)) continue;
            for (t = 0; t < 5; ++t) {
                uint32_t n = ns[t], *u = (uint32_t *)malloc(8u * n), j;
                float *f = (float *)malloc(8u * n + 8u);
                double *dd = (double *)malloc(16u * n + 16u);
                int ru = ss_generate_u32((ss_kind)k, 3, n, u), rf, rd;
                f[2 * n] = f[2 * n + 1] = -5.0f;
                dd[2 * n] = dd[2 * n + 1] = -5.0;
                rf = ss_generate((ss_kind)k, 3, n, f);
                rd = ss_generate_d((ss_kind)k, 3, n, dd);
                if (ru != rf || ru != rd || ru <= 0) ++bad;
                for (j = 0; ru > 0 && j < 2u * (uint32_t)ru; ++j)
                    bad += f[j] != ss_to_float(u[j]) || dd[j] != ss_to_double(u[j]);
                bad += f[2 * n] != -5.0f || f[2 * n + 1] != -5.0f;
                bad += dd[2 * n] != -5.0 || dd[2 * n + 1] != -5.0;
                free(u);
                free(f);
                free(dd);
            }
            CHECK(bad == 0, "%s: ss_generate and ss_generate_d give the u32 words rounded (%u bad)",
                  ss_kind_name((ss_kind)k), bad);
        }
    }
    /* Owen scramble: bijective on the top bits and keeps aligned dyadic intervals */
    {
        uint32_t bad = 0, k;
        for (k = 1; k <= 12; ++k)
            for (i = 0; i < (1u << k); ++i) {
                uint32_t x = i << (32 - k);
                uint32_t lo = ss_owen(x, 77) >> (32 - k), hi = ss_owen(x | ((1u << (32 - k)) - 1u), 77) >> (32 - k);
                if (lo != hi) ++bad;
            }
        CHECK(bad == 0, "ss_owen maps aligned dyadic intervals onto aligned intervals");
        CHECK(ss_reverse_bits(1u) == 0x80000000u && ss_reverse_bits(0x12345678u) == 0x1e6a2c48u, "bit reversal");
    }
    test_buffer_rule();
    test_owen_levels();
    test_unbiased();
    return check_done("core");
}
