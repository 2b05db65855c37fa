/* tests/test_sampler.c - the renderer sampler (ss_sampler) and the warps.
   Exact properties: for every kind with random access, every get equals ss_sample_u32 of the
   documented pixel seed, slot and index (and the AVX2 kernels equal the portable ones); the
   batch-only kinds equal their pool pattern (ss_sampler_pattern_seed) in the padding's order,
   whatever memory holds it; per pixel and slot the kind's strata and nets hold, for
   power-of-two prefixes past spp too; two slots pair as independent ones; the rounds of the
   sets; the blue-noise mode's nets and its error spectrum; every error code;
   memory failure; the warps' domains, moments, quadrant counts, continuity, and where each
   stratum goes (one piece of equal area, measured on the output). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
/* an allocator that fails on request, for the memory tests */
static int fail_after = -1;
static unsigned long n_allocs; /* every allocation, for the tests that none happens */
static size_t alloc_cap;       /* nonzero: a larger request fails (a small heap) */
static void *test_malloc(size_t n)
{
    ++n_allocs;
    if (fail_after == 0 || (alloc_cap && n > alloc_cap)) return NULL;
    if (fail_after > 0) --fail_after;
    return malloc(n);
}
#define STRATSAMP_MALLOC(sz) test_malloc(sz)
#define STRATSAMP_FREE(p) free(p)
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

/* Pixel (px, py), slot d: the spp samples' words (first `count` samples from index first). */
static void slot_points(ss_sampler *s, uint32_t px, uint32_t py, uint32_t d, uint32_t first,
                        uint32_t count, uint32_t *xy)
{
    uint32_t i, q;
    for (i = 0; i < count; ++i) {
        uint32_t o[2];
        ss_start_pixel_sample(s, px, py, first + i);
        for (q = 0; q <= d; ++q) ss_get2u(s, o);
        xy[2 * i] = o[0];
        xy[2 * i + 1] = o[1];
    }
}

/* the expected words of slot d of sample i of pixel (px, py) for a random-access kind */
static void expect_at(const ss_sampler *s, ss_kind k, uint32_t spp, uint32_t px, uint32_t py,
                      uint32_t i, uint32_t d, uint32_t e[2])
{
    uint32_t r = 0, ii = i;
    if (!ss_kind_progressive(k)) {
        r = i / spp;
        ii = i % spp;
    }
    if (k == SS_PMJ02) { /* its digital form (see ss_sampler) */
        uint32_t ps = ss_sampler_pixel_seed(s, px, py, r), c = ss_pad_seed(ps, d);
        uint32_t j = ss_pad_index(k, ps, spp, ii, d);
        e[0] = ss__reverse(ss__owen_rev(ss__pmj02_digital(j, 0u), ss__owen_seed(ss_key(c, 0u))));
        e[1] = ss__reverse(ss__owen_rev(ss__pmj02_digital(j, 1u), ss__owen_seed(ss_key(c, 1u))));
        return;
    }
    ss_sample_u32(k, ss_sampler_pixel_seed(s, px, py, r), spp, ii, d, e);
}

/* The 1D get of slot d of sample i of pixel (px, py), from the manual's definition (section 5
   and ss__sampler_get1's comment), written out again here */
static uint32_t expect_1d(const ss_sampler *s, ss_kind k, uint32_t spp, uint32_t px, uint32_t py,
                          uint32_t i, uint32_t d)
{
    uint32_t e[2], c, r, j;
    ss__perm q;
    if (ss__kind_order[k] == SS__ORDER_IID) {
        expect_at(s, k, spp, px, py, i, d, e);
        return e[0];
    }
    if ((ss__kind_order[k] & SS__ORDER_SEQ) == SS__ORDER_SEQ && (spp & (spp - 1u)) == 0u) {
        c = ss_pad_seed(ss_sampler_pixel_seed(s, px, py, 0), d);
        return ss_owen(ss_reverse_bits(i), ss_key(c, 0x30u));
    }
    r = i / spp;
    c = ss_pad_seed(ss_sampler_pixel_seed(s, px, py, r), d);
    ss__perm_init(&q, spp, ss_key(c, 0x31u));
    j = ss__permute(&q, i - r * spp);
    return ss__cell_point(j, spp, ss_rand(ss_key(c, 0x32u), i - r * spp));
}

/* What slot d of pixel (px, py) holds in round r for a batch kind (pat, spp points), from the
   manual's definition: its pool pattern, ss_generate's points of P = ss_sampler_pattern_seed
   (pmj02bn's best-candidate ones), a short set completed by the sets of seeds ss_hash(P +
   0x632be5ab q), q = 1, 2, ..., each for the count still missing, then point i at the slot's
   padded index ss_pad_index of the pixel seed. Returns spp, or what the sets gave when 64 of
   them fell short (then only those points are written, in their own order). */
static int pool_pattern(const ss_sampler *s, ss_kind k, uint32_t px, uint32_t py, uint32_t r,
                        uint32_t spp, uint32_t d, uint32_t *pat)
{
    uint32_t *raw = (uint32_t *)malloc(8u * spp), i, q, have = 0, ps = ss_sampler_pixel_seed(s, px, py, r);
    uint32_t seed = ss_sampler_pattern_seed(s, px, py, r, d);
    if (!raw) return SS_ERR_NOMEM;
    for (q = 0; have < spp && q <= 64u; ++q) {
        uint32_t sq = q ? ss_hash(seed + 0x632be5abu * q) : seed;
        int m = k == SS_PMJ02BN ? bc_pattern(sq, spp - have, raw + 2u * have)
                                : ss_generate_u32(k, sq, spp - have, raw + 2u * have);
        if (m <= 0) break;
        have += (uint32_t)m;
    }
    for (i = 0; i < have; ++i) {
        uint32_t j = have == spp && d ? ss_pad_index(k, ps, spp, i, d) : i;
        pat[2 * i] = raw[2 * j];
        pat[2 * i + 1] = raw[2 * j + 1];
    }
    free(raw);
    return (int)have;
}

static void test_equal_padding(void)
{
    static const uint32_t spps[] = {1, 2, 3, 7, 16, 64, 100, 256};
    static const uint32_t far[] = {1000u, 65537u, 0x7fffffffu, 0x80000005u, 0xffffffffu};
    uint32_t k;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        size_t t;
        uint32_t bad = 0, badf = 0, runs = 0;
        if (!ss_kind_available((ss_kind)k)) continue;
        for (t = 0; t < sizeof spps / sizeof spps[0]; ++t) {
            uint32_t spp = spps[t], px, i, d;
            ss_sampler s;
            int r = ss_sampler_init(&s, (ss_kind)k, spp, 11u + spp, 0);
            CHECK(r == SS_OK, "%s spp %u: init (%d)", ss_kind_name((ss_kind)k), spp, r);
            if (r != SS_OK) continue;
            for (px = 0; px < 3; ++px)
                for (i = 0; i < 3u * spp + 5u; ++i) {
                    ss_start_pixel_sample(&s, px, 7u * px, i);
                    for (d = 0; d < 19; ++d) {
                        uint32_t o[2] = {0, 0}, e[2];
                        float f[2];
                        if (d % 3u == 2u) { /* 1D: the definition, every kind */
                            uint32_t g = d % 2u ? ss_get1u(&s) : 0u;
                            float gf = d % 2u ? ss_to_float(g) : ss_get1f(&s);
                            uint32_t want = expect_1d(&s, (ss_kind)k, spp, px, 7u * px, i, d);
                            if (d % 2u ? g != want : gf != ss_to_float(want)) ++bad;
                            if (!(gf >= 0.0f && gf < 1.0f)) ++badf;
                            continue;
                        }
                        if (d % 3u == 1u) {
                            ss_get2f(&s, f);
                        } else {
                            ss_get2u(&s, o);
                            f[0] = ss_to_float(o[0]);
                            f[1] = ss_to_float(o[1]);
                        }
                        if (!(f[0] >= 0.0f && f[0] < 1.0f && f[1] >= 0.0f && f[1] < 1.0f)) ++badf;
                        if (ss_kind_random_access((ss_kind)k)) {
                            expect_at(&s, (ss_kind)k, spp, px, 7u * px, i, d, e);
                            if (d % 3u == 0u ? (o[0] != e[0] || o[1] != e[1])
                                             : (f[0] != ss_to_float(e[0]) || f[1] != ss_to_float(e[1])))
                                ++bad;
                        }
                        ++runs;
                    }
                }
            if (!ss_kind_random_access((ss_kind)k) && spp <= 100u) {
                /* batch kinds: sample i of round r is point i of the round's pool pattern */
                uint32_t *pat = (uint32_t *)malloc(8u * spp), *got = (uint32_t *)malloc(8u * spp), rr;
                for (px = 0; px < 2; ++px)
                    for (rr = 0; rr < 3; rr += 2)
                        for (d = 0; d < 12; d += 5) {
                            int n = pool_pattern(&s, (ss_kind)k, px, 1, rr, spp, d, pat);
                            slot_points(&s, px, 1, d, rr * spp, spp, got);
                            /* (a short Poisson / Bridson set is completed first, and only then
                               ordered: the whole slot compares) */
                            bad += n != (int)spp;
                            for (i = 0; n == (int)spp && i < spp; ++i)
                                bad += pat[2 * i] != got[2 * i] || pat[2 * i + 1] != got[2 * i + 1];
                            runs += spp;
                        }
                free(pat);
                free(got);
            }
            if (ss_kind_progressive((ss_kind)k) && ss_kind_random_access((ss_kind)k))
                for (i = 0; i < sizeof far / sizeof far[0]; ++i) {
                    uint32_t o[2], e[2];
                    ss_start_pixel_sample(&s, 5, 9, far[i]);
                    for (d = 0; d < 12; ++d) {
                        ss_get2u(&s, o);
                        expect_at(&s, (ss_kind)k, spp, 5, 9, far[i], d, e);
                        if (o[0] != e[0] || o[1] != e[1]) ++bad;
                    }
                }
            ss_sampler_release(&s);
        }
        CHECK(bad == 0, "%s: every get is ss_sample_u32 of the pixel seed, a batch kind's its pool pattern (%u of %u differ)",
              ss_kind_name((ss_kind)k), bad, runs);
        CHECK(badf == 0, "%s: floats are the u32 rounded down, in [0,1) (%u bad)", ss_kind_name((ss_kind)k), badf);
    }
}

#if SS__X86_AVX2
/* Halton's AVX2 placement in its cell of 3^15 (float estimates of the bounds, mended by an
   integer product) against the portable one's exact divisions, for every cell: 8 draws a
   cell, the extremes among them (r = 0 gives the low bound, r = 2^32 - 1 the word below
   the high one) */
SS__AVX2 static uint32_t halton_place_bad(void)
{
    uint32_t dc, l, bad = 0, o[8];
    for (dc = 0; dc < SS__POW3_15; ++dc) {
        uint32_t r[8] = {0u, 0xffffffffu, 0, 0, 0, 0, 0, 0};
        for (l = 2; l < 8u; ++l) r[l] = ss_hash(dc * 8u + l);
        _mm256_storeu_si256((__m256i *)(void *)o, ss__v_halton_place(_mm256_set1_epi32((int)dc),
                                                                    _mm256_loadu_si256((const __m256i *)(const void *)r)));
        for (l = 0; l < 8u; ++l) bad += o[l] != ss__halton_place(dc, r[l]);
    }
    return bad;
}
#endif

