/* ---------------------------------------------------------------------------------------------
   bluenoise family: Poisson disk by dart throwing, Bridson, dart-throw stratified (dartstrat)

   PAPERS
   - R. L. Cook, "Stochastic sampling in computer graphics", ACM Transactions on Graphics 5(1),
     51-72, 1986 (dart throwing, the Poisson disk baseline).
   - M. S. Ebeida, A. A. Davidson, A. Patney, P. M. Knupp, S. A. Mitchell, J. D. Owens,
     "Efficient maximal Poisson-disk sampling", ACM TOG 30(4), 2011 (throwing darts only at
     uncovered grid cells, then at their quarters: the phases used below).
   - R. Bridson, "Fast Poisson Disk Sampling in Arbitrary Dimensions", ACM SIGGRAPH 2007
     sketches (background grid of cell r/sqrt(2), active list, k candidates in the annulus
     [r, 2r] around a random active point).
   - A. Lagae, P. Dutre, "A Comparison of Methods for Generating Poisson Disk Distributions",
     Computer Graphics Forum 27(1), 114-129, 2008 (the relative radius rho).
   - The dart-throw stratified sampler is chapter 4 of the Sungkyunkwan University thesis
     "Efficient and Effective Stratification-Based Technique for Stochastic Sampling" (Ko):
     a lattice of sampling areas chosen by dart throwing under an exclusion distance, one
     sample jittered in the central part of each area (its equation 1, p = c + U(-h, h)^2).

   GEOMETRY. Everything is 32-bit fixed point: a radius r becomes the integer D = ceil(r 2^32),
   squared distances are exact 64-bit integers, a pair is "too close" when dx^2 + dy^2 < D^2.
   No float or double is used on the way to any output bit. Distances are plain Euclidean in
   [0,1)^2 (no wrap-around). The u32 and double outputs keep every bound below exactly; a float
   output rounds each coordinate down to 24 bits, so a float pair can be closer by < 2^-23.5.

   POISSON DISK BY DART THROWING (ss_poisson_u32, SS_POISSON). Darts land uniformly in the part
   of the domain that is not yet covered (within D of a point), never at a covered cell: a
   background grid of cells no wider than D/sqrt(2) (so one point covers its cell), a list of
   free cells chosen uniformly with swap-remove (a cell leaves the list when a point lands or
   one point covers its four corners), then Ebeida-style phases that split the cells left into
   quarters, drop the covered ones and throw again, down to single lattice points.
   Guarantees: no pair closer than D; MAXIMAL: every point of the 2^-32 lattice of [0,1)^2 is
   closer than D to the set (tested with random probes: none lands). Expected O(N) time; memory
   12 bytes per grid cell, about 2.9 cells per point at the target radius.

   BRIDSON (ss_bridson_u32, SS_BRIDSON with k = 12). Bridson's method (active list, candidates
   around an active point, the same grid with at most one point a cell, O(N)) with the
   candidates of M. Roberts, "An improved version of Bridson's algorithm (N) for Poisson disc
   sampling", Extreme Learning blog, 2019: an active point drawn uniformly from the list is
   processed once, its k candidates at distance d (1 + 2^-10) + 1 (just beyond the radius) at
   k equally spaced angles (floor(j 1024 / k) / 1024 turn) from a random start, in order; each
   candidate no point is closer than d to is added and made active, then the point leaves the
   list (swap-remove). The angles come from a table of sin(2 pi i / 1024) 2^30 (integers),
   so the offsets are exact integers on every platform; exactness of the radius does not
   depend on them (every candidate is tested against the set in squared integers).
   Guarantees: no pair closer than D; near-maximal: the fraction of the domain still
   uncovered (random probes that would land) measured at n = 20000, 6 seeds (1e6 probes):
   k = 4: 0.28% (worst 0.30%), k = 5: 0.091% (0.11%), k = 8: 0.033% (0.041%), k = 10: 0.011%
   (0.013%), k = 12: 0.0075% (0.010%), k = 16: 0.0027% (0.0037%), k = 30: 0.0004% (0.0007%),
   k = 100: under 0.0001% (Bridson's annulus before, k = 30: 0.12%); least rho 0.80 (k = 4),
   0.85 (k = 12), 0.88 (k = 30).
   At n = 2^20 (radius 0.000767, one seed, 4e5 probes): k = 8: 0.026%, k = 12: 0.0055%,
   k = 16: 0.001%, k = 30: 0.001%; the test allows 0.05% at k = 12 and k = 30. Candidates on the
   circle pack far denser than Bridson's annulus: rho 0.85 (k = 12) against 0.73 before, and
   a = 0.836 below against 0.6155; k = 12 (30 degree steps, the 60 degree hexagonal angles
   among them) is denser than its neighbours k = 10 and 14. Cost: exactly k candidate tests
   per point; 8 bytes per grid cell (about 2.4 cells per point) and 8 per point.

   TARGET COUNT (ss_generate, at most n points). A maximal set of radius d has on average
   a/d^2 + b/d points in [0,1)^2 and a spread of about s sqrt(count), measured at
   d = 0.08 .. 0.0025 (40 or 8 seeds each): dart throwing a = 0.6962 (the torus density of
   maximal sets, 0.6965), b = 0.950, s = 0.30; Bridson k = 12 a = 0.8363, b = 0.844, s = 0.22
   (measured spread 0.14 .. 0.20; d = 0.08 .. 0.0025, 40, 12 or 6 seeds).
   The start radius solves a/d^2 + b/d = m with m = n - 2 s sqrt(n) - 1, in integers:
   D = ceil(2^33 A / (isqrt(B^2 + 4 A m 2^12) - B)) with A = a 2^12, B = b 2^12
   (ss_poisson_radius, ss_bridson_radius give it). If the set still has more than n points the
   radius grows by D/512 + 1 and the set is made again (2 standard deviations: about 1 call in
   40 makes the set twice; the count then drops by about 0.4% a step); at the
   largest radius, just below 1/2 (only n <= 4 gets there), the first n points are kept.
   Typical counts (seed 1): n = 1024: 1010 (dart throwing), 1008 (Bridson); n = 100000: 99774,
   99796; n = 2^20: Bridson 1048426; least over 8 seeds at n = 1000: 973 and 981 (Bridson's
   first radius overshot n = 5000 in none of 200 seeds).
   Limits: radius in [2^-14, 0.5), n <= 2^27.

   DARTSTRAT (ss_dartstrat_u32, SS_DARTSTRAT). Parameters: exclusion2 = E (squared exclusion,
   in lattice steps) and jitter = J (the sample's extent, J/256 of the area's width per axis;
   the thesis's h = (J/256) step/2). An L x L lattice of areas (cells of width 1/L, step 1/L);
   areas are chosen by dart throwing in a uniformly random order over the areas still free
   (never at a flagged one), a chosen area flagging every area closer than sqrt(E) steps. The
   dart order is a random priority per site, and the throw is resolved locally (a site is
   chosen when no lower-priority neighbour is), which is the same random sequential process in
   expected O(1) work per site. Exactly n points for every n in 1..2^26: L is the least lattice
   whose maximal set has on average at least n + 2 sqrt(n) + 2 areas (measured sizes for every
   E in 1..64, spread below 0.31 sqrt(count)); if a set still falls short (never seen), L grows
   by 1 + L/128 and the set is made again; of the chosen areas the first n darts are kept (a
   random sequential subset). One sample per kept area, uniform in its central J/256 per axis.
   GUARANTEED MINIMUM DISTANCE (exact; ss_dartstrat_bound): with wmin = floor(2^32/L) and
   amin = floor(wmin (256 - J)/512), two areas at lattice offset v have samples at least g(|vx|)
   and g(|vy|) apart per axis, g(0) = 0, g(m) = (m - 1) wmin + 2 amin + 1, so
       d^2 >= min over vx^2 + vy^2 >= E of g(vx)^2 + g(vy)^2   (units 2^-64),
   about (1/L) min_v sqrt(sum_k max(|v_k| - J/256, 0)^2) in real terms (better than the
   E step - 2 sqrt(2) h of a disk argument, since the jitter box is square). Defaults E = 4,
   J = 128 (the thesis's sampling patch of 2 x 2 strata, sample in the central quarter of
   the area): bound 1.5 / L with L ~ sqrt(n / 0.187), rho >= 0.59. Measured at n = 1024,
   8 seeds (low = mean periodogram power over integer 0 < |f| < sqrt(n)/2, over jittered's):
        E  J    low/jittered  min rho  bound rho |  E  J    low/jittered  min rho  bound rho
        2  64   0.59          0.59     0.57      |  4  64   0.40          0.69     0.69
        2  128  0.66          0.42     0.38      |  4  128  0.44          0.59     0.59
        4  192  0.49          0.50     0.49      |  4  256  0.57          0.41     0.39
        9  128  0.43          0.63     0.63      |  21 128  0.35          0.68     0.66
   (Poisson disk: 0.32, Bridson k = 30 before: 0.33; Bridson now, k = 12: 0.31.) A larger E
   makes the areas a finer lattice (closer to continuous dart throwing: lower low-frequency
   power, larger rho) at a cost in time and memory of 1/c2 lattice sites per point (2.7 for
   E = 2, 5.4 for E = 4, 13 for E = 9, 35 for E = 21); a larger J trades minimum distance for
   less lattice regularity. E = 4, J = 128 meets low <= 0.6 and rho >= 0.4 with margin at the
   least cost among the settings that do (E = 2 is faster but at the limit: measured again
   at n = 1024, 8 seeds, E = 2 gives low/jittered 0.569 (J = 16), 0.573 (32), 0.590 (64),
   0.655 (128) against 0.393 .. 0.435 for E = 4, J = 16 .. 128; E = 2 runs at about 17x
   jittered at n = 2^20, E = 4 at about 33x). Cost: O(n) expected; 1 byte per lattice site
   (5.4 sites per point at the defaults), held in the output buffer itself when its 8n bytes suffice
   (the defaults from n of about 1000: it is written only after the sites are resolved),
   4 bytes per point, and a ring of the priorities of the 32 or more lattice rows ahead of
   the raster cursor (4 bytes a site; each priority is hashed once in the ring, a site
   beyond it is hashed where needed, with the same value).
   Random streams (dims of the seed): Poisson dim 0 (in order: cell, x, y per dart); Bridson
   dim 1 (in order); dartstrat dim 0 = site priorities, 1 = x jitter, 2 = y jitter, each
   indexed by the site's position in the padded lattice.

   SPEED (one core, -O2, thread CPU time, best of 3, on a shared 2-core machine under load
   whose speed flips by up to 1.45x): dartstrat 73-84 ns per point at n = 2^20 (32-35x the
   library's jittered, 2.2-2.4 ns; 80-109 ns, 35-37x before the priority ring); Bridson k = 12
   (ss_generate at n = 2^20, radius 0.000894, 1048345 points) 270-350 ns per point, 2.0-2.4
   us before (k = 30 annulus); the npm package fast-2d-poisson-disk-sampling (tries = 30) at
   the same radius 3.2-5.1 us per point: 11-16x (at the old radius 0.000767: Bridson k = 12
   290-330 ns, npm 3.2-3.4 us); dart throwing about 5 us per point.

   UNIFORMITY. Dart throwing picks a grid cell uniformly and then a point uniformly in it; the
   cells' widths are floor or ceil of 2^32 / g, so the density of darts differs between cells
   by up to one part in 2^32 / g (g <= 2^15: at most 2^-17, about 2^-21 near n = 2^20).
   Likewise each dartstrat sample is uniform in its own area, the areas' widths floor or ceil
   of 2^32 / L (one part in about 2^20 at n = 2^20). Bridson's candidates are offsets from
   their active point (the first point is uniform over the 2^32 lattice). So the distribution
   over the area is uniform to about 2^-20 relative, not exactly; the float output can bring
   a pair closer than the radius (or the dartstrat bound) by less than 2^-23.5 (it rounds each
   coordinate down to 24 bits); the u32 and double outputs keep every bound exactly.

   MINIMUM DISTANCE HELPERS. ss_min_distance_u32 buckets the points into g x g cells with
   g^2 <= n/2, so some cell holds two points and the closest pair lies within 2 cells; exact,
   expected O(n) for sets that do not cluster. ss_rho = d / sqrt(2 / (sqrt(3) n)).
   ------------------------------------------------------------------------------------------- */
