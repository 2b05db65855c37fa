/* ---------------------------------------------------------------------------------------------
   qmc family: implementation (Sobol, Halton, Hammersley)

   SOBOL (0,2) WITH HASH-BASED OWEN SCRAMBLING
     I. M. Sobol', "On the distribution of points in a cube and the approximate evaluation of
     integrals", USSR Computational Mathematics and Mathematical Physics 7(4):86-112, 1967.
     A. B. Owen, "Randomly permuted (t,m,s)-nets and (t,s)-sequences", in Monte Carlo and
     Quasi-Monte Carlo Methods in Scientific Computing, H. Niederreiter and P. J.-S. Shiue
     (eds.), Lecture Notes in Statistics 106, Springer, 1995, pp. 299-317.
     B. Burley, "Practical Hash-based Owen Scrambling", Journal of Computer Graphics
     Techniques (JCGT) 9(4):1-20, 2020.
     N. Vegdahl, "Building a Better LK Hash", psychopath.io, 2021-01-30 (rev. 2021-05-08): the
     hash inside ss__owen.
   The exact definition (the GPU port in stratsamp_gl.h computes the same bits):
     d0(i) = ss__reverse(i)                                  (van der Corput)
     d1(i) = XOR over the set bits j of i of V[j], V[0] = 0x80000000, V[j] = V[j-1]^(V[j-1]>>1)
             (the second Sobol dimension: the Pascal matrix mod 2)
     x = ss__owen(d0(i), ss__key(S, 0)),  y = ss__owen(d1(i), ss__key(S, 1))
     shuffled variant: i' = ss__owen(i, ss__key(S, 2)), then the same with i'.
   Stream dims of the seed: 0 = x scramble, 1 = y scramble, 2 = index shuffle.
   Guarantee: for every k <= 32 every aligned block [c 2^k, (c+1) 2^k) of indices, so every
   power-of-two prefix, is a (0,k,2)-net: each elementary interval of area 2^-k of any shape
   holds exactly one point; in the float output too for k <= 24 (floats keep 24 bits). The
   shuffled variant maps aligned index blocks onto aligned blocks, so the same holds.
   Cost: O(1) per point, no tables, random access to any i < 2^32. Used here: the bits of
   reverse(d1(i)) are the superset-XOR (Moebius) transform of the bits of i, since bit k of
   V[j] from the top is binomial(j,k) mod 2 = [k subset of j]; five shift-mask-xor steps give
   it, and ss__owen(d, key) = reverse(owen_rev(reverse(d), h)), so a point costs two hashes,
   two bit reversals and the transform, in the batch and in random access alike (no
   count-trailing-zeros stepping is needed, and points are independent, so they vectorize).

   HALTON, BASES 2 AND 3, SCRAMBLED
     J. H. Halton, "On the efficiency of certain quasi-random sequences of points in evaluating
     multi-dimensional integrals", Numerische Mathematik 2:84-90, 1960.
     (Owen 1995 and Burley 2020 as above for the scrambling.)
   x = ss__owen(ss__reverse(i), ss__key(S, 3)): the Owen-scrambled base-2 radical inverse.
   y: base-3 digits d_0, d_1, ... of i (d_0 least significant) become the output digits
   e_0, e_1, ... (e_0 most significant), each by one of the 6 permutations of {0,1,2}:
     k < 7:       chosen by a hash of (seed, k, i mod 3^k): Owen's nested uniform scrambling
                  of the leading 7 digits (stream dim 4);
     7 <= k < 15: chosen by a hash of (seed, i mod 3^7) (one hash gives all 8 choices, stream
                  dim 5): random digit permutations, drawn anew in each of the 3^7 leading
                  cells.
   D = e_0 e_1 ... e_14 (base 3) is the point's cell among 3^15 equal cells. Inside that cell
   the point is placed by a random tail t = ss__rand(ss__key(S, 6), i) in the range
   [ceil(D 2^24 / 3^15) 2^-24, (D+1) / 3^15): the lower end is on the 2^-24 grid, so the float
   rounding of the point stays in the cell, and the cells of 3^b, b <= 15, nest exactly in
   those of 3^15. All integer arithmetic.
   Guarantee: every prefix of 2^a 3^b points, b <= 15 (a <= 24 for floats), has exactly one
   point in each cell [c/2^a, (c+1)/2^a) x [d/3^b, (d+1)/3^b), in the u32 (exact bounds) and
   the float output (more generally every aligned index block of that length).
   Cost: O(1) per point in the batch (a table of 3^7 cells' digit contributions, updated each
   3^7 points; 17.5 KB of scratch through STRATSAMP_MALLOC for n > 256), random access about
   twenty hashes (the ones the batch tabulates).

   HAMMERSLEY
     J. M. Hammersley, "Monte Carlo methods for solving multivariable problems", Annals of the
     New York Academy of Sciences 86(3):844-874, 1960.
   The set of n points: x_i jittered by r = ss__rand(ss__key(S, 7), i) inside column i,
   x_i = lo + floor(r (hi - lo) / 2^32) with lo = ss__cell_lo(i, n) (on the 2^-24 grid for
   n <= 2^24) and hi = ceil((i+1) 2^32 / n), the exact column end; y_i = ss__owen(
   ss__reverse(i), ss__key(S, 8)), the Owen-scrambled base-2 radical inverse.
   Guarantee: point i lies in the exact column [i/n, (i+1)/n) in the u32 and double output,
   and in the float output for n <= 2^24 (then also ss__cell_of(x, n) = i); for n = 2^k the set
   is a (0,k,2)-net (u32 for any k, float for k <= 24): x's top k bits are i and y's top bits
   an Owen-scrambled bit reversal of i, which is the Owen-scrambled classic net. It is a SET:
   the points depend on n, and the first m points of the n-point set are not the m-point set.
   Cost: O(1) per point (two hashes, one bit reversal, column bounds stepped as quotient and
   remainder), random access in O(1) (one 64-bit division).

   SPEED. The batches work in blocks of 64 points in local arrays; on x86 with GCC or Clang
   the Sobol and Hammersley blocks also exist as AVX2 code, used when the processor has AVX2
   (__builtin_cpu_supports). Integer operations only: both give the same bits, and the tests
   compare them. Define STRATSAMP_NO_SIMD to compile the portable loops alone.
   ------------------------------------------------------------------------------------------- */

