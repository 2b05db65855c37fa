/* ---------------------------------------------------------------------------------------------
   stratified family: implementation

   Four samplers that split the square into strata and put one point in each. All arithmetic
   on the way to the output bits is integer (64-bit products, an integer square root), so the
   bits are the same on every platform, compiler and -O level. A point of cell c of m equal
   cells (m not a power of two, or any m) is placed uniformly among the u32 values that lie in
   the exact cell [c/m, (c+1)/m) and, for m <= 2^24, whose float rounding does too (the lower
   bound is the core's ss__cell_lo, on the 2^-24 grid; see the core's ss__cell_point). So every
   stratum below holds exactly for the u32 output (floor(u * m / 2^32) == c) and for the
   double output (u / 2^32 exactly); ss__cell_of(u, m) of the core gives c too. The float
   output (24 bits) holds a stratification when the point was placed in cells of count
   <= 2^24: jittered and N-rooks on every axis of at most 2^24 cells; multi-jittered and CMJ
   for n <= 2^24 (for larger n they place points in 2^-32-grid sub-cells, so a float rounding
   may leave even a coarse cell). Every coordinate is in [0,1) in every output type.
   Speed: the batch loops work in blocks of SS__ST_B = 256 points with fixed-count inner
   loops that compilers vectorise (up to 10 KiB of stack); power-of-two cell counts take the
   top bits directly (same bits).

   JITTERED (stratified) sampling. Cook, R. L., Porter, T., Carpenter, L., "Distributed ray
   tracing", Computer Graphics (SIGGRAPH '84) 18(3), 137-145, 1984; Cook, R. L., "Stochastic
   sampling in computer graphics", ACM Transactions on Graphics 5(1), 51-72, 1986.
     Guarantee: for the nx x ny grid (nx columns of width 1/nx across x, ny rows of height
     1/ny across y) exactly one point in each cell, uniform within it. Point i is in cell
     (i % nx, i / nx) (row-major, x fastest). ss_generate(SS_JITTERED, seed, n) uses
     ss_jittered_grid(n): the most square nx * ny = n with nx >= ny; a prime n gives n x 1
     (then it is only 1D-stratified in x: n columns, one row). Random access: ss_jittered_at,
     O(1) (through ss_generate's table, O(sqrt n) for the factorisation). Cost: O(n), two
     hash draws and two products per point; the cell bounds of a chunk of SS__ST_B columns
     are stepped once (no division per point) and serve every row; no memory.

   N-ROOKS / Latin hypercube. McKay, M. D., Beckman, R. J., Conover, W. J., "A comparison of
   three methods for selecting values of input variables in the analysis of output from a
   computer code", Technometrics 21(2), 239-245, 1979; Shirley, P., "Discrepancy as a quality
   measure for sample distributions", Proc. Eurographics '91, 183-194, 1991.
     Guarantee: exactly one point in each of the n columns of width 1/n and in each of the n
     rows of height 1/n, any n. Point i sits in column px(i) and row py(i), px and py two
     independent pseudo-random permutations of [0, n) (Kensler's hash permutation with
     cycle walking, below), so the order of the points carries no structure. Random access:
     ss_nrooks_at, O(1) expected. Cost: O(n), two permutations (each fewer than 2 hash
     rounds on average: cycle walking on the next power of two) and two draws per point,
     no memory.

   MULTI-JITTERED. Chiu, K., Shirley, P., Wang, C., "Multi-jittered sampling", in Graphics
   Gems IV (P. S. Heckbert, ed.), Academic Press, 370-374, 1994.
     Guarantee, for the nx x ny grid (N = nx * ny points): jittered (exactly one point per
     cell, cell order row-major as above) and N-rooks (exactly one point per 1/N column and
     per 1/N row) at once. Construction as in the paper: the canonical arrangement (cell
     (cx, cy) gets sub-column cx * ny + cy and sub-row cy * nx + cx) followed by uniform
     random shuffles (Fisher-Yates, inside-out, on hash draws) of the sub-columns within each
     column and of the sub-rows within each row, then a uniform jitter inside the sub-cell.
     ss_generate(SS_MULTIJITTERED, seed, n) uses ss_jittered_grid(n). Batch only, no random
     access. Cost: O(N) time, three passes over the output (one row-wise, one column-wise
     strided, one sequential), all shuffles done in place in the output, no scratch memory.

   CORRELATED MULTI-JITTERED (CMJ). Kensler, A., "Correlated Multi-Jittered Sampling", Pixar
   Technical Memo 13-01, Pixar Animation Studios, March 2013 (Listing 6, any n, aspect 1).
     m = floor(sqrt(n)) columns, n2 = ceil(n / m) bands, M = m * n2 >= n sub-columns. Point
     i: s = P0(i), a permutation of [0, n); column c = P1(s % m), sub-column d = P2(s / m)
     (P1 on [0,m), P2 on [0,n2), the same for every point: the "correlated" shuffle);
     x uniform in sub-column c * n2 + d of M, y uniform in row s of n.
     Guarantees, for every n:
       - exactly one point in each of the n rows of height 1/n;
       - at most one point in each of the M columns of width 1/M;
       - band k = rows [k*m, min((k+1)*m, n)) of the n rows (height m/n, the last one
         shorter) holds m points, one in each 1/m column (the last band: n - m*(n2-1)
         points in distinct 1/m columns); so every cell of this m x n2 grid holds at most
         one point, and each 1/m column holds n2 or n2 - 1 points.
     When m divides n (n = m * n2: squares m*m, and m(m+1), m(m+2), e.g. 8 = 2 x 4,
     12 = 3 x 4), M = n and the bands are the 1/n2 rows: multi-jittered, i.e. one point per
     cell of the m x n2 grid (m columns of width 1/m, n2 rows of height 1/n2) and one per 1/n
     column and 1/n row. Other n (primes, 1000 = 31 x 33 - 23, ...) get only the list above.
     Random access: ss_cmj_at, O(1) expected; the batch gives exactly the same points.
     Cost: O(n); per point one permutation on [0, n) (P0), two draws, two cell placements;
     the batch takes P1 and P2 from tables in scratch memory of 4 (m + n2) bytes (about
     8 sqrt(n)) from STRATSAMP_MALLOC, and computes them per point (same bits, slower) if
     that fails, so it never returns SS_ERR_NOMEM. Kensler's float formulas are replaced by
     the integer cells above, his randfloat by ss__rand, his seed products by stream keys.

   Draw streams ss__key(seed, base + d), base = 0x10 jittered, 0x20 N-rooks, 0x30
   multi-jittered, 0x40 CMJ (so samplers never share draws): every sampler: d = 0 x jitter,
   d = 1 y jitter. N-rooks: d = 2 x column permutation, d = 3 y row permutation.
   Multi-jittered: d = 2 sub-column shuffles, d = 3 sub-row shuffles (draw index = cell
   index). CMJ: d = 2 the point permutation P0, d = 3 column permutation P1, d = 4
   sub-column permutation P2 (jitter draws indexed by s).
   ------------------------------------------------------------------------------------------- */