#include <math.h> /* sqrt, HUGE_VAL: only in the analysis helpers at the end, never in generation */

/* ---- integer helpers ---------------------------------------------------------------------- */

/* floor(sqrt(v)), bit by bit (exact on every platform). */
SS__INLINE uint64_t ss__bn_isqrt(uint64_t v)
{
    uint64_t r = 0, b = (uint64_t)1 << 62;
    while (b > v) b >>= 2;
    while (b) {
        if (v >= r + b) {
            v -= r + b;
            r = (r >> 1) + b;
        } else {
            r >>= 1;
        }
        b >>= 2;
    }
    return r;
}

/* One random stream (seed, dim) read in order; after 2^32 draws it moves to another dim. */
typedef struct ss__bn_rng {
    uint32_t seed, dim, key, i;
} ss__bn_rng;

SS__INLINE void ss__bn_rng_init(ss__bn_rng *g, uint32_t seed, uint32_t dim)
{
    g->seed = seed;
    g->dim = dim;
    g->key = ss__key(seed, dim);
    g->i = 0;
}

SS__INLINE uint32_t ss__bn_next(ss__bn_rng *g)
{
    uint32_t r = ss__rand(g->key, g->i);
    if (++g->i == 0) {
        g->dim += 0x100u;
        g->key = ss__key(g->seed, g->dim);
    }
    return r;
}

SS__INLINE uint32_t ss__bn_absdiff(uint32_t a, uint32_t b)
{
    return a > b ? a - b : b - a;
}

/* 1 when the offset with absolute components (ax, ay) is strictly shorter than sqrt(d2):
   exact, and no sum can overflow. */
SS__INLINE int ss__bn_near(uint32_t ax, uint32_t ay, uint64_t d2)
{
    uint64_t x2 = (uint64_t)ax * ax;
    if (x2 >= d2) return 0;
    return (uint64_t)ay * ay < d2 - x2;
}

/* ---- the background grid of Poisson disk and Bridson -------------------------------------- */

/* g x g cells over [0, 2^32)^2; cell c of an axis is [lo[c], lo[c+1]) with
   lo[c] = ceil(c 2^32 / g), so the cell of u is floor(u g / 2^32). g is the least for which
   two points of one cell are always closer than the radius d (2 (wmax - 1)^2 < d^2): a cell
   holds at most one point and a point covers its whole cell. Each cell stores its point's
   x, y; an empty cell of column c stores x = (c ? 0 : 2^32 - 1), a value outside column c
   (g >= 3 since d < 2^31). */
typedef struct ss__bn_grid {
    uint32_t g, stride, d, count, cap;
    uint64_t d2;
    uint64_t *lo;
    uint32_t *cell; /* 2 (g + 4)^2 words: the grid and a border of 2 empty cells */
    void *xy;
} ss__bn_grid;

#define SS__BN_DMAX 0x7fffffffu   /* radius < 1/2 */
#define SS__BN_DMIN 0x40000u      /* radius >= 2^-14 */
#define SS__BN_GMAX 32768u
#define SS__BN_EMPTY(c) ((c) ? 0u : 0xffffffffu)
/* the two words of cell (i, j), i and j from -2 to g + 1 (as uint32_t) */
#define SS__BN_CELL(gr, i, j) \
    ((gr)->cell + 2u * ((size_t)((j) + 2u) * (gr)->stride + (size_t)((i) + 2u)))

SS__INLINE uint32_t ss__bn_cell_of(uint32_t u, uint32_t g)
{
    return (uint32_t)(((uint64_t)u * g) >> 32);
}

static void ss__bn_grid_free(ss__bn_grid *gr)
{
    ss__free(gr->lo);
    ss__free(gr->cell);
    gr->lo = NULL;
    gr->cell = NULL;
}

static int ss__bn_grid_init(ss__bn_grid *gr, uint32_t d, uint32_t cap, void *xy)
{
    uint64_t d2 = (uint64_t)d * d, v = ss__bn_isqrt((d2 - 1u) / 2u), g64, c;
    uint32_t g, i, j;
    gr->lo = NULL;
    gr->cell = NULL;
    g64 = (((uint64_t)1 << 32) + v) / (v + 1u); /* ceil(2^32 / (v + 1)): wmax - 1 <= v */
    if (g64 < 3u) g64 = 3u;
    if (g64 > SS__BN_GMAX) return SS_ERR_TOO_LARGE;
    g = (uint32_t)g64;
    if ((size_t)(g + 4u) * (g + 4u) > ((size_t)-1) / (2u * sizeof(uint32_t))) return SS_ERR_TOO_LARGE;
    gr->g = g;
    gr->stride = g + 4u;
    gr->d = d;
    gr->d2 = d2;
    gr->count = 0;
    gr->cap = cap;
    gr->xy = xy;
    gr->lo = (uint64_t *)ss__alloc(sizeof(uint64_t) * ((size_t)g + 1u));
    gr->cell = (uint32_t *)ss__alloc(2u * sizeof(uint32_t) * (size_t)(g + 4u) * (g + 4u));
    if (!gr->lo || !gr->cell) {
        ss__bn_grid_free(gr);
        return SS_ERR_NOMEM;
    }
    for (c = 0; c <= g; ++c) gr->lo[c] = ((c << 32) + g - 1u) / g;
    for (j = 0; j < g + 4u; ++j) {
        uint32_t *row = gr->cell + 2u * (size_t)j * (g + 4u);
        for (i = 0; i < g + 4u; ++i) {
            row[2u * i] = SS__BN_EMPTY(i - 2u);
            row[2u * i + 1u] = 0;
        }
    }
    return SS_OK;
}

