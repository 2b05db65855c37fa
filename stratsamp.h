/* stratsamp.h - v0.1 - 2D stochastic sample generators for renderers - public domain or MIT
   (see the end of the file)

   Do this:
      #define STRATSAMP_IMPLEMENTATION
   before you include this file in *one* C or C++ file to create the implementation.

      // i.e. it should look like this:
      #include ...
      #define STRATSAMP_IMPLEMENTATION
      #include "stratsamp.h"

   Every other file just includes "stratsamp.h".

   QUICK START

      float xy[2 * 256];
      int n = ss_generate(SS_PMJ02, 7u, 256, xy);    // seed 7, 256 points
      if (n < 0) { fprintf(stderr, "%s\n", ss_strerror(n)); return 1; }
      for (int i = 0; i < n; ++i)
          shade(xy[2 * i], xy[2 * i + 1]);           // each coordinate in [0,1)

   MANUAL (section numbers are referred to elsewhere in this file)
      (see the sections below; the manual is completed as the families land)

   1. OPTIONS (define before the implementation include)
      STRATSAMP_STATIC          every function static (private copy per translation unit)
      SSDEF                     linkage of the public functions (default: extern)
      STRATSAMP_ASSERT(x)       your assert (default: assert.h's assert)
      STRATSAMP_MALLOC(sz)      allocator for the few samplers that need scratch memory;
      STRATSAMP_FREE(p)         define both or neither (default: malloc/free)
      STRATSAMP_NO_STRATIFIED   remove jittered, N-rooks, multi-jittered, CMJ
      STRATSAMP_NO_PROGRESSIVE  remove PJ, PMJ, PMJ02
      STRATSAMP_NO_QMC          remove Halton, Hammersley, Sobol
      STRATSAMP_NO_BLUENOISE    remove Poisson disk, Bridson, dart-throw stratified
      STRATSAMP_NO_ANALYSIS     remove the discrepancy, spectrum and distance functions
      STRATSAMP_NO_SIMD         no AVX2 code paths (x86 GCC/Clang pick them at run time; the
                                portable loops give the same bits)
      Independent random sampling and the core (hash, conversions, ss_generate) always stay.
      A removed kind makes ss_generate return SS_ERR_DISABLED.

   2. THE ONE IDEA
      Every sampler works in 32-bit fixed point: a coordinate is a uint32_t u meaning u / 2^32.
      Randomness is a counter-based hash of (seed, dimension, index), never a stream that must
      be advanced, so the same bits come out on every platform, compiler and optimisation level,
      and many samplers give random access to point i. Floats and doubles are made only at the
      edge, by rounding down (float: top 24 bits times 2^-24; double: u times 2^-32, exact), so
      no output is ever 1.0. Strata with non-power-of-two counts are laid on the 2^-24 grid, so
      a float rounded from a point stays in the point's stratum.

   3. ERRORS
      Functions that can fail return a negative ss_result; ss_strerror names each one.
*/

#ifndef STRATSAMP_H
#define STRATSAMP_H

#define STRATSAMP_VERSION_MAJOR 0
#define STRATSAMP_VERSION_MINOR 1
#define STRATSAMP_VERSION_PATCH 0
#define STRATSAMP_VERSION_STRING "0.1.0"

#include <stddef.h>
#include <stdint.h>

#ifndef SSDEF
#ifdef STRATSAMP_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define SSDEF static __attribute__((unused)) /* a private copy need not use every function */
#else
#define SSDEF static
#endif
#else
#define SSDEF extern
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
   Declarations: core
   ------------------------------------------------------------------------------------------- */

