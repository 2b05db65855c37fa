/* QMC family: Owen-scrambled Sobol, scrambled Halton, Hammersley; and the padding of the core
   (ss_sample_u32 / ss_pad_u32) applied to them. Exact properties only: the literal definition
   of the Sobol bits, nets of every shape, Halton grid cells with exact bounds, columns,
   random access = batch, SIMD = portable loop, prefixes, bounds, pinned values, errors. */
#include <stdlib.h>
#include <string.h>
/* an allocator that can be made to fail */
static int fail_alloc;
static void *test_malloc(size_t sz) { return fail_alloc ? NULL : malloc(sz); }
#define STRATSAMP_MALLOC(sz) test_malloc(sz)
#define STRATSAMP_FREE(p) free(p)
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"

/* Pinned outputs (the same on every platform, compiler and -O level). Sobol seed 1, points
   0..3 as x0, y0, x1, y1, ...: for the GPU port to compare against. */
#define PIN_SOBOL                                                                          \
    0x9df85f54u, 0xeee47f15u, 0x397838d7u, 0x717cae01u, 0xd802fa46u, 0x10d472f5u, 0x630996e8u, \
        0x81a8c62fu
#define PIN_SOBOL_SHUF                                                                     \
    0xfd72f484u, 0x75788c16u, 0x4edb834eu, 0xead352a4u, 0x192beeceu, 0x163874d3u, 0xbd4f7db1u, \
        0x87f3bd26u
#define PIN_SOBOL_SUM 0xabfe2ba9u
#define PIN_HALTON_SUM 0xc7fc0caau
#define PIN_HAMMERSLEY_SUM 0xa40c8aedu

#define K16 (1u << 16)

static unsigned char *bitmap; /* scratch of 2^24 bits */

static int bit_set(uint32_t c) /* returns the old bit */
{
    int old = (bitmap[c >> 3] >> (c & 7)) & 1;
    bitmap[c >> 3] |= (unsigned char)(1u << (c & 7));
    return old;
}

static uint32_t top(uint32_t u, uint32_t a) { return a ? u >> (32u - a) : 0u; }

/* 1 when the 2^m points xy[0 .. 2^m - 1] (interleaved fixed point) hold exactly one point in
   every elementary interval of area 2^-m of every shape 2^-a x 2^-(m-a). */
static int is_net(const uint32_t *xy, uint32_t m)
{
    uint32_t a, i, n = 1u << m;
    for (a = 0; a <= m; ++a) {
        memset(bitmap, 0, (n + 7u) / 8u);
        for (i = 0; i < n; ++i)
            if (bit_set((top(xy[2u * i], a) << (m - a)) | top(xy[2u * i + 1u], m - a))) return 0;
    }
    return 1;
}

/* Every power-of-two prefix up to 2^mmax is a net. */
static int prefixes_are_nets(const uint32_t *xy, uint32_t mmax)
{
    uint32_t m;
    for (m = 0; m <= mmax; ++m)
        if (!is_net(xy, m)) return 0;
    return 1;
}

/* The fixed-point words that the float output of ss_generate represents (exactly). */
static void floats_to_fixed(const float *f, uint32_t words, uint32_t *u)
{
    uint32_t i;
    for (i = 0; i < words; ++i) u[i] = (uint32_t)(f[i] * 16777216.0f) << 8;
}

static int in_unit(const float *f, uint32_t words)
{
    uint32_t i;
    for (i = 0; i < words; ++i)
        if (!(f[i] >= 0.0f && f[i] < 1.0f)) return 0;
    return 1;
}

static uint32_t checksum(const uint32_t *w, uint32_t words)
{
    uint32_t h = 0x12345678u, i;
    for (i = 0; i < words; ++i) h = ss_hash(h ^ w[i]) + i;
    return h;
}

/* ---- Sobol --------------------------------------------------------------------------- */

/* The literal definition given to the GPU port. */
static void sobol_literal(uint32_t seed, uint32_t i, int shuffled, uint32_t out[2])
{
    uint32_t V[32], d1 = 0, j;
    V[0] = 0x80000000u;
    for (j = 1; j < 32; ++j) V[j] = V[j - 1] ^ (V[j - 1] >> 1);
    if (shuffled) i = ss_owen(i, ss_key(seed, 2));
    for (j = 0; j < 32; ++j)
        if ((i >> j) & 1u) d1 ^= V[j];
    out[0] = ss_owen(ss_reverse_bits(i), ss_key(seed, 0));
    out[1] = ss_owen(d1, ss_key(seed, 1));
}