/* (the core defines SS__MAX_N before the families; this keeps the fragment self-contained) */
#ifndef SS__MAX_N
#define SS__MAX_N 0x7fffffffu
#endif

/* The draw streams of each sampler start at its own dimension number, so that two samplers
   given the same seed (or independent random sampling, which uses dims 0 and 1) do not share
   jitter draws: a jittered x would otherwise be a scaled copy of the random x. */
#define SS__DIM_JIT 0x10u
#define SS__DIM_NROOKS 0x20u
#define SS__DIM_MJ 0x30u
#define SS__DIM_CMJ 0x40u

/* Block loops: the hot loops run over local arrays of SS__ST_B entries and a fixed count, which
   compilers vectorise at -O2; a partial block computes a few values that are not copied out. */
#define SS__ST_B 256u

/* floor(sqrt(n)), digit by digit. */
SS__INLINE uint32_t ss__isqrt(uint32_t n)
{
    uint32_t r = 0, b = 1u << 30;
    while (b > n) b >>= 2;
    while (b) {
        if (n >= r + b) {
            n -= r + b;
            r = (r >> 1) + b;
        } else {
            r >>= 1;
        }
        b >>= 2;
    }
    return r;
}

/* The most square n = nx * ny, nx >= ny (n >= 1). */
SS__INLINE void ss__grid(uint32_t n, uint32_t *nx, uint32_t *ny)
{
    uint32_t d = ss__isqrt(n);
    while (n % d) --d;
    *ny = d;
    *nx = n / d;
}

/* Cells: the core's ss__cell_point (lower bound on the 2^-24 grid, exact upper bound; see
   there) is the reference, with two 64-bit divisions. ss__fcell_* give the same bits with one
   64-bit product per bound: the quotient floor(c * 2^32 / m) is estimated with
   rcp = floor((2^64 - 1) / m), at most 1 low (c * rcp >= c * 2^64 / m - c, c < 2^32), and
   corrected by the remainder; the next bound follows from 2^32 = a * m + b. */