typedef enum ss_kind {
    SS_RANDOM = 0,     /* independent uniform random, random access */
    SS_JITTERED,       /* one point per cell of the most square nx x ny = n grid */
    SS_NROOKS,         /* Latin hypercube: one point per 1/n column and per 1/n row */
    SS_MULTIJITTERED,  /* Chiu, Shirley, Wang 1994: jittered and N-rooks at once */
    SS_CMJ,            /* Kensler 2013 correlated multi-jittered, random access, any n */
    SS_HALTON,         /* bases 2 and 3, seeded scramble, random access */
    SS_HAMMERSLEY,     /* n points, base-2 radical inverse, scrambled by seed */
    SS_SOBOL,          /* (0,2) Sobol with hash-based Owen scrambling, random access */
    SS_PJ,             /* progressive jittered (Christensen, Kensler, Kilpatrick 2018) */
    SS_PMJ,            /* progressive multi-jittered */
    SS_PMJ02,          /* progressive multi-jittered (0,2) */
    SS_POISSON,        /* Poisson disk by dart throwing (Cook 1986); writes at most n */
    SS_BRIDSON,        /* Poisson disk by Bridson 2007; writes at most n */
    SS_DARTSTRAT,      /* the thesis's dart-throw stratified sampler; exactly n */
    SS_KIND_COUNT
} ss_kind;

typedef enum ss_result {
    SS_OK = 0,
    SS_ERR_NULL = -1,      /* a required pointer is NULL */
    SS_ERR_COUNT = -2,     /* n is 0 (or a count is not positive) */
    SS_ERR_TOO_LARGE = -3, /* n, a grid, an index or a dimension beyond its documented limit */
    SS_ERR_KIND = -4,      /* not an ss_kind */
    SS_ERR_DISABLED = -5,  /* the kind's family was compiled out with STRATSAMP_NO_* */
    SS_ERR_NOMEM = -6,     /* STRATSAMP_MALLOC returned NULL */
    SS_ERR_ARG = -7,       /* another argument out of its domain (e.g. nx * ny != n) */
    SS_ERR_NO_ACCESS = -8  /* the sampler has no random access: generate the whole set */
} ss_result;

/* Writes n points as interleaved x,y floats in [0,1) into xy[0 .. 2n-1] and returns how many
   it wrote: exactly n, except SS_POISSON and SS_BRIDSON, which write at most n (the radius
   chosen from n) and return the count. Returns a negative ss_result on bad input, and then
   writes nothing. The same kind, seed and n give the same bits everywhere. */
SSDEF int ss_generate(ss_kind kind, uint32_t seed, uint32_t n, float *xy);
/* The same points as doubles (exactly u / 2^32) and as 32-bit fixed point (u / 2^32). */
SSDEF int ss_generate_d(ss_kind kind, uint32_t seed, uint32_t n, double *xy);
SSDEF int ss_generate_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t *xy);

SSDEF const char *ss_strerror(int code);
/* "random", "jittered", "nrooks", "mj", "cmj", "halton", "hammersley", "sobol", "pj", "pmj",
   "pmj02", "poisson", "bridson", "dartstrat"; NULL for a value that is not a kind. */
SSDEF const char *ss_kind_name(ss_kind kind);
/* Looks a name up; returns SS_OK and sets *kind, or SS_ERR_KIND. */
SSDEF int ss_kind_from_name(const char *name, ss_kind *kind);
/* 1 when the kind is compiled in, 0 when its family was opted out or it is not a kind. */
SSDEF int ss_kind_available(ss_kind kind);

/* The counter-based RNG every sampler shares. ss_hash is a 32-bit integer bijection
   (Wellons's lowbias32); ss_key derives the key of one random stream from a seed and a
   dimension number; ss_rand(key, i) is the i-th 32-bit draw of that stream. */
SSDEF uint32_t ss_hash(uint32_t x);
SSDEF uint32_t ss_key(uint32_t seed, uint32_t dim);
SSDEF uint32_t ss_rand(uint32_t key, uint32_t i);

/* Fixed point to float and double by rounding down: never 1.0. */
SSDEF float ss_to_float(uint32_t u);
SSDEF double ss_to_double(uint32_t u);

/* Nested uniform (Owen) scrambling of the bits of a 32-bit fraction (Burley 2020, with
   Vegdahl's improved hash): a bijection in which output bit b depends only on input bits
   b..31 and the seed, so it maps every aligned dyadic interval onto one of the same size. */
SSDEF uint32_t ss_owen(uint32_t x, uint32_t seed);
SSDEF uint32_t ss_reverse_bits(uint32_t x);