/* the AVX2 kernels against the portable ones, on the same sampler state */
static void test_simd_paths(void)
{
#if SS__X86_AVX2
    uint32_t k;
    if (!ss__avx2()) {
        printf("note: no AVX2 here; the portable kernels alone are tested\n");
        return;
    }
    k = halton_place_bad();
    CHECK(k == 0, "halton: the AVX2 placement gives the portable one's word in every cell of 3^15 (%u differ)", k);
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        static const uint32_t spps[] = {1, 4, 64, 100, 1024};
        size_t t;
        uint32_t bad = 0, badc = 0, badf = 0, flipped = 0, tabled = 0, ordered = 0;
        if (!ss_kind_random_access((ss_kind)k)) continue;
        for (t = 0; t < sizeof spps / sizeof spps[0]; ++t) {
            ss_sampler s;
            uint32_t i, g;
            ss_sampler_init(&s, (ss_kind)k, spps[t], 3, 0);
            for (i = 0; i < 5000; ++i) {
                uint32_t idx = i < 4000 ? i : ss_hash(i), c[SS__SMP_NC * SS__SMP_G], a[16], b[16], l;
                float f[16];
                ss_sampler u;
                /* every other sample stays on the pixel below spp: the inline start, whose
                   index stage the AVX2 kernel makes itself (u: as the fill's ss__smp_ready
                   leaves it, for the portable kernel) */
                if (i & 1u) {
                    ss_start_pixel_sample(&s, 3u, 5u, (i + 1u) % spps[t]);
                    ss_start_pixel_sample(&s, 3u, 5u, i % spps[t]);
                } else ss_start_pixel_sample(&s, i % 7u, i / 7u, idx);
                u = s;
                tabled += s.ixhow_ == 3u && s.qtab_ != NULL;
                ss__smp_ready(&u);
                for (g = 0; g < 24; g += 8) {
                    uint32_t c2[SS__SMP_NC * SS__SMP_G];
                    ss__smp_consts(&u, u.pseed_, g, c);
                    if (ss__smp_consts_avx2(&u, u.pseed_, g, c2))
                        for (l = 0; l < ss__smp_nc(k) * SS__SMP_G; ++l) badc += c[l] != c2[l];
                    ss__smp_at_group_plain(&u, c, g, a);
                    for (l = 0; l < 16; ++l) f[l] = -1.0f;
                    if (ss__smp_at_group_avx2(&s, c, g, b, f)) /* its floats: x then y, b's top 24 bits */
                        for (l = 0; l < 16; ++l) badf += f[l] != ss_to_float(b[2u * (l % 8u) + l / 8u]);
                    for (l = 0; l < 16; ++l) bad += a[l] != b[l];
                    if (k == SS_PJ) { /* with PJ's flips made ahead: both ways, and both kernels */
                        uint32_t a2[16], b2[16];
                        for (l = 0; l < SS__SMP_NC * SS__SMP_G; ++l) c2[l] = c[l];
                        ss__smp_pj_flips(c);
                        ss__smp_pj_flips_avx2(c2);
                        for (l = 0; l < SS__SMP_NC * SS__SMP_G; ++l) badc += c[l] != c2[l];
                        ss__smp_at_group_plain(&u, c, g, a2);
                        ss__smp_at_group_avx2(&s, c, g, b2, f);
                        for (l = 0; l < 16; ++l) bad += a2[l] != a[l] || b2[l] != a[l];
                        flipped += ss__smp_pj_made(c);
                    }
                    if (ss__smp_ops_of(k)->orders && s.ptab_ && (i & 1u) && g < SS__SMP_CSLOTS) { /* with the table of orders */
                        uint32_t b2[16];
                        ss__smp_ptab_make(&s, c, g);
                        ss__smp_at_group_avx2(&s, c, g, b2, f);
                        for (l = 0; l < 16; ++l) bad += b2[l] != a[l];
                        ordered += ss__smp_ptab_made(c);
                    }
                }
            }
            ss_sampler_release(&s);
        }
        CHECK(bad == 0, "%s: the AVX2 kernel gives the portable kernel's bits (%u words differ)",
              ss_kind_name((ss_kind)k), bad);
        if (k == SS_PJ)
            CHECK(flipped > 0, "pj: the flips made ahead were tested (%u groups)", flipped);
        if (ss__smp_ops_of(k)->orders)
            CHECK(ordered > 0, "%s: the AVX2 kernel with its table of orders was tested (%u groups)",
                  ss_kind_name((ss_kind)k), ordered);
        if (k == SS_SOBOL || k == SS_PJ || k == SS_PMJ02 || k == SS_HALTON)
            CHECK(tabled > 0, "%s: the AVX2 kernel's index stage from the inline start's table was tested (%u samples)",
                  ss_kind_name((ss_kind)k), tabled);
        CHECK(badc == 0, "%s: the AVX2 slot constants equal the portable ones (%u words differ)",
              ss_kind_name((ss_kind)k), badc);
        CHECK(badf == 0, "%s: the AVX2 kernel's floats are its words' top 24 bits (%u differ)",
              ss_kind_name((ss_kind)k), badf);
    }
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) { /* the blue-noise kernels */
        static const uint32_t spps[] = {1, 4, 64, 1024};
        size_t t;
        uint32_t bad = 0;
        ss_sampler s;
        if (k != SS_SOBOL && k != SS_PMJ02) continue;
        for (t = 0; t < sizeof spps / sizeof spps[0]; ++t) {
            uint32_t i, g;
            if (ss_sampler_init(&s, (ss_kind)k, spps[t], 3, SS_SAMPLER_BLUE_NOISE) != SS_OK) continue;
            for (i = 0; i < 3000; ++i) {
                uint32_t c[SS__SMP_NC * SS__SMP_G], a[16], b[16], l;
                ss_start_pixel_sample(&s, ss_hash(i) & 0xfffu, ss_hash(i + 7u) & 0xfffu, i < 2000 ? i : ss_hash(i));
                for (g = 0; g < 24; g += 8) {
                    ss__smp_bn_consts(&s, s.pidx_, g, c);
                    ss__smp_bn_group(&s, c, a);
                    ss__smp_bn_group_avx2(&s, c, b);
                    for (l = 0; l < 16; ++l) bad += a[l] != b[l];
                }
            }
            ss_sampler_release(&s);
        }
        CHECK(bad == 0, "%s blue noise: the AVX2 kernel gives the portable kernel's bits (%u words differ)",
              ss_kind_name((ss_kind)k), bad);
    }
#else
    printf("note: no AVX2 build; the portable kernels alone are tested\n");
#endif
}

/* 1 when the n = 2^m points are a (0, m, 2)-net in base 2 */
static int is_net(const uint32_t *xy, uint32_t n, uint32_t m)
{
    static unsigned char cell[1u << 16];
    uint32_t a, i;
    for (a = 0; a <= m; ++a) {
        memset(cell, 0, n);
        for (i = 0; i < n; ++i) {
            uint32_t cx = a ? xy[2 * i] >> (32 - a) : 0, cy = (m - a) ? xy[2 * i + 1] >> (32 - (m - a)) : 0;
            uint32_t c = (cx << (m - a)) | cy;
            if (cell[c]++) return 0;
        }
    }
    return 1;
}

/* 1 when the points have exactly one in each cell of nx x ny (exact cells of the u32) */
static int one_per_cell(const uint32_t *xy, uint32_t n, uint32_t nx, uint32_t ny)
{
    unsigned char *cell = (unsigned char *)calloc((size_t)nx * ny, 1);
    uint32_t i;
    int ok = 1;
    for (i = 0; i < n && ok; ++i) {
        uint32_t cx = (uint32_t)(((uint64_t)xy[2 * i] * nx) >> 32), cy = (uint32_t)(((uint64_t)xy[2 * i + 1] * ny) >> 32);
        if (cell[(size_t)cy * nx + cx]++) ok = 0;
    }
    free(cell);
    return ok && n == nx * ny;
}

static void test_strata(void)
{
    uint32_t *xy = (uint32_t *)malloc(8u * 4096);
    uint32_t d, px, bad;
    /* nets per pixel and slot: every power-of-two prefix, also past spp (sequences), at spp
       not a power of two too (48, 100: the padding's walk keeps each prefix) */
    {
        static const ss_kind ks[] = {SS_SOBOL, SS_PMJ02};
        size_t t;
        for (t = 0; t < 2; ++t) {
            static const uint32_t spps[] = {1, 16, 48, 64, 100};
            size_t u;
            if (!ss_kind_available(ks[t])) continue;
            for (u = 0; u < 5; ++u) {
                ss_sampler s;
                ss_sampler_init(&s, ks[t], spps[u], 5, 0);
                for (bad = 0, px = 0; px < 6; ++px)
                    for (d = 0; d < 6; ++d) {
                        uint32_t m;
                        slot_points(&s, px, 3, d, 0, 1024, xy);
                        for (m = 0; m <= 10; ++m) bad += !is_net(xy, 1u << m, m);
                    }
                CHECK(bad == 0, "%s spp %u: every power-of-two prefix up to 1024 is a net in every slot (%u not)",
                      ss_kind_name(ks[t]), spps[u], bad);
                ss_sampler_release(&s);
            }
        }
    }
    /* PJ: every 4^k prefix one per cell of 2^k x 2^k, past spp too (spp 16, and 48) */
    if (ss_kind_available(SS_PJ)) {
        uint32_t u;
        for (u = 16; u <= 48; u += 32) {
            ss_sampler s;
            ss_sampler_init(&s, SS_PJ, u, 5, 0);
            for (bad = 0, px = 0; px < 6; ++px)
                for (d = 0; d < 6; ++d) {
                    uint32_t k;
                    slot_points(&s, px, 1, d, 0, 1024, xy);
                    for (k = 0; k <= 5; ++k) bad += !one_per_cell(xy, 1u << (2 * k), 1u << k, 1u << k);
                }
            CHECK(bad == 0, "pj spp %u: every 4^k prefix up to 1024 is stratified in every slot (%u not)", u, bad);
            ss_sampler_release(&s);
        }
    }
    /* PMJ (the manual's section 5): in every slot every 2^j prefix keeps PJ's grids and its
       1/2^j columns and rows (the padding's PRE order maps each prefix onto itself; an aligned
       block past the first would keep the grids only) */
    if (ss_kind_available(SS_PMJ)) {
        static const uint32_t spps[] = {16, 48, 64, 256};
        size_t u;
        uint32_t badc = 0;
        for (bad = 0, u = 0; u < 4; ++u) {
            uint32_t spp = spps[u];
            ss_sampler s;
            ss_sampler_init(&s, SS_PMJ, spp, 5, 0);
            for (px = 0; px < 6; ++px)
                for (d = 0; d < 6; ++d) {
                    uint32_t j, k;
                    slot_points(&s, px, 1, d, 0, spp, xy);
                    for (j = 1, k = 0; j <= spp; j *= 2, ++k) {
                        uint32_t g = 1u << (k / 2);
                        bad += (k & 1u) ? !one_per_cell(xy, j, 2u * g, g) || !one_per_cell(xy, j, g, 2u * g)
                                        : !one_per_cell(xy, j, g, g);
                        badc += !one_per_cell(xy, j, j, 1) || !one_per_cell(xy, j, 1, j);
                    }
                }
            ss_sampler_release(&s);
        }
        CHECK(bad == 0, "pmj spp 16, 48, 64, 256: every 2^j prefix keeps PJ's grids in every slot (%u not)", bad);
        CHECK(badc == 0, "pmj: every 2^j prefix one per 1/2^j column and row in every slot (%u not)", badc);
    }
    /* jittered, multi-jittered, CMJ (m divides n), Hammersley, N-rooks: each round of spp
       samples is the kind's set: strata per pixel per slot, in rounds 0 and 3 */
    {
        static const ss_kind ks[] = {SS_JITTERED, SS_MULTIJITTERED, SS_CMJ, SS_NROOKS, SS_HAMMERSLEY, SS_PMJ};
        static const uint32_t spps[] = {12, 64, 100};
        size_t t, u;
        for (t = 0; t < sizeof ks / sizeof ks[0]; ++t) {
            if (!ss_kind_available(ks[t])) continue;
            for (u = 0; u < 3; ++u) {
                uint32_t spp = spps[u], nx = 1, ny = 1, rd, differ = 0;
                ss_sampler s;
                if (ks[t] == SS_PMJ && spp != 64) continue;
                ss_jittered_grid(spp, &nx, &ny);
                ss_sampler_init(&s, ks[t], spp, 9, 0);
                for (bad = 0, px = 0; px < 5; ++px)
                    for (d = 0; d < 5; ++d) {
                        uint32_t o0[2] = {0, 0};
                        for (rd = 0; rd < 4; rd += 3) {
                            slot_points(&s, px, 2, d, rd * spp, spp, xy);
                            if (rd == 0) { o0[0] = xy[0]; o0[1] = xy[1]; }
                            switch (ks[t]) {
                            case SS_JITTERED: bad += !one_per_cell(xy, spp, nx, ny); break;
                            case SS_MULTIJITTERED:
                                bad += !one_per_cell(xy, spp, nx, ny) || !one_per_cell(xy, spp, spp, 1) ||
                                       !one_per_cell(xy, spp, 1, spp);
                                break;
                            case SS_CMJ: {
                                uint32_t m = 1;
                                while ((m + 1) * (m + 1) <= spp) ++m;
                                bad += !one_per_cell(xy, spp, 1, spp);
                                if (spp % m == 0) bad += !one_per_cell(xy, spp, m, spp / m);
                                break;
                            }
                            case SS_NROOKS:
                            case SS_HAMMERSLEY:
                                bad += !one_per_cell(xy, spp, spp, 1) || (ks[t] == SS_NROOKS && !one_per_cell(xy, spp, 1, spp));
                                break;
                            default: /* PMJ at 64: 8 x 8, 64 columns, 64 rows */
                                bad += !one_per_cell(xy, spp, 8, 8) || !one_per_cell(xy, spp, 64, 1) ||
                                       !one_per_cell(xy, spp, 1, 64);
                                break;
                            }
                            if (rd == 3 && (xy[0] != o0[0] || xy[1] != o0[1])) ++differ;
                        }
                    }
                CHECK(bad == 0, "%s spp %u: rounds 0 and 3 of every pixel and slot keep the strata (%u not)",
                      ss_kind_name(ks[t]), spp, bad);
                CHECK(differ >= 20, "%s spp %u: round 3 is another pattern than round 0 (%u of 25 differ)",
                      ss_kind_name(ks[t]), spp, differ);
                ss_sampler_release(&s);
            }
        }
    }
    /* Halton (the manual's section 5): prefixes of 2^a 3^b of slot 0 stay stratified (its own
       order); in every slot the whole pattern and the power-of-two prefixes (the padding maps
       those onto themselves) */
    if (ss_kind_available(SS_HALTON)) {
        ss_sampler s;
        ss_sampler_init(&s, SS_HALTON, 72, 9, 0);
        for (bad = 0, px = 0; px < 5; ++px) {
            slot_points(&s, px, 0, 0, 0, 72, xy);
            bad += !one_per_cell(xy, 72, 8, 9) || !one_per_cell(xy, 24, 8, 3) || !one_per_cell(xy, 36, 4, 9);
            for (d = 0; d < 5; ++d) { /* other slots: the 72 points are the whole pattern */
                uint32_t j;
                slot_points(&s, px, 0, d, 0, 72, xy);
                bad += !one_per_cell(xy, 72, 8, 9);
                for (j = 1; j <= 64; j *= 2) bad += !one_per_cell(xy, j, j, 1);
            }
        }
        CHECK(bad == 0, "halton spp 72: the 2^3 x 3^2 strata and every power-of-two prefix's in every slot, "
                        "slot 0's 2^a 3^b prefixes (%u not)", bad);
        ss_sampler_release(&s);
    }
    free(xy);
}

/* Two slots pair as independent ones: the 256 samples of a pixel put (a coordinate of slot a,
   one of slot b) into the cells of a 16 x 16 grid, and fill about 162 of them as independent
   pairs would (256 (1 - 1/e); 165 for two nets), a degenerate pairing 16 to 120. Slots 1 and
   3 (8 pixels, each at least 120: y against y), and over 16 pixels, y-y, x-x and x-y, the mean
   within 145 .. 185 for pairs past the first group of 8, past the 32 slots whose constants
   the sampler keeps, 32 and 256 apart (where slot numbers that lost high bits would meet)
   and far out. (Only the mean: an Owen-scrambled index order pairs two slots degenerately
   for about one pixel in 400, 16 to 120 cells, at every pair of slots, so a floor per pixel
   would only be luck.) The kinds without random access make each slot's pattern per pixel
   (ss_pad_u32's, test_far_slots), keeping 256 of them, so they take the pairs below 64 here
   and the far ones through ss_pad_u32 in test_core. */