typedef struct ss__fcell {
    uint64_t rcp, a, round;
    uint32_t m, b;
    unsigned k; /* m = 2^k, or 99 when m is not a power of two */
} ss__fcell;

SS__INLINE void ss__fcell_init(ss__fcell *f, uint32_t m)
{
    f->k = 99u;
    if ((m & (m - 1u)) == 0) {
        f->k = 0;
        while ((1u << f->k) < m) ++f->k;
    }
    f->m = m;
    f->rcp = (~(uint64_t)0) / m;
    f->a = ((uint64_t)1 << 32) / m;
    f->b = (uint32_t)(((uint64_t)1 << 32) % m);
    f->round = m <= (1u << 24) ? 255u : 0u;
}

/* q = floor(c * 2^32 / m), *rem = the remainder; c < m. */
SS__INLINE uint64_t ss__fcell_div(const ss__fcell *f, uint32_t c, uint64_t *rem)
{
    uint64_t q = ((uint64_t)c * f->rcp) >> 32;
    uint64_t r = ((uint64_t)c << 32) - q * f->m;
    uint64_t g = (uint64_t)(r >= f->m);
    *rem = r - (f->m & (0u - g));
    return q + g;
}

/* From (q, r) of cell c to (q, r) of cell c + 1. */
SS__INLINE void ss__fcell_step(const ss__fcell *f, uint64_t *q, uint64_t *r)
{
    uint64_t r2 = *r + f->b, g = (uint64_t)(r2 >= f->m);
    *q += f->a + g;
    *r = r2 - (f->m & (0u - g));
}

/* The bounds from (q, r) = floor and remainder of c * 2^32 / m. */
SS__INLINE uint64_t ss__fcell_lo(const ss__fcell *f, uint64_t q, uint64_t r)
{
    return (q + (r != 0) + f->round) & ~f->round;
}

SS__INLINE uint64_t ss__fcell_hi(uint64_t q, uint64_t r)
{
    return q + (r != 0);
}

/* ss__cell_point(c, m, rnd), c < m. */
SS__INLINE uint32_t ss__fcell_point(const ss__fcell *f, uint32_t c, uint32_t rnd)
{
    uint64_t r, q = ss__fcell_div(f, c, &r), lo = ss__fcell_lo(f, q, r), hi;
    ss__fcell_step(f, &q, &r);
    hi = ss__fcell_hi(q, r);
    return (uint32_t)lo + (uint32_t)(((uint64_t)rnd * (hi - lo)) >> 32);
}

/* o[2j + odd] = ss__fcell_point(f, c[j], r[j]) for j < cnt; for m = 2^k the same bits are
   the cell's top k bits and the draw's top 32 - k. */
SS__INLINE void ss__fcell_block(const ss__fcell *f, const uint32_t *c, const uint32_t *r,
                                uint32_t cnt, uint32_t *o, unsigned odd)
{
    uint32_t j;
    if (f->k < 32u) {
        unsigned k = f->k, up = 32u - f->k;
        for (j = 0; j < SS__ST_B; ++j)
            o[2u * j + odd] = (uint32_t)((uint64_t)c[j] << up) + (r[j] >> k);
    } else {
        ss__fcell g = *f; /* a local copy: o may alias *f as far as the compiler knows */
        for (j = 0; j < cnt; ++j) o[2u * j + odd] = ss__fcell_point(&g, c[j], r[j]);
    }
}

/* Kensler's permutation of [0, l) (Correlated Multi-Jittered Sampling, 2013, section 3):
   a hash made of steps that are each invertible on the w-bit integers (xor with a constant,
   multiply by an odd constant, xor with a right shift of the masked value), so a bijection
   of [0, 2^bits(l-1)); cycle walking (repeat while the value is >= l) restricts it to a
   bijection of [0, l); a final rotation by p mod l. Expected walks < 2. */
typedef struct ss__perm {
    uint32_t l, w, p, add;
} ss__perm;

SS__INLINE void ss__perm_init(ss__perm *q, uint32_t l, uint32_t p)
{
    uint32_t w = l - 1u;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    q->l = l;
    q->w = w;
    q->p = p;
    q->add = p % l;
}