/* PADDING: independent 2D dimensions for a renderer (pixel, lens, light, BSDF, ...).
   A renderer asks for point i of the n-point pattern of dimension pair `dim` of a stream
   `seed` (say, a hash of the pixel and the frame). Dimension 0 is the pattern ss_generate
   gives for that seed, in its own order. Each dim > 0 is the same kind of pattern with its own
   seed, visited in an order that is an Owen-scrambled permutation of [0, n): the n points of
   every dimension are still the whole pattern (every stratum, net and distance property
   holds), but which point of dimension a goes with which of dimension b is random, as in
   pbrt's PaddedSobol and Cycles. For n a power of two, the first 2^k points of every
   dimension are an aligned block of the pattern, so prefixes of (0,2)-sequences stay nets.
   ss_sample_u32 needs a sampler with random access (SS_ERR_NO_ACCESS otherwise);
   ss_pad_u32 writes the whole permuted pattern of one dimension for any sampler. */
SSDEF int ss_sample_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t i, uint32_t dim,
                        uint32_t out[2]);
SSDEF int ss_pad_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t dim, uint32_t *xy);
/* The seed of dimension pair dim's pattern, and the permuted index of point i in it. */
SSDEF uint32_t ss_pad_seed(uint32_t seed, uint32_t dim);
SSDEF uint32_t ss_pad_index(uint32_t seed, uint32_t n, uint32_t i, uint32_t dim);
/* 1 when kind has random access (ss_sample_u32 works), else 0. */
SSDEF int ss_kind_random_access(ss_kind kind);

/* Independent random sampling: point i of the set (seed) alone, and n points in a batch. */
SSDEF void ss_random_at(uint32_t seed, uint32_t i, uint32_t out[2]);
SSDEF int ss_random_u32(uint32_t seed, uint32_t n, uint32_t *xy);

/* Family declarations follow, one block per family. */
#include "src/stratified_api.h"
#include "src/progressive_api.h"
#include "src/qmc_api.h"
#include "src/bluenoise_api.h"
#include "src/analysis_api.h"

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_H */

/* =============================================================================================
   Implementation
   =========================================================================================== */

#ifdef STRATSAMP_IMPLEMENTATION
#ifndef STRATSAMP_IMPLEMENTATION_DONE
#define STRATSAMP_IMPLEMENTATION_DONE

#include <string.h>

#if defined(STRATSAMP_MALLOC) && defined(STRATSAMP_FREE)
#elif !defined(STRATSAMP_MALLOC) && !defined(STRATSAMP_FREE)
#include <stdlib.h>
#define STRATSAMP_MALLOC(sz) malloc(sz)
#define STRATSAMP_FREE(p) free(p)
#else
#error "stratsamp.h: define both STRATSAMP_MALLOC and STRATSAMP_FREE, or neither"
#endif

#ifndef STRATSAMP_ASSERT
#include <assert.h>
#define STRATSAMP_ASSERT(x) assert(x)
#endif

#if defined(__cplusplus) || (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L)
#define SS__INLINE static inline
#else
#define SS__INLINE static
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------------
   Core: the hash, the stream keys, conversions, cells on the 24-bit grid, buffers
   ------------------------------------------------------------------------------------------- */