/* ---- Sobol ---------------------------------------------------------------------------- */

/* ss__reverse written as a rotation and four delta swaps: the same linear map of the bits
   (so the same result for every input), in a form compilers vectorize. */
SS__INLINE uint32_t ss__qmc_rev(uint32_t x)
{
    uint32_t t;
    x = (x >> 16) | (x << 16);
    t = (x ^ (x >> 8)) & 0x00ff00ffu;
    x ^= t ^ (t << 8);
    t = (x ^ (x >> 4)) & 0x0f0f0f0fu;
    x ^= t ^ (t << 4);
    t = (x ^ (x >> 2)) & 0x33333333u;
    x ^= t ^ (t << 2);
    t = (x ^ (x >> 1)) & 0x55555555u;
    x ^= t ^ (t << 1);
    return x;
}

/* reverse(d1(i)): bit k of the result is the XOR of the bits j of i with k subset of j. */
SS__INLINE uint32_t ss__sobol_d1r(uint32_t i)
{
    i ^= (i >> 1) & 0x55555555u;
    i ^= (i >> 2) & 0x33333333u;
    i ^= (i >> 4) & 0x0f0f0f0fu;
    i ^= (i >> 8) & 0x00ff00ffu;
    i ^= i >> 16;
    return i;
}

SSDEF int ss_sobol_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    out[0] = ss__qmc_rev(ss__owen_rev(i, ss__owen_seed(ss__key(seed, 0))));
    out[1] = ss__qmc_rev(ss__owen_rev(ss__sobol_d1r(i), ss__owen_seed(ss__key(seed, 1))));
    return SS_OK;
}

SSDEF int ss_sobol_shuffled_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    return ss_sobol_at(seed, ss__owen(i, ss__key(seed, 2)), out);
}

/* The batches work in blocks of SS__QMC_BLOCK points written to a local array by a loop the
   compiler vectorizes, then copied out. On x86 with GCC or Clang the block loops are also
   compiled for AVX2 (8 lanes with a native 32-bit multiply) and picked at run time when the
   processor has it; integer operations only, so both give the same bits (define
   STRATSAMP_NO_SIMD to keep only the portable loop). */