/* One round of the hash, a bijection of [0, w]. */
SS__INLINE uint32_t ss__perm_round(uint32_t i, uint32_t w, uint32_t p)
{
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
    return i;
}

SS__INLINE uint32_t ss__permute(const ss__perm *q, uint32_t i)
{
    do i = ss__perm_round(i, q->w, q->p);
    while (i >= q->l);
    i += q->add;
    return i >= q->l ? i - q->l : i;
}

/* v[j] = ss__permute(q, i0 + j) for j < SS__ST_B: the first round for the whole block in a
   fixed-count loop, then the walks of the few that need one. Indices at or past l (a partial
   block) are replaced by 0 (an index outside [0, l) could walk a cycle that never enters
   [0, l)); their values are not used. */
SS__INLINE void ss__permute_block(const ss__perm *q, uint32_t i0, uint32_t *v)
{
    /* the fields in locals: v may alias *q as far as the compiler knows */
    uint32_t j, walk = 0, l = q->l, w = q->w, p = q->p, add = q->add;
    for (j = 0; j < SS__ST_B; ++j) {
        uint32_t i = i0 + j < l ? i0 + j : 0u;
        v[j] = ss__perm_round(i, w, p);
        walk |= (uint32_t)(v[j] >= l);
    }
    if (walk)
        for (j = 0; j < SS__ST_B; ++j)
            while (v[j] >= l) v[j] = ss__perm_round(v[j], w, p);
    for (j = 0; j < SS__ST_B; ++j) {
        uint32_t t = v[j] + add;
        v[j] = t >= l ? t - l : t;
    }
}

/* Arguments of a grid sampler: SS_OK or the error. The batch also needs 2 nx ny words to be
   addressable (on a 32-bit machine, less than SS__MAX_N points); random access does not. */
SS__INLINE int ss__grid_args(uint32_t nx, uint32_t ny)
{
    if (nx == 0 || ny == 0) return SS_ERR_COUNT;
    if ((uint64_t)nx * ny > SS__MAX_N) return SS_ERR_TOO_LARGE;
    return SS_OK;
}

SS__INLINE int ss__grid_check(uint32_t nx, uint32_t ny)
{
    int e = ss__grid_args(nx, ny);
    if (e == SS_OK && !ss__fits(nx * ny, 4)) e = SS_ERR_TOO_LARGE;
    return e;
}

SSDEF int ss_jittered_grid(uint32_t n, uint32_t *nx, uint32_t *ny)
{
    if (!nx || !ny) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N) return SS_ERR_TOO_LARGE;
    ss__grid(n, nx, ny);
    return SS_OK;
}

/* ----- jittered ----- */

/* (r * w) >> 32 for a width w <= 2^32 given as its low 32 bits and full = ~0 when w == 2^32
   (one cell: the point is r itself). */
SS__INLINE uint32_t ss__mulw(uint32_t r, uint32_t w, uint32_t full)
{
    return (uint32_t)(((uint64_t)r * w) >> 32) + (r & full);
}

/* Grids narrower than a block (nx < SS__ST_B): blocks of SS__ST_B consecutive points; the
   bounds of all nx columns in a table, each lane's row bounds stepped as the rows go by. */
