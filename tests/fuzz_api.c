/* tests/fuzz_api.c - libFuzzer target for the C API (issue #8).
   Build: clang -std=c99 -g -O1 -I. -fsanitize=fuzzer,address,undefined tests/fuzz_api.c
   (make fuzz builds $(BUILD)/fuzz/fuzz_api). Every input is a little program: a list of
   calls, each decoded from the bytes (operation, kind, seed, n, index, dimension, flags);
   counts above FUZZ_CAP are given only to calls that must refuse them or that write nothing
   (NULL buffers), so the run stays fast. Buffers are allocated to the exact size, so
   AddressSanitizer sees any write past 2n words. For every call it checks that the return is
   a documented code (and the exact one where the input has a single fault), that every
   output is in [0,1) as float and double, that the float and double forms are the rounded
   u32 form, that random access equals the batch, and that padding is consistent; one
   operation runs the NULL sweep of tests/api_null.h (every pointer of every public function).
   A failed check calls abort() with a message, which libFuzzer reports as a crash. */
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FUZZ_CAP 8192u
#include "api_null.h"

#define REQUIRE(c, ...)                                                                       \
    do {                                                                                      \
        if (!(c)) {                                                                           \
            fprintf(stderr, "fuzz_api: check failed at line %d: %s: ", __LINE__, #c);        \
            fprintf(stderr, __VA_ARGS__);                                                     \
            fputc('\n', stderr);                                                              \
            abort();                                                                          \
        }                                                                                     \
    } while (0)

typedef struct {
    const uint8_t *p;
    size_t left;
} rd;

static uint32_t rd8(rd *r)
{
    if (!r->left) return 0;
    --r->left;
    return *r->p++;
}

static uint32_t rd32(rd *r)
{
    uint32_t v = rd8(r);
    v |= rd8(r) << 8;
    v |= rd8(r) << 16;
    v |= rd8(r) << 24;
    return v;
}

/* A count: mostly small, sometimes at or past a limit. */
static uint32_t rd_count(rd *r)
{
    uint32_t mode = rd8(r), raw = rd32(r);
    switch (mode & 15u) {
    case 0: return 0;
    case 1: return 1;
    case 2: return 0x7fffffffu;
    case 3: return 0x80000000u;
    case 4: return 0xffffffffu;
    case 5: return raw;
    case 6: return 1u << (raw % 14u);
    case 7: return (1u << (raw % 14u)) + 1u;
    case 8: return (1u << (raw % 14u)) - 1u + ((raw % 14u) == 0u);
    default: return 1u + raw % 600u;
    }
}

static uint32_t rd_index(rd *r, uint32_t n)
{
    uint32_t mode = rd8(r), raw = rd32(r);
    switch (mode & 7u) {
    case 0: return 0;
    case 1: return n - 1u;
    case 2: return n;
    case 3: return 0xffffffffu;
    case 4: return raw;
    default: return n ? raw % n : raw;
    }
}

static int documented(int r)
{
    return r >= 0 || r == SS_ERR_NULL || r == SS_ERR_COUNT || r == SS_ERR_TOO_LARGE ||
           r == SS_ERR_KIND || r == SS_ERR_DISABLED || r == SS_ERR_NOMEM || r == SS_ERR_ARG ||
           r == SS_ERR_NO_ACCESS;
}

static void check_words(const uint32_t *u, uint32_t count, const char *what)
{
    uint32_t i;
    for (i = 0; i < 2u * count; ++i) {
        REQUIRE(ss_to_float(u[i]) < 1.0f && ss_to_float(u[i]) >= 0.0f, "%s word %u", what, i);
        REQUIRE(ss_to_double(u[i]) < 1.0, "%s word %u", what, i);
    }
}

/* ss_generate in its three forms, with the same kind, seed and n. */
static void op_generate(ss_kind kind, uint32_t seed, uint32_t n, uint32_t flags)
{
    int valid_kind = (int)kind >= 0 && (int)kind < (int)SS_KIND_COUNT;
    int avail = ss_kind_available(kind);
    uint32_t *u = NULL, i;
    float *f = NULL;
    double *d = NULL;
    int ru, rf, rd_;
    if ((flags & 1u) || n == 0 || n > FUZZ_CAP) {
        /* nothing is written: a NULL buffer, or n refused */
        uint32_t dummy[4] = {0, 0, 0, 0};
        uint32_t *buf = (flags & 1u) ? NULL : dummy;
        if (!(flags & 1u) && n > 0 && n <= SS__MAX_N) return; /* would write: not with dummy */
        ru = ss_generate_u32(kind, seed, n, buf);
        rf = ss_generate(kind, seed, n, (float *)(void *)buf);
        rd_ = ss_generate_d(kind, seed, n, (double *)(void *)buf);
        REQUIRE(ru == rf && rf == rd_, "the three forms agree on the error (%d %d %d)", ru, rf, rd_);
        if (!valid_kind) REQUIRE(ru == SS_ERR_KIND, "kind %d -> SS_ERR_KIND, got %d", (int)kind, ru);
        else if (!avail) REQUIRE(ru == SS_ERR_DISABLED, "disabled kind %d, got %d", (int)kind, ru);
        else if (!buf) REQUIRE(ru == SS_ERR_NULL, "NULL -> SS_ERR_NULL, got %d", ru);
        else if (n == 0) REQUIRE(ru == SS_ERR_COUNT, "n = 0 -> SS_ERR_COUNT, got %d", ru);
        else REQUIRE(ru == SS_ERR_TOO_LARGE, "n = %u -> SS_ERR_TOO_LARGE, got %d", n, ru);
        REQUIRE(dummy[0] == 0 && dummy[3] == 0, "a refused call wrote into the buffer");
        return;
    }
    u = (uint32_t *)malloc(8u * n);
    f = (float *)malloc(8u * n);
    d = (double *)malloc(16u * n);
    if (!u || !f || !d) goto out;
    ru = ss_generate_u32(kind, seed, n, u);
    rf = ss_generate(kind, seed, n, f);
    rd_ = ss_generate_d(kind, seed, n, d);
    REQUIRE(documented(ru), "undocumented return %d", ru);
    REQUIRE(ru == rf && rf == rd_, "counts agree (%d %d %d)", ru, rf, rd_);
    if (!valid_kind) { REQUIRE(ru == SS_ERR_KIND, "bad kind, got %d", ru); goto out; }
    if (!avail) { REQUIRE(ru == SS_ERR_DISABLED, "disabled kind, got %d", ru); goto out; }
    if (kind == SS_POISSON || kind == SS_BRIDSON)
        REQUIRE(ru >= 1 && (uint32_t)ru <= n, "%s n=%u: 1..n points, got %d", ss_kind_name(kind), n, ru);
    else
        REQUIRE(ru == (int)n, "%s n=%u seed=%u: n points, got %d", ss_kind_name(kind), n, seed, ru);
    if (ru <= 0) goto out;
    check_words(u, (uint32_t)ru, ss_kind_name(kind));
    for (i = 0; i < 2u * (uint32_t)ru; ++i) {
        float want = ss_to_float(u[i]);
        double wd = ss_to_double(u[i]);
        REQUIRE(memcmp(&want, f + i, 4) == 0, "%s float %u is ss_to_float of the u32", ss_kind_name(kind), i);
        REQUIRE(memcmp(&wd, d + i, 8) == 0, "%s double %u is ss_to_double of the u32", ss_kind_name(kind), i);
    }
    if (ss_kind_random_access(kind)) {
        uint32_t j = (flags >> 8) % (uint32_t)ru, o[2];
        REQUIRE(ss_sample_u32(kind, seed, n, j, 0, o) == SS_OK && o[0] == u[2u * j] && o[1] == u[2u * j + 1u],
                "%s n=%u seed=%u: ss_sample_u32(%u) equals the batch", ss_kind_name(kind), n, seed, j);
    }
out:
    free(u);
    free(f);
    free(d);
}

static void op_sample(ss_kind kind, uint32_t seed, uint32_t n, uint32_t i, uint32_t dim, uint32_t flags)
{
    uint32_t o[2] = {0, 0}, o2[2];
    int r = ss_sample_u32(kind, seed, n, i, dim, (flags & 1u) ? NULL : o);
    int valid_kind = (int)kind >= 0 && (int)kind < (int)SS_KIND_COUNT;
    REQUIRE(documented(r) && r <= 0, "ss_sample_u32 returns SS_OK or an error, got %d", r);
    if (!valid_kind) { REQUIRE(r == SS_ERR_KIND, "bad kind"); return; }
    if (!ss_kind_available(kind)) { REQUIRE(r == SS_ERR_DISABLED, "disabled"); return; }
    if (!ss_kind_random_access(kind)) { REQUIRE(r == SS_ERR_NO_ACCESS, "no access, got %d", r); return; }
    if (flags & 1u) { REQUIRE(r == SS_ERR_NULL, "NULL out, got %d", r); return; }
    if (n == 0) { REQUIRE(r == SS_ERR_COUNT, "n = 0, got %d", r); return; }
    if (n > SS__MAX_N || (i >= n && !ss_kind_progressive(kind))) {
        REQUIRE(r == SS_ERR_TOO_LARGE, "n=%u i=%u, got %d", n, i, r);
        return;
    }
    REQUIRE(r == SS_OK || r == SS_ERR_TOO_LARGE, "%s n=%u i=%u dim=%u: got %d", ss_kind_name(kind), n, i, dim, r);
    if (r != SS_OK) return;
    check_words(o, 1, "ss_sample_u32");
    REQUIRE(ss_sample_u32(kind, seed, n, i, dim, o2) == SS_OK && o2[0] == o[0] && o2[1] == o[1], "deterministic");
    REQUIRE(i >= n || ss_pad_index(kind, seed, n, i, dim) < n, "ss_pad_index stays below n");
    if (n <= FUZZ_CAP && dim && i < n) {
        uint32_t *pad = (uint32_t *)malloc(8u * n);
        if (pad) {
            int rp = ss_pad_u32(kind, seed, n, dim, pad);
            REQUIRE(rp == (int)n, "ss_pad_u32 count %d", rp);
            REQUIRE(pad[2u * i] == o[0] && pad[2u * i + 1u] == o[1], "ss_pad_u32 equals ss_sample_u32");
            free(pad);
        }
    }
}

static void op_pad(ss_kind kind, uint32_t seed, uint32_t n, uint32_t dim, uint32_t flags)
{
    uint32_t *a, *b, j;
    int ra, rb;
    if (n == 0 || n > FUZZ_CAP || (flags & 1u)) {
        uint32_t dummy[2] = {0, 0};
        if (!(flags & 1u) && n > 0 && n <= SS__MAX_N) return;
        ra = ss_pad_u32(kind, seed, n, dim, (flags & 1u) ? NULL : dummy);
        REQUIRE(ra < 0 && documented(ra), "a refused ss_pad_u32 gives an error, got %d", ra);
        REQUIRE(dummy[0] == 0 && dummy[1] == 0, "a refused ss_pad_u32 wrote");
        return;
    }
    a = (uint32_t *)malloc(8u * n);
    b = (uint32_t *)malloc(8u * n);
    if (a && b) {
        ra = ss_pad_u32(kind, seed, n, dim, a);
        rb = ss_generate_u32(kind, ss_pad_seed(seed, dim), n, b);
        REQUIRE(documented(ra) && ra == rb, "ss_pad_u32 count %d = the pattern's %d", ra, rb);
        if (ra > 0) {
            /* a permutation of the pattern of seed ss_pad_seed(seed, dim): same multiset;
               check pointwise through ss_pad_index when the count is n */
            check_words(a, (uint32_t)ra, "ss_pad_u32");
            if ((uint32_t)ra == n)
                for (j = 0; j < n; ++j) {
                    uint32_t k = dim ? ss_pad_index(kind, seed, n, j, dim) : j;
                    REQUIRE(k < n && a[2u * j] == b[2u * k] && a[2u * j + 1u] == b[2u * k + 1u],
                            "ss_pad_u32[%u] is pattern point ss_pad_index = %u", j, k);
                }
        }
    }
    free(a);
    free(b);
}

/* The family functions, each against its documented errors and the ss_generate bits. */
static void op_family(uint32_t which, uint32_t seed, uint32_t n, uint32_t m, uint32_t i, uint32_t flags)
{
    uint32_t o[2] = {0, 0}, *buf = NULL, guard[4] = {0x5eed5eedu, 0x5eed5eedu, 0x5eed5eedu, 0x5eed5eedu};
    int r = 0;
    uint64_t prod = (uint64_t)n * m;
    int nul = (int)(flags & 1u);
    (void)o; (void)prod; (void)nul; (void)i;
    /* a buffer of exactly 2 * count words when the count is small; for a count that must be
       refused (0 or beyond SS__MAX_N) a 4-word guard that must stay untouched */
#define FAM_BATCH(count, call)                                                                \
    do {                                                                                      \
        uint64_t c_ = (count);                                                                \
        if (!nul && c_ >= 1u && c_ <= FUZZ_CAP) {                                             \
            buf = (uint32_t *)malloc(8u * (size_t)c_);                                        \
            if (!buf) return;                                                                 \
        } else if (!nul && c_ >= 1u && c_ <= SS__MAX_N) {                                     \
            return; /* would write more than we hold */                                      \
        } else if (!nul) {                                                                    \
            buf = guard;                                                                      \
        }                                                                                     \
        r = (call);                                                                           \
        if (buf == guard)                                                                     \
            REQUIRE(r < 0 && guard[0] == 0x5eed5eedu && guard[3] == 0x5eed5eedu,             \
                    "family %u: count %llu refused, nothing written (%d)", which,            \
                    (unsigned long long)c_, r);                                               \
        REQUIRE(documented(r), "family %u: undocumented %d", which, r);                       \
        if (nul) REQUIRE(r < 0, "family %u: NULL buffer accepted", which);                    \
        if (r > 0) {                                                                          \
            REQUIRE((uint64_t)r <= c_, "family %u wrote %d > %llu", which, r, (unsigned long long)c_); \
            check_words(buf, (uint32_t)r, "family batch");                                    \
        }                                                                                     \
    } while (0)
    switch (which % 24u) {
#ifndef STRATSAMP_NO_STRATIFIED
    case 0: {
        uint32_t nx = 0, ny = 0;
        r = ss_jittered_grid(n, nul ? NULL : &nx, &ny);
        if (nul) REQUIRE(r == SS_ERR_NULL || r == SS_ERR_COUNT || r == SS_ERR_TOO_LARGE, "grid NULL");
        else if (n == 0) REQUIRE(r == SS_ERR_COUNT, "grid 0");
        else if (n > SS__MAX_N) REQUIRE(r == SS_ERR_TOO_LARGE, "grid too large");
        else if (n <= (1u << 24)) REQUIRE(r == SS_OK && (uint64_t)nx * ny == n && nx >= ny, "grid of %u: %ux%u", n, nx, ny);
        break;
    }
    case 1:
        FAM_BATCH(prod, ss_jittered_u32(seed, n, m, nul ? NULL : buf));
        if (!nul && n && m && prod > SS__MAX_N) REQUIRE(r == SS_ERR_TOO_LARGE, "jittered %ux%u too large, got %d", n, m, r);
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE((uint64_t)r == prod, "jittered writes nx*ny");
            REQUIRE(ss_jittered_at(seed, n, m, j, o) == SS_OK && o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "jittered_at = batch");
        }
        break;
    case 2:
        r = ss_jittered_at(seed, n, m, i, nul ? NULL : o);
        REQUIRE(documented(r) && r <= 0, "jittered_at %d", r);
        if (!nul && n && m && prod <= SS__MAX_N) REQUIRE((i < prod) == (r == SS_OK), "jittered_at %ux%u i=%u: %d", n, m, i, r);
        if (!nul && n && m && prod > SS__MAX_N) REQUIRE(r == SS_ERR_TOO_LARGE, "jittered_at wrapping grid %ux%u: %d", n, m, r);
        break;
    case 3:
        FAM_BATCH(n, ss_nrooks_u32(seed, n, nul ? NULL : buf));
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE(ss_nrooks_at(seed, n, j, o) == SS_OK && o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "nrooks_at = batch");
        }
        break;
    case 4:
        r = ss_nrooks_at(seed, n, i, nul ? NULL : o);
        if (!nul && n && n <= SS__MAX_N) REQUIRE((i < n) == (r == SS_OK), "nrooks_at n=%u i=%u: %d", n, i, r);
        if (!nul && n > SS__MAX_N) REQUIRE(r == SS_ERR_TOO_LARGE, "nrooks_at n=%u: %d", n, r);
        break;
    case 5:
        FAM_BATCH(prod, ss_mj_u32(seed, n, m, nul ? NULL : buf));
        if (!nul && n && m && prod > SS__MAX_N) REQUIRE(r == SS_ERR_TOO_LARGE, "mj %ux%u too large, got %d", n, m, r);
        break;
    case 6:
        FAM_BATCH(n, ss_cmj_u32(seed, n, nul ? NULL : buf));
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE(ss_cmj_at(seed, n, j, o) == SS_OK && o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "cmj_at = batch");
        }
        break;
    case 7:
        r = ss_cmj_at(seed, n, i, nul ? NULL : o);
        if (!nul && n && n <= SS__MAX_N) REQUIRE((i < n) == (r == SS_OK), "cmj_at n=%u i=%u: %d", n, i, r);
        if (!nul && n > SS__MAX_N) REQUIRE(r == SS_ERR_TOO_LARGE, "cmj_at n=%u: %d", n, r);
        break;