#define SS__QMC_BLOCK 64u

#if !defined(STRATSAMP_NO_SIMD) && !defined(__TINYC__) && \
    (defined(__x86_64__) || defined(__i386__)) && \
    (defined(__clang__) ||                                                                   \
     (defined(__GNUC__) && (__GNUC__ > 4 || (__GNUC__ == 4 && __GNUC_MINOR__ >= 9))))
#define SS__QMC_AVX2 1
#else
#define SS__QMC_AVX2 0
#endif

/* 1 when the AVX2 block loops may run here. (__builtin_cpu_init is idempotent; it makes the
   check valid even when called from a constructor that runs before the runtime's own.) */
SS__INLINE int ss__qmc_avx2(void)
{
#if SS__QMC_AVX2
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
    return 0;
#endif
}

/* Block of Sobol points i0 .. i0 + SS__QMC_BLOCK - 1 (h0, h1, h2 the pre-hashed scramble seeds
   of x, y and the index shuffle) into b[0 .. 2 SS__QMC_BLOCK - 1]. */
static void ss__sobol_block(uint32_t i0, uint32_t h0, uint32_t h1, uint32_t h2, int shuffled,
                            uint32_t *b)
{
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; ++j) {
        uint32_t i = i0 + j;
        if (shuffled) i = ss__qmc_rev(ss__owen_rev(ss__qmc_rev(i), h2));
        b[2u * j] = ss__qmc_rev(ss__owen_rev(i, h0));
        b[2u * j + 1u] = ss__qmc_rev(ss__owen_rev(ss__sobol_d1r(i), h1));
    }
}

#if SS__QMC_AVX2
#include <immintrin.h>
#define SS__AVX2 __attribute__((target("avx2")))

/* The same steps, 8 lanes at a time. Bit reversal: each byte through two nibble tables,
   then the bytes of each 32-bit lane in reverse order. */
SS__INLINE SS__AVX2 __m256i ss__v_rev(__m256i v)
{
    const __m256i m4 = _mm256_set1_epi8(15);
    const __m256i lo_t = _mm256_setr_epi8(0, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15, 0,
                                          8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15);
    const __m256i hi_t = _mm256_setr_epi8(0, -128, 64, -64, 32, -96, 96, -32, 16, -112, 80, -48,
                                          48, -80, 112, -16, 0, -128, 64, -64, 32, -96, 96, -32,
                                          16, -112, 80, -48, 48, -80, 112, -16);
    const __m256i bs = _mm256_setr_epi8(3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12, 3, 2,
                                        1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12);
    __m256i l = _mm256_and_si256(v, m4), h = _mm256_and_si256(_mm256_srli_epi16(v, 4), m4);
    v = _mm256_or_si256(_mm256_shuffle_epi8(hi_t, l), _mm256_shuffle_epi8(lo_t, h));
    return _mm256_shuffle_epi8(v, bs);
}

/* ss__owen_rev with hv = the hashed seed and mv = (hseed >> 16) | 1 in every lane. */
SS__INLINE SS__AVX2 __m256i ss__v_owen_rev(__m256i r, __m256i hv, __m256i mv)
{
    r = _mm256_xor_si256(r, _mm256_mullo_epi32(r, _mm256_set1_epi32(0x3d20adea)));
    r = _mm256_add_epi32(r, hv);
    r = _mm256_mullo_epi32(r, mv);
    r = _mm256_xor_si256(r, _mm256_mullo_epi32(r, _mm256_set1_epi32(0x05526c56)));
    r = _mm256_xor_si256(r, _mm256_mullo_epi32(r, _mm256_set1_epi32(0x53a22864)));
    return r;
}

SS__INLINE SS__AVX2 __m256i ss__v_sobol_d1r(__m256i v)
{
    const __m256i m1 = _mm256_set1_epi32(0x55555555), m2 = _mm256_set1_epi32(0x33333333);
    const __m256i m4 = _mm256_set1_epi32(0x0f0f0f0f), m8 = _mm256_set1_epi32(0x00ff00ff);
    v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 1), m1));
    v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 2), m2));
    v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 4), m4));
    v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 8), m8));
    return _mm256_xor_si256(v, _mm256_srli_epi32(v, 16));
}