/* lowbias32 (C. Wellons, hash-prospector): a bijection of 32-bit integers, bias ~0.17. */
SS__INLINE uint32_t ss__hash(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/* The key of stream (seed, dim). Distinct dims of one seed give unrelated keys. */
SS__INLINE uint32_t ss__key(uint32_t seed, uint32_t dim)
{
    return ss__hash(ss__hash(seed ^ 0xa511e9b3u) + 0x9e3779b9u * (dim + 1u));
}

/* Draw i of a stream. The index is xored with the key and multiplied by an odd number taken
   from the key before hashing: with a plain hash(key ^ i), two keys that differ only in
   their low bits would give the same values in another order. */
SS__INLINE uint32_t ss__rand(uint32_t key, uint32_t i)
{
    return ss__hash((i ^ key) * ((key >> 1) | 1u));
}

SS__INLINE float ss__to_float(uint32_t u)
{
    return (float)(u >> 8) * (1.0f / 16777216.0f);
}

SS__INLINE double ss__to_double(uint32_t u)
{
    return (double)u * (1.0 / 4294967296.0);
}

/* r * w / 2^32, the uniform choice of [0, w) by a 32-bit draw r. */
SS__INLINE uint32_t ss__scale(uint32_t r, uint32_t w)
{
    return (uint32_t)(((uint64_t)r * w) >> 32);
}

/* Cell c of m equal cells of [0,1), as the fixed-point range [lo, hi):
       lo = ceil(c * 2^32 / m), rounded up to a multiple of 256 (the 2^-24 grid) when m <= 2^24,
       hi = ceil((c + 1) * 2^32 / m), the exact bound (2^32 for the last cell).
   So the u32 (and the double, u / 2^32 exactly) lies in the exact cell [c/m, (c+1)/m), and
   its float rounding (u >> 8) / 2^24 does too when m <= 2^24 (a float cannot tell finer cells
   apart). The range is never empty: its width is at least 2^32/m - 255 > 0 for m < 2^24, and
   the grids agree from m = 2^24 on. */
SS__INLINE uint32_t ss__cell_lo(uint32_t c, uint32_t m)
{
    /* ceil(c * 2^24 / m) * 256 = ceil(ceil(c * 2^32 / m) / 256) * 256, or ceil(c * 2^32 / m) */
    if (m <= (1u << 24)) {
        uint64_t num = ((uint64_t)c << 24) + (m - 1u);
        return (uint32_t)((num / m) << 8);
    } else {
        uint64_t num = ((uint64_t)c << 32) + (m - 1u);
        return (uint32_t)(num / m);
    }
}

/* A uniform point of cell c (< m) of m, from the 32-bit draw r. Setup-speed (two 64-bit
   divisions); hot loops step the same bounds incrementally. */
SS__INLINE uint32_t ss__cell_point(uint32_t c, uint32_t m, uint32_t r)
{
    uint32_t lo = ss__cell_lo(c, m);
    uint64_t hi = (((uint64_t)(c + 1u) << 32) + (m - 1u)) / m;
    return lo + (uint32_t)(((uint64_t)r * (hi - lo)) >> 32);
}

/* Which of m cells the fixed-point coordinate u is in, on the grid of ss__cell_lo (for every
   point ss__cell_point makes, the exact cell and this one agree). */
SS__INLINE uint32_t ss__cell_of(uint32_t u, uint32_t m)
{
    if (m <= (1u << 24))
        return (uint32_t)(((uint64_t)(u >> 8) * m) >> 24);
    return (uint32_t)(((uint64_t)u * m) >> 32);
}

SS__INLINE uint32_t ss__reverse(uint32_t x)
{
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

/* On bit-reversed input, so that the carries of adds and multiplies (which move only
   towards higher bits) make each bit depend only on the bits below it: after reversing
   back, on the bits above it, which is the Owen property. Constants from Vegdahl's
   "Building a better LK hash" (2021, final version); the seed is hashed first, as the hash
   works best with random seeds. */
SS__INLINE uint32_t ss__owen_rev(uint32_t r, uint32_t hseed)
{
    r ^= r * 0x3d20adeau;
    r += hseed;
    r *= (hseed >> 16) | 1u;
    r ^= r * 0x05526c56u;
    r ^= r * 0x53a22864u;
    return r;
}

SS__INLINE uint32_t ss__owen_seed(uint32_t seed)
{
    return ss__hash(seed ^ 0x79c68e4au);
}

SS__INLINE uint32_t ss__owen(uint32_t x, uint32_t seed)
{
    return ss__reverse(ss__owen_rev(ss__reverse(x), ss__owen_seed(seed)));
}

/* Output buffers. Internally every generator writes fixed-point words; ss_generate and
   ss_generate_d let it write them into the caller's float or double buffer and convert in
   place. All access to such a buffer goes through memcpy, so no object is ever read through
   an lvalue of another type (strict aliasing holds, and -O2 makes each memcpy one move). */
SS__INLINE void ss__st(void *buf, size_t i, uint32_t v)
{
    memcpy((unsigned char *)buf + 4u * i, &v, 4);
}

SS__INLINE uint32_t ss__ld(const void *buf, size_t i)
{
    uint32_t v;
    memcpy(&v, (const unsigned char *)buf + 4u * i, 4);
    return v;
}

/* 1 when 2n words of size 'elem' are addressable. */
SS__INLINE int ss__fits(uint32_t n, size_t elem)
{
    return (size_t)n <= ((size_t)-1) / (2u * elem);
}

SS__INLINE void *ss__alloc(size_t bytes)
{
    return bytes ? STRATSAMP_MALLOC(bytes) : NULL;
}

SS__INLINE void ss__free(void *p)
{
    if (p) STRATSAMP_FREE(p);
}

/* ---------------------------------------------------------------------------------------------
   Independent random
   ------------------------------------------------------------------------------------------- */

SSDEF uint32_t ss_hash(uint32_t x) { return ss__hash(x); }
SSDEF uint32_t ss_key(uint32_t seed, uint32_t dim) { return ss__key(seed, dim); }
SSDEF uint32_t ss_rand(uint32_t key, uint32_t i) { return ss__rand(key, i); }
SSDEF float ss_to_float(uint32_t u) { return ss__to_float(u); }
SSDEF uint32_t ss_owen(uint32_t x, uint32_t seed) { return ss__owen(x, seed); }
SSDEF uint32_t ss_reverse_bits(uint32_t x) { return ss__reverse(x); }
SSDEF double ss_to_double(uint32_t u) { return ss__to_double(u); }

/* Dimensions 0 and 1 of the seed are x and y. */
SSDEF void ss_random_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    out[0] = ss__rand(ss__key(seed, 0), i);
    out[1] = ss__rand(ss__key(seed, 1), i);
}

static int ss__at_random(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    ss_random_at(seed, i, out);
    return SS_OK;
}

static int ss__gen_random(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t kx = ss__key(seed, 0), ky = ss__key(seed, 1), i;
    for (i = 0; i < n; ++i) {
        ss__st(xy, 2u * (size_t)i, ss__rand(kx, i));
        ss__st(xy, 2u * (size_t)i + 1u, ss__rand(ky, i));
    }
    return (int)n;
}

SSDEF int ss_random_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > 0x7fffffffu || !ss__fits(n, 4)) return SS_ERR_TOO_LARGE;
    return ss__gen_random(seed, n, xy);
}