#endif
#ifndef STRATSAMP_NO_PROGRESSIVE
    case 8:
        FAM_BATCH(n, ss_pj_u32(seed, n, nul ? NULL : buf));
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE(ss_pj_at(seed, j, o) == SS_OK && o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "pj_at = batch");
        }
        break;
    case 9:
        r = ss_pj_at(seed, i, nul ? NULL : o);
        REQUIRE(nul ? r == SS_ERR_NULL : r == SS_OK, "pj_at any i: %d", r);
        break;
    case 10:
        FAM_BATCH(n, ss_pmj_u32(seed, n, nul ? NULL : buf));
        break;
    case 11: {
        size_t need = ss_pmj_scratch_size(n), have;
        void *scratch;
        if (n == 0 || n > SS__MAX_N) { REQUIRE(need == 0, "scratch size of %u", n); break; }
        if (n > FUZZ_CAP) break;
        have = (m & 1u) ? need - (m % (need + 1u)) % (need + 1u) : need + (m & 255u);
        scratch = malloc(have ? have : 1u);
        if (!scratch) break;
        FAM_BATCH(n, ss_pmj_u32_scratch(seed, n, nul ? NULL : buf, scratch, have));
        if (!nul) REQUIRE((have >= need) == (r > 0), "pmj scratch %zu of %zu: %d", have, need, r);
        free(scratch);
        break;
    }
    case 12:
        FAM_BATCH(n, ss_pmj02_u32(seed, n, nul ? NULL : buf));
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE(ss_pmj02_at(seed, j, o) == SS_OK && o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "pmj02_at = batch");
        }
        break;
    case 13:
        r = ss_pmj02_at(seed, i, nul ? NULL : o);
        REQUIRE(nul ? r == SS_ERR_NULL : r == SS_OK, "pmj02_at any i: %d", r);
        break;