static void test_sobol(void)
{
    uint32_t *u = (uint32_t *)malloc(8u * K16), *v = (uint32_t *)malloc(8u * K16);
    uint32_t *w = (uint32_t *)malloc(8u * K16);
    float *f = (float *)malloc(8u * K16);
    uint32_t s, i, bad;
    int sh;

    /* ss__reverse against bit-by-bit reversal */
    for (bad = 0, i = 0; i < 100000; ++i) {
        uint32_t x = i < 32 ? 1u << i : ss_hash(i), r = 0, b;
        for (b = 0; b < 32; ++b) r |= ((x >> b) & 1u) << (31 - b);
        bad += ss__reverse(x) != r;
    }
    CHECK(bad == 0, "ss__reverse reverses the bits (the basis and 100000 values)");

    /* the specified bits, for low and high indices */
    for (sh = 0; sh < 2; ++sh) {
        for (bad = 0, s = 0; s < 8; ++s)
            for (i = 0; i < 40000; ++i) {
                uint32_t idx = i < 20000 ? i : ss_hash(i * 7u + s), a[2], b[2];
                sobol_literal(s, idx, sh, a);
                if (sh)
                    ss_sobol_shuffled_at(s, idx, b);
                else
                    ss_sobol_at(s, idx, b);
                bad += a[0] != b[0] || a[1] != b[1];
            }
        CHECK(bad == 0, "sobol%s equals its literal definition (%u mismatches)",
              sh ? " shuffled" : "", bad);
    }

    /* pinned values, seed 1, points 0..3 (for the GPU port) */
    {
        static const uint32_t pin[8] = {PIN_SOBOL};
        static const uint32_t pins[8] = {PIN_SOBOL_SHUF};
        uint32_t o[2];
        for (i = 0; i < 4; ++i) {
            ss_sobol_at(1, i, o);
            CHECK(o[0] == pin[2 * i] && o[1] == pin[2 * i + 1],
                  "sobol seed 1 point %u = (0x%08x, 0x%08x)", i, o[0], o[1]);
            ss_sobol_shuffled_at(1, i, o);
            CHECK(o[0] == pins[2 * i] && o[1] == pins[2 * i + 1],
                  "sobol shuffled seed 1 point %u = (0x%08x, 0x%08x)", i, o[0], o[1]);
        }
    }

    /* every power-of-two prefix up to 2^16 a (0,m,2)-net, u32 and float, both orders */
    {
        uint32_t ok_u = 0, ok_f = 0, ok_su = 0, ok_sf = 0, seeds = 40;
        for (s = 0; s < seeds; ++s) {
            uint32_t seed = s < 4 ? s : ss_hash(s);
            CHECK(ss_generate_u32(SS_SOBOL, seed, K16, u) == (int)K16, "sobol returns n");
            CHECK(ss_generate(SS_SOBOL, seed, K16, f) == (int)K16, "sobol float returns n");
            ok_u += prefixes_are_nets(u, 16);
            floats_to_fixed(f, 2u * K16, w);
            ok_f += prefixes_are_nets(w, 16) && in_unit(f, 2u * K16);
            CHECK(ss_sobol_shuffled_u32(seed, K16, v) == (int)K16, "shuffled returns n");
            ok_su += prefixes_are_nets(v, 16);
            for (i = 0; i < 2u * K16; ++i) w[i] = (uint32_t)(ss_to_float(v[i]) * 16777216.0f) << 8;
            ok_sf += prefixes_are_nets(w, 16);
        }
        CHECK(ok_u == seeds, "sobol u32: all prefixes 2^0..2^16 are nets (%u/%u seeds)", ok_u,
              seeds);
        CHECK(ok_f == seeds, "sobol float: all prefixes are nets, in [0,1) (%u/%u)", ok_f, seeds);
        CHECK(ok_su == seeds, "shuffled u32: all prefixes are nets (%u/%u)", ok_su, seeds);
        CHECK(ok_sf == seeds, "shuffled float: all prefixes are nets (%u/%u)", ok_sf, seeds);
    }
    /* aligned blocks far into the sequence are nets too */
    for (bad = 0, s = 0; s < 16; ++s) {
        uint32_t c = ss_hash(s + 99u) >> 12, m = 12, o[2];
        for (sh = 0; sh < 2; ++sh) {
            for (i = 0; i < (1u << m); ++i) {
                if (sh)
                    ss_sobol_shuffled_at(s, (c << m) + i, o);
                else
                    ss_sobol_at(s, (c << m) + i, o);
                u[2 * i] = o[0];
                u[2 * i + 1] = o[1];
            }
            bad += !prefixes_are_nets(u, m);
        }
    }
    CHECK(bad == 0, "aligned 2^12 blocks at high indices are nets with all sub-prefixes");
    /* an unscrambled-order control: a block that is not aligned is not a net (test can fail) */
    {
        uint32_t o[2];
        for (i = 0; i < 256; ++i) {
            ss_sobol_at(3, i + 1u, o);
            u[2 * i] = o[0];
            u[2 * i + 1] = o[1];
        }
        CHECK(!is_net(u, 8), "the net check rejects an unaligned block");
    }

    /* random access = batch; SIMD = portable; ss_generate_u32 = ss_sobol_u32; prefixes */
    for (s = 0; s < 3; ++s) {
        uint32_t o[2];
        int lv;
        ss_sobol_u32(s, K16, u);
        ss_sobol_shuffled_u32(s, K16, w);
        for (lv = 0; lv <= ss__simd(); ++lv) { /* every loop this CPU can run */
            ss__gen_sobol_any(s, K16, v, 0, lv, SS__FMT_U32);
            CHECK(memcmp(u, v, 8u * K16) == 0, "sobol batch, level %d loops = the default (seed %u)",
                  lv, s);
            ss__gen_sobol_any(s, K16, v, 1, lv, SS__FMT_U32);
            CHECK(memcmp(w, v, 8u * K16) == 0, "shuffled, level %d loops = the default (seed %u)",
                  lv, s);
        }
        /* the floats and doubles each level's loops write themselves (whole blocks from the
           registers, a last part block through ss__put_words): the words converted */
        for (lv = 0; lv <= ss__simd(); ++lv) {
            static const uint32_t ns[] = {1, 7, 64, 200, 4097};
            uint32_t k, fb = 0;
            for (k = 0; k < sizeof ns / sizeof ns[0]; ++k) {
                uint32_t n = ns[k], shuf, fmt;
                for (shuf = 0; shuf < 2u; ++shuf)
                    for (fmt = SS__FMT_F32; fmt <= SS__FMT_F64; ++fmt) {
                        const uint32_t *ref = shuf ? w : u;
                        const double *dv = (const double *)(void *)v;
                        const float *fv = (const float *)(void *)v;
                        ss__gen_sobol_any(s, n, v, (int)shuf, lv, fmt);
                        for (i = 0; i < 2u * n; ++i)
                            fb += fmt == SS__FMT_F32 ? fv[i] != ss_to_float(ref[i])
                                                     : dv[i] != ss_to_double(ref[i]);
                    }
            }
            CHECK(fb == 0, "sobol's floats and doubles, level %d loops: the words converted (%u bad)",
                  lv, fb);
        }
        for (bad = 0, i = 0; i < K16; ++i) {
            ss_sobol_at(s, i, o);
            bad += o[0] != u[2 * i] || o[1] != u[2 * i + 1];
            ss_sobol_shuffled_at(s, i, o);
            bad += o[0] != w[2 * i] || o[1] != w[2 * i + 1];
        }
        CHECK(bad == 0, "sobol random access = batch, both orders (seed %u)", s);
    }
    {
        static const uint32_t ns[] = {1, 2, 7, 63, 64, 65, 1000, 4095};
        uint32_t k, o[2];
        ss_sobol_u32(9, 4096, u);
        ss_sobol_shuffled_u32(9, 4096, w);
        for (bad = 0, k = 0; k < sizeof ns / sizeof ns[0]; ++k) {
            for (i = 0; i < 2u * ns[k] + 2u; ++i) v[i] = 0xdeadbeefu;
            ss_sobol_u32(9, ns[k], v);
            bad += memcmp(u, v, 8u * ns[k]) != 0 || v[2u * ns[k]] != 0xdeadbeefu;
            ss_sobol_shuffled_u32(9, ns[k], v);
            bad += memcmp(w, v, 8u * ns[k]) != 0 || v[2u * ns[k]] != 0xdeadbeefu;
            ss_sample_u32(SS_SOBOL, 9, ns[k], ns[k] - 1u, 0, o);
            bad += o[0] != u[2u * (ns[k] - 1u)] || o[1] != u[2u * ns[k] - 1u];
        }
        CHECK(bad == 0, "sobol: every n is a prefix of a longer run, nothing written past n");
        ss_generate(SS_SOBOL, 9, 1000, f);
        ss_generate(SS_SOBOL, 9, 4096, (float *)v);
        CHECK(memcmp(f, v, 8000) == 0, "ssgen sobol 1000 is the prefix of sobol 4096 (float)");
    }
    /* determinism and seeds */
    ss_sobol_u32(5, 4096, u);
    ss_sobol_u32(5, 4096, v);
    ss_sobol_u32(6, 4096, w);
    CHECK(memcmp(u, v, 8u * 4096) == 0, "sobol deterministic");
    for (bad = 0, i = 0; i < 2u * 4096; ++i) bad += u[i] == w[i];
    CHECK(bad < 8, "sobol seeds 5 and 6 differ (%u equal words)", bad);
    CHECK(checksum(u, 2u * 4096) == PIN_SOBOL_SUM, "sobol seed 5 checksum 0x%08x (any -O)",
          checksum(u, 2u * 4096));
    free(u);
    free(v);
    free(w);
    free(f);
}