/* The 5 x 5 cell offsets nearest first (a conflict is usually found in the first few). */
static const signed char ss__bn_ring[24][2] = {
    {1, 0},   {-1, 0},  {0, 1},   {0, -1}, {1, 1},  {-1, 1},  {1, -1}, {-1, -1},
    {2, 0},   {-2, 0},  {0, 2},   {0, -2}, {2, 1},  {2, -1},  {-2, 1}, {-2, -1},
    {1, 2},   {-1, 2},  {1, -2},  {-1, -2}, {2, 2}, {-2, 2},  {2, -2}, {-2, -2}};

#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__BN_HOT static inline __attribute__((always_inline))
#else
#define SS__BN_HOT static
#endif

/* 1 when a point of the set is closer than d to (x, y) (it is then stored in *hx, *hy).
   Only the cells that meet [x - d, x + d] x [y - d, y + d] are looked at, nearest first.
   The test per cell is branch-free: both offsets clamped to d (so the squares stay below
   2^62), near when the sum of squares is below d^2. */
SS__BN_HOT int ss__bn_hit(const ss__bn_grid *gr, uint32_t x, uint32_t y, uint32_t *hx,
                      uint32_t *hy)
{
    uint32_t g = gr->g, d = gr->d, cx = ss__bn_cell_of(x, g), cy = ss__bn_cell_of(y, g);
    uint32_t x0 = ss__bn_cell_of(x >= d ? x - d + 1u : 0, g);
    uint32_t x1 = ss__bn_cell_of(x <= 0xffffffffu - d ? x + d - 1u : 0xffffffffu, g);
    uint32_t y0 = ss__bn_cell_of(y >= d ? y - d + 1u : 0, g);
    uint32_t y1 = ss__bn_cell_of(y <= 0xffffffffu - d ? y + d - 1u : 0xffffffffu, g), i, j, k;
    uint64_t d2 = gr->d2;
    const uint32_t *c = SS__BN_CELL(gr, cx, cy);
    if (c[0] != SS__BN_EMPTY(cx)) {
        *hx = c[0];
        *hy = c[1];
        return 1;
    }
    if (x0 + 2u >= cx && x1 <= cx + 2u && y0 + 2u >= cy && y1 <= cy + 2u) {
        /* all 24 cells of the 5 x 5 block (the border makes them all exist): a cell beyond
           [x0, x1] x [y0, y1] holds no point closer than d, so it cannot answer yes */
        for (k = 0; k < 24u; ++k) {
            uint32_t px, py;
            uint64_t ax, ay;
            i = cx + (uint32_t)(int)ss__bn_ring[k][0];
            c = SS__BN_CELL(gr, i, cy + (uint32_t)(int)ss__bn_ring[k][1]);
            px = c[0];
            py = c[1];
            ax = ss__bn_absdiff(x, px);
            ay = ss__bn_absdiff(y, py);
            ax = ax < d ? ax : d;
            ay = ay < d ? ay : d;
            if ((ax * ax + ay * ay < d2) & (px != SS__BN_EMPTY(i))) {
                *hx = px;
                *hy = py;
                return 1;
            }
        }
        return 0;
    }
    for (j = y0; j <= y1; ++j) {
        const uint32_t *row = SS__BN_CELL(gr, 0u, j);
        for (i = x0; i <= x1; ++i) {
            uint32_t px = row[2u * i], py = row[2u * i + 1u];
            uint64_t ax = ss__bn_absdiff(x, px), ay = ss__bn_absdiff(y, py);
            ax = ax < d ? ax : d;
            ay = ay < d ? ay : d;
            if ((ax * ax + ay * ay < d2) & (px != SS__BN_EMPTY(i))) {
                *hx = px;
                *hy = py;
                return 1;
            }
        }
    }
    return 0;
}

/* A hint to the cache (no effect on any result): the rows of cells that the candidates
   around (x, y) will look at, requested together so that their misses overlap. */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__BN_PREFETCH(p) __builtin_prefetch(p)
#else
#define SS__BN_PREFETCH(p) ((void)(p))
#endif
SS__INLINE void ss__bn_prefetch_block(const ss__bn_grid *gr, uint32_t x, uint32_t y)
{
    uint32_t g = gr->g, cx = ss__bn_cell_of(x, g), cy = ss__bn_cell_of(y, g), j;
    uint32_t i0 = cx > 3u ? cx - 3u : 0, i1 = cx + 3u < g ? cx + 3u : g - 1u;
    uint32_t j0 = cy > 3u ? cy - 3u : 0, j1 = cy + 3u < g ? cy + 3u : g - 1u;
    for (j = j0; j <= j1; ++j) {
        SS__BN_PREFETCH(SS__BN_CELL(gr, i0, j));
        SS__BN_PREFETCH(SS__BN_CELL(gr, i1, j));
    }
}

/* Adds a point known to be free. Returns 0, or 1 when the buffer is full. */
static int ss__bn_add(ss__bn_grid *gr, uint32_t x, uint32_t y)
{
    uint32_t g = gr->g, *c;
    if (gr->count == gr->cap) return 1;
    ss__st(gr->xy, 2u * (size_t)gr->count, x);
    ss__st(gr->xy, 2u * (size_t)gr->count + 1u, y);
    gr->count++;
    c = SS__BN_CELL(gr, ss__bn_cell_of(x, g), ss__bn_cell_of(y, g));
    c[0] = x;
    c[1] = y;
    return 0;
}

/* 1 when (px, py) is closer than d to all four corners of [x0,x1] x [y0,y1]: then (a disk
   being convex) to every point of the rectangle. */
static int ss__bn_covers(const ss__bn_grid *gr, uint32_t px, uint32_t py, uint32_t x0,
                         uint32_t y0, uint32_t x1, uint32_t y1)
{
    uint32_t ax = ss__bn_absdiff(x0, px), bx = ss__bn_absdiff(x1, px);
    uint32_t ay = ss__bn_absdiff(y0, py), by = ss__bn_absdiff(y1, py);
    uint64_t d2 = gr->d2;
    return ss__bn_near(ax, ay, d2) && ss__bn_near(bx, ay, d2) && ss__bn_near(ax, by, d2) &&
           ss__bn_near(bx, by, d2);
}

/* 1 when one point covers the whole rectangle (which lies inside one grid cell). */
static int ss__bn_covered(const ss__bn_grid *gr, uint32_t x0, uint32_t y0, uint32_t x1,
                          uint32_t y1)
{
    uint32_t g = gr->g, d = gr->d, cx = ss__bn_cell_of(x0, g), cy = ss__bn_cell_of(y0, g);
    uint32_t i0 = ss__bn_cell_of(x0 >= d ? x0 - d + 1u : 0, g);
    uint32_t i1 = ss__bn_cell_of(x1 <= 0xffffffffu - d ? x1 + d - 1u : 0xffffffffu, g);
    uint32_t j0 = ss__bn_cell_of(y0 >= d ? y0 - d + 1u : 0, g);
    uint32_t j1 = ss__bn_cell_of(y1 <= 0xffffffffu - d ? y1 + d - 1u : 0xffffffffu, g), i, j;
    if (SS__BN_CELL(gr, cx, cy)[0] != SS__BN_EMPTY(cx)) return 1;
    for (j = j0; j <= j1; ++j)
        for (i = i0; i <= i1; ++i) {
            const uint32_t *c = SS__BN_CELL(gr, i, j);
            if (c[0] != SS__BN_EMPTY(i) && ss__bn_covers(gr, c[0], c[1], x0, y0, x1, y1))
                return 1;
        }
    return 0;
}

/* Fixed-point radius of a double radius: ceil(radius 2^32) (exact). Returns SS_OK, SS_ERR_ARG
   (not in (0, 0.5), NaN; tested on the bits, so -ffast-math cannot drop the test) or
   SS_ERR_TOO_LARGE (below 2^-14). */
static int ss__bn_radius_check(double radius, uint32_t *d)
{
    uint64_t bits;
    double s;
    memcpy(&bits, &radius, sizeof bits);
    *d = 0;
    if ((bits >> 63) || ((bits >> 52) & 0x7ffu) == 0x7ffu || bits == 0) return SS_ERR_ARG;
    if (!(radius < 0.5)) return SS_ERR_ARG;
    s = radius * 4294967296.0; /* exact: a power of two */
    if (s < (double)SS__BN_DMIN) return SS_ERR_TOO_LARGE;
    *d = (double)(uint32_t)s < s ? (uint32_t)s + 1u : (uint32_t)s;
    return SS_OK;
}

static uint32_t ss__bn_radius_fixed(double radius)
{
    uint32_t d;
    return ss__bn_radius_check(radius, &d) == SS_OK ? d : 0;
}

/* ---- Poisson disk by dart throwing --------------------------------------------------------- */

/* Rectangles [x0,x1] x [y0,y1] (inclusive) still possibly uncovered, in phase 2. */
typedef struct ss__bn_rect {
    uint32_t x0, y0, x1, y1;
} ss__bn_rect;