#endif
#ifndef STRATSAMP_NO_QMC
    case 14:
        FAM_BATCH(n, (m & 1u) ? ss_sobol_shuffled_u32(seed, n, nul ? NULL : buf) : ss_sobol_u32(seed, n, nul ? NULL : buf));
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE(((m & 1u) ? ss_sobol_shuffled_at(seed, j, o) : ss_sobol_at(seed, j, o)) == SS_OK &&
                    o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "sobol_at = batch");
        }
        break;
    case 15:
        r = (m & 1u) ? ss_sobol_shuffled_at(seed, i, nul ? NULL : o) : ss_sobol_at(seed, i, nul ? NULL : o);
        REQUIRE(nul ? r == SS_ERR_NULL : r == SS_OK, "sobol_at any i: %d", r);
        break;
    case 16:
        FAM_BATCH(n, ss_halton_u32(seed, n, nul ? NULL : buf));
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE(ss_halton_at(seed, j, o) == SS_OK && o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "halton_at = batch");
        }
        break;
    case 17:
        r = ss_halton_at(seed, i, nul ? NULL : o);
        REQUIRE(nul ? r == SS_ERR_NULL : r == SS_OK, "halton_at any i: %d", r);
        break;
    case 18:
        FAM_BATCH(n, ss_hammersley_u32(seed, n, nul ? NULL : buf));
        if (r > 0) {
            uint32_t j = i % (uint32_t)r;
            REQUIRE(ss_hammersley_at(seed, n, j, o) == SS_OK && o[0] == buf[2u * j] && o[1] == buf[2u * j + 1u], "hammersley_at = batch");
        }
        break;
    case 19:
        r = ss_hammersley_at(seed, n, i, nul ? NULL : o);
        if (!nul && n && n <= SS__MAX_N) REQUIRE((i < n) == (r == SS_OK), "hammersley_at n=%u i=%u: %d", n, i, r);
        if (!nul && n > SS__MAX_N) REQUIRE(r == SS_ERR_TOO_LARGE, "hammersley_at n=%u: %d", n, r);
        break;
