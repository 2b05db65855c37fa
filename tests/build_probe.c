/* tests/build_probe.c - the small program tests/test_build.sh compiles in many configurations
   (C and C++, opt-out macros, allocator override, STRATSAMP_STATIC, two translation units).

   PROBE_USER      this translation unit only defines probe_user(), the second TU of a link
                   test; it defines STRATSAMP_IMPLEMENTATION only with PROBE_USER_IMPL (the
                   STRATSAMP_STATIC case, where every TU has its private copy).
   PROBE_COUNT     install a counting STRATSAMP_MALLOC / STRATSAMP_FREE and check that every
                   allocation is freed and that the override is really used.
   PROBE_TWO_TU    main() also calls probe_user() from the other TU and compares.
   Otherwise main() checks each kind against the opt-out macros: a removed family's kinds give
   SS_ERR_DISABLED from every entry point, the others generate, and it prints one line per
   available kind with a hash of its bits (the script compares them across builds).
   Exit status 0 when every check holds; failures are printed as "FAIL ...". */
#ifdef PROBE_COUNT
#include <stdlib.h>
static long probe_allocs, probe_frees, probe_live;
static void *probe_malloc(size_t sz)
{
    void *p = malloc(sz);
    if (p) { ++probe_allocs; ++probe_live; }
    return p;
}
static void probe_free(void *p)
{
    if (p) { ++probe_frees; --probe_live; }
    free(p);
}
#define STRATSAMP_MALLOC(sz) probe_malloc(sz)
#define STRATSAMP_FREE(p) probe_free(p)
#endif
#ifdef PROBE_ONLY_MALLOC
#define STRATSAMP_MALLOC(sz) malloc(sz)
#endif
#ifdef PROBE_ONLY_FREE
#define STRATSAMP_FREE(p) free(p)
#endif

#if !defined(PROBE_USER) || defined(PROBE_USER_IMPL)
#define STRATSAMP_IMPLEMENTATION
#endif
#include "stratsamp.h"
#include <stdio.h>
#include <stdlib.h>

#ifdef __cplusplus
extern "C" {
#endif
uint32_t probe_user(uint32_t seed);
#ifdef __cplusplus
}
#endif

/* A hash of the first points of every available kind, through the public API. */
static uint32_t probe_digest(uint32_t seed)
{
    uint32_t h = 0x12345678u, xy[2 * 100];
    int k, i, r;
    for (k = 0; k < (int)SS_KIND_COUNT; ++k) {
        if (!ss_kind_available((ss_kind)k)) continue;
        r = ss_generate_u32((ss_kind)k, seed, 100, xy);
        h = ss_hash(h ^ (uint32_t)r);
        for (i = 0; i < 2 * (r > 0 ? r : 0); ++i) h = ss_hash(h ^ xy[i]);
    }
    return h;
}

#ifdef PROBE_USER
uint32_t probe_user(uint32_t seed)
{
    return probe_digest(seed);
}
#else

static int fails;
#define PROBE_CHECK(c, msg, k)                                                                \
    do {                                                                                      \
        if (!(c)) {                                                                           \
            printf("FAIL %s (kind %d)\n", msg, k);                                            \
            ++fails;                                                                          \
        }                                                                                     \
    } while (0)

/* Whether this build removed kind k: its family's column in SS_KIND_LIST, against the opt-out
   macros this build defines (taken from the list, so that no kind can be left out). */
#define PROBE_FAM_CORE 0
#ifdef STRATSAMP_NO_STRATIFIED
#define PROBE_FAM_STRATIFIED 1
#else
#define PROBE_FAM_STRATIFIED 0
#endif
#ifdef STRATSAMP_NO_PROGRESSIVE
#define PROBE_FAM_PROGRESSIVE 1
#else
#define PROBE_FAM_PROGRESSIVE 0
#endif
#ifdef STRATSAMP_NO_QMC
#define PROBE_FAM_QMC 1
#else
#define PROBE_FAM_QMC 0
#endif
#ifdef STRATSAMP_NO_BLUENOISE
#define PROBE_FAM_BLUENOISE 1
#else
#define PROBE_FAM_BLUENOISE 0
#endif
#define PROBE_REMOVED(kind, id, name, family, fn, access, order, out, limit) PROBE_FAM_##family,
static const unsigned char probe_removed[SS_KIND_COUNT] = {SS_KIND_LIST(PROBE_REMOVED)};
#undef PROBE_REMOVED
static int removed(int k)
{
    return probe_removed[k];
}