#define SS__BN_PHASE1_DARTS 1u /* darts per grid cell in phase 1 */
#define SS__BN_PHASE2_DARTS 1u /* darts per remaining rectangle at each later level */

/* Random stream: dim 0 of the seed, read in order (cell choice, x, y for every dart). */
static int ss__bn_poisson(uint32_t seed, uint32_t d, uint32_t cap, int truncate, void *xy)
{
    ss__bn_grid gr;
    ss__bn_rng rng;
    uint32_t *fl = NULL, nfree, g, j;
    ss__bn_rect *rl = NULL, *nl = NULL;
    size_t nr = 0, nn, t, darts;
    int res = ss__bn_grid_init(&gr, d, cap, xy);
    if (res < 0) return res;
    g = gr.g;
    ss__bn_rng_init(&rng, seed, 0);
    fl = (uint32_t *)ss__alloc(sizeof(uint32_t) * (size_t)g * g);
    if (!fl) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    /* Phase 1: darts at uniformly chosen free cells (swap-remove when a point lands or one
       point covers the cell). Cells are packed as cy << 16 | cx (g <= 2^15). */
    nfree = 0;
    for (j = 0; j < g; ++j) {
        uint32_t i;
        for (i = 0; i < g; ++i) fl[nfree++] = (j << 16) | i;
    }
    darts = (size_t)nfree * SS__BN_PHASE1_DARTS;
    while (nfree && darts--) {
        uint32_t jj = ss__scale(ss__bn_next(&rng), nfree), c = fl[jj];
        uint32_t cx = c & 0xffffu, cy = c >> 16;
        uint64_t xl = gr.lo[cx], yl = gr.lo[cy];
        uint32_t x = (uint32_t)(xl + (((uint64_t)ss__bn_next(&rng) * (gr.lo[cx + 1u] - xl)) >> 32));
        uint32_t y = (uint32_t)(yl + (((uint64_t)ss__bn_next(&rng) * (gr.lo[cy + 1u] - yl)) >> 32));
        uint32_t hx, hy;
        if (!ss__bn_hit(&gr, x, y, &hx, &hy)) {
            if (ss__bn_add(&gr, x, y)) goto full;
            fl[jj] = fl[--nfree];
        } else if (ss__bn_covers(&gr, hx, hy, (uint32_t)xl, (uint32_t)yl,
                                 (uint32_t)(gr.lo[cx + 1u] - 1u), (uint32_t)(gr.lo[cy + 1u] - 1u))) {
            fl[jj] = fl[--nfree];
        }
    }
    /* The cells left become rectangles. */
    rl = (ss__bn_rect *)ss__alloc(sizeof(ss__bn_rect) * (nfree ? nfree : 1u));
    if (!rl) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    for (j = 0; j < nfree; ++j) {
        uint32_t cx = fl[j] & 0xffffu, cy = fl[j] >> 16;
        rl[nr].x0 = (uint32_t)gr.lo[cx];
        rl[nr].y0 = (uint32_t)gr.lo[cy];
        rl[nr].x1 = (uint32_t)(gr.lo[cx + 1u] - 1u);
        rl[nr].y1 = (uint32_t)(gr.lo[cy + 1u] - 1u);
        ++nr;
    }
    ss__free(fl);
    fl = NULL;
    /* Phase 2 (Ebeida et al. 2011 style): split every rectangle in four, keep the children no
       single point covers, throw darts at uniformly chosen children; repeat until none is
       left. A 1 x 1 rectangle is one lattice point: either covered or a dart there lands,
       so the loop ends with every lattice point of [0, 2^32)^2 within d of the set. */
    while (nr) {
        nl = (ss__bn_rect *)ss__alloc(sizeof(ss__bn_rect) * 4u * nr);
        if (!nl) {
            res = SS_ERR_NOMEM;
            goto done;
        }
        nn = 0;
        for (t = 0; t < nr; ++t) {
            ss__bn_rect r = rl[t];
            uint32_t xm = r.x0 + (r.x1 - r.x0) / 2u, ym = r.y0 + (r.y1 - r.y0) / 2u;
            uint32_t a, b, na = r.x1 > r.x0 ? 2u : 1u, nb = r.y1 > r.y0 ? 2u : 1u;
            for (b = 0; b < nb; ++b)
                for (a = 0; a < na; ++a) {
                    ss__bn_rect q;
                    q.x0 = na == 1u ? r.x0 : (a ? xm + 1u : r.x0);
                    q.x1 = na == 1u ? r.x1 : (a ? r.x1 : xm);
                    q.y0 = nb == 1u ? r.y0 : (b ? ym + 1u : r.y0);
                    q.y1 = nb == 1u ? r.y1 : (b ? r.y1 : ym);
                    if (!ss__bn_covered(&gr, q.x0, q.y0, q.x1, q.y1)) nl[nn++] = q;
                }
        }
        ss__free(rl);
        rl = nl;
        nl = NULL;
        nr = nn;
        darts = nr * SS__BN_PHASE2_DARTS;
        while (nr && darts--) {
            size_t jj = (size_t)ss__scale(ss__bn_next(&rng), (uint32_t)nr);
            ss__bn_rect r = rl[jj];
            uint32_t x = r.x0 + (uint32_t)(((uint64_t)ss__bn_next(&rng) * ((uint64_t)r.x1 - r.x0 + 1u)) >> 32);
            uint32_t y = r.y0 + (uint32_t)(((uint64_t)ss__bn_next(&rng) * ((uint64_t)r.y1 - r.y0 + 1u)) >> 32);
            uint32_t hx, hy;
            if (!ss__bn_hit(&gr, x, y, &hx, &hy)) {
                if (ss__bn_add(&gr, x, y)) goto full;
                rl[jj] = rl[--nr];
            } else if (ss__bn_covers(&gr, hx, hy, r.x0, r.y0, r.x1, r.y1)) {
                rl[jj] = rl[--nr];
            }
        }
    }
    res = (int)gr.count;
    goto done;
full:
    res = truncate ? (int)gr.count : SS_ERR_TOO_LARGE;
done:
    ss__free(fl);
    ss__free(rl);
    ss__free(nl);
    ss__bn_grid_free(&gr);
    return res;
}

/* ---- Bridson ------------------------------------------------------------------------------- */

/* sin(2 pi i / 1024) 2^30, rounded, i = 0 .. 256 (a quarter turn; the rest by symmetry). */
static const uint32_t ss__bn_sin[257] = {
    0u, 6588356u, 13176464u, 19764076u, 26350943u, 32936819u, 39521455u, 46104602u, 52686014u,
    59265442u, 65842639u, 72417357u, 78989349u, 85558366u, 92124163u, 98686491u, 105245103u,
    111799753u, 118350194u, 124896179u, 131437462u, 137973796u, 144504935u, 151030634u,
    157550647u, 164064728u, 170572633u, 177074115u, 183568930u, 190056834u, 196537583u,
    203010932u, 209476638u, 215934457u, 222384147u, 228825464u, 235258165u, 241682010u,
    248096755u, 254502159u, 260897982u, 267283981u, 273659918u, 280025552u, 286380643u,
    292724951u, 299058239u, 305380268u, 311690799u, 317989595u, 324276419u, 330551034u,
    336813204u, 343062693u, 349299266u, 355522689u, 361732726u, 367929144u, 374111709u,
    380280190u, 386434353u, 392573967u, 398698801u, 404808624u, 410903207u, 416982319u,
    423045732u, 429093217u, 435124548u, 441139496u, 447137835u, 453119340u, 459083786u,
    465030947u, 470960600u, 476872522u, 482766489u, 488642281u, 494499676u, 500338453u,
    506158392u, 511959275u, 517740883u, 523502998u, 529245404u, 534967884u, 540670223u,
    546352205u, 552013618u, 557654248u, 563273883u, 568872310u, 574449320u, 580004702u,
    585538248u, 591049748u, 596538995u, 602005783u, 607449906u, 612871159u, 618269338u,
    623644239u, 628995660u, 634323400u, 639627258u, 644907034u, 650162530u, 655393548u,
    660599890u, 665781362u, 670937767u, 676068911u, 681174602u, 686254647u, 691308855u,
    696337036u, 701339000u, 706314559u, 711263525u, 716185713u, 721080937u, 725949013u,
    730789757u, 735602987u, 740388522u, 745146182u, 749875788u, 754577161u, 759250125u,
    763894504u, 768510122u, 773096806u, 777654384u, 782182683u, 786681534u, 791150767u,
    795590213u, 799999706u, 804379079u, 808728167u, 813046808u, 817334838u, 821592095u,
    825818421u, 830013654u, 834177638u, 838310216u, 842411232u, 846480531u, 850517961u,
    854523370u, 858496606u, 862437520u, 866345964u, 870221790u, 874064853u, 877875009u,
    881652112u, 885396022u, 889106597u, 892783698u, 896427186u, 900036924u, 903612776u,
    907154608u, 910662286u, 914135678u, 917574653u, 920979082u, 924348837u, 927683790u,
    930983817u, 934248793u, 937478595u, 940673101u, 943832191u, 946955747u, 950043650u,
    953095785u, 956112036u, 959092290u, 962036435u, 964944360u, 967815955u, 970651112u,
    973449725u, 976211688u, 978936898u, 981625251u, 984276646u, 986890984u, 989468165u,
    992008094u, 994510675u, 996975812u, 999403415u, 1001793390u, 1004145648u, 1006460100u,
    1008736660u, 1010975242u, 1013175761u, 1015338134u, 1017462281u, 1019548121u, 1021595575u,
    1023604567u, 1025575020u, 1027506862u, 1029400018u, 1031254418u, 1033069992u, 1034846671u,
    1036584389u, 1038283080u, 1039942680u, 1041563127u, 1043144360u, 1044686319u, 1046188946u,
    1047652185u, 1049075980u, 1050460278u, 1051805027u, 1053110176u, 1054375676u, 1055601479u,
    1056787540u, 1057933813u, 1059040255u, 1060106826u, 1061133483u, 1062120190u, 1063066909u,
    1063973603u, 1064840240u, 1065666786u, 1066453210u, 1067199483u, 1067905576u, 1068571464u,
    1069197120u, 1069782521u, 1070327646u, 1070832474u, 1071296985u, 1071721163u, 1072104991u,
    1072448455u, 1072751542u, 1073014240u, 1073236540u, 1073418433u, 1073559913u, 1073660973u,
    1073721611u, 1073741824u};