/* ---- Halton -------------------------------------------------------------------------- */

/* An independent reference of the digit scramble (the documented definition, with plain
   divisions): returns D, the point's cell among 3^15. */
static uint32_t halton_D_ref(uint32_t seed, uint32_t i)
{
    uint32_t digits[15], k, t = i, D = 0, pref = 0, pw = 1, w, sel;
    static const unsigned char perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                             {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (k = 0; k < 15; ++k) {
        digits[k] = t % 3u;
        t /= 3u;
    }
    w = ss_rand(ss_key(seed, 5), i % 2187u);
    for (k = 0; k < 15; ++k) {
        if (k < 7) {
            sel = (uint32_t)(((uint64_t)ss_rand(ss_key(seed, 4), pref * 8u + k) * 6u) >> 32);
        } else {
            sel = (uint32_t)(((uint64_t)w * 6u) >> 32);
            w *= 6u;
        }
        D = D * 3u + perm[sel][digits[k]];
        pref += digits[k] * pw;
        pw *= 3u;
    }
    return D;
}

static void test_halton(void)
{
    const uint32_t N = 160000;
    uint32_t *u = (uint32_t *)malloc(8u * N), *v = (uint32_t *)malloc(8u * N);
    float *f = (float *)malloc(8u * N);
    uint32_t s, i, bad, a, b, pow3[21];
    pow3[0] = 1;
    for (i = 1; i < 21; ++i) pow3[i] = pow3[i - 1] * 3u;

    /* prefixes of 2^a 3^b points: one per cell, exact bounds in u32, and in float */
    {
        uint32_t cases = 0, ok_u = 0, ok_f = 0;
        for (s = 0; s < 24; ++s) {
            uint32_t seed = s < 4 ? s : ss_hash(s + 1000u);
            CHECK(ss_generate_u32(SS_HALTON, seed, N, u) == (int)N, "halton returns n");
            CHECK(ss_generate(SS_HALTON, seed, N, f) == (int)N, "halton float returns n");
            CHECK(in_unit(f, 2u * N), "halton floats in [0,1)");
            for (a = 0; a <= 17; ++a)
                for (b = 0; b <= 10; ++b) {
                    uint64_t cnt = ((uint64_t)1 << a) * pow3[b];
                    uint32_t n, du = 0, df = 0;
                    if (cnt > N) continue;
                    n = (uint32_t)cnt;
                    ++cases;
                    memset(bitmap, 0, (n + 7u) / 8u);
                    for (i = 0; i < n; ++i) {
                        uint32_t cy = (uint32_t)(((uint64_t)u[2 * i + 1] * pow3[b]) >> 32);
                        du += bit_set(top(u[2 * i], a) * pow3[b] + cy);
                    }
                    memset(bitmap, 0, (n + 7u) / 8u);
                    for (i = 0; i < n; ++i) {
                        /* floor(f * 3^b), exactly, from the float's 24 bits */
                        uint32_t fx = (uint32_t)(f[2 * i] * 16777216.0f);
                        uint32_t fy = (uint32_t)(f[2 * i + 1] * 16777216.0f);
                        uint32_t cy = (uint32_t)(((uint64_t)fy * pow3[b]) >> 24);
                        df += bit_set((a ? fx >> (24u - a) : 0u) * pow3[b] + cy);
                    }
                    ok_u += du == 0;
                    ok_f += df == 0;
                }
        }
        CHECK(ok_u == cases, "halton u32: %u/%u prefixes 2^a 3^b one point per cell", ok_u, cases);
        CHECK(ok_f == cases, "halton float: %u/%u prefixes one point per cell", ok_f, cases);
    }
    /* 3^13 points: one per 1/3^13 row, u32 and float */
    {
        uint32_t n = 1594323u, du = 0, df = 0;
        uint32_t *big = (uint32_t *)malloc(8u * n);
        ss_halton_u32(77, n, big);
        memset(bitmap, 0, (n + 7u) / 8u);
        for (i = 0; i < n; ++i) du += bit_set((uint32_t)(((uint64_t)big[2 * i + 1] * n) >> 32));
        memset(bitmap, 0, (n + 7u) / 8u);
        for (i = 0; i < n; ++i) {
            uint64_t fy = (uint64_t)(ss_to_float(big[2 * i + 1]) * 16777216.0f);
            df += bit_set((uint32_t)((fy * n) >> 24));
        }
        CHECK(du == 0 && df == 0, "halton 3^13 prefix: one per row, u32 (%u) and float (%u)", du,
              df);
        free(big);
    }
    /* each point in its exact cell of 3^15, float too, at low and high indices, against the
       independent reference of the digit scramble */
    for (bad = 0, s = 0; s < 6; ++s)
        for (i = 0; i < 60000; ++i) {
            uint32_t idx = i < 30000 ? i : ss_hash(i + s), o[2], D = halton_D_ref(s, idx), fy;
            bad += ss_halton_at(s, idx, o) != SS_OK;
            fy = (uint32_t)(ss_to_float(o[1]) * 16777216.0f);
            bad += (uint32_t)(((uint64_t)o[1] * 14348907u) >> 32) != D;
            bad += (uint32_t)(((uint64_t)fy * 14348907u) >> 24) != D;
            bad += o[0] != ss_owen(ss_reverse_bits(idx), ss_key(s, 3));
        }
    CHECK(bad == 0, "halton: u32 and float in the exact 1/3^15 cell of the reference digits (%u)",
          bad);
    /* the rounding hazard is real: some exact cells start less than 2^-24 before a float step */
    {
        uint32_t hazard = 0, D;
        for (D = 1; D < 100000; ++D) {
            uint64_t exact_lo = (((uint64_t)D << 32) + 14348906u) / 14348907u;
            hazard += (exact_lo & 255u) != 0;
        }
        CHECK(hazard > 90000, "cells of 3^15 mostly do not start on the float grid (%u)", hazard);
    }

    /* random access = batch, across the 3^7 block updates and the small-n path */
    {
        static const uint32_t ns[] = {1, 5, 256, 257, 2187, 2188, 7000, 160000};
        uint32_t k, o[2];
        ss_halton_u32(31, N, u);
        for (bad = 0, i = 0; i < N; ++i) {
            ss_halton_at(31, i, o);
            bad += o[0] != u[2 * i] || o[1] != u[2 * i + 1];
        }
        CHECK(bad == 0, "halton random access = batch over 160000 points (%u)", bad);
        for (bad = 0, k = 0; k < sizeof ns / sizeof ns[0]; ++k) {
            v[2u * ns[k] - 1u] = 0;
            if (ns[k] < N) v[2u * ns[k]] = 0xdeadbeefu;
            ss_halton_u32(31, ns[k], v);
            bad += memcmp(u, v, 8u * ns[k]) != 0 || (ns[k] < N && v[2u * ns[k]] != 0xdeadbeefu);
        }
        CHECK(bad == 0, "halton: every n is a prefix of a longer run");
        ss_generate(SS_HALTON, 31, 1000, f);
        ss_generate(SS_HALTON, 31, 4096, (float *)v);
        CHECK(memcmp(f, v, 8000) == 0, "ssgen halton 1000 is the prefix of halton 4096 (float)");
    }
    ss_halton_u32(5, 4096, u);
    ss_halton_u32(5, 4096, v);
    CHECK(memcmp(u, v, 8u * 4096) == 0, "halton deterministic");
    ss_halton_u32(6, 4096, v);
    for (bad = 0, i = 0; i < 2u * 4096; ++i) bad += u[i] == v[i];
    CHECK(bad < 8, "halton seeds 5 and 6 differ (%u equal words)", bad);
    CHECK(checksum(u, 2u * 4096) == PIN_HALTON_SUM, "halton seed 5 checksum 0x%08x (any -O)",
          checksum(u, 2u * 4096));
    free(u);
    free(v);
    free(f);
}

/* ---- Hammersley ---------------------------------------------------------------------- */

static void test_hammersley(void)
{
    uint32_t *u = (uint32_t *)malloc(8u * K16), *v = (uint32_t *)malloc(8u * K16);
    uint32_t *w = (uint32_t *)malloc(8u * K16);
    float *f = (float *)malloc(8u * K16);
    uint32_t s, k, i, bad, ok_u = 0, ok_f = 0, cases = 0;

    /* 2^k points: a (0,k,2)-net, u32 and float */
    for (s = 0; s < 12; ++s)
        for (k = 0; k <= 16; ++k) {
            uint32_t n = 1u << k;
            CHECK(ss_generate_u32(SS_HAMMERSLEY, s, n, u) == (int)n, "hammersley returns n");
            ss_generate(SS_HAMMERSLEY, s, n, f);
            floats_to_fixed(f, 2u * n, w);
            ++cases;
            ok_u += is_net(u, k);
            ok_f += is_net(w, k) && in_unit(f, 2u * n);
        }
    CHECK(ok_u == cases, "hammersley 2^k u32: %u/%u are (0,k,2)-nets", ok_u, cases);
    CHECK(ok_f == cases, "hammersley 2^k float: %u/%u are (0,k,2)-nets", ok_f, cases);

    /* any n: point i in column i (u32 and float); random access = batch; SIMD = portable */
    {
        static const uint32_t ns[] = {1, 2, 3, 5, 63, 64, 65, 100, 1000, 4097, 65535, 65536};
        uint32_t kk, o[2];
        for (bad = 0, kk = 0; kk < sizeof ns / sizeof ns[0]; ++kk) {
            uint32_t n = ns[kk];
            ss_hammersley_u32(kk, n, u);
            ss__gen_hammersley_any(kk, n, v, 0, SS__FMT_U32);
            bad += memcmp(u, v, 8u * n) != 0;
            ss_generate(SS_HAMMERSLEY, kk, n, f);
            for (i = 0; i < n; ++i) {
                uint32_t fx = (uint32_t)(f[2 * i] * 16777216.0f);
                ss_hammersley_at(kk, n, i, o);
                bad += o[0] != u[2 * i] || o[1] != u[2 * i + 1];
                bad += ss__cell_of(u[2 * i], n) != i;
                bad += (uint32_t)(((uint64_t)u[2 * i] * n) >> 32) != i; /* exact column */
                bad += (uint32_t)(((uint64_t)fx * n) >> 24) != i;       /* float column */
                bad += o[1] != ss_owen(ss_reverse_bits(i), ss_key(kk, 8));
            }
        }
        CHECK(bad == 0, "hammersley: exact columns in u32 and float, at = batch = portable (%u)",
              bad);
        /* n above 2^24: columns on the 2^-32 grid, by random access */
        for (bad = 0, kk = 0; kk < 3; ++kk) {
            uint32_t n = kk == 0 ? (1u << 24) + 3u : kk == 1 ? 300000007u : 0x7fffffffu;
            for (i = 0; i < 20000; ++i) {
                uint32_t idx = i < 10000 ? i : n - 1u - (ss_hash(i) % 10000u);
                ss_hammersley_at(kk, n, idx, o);
                bad += (uint32_t)(((uint64_t)o[0] * n) >> 32) != idx;
            }
        }
        CHECK(bad == 0, "hammersley n > 2^24: exact columns (%u)", bad);
    }
    /* a set, not a sequence: its points depend on n */
    ss_hammersley_u32(3, 1000, u);
    ss_hammersley_u32(3, 4096, v);
    CHECK(memcmp(u, v, 8u * 1000) != 0, "hammersley 1000 is not a prefix of hammersley 4096");
    ss_hammersley_u32(5, 4096, u);
    ss_hammersley_u32(5, 4096, v);
    CHECK(memcmp(u, v, 8u * 4096) == 0, "hammersley deterministic");
    ss_hammersley_u32(6, 4096, v);
    for (bad = 0, i = 0; i < 2u * 4096; ++i) bad += u[i] == v[i];
    CHECK(bad < 8, "hammersley seeds 5 and 6 differ (%u equal words)", bad);
    CHECK(checksum(u, 2u * 4096) == PIN_HAMMERSLEY_SUM,
          "hammersley seed 5 checksum 0x%08x (any -O)", checksum(u, 2u * 4096));
    free(u);
    free(v);
    free(w);
    free(f);
}

/* ---- Padding ------------------------------------------------------------------------- */

/* Empty cells of the 2^s x 2^(8-s) grid for the 256 pairs (a[i], b[i]). */
static uint32_t empty_cells(const uint32_t *a, const uint32_t *b, uint32_t s)
{
    unsigned char occ[256];
    uint32_t i, e = 0;
    memset(occ, 0, sizeof occ);
    for (i = 0; i < 256; ++i) occ[(top(a[i], s) << (8u - s)) | top(b[i], 8u - s)] = 1;
    for (i = 0; i < 256; ++i) e += !occ[i];
    return e;
}

#define NDP 12 /* dimension pairs of the decorrelation test */
static void test_padding(void)
{
    static const ss_kind kinds[3] = {SS_SOBOL, SS_HALTON, SS_HAMMERSLEY};
    uint32_t *u = (uint32_t *)malloc(8u * 4096), *v = (uint32_t *)malloc(8u * 4096);
    uint32_t s, d, i, k, bad;

    /* every padded Sobol dimension at n = 2^12 is a net, with every power-of-two prefix */
    for (bad = 0, s = 0; s < 8; ++s)
        for (d = 0; d < 8; ++d) {
            uint32_t o[2];
            for (i = 0; i < 4096; ++i) {
                ss_sample_u32(SS_SOBOL, s, 4096, i, d, o);
                u[2 * i] = o[0];
                u[2 * i + 1] = o[1];
            }
            bad += !prefixes_are_nets(u, 12);
        }
    CHECK(bad == 0, "padded sobol dims 0..7 at n = 4096: nets, every prefix too (%u bad)", bad);
    /* and padded Hammersley dims at 2^k are nets */
    for (bad = 0, d = 0; d < 8; ++d) {
        uint32_t o[2];
        for (i = 0; i < 1024; ++i) {
            ss_sample_u32(SS_HAMMERSLEY, 4, 1024, i, d, o);
            u[2 * i] = o[0];
            u[2 * i + 1] = o[1];
        }
        bad += !is_net(u, 10);
    }
    CHECK(bad == 0, "padded hammersley dims at n = 1024 are nets");

    /* ss_pad_u32 = ss_sample_u32; dimension 0 = ss_generate_u32 */
    for (bad = 0, k = 0; k < 3; ++k)
        for (d = 0; d < 4; ++d) {
            uint32_t n = d & 1u ? 1000u : 256u, o[2];
            CHECK(ss_pad_u32(kinds[k], 11, n, d, u) == (int)n, "ss_pad_u32 returns n");
            if (d == 0) {
                ss_generate_u32(kinds[k], 11, n, v);
                bad += memcmp(u, v, 8u * n) != 0;
            }
            for (i = 0; i < n; ++i) {
                ss_sample_u32(kinds[k], 11, n, i, d, o);
                bad += o[0] != u[2 * i] || o[1] != u[2 * i + 1];
            }
        }
    CHECK(bad == 0, "ss_pad_u32 = ss_sample_u32 for sobol, halton, hammersley (%u)", bad);

    /* Decorrelation. At n = 256, for the coordinate pairs across two padded dims, the number
       of empty cells of every 2^s x 2^(8-s) grid, averaged over 64 seeds, must match that of
       a uniformly random pairing of the same two patterns (computed here by Fisher-Yates), as
       pbrt's PaddedSobol and Cycles intend; the same-index pairing of two Owen-scrambled
       Sobol patterns is degenerate (x against x is a nested permutation: a stretched
       diagonal), and the statistic must tell it apart. Dims 0 .. 7, and past 8, past the
       sampler's 32 cached slots, 32 and 256 apart (where dims that lost their high bits would
       meet: the same-index pairing of one pattern with itself) and far out. */
    {
        static const uint32_t dpair[NDP][2] = {{0, 1},  {1, 2},   {3, 7},   {8, 9},   {15, 16},     {31, 32},
                                               {1, 33}, {33, 40}, {0, 100}, {2, 258}, {1000, 1001}, {3, 65539}};
        double pad[NDP][4][8], rnd[4][8], same[4][8];
        uint32_t A[2][256], B[2][256], P[2][256], S2[2][256], p, c, sh;
        memset(pad, 0, sizeof pad);
        memset(rnd, 0, sizeof rnd);
        memset(same, 0, sizeof same);
        for (s = 0; s < 64; ++s) {
            uint32_t o[2], perm[256];
            for (p = 0; p < NDP; ++p) {
                for (i = 0; i < 256; ++i) {
                    ss_sample_u32(SS_SOBOL, s, 256, i, dpair[p][0], o);
                    A[0][i] = o[0];
                    A[1][i] = o[1];
                    ss_sample_u32(SS_SOBOL, s, 256, i, dpair[p][1], o);
                    B[0][i] = o[0];
                    B[1][i] = o[1];
                }
                for (c = 0; c < 4; ++c)
                    for (sh = 1; sh < 8; ++sh)
                        pad[p][c][sh] += empty_cells(A[c >> 1], B[c & 1], sh) / 64.0;
            }
            /* random pairing of the same two patterns */
            for (i = 0; i < 256; ++i) perm[i] = i;
            for (i = 255; i > 0; --i) {
                uint32_t j = ss__scale(ss_rand(ss_key(s, 999), i), i + 1u), t = perm[i];
                perm[i] = perm[j];
                perm[j] = t;
            }
            for (i = 0; i < 256; ++i) {
                P[0][i] = B[0][perm[i]];
                P[1][i] = B[1][perm[i]];
                ss_sobol_at(ss_hash(s) ^ 0x5bd1e995u, i, o); /* same index, other seed */
                S2[0][i] = o[0];
                S2[1][i] = o[1];
                ss_sobol_at(s, i, o);
                A[0][i] = o[0];
                A[1][i] = o[1];
            }
            for (c = 0; c < 4; ++c)
                for (sh = 1; sh < 8; ++sh) {
                    rnd[c][sh] += empty_cells(A[c >> 1], P[c & 1], sh) / 64.0;
                    same[c][sh] += empty_cells(A[c >> 1], S2[c & 1], sh) / 64.0;
                }
        }
        for (bad = 0, p = 0; p < NDP; ++p)
            for (c = 0; c < 4; ++c)
                for (sh = 1; sh < 8; ++sh) {
                    double dlt = pad[p][c][sh] - rnd[c][sh];
                    if (dlt < 0) dlt = -dlt;
                    if (dlt > 0.08 * rnd[c][sh] + 1.0) {
                        ++bad;
                        printf("  dims %u,%u coords %u grid 2^%u: empty %.1f, random %.1f\n",
                               dpair[p][0], dpair[p][1], c, sh, pad[p][c][sh], rnd[c][sh]);
                    }
                }
        CHECK(bad == 0, "padded sobol dims pair like a random pairing on every grid shape (%u off)",
              bad);
        {
            double dlt = same[0][4] - rnd[0][4];
            CHECK(dlt > 100.0, "the statistic flags the same-index pairing (%.1f vs %.1f empty)",
                  same[0][4], rnd[0][4]);
        }
    }
    free(u);
    free(v);
}

/* ---- Errors -------------------------------------------------------------------------- */

static void test_errors(void)
{
    uint32_t buf[8], o[2];
    CHECK(ss_sobol_at(1, 2, NULL) == SS_ERR_NULL, "sobol_at NULL");
    CHECK(ss_sobol_shuffled_at(1, 2, NULL) == SS_ERR_NULL, "sobol_shuffled_at NULL");
    CHECK(ss_halton_at(1, 2, NULL) == SS_ERR_NULL, "halton_at NULL");
    CHECK(ss_hammersley_at(1, 4, 2, NULL) == SS_ERR_NULL, "hammersley_at NULL");
    CHECK(ss_hammersley_at(1, 0, 0, o) == SS_ERR_COUNT, "hammersley_at n = 0");
    CHECK(ss_hammersley_at(1, 4, 4, o) == SS_ERR_TOO_LARGE, "hammersley_at i = n");
    CHECK(ss_sobol_u32(1, 4, NULL) == SS_ERR_NULL && ss_halton_u32(1, 4, NULL) == SS_ERR_NULL &&
              ss_hammersley_u32(1, 4, NULL) == SS_ERR_NULL &&
              ss_sobol_shuffled_u32(1, 4, NULL) == SS_ERR_NULL,
          "batches: NULL");
    CHECK(ss_sobol_u32(1, 0, buf) == SS_ERR_COUNT && ss_halton_u32(1, 0, buf) == SS_ERR_COUNT &&
              ss_hammersley_u32(1, 0, buf) == SS_ERR_COUNT &&
              ss_sobol_shuffled_u32(1, 0, buf) == SS_ERR_COUNT,
          "batches: n = 0");
    CHECK(ss_sobol_u32(1, 0x80000000u, buf) == SS_ERR_TOO_LARGE &&
              ss_halton_u32(1, 0x80000000u, buf) == SS_ERR_TOO_LARGE &&
              ss_hammersley_u32(1, 0xffffffffu, buf) == SS_ERR_TOO_LARGE &&
              ss_sobol_shuffled_u32(1, 0x80000000u, buf) == SS_ERR_TOO_LARGE,
          "batches: n > 2^31 - 1");
    CHECK(ss_kind_random_access(SS_SOBOL) && ss_kind_random_access(SS_HALTON) &&
              ss_kind_random_access(SS_HAMMERSLEY),
          "the three have random access");
    CHECK(ss_sample_u32(SS_HAMMERSLEY, 1, 8, 8, 0, o) == SS_ERR_TOO_LARGE, "sample i = n");
    CHECK(ss_halton_at(1, 0xffffffffu, o) == SS_OK && ss_sobol_at(1, 0xffffffffu, o) == SS_OK,
          "random access to the last 32-bit index");
    {
        uint32_t *big = (uint32_t *)malloc(8u * 1000), i, untouched = 1;
        for (i = 0; i < 2000; ++i) big[i] = 0xabcdef01u;
        fail_alloc = 1;
        CHECK(ss_halton_u32(1, 1000, big) == SS_ERR_NOMEM, "halton: allocator failure -> NOMEM");
        for (i = 0; i < 2000; ++i) untouched &= big[i] == 0xabcdef01u;
        CHECK(untouched, "halton: nothing written on NOMEM");
        CHECK(ss_halton_u32(1, 256, big) == 256 && ss_sobol_u32(1, 1000, big) == 1000 &&
                  ss_hammersley_u32(1, 1000, big) == 1000,
              "no scratch needed by sobol, hammersley, or halton for n <= 256");
        fail_alloc = 0;
        free(big);
    }
}

int main(void)
{
    bitmap = (unsigned char *)malloc(1u << 21);
    test_sobol();
    test_halton();
    test_hammersley();
    test_padding();
    test_errors();
    free(bitmap);
    return check_done("qmc");
}