int main(void)
{
    static float f[2 * 5000];
    static double d[2 * 5000];
    static uint32_t u[2 * 5000];
    uint32_t out[2];
    int k, i, r;
    PROBE_CHECK(ss_kind_available(SS_RANDOM), "random is always available", 0);
    for (k = 0; k < (int)SS_KIND_COUNT; ++k) {
        ss_kind kind = (ss_kind)k;
        if (removed(k)) {
            PROBE_CHECK(!ss_kind_available(kind), "removed kind is not available", k);
            PROBE_CHECK(ss_generate(kind, 1, 16, f) == SS_ERR_DISABLED,
                        "ss_generate of a removed kind gives SS_ERR_DISABLED", k);
            PROBE_CHECK(ss_generate_d(kind, 1, 16, d) == SS_ERR_DISABLED,
                        "ss_generate_d of a removed kind gives SS_ERR_DISABLED", k);
            PROBE_CHECK(ss_generate_u32(kind, 1, 16, u) == SS_ERR_DISABLED,
                        "ss_generate_u32 of a removed kind gives SS_ERR_DISABLED", k);
            PROBE_CHECK(ss_sample_u32(kind, 1, 16, 3, 0, out) == SS_ERR_DISABLED,
                        "ss_sample_u32 of a removed kind gives SS_ERR_DISABLED", k);
            PROBE_CHECK(ss_pad_u32(kind, 1, 16, 2, u) == SS_ERR_DISABLED,
                        "ss_pad_u32 of a removed kind gives SS_ERR_DISABLED", k);
            PROBE_CHECK(!ss_kind_random_access(kind), "removed kind has no random access", k);
            PROBE_CHECK(ss_kind_name(kind) != NULL, "removed kind still has its name", k);
            continue;
        }
        if (!ss_kind_available(kind)) continue; /* not written yet */
        for (i = 0; i < 4; ++i) {
            static const uint32_t ns[4] = {1, 16, 100, 5000};
            uint32_t n = ns[i], h = 0, j;
            r = ss_generate_u32(kind, 7, n, u);
            PROBE_CHECK(r >= 1 && (uint32_t)r <= n, "ss_generate_u32 writes 1..n points", k);
            if (r < 1) continue;
            for (j = 0; j < 2u * (uint32_t)r; ++j) h = ss_hash(h ^ u[j]);
            if (n == 100) printf("kind %s n=%u count=%d digest=%08x\n", ss_kind_name(kind), n, r, h);
            r = ss_pad_u32(kind, 7, n, 3, u); /* n = 5000 uses the allocator */
            PROBE_CHECK(r >= 1, "ss_pad_u32 works", k);
        }
    }
#ifdef PROBE_COUNT
    PROBE_CHECK(probe_allocs > 0, "the STRATSAMP_MALLOC override was called", 0);
    PROBE_CHECK(probe_allocs == probe_frees && probe_live == 0,
                "every STRATSAMP_MALLOC is matched by one STRATSAMP_FREE", 0);
    printf("allocs=%ld frees=%ld\n", probe_allocs, probe_frees);
#endif
#ifdef PROBE_TWO_TU
    PROBE_CHECK(probe_user(7) == probe_digest(7), "the other translation unit sees the same bits", 0);
    printf("two-tu digest=%08x\n", probe_user(7));
#endif
    printf("digest=%08x\n", probe_digest(7));
    printf("probe %s\n", fails ? "FAILED" : "ok");
    return fails ? 1 : 0;
}
#endif