/* The candidate offset at angle a (units of 2 pi / 1024) and length rr: round(rr cos),
   round(rr sin), from the table (exact integers: the same on every platform). */
SS__INLINE int64_t ss__bn_polar(uint32_t a, uint32_t rr)
{
    uint32_t q = (a >> 8) & 3u, i = a & 255u;
    uint64_t t = q & 1u ? ss__bn_sin[256u - i] : ss__bn_sin[i];
    int64_t m = (int64_t)(((uint64_t)rr * t + ((uint64_t)1 << 29)) >> 30);
    return q & 2u ? -m : m;
}

#define SS__BN_EPS_SHIFT 10u /* candidates at distance d (1 + 2^-10) + 1 */

/* Bridson's method with Roberts' candidates: an active point chosen uniformly at random from
   the active list is processed once: its k candidates lie on the circle of radius
   d (1 + 2^-10) + 1 around it, at the k equally spaced angles floor(j 1024 / k) / 1024 turns
   from a random start (1/1024 turn steps), tried in order; every candidate no point is
   closer than d to is added (and becomes active); then the point leaves the list.
   Random stream: dim 1 of the seed, read in order (first point x, y; then for every active
   point: the list choice, the start angle). */
static int ss__bn_bridson(uint32_t seed, uint32_t d, uint32_t kc, uint32_t cap, int truncate,
                          void *xy)
{
    ss__bn_grid gr;
    ss__bn_rng rng;
    uint32_t *act = NULL, nact = 0, x, y, amax, hx, hy, rr, step[1024], t;
    int64_t *ofs = NULL; /* 1024 (dx, dy): the offsets at every angle, made once */
    uint64_t d2;
    int res = ss__bn_grid_init(&gr, d, cap, xy);
    if (res < 0) return res;
    d2 = gr.d2;
    rr = d + (d >> SS__BN_EPS_SHIFT) + 1u; /* < 2^32: d < 2^31 */
    for (t = 0; t < kc; ++t) step[t] = (uint32_t)(((uint64_t)t << 10) / kc);
    amax = cap;
    if ((uint64_t)amax > (uint64_t)gr.g * gr.g) amax = gr.g * gr.g;
    act = (uint32_t *)ss__alloc(2u * sizeof(uint32_t) * (size_t)amax); /* x, y pairs */
    ofs = (int64_t *)ss__alloc(2048u * sizeof(int64_t));
    if (!act || !ofs) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    for (t = 0; t < 1024u; ++t) {
        ofs[2u * t] = ss__bn_polar(t + 256u, rr);
        ofs[2u * t + 1u] = ss__bn_polar(t, rr);
    }
    ss__bn_rng_init(&rng, seed, 1);
    x = ss__bn_next(&rng);
    y = ss__bn_next(&rng);
    hx = x;
    hy = y;
    if (ss__bn_add(&gr, x, y)) goto full;
    act[0] = x;
    act[1] = y;
    nact = 1;
    while (nact) {
        uint32_t ja = ss__scale(ss__bn_next(&rng), nact), a0 = ss__bn_next(&rng) >> 22;
        uint32_t px = act[2u * (size_t)ja], py = act[2u * (size_t)ja + 1u];
        --nact;
        act[2u * (size_t)ja] = act[2u * (size_t)nact];
        act[2u * (size_t)ja + 1u] = act[2u * (size_t)nact + 1u];
        ss__bn_prefetch_block(&gr, px, py);
        for (t = 0; t < kc; ++t) {
            uint32_t a = (a0 + step[t]) & 1023u;
            int64_t cx = (int64_t)px + ofs[2u * a], cy = (int64_t)py + ofs[2u * a + 1u];
            if (cx < 0 || cy < 0 || cx > (int64_t)0xffffffffu || cy > (int64_t)0xffffffffu) continue;
            /* the point that stopped the last candidate often stops this one too */
            if (ss__bn_near(ss__bn_absdiff((uint32_t)cx, hx), ss__bn_absdiff((uint32_t)cy, hy), d2))
                continue;
            if (ss__bn_hit(&gr, (uint32_t)cx, (uint32_t)cy, &hx, &hy)) continue;
            if (ss__bn_add(&gr, (uint32_t)cx, (uint32_t)cy)) goto full;
            act[2u * (size_t)nact] = (uint32_t)cx; /* nact < count <= amax */
            act[2u * (size_t)nact + 1u] = (uint32_t)cy;
            ++nact;
            hx = (uint32_t)cx; /* the next candidate's nearest rival */
            hy = (uint32_t)cy;
        }
    }
    res = (int)gr.count;
    goto done;
full:
    res = truncate ? (int)gr.count : SS_ERR_TOO_LARGE;
done:
    ss__free(act);
    ss__free(ofs);
    ss__bn_grid_free(&gr);
    return res;
}

/* ---- the radius from a target count --------------------------------------------------------- */

/* A maximal set of radius d in [0,1)^2 has on average about a / d^2 + b / d points (a from the
   torus density, b the boundary excess), fitted by measurement; the spread of the count is
   about s sqrt(n). Constants times 2^12. ss_generate aims at n - 2 s sqrt(n) - 1, and if the
   set still comes out larger than n, grows the radius by 1/512 and tries again. */
#define SS__BN_POI_A 2852u /* a = 0.6962 (the torus density 0.6965 of maximal sets) */
#define SS__BN_POI_B 3892u /* b = 0.950 */
#define SS__BN_POI_S 1229u /* s = 0.30 */
#define SS__BN_BRI_A 3425u /* a = 0.8363 (k = 12) */
#define SS__BN_BRI_B 3457u /* b = 0.844 */
#define SS__BN_BRI_S 901u  /* s = 0.22 (measured 0.14 .. 0.20) */
#define SS__BN_BRI_K 12u   /* ss_generate's candidates per active point */
#define SS__BN_NMAX (1u << 27)

static uint32_t ss__bn_target_radius(uint32_t n, uint64_t a, uint64_t b, uint64_t s)
{
    uint64_t margin = ((2u * s * ss__bn_isqrt((uint64_t)n << 8)) >> 16) + 1u, m, sq, den, dd;
    if (n == 0 || n > SS__BN_NMAX) return 0;
    if ((uint64_t)n <= margin) return SS__BN_DMAX;
    m = n - margin;
    /* 1/d = (sqrt(b^2 + 4 a m) - b) / (2 a), all times 2^12: d 2^32 = 2^33 A / (S - B) */
    sq = ss__bn_isqrt(b * b + 4u * a * (m << 12));
    if (sq <= b) return SS__BN_DMAX;
    den = sq - b;
    dd = (((uint64_t)a << 33) + den - 1u) / den;
    if (dd > SS__BN_DMAX) return SS__BN_DMAX;
    if (dd < SS__BN_DMIN) dd = SS__BN_DMIN;
    return (uint32_t)dd;
}

/* method 0: dart throwing, 1: Bridson with k = 12. At most n points: tries radii from the
   target upward; if even the largest radius (just below 1/2) gives more than n points (tiny
   n), the first n points of that set are kept. */
static int ss__bn_gen_target(int method, uint32_t seed, uint32_t n, void *xy)
{
    uint32_t d = method ? ss__bn_target_radius(n, SS__BN_BRI_A, SS__BN_BRI_B, SS__BN_BRI_S)
                        : ss__bn_target_radius(n, SS__BN_POI_A, SS__BN_POI_B, SS__BN_POI_S);
    if (!d) return SS_ERR_TOO_LARGE;
    for (;;) {
        int last = d == SS__BN_DMAX;
        int r = method ? ss__bn_bridson(seed, d, SS__BN_BRI_K, n, last, xy)
                       : ss__bn_poisson(seed, d, n, last, xy);
        if (r != SS_ERR_TOO_LARGE) return r;
        d = (uint64_t)d + d / 512u + 1u > SS__BN_DMAX ? SS__BN_DMAX : d + d / 512u + 1u;
    }
}