static int ss__jit_fill_narrow(uint32_t seed, uint32_t nx, uint32_t ny, void *xy)
{
    uint32_t kx = ss__key(seed, SS__DIM_JIT + 0u), ky = ss__key(seed, SS__DIM_JIT + 1u);
    uint32_t n = nx * ny, i0, j, cx = 0;
    uint32_t fullx = nx == 1u ? ~0u : 0u, fully = ny == 1u ? ~0u : 0u;
    uint32_t tlo[SS__ST_B], tw[SS__ST_B], xlo[SS__ST_B], xw[SS__ST_B], ylo[SS__ST_B];
    uint32_t yw[SS__ST_B], rx[SS__ST_B], ry[SS__ST_B], o[2u * SS__ST_B], y0, w0;
    unsigned char *buf = (unsigned char *)xy;
    uint64_t q = 0, r = 0, l;
    ss__fcell fx, fy;
    ss__fcell_init(&fx, nx);
    ss__fcell_init(&fy, ny);
    for (j = 0; j < nx; ++j) {
        l = ss__fcell_lo(&fx, q, r);
        ss__fcell_step(&fx, &q, &r);
        tlo[j] = (uint32_t)l;
        tw[j] = (uint32_t)(ss__fcell_hi(q, r) - l);
    }
    q = r = 0;
    l = ss__fcell_lo(&fy, q, r);
    ss__fcell_step(&fy, &q, &r);
    y0 = (uint32_t)l;
    w0 = (uint32_t)(ss__fcell_hi(q, r) - l);
    for (i0 = 0; i0 < n; i0 += SS__ST_B) {
        uint32_t cnt = n - i0 < SS__ST_B ? n - i0 : SS__ST_B;
        for (j = 0; j < cnt; ++j) {
            xlo[j] = tlo[cx];
            xw[j] = tw[cx];
            ylo[j] = y0;
            yw[j] = w0;
            if (++cx == nx && i0 + j + 1u < n) { /* next row */
                cx = 0;
                l = ss__fcell_lo(&fy, q, r);
                ss__fcell_step(&fy, &q, &r);
                y0 = (uint32_t)l;
                w0 = (uint32_t)(ss__fcell_hi(q, r) - l);
            }
        }
        for (; j < SS__ST_B; ++j) xlo[j] = xw[j] = ylo[j] = yw[j] = 0;
        for (j = 0; j < SS__ST_B; ++j) {
            rx[j] = ss__rand(kx, i0 + j);
            ry[j] = ss__rand(ky, i0 + j);
        }
        for (j = 0; j < SS__ST_B; ++j) {
            o[2u * j] = xlo[j] + ss__mulw(rx[j], xw[j], fullx);
            o[2u * j + 1u] = ylo[j] + ss__mulw(ry[j], yw[j], fully);
        }
        memcpy(buf + 8u * (size_t)i0, o, 8u * (size_t)cnt);
    }
    return (int)n;
}

/* Column-chunk major: the bounds of SS__ST_B columns are stepped once (as ss__fcell_step, so
   the bits are ss__cell_point's) and serve every row; each row of the chunk is one block
   (a partial chunk wastes less than one block per row: at most as much work again). */
static int ss__jit_fill(uint32_t seed, uint32_t nx, uint32_t ny, void *xy)
{
    uint32_t kx = ss__key(seed, SS__DIM_JIT + 0u), ky = ss__key(seed, SS__DIM_JIT + 1u);
    uint32_t c0, cy, j;
    uint32_t fullx = nx == 1u ? ~0u : 0u, fully = ny == 1u ? ~0u : 0u;
    uint32_t lo[SS__ST_B], w[SS__ST_B], rx[SS__ST_B], ry[SS__ST_B], o[2u * SS__ST_B];
    unsigned char *buf = (unsigned char *)xy;
    ss__fcell fx, fy;
    if (nx < SS__ST_B) return ss__jit_fill_narrow(seed, nx, ny, xy);
    ss__fcell_init(&fx, nx);
    ss__fcell_init(&fy, ny);
    for (c0 = 0; c0 < nx; c0 += SS__ST_B) {
        uint32_t cnt = nx - c0 < SS__ST_B ? nx - c0 : SS__ST_B;
        uint64_t q, r, yq = 0, yr = 0;
        q = ss__fcell_div(&fx, c0, &r);
        for (j = 0; j < cnt; ++j) {
            uint64_t l = ss__fcell_lo(&fx, q, r);
            ss__fcell_step(&fx, &q, &r);
            lo[j] = (uint32_t)l;
            w[j] = (uint32_t)(ss__fcell_hi(q, r) - l);
        }
        for (; j < SS__ST_B; ++j) lo[j] = w[j] = 0;
        for (cy = 0; cy < ny; ++cy) {
            uint64_t yl = ss__fcell_lo(&fy, yq, yr);
            uint32_t ylo = (uint32_t)yl, yw, p0 = cy * nx + c0;
            ss__fcell_step(&fy, &yq, &yr);
            yw = (uint32_t)(ss__fcell_hi(yq, yr) - yl);
            for (j = 0; j < SS__ST_B; ++j) {
                rx[j] = ss__rand(kx, p0 + j);
                ry[j] = ss__rand(ky, p0 + j);
            }
            /* a power-of-two count 2^k: the width is 2^(32-k), the product a shift */
            if (fx.k < 32u)
                for (j = 0; j < SS__ST_B; ++j) o[2u * j] = lo[j] + (rx[j] >> fx.k);
            else
                for (j = 0; j < SS__ST_B; ++j) o[2u * j] = lo[j] + ss__mulw(rx[j], w[j], fullx);
            if (fy.k < 32u)
                for (j = 0; j < SS__ST_B; ++j) o[2u * j + 1u] = ylo + (ry[j] >> fy.k);
            else
                for (j = 0; j < SS__ST_B; ++j) o[2u * j + 1u] = ylo + ss__mulw(ry[j], yw, fully);
            memcpy(buf + 8u * (size_t)p0, o, 8u * (size_t)cnt);
        }
    }
    return (int)(nx * ny);
}