/* The largest count ss_generate accepts (it returns int); defined before the families, which
   use it for their own functions' limits. */
#define SS__MAX_N 0x7fffffffu

/* Family implementations, in the order of the declarations. */
#ifndef STRATSAMP_NO_STRATIFIED
#include "src/stratified_impl.h"
#endif
#ifndef STRATSAMP_NO_PROGRESSIVE
#include "src/progressive_impl.h"
#endif
#ifndef STRATSAMP_NO_QMC
#include "src/qmc_impl.h"
#endif
#ifndef STRATSAMP_NO_BLUENOISE
#include "src/bluenoise_impl.h"
#endif
#ifndef STRATSAMP_NO_ANALYSIS
#include "src/analysis_impl.h"
#endif

/* ---------------------------------------------------------------------------------------------
   ss_generate: the one dispatch table
   ------------------------------------------------------------------------------------------- */

typedef int (*ss__genfn)(uint32_t seed, uint32_t n, void *xy);

/* Each family's implementation defines SS__GEN_<KIND> as its batch generator
   int f(uint32_t seed, uint32_t n, void *xy) that writes 2n fixed-point words through ss__st,
   may read them back through ss__ld, and returns the count or a negative ss_result. It is
   called only with xy != NULL and 1 <= n <= SS__MAX_N. */