/* Stores the lanes of x and y interleaved, x0 y0 x1 y1 ... x7 y7, at b. */
SS__INLINE SS__AVX2 void ss__v_store_xy(uint32_t *b, __m256i x, __m256i y)
{
    __m256i lo = _mm256_unpacklo_epi32(x, y), hi = _mm256_unpackhi_epi32(x, y);
    _mm256_storeu_si256((__m256i *)(void *)b, _mm256_permute2x128_si256(lo, hi, 0x20));
    _mm256_storeu_si256((__m256i *)(void *)(b + 8), _mm256_permute2x128_si256(lo, hi, 0x31));
}

SS__INLINE SS__AVX2 __m256i ss__v_index(uint32_t i0)
{
    return _mm256_add_epi32(_mm256_set1_epi32((int)i0), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}

SS__AVX2 static void ss__sobol_block_avx2(uint32_t i0, uint32_t h0, uint32_t h1, uint32_t h2,
                                          int shuffled, uint32_t *b)
{
    const __m256i H0 = _mm256_set1_epi32((int)h0), M0 = _mm256_set1_epi32((int)((h0 >> 16) | 1u));
    const __m256i H1 = _mm256_set1_epi32((int)h1), M1 = _mm256_set1_epi32((int)((h1 >> 16) | 1u));
    const __m256i H2 = _mm256_set1_epi32((int)h2), M2 = _mm256_set1_epi32((int)((h2 >> 16) | 1u));
    __m256i iv = ss__v_index(i0);
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; j += 8u) {
        __m256i i = iv;
        if (shuffled) i = ss__v_rev(ss__v_owen_rev(ss__v_rev(i), H2, M2));
        ss__v_store_xy(b + 2u * j, ss__v_rev(ss__v_owen_rev(i, H0, M0)),
                       ss__v_rev(ss__v_owen_rev(ss__v_sobol_d1r(i), H1, M1)));
        iv = _mm256_add_epi32(iv, _mm256_set1_epi32(8));
    }
}
#endif

/* simd = 0 forces the portable loop (the tests compare the two). */
static int ss__gen_sobol_any(uint32_t seed, uint32_t n, void *xy, int shuffled, int simd)
{
    uint32_t h0 = ss__owen_seed(ss__key(seed, 0)), h1 = ss__owen_seed(ss__key(seed, 1));
    uint32_t h2 = ss__owen_seed(ss__key(seed, 2)), i0, b[2u * SS__QMC_BLOCK];
    int avx2 = simd && ss__qmc_avx2();
    for (i0 = 0; i0 < n; i0 += SS__QMC_BLOCK) {
        uint32_t m = n - i0 < SS__QMC_BLOCK ? n - i0 : SS__QMC_BLOCK;
#if SS__QMC_AVX2
        if (avx2)
            ss__sobol_block_avx2(i0, h0, h1, h2, shuffled, b);
        else
#endif
            ss__sobol_block(i0, h0, h1, h2, shuffled, b);
        memcpy((unsigned char *)xy + 8u * (size_t)i0, b, 8u * (size_t)m);
    }
    (void)avx2;
    return (int)n;
}

static int ss__gen_sobol(uint32_t seed, uint32_t n, void *xy)
{
    return ss__gen_sobol_any(seed, n, xy, 0, 1);
}

static int ss__gen_sobol_shuffled(uint32_t seed, uint32_t n, void *xy)
{
    return ss__gen_sobol_any(seed, n, xy, 1, 1);
}

static int ss__at_sobol(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    return ss_sobol_at(seed, i, out);
}

SS__INLINE int ss__qmc_check(uint32_t n, const void *xy)
{
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > 0x7fffffffu || !ss__fits(n, 4)) return SS_ERR_TOO_LARGE;
    return SS_OK;
}

SSDEF int ss_sobol_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    int r = ss__qmc_check(n, xy);
    return r < 0 ? r : ss__gen_sobol(seed, n, xy);
}