static int ss__gen_poisson(uint32_t seed, uint32_t n, void *xy)
{
    return ss__bn_gen_target(0, seed, n, xy);
}

static int ss__gen_bridson(uint32_t seed, uint32_t n, void *xy)
{
    return ss__bn_gen_target(1, seed, n, xy);
}

#define SS__GEN_POISSON ss__gen_poisson
#define SS__GEN_BRIDSON ss__gen_bridson

SSDEF double ss_poisson_radius(uint32_t n)
{
    return (double)ss__bn_target_radius(n, SS__BN_POI_A, SS__BN_POI_B, SS__BN_POI_S) *
           (1.0 / 4294967296.0);
}

SSDEF double ss_bridson_radius(uint32_t n)
{
    return (double)ss__bn_target_radius(n, SS__BN_BRI_A, SS__BN_BRI_B, SS__BN_BRI_S) *
           (1.0 / 4294967296.0);
}

SSDEF uint32_t ss_poisson_capacity(double radius)
{
    double b;
    if (!ss__bn_radius_fixed(radius)) return 0;
    b = 4.0 * (1.0 + radius) * (1.0 + radius) / (3.14159265358979 * radius * radius) + 2.0;
    return b >= 4294967295.0 ? 0xffffffffu : (uint32_t)b;
}

SSDEF int ss_poisson_u32(uint32_t seed, double radius, uint32_t capacity, uint32_t *xy)
{
    uint32_t d;
    int r;
    if (!xy) return SS_ERR_NULL;
    if (capacity == 0) return SS_ERR_COUNT;
    r = ss__bn_radius_check(radius, &d);
    if (r != SS_OK) return r;
    if (capacity > SS__MAX_N || !ss__fits(capacity, 4)) return SS_ERR_TOO_LARGE;
    return ss__bn_poisson(seed, d, capacity, 0, xy);
}

SSDEF int ss_bridson_u32(uint32_t seed, double radius, uint32_t k, uint32_t capacity,
                         uint32_t *xy)
{
    uint32_t d;
    int r;
    if (!xy) return SS_ERR_NULL;
    if (capacity == 0) return SS_ERR_COUNT;
    if (k < 1u || k > 1024u) return SS_ERR_ARG;
    r = ss__bn_radius_check(radius, &d);
    if (r != SS_OK) return r;
    if (capacity > SS__MAX_N || !ss__fits(capacity, 4)) return SS_ERR_TOO_LARGE;
    return ss__bn_bridson(seed, d, k, capacity, 0, xy);
}

/* ---- dart-throw stratified ------------------------------------------------------------------ */

/* Measured size of a maximal set of areas on an L x L lattice: about c2 L^2 + c1 L areas
   (6 seeds each at L = 200 and 800), for exclusion2 = 1..64, times 2^16 (c2) and 2^8 (c1).
   The spread is below 0.31 sqrt(count). */
static const uint32_t ss__ds_c2[64] = {
    65536, 23866, 12259, 12259, 9167, 5686, 5686, 5686, 4956, 4334, 3446, 3446, 3446, 2829,
    2829, 2829, 2664, 2305, 2141, 2141, 1875, 1875, 1875, 1875, 1875, 1645, 1490, 1490, 1490,
    1361, 1361, 1361, 1313, 1313, 1217, 1217, 1191, 1106, 1106, 1106, 1042, 978, 978, 978, 978,
    923, 923, 923, 923, 912, 847, 847, 804, 765, 765, 765, 765, 765, 732, 732, 732, 702, 702,
    702};
static const uint32_t ss__ds_c1[64] = {
    0, 30, 41, 41, 35, 60, 60, 60, 49, 39, 26, 26, 26, 44, 44, 44, 49, 53, 43, 43, 47, 47, 47,
    47, 47, 38, 42, 42, 42, 41, 41, 41, 44, 44, 40, 40, 34, 31, 31, 31, 28, 29, 29, 29, 29, 26,
    26, 26, 26, 22, 17, 17, 20, 22, 22, 22, 22, 22, 18, 18, 18, 25, 25, 25};

#define SS__DS_PAD 8u    /* border of rejected sites: > max offset 7 */
#define SS__DS_LMAX (65535u - 2u * SS__DS_PAD)
#define SS__DS_NMAX (1u << 26)

SSDEF void ss_dartstrat_defaults(ss_dartstrat_params *p)
{
    if (!p) return;
    p->exclusion2 = 4;
    p->jitter = 128;
}

static int ss__ds_check(const ss_dartstrat_params *p)
{
    return p->exclusion2 >= 1u && p->exclusion2 <= 64u && p->jitter >= 1u && p->jitter <= 256u;
}

/* The exact squared bound (units 2^-64) of the minimum distance on an L x L lattice: two
   areas whose lattice offset is v have samples at least g(|vx|), g(|vy|) apart per axis, with
   g(0) = 0 and g(m) = (m - 1) wmin + 2 amin + 1 (wmin the narrowest area, amin its margin);
   the bound is the least g(vx)^2 + g(vy)^2 over vx^2 + vy^2 >= exclusion2. */
static uint64_t ss__ds_bound2(uint32_t e2, uint32_t jit, uint32_t L)
{
    uint64_t wmin = ((uint64_t)1 << 32) / L, amin = (wmin * (256u - jit)) >> 9, best = ~(uint64_t)0;
    uint32_t vx, vy;
    for (vx = 0; vx <= 8u; ++vx)
        for (vy = 0; vy <= 8u; ++vy) {
            uint64_t gx = vx ? (vx - 1u) * wmin + 2u * amin + 1u : 0;
            uint64_t gy = vy ? (vy - 1u) * wmin + 2u * amin + 1u : 0, s;
            if (vx * vx + vy * vy < e2) continue;
            if (gx >= 0xffffffffu || gy >= 0xffffffffu) continue;
            s = gx * gx + gy * gy;
            if (s < gx * gx) s = ~(uint64_t)0;
            if (s < best) best = s;
        }
    return best;
}

SSDEF double ss_dartstrat_bound(const ss_dartstrat_params *p, uint32_t lattice)
{
    ss_dartstrat_params q;
    if (!p) {
        ss_dartstrat_defaults(&q);
        p = &q;
    }
    if (!ss__ds_check(p) || lattice == 0) return -1.0;
    return (double)ss__bn_isqrt(ss__ds_bound2(p->exclusion2, p->jitter, lattice)) *
           (1.0 / 4294967296.0);
}

/* The first lattice tried for n: the least L with c2 L^2 + c1 L >= n + 2 sqrt(n) + 2 (over
   6 standard deviations above n). */
static uint32_t ss__ds_lattice(uint32_t n, uint32_t e2)
{
    uint64_t c2 = ss__ds_c2[e2 - 1u], c1 = ss__ds_c1[e2 - 1u];
    uint64_t want = (uint64_t)n + 2u * ss__bn_isqrt(n) + 2u, L;
    L = ss__bn_isqrt((want << 16) / c2);
    if (L > 8u) L -= 8u;
    if (L < 1u) L = 1u;
    while (((c2 * L * L) >> 16) + ((c1 * L) >> 8) < want) ++L;
    return L > 0xffffffffu ? 0xffffffffu : (uint32_t)L;
}

/* The sites live in a (L + 16) x (L + 16) array with a border of 8 sites marked rejected
   (so that neighbour lookups need no bounds checks); a site is named by its index u in that
   array, (j + 8)(L + 16) + i + 8. Random streams (dims of the seed), each indexed by u:
   0 = the site priority (the order of the darts), 1 = x jitter, 2 = y jitter. */
#define SS__DS_PRIO(u) ss__rand(kp, (uint32_t)(u))
#define SS__DS_PRI(u) ((size_t)(u) < pend_fill ? pr[(size_t)(u) & pmask] : SS__DS_PRIO(u))

static uint32_t ss__ds_heapsort(uint32_t *a, uint32_t na, uint32_t k)
{
    /* the k-th smallest (1-based) of a[0 .. na-1], by heap sort (O(na log na)) */
    uint32_t hn = na, i, c, v;
    for (i = na / 2u; i-- > 0;) {
        v = a[i];
        c = i;
        while (2u * c + 1u < hn) {
            uint32_t ch = 2u * c + 1u;
            if (ch + 1u < hn && a[ch + 1u] > a[ch]) ++ch;
            if (a[ch] <= v) break;
            a[c] = a[ch];
            c = ch;
        }
        a[c] = v;
    }
    while (hn > 1u) {
        v = a[--hn];
        a[hn] = a[0];
        c = 0;
        while (2u * c + 1u < hn) {
            uint32_t ch = 2u * c + 1u;
            if (ch + 1u < hn && a[ch + 1u] > a[ch]) ++ch;
            if (a[ch] <= v) break;
            a[c] = a[ch];
            c = ch;
        }
        a[c] = v;
    }
    return a[k - 1u];
}