static void test_pairing(void)
{
    static const uint32_t sp[8][2] = {{8, 9}, {15, 16}, {31, 32}, {1, 33}, {33, 40}, {0, 100}, {2, 258}, {1000, 1001}};
    uint32_t k, t;
    uint32_t *a = (uint32_t *)malloc(8u * 256), *b = (uint32_t *)malloc(8u * 256);
    uint32_t *kept = (uint32_t *)malloc(8u * 256u * 16u);
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        uint32_t px, tot = 0, lo = 256, last;
        double mean[8][3];
        ss_sampler s;
        if (ss_sampler_init(&s, (ss_kind)k, 256, 21, 0) != SS_OK) continue;
        for (px = 0; px < 8; ++px) {
            unsigned char cell[256];
            uint32_t i, c = 0;
            slot_points(&s, px, 0, 1, 0, 256, a);
            slot_points(&s, px, 0, 3, 0, 256, b);
            memset(cell, 0, sizeof cell);
            for (i = 0; i < 256; ++i) cell[(a[2 * i + 1] >> 28) * 16 + (b[2 * i + 1] >> 28)] = 1;
            for (i = 0; i < 256; ++i) c += cell[i];
            tot += c;
            if (c < lo) lo = c;
        }
        CHECK(tot >= 8 * 140 && tot <= 8 * 185 && lo >= 120,
              "%s: slots 1 and 3 pair like independent ones (mean %.1f, least %u of 256 cells)",
              ss_kind_name((ss_kind)k), tot / 8.0, lo);
        /* one walk per sample to the last slot needed, keeping the slots of the pairs */
        memset(mean, 0, sizeof mean);
        for (last = 0, t = 0; t < 8u; ++t)
            if (sp[t][1] > last && (sp[t][1] < 64u || ss_kind_random_access((ss_kind)k))) last = sp[t][1];
        for (px = 0; px < 16u; ++px) {
            uint32_t i, q;
            for (i = 0; i < 256u; ++i) {
                ss_start_pixel_sample(&s, px, 1, i);
                for (q = 0; q <= last; ++q) {
                    uint32_t o[2];
                    ss_get2u(&s, o);
                    for (t = 0; t < 16u; ++t)
                        if (sp[t / 2u][t % 2u] == q) memcpy(kept + 2u * (256u * t + i), o, sizeof o);
                }
            }
            for (t = 0; t < 8u; ++t) {
                const uint32_t *ka = kept + 2u * 256u * (2u * t), *kb = kept + 2u * 256u * (2u * t + 1u);
                uint32_t c3;
                if (sp[t][1] > last) continue;
                for (c3 = 0; c3 < 3u; ++c3) {
                    unsigned char cell[256];
                    uint32_t c = 0;
                    memset(cell, 0, sizeof cell);
                    for (i = 0; i < 256u; ++i) {
                        uint32_t u = c3 == 1 ? ka[2 * i] : ka[2 * i + 1], v = c3 == 0 ? kb[2 * i + 1] : kb[2 * i];
                        cell[(u >> 28) * 16 + (v >> 28)] = 1;
                    }
                    for (i = 0; i < 256u; ++i) c += cell[i];
                    mean[t][c3] += c / 16.0;
                }
            }
        }
        for (t = 0; t < 8u; ++t) {
            uint32_t c3, bad = 0;
            if (sp[t][1] > last) continue;
            for (c3 = 0; c3 < 3u; ++c3) bad += mean[t][c3] < 145 || mean[t][c3] > 185;
            CHECK(bad == 0, "%s: slots %u and %u pair like independent ones (mean cells y-y %.1f, x-x %.1f, x-y %.1f of 256)",
                  ss_kind_name((ss_kind)k), sp[t][0], sp[t][1], mean[t][0], mean[t][1], mean[t][2]);
        }
        ss_sampler_release(&s);
    }
    free(a);
    free(b);
    free(kept);
}

static void test_errors(void)
{
    ss_sampler s;
    uint32_t o[2] = {7, 7};
    unsigned char buf[4096];
    size_t need;
    /* the manual's sizes: 1664 bytes of constants and 1D keys (PJ 2304), 4 spp bytes of the inline
       start's table for a sequence at spp = 2^m <= 1024, 64 spp for jittered at 2^m <= 256
       (and 4 bytes of room to align the caller's buffer) */
    CHECK(ss_sampler_buffer_size(SS_SOBOL, 64, 0, 1) == 1664u + 256u + 4u &&
              ss_sampler_buffer_size(SS_PJ, 64, 0, 1) == 2304u + 256u + 4u &&
              ss_sampler_buffer_size(SS_JITTERED, 64, 0, 1) == 1664u + 4096u + 4u &&
              ss_sampler_buffer_size(SS_HALTON, 100, 0, 1) == 1664u + 4u &&
              ss_sampler_buffer_size(SS_SOBOL, 2048, 0, 1) == 1664u + 4u &&
              ss_sampler_buffer_size(SS_JITTERED, 512, 0, 1) == 1664u + 4u,
          "ss_sampler_buffer_size: the manual's sizes (sobol 64: %u, pj 64: %u, jittered 64: %u)",
          (unsigned)ss_sampler_buffer_size(SS_SOBOL, 64, 0, 1), (unsigned)ss_sampler_buffer_size(SS_PJ, 64, 0, 1),
          (unsigned)ss_sampler_buffer_size(SS_JITTERED, 64, 0, 1));
    CHECK(ss_sampler_init(NULL, SS_SOBOL, 4, 1, 0) == SS_ERR_NULL, "init NULL");
    CHECK(ss_sampler_init(&s, (ss_kind)99, 4, 1, 0) == SS_ERR_KIND, "init bad kind");
    CHECK(ss_sampler_init(&s, (ss_kind)-1, 4, 1, 0) == SS_ERR_KIND, "init kind -1");
    CHECK(ss_sampler_init(&s, SS_SOBOL, 0, 1, 0) == SS_ERR_COUNT, "init spp 0");
    CHECK(ss_sampler_init(&s, SS_SOBOL, (1u << 24) + 1u, 1, 0) == SS_ERR_TOO_LARGE, "init spp past 2^24");
    CHECK(ss_sampler_init(&s, SS_SOBOL, 4, 1, 2u) == SS_ERR_ARG, "init unknown flag");
    CHECK(ss_sampler_init(&s, SS_RANDOM, 4, 1, SS_SAMPLER_BLUE_NOISE) == SS_ERR_UNSUPPORTED,
          "blue noise with random");
    CHECK(ss_sampler_init(&s, SS_JITTERED, 4, 1, SS_SAMPLER_BLUE_NOISE) == SS_ERR_UNSUPPORTED,
          "blue noise with jittered");
    CHECK(ss_sampler_init(&s, SS_SOBOL, 12, 1, SS_SAMPLER_BLUE_NOISE) == SS_OK,
          "blue noise with spp not a power of two");
    ss_sampler_release(&s);
    CHECK(ss_sampler_init(&s, SS_SOBOL, 4, 1, 2u) == SS_ERR_ARG, "init unknown flag, again");
    /* a failed sampler: gets give 0, start and release are safe */
    ss_start_pixel_sample(&s, 1, 2, 3);
    ss_get2u(&s, o);
    CHECK(o[0] == 0 && o[1] == 0 && ss_get1f(&s) == 0.0f, "a failed init's gets give 0");
    CHECK(ss_sampler_status(&s) == SS_ERR_ARG, "a failed init's status");
    ss_sampler_release(&s);
    ss_sampler_release(&s);
    ss_sampler_release(NULL);
    ss_start_pixel_sample(NULL, 0, 0, 0);
    CHECK(ss_sampler_status(NULL) == SS_ERR_NULL, "status NULL");
    /* the caller's buffer */
    CHECK(ss_sampler_buffer_size((ss_kind)99, 4, 0, 1) == 0 && ss_sampler_buffer_size(SS_MULTIJITTERED, 4, 0, 0) == 0 &&
              ss_sampler_buffer_size(SS_SOBOL, 0, 0, 1) == 0,
          "buffer size 0 on bad arguments");
    need = ss_sampler_buffer_size(SS_MULTIJITTERED, 16, 0, 4);
    CHECK(need > 0 && need <= sizeof buf, "buffer size of mj, 4 slots (%u)", (unsigned)need);
    CHECK(ss_sampler_init_buffer(&s, SS_MULTIJITTERED, 16, 1, 0, buf, ss_sampler_buffer_size(SS_MULTIJITTERED, 16, 0, 1) - 1) ==
              SS_ERR_ARG,
          "buffer too small for one pattern entry");
    CHECK(ss_sampler_init_buffer(&s, SS_MULTIJITTERED, 16, 1, 0, NULL, need) == SS_ERR_NULL, "buffer NULL");
    CHECK(ss_sampler_init_buffer(&s, SS_MULTIJITTERED, 16, 1, 0, buf + 1, need) == SS_OK, "buffer, odd address");
    {
        ss_sampler t;
        uint32_t i, d, bad = 0;
        ss_sampler_init(&t, SS_MULTIJITTERED, 16, 1, 0);
        for (i = 0; i < 40; ++i) {
            ss_start_pixel_sample(&s, i % 3, 0, i);
            ss_start_pixel_sample(&t, i % 3, 0, i);
            for (d = 0; d < 9; ++d) { /* 9 slots > 4 entries: shared entries, still exact */
                uint32_t p[2], q[2];
                ss_get2u(&s, p);
                ss_get2u(&t, q);
                bad += p[0] != q[0] || p[1] != q[1];
            }
        }
        CHECK(bad == 0, "a buffer of 4 pattern entries gives the same samples as the default (%u differ)", bad);
        ss_sampler_release(&t);
    }
    ss_sampler_release(&s);
    CHECK(ss_sampler_init_buffer(&s, SS_SOBOL, 16, 1, 0, buf, ss_sampler_buffer_size(SS_SOBOL, 16, 0, 1)) == SS_OK,
          "buffer for a random-access kind");
    ss_sampler_release(&s);
}

/* Slots past the sampler's cached groups (32 slots), whose constants are made in a frame of
   their own each time: the same words as ss_sample_u32 / ss_pad_u32 there too, interleaved
   with the cached slots, the samples of a pixel in order (the AVX2 kernels' short way) and out
   of order; every slot up to 1003 for a few samples, and a batch kind's slots 37, 258 and
   1001 (far slots take the pool too). */
static void test_far_slots(void)
{
    static const uint32_t spps[] = {16, 64, 100};
    uint32_t k, bad = 0, runs = 0;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        size_t t;
        if (!ss_kind_available((ss_kind)k)) continue;
        for (t = 0; t < sizeof spps / sizeof spps[0]; ++t) {
            uint32_t spp = spps[t], q, d;
            ss_sampler s;
            if (ss_sampler_init(&s, (ss_kind)k, spp, 3u + spp, 0) != SS_OK) {
                ++bad;
                continue;
            }
            if (ss_kind_random_access((ss_kind)k)) {
                for (q = 0; q < spp + 3u; ++q) {
                    uint32_t i = q < spp ? q : (q * 7u) % spp; /* in order, then back */
                    ss_start_pixel_sample(&s, 2, 3, i);
                    for (d = 0; d < 45; ++d) {
                        uint32_t o[2], e[2];
                        ss_get2u(&s, o);
                        expect_at(&s, (ss_kind)k, spp, 2, 3, i, d, e);
                        bad += o[0] != e[0] || o[1] != e[1];
                        ++runs;
                    }
                }
                /* and every slot up to 1003 (past 256 and 1000: slot numbers that lost high
                   bits would meet), for samples 0, 1, spp - 1 and one past spp */
                for (q = 0; q < 4u; ++q) {
                    uint32_t i = q < 2u ? q : q == 2u ? spp - 1u : spp + 5u;
                    ss_start_pixel_sample(&s, 5, 1, i);
                    for (d = 0; d < 1004u; ++d) {
                        uint32_t o[2], e[2];
                        ss_get2u(&s, o);
                        expect_at(&s, (ss_kind)k, spp, 5, 1, i, d, e);
                        bad += o[0] != e[0] || o[1] != e[1];
                        ++runs;
                    }
                }
            } else if (spp <= 64u) {
                static const uint32_t far[3] = {37u, 258u, 1001u};
                uint32_t *pat = (uint32_t *)malloc(8u * spp), *got = (uint32_t *)malloc(8u * spp), i, f;
                for (f = 0; f < 3u; ++f) {
                    int m = pat ? pool_pattern(&s, (ss_kind)k, 2, 3, 0, spp, far[f], pat) : 0;
                    if (pat && got && m == (int)spp) {
                        slot_points(&s, 2, 3, far[f], 0u, f == 2u ? 2u : spp, got);
                        for (i = 0; i < (f == 2u ? 2u : spp); ++i)
                            bad += pat[2 * i] != got[2 * i] || pat[2 * i + 1] != got[2 * i + 1];
                        runs += f == 2u ? 2u : spp;
                    }
                }
                free(pat);
                free(got);
            }
            ss_sampler_release(&s);
        }
    }
    CHECK(bad == 0 && runs > 0, "slots past the cached 32: every get is the padding's (%u of %u differ)", bad,
          runs);
}