SSDEF int ss_sobol_shuffled_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    int r = ss__qmc_check(n, xy);
    return r < 0 ? r : ss__gen_sobol_shuffled(seed, n, xy);
}

#define SS__GEN_SOBOL ss__gen_sobol
#define SS__AT_SOBOL ss__at_sobol

/* ---- Halton ---------------------------------------------------------------------------- */

#define SS__H3_7 2187u      /* 3^7 */
#define SS__H3_8 6561u      /* 3^8 */
#define SS__H3_15 14348907u /* 3^15 */

/* The 6 permutations of {0,1,2}, three entries each. */
static const unsigned char ss__perm3[18] = {0, 1, 2, 0, 2, 1, 1, 0, 2, 1, 2, 0, 2, 0, 1, 2, 1, 0};

/* Permutation choice of the node (digit k < 7, prefix p = i mod 3^k). */
SS__INLINE uint32_t ss__halton_node(uint32_t key, uint32_t k, uint32_t p)
{
    return ss__scale(ss__rand(key, p * 8u + k), 6u);
}

/* The 8 permutation choices of digits 7..14 in the leading cell p7 = i mod 3^7, packed in
   3-bit fields (field j for digit 7 + j): base-6 digits of a hash, most significant first. */
SS__INLINE uint32_t ss__halton_low_sels(uint32_t key, uint32_t p7)
{
    uint32_t w = ss__rand(key, p7), s = 0, j;
    for (j = 0; j < 8u; ++j) {
        uint64_t t = (uint64_t)w * 6u;
        s |= (uint32_t)(t >> 32) << (3u * j);
        w = (uint32_t)t;
    }
    return s;
}

/* The point in cell D of 3^15 from the tail draw r: in [ceil(D 2^24/3^15) 256,
   ceil((D+1) 2^32/3^15)), both bounds exact integer divisions. */
SS__INLINE uint32_t ss__halton_place(uint32_t D, uint32_t r)
{
    uint32_t lo = (uint32_t)((((uint64_t)D << 24) + (SS__H3_15 - 1u)) / SS__H3_15) << 8;
    uint64_t hi = (((uint64_t)(D + 1u) << 32) + (SS__H3_15 - 1u)) / SS__H3_15;
    return lo + (uint32_t)(((uint64_t)r * (hi - lo)) >> 32);
}

SSDEF int ss_halton_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    uint32_t kn = ss__key(seed, 4), sels, t = i, p = 0, w = 1, D = 0, k;
    if (!out) return SS_ERR_NULL;
    sels = ss__halton_low_sels(ss__key(seed, 5), i % SS__H3_7);
    for (k = 0; k < 15u; ++k) {
        uint32_t d = t % 3u, s;
        t /= 3u;
        s = k < 7u ? ss__halton_node(kn, k, p) : (sels >> (3u * (k - 7u))) & 7u;
        D = D * 3u + ss__perm3[3u * s + d];
        p += d * w;
        w *= 3u;
    }
    out[0] = ss__reverse(ss__owen_rev(i, ss__owen_seed(ss__key(seed, 3))));
    out[1] = ss__halton_place(D, ss__rand(ss__key(seed, 6), i));
    return SS_OK;
}

static int ss__at_halton(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    return ss_halton_at(seed, i, out);
}

/* Batch: C[p] is D for the index q 3^7 + p of the current block q (digits 7..14 of the index
   are q's low 8 base-3 digits, the same for the whole block); going to the next block
   changes the digits that the base-3 increment of q changes, so C is updated in place. */