/* The resolution of the whole lattice (below); always inlined, so that the calls with the
   offset counts of exclusion2 = 2 .. 4 (2 forward, 4 in all; 4 and 8) run fixed-length,
   unrolled loops. */
typedef struct ss__ds_ctx {
    unsigned char *state;
    uint32_t *pr, *stack, *acc_list, *hist;
    const ptrdiff_t *off;
    size_t pbuf, pmask, pend_fill, WW;
    uint32_t scap, acap, M, W, L, kp;
} ss__ds_ctx;

#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__DS_HOT static inline __attribute__((always_inline))
#else
#define SS__DS_HOT static
#endif

SS__DS_HOT int ss__ds_resolve(ss__ds_ctx *cx, uint32_t nfut, uint32_t noff)
{
    unsigned char *state = cx->state;
    uint32_t *pr = cx->pr, *stack = cx->stack, *acc_list = cx->acc_list, *hist = cx->hist;
    const ptrdiff_t *off = cx->off;
    size_t pbuf = cx->pbuf, pmask = cx->pmask, pend_fill = cx->pend_fill, WW = cx->WW;
    uint32_t scap = cx->scap, acap = cx->acap, M = cx->M, W = cx->W, L = cx->L, kp = cx->kp;
    uint32_t i, j, sp;
    int res = SS_OK;
    for (j = 0; j < L; ++j) {
        size_t row = (size_t)(j + SS__DS_PAD) * W + SS__DS_PAD;
        size_t fill_to = (size_t)(j + SS__DS_PAD + 17u) * W;
        if (fill_to > WW) fill_to = WW;
        while (pend_fill < fill_to) {
            size_t s0 = pend_fill & pmask, cnt = fill_to - pend_fill, q;
            if (cnt > pbuf - s0) cnt = pbuf - s0;
            for (q = 0; q < cnt; ++q) pr[s0 + q] = SS__DS_PRIO(pend_fill + q);
            pend_fill += cnt;
        }
        for (i = 0; i < L; ++i) {
            uint32_t t0 = (uint32_t)(row + i), p0, k0, pend0 = 0, acc0 = 0, ch;
            if (state[t0]) continue;
            /* the cursor, branch-free while no forward neighbour is pending (see below) */
            p0 = pr[t0 & pmask];
            for (k0 = 0; k0 < nfut; ++k0) {
                uint32_t u = (uint32_t)((ptrdiff_t)t0 + off[k0]);
                uint32_t su = state[u], lower = pr[u & pmask] < p0;
                acc0 |= lower & (su == 1u);
                pend0 = (lower & (su == 0u)) ? u : pend0;
            }
            if (!pend0 && M < acap) {
                ch = acc0 ^ 1u; /* chosen: no forward neighbour is chosen (none is) */
                state[t0] = (unsigned char)(2u - ch);
                /* the backward neighbours are resolved and not chosen: only the forward
                   ones need the flag (they are 0 or 2) */
                for (k0 = 0; k0 < nfut; ++k0)
                    state[(size_t)((ptrdiff_t)t0 + off[k0])] |= (unsigned char)(ch << 1);
                acc_list[M] = t0;
                M += ch;
                hist[p0 >> 16] += ch;
                continue;
            }
            stack[0] = t0;
            sp = 1;
            while (sp) {
                uint32_t t = stack[sp - 1u], pt, k, pend = 0, acc = 0;
                if (state[t]) {
                    --sp;
                    continue;
                }
                pt = SS__DS_PRI(t);
                /* branch-free: any chosen lower neighbour? else any unresolved one? At the
                   bottom of the stack t is the raster cursor: every site before it is
                   resolved and none of its neighbours is chosen (it would be flagged), so only
                   the forward offsets can matter. */
                if (sp == 1u) {
                    /* the cursor's forward neighbours lie within a row: always in the ring */
                    for (k = 0; k < nfut; ++k) {
                        uint32_t u = (uint32_t)((ptrdiff_t)t + off[k]);
                        uint32_t su = state[u], lower = pr[u & pmask] < pt;
                        acc |= lower & (su == 1u);
                        pend = (lower & (su == 0u)) ? u : pend;
                    }
                } else {
                    for (k = 0; k < noff; ++k) {
                        uint32_t u = (uint32_t)((ptrdiff_t)t + off[k]);
                        uint32_t su = state[u], lower = SS__DS_PRI(u) < pt;
                        acc |= lower & (su == 1u);
                        pend = (lower & (su == 0u)) ? u : pend;
                    }
                }
                if (acc) {
                    state[t] = 2;
                    --sp;
                } else if (pend) {
                    if (sp == scap) {
                        uint32_t *ns = (uint32_t *)ss__alloc(sizeof(uint32_t) * 2u * scap);
                        if (!ns) {
                            res = SS_ERR_NOMEM;
                            goto out;
                        }
                        memcpy(ns, stack, sizeof(uint32_t) * scap);
                        ss__free(stack);
                        stack = ns;
                        scap *= 2u;
                    }
                    stack[sp++] = pend;
                } else {
                    state[t] = 1;
                    if (M == acap) {
                        uint32_t *na = (uint32_t *)ss__alloc(sizeof(uint32_t) * 2u * (size_t)acap);
                        if (!na) {
                            res = SS_ERR_NOMEM;
                            goto out;
                        }
                        memcpy(na, acc_list, sizeof(uint32_t) * (size_t)acap);
                        ss__free(acc_list);
                        acc_list = na;
                        acap *= 2u;
                    }
                    acc_list[M++] = t;
                    hist[pt >> 16]++;
                    /* no neighbour is chosen (a chosen one would have flagged t) */
                    for (k = 0; k < noff; ++k) state[(size_t)((ptrdiff_t)t + off[k])] = 2;
                    --sp;
                }
            }
        }
    }
out:
    cx->stack = stack;
    cx->acc_list = acc_list;
    cx->scap = scap;
    cx->acap = acap;
    cx->M = M;
    return res;
}

