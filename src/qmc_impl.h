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
   two bit reversals and the transform, in the batch and in random access alike.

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
   ten hashes.

   HAMMERSLEY
     J. M. Hammersley, "Monte Carlo methods for solving multivariable problems", Annals of the
     New York Academy of Sciences 86(3):844-874, 1960.
   The set of n points: x_i = ss__cell_point(i, n, ss__rand(ss__key(S, 7), i)) (jittered inside
   the i-th of n columns, column bounds on the 2^-24 grid for n <= 2^24, else on the 2^-32
   grid), y_i = ss__owen(ss__reverse(i), ss__key(S, 8)).
   Guarantee: one point per 1/n column (u32 always, float for n <= 2^24); for n = 2^k a
   (0,k,2)-net (u32 for any k, float for k <= 24): x's top k bits are i and y's top bits are an
   Owen-scrambled bit reversal of i, which is the scrambled classic net. It is a set: the
   points depend on n, there is no prefix property across n.
   Cost: O(1) per point (two hashes, one bit reversal, an incremental column bound), random
   access in O(1).
   ------------------------------------------------------------------------------------------- */

/* ---- Sobol ---------------------------------------------------------------------------- */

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

/* Point of unscrambled index i, with the pre-hashed scramble seeds h0, h1. */
SS__INLINE void ss__sobol_pt(uint32_t i, uint32_t h0, uint32_t h1, uint32_t *x, uint32_t *y)
{
    *x = ss__reverse(ss__owen_rev(i, h0));
    *y = ss__reverse(ss__owen_rev(ss__sobol_d1r(i), h1));
}

SSDEF int ss_sobol_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    ss__sobol_pt(i, ss__owen_seed(ss__key(seed, 0)), ss__owen_seed(ss__key(seed, 1)), &out[0],
                 &out[1]);
    return SS_OK;
}

SSDEF int ss_sobol_shuffled_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    return ss_sobol_at(seed, ss__owen(i, ss__key(seed, 2)), out);
}

static int ss__gen_sobol(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t h0 = ss__owen_seed(ss__key(seed, 0)), h1 = ss__owen_seed(ss__key(seed, 1)), i;
    for (i = 0; i < n; ++i) {
        uint32_t x, y;
        ss__sobol_pt(i, h0, h1, &x, &y);
        ss__st(xy, 2u * (size_t)i, x);
        ss__st(xy, 2u * (size_t)i + 1u, y);
    }
    return (int)n;
}

static int ss__gen_sobol_shuffled(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t h0 = ss__owen_seed(ss__key(seed, 0)), h1 = ss__owen_seed(ss__key(seed, 1));
    uint32_t h2 = ss__owen_seed(ss__key(seed, 2)), i;
    for (i = 0; i < n; ++i) {
        uint32_t x, y, j = ss__reverse(ss__owen_rev(ss__reverse(i), h2));
        ss__sobol_pt(j, h0, h1, &x, &y);
        ss__st(xy, 2u * (size_t)i, x);
        ss__st(xy, 2u * (size_t)i + 1u, y);
    }
    return (int)n;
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
    if (i >= n) return SS_ERR_TOO_LARGE;
    out[0] = ss__cell_point(i, n, ss__rand(ss__key(seed, 7), i));
    out[1] = ss__reverse(ss__owen_rev(i, ss__owen_seed(ss__key(seed, 8))));
    return SS_OK;
}

static int ss__at_hammersley(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    return ss_hammersley_at(seed, n, i, out);
}

/* Batch: the column bounds ceil(i G / n) (G = 2^24 scaled by 256, or G = 2^32 for n > 2^24)
   stepped as quotient and remainder, giving exactly ss__cell_lo's values. */
static int ss__gen_hammersley(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t kx = ss__key(seed, 7), hy = ss__owen_seed(ss__key(seed, 8)), i;
    unsigned sh = n <= (1u << 24) ? 8u : 0u;
    uint64_t G = (uint64_t)1 << (32u - sh);
    uint64_t A = G / n, B = G % n, q = 0, rem = 0, lo = 0;
    for (i = 0; i < n; ++i) {
        uint64_t hi;
        q += A;
        rem += B;
        if (rem >= n) {
            rem -= n;
            ++q;
        }
        hi = (q + (rem != 0)) << sh;
        ss__st(xy, 2u * (size_t)i,
               (uint32_t)lo + (uint32_t)(((uint64_t)ss__rand(kx, i) * (hi - lo)) >> 32));
        ss__st(xy, 2u * (size_t)i + 1u, ss__reverse(ss__owen_rev(i, hy)));
        lo = hi;
    }
    return (int)n;
}

SSDEF int ss_hammersley_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    int r = ss__qmc_check(n, xy);
    return r < 0 ? r : ss__gen_hammersley(seed, n, xy);
}

#define SS__GEN_HAMMERSLEY ss__gen_hammersley
#define SS__AT_HAMMERSLEY ss__at_hammersley