#endif
#ifndef STRATSAMP_NO_BLUENOISE
    case 20:
    case 21: {
        /* radius from the bytes: anything from 2^-16 to above 0.5, sometimes 0 or NaN */
        double zero = 0.0, radius = (m & 0xfff00000u) == 0xfff00000u ? zero / zero
                                    : (double)(m & 0xfffffu) * (1.0 / 1048576.0) * 0.6;
        uint32_t cap = ss_poisson_capacity(radius), want = (n % 4096u) + 1u, k = (i % 40u);
        if (radius < 1.0 / 64.0) break; /* keep it fast: at most a few thousand points */
        if ((flags >> 4) & 1u) want = cap < FUZZ_CAP ? cap : FUZZ_CAP;
        FAM_BATCH(want, (which % 24u) == 20u ? ss_poisson_u32(seed, radius, want, nul ? NULL : buf)
                                            : ss_bridson_u32(seed, radius, k, want, nul ? NULL : buf));
        if (!nul && want && (radius <= 0.0 || !(radius < 0.5))) REQUIRE(r == SS_ERR_ARG, "radius %g: %d", radius, r);
        if (!nul && want && (which % 24u) == 21u && (k < 1u)) REQUIRE(r == SS_ERR_ARG || r == SS_ERR_TOO_LARGE, "bridson k 0: %d", r);
        if (!nul && cap && want >= cap && radius > 0.0 && radius < 0.5 && ((which % 24u) == 20u || k >= 1u))
            REQUIRE(r > 0, "a capacity of ss_poisson_capacity(%g) = %u is enough (got %d)", radius, cap, r);
        if (r > 1) {
            uint64_t d2;
            uint64_t dr = (uint64_t)(radius * 4294967296.0);
            REQUIRE(ss_min_distance_u32(buf, (uint32_t)r, &d2) == SS_OK, "min distance");
            REQUIRE(dr < 0x100000000ull && d2 + 2u * dr >= dr * dr, "no pair closer than the radius %g (minus 1 ulp of 2^-32)", radius);
        }
        break;
    }
    case 22: {
        ss_dartstrat_params prm;
        uint32_t L = 0;
        ss_dartstrat_defaults(&prm);
        prm.exclusion2 = m & 127u;
        prm.jitter = (m >> 8) & 511u;
        FAM_BATCH((uint64_t)(n % 3000u) + ((flags >> 5) & 1u ? 0u : 1u),
                  ss_dartstrat_u32(seed, n % 3000u + ((flags >> 5) & 1u ? 0u : 1u), (flags >> 6) & 1u ? NULL : &prm,
                                   nul ? NULL : buf, (flags >> 7) & 1u ? NULL : &L));
        if (!nul && !((flags >> 6) & 1u) && (prm.exclusion2 < 1u || prm.exclusion2 > 64u || prm.jitter < 1u || prm.jitter > 256u) &&
            n % 3000u + ((flags >> 5) & 1u ? 0u : 1u) > 0u)
            REQUIRE(r == SS_ERR_ARG, "dartstrat params %u %u: %d", prm.exclusion2, prm.jitter, r);
        if (r > 0) REQUIRE((uint32_t)r == n % 3000u + ((flags >> 5) & 1u ? 0u : 1u), "dartstrat writes exactly n");
        break;
    }