static void test_memory(void)
{
    /* init takes all the memory a sampler keeps, in one allocation of the documented size
       (ss_sampler_buffer_size of the pool's entries less its 4 bytes of alignment room), and no get
       allocates, Poisson's too (its patterns' memory is the scratch init took) */
    uint32_t k, a, bad = 0, badsz = 0, n = 0;
    static const uint32_t spps[] = {1, 16, 100};
    ss_sampler s, t;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k)
        for (a = 0; a < 3; ++a) {
            unsigned long before = n_allocs;
            uint32_t p, i, d;
            if (ss_sampler_init(&s, (ss_kind)k, spps[a], 4, 0) != SS_OK) continue;
            badsz += n_allocs - before != 1u;
            before = n_allocs;
            for (p = 0; p < 3; ++p)
                for (i = 0; i < 2u * spps[a] + 1u; ++i) {
                    ss_start_pixel_sample(&s, p, 2u * p, i);
                    for (d = 0; d < 40; ++d) {
                        float f[2];
                        if (d % 5u == 4u) (void)ss_get1f(&s);
                        else ss_get2f(&s, f);
                    }
                }
            bad += n_allocs != before;
            bad += ss_sampler_status(&s) != SS_OK;
            ++n;
            ss_sampler_release(&s);
        }
    CHECK(n > 0 && badsz == 0, "init: one allocation (%u samplers took more)", badsz);
    CHECK(bad == 0, "no get allocates or fails after init (%u of %u samplers did)", bad, n);
    {
        /* the size: what init asks for is the buffer size of the pool's entries less 4, the
           pool 2^clamp(16 - ceil(log2 spp), 5, 12) patterns (the manual's formula, written
           out here), and init keeps the whole pool */
        static const uint32_t ps[] = {1, 16, 17, 64, 100, 1024, 2048, 5000};
        uint32_t a2, badp = 0;
        for (a2 = 0; a2 < sizeof ps / sizeof ps[0]; ++a2) {
            uint32_t spp = ps[a2], m = 0, b;
            size_t want, got;
            unsigned long before = n_allocs;
            while (((uint32_t)1 << m) < spp) ++m;
            b = m >= 11u ? 5u : m <= 4u ? 12u : 16u - m;
            want = ss_sampler_buffer_size(SS_PMJ, spp, 0, (uint32_t)1 << b) - 4u;
            fail_after = -1;
            if (ss_sampler_init(&s, SS_PMJ, spp, 1, 0) != SS_OK) {
                ++badp;
                continue;
            }
            got = (size_t)((unsigned char *)s.scr_ - (unsigned char *)s.mem_) + ss_pmj_scratch_size(spp);
            badp += got > want || s.ncache_ != (uint32_t)1 << b || !s.pool_ || n_allocs != before + 1u;
            ss_sampler_release(&s);
        }
        CHECK(badp == 0, "init's memory: one allocation of the documented pool's entries and the scratch (%u bad)",
              badp);
    }
    {
        /* a buffer of few entries: the slots share them, same samples */
        size_t bytes = ss_sampler_buffer_size(SS_MULTIJITTERED, 16, 0, 2);
        void *buf = malloc(bytes);
        uint32_t i, d;
        bad = 0;
        ss_sampler_init_buffer(&s, SS_MULTIJITTERED, 16, 4, 0, buf, bytes);
        ss_sampler_init(&t, SS_MULTIJITTERED, 16, 4, 0);
        for (i = 0; i < 40; ++i) {
            ss_start_pixel_sample(&s, 1, i % 2, i);
            ss_start_pixel_sample(&t, 1, i % 2, i);
            for (d = 0; d < 40; ++d) {
                uint32_t p[2], q[2];
                ss_get2u(&s, p);
                ss_get2u(&t, q);
                bad += p[0] != q[0] || p[1] != q[1];
            }
        }
        CHECK(bad == 0 && ss_sampler_status(&s) == SS_OK && s.ncache_ == 2u,
              "a batch kind with 2 entries shares them: same samples (%u differ, status %d)", bad,
              ss_sampler_status(&s));
        ss_sampler_release(&s);
        ss_sampler_release(&t);
        free(buf);
    }
    {
        /* a heap that refuses the pool (64 KB blocks at most): init takes 32 entries, one a
           slot, in its second allocation, and gives the same samples */
        uint32_t i, d;
        unsigned long before = n_allocs;
        int r;
        bad = 0;
        alloc_cap = 65536u;
        r = ss_sampler_init(&s, SS_MULTIJITTERED, 16, 4, 0);
        alloc_cap = 0;
        ss_sampler_init(&t, SS_MULTIJITTERED, 16, 4, 0);
        for (i = 0; r == SS_OK && i < 40; ++i) {
            ss_start_pixel_sample(&s, 1 + i % 3, i % 2, i);
            ss_start_pixel_sample(&t, 1 + i % 3, i % 2, i);
            for (d = 0; d < 40; ++d) {
                uint32_t p[2], q[2];
                ss_get2u(&s, p);
                ss_get2u(&t, q);
                bad += p[0] != q[0] || p[1] != q[1];
            }
        }
        CHECK(r == SS_OK && bad == 0 && s.ncache_ == 32u && !s.pool_ && t.pool_ && n_allocs == before + 3u &&
                  ss_sampler_status(&s) == SS_OK,
              "a heap that refuses the pool: init takes 32 entries, the same samples (init %d, %u differ, %u entries)",
              r, bad, s.ncache_);
        ss_sampler_release(&s);
        ss_sampler_release(&t);
    }
    fail_after = 0;
    CHECK(ss_sampler_init(&s, SS_SOBOL, 16, 4, 0) == SS_ERR_NOMEM, "init without memory: SS_ERR_NOMEM");
    fail_after = 0;
    CHECK(ss_sampler_init(&s, SS_MULTIJITTERED, 16, 4, 0) == SS_ERR_NOMEM, "a batch kind's init without memory");
    fail_after = -1;
    /* a Poisson pattern made with every allocation refused: the same points, status SS_OK
       (its memory is init's) */
    if (ss_kind_available(SS_POISSON)) {
        uint32_t u[2], v[2], d;
        bad = 0;
        ss_sampler_init(&s, SS_POISSON, 64, 4, 0);
        ss_sampler_init(&t, SS_POISSON, 64, 4, 0);
        ss_start_pixel_sample(&s, 3, 3, 5);
        ss_start_pixel_sample(&t, 3, 3, 5);
        fail_after = 0;
        for (d = 0; d < 6u; ++d) {
            ss_get2u(&s, u);
            fail_after = -1;
            ss_get2u(&t, v);
            fail_after = 0;
            bad += u[0] != v[0] || u[1] != v[1];
        }
        fail_after = -1;
        CHECK(bad == 0 && ss_sampler_status(&s) == SS_OK,
              "Poisson's gets with every allocation refused: the same points (%u differ), status %d", bad,
              ss_sampler_status(&s));
        ss_sampler_release(&s);
        ss_sampler_release(&t);
    }
}

/* A batch kind makes a slot's pattern when a 2D get first takes the slot on the pixel: the
   slots taken only as 1D, and those of the group no get reached, make no pattern (the pool's
   entries of their ids keep init's tags), and the 2D slots' points are the eager ones (the group made
   whole, as a buffer of one entry does) */
static void test_lazy_patterns(void)
{
    uint32_t k, runs = 0, made = 0, bad = 0;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        ss_sampler s, t;
        uint32_t i, d, spp = 16;
        size_t ew = 2u + 2u * (size_t)spp;
        if (ss_sampler_init(&s, (ss_kind)k, spp, 9, 0) != SS_OK) continue;
        if (s.how_ != SS__SMP_BATCH) {
            ss_sampler_release(&s);
            continue;
        }
        ss_sampler_init(&t, (ss_kind)k, spp, 9, 0);
        for (i = 0; i < spp; ++i) {
            uint32_t u[2], v[2], w[2];
            ss_start_pixel_sample(&s, 2, 5, i);
            ss_start_pixel_sample(&t, 2, 5, i);
            /* s: slots 0, 1 2D, 2, 3 1D, 4 2D, then stops; t: every slot 2D */
            ss_get2u(&s, u);
            ss_get2u(&t, w);
            bad += u[0] != w[0] || u[1] != w[1];
            ss_get2u(&s, u);
            ss_get2u(&t, w);
            bad += u[0] != w[0] || u[1] != w[1];
            (void)ss_get1u(&s);
            (void)ss_get1u(&s);
            ss_get2u(&t, w);
            ss_get2u(&t, w);
            ss_get2u(&s, v);
            ss_get2u(&t, w);
            bad += v[0] != w[0] || v[1] != w[1];
            for (d = 5; d < 12u; ++d) ss_get2u(&t, w);
        }
        /* the entries made are those of the pool ids of slots 0, 1 and 4 (the pool is whole:
           an id's entry is its own), each with its slot's pattern seed; no other is */
        {
            uint32_t j, ids[12], ps = ss_sampler_pixel_seed(&s, 2, 5, 0);
            static const uint32_t taken[3] = {0, 1, 4};
            for (d = 0; d < 12u; ++d) ids[d] = ss__smp_pool_id(spp, ss_pad_seed(ps, d));
            for (j = 0; j < s.ncache_; ++j) {
                const uint32_t *e = s.cache_ + j * ew;
                uint32_t q, slot = 99u;
                for (q = 0; q < 3u; ++q)
                    if (ids[taken[q]] == j) slot = taken[q];
                if (e[1] == 0xffffffffu) {
                    bad += slot != 99u;
                } else {
                    ++made;
                    bad += slot == 99u || e[1] != j || e[0] != ss_sampler_pattern_seed(&s, 2, 5, 0, slot);
                }
            }
            bad += !s.pool_;
        }
        ++runs;
        ss_sampler_release(&s);
        ss_sampler_release(&t);
    }
    CHECK(runs > 0 && made >= runs && bad == 0,
          "batch kinds make only the patterns of slots a 2D get takes (%u kinds, %u wrong)", runs, bad);
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

/* The pool as the manual states it: over a 64 x 64 frame at 64 spp (pool of 1024) the
   pixels of a slot draw its patterns uniformly, a pair of pixels sharing one with chance
   1 / 1024 (the pairs counted, within 10 % of C(4096, 2) / 1024), nearly every pattern drawn;
   another slot, another round and another seed draw other patterns (no seed in common). */
static void test_pool(void)
{
    enum { W = 64, NP = W * W };
    static uint32_t a[NP], b[NP];
    ss_kind k = ss_kind_available(SS_MULTIJITTERED) ? SS_MULTIJITTERED : SS_PMJ02BN;
    ss_sampler s;
    uint32_t i, j, distinct = 0, common = 0, which;
    double pairs = 0.0, want = (double)NP * (NP - 1) / 2.0 / 1024.0;
    if (!ss_kind_available(k) || ss_sampler_init(&s, k, 64, 3, 0) != SS_OK) return;
    for (which = 0; which < 4u; ++which) {
        for (i = 0; i < NP; ++i) {
            uint32_t px = i % W, py = i / W;
            a[i] = ss_sampler_pattern_seed(&s, px, py, 0, 0);
            b[i] = which == 0u ? ss_sampler_pattern_seed(&s, px, py, 0, 0)
                   : which == 1u ? ss_sampler_pattern_seed(&s, px, py, 0, 5)
                   : which == 2u ? ss_sampler_pattern_seed(&s, px, py, 1, 0)
                                 : 0u;
        }
        if (which == 3u) {
            ss_sampler_reseed(&s, 4);
            for (i = 0; i < NP; ++i) b[i] = ss_sampler_pattern_seed(&s, i % W, i / W, 0, 0);
            ss_sampler_reseed(&s, 3);
        }
        qsort(a, NP, sizeof a[0], cmp_u32);
        qsort(b, NP, sizeof b[0], cmp_u32);
        if (which == 0u) {
            for (i = 0; i < NP; i = j) {
                for (j = i; j < NP && a[j] == a[i]; ++j) (void)0;
                ++distinct;
                pairs += (double)(j - i) * (j - i - 1) / 2.0;
            }
        } else if (which >= 2u) { /* another round or seed: another pool */
            for (i = 0, j = 0; i < NP && j < NP;) {
                if (a[i] == b[j]) ++common;
                if (a[i] < b[j]) ++i;
                else ++j;
            }
        }
    }
    CHECK(pairs > 0.9 * want && pairs < 1.1 * want && distinct >= 980u && distinct <= 1024u && common == 0u,
          "the pool: pixel pairs sharing a pattern %.0f (%.0f expected), %u of 1024 patterns drawn, %u seeds "
          "shared by rounds or seeds",
          pairs, want, distinct, common);
    ss_sampler_release(&s);
}