SS__INLINE void ss__jit_point(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t i,
                              uint32_t out[2])
{
    uint32_t cy = i / nx, cx = i - cy * nx;
    out[0] = ss__cell_point(cx, nx, ss__rand(ss__key(seed, SS__DIM_JIT + 0u), i));
    out[1] = ss__cell_point(cy, ny, ss__rand(ss__key(seed, SS__DIM_JIT + 1u), i));
}

static int ss__gen_jittered(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t nx, ny;
    ss__grid(n, &nx, &ny);
    return ss__jit_fill(seed, nx, ny, xy);
}

static int ss__at_jittered(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    uint32_t nx, ny;
    ss__grid(n, &nx, &ny);
    ss__jit_point(seed, nx, ny, i, out);
    return SS_OK;
}

SSDEF int ss_jittered_u32(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t *xy)
{
    int e;
    if (!xy) return SS_ERR_NULL;
    if ((e = ss__grid_check(nx, ny)) != SS_OK) return e;
    return ss__jit_fill(seed, nx, ny, xy);
}

SSDEF int ss_jittered_at(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t i, uint32_t out[2])
{
    int e;
    if (!out) return SS_ERR_NULL;
    if ((e = ss__grid_args(nx, ny)) != SS_OK) return e;
    if (i >= nx * ny) return SS_ERR_TOO_LARGE;
    ss__jit_point(seed, nx, ny, i, out);
    return SS_OK;
}

#define SS__GEN_JITTERED ss__gen_jittered
#define SS__AT_JITTERED ss__at_jittered

/* ----- N-rooks ----- */

typedef struct ss__nrooks {
    ss__perm px, py;
    ss__fcell f;
    uint32_t kx, ky;
} ss__nrooks;

SS__INLINE void ss__nrooks_init(ss__nrooks *g, uint32_t seed, uint32_t n)
{
    ss__perm_init(&g->px, n, ss__key(seed, SS__DIM_NROOKS + 2u));
    ss__perm_init(&g->py, n, ss__key(seed, SS__DIM_NROOKS + 3u));
    ss__fcell_init(&g->f, n);
    g->kx = ss__key(seed, SS__DIM_NROOKS + 0u);
    g->ky = ss__key(seed, SS__DIM_NROOKS + 1u);
}

SS__INLINE void ss__nrooks_point(const ss__nrooks *g, uint32_t i, uint32_t out[2])
{
    out[0] = ss__fcell_point(&g->f, ss__permute(&g->px, i), ss__rand(g->kx, i));
    out[1] = ss__fcell_point(&g->f, ss__permute(&g->py, i), ss__rand(g->ky, i));
}

/* Batch in blocks: both permutations through ss__permute_block, the draws and the cells in
   fixed-count loops (the same bits as ss__nrooks_point). */
static int ss__gen_nrooks(uint32_t seed, uint32_t n, void *xy)
{
    ss__nrooks g;
    uint32_t i0, j, cx[SS__ST_B], cy[SS__ST_B], rx[SS__ST_B], ry[SS__ST_B], o[2u * SS__ST_B];
    unsigned char *buf = (unsigned char *)xy;
    ss__nrooks_init(&g, seed, n);
    for (i0 = 0; i0 < n; i0 += SS__ST_B) {
        uint32_t cnt = n - i0 < SS__ST_B ? n - i0 : SS__ST_B;
        ss__permute_block(&g.px, i0, cx);
        ss__permute_block(&g.py, i0, cy);
        for (j = 0; j < SS__ST_B; ++j) {
            rx[j] = ss__rand(g.kx, i0 + j);
            ry[j] = ss__rand(g.ky, i0 + j);
        }
        ss__fcell_block(&g.f, cx, rx, cnt, o, 0);
        ss__fcell_block(&g.f, cy, ry, cnt, o, 1);
        memcpy(buf + 8u * (size_t)i0, o, 8u * (size_t)cnt);
    }
    return (int)n;
}

static int ss__at_nrooks(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    ss__nrooks g;
    ss__nrooks_init(&g, seed, n);
    ss__nrooks_point(&g, i, out);
    return SS_OK;
}