#ifndef SS__GEN_JITTERED
#define SS__GEN_JITTERED 0
#endif
#ifndef SS__GEN_NROOKS
#define SS__GEN_NROOKS 0
#endif
#ifndef SS__GEN_MULTIJITTERED
#define SS__GEN_MULTIJITTERED 0
#endif
#ifndef SS__GEN_CMJ
#define SS__GEN_CMJ 0
#endif
#ifndef SS__GEN_HALTON
#define SS__GEN_HALTON 0
#endif
#ifndef SS__GEN_HAMMERSLEY
#define SS__GEN_HAMMERSLEY 0
#endif
#ifndef SS__GEN_SOBOL
#define SS__GEN_SOBOL 0
#endif
#ifndef SS__GEN_PJ
#define SS__GEN_PJ 0
#endif
#ifndef SS__GEN_PMJ
#define SS__GEN_PMJ 0
#endif
#ifndef SS__GEN_PMJ02
#define SS__GEN_PMJ02 0
#endif
#ifndef SS__GEN_POISSON
#define SS__GEN_POISSON 0
#endif
#ifndef SS__GEN_BRIDSON
#define SS__GEN_BRIDSON 0
#endif
#ifndef SS__GEN_DARTSTRAT
#define SS__GEN_DARTSTRAT 0
#endif

static const ss__genfn ss__gen_table[SS_KIND_COUNT] = {
    ss__gen_random,       SS__GEN_JITTERED, SS__GEN_NROOKS,     SS__GEN_MULTIJITTERED,
    SS__GEN_CMJ,          SS__GEN_HALTON,   SS__GEN_HAMMERSLEY, SS__GEN_SOBOL,
    SS__GEN_PJ,           SS__GEN_PMJ,      SS__GEN_PMJ02,      SS__GEN_POISSON,
    SS__GEN_BRIDSON,      SS__GEN_DARTSTRAT,
};

/* Random access: SS__AT_<KIND> is int f(uint32_t seed, uint32_t n, uint32_t i,
   uint32_t out[2]) giving point i (< n) of the n-point set exactly as the batch writes it;
   called only with out != NULL and i < n <= SS__MAX_N. */
typedef int (*ss__atfn)(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2]);
#ifndef SS__AT_JITTERED
#define SS__AT_JITTERED 0
#endif
#ifndef SS__AT_NROOKS
#define SS__AT_NROOKS 0
#endif
#ifndef SS__AT_MULTIJITTERED
#define SS__AT_MULTIJITTERED 0
#endif
#ifndef SS__AT_CMJ
#define SS__AT_CMJ 0
#endif
#ifndef SS__AT_HALTON
#define SS__AT_HALTON 0
#endif
#ifndef SS__AT_HAMMERSLEY
#define SS__AT_HAMMERSLEY 0
#endif
#ifndef SS__AT_SOBOL
#define SS__AT_SOBOL 0
#endif
#ifndef SS__AT_PJ
#define SS__AT_PJ 0
#endif
#ifndef SS__AT_PMJ
#define SS__AT_PMJ 0
#endif
#ifndef SS__AT_PMJ02
#define SS__AT_PMJ02 0
#endif
#ifndef SS__AT_POISSON
#define SS__AT_POISSON 0
#endif
#ifndef SS__AT_BRIDSON
#define SS__AT_BRIDSON 0
#endif
#ifndef SS__AT_DARTSTRAT
#define SS__AT_DARTSTRAT 0
#endif

static const ss__atfn ss__at_table[SS_KIND_COUNT] = {
    ss__at_random,  SS__AT_JITTERED, SS__AT_NROOKS,     SS__AT_MULTIJITTERED,
    SS__AT_CMJ,     SS__AT_HALTON,   SS__AT_HAMMERSLEY, SS__AT_SOBOL,
    SS__AT_PJ,      SS__AT_PMJ,      SS__AT_PMJ02,      SS__AT_POISSON,
    SS__AT_BRIDSON, SS__AT_DARTSTRAT,
};

static const char *const ss__kind_names[SS_KIND_COUNT] = {
    "random", "jittered", "nrooks", "mj",      "cmj",     "halton",  "hammersley",
    "sobol",  "pj",       "pmj",    "pmj02",   "poisson", "bridson", "dartstrat",
};