/* Poisson and Bridson give spp samples: the pattern's own points first */
static void test_short_sets(void)
{
    static const ss_kind ks[] = {SS_POISSON, SS_BRIDSON};
    size_t t;
    for (t = 0; t < 2; ++t) {
        ss_sampler s;
        uint32_t spp = 64, px, bad = 0, shorts = 0;
        uint32_t *pat = (uint32_t *)malloc(8u * spp), *xy = (uint32_t *)malloc(8u * spp);
        if (!ss_kind_available(ks[t])) continue;
        ss_sampler_init(&s, ks[t], spp, 2, 0);
        for (px = 0; px < 20; ++px) {
            int n = ss_generate_u32(ks[t], ss_sampler_pattern_seed(&s, px, 0, 0, 0), spp, pat);
            uint32_t i, j;
            if (n < (int)spp) ++shorts;
            slot_points(&s, px, 0, 0, 0, spp, xy);
            for (i = 0; i < (uint32_t)n; ++i) bad += xy[2 * i] != pat[2 * i] || xy[2 * i + 1] != pat[2 * i + 1];
            for (i = 0; i < spp; ++i) /* all distinct: the filling sets are other sets */
                for (j = 0; j < i; ++j) bad += xy[2 * i] == xy[2 * j] && xy[2 * i + 1] == xy[2 * j + 1];
        }
        CHECK(bad == 0 && shorts > 0, "%s: a short set's points come first, then others: spp distinct samples (%u bad, %u short sets)",
              ss_kind_name(ks[t]), bad, shorts);
        ss_sampler_release(&s);
        free(pat);
        free(xy);
    }    /* Bridson's working memory is taken at init (ss__bridson_scratch_size(spp) bounds every
       try and every completing set): at every spp, the patterns of many pixels allocate
       nothing, fail nowhere and are ss_generate's points */
    if (ss_kind_available(SS_BRIDSON)) {
        static const uint32_t spps[] = {1, 2, 5, 64, 1000, 4096, 30000};
        uint32_t a, bad = 0, allocs = 0;
        for (a = 0; a < sizeof spps / sizeof spps[0]; ++a) {
            ss_sampler s;
            uint32_t spp = spps[a], px, np = spp > 1000u ? 3u : 40u;
            uint32_t *pat = (uint32_t *)malloc(8u * spp), *xy = (uint32_t *)malloc(8u * spp);
            if (!pat || !xy || ss_sampler_init(&s, SS_BRIDSON, spp, 9, 0) != SS_OK) {
                ++bad;
                free(pat);
                free(xy);
                continue;
            }
            for (px = 0; px < np; ++px) {
                int n = ss_generate_u32(SS_BRIDSON, ss_sampler_pattern_seed(&s, px, 1, 0, 0), spp, pat);
                uint32_t i;
                unsigned long mid = n_allocs;
                slot_points(&s, px, 1, 0, 0, spp, xy);
                allocs += (uint32_t)(n_allocs - mid);
                for (i = 0; n > 0 && i < (uint32_t)n; ++i)
                    bad += xy[2 * i] != pat[2 * i] || xy[2 * i + 1] != pat[2 * i + 1];
            }
            bad += ss_sampler_status(&s) != SS_OK;
            ss_sampler_release(&s);
            free(pat);
            free(xy);
        }
        CHECK(bad == 0 && allocs == 0,
              "bridson: patterns from the memory init took, at spp 1 .. 30000 (%u bad, %u allocations)", bad,
              allocs);
    }
}

/* blue noise: nets per pixel; the error image of a smooth integrand has its power at high
   screen frequencies */
#define BN_W 64
static double bn_f(double x, double y) { return exp(-3.0 * ((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6))); }

static double bn_ratio(ss_kind k, uint32_t spp, unsigned flags, uint32_t seed)
{
    static double img[BN_W * BN_W], re[BN_W * BN_W], im[BN_W * BN_W];
    double ref = 0.0, lo = 0.0, hi = 0.0;
    uint32_t nlo = 0, nhi = 0, px, py, i, u, v;
    ss_sampler s;
    for (i = 0; i < 512; ++i) /* the reference by a fine midpoint rule */
        for (u = 0; u < 512; ++u) ref += bn_f((i + 0.5) / 512.0, (u + 0.5) / 512.0);
    ref /= 512.0 * 512.0;
    ss_sampler_init(&s, k, spp, seed, flags);
    for (py = 0; py < BN_W; ++py)
        for (px = 0; px < BN_W; ++px) {
            double acc = 0.0;
            for (i = 0; i < spp; ++i) {
                float f[2];
                ss_start_pixel_sample(&s, px, py, i);
                ss_get2f(&s, f);
                ss_get2f(&s, f); /* slot 1 */
                acc += bn_f(f[0], f[1]);
            }
            img[py * BN_W + px] = acc / spp - ref;
        }
    ss_sampler_release(&s);
    /* the 2D DFT, rows then columns */
    for (py = 0; py < BN_W; ++py)
        for (u = 0; u < BN_W; ++u) {
            double a = 0, b = 0;
            for (px = 0; px < BN_W; ++px) {
                double ang = -2.0 * 3.14159265358979323846 * u * px / BN_W;
                a += img[py * BN_W + px] * cos(ang);
                b += img[py * BN_W + px] * sin(ang);
            }
            re[py * BN_W + u] = a;
            im[py * BN_W + u] = b;
        }
    for (u = 0; u < BN_W; ++u)
        for (v = 0; v < BN_W; ++v) {
            double a = 0, b = 0, p;
            int fu = (int)u > BN_W / 2 ? (int)u - BN_W : (int)u, fv = (int)v > BN_W / 2 ? (int)v - BN_W : (int)v;
            for (py = 0; py < BN_W; ++py) {
                double ang = -2.0 * 3.14159265358979323846 * v * py / BN_W, c = cos(ang), sn = sin(ang);
                a += re[py * BN_W + u] * c - im[py * BN_W + u] * sn;
                b += re[py * BN_W + u] * sn + im[py * BN_W + u] * c;
            }
            if (u == 0 && v == 0) continue;
            p = a * a + b * b;
            if (fu * fu + fv * fv < (BN_W / 8) * (BN_W / 8)) { lo += p; ++nlo; }
            else { hi += p; ++nhi; }
        }
    return (lo / nlo) / (hi / nhi);
}

static void test_blue_noise(void)
{
    static const ss_kind ks[] = {SS_SOBOL, SS_PMJ02};
    size_t t;
    for (t = 0; t < 2; ++t) {
        static const uint32_t spps[] = {1, 4, 16};
        size_t u;
        uint32_t *xy = (uint32_t *)malloc(8u * 64), px, py, d, bad = 0;
        ss_sampler s;
        if (!ss_kind_available(ks[t])) continue;
        ss_sampler_init(&s, ks[t], 64, 3, SS_SAMPLER_BLUE_NOISE);
        for (py = 0; py < 4; ++py)
            for (px = 0; px < 4; ++px)
                for (d = 0; d < 5; ++d) {
                    slot_points(&s, px * 1000u + 3, py * 77u, d, 0, 64, xy);
                    bad += !is_net(xy, 64, 6);
                    slot_points(&s, px, py, d, 64u * 5u, 64, xy); /* round 5 */
                    bad += !is_net(xy, 64, 6);
                }
        CHECK(bad == 0, "%s blue noise: every pixel's 64 samples a (0,6,2)-net in every slot and round (%u not)",
              ss_kind_name(ks[t]), bad);
        ss_sampler_release(&s);
        /* the 4 pixels of an aligned 2 x 2 square together: a (0,8,2)-net of 256 (1 spp x 4 ... 64 x 4) */
        ss_sampler_init(&s, ks[t], 64, 3, SS_SAMPLER_BLUE_NOISE);
        {
            uint32_t *q = (uint32_t *)malloc(8u * 256), c;
            for (bad = 0, d = 0; d < 4; ++d) {
                for (c = 0; c < 4; ++c) slot_points(&s, 10 + (c & 1), 20 + (c >> 1), d, 0, 64, q + 128 * c);
                bad += !is_net(q, 256, 8);
            }
            CHECK(bad == 0, "%s blue noise: a 2x2 square of pixels is one (0,8,2)-net (%u not)", ss_kind_name(ks[t]), bad);
            /* frames (frame f: samples 64 f .. 64 f + 63): each frame's 2x2 squares are one net
               too, and a pixel's first 64 2^c samples one (0, 6 + c, 2)-net (c <= 4: the
               frames accumulate like one pattern of all their samples) */
            for (bad = 0, d = 0; d < 3; ++d) {
                uint32_t f;
                for (f = 1; f < 12u; f += 5u) {
                    for (c = 0; c < 4; ++c) slot_points(&s, 10 + (c & 1), 20 + (c >> 1), d, 64u * f, 64, q + 128 * c);
                    bad += !is_net(q, 256, 8);
                }
            }
            CHECK(bad == 0, "%s blue noise: frames 1, 6, 11: a 2x2 square of pixels is one (0,8,2)-net (%u not)",
                  ss_kind_name(ks[t]), bad);
            free(q);
        }
        {
            uint32_t *q = (uint32_t *)malloc(8u * 1024), c;
            for (bad = 0, d = 0; d < 3; ++d)
                for (c = 0; c <= 4u; ++c) {
                    uint32_t cnt = 64u << c;
                    slot_points(&s, 7u + 3u * c, 5u + c, d, 0, cnt, q);
                    bad += !is_net(q, cnt, 6u + c);
                }
            CHECK(bad == 0, "%s blue noise: a pixel's first 64 2^c samples are a (0,6+c,2)-net, c = 0 .. 4 (%u not)",
                  ss_kind_name(ks[t]), bad);
            free(q);
        }
        ss_sampler_release(&s);
        for (u = 0; u < 3; ++u) {
            double r0 = 0, r1 = 0;
            uint32_t sd;
            for (sd = 0; sd < 2; ++sd) {
                r0 += bn_ratio(ks[t], spps[u], 0, 100 + sd);
                r1 += bn_ratio(ks[t], spps[u], SS_SAMPLER_BLUE_NOISE, 100 + sd);
            }
            printf("%s spp %u: low/high error power %.3f without, %.3f with blue noise: ratio %.3f\n",
                   ss_kind_name(ks[t]), spps[u], r0 / 2, r1 / 2, r1 / r0);
            CHECK(r1 / r0 <= 0.5, "%s spp %u: blue noise moves the error to high frequencies (ratio %.3f <= 0.5)",
                  ss_kind_name(ks[t]), spps[u], r1 / r0);
        }
        free(xy);
    }
}

/* Warps: domain, unit length, and on the 256 x 256 midpoint grid of the square (a quadrature
   exact to about 1e-5 for these smooth maps, 1.3e-4 for the cosine's E[z] with its square
   root at the rim, so each moment is checked to 3e-4, and a wrong map misses by more): the
   exact first and second moments of each target density and its counts by quadrant (octant,
   sub-triangle), which a warp that leaves part of its domain unreached fails. Disk and cosine
   hemisphere (x, y uniform on the disk): E[x] = E[y] = E[xy] = 0, E[x^2] = E[y^2] = 1/4,
   cosine's E[z] = 2/3, E[z^2] = 1/2. Uniform hemisphere: E[x] = E[y] = 0, E[x^2] = E[y^2] =
   E[z^2] = 1/3, E[z] = 1/2. Sphere: E[x] = E[y] = E[z] = 0, E[x^2] = E[y^2] = E[z^2] = 1/3.
   Triangle (Dirichlet(1,1,1) barycentrics): E[b0] = E[b1] = 1/3, E[b0^2] = E[b1^2] = 1/6,
   E[b0 b1] = 1/12. */
enum { W_DISK, W_COS, W_HEMI, W_SPHERE, W_TRI, W_COUNT };
static const char *const warp_names[W_COUNT] = {"concentric disk", "cosine hemisphere", "uniform hemisphere",
                                                "uniform sphere", "triangle"};

/* the warp w at u: the point (2 or 3 coordinates) into p */
static void warp_at(int w, const float u[2], float p[3])
{
    p[2] = 0.0f;
    switch (w) {
    case W_DISK: ss_disk_concentric(u, p); break;
    case W_COS: ss_hemisphere_cosine(u, p); break;
    case W_HEMI: ss_hemisphere_uniform(u, p); break;
    case W_SPHERE: ss_sphere_uniform(u, p); break;
    default: ss_triangle_uniform(u, p); break;
    }
}

static void test_warp_moments(void)
{
    /* expected: E[x], E[y], E[z], E[x^2], E[y^2], E[z^2], E[xy] (triangle: x = b0, y = b1) */
    static const double ex[W_COUNT][7] = {
        {0, 0, 0, 0.25, 0.25, 0, 0},
        {0, 0, 2.0 / 3.0, 0.25, 0.25, 0.5, 0},
        {0, 0, 0.5, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 0},
        {0, 0, 0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 0},
        {1.0 / 3.0, 1.0 / 3.0, 0, 1.0 / 6.0, 1.0 / 6.0, 0, 1.0 / 12.0}};
    static const char *const mname[7] = {"E[x]", "E[y]", "E[z]", "E[x^2]", "E[y^2]", "E[z^2]", "E[xy]"};
    const uint32_t g = 256, n = g * g;
    int w;
    for (w = 0; w < W_COUNT; ++w) {
        double m[7] = {0, 0, 0, 0, 0, 0, 0}, cell[8] = {0, 0, 0, 0, 0, 0, 0, 0}, worst = 0;
        uint32_t i, bad = 0, ncell = w == W_SPHERE ? 8u : 4u, c;
        int q, wq = 0;
        for (i = 0; i < n; ++i) {
            float u[2], p[3];
            double x, y, z;
            u[0] = ((float)(i % g) + 0.5f) / (float)g;
            u[1] = ((float)(i / g) + 0.5f) / (float)g;
            warp_at(w, u, p);
            x = p[0];
            y = p[1];
            z = p[2];
            if (w == W_TRI) {
                bad += !(x >= 0 && y >= 0 && x + y <= 1);
                /* the 4 sub-triangles of the midpoint subdivision: b0 > 1/2, b1 > 1/2,
                   b2 > 1/2, and the middle one */
                cell[x > 0.5 ? 0 : y > 0.5 ? 1 : x + y < 0.5 ? 2 : 3] += 1;
            } else {
                if (w == W_DISK)
                    bad += !(x * x + y * y <= 1.0 + 1e-6);
                else
                    bad += fabs(sqrt(x * x + y * y + z * z) - 1.0) > 2e-6 || (w != W_SPHERE && z < 0);
                cell[(x >= 0) + 2 * (y >= 0) + 4 * (w == W_SPHERE && z >= 0)] += 1;
            }
            m[0] += x;
            m[1] += y;
            m[2] += z;
            m[3] += x * x;
            m[4] += y * y;
            m[5] += z * z;
            m[6] += x * y;
        }
        CHECK(bad == 0, "%s: every point in the domain%s (%u not)", warp_names[w],
              w == W_DISK || w == W_TRI ? "" : ", of unit length", bad);
        for (q = 0; q < 7; ++q) {
            double d = fabs(m[q] / n - ex[w][q]);
            if (d > worst) {
                worst = d;
                wq = q;
            }
        }
        CHECK(worst < 3e-4, "%s: E[x], E[y], E[z], E[x^2], E[y^2], E[z^2], E[xy] exact (worst %s = %.6f, expected %.6f)",
              warp_names[w], mname[wq], m[wq] / n, ex[w][wq]);
        /* each quadrant (octant, sub-triangle) an equal share: the midpoint grid splits them
           exactly but for the cells a boundary crosses (at most a row of g) */
        for (bad = 0, c = 0; c < ncell; ++c) bad += fabs(cell[c] - (double)n / ncell) > g;
        CHECK(bad == 0, "%s: each of the %u %s holds 1/%u (%.0f %.0f %.0f %.0f%s of %u)", warp_names[w], ncell,
              w == W_TRI ? "sub-triangles" : w == W_SPHERE ? "octants" : "quadrants", ncell, cell[0], cell[1],
              cell[2], cell[3], w == W_SPHERE ? " ..." : "", n);
    }
    /* the disk's radius 1/2 holds a quarter; the pdfs against 1/pi, cos/pi, 1/(2 pi), 1/(4 pi) */
    {
        uint32_t i, inner = 0;
        for (i = 0; i < n; ++i) {
            float u[2], p[2];
            u[0] = ((float)(i % g) + 0.5f) / (float)g;
            u[1] = ((float)(i / g) + 0.5f) / (float)g;
            ss_disk_concentric(u, p);
            inner += p[0] * p[0] + p[1] * p[1] < 0.25f;
        }
        CHECK(fabs((double)inner / n - 0.25) < 0.002, "concentric disk: radius 1/2 holds a quarter (%.4f)",
              (double)inner / n);
    }
    CHECK(fabs(ss_disk_concentric_pdf() - 1.0 / 3.14159265358979) < 1e-6 &&
              fabs(ss_hemisphere_cosine_pdf(0.5f) - 0.5 / 3.14159265358979) < 1e-6 && ss_hemisphere_cosine_pdf(-0.1f) == 0.0f &&
              fabs(ss_hemisphere_uniform_pdf() - 0.5 / 3.14159265358979) < 1e-6 &&
              fabs(ss_sphere_uniform_pdf() - 0.25 / 3.14159265358979) < 1e-6,
          "warp densities");
}