#endif
    default:
        break;
    }
#undef FAM_BATCH
    if (buf != guard) free(buf);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    rd r;
    int calls = 0;
    r.p = data;
    r.left = size;
    while (r.left && calls++ < 8) {
        uint32_t op = rd8(&r);
        ss_kind kind = (ss_kind)((int)(rd8(&r) % 20u) - 3);
        uint32_t seed = rd32(&r), n = rd_count(&r), flags = rd32(&r);
        uint32_t i = rd_index(&r, n), dim = rd32(&r) & ((flags & 2u) ? 0xffffffffu : 7u);
        switch (op % 7u) {
        case 0: op_generate(kind, seed, n, flags); break;
        case 1: op_sample(kind, seed, n, i, dim, flags); break;
        case 2: op_pad(kind, seed, n, dim, flags); break;
        case 3: op_family(rd8(&r), seed, n, rd_count(&r), i, flags); break;
        case 4: op_family(rd8(&r), seed, n & 0xffffu, (rd32(&r) & 0xffffu), i, flags); break;
        case 6: /* every public function with each pointer NULL (tests/api_null.h) */
#define FUZZ_NULL_CHECK(c, fn, what) REQUIRE(c, "%s with %s", fn, what)
            API_NULL_SWEEP(FUZZ_NULL_CHECK);
#undef FUZZ_NULL_CHECK
            break;
        default: {
            const char *name = ss_kind_name(kind);
            ss_kind back;
            REQUIRE((name != NULL) == ((int)kind >= 0 && (int)kind < (int)SS_KIND_COUNT), "names of kinds");
            if (name) REQUIRE(ss_kind_from_name(name, &back) == SS_OK && back == kind, "name round trip");
            REQUIRE(ss_strerror((int)seed) != NULL, "strerror never NULL");
            break;
        }
        }
    }
    return 0;
}