SSDEF const char *ss_kind_name(ss_kind kind)
{
    if ((int)kind < 0 || (int)kind >= (int)SS_KIND_COUNT) return NULL;
    return ss__kind_names[kind];
}

SSDEF int ss_kind_from_name(const char *name, ss_kind *kind)
{
    int k;
    if (!name || !kind) return SS_ERR_NULL;
    for (k = 0; k < (int)SS_KIND_COUNT; ++k)
        if (strcmp(name, ss__kind_names[k]) == 0) {
            *kind = (ss_kind)k;
            return SS_OK;
        }
    return SS_ERR_KIND;
}

SSDEF int ss_kind_available(ss_kind kind)
{
    if ((int)kind < 0 || (int)kind >= (int)SS_KIND_COUNT) return 0;
    return ss__gen_table[kind] != 0;
}

SSDEF int ss_kind_random_access(ss_kind kind)
{
    if ((int)kind < 0 || (int)kind >= (int)SS_KIND_COUNT) return 0;
    return ss__at_table[kind] != 0;
}

/* ---------------------------------------------------------------------------------------------
   Padding
   ------------------------------------------------------------------------------------------- */

SSDEF uint32_t ss_pad_seed(uint32_t seed, uint32_t dim)
{
    return dim ? ss__key(seed ^ 0x2545f491u, dim) : seed;
}

/* The Owen scramble of the m = ceil(log2 n) index bits, walked until it lands below n: a
   bijection of [0, n) that maps aligned 2^k blocks onto aligned 2^k blocks when n = 2^m. */
SSDEF uint32_t ss_pad_index(uint32_t seed, uint32_t n, uint32_t i, uint32_t dim)
{
    uint32_t m = 0, key, j = i;
    if (dim == 0 || n <= 1 || i >= n) return i;
    while (m < 32 && (n - 1u) >> m) ++m;
    key = ss__key(ss_pad_seed(seed, dim), 0x7fffffffu);
    do {
        j = ss__owen(j << (32u - m), key) >> (32u - m);
    } while (j >= n);
    return j;
}

SSDEF int ss_sample_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t i, uint32_t dim,
                        uint32_t out[2])
{
    if ((int)kind < 0 || (int)kind >= (int)SS_KIND_COUNT) return SS_ERR_KIND;
    if (!ss__gen_table[kind]) return SS_ERR_DISABLED;
    if (!ss__at_table[kind]) return SS_ERR_NO_ACCESS;
    if (!out) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || i >= n) return SS_ERR_TOO_LARGE;
    return ss__at_table[kind](ss_pad_seed(seed, dim), n, ss_pad_index(seed, n, i, dim), out);
}

SSDEF const char *ss_strerror(int code)
{
    if (code >= 0) return "success";
    switch (code) {
    case SS_ERR_NULL: return "a required pointer is NULL";
    case SS_ERR_COUNT: return "the count must be at least 1";
    case SS_ERR_TOO_LARGE: return "a count, grid, index or dimension is beyond its limit";
    case SS_ERR_KIND: return "not a sampler kind";
    case SS_ERR_DISABLED: return "this sampler's family was compiled out (STRATSAMP_NO_*)";
    case SS_ERR_NOMEM: return "out of memory";
    case SS_ERR_ARG: return "an argument is out of its domain";
    case SS_ERR_NO_ACCESS: return "this sampler has no random access; generate the whole set";
    default: break;
    }
#ifdef SS__STRERROR_EXTRA
    return SS__STRERROR_EXTRA(code);
#else
    return "unknown error code";
#endif
}

static int ss__dispatch(ss_kind kind, uint32_t seed, uint32_t n, void *xy, size_t elem)
{
    if ((int)kind < 0 || (int)kind >= (int)SS_KIND_COUNT) return SS_ERR_KIND;
    if (!ss__gen_table[kind]) return SS_ERR_DISABLED;
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || !ss__fits(n, elem)) return SS_ERR_TOO_LARGE;
    return ss__gen_table[kind](seed, n, xy);
}