/* Strata kept: where the warp puts each of the S x S strata of the square, measured on the
   warp's output. Each stratum's boundary (E points an edge, the right and top edges of the
   square at 1 - 2^-24) goes through the warp to a closed polygon. Checks: every point of the
   domain lies in exactly one image (the images tile it: no overlap, no gap); each image holds
   1/S^2 of the points of a Fibonacci lattice of the domain to within 0.5% (its share of the
   area: the lattice's error is about 0.2% on the disk, 0.1% on the triangle, and a warp a
   percent off equal area fails); each image is one 4-connected piece of the G x G pixel
   centres; the warp's values at points inside each stratum lie inside its own image. For the
   disk also the concentric property: a stratum in the k-th square ring of the square (k = 0
   inner) maps inside the annulus k/2 <= r <= (k+1)/2. */
#define SI_S 4u
#define SI_E 64u
#define SI_G 251
struct si_poly {
    double v[2 * 4 * SI_E];
    double lo[2], hi[2];
};

/* crossing number of the ray from (x, y) towards +x with the polygon: each edge taken with
   its endpoints in a fixed order, so two polygons that share an edge decide alike */
static int si_inside(const struct si_poly *pg, double x, double y)
{
    uint32_t e, m = 4u * SI_E;
    int in = 0;
    if (x < pg->lo[0] || x > pg->hi[0] || y < pg->lo[1] || y > pg->hi[1]) return 0;
    for (e = 0; e < m; ++e) {
        const double *a = pg->v + 2u * e, *b = pg->v + 2u * ((e + 1u) % m);
        if (a[1] > b[1] || (a[1] == b[1] && a[0] > b[0])) {
            const double *t = a;
            a = b;
            b = t;
        }
        if ((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in ^= 1;
    }
    return in;
}

/* inside the warp's domain (the disk's rim less 1e-5, below the polygons' chords' sagitta) */
static int si_domain(int w, double x, double y)
{
    return w == W_DISK ? x * x + y * y < 1.0 - 1e-5 : x > 0.0 && y > 0.0 && x + y < 1.0;
}

static void si_point(int w, double u0, double u1, double *q)
{
    float u[2], p[3];
    u[0] = (float)u0;
    u[1] = (float)u1;
    warp_at(w, u, p);
    q[0] = p[0];
    q[1] = p[1];
}

static void check_stratum_images(int w)
{
    const double top = 1.0 - 1.0 / 16777216.0, lo = w == W_DISK ? -1.0 : 0.0, hi = 1.0;
    struct si_poly *pg = (struct si_poly *)malloc(SI_S * SI_S * sizeof *pg);
    signed char *lab = (signed char *)malloc((size_t)SI_G * SI_G);
    int *stack = (int *)malloc(sizeof(int) * SI_G * SI_G);
    uint32_t c, i, j, cnt[SI_S * SI_S], npix[SI_S * SI_S], dom = 0, multi = 0, none = 0, uneven = 0, pieces = 0, stray = 0, ring = 0;
    double worst = 0.0;
    if (!pg || !lab || !stack) {
        CHECK(0, "stratum images: out of memory");
        free(pg);
        free(lab);
        free(stack);
        return;
    }
    for (c = 0; c < SI_S * SI_S; ++c) {
        double x0 = (double)(c % SI_S) / SI_S, y0 = (double)(c / SI_S) / SI_S;
        double x1 = c % SI_S == SI_S - 1u ? top : (double)(c % SI_S + 1u) / SI_S;
        double y1 = c / SI_S == SI_S - 1u ? top : (double)(c / SI_S + 1u) / SI_S;
        struct si_poly *p = pg + c;
        p->lo[0] = p->lo[1] = 1e9;
        p->hi[0] = p->hi[1] = -1e9;
        for (i = 0; i < SI_E; ++i) {
            double t = (double)i / SI_E, *q = p->v + 2u * i;
            si_point(w, x0 + t * (x1 - x0), y0, q);
            si_point(w, x1, y0 + t * (y1 - y0), q + 2u * SI_E);
            si_point(w, x1 - t * (x1 - x0), y1, q + 4u * SI_E);
            si_point(w, x0, y1 - t * (y1 - y0), q + 6u * SI_E);
        }
        for (i = 0; i < 4u * SI_E; ++i)
            for (j = 0; j < 2u; ++j) {
                if (p->v[2 * i + j] < p->lo[j]) p->lo[j] = p->v[2 * i + j];
                if (p->v[2 * i + j] > p->hi[j]) p->hi[j] = p->v[2 * i + j];
            }
        cnt[c] = npix[c] = 0;
    }
    /* the areas: the points of a Fibonacci lattice of the output box (F_25 = 75025 points,
       rows k / F_25, columns frac(k F_24 / F_25): no row or column lines up with the images'
       straight edges, as a pixel grid's would) counted in each image */
    for (i = 0; i < 75025u; ++i) {
        double x = lo + (hi - lo) * (i + 0.5) / 75025.0;
        double y = lo + (hi - lo) * (((i * 46368ull) % 75025u) + 0.5) / 75025.0;
        uint32_t k = 0, which = 0;
        if (!si_domain(w, x, y)) continue;
        ++dom;
        for (c = 0; c < SI_S * SI_S; ++c)
            if (si_inside(pg + c, x, y)) {
                ++k;
                which = c;
            }
        if (k == 1) ++cnt[which];
        multi += k > 1;
        none += k == 0;
    }
    /* the pixel centres for the pieces: -1 outside the domain, else the image holding it */
    for (j = 0; j < (uint32_t)SI_G; ++j)
        for (i = 0; i < (uint32_t)SI_G; ++i) {
            double x = lo + (hi - lo) * (i + 0.5) / SI_G, y = lo + (hi - lo) * (j + 0.5) / SI_G;
            uint32_t k = 0, which = 0;
            lab[j * SI_G + i] = -1;
            if (!si_domain(w, x, y)) continue;
            for (c = 0; c < SI_S * SI_S; ++c)
                if (si_inside(pg + c, x, y)) {
                    ++k;
                    which = c;
                }
            if (k == 1) {
                lab[j * SI_G + i] = (signed char)which;
                ++npix[which];
            }
            multi += k > 1;
            none += k == 0;
        }
    CHECK(multi == 0 && none == 0, "%s: the images of the %u strata tile the domain (%u points in two, %u in none)",
          warp_names[w], SI_S * SI_S, multi, none);
    for (c = 0; c < SI_S * SI_S; ++c) {
        double d = fabs(cnt[c] * (double)(SI_S * SI_S) / dom - 1.0);
        if (d > worst) worst = d;
        uneven += d > 0.005;
    }
    CHECK(uneven == 0, "%s: each stratum's image holds 1/%u of the domain to 0.5%% (worst off by %.2f%%)", warp_names[w],
          SI_S * SI_S, 100.0 * worst);
    /* one piece: a flood fill from the image's first centre reaches all its centres */
    for (c = 0; c < SI_S * SI_S; ++c) {
        uint32_t seen = 0;
        int sp = 0, first = -1, k;
        for (k = 0; k < SI_G * SI_G && first < 0; ++k)
            if (lab[k] == (signed char)c) first = k;
        if (first < 0) {
            ++pieces;
            continue;
        }
        lab[first] = (signed char)(c + 64u);
        stack[sp++] = first;
        while (sp > 0) {
            int at = stack[--sp], d;
            ++seen;
            for (d = 0; d < 4; ++d) {
                int nx = at % SI_G + (d == 0) - (d == 1), ny = at / SI_G + (d == 2) - (d == 3);
                if (nx < 0 || ny < 0 || nx >= SI_G || ny >= SI_G || lab[ny * SI_G + nx] != (signed char)c) continue;
                lab[ny * SI_G + nx] = (signed char)(c + 64u);
                stack[sp++] = ny * SI_G + nx;
            }
        }
        pieces += seen != npix[c];
    }
    CHECK(pieces == 0, "%s: each stratum's image is one piece (%u are not)", warp_names[w], pieces);
    /* the warp's values inside each stratum fall inside its image */
    for (c = 0; c < SI_S * SI_S; ++c)
        for (j = 0; j < 32u; ++j)
            for (i = 0; i < 32u; ++i) {
                double q[2];
                si_point(w, ((c % SI_S) + (i + 0.5) / 32.0) / SI_S, ((c / SI_S) + (j + 0.5) / 32.0) / SI_S, q);
                stray += !si_inside(pg + c, q[0], q[1]);
                if (w == W_DISK) {
                    /* square ring k of the 4 x 4 strata: max(|2u - 1|) in [k/2, (k+1)/2] */
                    uint32_t cx = c % SI_S, cy = c / SI_S;
                    uint32_t kx = cx < SI_S / 2u ? SI_S / 2u - 1u - cx : cx - SI_S / 2u;
                    uint32_t ky = cy < SI_S / 2u ? SI_S / 2u - 1u - cy : cy - SI_S / 2u, k = kx > ky ? kx : ky;
                    double r = sqrt(q[0] * q[0] + q[1] * q[1]);
                    ring += r < k / 2.0 - 1e-6 || r > (k + 1) / 2.0 + 1e-6;
                }
            }
    CHECK(stray == 0, "%s: each stratum's points lie inside its image (%u of %u do not)", warp_names[w], stray,
          SI_S * SI_S * 1024u);
    if (w == W_DISK)
        CHECK(ring == 0, "%s: the strata of each square ring map into its annulus (%u points outside)", warp_names[w],
              ring);
    free(pg);
    free(lab);
    free(stack);
}

/* Continuity: where a warp is made of pieces (the disk's wedges meet on the diagonals, the
   triangle's shears on the diagonal, the azimuth's quarter turns at u1 = k/4 and its turn from
   u1 -> 1 back to 0), they must meet. Each map has bounded derivatives (the disk |dp/du0|,
   |dp/du1| <= 2 sqrt(1 + (pi/4)^2) < 2.6, the triangle 1, the azimuth of the hemisphere and
   sphere 2 pi, their heights not Lipschitz at the poles, so only u1 is stepped there), so two
   points h = 2^-18 apart map within L h (plus 1e-6 of float rounding): checked from each point
   of the 512 x 512 midpoint grid, whose diagonal points lie on the seams; a seam that is off
   by 1e-5 fails. */
static void test_warp_continuity(void)
{
    static const int ws[4] = {W_DISK, W_TRI, W_HEMI, W_SPHERE};
    static const double lip[4] = {2.6, 1.0, 6.2832, 6.2832};
    const float h = 1.0f / 262144.0f;
    int t;
    for (t = 0; t < 4; ++t) {
        uint32_t i, j, bad = 0, dir;
        double worst = 0.0;
        for (j = 0; j < 513u; ++j)
            for (i = 0; i < 512u; ++i)
                for (dir = ws[t] == W_DISK || ws[t] == W_TRI ? 0u : 1u; dir < 2u; ++dir) {
                    /* j = 512: from just below u1 = 1 across the wrap to u1 = 0 */
                    float u[2], v[2], p[3], q[3];
                    double d;
                    u[0] = ((float)i + 0.5f) / 512.0f;
                    u[1] = j < 512u ? ((float)j + 0.5f) / 512.0f : 1.0f - h;
                    if (j == 512u && dir == 0u) continue;
                    v[0] = u[0] + (dir == 0u ? h : 0.0f);
                    v[1] = j < 512u ? u[1] + (dir == 1u ? h : 0.0f) : 0.0f;
                    if (j == 512u && ws[t] != W_HEMI && ws[t] != W_SPHERE) continue;
                    warp_at(ws[t], u, p);
                    warp_at(ws[t], v, q);
                    d = sqrt(((double)p[0] - q[0]) * ((double)p[0] - q[0]) + ((double)p[1] - q[1]) * ((double)p[1] - q[1]) +
                             ((double)p[2] - q[2]) * ((double)p[2] - q[2]));
                    if (d / h > worst) worst = d / h;
                    bad += d > lip[t] * h + 1e-6;
                }
        CHECK(bad == 0, "%s: continuous across its seams: points 2^-18 apart map within %.1f x that (%u do not; worst %.2f x)",
              warp_names[ws[t]], lip[t], bad, worst);
    }
}

static void test_warps(void)
{
    test_warp_moments();
    test_warp_continuity();
    check_stratum_images(W_DISK);
    check_stratum_images(W_TRI);
    /* the disk is continuous at the wedge boundaries and the edge maps to the circle */
    {
        float u[2] = {1.0f - 1.0f / 16777216.0f, 0.5f}, p[2];
        ss_disk_concentric(u, p);
        CHECK(fabs(p[0] - 1.0f) < 1e-6 && fabs(p[1]) < 1e-6, "disk: the right edge goes to (1, 0)");
        u[0] = 0.5f;
        u[1] = 0.5f;
        ss_disk_concentric(u, p);
        CHECK(p[0] == 0.0f && p[1] == 0.0f, "disk: the centre goes to the centre");
    }
}

/* Pixel seeding, for every kind, without and (where the kind takes it) with blue noise: the
   pixels (x, 0) and (x, 1) get different words in every sample and slot (and so do (0, y) and
   (1, y)); the 64 pixels of an 8 x 8 block all differ; and a renderer that goes back and forth
   between two pixels (x, 0) and (x, 1) between samples gets the same words as one that
   finishes each pixel first. Without blue noise, ss_sampler_pixel_seed too differs between
   (x, 0) and (x, 1). (test_gl also catches a pixel seed that drops y, against the GLSL, but
   only where a GL library is present.) */
static void test_pixel_seeds(void)
{
    static const uint32_t idx[3] = {0, 5, 15};
    uint32_t k;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        unsigned flags;
        if (!ss_kind_available((ss_kind)k)) continue;
        for (flags = 0; flags <= SS_SAMPLER_BLUE_NOISE; flags += SS_SAMPLER_BLUE_NOISE) {
            uint32_t sig[64][18], p, q, t, d, x, y, same = 0, dup = 0, moved = 0, seeds = 0;
            ss_sampler s;
            int r = ss_sampler_init(&s, (ss_kind)k, 16, 7, flags);
            if (flags && r == SS_ERR_UNSUPPORTED) {
                ss_sampler_release(&s);
                continue;
            }
            CHECK(r == SS_OK, "%s%s: init at 16 spp", ss_kind_name((ss_kind)k), flags ? " (blue noise)" : "");
            /* pixel by pixel: samples 0, 5, 15, slots 0 .. 2 */
            for (p = 0; p < 64u; ++p)
                for (t = 0; t < 3u; ++t) {
                    ss_start_pixel_sample(&s, p % 8u, p / 8u, idx[t]);
                    for (d = 0; d < 3u; ++d) ss_get2u(&s, sig[p] + 6u * t + 2u * d);
                }
            /* back and forth between (x, 0) and (x, 1) */
            for (x = 0; x < 8u; ++x)
                for (t = 0; t < 3u; ++t)
                    for (y = 0; y < 2u; ++y) {
                        ss_start_pixel_sample(&s, x, y, idx[t]);
                        for (d = 0; d < 3u; ++d) {
                            uint32_t o[2];
                            ss_get2u(&s, o);
                            moved += o[0] != sig[8u * y + x][6u * t + 2u * d] || o[1] != sig[8u * y + x][6u * t + 2u * d + 1u];
                        }
                    }
            for (x = 0; x < 8u; ++x) {
                for (t = 0; t < 18u; t += 2u) {
                    same += sig[x][t] == sig[8u + x][t] && sig[x][t + 1u] == sig[8u + x][t + 1u];
                    same += sig[8u * x][t] == sig[8u * x + 1u][t] && sig[8u * x][t + 1u] == sig[8u * x + 1u][t + 1u];
                }
                if (!flags) seeds += ss_sampler_pixel_seed(&s, x, 0, 0) == ss_sampler_pixel_seed(&s, x, 1, 0);
            }
            for (p = 0; p < 64u; ++p)
                for (q = p + 1u; q < 64u; ++q) dup += memcmp(sig[p], sig[q], sizeof sig[p]) == 0;
            CHECK(same == 0 && dup == 0 && seeds == 0,
                  "%s%s: pixels (x, 0), (x, 1) differ in every sample and slot (%u points alike, %u seeds), the 8 x 8 block's "
                  "pixels all differ (%u alike)",
                  ss_kind_name((ss_kind)k), flags ? " (blue noise)" : "", same, seeds, dup);
            CHECK(moved == 0, "%s%s: going back and forth between two pixels gives each its own samples (%u differ)",
                  ss_kind_name((ss_kind)k), flags ? " (blue noise)" : "", moved);
            ss_sampler_release(&s);
        }
    }
}

/* two samplers in turn give what each gives alone: no shared state */
static void test_independence(void)
{
    ss_sampler a, b, c;
    uint32_t i, d, bad = 0;
    ss_sampler_init(&a, SS_PMJ02, 64, 1, 0);
    ss_sampler_init(&b, SS_MULTIJITTERED, 64, 2, 0);
    ss_sampler_init(&c, SS_PMJ02, 64, 1, 0);
    for (i = 0; i < 500; ++i) {
        ss_start_pixel_sample(&a, i % 9, i % 4, i);
        ss_start_pixel_sample(&b, i % 5, 0, i);
        for (d = 0; d < 12; ++d) {
            uint32_t p[2], q[2], r[2];
            ss_get2u(&a, p);
            ss_get2u(&b, q);
            (void)q;
            ss_start_pixel_sample(&c, i % 9, i % 4, i);
            {
                uint32_t e;
                for (e = 0; e <= d; ++e) ss_get2u(&c, r);
            }
            bad += p[0] != r[0] || p[1] != r[1];
        }
    }
    CHECK(bad == 0, "interleaved samplers are independent (%u differ)", bad);
    ss_sampler_release(&a);
    ss_sampler_release(&b);
    ss_sampler_release(&c);
}


/* ---- doubles, 1D strata, reseeding, names (the gets a renderer needs) ------------------ */

/* The 2D and 1D gets in words, floats and doubles are one value: the double is the word over
   2^32 exactly, the float its top 24 bits. Three samplers of the same arguments, walked the
   same way, one per representation. */
static void test_doubles(void)
{
    uint32_t k, bad = 0, n = 0;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        ss_sampler a, b, c;
        uint32_t i, d;
        if (ss_sampler_init(&a, (ss_kind)k, 16, 3, 0) != SS_OK) continue;
        ss_sampler_init(&b, (ss_kind)k, 16, 3, 0);
        ss_sampler_init(&c, (ss_kind)k, 16, 3, 0);
        for (i = 0; i < 40; ++i) {
            ss_start_pixel_sample(&a, 2, 5, i);
            ss_start_pixel_sample(&b, 2, 5, i);
            ss_start_pixel_sample(&c, 2, 5, i);
            for (d = 0; d < 12; ++d) {
                if (d % 3 == 2) { /* a 1D slot */
                    uint32_t u = ss_get1u(&a);
                    double x = ss_get1d(&b);
                    float f = ss_get1f(&c);
                    bad += x != (double)u / 4294967296.0 || f != (float)(u >> 8) / 16777216.0f;
                } else {
                    uint32_t u[2];
                    double x[2];
                    float f[2];
                    ss_get2u(&a, u);
                    ss_get2d(&b, x);
                    ss_get2f(&c, f);
                    bad += x[0] != (double)u[0] / 4294967296.0 || x[1] != (double)u[1] / 4294967296.0;
                    bad += f[0] != (float)(u[0] >> 8) / 16777216.0f || f[1] != (float)(u[1] >> 8) / 16777216.0f;
                    bad += x[0] >= 1.0 || x[1] >= 1.0;
                }
                ++n;
            }
        }
        ss_sampler_release(&a);
        ss_sampler_release(&b);
        ss_sampler_release(&c);
    }
    CHECK(bad == 0 && n > 0, "ss_get2d / ss_get1d are the words over 2^32, ss_get*f their top 24 bits (%u of %u)", bad, n);
    {
        ss_sampler *z = NULL;
        double x[2] = {1, 1};
        ss_get2d(z, x);
        CHECK(x[0] == 0.0 && x[1] == 0.0 && ss_get1d(z) == 0.0 && ss_get1u(z) == 0u, "NULL sampler: zeros");
    }
}