static int ss__gen_halton(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t *C, *S, hx, kt, i, p, k, dq[8];
    if (n <= 256u) {
        for (i = 0; i < n; ++i) {
            uint32_t o[2];
            ss_halton_at(seed, i, o);
            ss__st(xy, 2u * (size_t)i, o[0]);
            ss__st(xy, 2u * (size_t)i + 1u, o[1]);
        }
        return (int)n;
    }
    C = (uint32_t *)ss__alloc(2u * SS__H3_7 * sizeof(uint32_t));
    if (!C) return SS_ERR_NOMEM;
    S = C + SS__H3_7;
    {
        /* leading 7 digits: the node permutations of the 3^0 + ... + 3^6 = 1093 nodes */
        unsigned char node[1093];
        uint32_t kn = ss__key(seed, 4), kw = ss__key(seed, 5), base = 0, cnt = 1;
        for (k = 0; k < 7u; ++k) {
            for (p = 0; p < cnt; ++p) node[base + p] = (unsigned char)ss__halton_node(kn, k, p);
            base += cnt;
            cnt *= 3u;
        }
        for (p = 0; p < SS__H3_7; ++p) {
            uint32_t t = p, q = 0, w = 1, D = 0, j;
            base = 0;
            for (k = 0; k < 7u; ++k) {
                uint32_t d = t % 3u;
                t /= 3u;
                D = D * 3u + ss__perm3[3u * node[base + q] + d];
                q += d * w;
                base += w;
                w *= 3u;
            }
            S[p] = ss__halton_low_sels(kw, p);
            for (j = 0; j < 8u; ++j) D = D * 3u + ss__perm3[3u * ((S[p] >> (3u * j)) & 7u)];
            C[p] = D;
        }
    }
    for (k = 0; k < 8u; ++k) dq[k] = 0;
    hx = ss__owen_seed(ss__key(seed, 3));
    kt = ss__key(seed, 6);
    for (i = 0, p = 0; i < n; ++i) {
        if (p == SS__H3_7) {
            uint32_t j = 0, wj = SS__H3_8 / 3u; /* digit 7 + j has weight 3^(7 - j) */
            p = 0;
            for (;;) {
                uint32_t od = dq[j], nd = od == 2u ? 0u : od + 1u, c;
                dq[j] = nd;
                for (c = 0; c < SS__H3_7; ++c) {
                    const unsigned char *pm = ss__perm3 + 3u * ((S[c] >> (3u * j)) & 7u);
                    C[c] = C[c] + wj * pm[nd] - wj * pm[od];
                }
                if (nd != 0u || ++j == 8u) break;
                wj /= 3u;
            }
        }
        ss__st(xy, 2u * (size_t)i, ss__reverse(ss__owen_rev(i, hx)));
        ss__st(xy, 2u * (size_t)i + 1u, ss__halton_place(C[p], ss__rand(kt, i)));
        ++p;
    }
    ss__free(C);
    return (int)n;
}

SSDEF int ss_halton_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    int r = ss__qmc_check(n, xy);
    return r < 0 ? r : ss__gen_halton(seed, n, xy);
}

#define SS__GEN_HALTON ss__gen_halton
#define SS__AT_HALTON ss__at_halton

/* ---- Hammersley ------------------------------------------------------------------------ */

SSDEF int ss_hammersley_at(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || i >= n) return SS_ERR_TOO_LARGE;
    out[0] = ss__cell_point(i, n, ss__rand(ss__key(seed, 7), i));
    out[1] = ss__qmc_rev(ss__owen_rev(i, ss__owen_seed(ss__key(seed, 8))));
    return SS_OK;
}

static int ss__at_hammersley(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    return ss_hammersley_at(seed, n, i, out);
}

/* Block of the hash draws of x (in the x slots) and the y coordinates of points i0 .. i0 + 63. */
static void ss__hamm_block(uint32_t i0, uint32_t kx, uint32_t hy, uint32_t *b)
{
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; ++j) {
        b[2u * j] = ss__rand(kx, i0 + j);
        b[2u * j + 1u] = ss__qmc_rev(ss__owen_rev(i0 + j, hy));
    }
}

/* The column bounds are stepped as quotient and remainder: for a grid G (2^24 or 2^32),
   i G + n - 1 = L n + R with 0 <= R < n gives L = ceil(i G / n); adding d points adds
   d G = A n + B, so L += A + [R + B >= n] and R = (R + B) mod n. All R, B < n < 2^31. */
#if SS__QMC_AVX2
/* 8 lanes, lane k at point i = i0 + 8t + k. st: L, R of the lo grid (G = 2^(32-sh)), then
   H, R' of the 2^32 grid (H = ceil(i 2^32 / n)), 8 words each, carried from block to block.
   c = {n, A8, B8, A8', B8', A1', B1', sh}: 8 G = A8 n + B8, 2^35 = A8' n + B8',
   2^32 = A1' n + B1'. Needs n >= 2 (a width below 2^32). */