SSDEF int ss_generate_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t *xy)
{
    return ss__dispatch(kind, seed, n, xy, sizeof(uint32_t));
}

SSDEF int ss_pad_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t dim, uint32_t *xy)
{
    unsigned char small[512], *seen;
    uint32_t i;
    int r = ss__dispatch(kind, ss_pad_seed(seed, dim), n, xy, sizeof(uint32_t));
    if (r <= 0 || dim == 0) return r;
    n = (uint32_t)r; /* Poisson and Bridson may give fewer: permute what there is */
    seen = (n <= 8u * sizeof small) ? small : (unsigned char *)ss__alloc((n + 7u) / 8u);
    if (!seen) return SS_ERR_NOMEM;
    memset(seen, 0, (n + 7u) / 8u);
    /* xy[i] <- xy[pi(i)], one cycle at a time */
    for (i = 0; i < n; ++i) {
        uint32_t j = i, tx, ty;
        if (seen[i >> 3] & (1u << (i & 7))) continue;
        tx = xy[2u * (size_t)i];
        ty = xy[2u * (size_t)i + 1u];
        for (;;) {
            uint32_t k = ss_pad_index(seed, n, j, dim);
            seen[j >> 3] |= (unsigned char)(1u << (j & 7));
            if (k == i) {
                xy[2u * (size_t)j] = tx;
                xy[2u * (size_t)j + 1u] = ty;
                break;
            }
            xy[2u * (size_t)j] = xy[2u * (size_t)k];
            xy[2u * (size_t)j + 1u] = xy[2u * (size_t)k + 1u];
            j = k;
        }
    }
    if (seen != small) ss__free(seen);
    return r;
}

SSDEF int ss_generate(ss_kind kind, uint32_t seed, uint32_t n, float *xy)
{
    int r = ss__dispatch(kind, seed, n, xy, sizeof(float));
    size_t i, m;
    if (r <= 0) return r;
    m = 2u * (size_t)r;
    for (i = 0; i < m; ++i) {
        float f = ss__to_float(ss__ld(xy, i));
        memcpy(xy + i, &f, sizeof f);
    }
    return r;
}

SSDEF int ss_generate_d(ss_kind kind, uint32_t seed, uint32_t n, double *xy)
{
    int r = ss__dispatch(kind, seed, n, xy, sizeof(double));
    size_t i;
    if (r <= 0) return r;
    /* The words fill the first half of the buffer; widen from the end so that no word is
       overwritten before it is read (double j covers words 2j and 2j+1, both >= j). */
    for (i = 2u * (size_t)r; i-- > 0;) {
        double d = ss__to_double(ss__ld(xy, i));
        memcpy(xy + i, &d, sizeof d);
    }
    return r;
}

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_IMPLEMENTATION_DONE */
#endif /* STRATSAMP_IMPLEMENTATION */

/*
------------------------------------------------------------------------------
This software is available under 2 licenses -- choose whichever you prefer.
------------------------------------------------------------------------------
ALTERNATIVE A - MIT License
Copyright (c) 2026 the stratsamp developers
Permission is hereby granted, free of charge, to any person obtaining a copy of
this software and associated documentation files (the "Software"), to deal in
the Software without restriction, including without limitation the rights to
use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies
of the Software, and to permit persons to whom the Software is furnished to do
so, subject to the following conditions:
The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.
THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
------------------------------------------------------------------------------
ALTERNATIVE B - Public Domain (www.unlicense.org)
This is free and unencumbered software released into the public domain.
Anyone is free to copy, modify, publish, use, compile, sell, or distribute this
software, either in source code form or as a compiled binary, for any purpose,
commercial or non-commercial, and by any means.
In jurisdictions that recognize copyright laws, the author or authors of this
software dedicate any and all copyright interest in the software to the public
domain. We make this dedication in perpetuity for the benefit of the public and
to the detriment of our heirs and successors. We intend this dedication to be an
overt inclusion of a government certification of the software in the
public domain.
------------------------------------------------------------------------------
*/