SSDEF int ss_nrooks_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || !ss__fits(n, 4)) return SS_ERR_TOO_LARGE;
    return ss__gen_nrooks(seed, n, xy);
}

SSDEF int ss_nrooks_at(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || i >= n) return SS_ERR_TOO_LARGE;
    return ss__at_nrooks(seed, n, i, out);
}

#define SS__GEN_NROOKS ss__gen_nrooks
#define SS__AT_NROOKS ss__at_nrooks

/* ----- multi-jittered ----- */

static int ss__mj_fill(uint32_t seed, uint32_t nx, uint32_t ny, void *xy)
{
    uint32_t n = nx * ny, kx = ss__key(seed, SS__DIM_MJ + 0u), ky = ss__key(seed, SS__DIM_MJ + 1u);
    uint32_t ks = ss__key(seed, SS__DIM_MJ + 2u), kr = ss__key(seed, SS__DIM_MJ + 3u);
    uint32_t cx, cy, p, k;
    ss__fcell f;
    ss__fcell_init(&f, n);
    /* Rows: sub-rows cy * nx + cx, shuffled within the row (inside-out Fisher-Yates: the
       word at j gets its canonical value, then swaps with a uniform earlier slot k <= j),
       then placed in their 1/n rows. */
    for (cy = 0, p = 0; cy < ny; ++cy, p += nx) {
        for (cx = 0; cx < nx; ++cx) {
            k = ss__scale(ss__rand(kr, p + cx), cx + 1u);
            if (k != cx)
                ss__st(xy, 2u * (size_t)(p + cx) + 1u, ss__ld(xy, 2u * (size_t)(p + k) + 1u));
            ss__st(xy, 2u * (size_t)(p + k) + 1u, p + cx);
        }
        for (cx = 0; cx < nx; ++cx) {
            size_t w = 2u * (size_t)(p + cx) + 1u;
            ss__st(xy, w, ss__fcell_point(&f, ss__ld(xy, w), ss__rand(ky, p + cx)));
        }
    }
    /* Columns: sub-columns cx * ny + cy, shuffled within the column the same way (stride
       nx points: the ny cache lines of one column are reused by the next). */
    for (cx = 0; cx < nx; ++cx) {
        uint32_t base = cx * ny;
        for (cy = 0, p = cx; cy < ny; ++cy, p += nx) {
            k = ss__scale(ss__rand(ks, p), cy + 1u);
            if (k != cy) ss__st(xy, 2u * (size_t)p, ss__ld(xy, 2u * ((size_t)k * nx + cx)));
            ss__st(xy, 2u * ((size_t)k * nx + cx), base + cy);
        }
    }
    for (p = 0; p < n; ++p) {
        size_t w = 2u * (size_t)p;
        ss__st(xy, w, ss__fcell_point(&f, ss__ld(xy, w), ss__rand(kx, p)));
    }
    return (int)n;
}

static int ss__gen_mj(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t nx, ny;
    ss__grid(n, &nx, &ny);
    return ss__mj_fill(seed, nx, ny, xy);
}

SSDEF int ss_mj_u32(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t *xy)
{
    int e;
    if (!xy) return SS_ERR_NULL;
    if ((e = ss__grid_check(nx, ny)) != SS_OK) return e;
    return ss__mj_fill(seed, nx, ny, xy);
}

#define SS__GEN_MULTIJITTERED ss__gen_mj

/* ----- correlated multi-jittered ----- */

typedef struct ss__cmj {
    ss__perm ps, pc, pd;
    ss__fcell fx, fy;
    uint32_t inv; /* s / m == (s * inv) >> ish for every s < 2^31 */
    uint32_t m, n2, kx, ky;
    unsigned ish;
} ss__cmj;