SS__AVX2 SS__INLINE __m256i ss__v_ge(__m256i a, __m256i b) /* a >= b, unsigned */
{
    return _mm256_cmpeq_epi32(_mm256_max_epu32(a, b), a);
}

SS__AVX2 static void ss__hamm_block_avx2(uint32_t i0, uint32_t kx, uint32_t hy, uint32_t *st,
                                         const uint32_t *c, uint32_t *b)
{
    const __m256i K = _mm256_set1_epi32((int)kx), KM = _mm256_set1_epi32((int)((kx >> 1) | 1u));
    const __m256i H = _mm256_set1_epi32((int)hy), HM = _mm256_set1_epi32((int)((hy >> 16) | 1u));
    const __m256i C1 = _mm256_set1_epi32((int)0x7feb352du);
    const __m256i C2 = _mm256_set1_epi32((int)0x846ca68bu);
    const __m256i N = _mm256_set1_epi32((int)c[0]), A8 = _mm256_set1_epi32((int)c[1]);
    const __m256i B8 = _mm256_set1_epi32((int)c[2]), A8x = _mm256_set1_epi32((int)c[3]);
    const __m256i B8x = _mm256_set1_epi32((int)c[4]), A1x = _mm256_set1_epi32((int)c[5]);
    const __m256i B1x = _mm256_set1_epi32((int)c[6]), HIMASK = _mm256_set1_epi64x(-((int64_t)1 << 32));
    const __m128i SH = _mm_cvtsi32_si128((int)c[7]);
    __m256i L = _mm256_loadu_si256((const __m256i *)(const void *)st);
    __m256i R = _mm256_loadu_si256((const __m256i *)(const void *)(st + 8));
    __m256i Hx = _mm256_loadu_si256((const __m256i *)(const void *)(st + 16));
    __m256i Rx = _mm256_loadu_si256((const __m256i *)(const void *)(st + 24));
    __m256i iv = ss__v_index(i0);
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; j += 8u) {
        __m256i r, x, lo, w, ge, pe, po;
        r = _mm256_mullo_epi32(_mm256_xor_si256(iv, K), KM); /* ss__rand = lowbias32 of */
        r = _mm256_xor_si256(r, _mm256_srli_epi32(r, 16));
        r = _mm256_mullo_epi32(r, C1);
        r = _mm256_xor_si256(r, _mm256_srli_epi32(r, 15));
        r = _mm256_mullo_epi32(r, C2);
        r = _mm256_xor_si256(r, _mm256_srli_epi32(r, 16));
        /* hi = H(i+1) = H + A1' + [R' + B1' >= n] (mod 2^32), lo = L << sh, w = hi - lo */
        ge = ss__v_ge(_mm256_add_epi32(Rx, B1x), N);
        lo = _mm256_sll_epi32(L, SH);
        w = _mm256_sub_epi32(_mm256_sub_epi32(_mm256_add_epi32(Hx, A1x), ge), lo);
        /* x = lo + ((r * w) >> 32): the high words of the even and odd lane products */
        pe = _mm256_srli_epi64(_mm256_mul_epu32(r, w), 32);
        po = _mm256_and_si256(_mm256_mul_epu32(_mm256_srli_epi64(r, 32), _mm256_srli_epi64(w, 32)),
                              HIMASK);
        x = _mm256_add_epi32(lo, _mm256_or_si256(pe, po));
        ss__v_store_xy(b + 2u * j, x, ss__v_rev(ss__v_owen_rev(iv, H, HM)));
        /* every lane 8 points on */
        R = _mm256_add_epi32(R, B8);
        ge = ss__v_ge(R, N);
        R = _mm256_sub_epi32(R, _mm256_and_si256(ge, N));
        L = _mm256_sub_epi32(_mm256_add_epi32(L, A8), ge);
        Rx = _mm256_add_epi32(Rx, B8x);
        ge = ss__v_ge(Rx, N);
        Rx = _mm256_sub_epi32(Rx, _mm256_and_si256(ge, N));
        Hx = _mm256_sub_epi32(_mm256_add_epi32(Hx, A8x), ge);
        iv = _mm256_add_epi32(iv, _mm256_set1_epi32(8));
    }
    _mm256_storeu_si256((__m256i *)(void *)st, L);
    _mm256_storeu_si256((__m256i *)(void *)(st + 8), R);
    _mm256_storeu_si256((__m256i *)(void *)(st + 16), Hx);
    _mm256_storeu_si256((__m256i *)(void *)(st + 24), Rx);
}
#endif