/* The 1D slot's interval among spp (exact: the word's top bits times spp) */
static uint32_t interval_of(uint32_t u, uint32_t spp)
{
    return (uint32_t)(((uint64_t)u * spp) >> 32);
}

/* 1D gets: over each round of spp samples one value per 1/spp interval, every kind but random,
   in slots at any place among 2D gets, pixels and seeds apart; for a sequence at spp = 2^m
   every aligned block of 2^j samples (j <= m + 2, up to four times spp) one per 1/2^j
   interval; random's 1D get is its slot's x; two 1D slots are different orders. */
static void test_1d_strata(void)
{
    static const uint32_t spps[] = {1, 2, 3, 16, 64, 100, 256};
    uint32_t k, a, bad = 0, runs = 0, badseq = 0, badrnd = 0, same = 0;
    unsigned char *seen = (unsigned char *)malloc(1024);
    uint32_t *v = (uint32_t *)malloc(sizeof(uint32_t) * 4 * 256 * 3);
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k)
        for (a = 0; a < sizeof spps / sizeof spps[0]; ++a) {
            uint32_t spp = spps[a], i, t, r, pix;
            int seq = ss_kind_progressive((ss_kind)k) && (spp & (spp - 1u)) == 0u;
            ss_sampler s, w;
            if (ss_sampler_init(&s, (ss_kind)k, spp, 11u + a, 0) != SS_OK) continue;
            ss_sampler_init(&w, (ss_kind)k, spp, 11u + a, 0);
            for (pix = 0; pix < 2; ++pix)
                /* slots 0, 2 and 5 are 1D: before, between and after 2D gets */
                for (i = 0; i < 4u * spp; ++i) {
                    float f[2];
                    uint32_t u2[2];
                    ss_start_pixel_sample(&s, 7u * pix, 3u + pix, i);
                    v[3u * i] = ss_get1u(&s);
                    ss_get2f(&s, f);
                    v[3u * i + 1u] = ss_get1u(&s);
                    ss_get2f(&s, f);
                    ss_get2f(&s, f);
                    v[3u * i + 2u] = ss_get1u(&s);
                    if (k == (uint32_t)SS_RANDOM) { /* random: the slot's x */
                        ss_start_pixel_sample(&w, 7u * pix, 3u + pix, i);
                        ss_get2u(&w, u2);
                        badrnd += u2[0] != v[3u * i];
                    }
                    (void)t;
                }
            if (k != (uint32_t)SS_RANDOM) {
                for (pix = 0; pix < 3u; ++pix) /* (the last pixel's values: each slot) */
                    for (r = 0; r < 4u; ++r) {
                        uint32_t dup = 0;
                        memset(seen, 0, spp);
                        for (i = 0; i < spp; ++i) dup += seen[interval_of(v[3u * (r * spp + i) + pix], spp)]++ != 0;
                        bad += dup != 0;
                        ++runs;
                    }
                if (seq) { /* aligned blocks of 2^j of the first 4 spp samples */
                    uint32_t j, b0;
                    for (j = 0; (1u << j) <= 4u * spp; ++j)
                        for (b0 = 0; b0 < 4u * spp; b0 += 1u << j)
                            for (pix = 0; pix < 3u; ++pix) {
                                memset(seen, 0, 1u << j);
                                for (i = b0; i < b0 + (1u << j); ++i)
                                    badseq += seen[interval_of(v[3u * i + pix], 1u << j)]++ != 0;
                            }
                }
                if (spp >= 16) { /* slots 0 and 2 are not the same order */
                    uint32_t eq = 0;
                    for (i = 0; i < spp; ++i) eq += interval_of(v[3u * i], spp) == interval_of(v[3u * i + 1u], spp);
                    same += eq == spp;
                }
            }
            ss_sampler_release(&s);
            ss_sampler_release(&w);
        }
    CHECK(bad == 0 && runs > 0, "1D gets: one value per 1/spp interval per round, every kind but random, any slot (%u of %u runs)", bad, runs);
    CHECK(badseq == 0, "1D gets of a sequence at spp = 2^m: every aligned power-of-two block stratified, past spp (%u)", badseq);
    CHECK(badrnd == 0, "1D gets of random: the slot's x (%u)", badrnd);
    CHECK(same == 0, "1D gets: two slots are two orders (%u alike)", same);
    /* blue noise: the slot's x, which the block's net stratifies */
    {
        ss_sampler s, w;
        uint32_t i, u[2], b = 0;
        ss_sampler_init(&s, SS_SOBOL, 16, 5, SS_SAMPLER_BLUE_NOISE);
        ss_sampler_init(&w, SS_SOBOL, 16, 5, SS_SAMPLER_BLUE_NOISE);
        memset(seen, 0, 16);
        for (i = 0; i < 16; ++i) {
            uint32_t x;
            ss_start_pixel_sample(&s, 3, 4, i);
            ss_start_pixel_sample(&w, 3, 4, i);
            x = ss_get1u(&s);
            ss_get2u(&w, u);
            b += x != u[0] || seen[interval_of(x, 16)]++;
        }
        CHECK(b == 0, "1D gets with blue noise: the slot's x, stratified (%u)", b);
        ss_sampler_release(&s);
        ss_sampler_release(&w);
    }
    free(seen);
    free(v);
}

/* A trace of gets (2D and 1D, several pixels, indices past spp) folded into a hash */
static uint32_t trace(ss_sampler *s, uint32_t spp)
{
    uint32_t h = 0x811c9dc5u, p, i, d, u[2];
    for (p = 0; p < 3; ++p)
        for (i = 0; i < 2u * spp + 3u; ++i) {
            ss_start_pixel_sample(s, 4u * p, p, i);
            for (d = 0; d < 11; ++d) {
                if (d % 4 == 3) {
                    h = (h ^ ss_get1u(s)) * 0x01000193u;
                } else {
                    ss_get2u(s, u);
                    h = (h ^ u[0]) * 0x01000193u;
                    h = (h ^ u[1]) * 0x01000193u;
                }
            }
        }
    return h;
}