SS__INLINE void ss__cmj_init(ss__cmj *g, uint32_t seed, uint32_t n)
{
    uint32_t m = ss__isqrt(n), n2 = (n + m - 1u) / m;
    unsigned l = 0;
    while (((uint64_t)1 << l) < m) ++l;
    /* inv = ceil(2^(31+l) / m) with 2^l >= m: the error inv * m - 2^(31+l) < m <= 2^l
       keeps floor(s * inv / 2^(31+l)) == floor(s / m) for s < 2^31 (Granlund-Montgomery);
       inv < 2^(31+l) / 2^(l-1) = 2^32 (m > 2^(l-1)), or 2^31 for m = 2^l: a 32-bit factor */
    g->ish = 31u + l;
    g->inv = (uint32_t)(((((uint64_t)1) << g->ish) + m - 1u) / m);
    g->m = m;
    g->n2 = n2;
    ss__perm_init(&g->ps, n, ss__key(seed, SS__DIM_CMJ + 2u));
    ss__perm_init(&g->pc, m, ss__key(seed, SS__DIM_CMJ + 3u));
    ss__perm_init(&g->pd, n2, ss__key(seed, SS__DIM_CMJ + 4u));
    ss__fcell_init(&g->fx, m * n2);
    ss__fcell_init(&g->fy, n);
    g->kx = ss__key(seed, SS__DIM_CMJ + 0u);
    g->ky = ss__key(seed, SS__DIM_CMJ + 1u);
}

SS__INLINE void ss__cmj_point(const ss__cmj *g, uint32_t i, uint32_t out[2])
{
    uint32_t s = ss__permute(&g->ps, i);
    uint32_t b = (uint32_t)(((uint64_t)s * g->inv) >> g->ish), a = s - b * g->m;
    uint32_t c = ss__permute(&g->pc, a), d = ss__permute(&g->pd, b);
    out[0] = ss__fcell_point(&g->fx, c * g->n2 + d, ss__rand(g->kx, s));
    out[1] = ss__fcell_point(&g->fy, s, ss__rand(g->ky, s));
}

/* Batch, in blocks: P0 per point; P1 and P2 from tables of m and n2 entries (scratch of
   4 (m + n2) bytes, about 8 sqrt(n); without it they are computed per point, same bits);
   the draws in fixed-count loops that compilers vectorise. */
static int ss__gen_cmj(uint32_t seed, uint32_t n, void *xy)
{
    ss__cmj g;
    uint32_t i0, j, *tab, s[SS__ST_B], c[SS__ST_B], rx[SS__ST_B], ry[SS__ST_B], o[2u * SS__ST_B];
    unsigned char *buf = (unsigned char *)xy;
    ss__cmj_init(&g, seed, n);
    tab = (uint32_t *)ss__alloc(sizeof(uint32_t) * ((size_t)g.m + g.n2));
    if (tab) {
        for (j = 0; j < g.m; ++j) tab[j] = ss__permute(&g.pc, j) * g.n2;
        for (j = 0; j < g.n2; ++j) tab[g.m + j] = ss__permute(&g.pd, j);
    }
    for (i0 = 0; i0 < n; i0 += SS__ST_B) {
        uint32_t cnt = n - i0 < SS__ST_B ? n - i0 : SS__ST_B;
        ss__permute_block(&g.ps, i0, s);
        if (tab) {
            const uint32_t *td = tab + g.m;
            for (j = 0; j < SS__ST_B; ++j) {
                uint32_t b = (uint32_t)(((uint64_t)s[j] * g.inv) >> g.ish);
                c[j] = tab[s[j] - b * g.m] + td[b];
            }
        } else {
            for (j = 0; j < SS__ST_B; ++j) {
                uint32_t b = (uint32_t)(((uint64_t)s[j] * g.inv) >> g.ish);
                c[j] = ss__permute(&g.pc, s[j] - b * g.m) * g.n2 + ss__permute(&g.pd, b);
            }
        }
        for (j = 0; j < SS__ST_B; ++j) {
            rx[j] = ss__rand(g.kx, s[j]);
            ry[j] = ss__rand(g.ky, s[j]);
        }
        ss__fcell_block(&g.fx, c, rx, cnt, o, 0);
        ss__fcell_block(&g.fy, s, ry, cnt, o, 1);
        memcpy(buf + 8u * (size_t)i0, o, 8u * (size_t)cnt);
    }
    ss__free(tab);
    return (int)n;
}

static int ss__at_cmj(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    ss__cmj g;
    ss__cmj_init(&g, seed, n);
    ss__cmj_point(&g, i, out);
    return SS_OK;
}

SSDEF int ss_cmj_u32(uint32_t seed, uint32_t n, uint32_t *xy)
{
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || !ss__fits(n, 4)) return SS_ERR_TOO_LARGE;
    return ss__gen_cmj(seed, n, xy);
}

SSDEF int ss_cmj_at(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || i >= n) return SS_ERR_TOO_LARGE;
    return ss__at_cmj(seed, n, i, out);
}

#define SS__GEN_CMJ ss__gen_cmj
#define SS__AT_CMJ ss__at_cmj