/* Batch: the same bits as ss__cell_point, the bounds stepped (simd = 0: portable loop only). */
static int ss__gen_hammersley_any(uint32_t seed, uint32_t n, void *xy, int simd)
{
    uint32_t kx = ss__key(seed, 7), hy = ss__owen_seed(ss__key(seed, 8)), i0, j;
    uint32_t b[2u * SS__QMC_BLOCK];
    unsigned sh = n <= (1u << 24) ? 8u : 0u;
    uint64_t G = (uint64_t)1 << (32u - sh), E = (uint64_t)1 << 32, lo = 0, h = 0, ln;
    uint32_t A = (uint32_t)(G / n), B = (uint32_t)(G % n), rem = n - 1u;
    uint64_t Ax = E / n; /* 2^32 when n = 1 */
    uint32_t Bx = (uint32_t)(E % n), remx = n - 1u;
#if SS__QMC_AVX2
    if (simd && n >= SS__QMC_BLOCK && ss__qmc_avx2()) {
        uint32_t st[32], c[8];
        for (j = 0; j < 8u; ++j) {
            uint64_t X = j * G + (n - 1u), Y = j * E + (n - 1u);
            st[j] = (uint32_t)(X / n);
            st[8u + j] = (uint32_t)(X % n);
            st[16u + j] = (uint32_t)(Y / n);
            st[24u + j] = (uint32_t)(Y % n);
        }
        c[0] = n;
        c[1] = (uint32_t)((8u * G) / n);
        c[2] = (uint32_t)((8u * G) % n);
        c[3] = (uint32_t)((8u * E) / n);
        c[4] = (uint32_t)((8u * E) % n);
        c[5] = (uint32_t)Ax;
        c[6] = Bx;
        c[7] = sh;
        for (i0 = 0; i0 < n; i0 += SS__QMC_BLOCK) {
            uint32_t m = n - i0 < SS__QMC_BLOCK ? n - i0 : SS__QMC_BLOCK;
            ss__hamm_block_avx2(i0, kx, hy, st, c, b);
            memcpy((unsigned char *)xy + 8u * (size_t)i0, b, 8u * (size_t)m);
        }
        return (int)n;
    }
#endif
    /* lo = L(i) << sh with L(0) = 0, R(0) = n - 1; h = H(i) with the same start */
    for (i0 = 0; i0 < n; i0 += SS__QMC_BLOCK) {
        uint32_t m = n - i0 < SS__QMC_BLOCK ? n - i0 : SS__QMC_BLOCK;
        ss__hamm_block(i0, kx, hy, b);
        for (j = 0; j < m; ++j) {
            uint32_t cy;
            rem += B;
            cy = rem >= n;
            rem -= n & (0u - cy);
            ln = (lo >> sh) + A + cy; /* L(i+1) */
            remx += Bx;
            cy = remx >= n;
            remx -= n & (0u - cy);
            h += Ax + cy; /* H(i+1), the exact upper bound of column i */
            b[2u * j] = (uint32_t)lo + (uint32_t)(((uint64_t)b[2u * j] * (h - lo)) >> 32);
            lo = ln << sh;
        }
        memcpy((unsigned char *)xy + 8u * (size_t)i0, b, 8u * (size_t)m);
    }
    (void)simd;
    return (int)n;
}

static int ss__gen_hammersley(uint32_t seed, uint32_t n, void *xy)
{
    return ss__gen_hammersley_any(seed, n, xy, 1);
}

SSDEF int ss_hammersley_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    int r = ss__qmc_check(n, xy);
    return r < 0 ? r : ss__gen_hammersley(seed, n, xy);
}

#define SS__GEN_HAMMERSLEY ss__gen_hammersley
#define SS__AT_HAMMERSLEY ss__at_hammersley