/* Bits pinned: every kind's gets (trace: 2D and 1D, three pixels, indices past spp) at 16, 48
   and 64 spp, plain and with the blue-noise flag, folded into one word each, the same on every
   platform, compiler and -O level. A kind added to SS_KIND_LIST has no pins yet (0), so its
   check fails until they are written here; 0 also marks a flag the kind refuses. */
static void test_pinned_bits(void)
{
    static const uint32_t spps[3] = {16, 48, 64};
    static const uint32_t pin[SS_KIND_COUNT][6] = {
        {0xbad6cee8u, 0x00000000u, 0xc2762bd5u, 0x00000000u, 0x489f288eu, 0x00000000u}, /* random */
        {0xc1295bc0u, 0x00000000u, 0x7d2387a3u, 0x00000000u, 0x985b69e8u, 0x00000000u}, /* jittered */
        {0x8b6ab8fdu, 0x00000000u, 0x026df060u, 0x00000000u, 0xd623a550u, 0x00000000u}, /* nrooks */
        {0x989107f8u, 0x00000000u, 0x0b7a9c54u, 0x00000000u, 0xc1803778u, 0x00000000u}, /* mj */
        {0x8f88f8f8u, 0x00000000u, 0x4a66e970u, 0x00000000u, 0x3400bc66u, 0x00000000u}, /* cmj */
        {0xe4ba0757u, 0x00000000u, 0xe05d10f0u, 0x00000000u, 0x4169e0c2u, 0x00000000u}, /* halton */
        {0x3c615b62u, 0x00000000u, 0x38b9838bu, 0x00000000u, 0xf12650d0u, 0x00000000u}, /* hammersley */
        {0x4f699953u, 0x45d00e41u, 0x90e0211eu, 0xce0837f1u, 0x7bbabf06u, 0xad5ada4cu}, /* sobol */
        {0x7a8505c7u, 0x00000000u, 0x85b3410bu, 0x00000000u, 0x84c0255fu, 0x00000000u}, /* pj */
        {0x615ff61eu, 0x00000000u, 0xf923a9c1u, 0x00000000u, 0x29544f1cu, 0x00000000u}, /* pmj */
        {0x6bd9aa8fu, 0x07dbb1c3u, 0xccd79617u, 0x54770b7au, 0x03436414u, 0x06250ebcu}, /* pmj02 */
        {0xe8071590u, 0x00000000u, 0x2fd25a46u, 0x00000000u, 0x80dac8bcu, 0x00000000u}, /* poisson */
        {0x31fae5b4u, 0x00000000u, 0x75a6b3f2u, 0x00000000u, 0x81798e4cu, 0x00000000u}, /* bridson */
        {0x6dc1906fu, 0x00000000u, 0x7e320c87u, 0x00000000u, 0xf8f40647u, 0x00000000u}, /* dartstrat */
        {0x231ab4ccu, 0x00000000u, 0x574267d3u, 0x00000000u, 0xc636c1d7u, 0x00000000u}, /* dartstrat-jittered */
        {0x03c51a5fu, 0x00000000u, 0xf2f04cddu, 0x00000000u, 0xbe3bce31u, 0x00000000u}, /* pmj02bn */
    };
    uint32_t k, t, fl, bad = 0;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k)
        for (t = 0; t < 3u; ++t)
            for (fl = 0; fl < 2u; ++fl) {
                ss_sampler s;
                uint32_t h = 0;
                if (ss_sampler_init(&s, (ss_kind)k, spps[t], 2027u, fl ? SS_SAMPLER_BLUE_NOISE : 0) == SS_OK) {
                    h = trace(&s, spps[t]);
                    ss_sampler_release(&s);
                }
                if (h != pin[k][2u * t + fl]) {
                    printf("  %s spp %u%s: trace 0x%08xu, pinned 0x%08xu\n", ss_kind_name((ss_kind)k), spps[t],
                           fl ? " blue noise" : "", h, pin[k][2u * t + fl]);
                    ++bad;
                }
            }
    CHECK(bad == 0, "every kind's gets pinned at 16, 48 and 64 spp, plain and blue noise (%u differ)", bad);
}

/* ss_sampler_reseed: the samples of a fresh init of that seed, for every kind and both flags,
   after a sampler has been used; no allocation; its errors */
static void test_reseed(void)
{
    static const uint32_t spps[] = {12, 16};
    uint32_t k, a, fl, bad = 0, n = 0, allocs = 0, buf_bad = 0;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k)
        for (a = 0; a < 2; ++a)
            for (fl = 0; fl < 2; ++fl) {
                ss_sampler s, f;
                unsigned long before;
                uint32_t h1, h2;
                if (ss_sampler_init(&s, (ss_kind)k, spps[a], 1, fl ? SS_SAMPLER_BLUE_NOISE : 0) != SS_OK) continue;
                (void)trace(&s, spps[a]);
                before = n_allocs;
                CHECK(ss_sampler_reseed(&s, 0xabcdefu) == SS_OK, "reseed %s", ss_kind_name((ss_kind)k));
                allocs += (uint32_t)(n_allocs - before);
                h1 = trace(&s, spps[a]);
                ss_sampler_init(&f, (ss_kind)k, spps[a], 0xabcdefu, fl ? SS_SAMPLER_BLUE_NOISE : 0);
                h2 = trace(&f, spps[a]);
                bad += h1 != h2;
                ++n;
                ss_sampler_release(&s);
                ss_sampler_release(&f);
            }
    CHECK(bad == 0 && n > 0, "reseed gives a fresh init's samples, every kind, both flags (%u of %u)", bad, n);
    CHECK(allocs == 0, "reseed allocates nothing (%u allocations)", allocs);
    /* in the caller's buffer too */
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        ss_sampler s, f;
        size_t bytes = ss_sampler_buffer_size((ss_kind)k, 16, 0, 4);
        void *buf = bytes ? malloc(bytes) : NULL;
        if (!buf || ss_sampler_init_buffer(&s, (ss_kind)k, 16, 2, 0, buf, bytes) != SS_OK) {
            free(buf);
            continue;
        }
        (void)trace(&s, 16);
        ss_sampler_reseed(&s, 77);
        ss_sampler_init(&f, (ss_kind)k, 16, 77, 0);
        buf_bad += trace(&s, 16) != trace(&f, 16);
        ss_sampler_release(&s);
        ss_sampler_release(&f);
        free(buf);
    }
    CHECK(buf_bad == 0, "reseed of a sampler in the caller's buffer (%u)", buf_bad);
    {
        ss_sampler z;
        memset(&z, 0, sizeof z);
        CHECK(ss_sampler_reseed(NULL, 1) == SS_ERR_NULL && ss_sampler_reseed(&z, 1) == SS_ERR_ARG,
              "reseed: NULL, a sampler never initialised");
        ss_sampler_release(&z); /* a zeroed sampler: release is safe, twice too */
        ss_sampler_release(&z);
        CHECK(ss_get1u(&z) == 0u, "a zeroed sampler's gets give 0");
    }
}

/* ss_sampler_parse: every kind's name, with and without "+bn"; the errors, nothing written */
static void test_parse(void)
{
    uint32_t k, bad = 0;
    ss_kind kind = SS_RANDOM;
    unsigned flags = 9;
    char name[64];
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        const char *nm = ss_kind_name((ss_kind)k);
        if (!nm) continue;
        bad += ss_sampler_parse(nm, &kind, &flags) != SS_OK || kind != (ss_kind)k || flags != 0u;
        snprintf(name, sizeof name, "%s+bn", nm);
        bad += ss_sampler_parse(name, &kind, &flags) != SS_OK || kind != (ss_kind)k || flags != SS_SAMPLER_BLUE_NOISE;
    }
    CHECK(bad == 0, "ss_sampler_parse: every kind's name, and NAME+bn (%u)", bad);
    kind = SS_PJ;
    flags = 5;
    CHECK(ss_sampler_parse("sobol+bn+bn", &kind, &flags) == SS_ERR_ARG &&
              ss_sampler_parse("sobol+", &kind, &flags) == SS_ERR_ARG &&
              ss_sampler_parse("sobol+bnx", &kind, &flags) == SS_ERR_ARG &&
              ss_sampler_parse("sobol+xy", &kind, &flags) == SS_ERR_ARG &&
              ss_sampler_parse("nope", &kind, &flags) == SS_ERR_KIND &&
              ss_sampler_parse("", &kind, &flags) == SS_ERR_KIND &&
              ss_sampler_parse("+bn", &kind, &flags) == SS_ERR_KIND &&
              ss_sampler_parse("sobolsobolsobolsobolsobolsobolsobol", &kind, &flags) == SS_ERR_KIND &&
              ss_sampler_parse(NULL, &kind, &flags) == SS_ERR_NULL &&
              ss_sampler_parse("sobol", NULL, &flags) == SS_ERR_NULL &&
              ss_sampler_parse("sobol", &kind, NULL) == SS_ERR_NULL && kind == SS_PJ && flags == 5u,
          "ss_sampler_parse's errors, nothing written");
}

/* Blue noise at an spp that is not a power of two: every power-of-two prefix of a pixel's
   samples is a net in each slot */
static void test_blue_noise_any_spp(void)
{
    static const uint32_t spps[] = {3, 12, 48, 100};
    uint32_t a, k, bad = 0, n = 0;
    ss_kind kinds[2] = {SS_SOBOL, SS_PMJ02};
    uint32_t *xy = (uint32_t *)malloc(sizeof(uint32_t) * 2 * 128);
    for (k = 0; k < 2; ++k)
        for (a = 0; a < 4; ++a) {
            ss_sampler s;
            uint32_t spp = spps[a], px, d, i, j;
            if (ss_sampler_init(&s, kinds[k], spp, 9, SS_SAMPLER_BLUE_NOISE) != SS_OK) {
                ++bad;
                continue;
            }
            for (px = 0; px < 5; ++px)
                for (d = 0; d < 3; ++d) {
                    for (i = 0; i < spp; ++i) {
                        uint32_t t, u[2];
                        ss_start_pixel_sample(&s, px, 2u * px, i);
                        for (t = 0; t <= d; ++t) ss_get2u(&s, u);
                        xy[2 * i] = u[0];
                        xy[2 * i + 1] = u[1];
                    }
                    for (j = 0; (1u << j) <= spp; ++j) {
                        bad += !is_net(xy, 1u << j, j);
                        ++n;
                    }
                }
            ss_sampler_release(&s);
        }
    free(xy);
    CHECK(bad == 0 && n > 0, "blue noise at any spp: every power-of-two prefix of a pixel a net (%u of %u)", bad, n);
}

/* The double warps: the float maps in double precision (against libm's closed forms to 1e-14,
   the float warps to float precision, unit length), the pdfs the same numbers */
static void test_warps_double(void)
{
    uint32_t i, j, bad = 0, badf = 0;
    double worst = 0;
    for (i = 0; i < 128; ++i)
        for (j = 0; j < 128; ++j) {
            double u[2] = {(i + 0.37) / 128.0, (j + 0.61) / 128.0}, p[3], q[3], z, r, ph, e;
            float uf[2] = {(float)u[0], (float)u[1]}, pf[3];
            int k;
            ss_sphere_uniform_d(u, p);
            z = 1.0 - 2.0 * u[0];
            r = sqrt(1.0 - z * z);
            ph = 2.0 * 3.14159265358979323846 * u[1];
            q[0] = r * cos(ph);
            q[1] = r * sin(ph);
            q[2] = z;
            for (k = 0; k < 3; ++k) {
                e = fabs(p[k] - q[k]);
                if (e > worst) worst = e;
            }
            ss_hemisphere_uniform_d(u, p);
            bad += fabs(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - 1.0) > 1e-14 || p[2] < 0.0;
            ss_hemisphere_cosine_d(u, p);
            bad += fabs(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - 1.0) > 1e-14 || p[2] < 0.0;
            ss_hemisphere_cosine(uf, pf);
            for (k = 0; k < 3; ++k) badf += fabs(p[k] - pf[k]) > 2e-6;
            ss_disk_concentric_d(u, p);
            bad += p[0] * p[0] + p[1] * p[1] >= 1.0;
            ss_disk_concentric(uf, pf);
            badf += fabs(p[0] - pf[0]) > 2e-6 || fabs(p[1] - pf[1]) > 2e-6;
            ss_triangle_uniform_d(u, p);
            bad += p[0] < 0.0 || p[1] < 0.0 || p[0] + p[1] > 1.0;
        }
    CHECK(worst < 1e-14, "ss_sphere_uniform_d against libm: %.3g (< 1e-14)", worst);
    CHECK(bad == 0, "the double warps: unit directions, inside the disk and the triangle (%u)", bad);
    CHECK(badf == 0, "the double warps are the float maps (to float precision: %u)", badf);
    CHECK(ss_disk_concentric_pdf_d() == 1.0 / 3.14159265358979323846 &&
              fabs(ss_hemisphere_cosine_pdf_d(0.5) - 0.5 / 3.14159265358979323846) < 1e-17 &&
              ss_hemisphere_cosine_pdf_d(-0.5) == 0.0 &&
              fabs(ss_hemisphere_uniform_pdf_d() - 0.5 / 3.14159265358979323846) < 1e-17 &&
              fabs(ss_sphere_uniform_pdf_d() - 0.25 / 3.14159265358979323846) < 1e-17,
          "the double pdfs");
}

int main(void)
{
    test_equal_padding();
    test_far_slots();
    test_simd_paths();
    test_strata();
    test_pairing();
    test_errors();
    test_memory();
    test_short_sets();
    test_lazy_patterns();
    test_pool();
    test_blue_noise();
    test_warps();
    test_independence();
    test_pixel_seeds();
    test_doubles();
    test_1d_strata();
    test_reseed();
    test_parse();
    test_blue_noise_any_spp();
    test_warps_double();
    test_pinned_bits();
    return check_done("sampler");
}