static int ss__ds_run(uint32_t seed, uint32_t n, uint32_t e2, uint32_t jit, uint32_t L,
                      void *xy, uint32_t *chosen)
{
    uint32_t W = L + 2u * SS__DS_PAD, *hist = NULL, *stack = NULL, *tie = NULL, *pr = NULL;
    unsigned char *state = NULL, *state_mem = NULL;
    size_t pbuf, pmask, pend_fill;
    uint64_t *lo = NULL;
    ptrdiff_t off[256];
    uint32_t noff = 0, nfut, i, j, M = 0, scap = 1024, kp = ss__key(seed, 0);
    uint32_t *acc_list = NULL, acap;
    uint32_t kx = ss__key(seed, 1), ky = ss__key(seed, 2), thr, need, cum, b, nt, k;
    size_t WW = (size_t)W * W, out;
    int res = SS_OK, di, dj, norm;
    /* the exclusion offsets, nearest first; the first nfut of them point forward in raster
       order (a larger index), the rest backward */
    for (norm = 1; norm < (int)e2; ++norm)
        for (dj = -7; dj <= 7; ++dj)
            for (di = -7; di <= 7; ++di)
                if (di * di + dj * dj == norm && (dj > 0 || (dj == 0 && di > 0)))
                    off[noff++] = (ptrdiff_t)dj * (ptrdiff_t)W + di;
    nfut = noff;
    for (norm = 1; norm < (int)e2; ++norm)
        for (dj = -7; dj <= 7; ++dj)
            for (di = -7; di <= 7; ++di)
                if (di * di + dj * dj == norm && !(dj > 0 || (dj == 0 && di > 0)))
                    off[noff++] = (ptrdiff_t)dj * (ptrdiff_t)W + di;
    /* the site states live in the output buffer while it is big enough (its 8n bytes are
       only written after the states are no longer needed), else in scratch memory */
    if (WW <= 8u * (size_t)n) {
        state = (unsigned char *)xy;
    } else {
        state_mem = (unsigned char *)ss__alloc(WW);
        state = state_mem;
    }
    /* a ring of the priorities of the rows ahead of the raster cursor (each hashed once):
       pbuf >= 32 rows, a power of two; sites below pend_fill (and within pbuf of it) are in
       pr[u & pmask], any other site's priority is hashed where it is needed */
    pbuf = 4096u;
    while (pbuf < 32u * (size_t)W) pbuf *= 2u;
    pmask = pbuf - 1u;
    pend_fill = (size_t)(SS__DS_PAD - 1u) * W;
    pr = (uint32_t *)ss__alloc(sizeof(uint32_t) * pbuf);
    hist = (uint32_t *)ss__alloc(sizeof(uint32_t) * 65536u);
    stack = (uint32_t *)ss__alloc(sizeof(uint32_t) * scap);
    lo = (uint64_t *)ss__alloc(sizeof(uint64_t) * ((size_t)L + 1u));
    acap = n + n / 8u + 64u;
    acc_list = (uint32_t *)ss__alloc(sizeof(uint32_t) * (size_t)acap);
    if (!state || !pr || !hist || !stack || !lo || !acc_list) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    memset(state, 2, WW); /* the border stays "rejected" */
    for (j = 0; j < L; ++j) memset(state + (size_t)(j + SS__DS_PAD) * W + SS__DS_PAD, 0, L);
    memset(hist, 0, sizeof(uint32_t) * 65536u);
    /* Dart throwing in priority order: a site is chosen when no neighbour of lower priority
       is chosen. This is exactly the uniformly random order of darts over the free sites (a
       dart never lands on a flagged site), resolved locally: raster order, and a site's
       unresolved lower-priority neighbours first, on an explicit stack (the chain of
       decreasing priorities is short). A chosen site flags all its neighbours. */
    {
        ss__ds_ctx cx;
        cx.state = state;
        cx.pr = pr;
        cx.stack = stack;
        cx.acc_list = acc_list;
        cx.hist = hist;
        cx.off = off;
        cx.pbuf = pbuf;
        cx.pmask = pmask;
        cx.pend_fill = pend_fill;
        cx.WW = WW;
        cx.scap = scap;
        cx.acap = acap;
        cx.M = 0;
        cx.W = W;
        cx.L = L;
        cx.kp = kp;
        if (nfut == 4u && noff == 8u)
            res = ss__ds_resolve(&cx, 4u, 8u);
        else if (nfut == 2u && noff == 4u)
            res = ss__ds_resolve(&cx, 2u, 4u);
        else
            res = ss__ds_resolve(&cx, nfut, noff);
        stack = cx.stack;
        acc_list = cx.acc_list;
        M = cx.M;
        if (res < 0) goto done;
    }
    *chosen = M;
    if (M < n) {
        res = -100; /* shortfall: the caller retries on a finer lattice */
        goto done;
    }
    /* keep the n chosen first: priorities up to the n-th smallest chosen one */
    cum = 0;
    for (b = 0; cum + hist[b] < n; ++b) cum += hist[b];
    need = n - cum;
    nt = hist[b];
    tie = (uint32_t *)ss__alloc(sizeof(uint32_t) * nt);
    if (!tie) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    nt = 0;
    for (i = 0; i < M; ++i) {
        uint32_t pu = SS__DS_PRIO(acc_list[i]);
        if ((pu >> 16) == b) tie[nt++] = pu;
    }
    thr = ss__ds_heapsort(tie, nt, need);
    /* the samples, in the order the areas were resolved: uniform in the central jit/256 of
       each kept area, per axis */
    for (i = 0; i <= L; ++i) lo[i] = (((uint64_t)i << 32) + L - 1u) / L;
    out = 0;
    for (k = 0; k < M; ++k) {
        uint32_t u = acc_list[k], ci, cj;
        uint64_t wx, ax, wy, ay;
        if (SS__DS_PRIO(u) > thr) continue;
        cj = u / W - SS__DS_PAD;
        ci = u - (cj + SS__DS_PAD) * W - SS__DS_PAD;
        wx = lo[ci + 1u] - lo[ci];
        ax = (wx * (256u - jit)) >> 9;
        wy = lo[cj + 1u] - lo[cj];
        ay = (wy * (256u - jit)) >> 9;
        ss__st(xy, out++, (uint32_t)(lo[ci] + ax + (((uint64_t)ss__rand(kx, u) * (wx - 2u * ax)) >> 32)));
        ss__st(xy, out++, (uint32_t)(lo[cj] + ay + (((uint64_t)ss__rand(ky, u) * (wy - 2u * ay)) >> 32)));
    }
    res = (int)n;
done:
    ss__free(state_mem);
    ss__free(pr);
    ss__free(hist);
    ss__free(stack);
    ss__free(lo);
    ss__free(tie);
    ss__free(acc_list);
    return res;
}

static int ss__ds_generate(uint32_t seed, uint32_t n, const ss_dartstrat_params *p, void *xy,
                           uint32_t *lattice)
{
    uint32_t L, M = 0;
    if (n > SS__DS_NMAX) return SS_ERR_TOO_LARGE;
    L = ss__ds_lattice(n, p->exclusion2);
    for (;;) {
        int r;
        if (L > SS__DS_LMAX) return SS_ERR_TOO_LARGE;
        r = ss__ds_run(seed, n, p->exclusion2, p->jitter, L, xy, &M);
        if (r > -100) {
            if (r > 0 && lattice) *lattice = L;
            return r;
        }
        L += 1u + L / 128u; /* too few areas (rare): a finer lattice */
    }
}

SSDEF int ss_dartstrat_u32(uint32_t seed, uint32_t n, const ss_dartstrat_params *p,
                           uint32_t *xy, uint32_t *lattice)
{
    ss_dartstrat_params q;
    if (!p) {
        ss_dartstrat_defaults(&q);
        p = &q;
    }
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (!ss__ds_check(p)) return SS_ERR_ARG;
    return ss__ds_generate(seed, n, p, xy, lattice);
}

static int ss__gen_dartstrat(uint32_t seed, uint32_t n, void *xy)
{
    ss_dartstrat_params p;
    ss_dartstrat_defaults(&p);
    return ss__ds_generate(seed, n, &p, xy, NULL);
}

#define SS__GEN_DARTSTRAT ss__gen_dartstrat

/* ---- minimum distance ------------------------------------------------------------------------ */

/* Points are bucketed into a g x g grid with g^2 <= n/2, so some cell holds two points and the
   minimum distance is below a cell diagonal: the closest pair is within 2 cells. */
static const signed char ss__md_fwd[12][2] = {{1, 0},  {2, 0},  {-2, 1}, {-1, 1},
                                              {0, 1},  {1, 1},  {2, 1},  {-2, 2},
                                              {-1, 2}, {0, 2},  {1, 2},  {2, 2}};

SSDEF int ss_min_distance_u32(const uint32_t *xy, uint32_t n, uint64_t *d2)
{
    uint32_t g, *start = NULL, *ord = NULL, i, c, a, b, k;
    uint64_t best = ~(uint64_t)0;
    if (!xy || !d2) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n == 1) {
        *d2 = best;
        return SS_OK;
    }
    g = (uint32_t)ss__bn_isqrt(n / 2u);
    if (g < 1u) g = 1u;
    start = (uint32_t *)ss__alloc(sizeof(uint32_t) * ((size_t)g * g + 1u));
    ord = (uint32_t *)ss__alloc(sizeof(uint32_t) * (size_t)n);
    if (!start || !ord) {
        ss__free(start);
        ss__free(ord);
        return SS_ERR_NOMEM;
    }
    memset(start, 0, sizeof(uint32_t) * ((size_t)g * g + 1u));
    for (i = 0; i < n; ++i)
        start[ss__bn_cell_of(xy[2u * (size_t)i + 1u], g) * g + ss__bn_cell_of(xy[2u * (size_t)i], g) + 1u]++;
    for (c = 0; c < g * g; ++c) start[c + 1u] += start[c];
    for (i = 0; i < n; ++i) {
        c = ss__bn_cell_of(xy[2u * (size_t)i + 1u], g) * g + ss__bn_cell_of(xy[2u * (size_t)i], g);
        ord[start[c]++] = i;
    }
    /* start[c] is now the end of cell c; the beginning is start[c - 1] (0 for c = 0) */
    for (c = 0; c < g * g && best; ++c) {
        uint32_t cx = c % g, cy = c / g, e0 = c ? start[c - 1u] : 0, e1 = start[c];
        for (a = e0; a < e1; ++a) {
            uint32_t p = ord[a], px = xy[2u * (size_t)p], py = xy[2u * (size_t)p + 1u];
            for (k = 0; k <= 12u; ++k) {
                uint32_t f0, f1;
                if (k == 12u) {
                    f0 = a + 1u;
                    f1 = e1;
                } else {
                    int nx = (int)cx + ss__md_fwd[k][0], ny = (int)cy + ss__md_fwd[k][1];
                    uint32_t nc;
                    if (nx < 0 || nx >= (int)g || ny >= (int)g) continue;
                    nc = (uint32_t)ny * g + (uint32_t)nx;
                    f0 = nc ? start[nc - 1u] : 0;
                    f1 = start[nc];
                }
                for (b = f0; b < f1; ++b) {
                    uint32_t q = ord[b];
                    uint64_t ax = ss__bn_absdiff(px, xy[2u * (size_t)q]);
                    uint64_t ay = ss__bn_absdiff(py, xy[2u * (size_t)q + 1u]), s;
                    ax *= ax;
                    ay *= ay;
                    s = ax + ay;
                    if (s < ax) s = ~(uint64_t)0;
                    if (s < best) best = s;
                }
            }
        }
    }
    ss__free(start);
    ss__free(ord);
    *d2 = best;
    return SS_OK;
}

SSDEF double ss_rho(double min_distance, uint32_t n)
{
    return min_distance * sqrt(0.8660254037844386 * (double)n);
}
