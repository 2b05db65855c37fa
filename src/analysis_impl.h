/* ---------------------------------------------------------------------------------------------
   analysis family: implementation

   Discrepancy (closed forms as in scipy.stats.qmc: Warnock 1972 for L2-star; F. J. Hickernell,
   "A generalized discrepancy and quadrature error bound", Math. Comp. 67(221), 1998, for the
   centered and wrap-around forms), minimum distance and the relative radius (A. Lagae and
   P. Dutre, "A comparison of methods for generating Poisson disk distributions", Computer
   Graphics Forum 27(1), 2008), the periodogram with radial mean and anisotropy (Lagae and
   Dutre 2008, with Bartlett's averaging), the effective Nyquist frequency and oscillation
   (D. Heck, T. Schlomer, O. Deussen, "Blue noise sampling with controlled aliasing", ACM TOG
   32(3), 2013), and the test integrands of the PMJ slides (P. Christensen, A. Kensler,
   C. Kilpatrick, "Progressive multi-jittered sample sequences", CGF 37(4), 2018).

   Everything here is double precision and uses <math.h>. Costs: exact discrepancy O(n^2);
   fast discrepancy O(n log n) time and 10n words of scratch; minimum distance O(n) expected;
   periodogram O(n r^2).

   The fast discrepancies rest on these identities for the pair sums (ordered pairs i, j):
   - L2-star: 1 - max(a, b) = min(1 - a, 1 - b), so the pair sum is
     sum min(u_i,u_j) min(v_i,v_j) with u = 1 - x, v = 1 - y: sorted by u descending, each
     point meets the earlier ones with min(u) = its own u, and min(v_i, v_j) splits at v_i into
     "v_j < v_i" (the sum of those v_j) and "v_j >= v_i" (their count times v_i): two Fenwick
     trees over the rank of v.
   - Centered: with a = |x - 1/2|, one factor 1 + a_i/2 + a_j/2 - |x_i - x_j|/2 equals
     1 + min(a_i, a_j) when x_i, x_j lie on the same side of 1/2 and 1 otherwise (exact also at
     x = 1/2, where a = 0). The product over the two axes expands into n^2, one 1D sum of
     min(a) per axis and side, and one sum of min(a_x) min(a_y) per quadrant (the L2-star
     kernel again).
   - Wrap-around: (3/2 - dx + dx^2)(3/2 - dy + dy^2) expands into sums of |dx|, dx^2, |dx||dy|,
     |dx| dy^2, dx^2 |dy| and dx^2 dy^2: the squares are moments; |dx| is a sorted 1D sum;
     |dx| dy^2 is a sweep in x with prefix sums; |dx||dy| a sweep in x with Fenwick trees
     over the rank of y. Coordinates are first centred on their mean (no difference changes)
     so that the moment expansions cancel little.
   ------------------------------------------------------------------------------------------- */

#include <math.h>

#define SS__PI 3.14159265358979323846

/* Compensated (Neumaier) running sum. */
typedef struct ss__ksum {
    double s, c;
} ss__ksum;

SS__INLINE void ss__kinit(ss__ksum *k)
{
    k->s = 0.0;
    k->c = 0.0;
}

SS__INLINE void ss__kadd(ss__ksum *k, double v)
{
    double t = k->s + v;
    if (fabs(k->s) >= fabs(v)) k->c += (k->s - t) + v;
    else k->c += (v - t) + k->s;
    k->s = t;
}

SS__INLINE double ss__kval(const ss__ksum *k) { return k->s + k->c; }

static int ss__check_points(const double *xy, uint32_t n)
{
    size_t i;
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    for (i = 0; i < 2u * (size_t)n; ++i)
        if (!(xy[i] >= 0.0 && xy[i] <= 1.0)) return SS_ERR_ARG;
    return SS_OK;
}

/* ----- exact sums ----- */

static double ss__disc_exact(ss_discrepancy_kind kind, const double *xy, uint32_t n)
{
    ss__ksum s1, s2;
    uint32_t i, j;
    double dn = (double)n;
    ss__kinit(&s1);
    ss__kinit(&s2);
    for (i = 0; i < n; ++i) {
        double xi = xy[2u * (size_t)i], yi = xy[2u * (size_t)i + 1u], row = 0.0;
        if (kind == SS_DISC_L2STAR) {
            ss__kadd(&s1, (1.0 - xi * xi) * (1.0 - yi * yi));
            for (j = 0; j < n; ++j) {
                double xj = xy[2u * (size_t)j], yj = xy[2u * (size_t)j + 1u];
                row += (1.0 - (xi > xj ? xi : xj)) * (1.0 - (yi > yj ? yi : yj));
            }
        } else if (kind == SS_DISC_CENTERED) {
            double ax = fabs(xi - 0.5), ay = fabs(yi - 0.5);
            ss__kadd(&s1, (1.0 + 0.5 * ax - 0.5 * ax * ax) * (1.0 + 0.5 * ay - 0.5 * ay * ay));
            for (j = 0; j < n; ++j) {
                double xj = xy[2u * (size_t)j], yj = xy[2u * (size_t)j + 1u];
                double bx = fabs(xj - 0.5), by = fabs(yj - 0.5);
                row += (1.0 + 0.5 * ax + 0.5 * bx - 0.5 * fabs(xi - xj)) *
                       (1.0 + 0.5 * ay + 0.5 * by - 0.5 * fabs(yi - yj));
            }
        } else {
            for (j = 0; j < n; ++j) {
                double dx = fabs(xi - xy[2u * (size_t)j]), dy = fabs(yi - xy[2u * (size_t)j + 1u]);
                row += (1.5 - dx + dx * dx) * (1.5 - dy + dy * dy);
            }
        }
        ss__kadd(&s2, row);
    }
    if (kind == SS_DISC_L2STAR) {
        double d2 = 1.0 / 9.0 - ss__kval(&s1) / (2.0 * dn) + ss__kval(&s2) / (dn * dn);
        return sqrt(d2 > 0.0 ? d2 : 0.0);
    }
    if (kind == SS_DISC_CENTERED)
        return (13.0 / 12.0) * (13.0 / 12.0) - 2.0 * ss__kval(&s1) / dn + ss__kval(&s2) / (dn * dn);
    return -(16.0 / 9.0) + ss__kval(&s2) / (dn * dn);
}

/* ----- the fast path ----- */

/* Stable bottom-up merge sort of idx[0..m-1] by key[idx] ascending; tmp holds m entries. */
static void ss__sort_idx(const double *key, uint32_t *idx, uint32_t *tmp, uint32_t m)
{
    uint32_t w, i, *a = idx, *b = tmp, *t;
    for (w = 1; w < m; w = (w > m / 2u) ? m : 2u * w) {
        for (i = 0; i < m; i += 2u * w) {
            uint32_t mid = (m - i > w) ? i + w : m;
            uint32_t hi = (m - mid > w) ? mid + w : m, p = i, q = mid, o = i;
            while (p < mid && q < hi) b[o++] = (key[a[q]] < key[a[p]]) ? a[q++] : a[p++];
            while (p < mid) b[o++] = a[p++];
            while (q < hi) b[o++] = a[q++];
        }
        t = a;
        a = b;
        b = t;
    }
    if (a != idx) memcpy(idx, a, (size_t)m * sizeof *idx);
}

/* Fenwick tree over ranks 1..m: add and prefix sum of ranks < r. */
SS__INLINE void ss__fen_add(double *f, uint32_t m, uint32_t r, double v)
{
    for (; r <= m; r += r & (0u - r)) f[r] += v;
}

SS__INLINE double ss__fen_below(const double *f, uint32_t r)
{
    double s = 0.0;
    for (--r; r > 0; r -= r & (0u - r)) s += f[r];
    return s;
}

typedef struct ss__dwork {
    uint32_t *ord, *tmp, *rank, *sub; /* n each; rank is indexed by point number */
    double *u, *v, *f1, *f2, *f3, *f4;  /* n, n, then four Fenwick arrays of n + 1 */
} ss__dwork;

/* The m points sub[0..m-1] sorted by key ascending into ord. */
static void ss__order(const ss__dwork *w, const double *key, uint32_t m)
{
    memcpy(w->ord, w->sub, (size_t)m * sizeof *w->ord);
    ss__sort_idx(key, w->ord, w->tmp, m);
}

/* sum_{i,j} min(u_i,u_j) min(v_i,v_j) over the points w->sub[0..m-1] (ordered pairs,
   i = j included). */
static double ss__pair_minmin(const ss__dwork *w, uint32_t m)
{
    uint32_t k;
    ss__ksum tot;
    ss__kinit(&tot);
    if (m == 0) return 0.0;
    ss__order(w, w->v, m);
    for (k = 0; k < m; ++k) w->rank[w->ord[k]] = k + 1u;
    ss__order(w, w->u, m);
    for (k = 0; k <= m; ++k) w->f1[k] = w->f2[k] = 0.0;
    for (k = m; k-- > 0;) { /* u descending */
        uint32_t i = w->ord[k], r = w->rank[i];
        double ui = w->u[i], vi = w->v[i];
        double inserted = (double)(m - 1u - k);
        double cnt_lo = ss__fen_below(w->f1, r), sum_lo = ss__fen_below(w->f2, r);
        ss__kadd(&tot, ui * vi + 2.0 * ui * (sum_lo + vi * (inserted - cnt_lo)));
        ss__fen_add(w->f1, m, r, 1.0);
        ss__fen_add(w->f2, m, r, vi);
    }
    return ss__kval(&tot);
}

/* sum_{i,j} min(u_i, u_j) over the points sub[0..m-1] (ordered pairs). */
static double ss__pair_min1(const ss__dwork *w, const double *u, uint32_t m)
{
    uint32_t k;
    ss__ksum tot;
    ss__kinit(&tot);
    ss__order(w, u, m);
    for (k = 0; k < m; ++k) ss__kadd(&tot, u[w->ord[k]] * (double)(2u * (m - k) - 1u));
    return ss__kval(&tot);
}

static double ss__disc_l2star_fast(const double *xy, uint32_t n, const ss__dwork *w)
{
    uint32_t i;
    ss__ksum s1;
    double dn = (double)n, d2;
    ss__kinit(&s1);
    for (i = 0; i < n; ++i) {
        double x = xy[2u * (size_t)i], y = xy[2u * (size_t)i + 1u];
        ss__kadd(&s1, (1.0 - x * x) * (1.0 - y * y));
        w->u[i] = 1.0 - x;
        w->v[i] = 1.0 - y;
        w->sub[i] = i;
    }
    d2 = 1.0 / 9.0 - ss__kval(&s1) / (2.0 * dn) + ss__pair_minmin(w, n) / (dn * dn);
    return sqrt(d2 > 0.0 ? d2 : 0.0);
}

static double ss__disc_centered_fast(const double *xy, uint32_t n, const ss__dwork *w)
{
    uint32_t i, m, side, q;
    ss__ksum s1, pair;
    double dn = (double)n;
    ss__kinit(&s1);
    ss__kinit(&pair);
    for (i = 0; i < n; ++i) {
        double ax = fabs(xy[2u * (size_t)i] - 0.5), ay = fabs(xy[2u * (size_t)i + 1u] - 0.5);
        ss__kadd(&s1, (1.0 + 0.5 * ax - 0.5 * ax * ax) * (1.0 + 0.5 * ay - 0.5 * ay * ay));
        w->u[i] = ax;
        w->v[i] = ay;
    }
    ss__kadd(&pair, dn * dn);
    /* 1D terms: per axis and side of 1/2 (a point at exactly 1/2 has a = 0: either side) */
    for (side = 0; side < 2; ++side) {
        for (m = 0, i = 0; i < n; ++i)
            if ((xy[2u * (size_t)i] > 0.5) == (side == 1u)) w->sub[m++] = i;
        ss__kadd(&pair, ss__pair_min1(w, w->u, m));
        for (m = 0, i = 0; i < n; ++i)
            if ((xy[2u * (size_t)i + 1u] > 0.5) == (side == 1u)) w->sub[m++] = i;
        ss__kadd(&pair, ss__pair_min1(w, w->v, m));
    }
    for (q = 0; q < 4; ++q) {
        for (m = 0, i = 0; i < n; ++i)
            if ((xy[2u * (size_t)i] > 0.5) == ((q & 1u) == 1u) &&
                (xy[2u * (size_t)i + 1u] > 0.5) == ((q & 2u) == 2u))
                w->sub[m++] = i;
        ss__kadd(&pair, ss__pair_minmin(w, m));
    }
    return (13.0 / 12.0) * (13.0 / 12.0) - 2.0 * ss__kval(&s1) / dn + ss__kval(&pair) / (dn * dn);
}

/* sum_{i,j} |a_i - a_j| (b_i - b_j)^2 over all points, a and b centred. */
static double ss__pair_abs_sq(const ss__dwork *w, const double *a, const double *b, uint32_t n)
{
    uint32_t k;
    ss__ksum tot;
    double c = 0.0, sa = 0.0, sb = 0.0, sbb = 0.0, sab = 0.0, sabb = 0.0;
    ss__kinit(&tot);
    ss__order(w, a, n);
    for (k = 0; k < n; ++k) {
        uint32_t i = w->ord[k];
        double ai = a[i], bi = b[i];
        /* sum over earlier j of (a_i - a_j)(b_i^2 - 2 b_i b_j + b_j^2) */
        double t = ai * (bi * bi * c - 2.0 * bi * sb + sbb) - (bi * bi * sa - 2.0 * bi * sab + sabb);
        ss__kadd(&tot, 2.0 * t);
        c += 1.0;
        sa += ai;
        sb += bi;
        sbb += bi * bi;
        sab += ai * bi;
        sabb += ai * bi * bi;
    }
    return ss__kval(&tot);
}

static double ss__disc_wrap_fast(const double *xy, uint32_t n, const ss__dwork *w)
{
    uint32_t i, k;
    ss__ksum mx, my, t;
    double dn = (double)n, ax, ay, qx, qy, e, sxx = 0.0, syy = 0.0, sxy = 0.0, sxxyy = 0.0;
    double b, cxy, cyx, tx = 0.0, ty = 0.0;
    double *x = w->u, *y = w->v;
    ss__kinit(&mx);
    ss__kinit(&my);
    for (i = 0; i < n; ++i) {
        ss__kadd(&mx, xy[2u * (size_t)i]);
        ss__kadd(&my, xy[2u * (size_t)i + 1u]);
    }
    for (i = 0; i < n; ++i) {
        x[i] = xy[2u * (size_t)i] - ss__kval(&mx) / dn;
        y[i] = xy[2u * (size_t)i + 1u] - ss__kval(&my) / dn;
        w->sub[i] = i;
        sxx += x[i] * x[i];
        syy += y[i] * y[i];
        sxy += x[i] * y[i];
        sxxyy += x[i] * x[i] * y[i] * y[i];
    }
    /* the centred sums of x and y are not exactly 0 after rounding: keep them */
    for (i = 0; i < n; ++i) {
        tx += x[i];
        ty += y[i];
    }
    /* dx^2: 2n sum x^2 - 2 (sum x)^2 */
    qx = 2.0 * dn * sxx - 2.0 * tx * tx;
    qy = 2.0 * dn * syy - 2.0 * ty * ty;
    /* dx^2 dy^2 with exact sums of x and y ~ 0: 2n S(x^2y^2) + 2 S(x^2) S(y^2) + 4 S(xy)^2 -
       4 S(x^2 y) S(y) - 4 S(x y^2) S(x) */
    {
        double sxxy = 0.0, sxyy = 0.0;
        for (i = 0; i < n; ++i) {
            sxxy += x[i] * x[i] * y[i];
            sxyy += x[i] * y[i] * y[i];
        }
        e = 2.0 * dn * sxxyy + 2.0 * sxx * syy + 4.0 * sxy * sxy - 4.0 * sxxy * ty - 4.0 * sxyy * tx;
    }
    /* |dx|: 2 sum_k x_(k) (2k - n + 1) */
    ss__order(w, x, n);
    ss__kinit(&t);
    for (k = 0; k < n; ++k) ss__kadd(&t, 2.0 * x[w->ord[k]] * (2.0 * k - dn + 1.0));
    ax = ss__kval(&t);
    ss__order(w, y, n);
    for (k = 0; k < n; ++k) w->rank[w->ord[k]] = k + 1u;
    ss__kinit(&t);
    for (k = 0; k < n; ++k) ss__kadd(&t, 2.0 * y[w->ord[k]] * (2.0 * k - dn + 1.0));
    ay = ss__kval(&t);
    /* |dx| dy^2 and dx^2 |dy| */
    cxy = ss__pair_abs_sq(w, x, y, n);
    cyx = ss__pair_abs_sq(w, y, x, n);
    /* |dx||dy|: sweep in x ascending, Fenwick over the rank of y of count, x, y, xy */
    ss__order(w, x, n);
    for (k = 0; k <= n; ++k) w->f1[k] = w->f2[k] = w->f3[k] = w->f4[k] = 0.0;
    {
        double c = 0.0, sx = 0.0, sy = 0.0, sxyt = 0.0;
        ss__kinit(&t);
        for (k = 0; k < n; ++k) {
            uint32_t p = w->ord[k], r = w->rank[p];
            double xi = x[p], yi = y[p];
            double lc = ss__fen_below(w->f1, r), lx = ss__fen_below(w->f2, r);
            double ly = ss__fen_below(w->f3, r), lxy = ss__fen_below(w->f4, r);
            /* earlier j with y_j below: (xi - xj)(yi - yj); the others: (xi - xj)(yj - yi) */
            double lo = xi * yi * lc - xi * ly - yi * lx + lxy;
            double hc = c - lc, hx = sx - lx, hy = sy - ly, hxy = sxyt - lxy;
            double hi = -(xi * yi * hc - xi * hy - yi * hx + hxy);
            ss__kadd(&t, 2.0 * (lo + hi));
            ss__fen_add(w->f1, n, r, 1.0);
            ss__fen_add(w->f2, n, r, xi);
            ss__fen_add(w->f3, n, r, yi);
            ss__fen_add(w->f4, n, r, xi * yi);
            c += 1.0;
            sx += xi;
            sy += yi;
            sxyt += xi * yi;
        }
        b = ss__kval(&t);
    }
    ss__kinit(&t);
    ss__kadd(&t, 2.25 * dn * dn);
    ss__kadd(&t, -1.5 * (ax + ay));
    ss__kadd(&t, 1.5 * (qx + qy));
    ss__kadd(&t, b);
    ss__kadd(&t, -cxy);
    ss__kadd(&t, -cyx);
    ss__kadd(&t, e);
    return -(16.0 / 9.0) + ss__kval(&t) / (dn * dn);
}

SSDEF int ss_discrepancy_exact(ss_discrepancy_kind kind, const double *xy, uint32_t n,
                               double *out)
{
    int r;
    if ((int)kind < 0 || (int)kind > (int)SS_DISC_WRAPAROUND) return SS_ERR_ARG;
    if (!out) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    *out = ss__disc_exact(kind, xy, n);
    return SS_OK;
}

SSDEF int ss_discrepancy_fast(ss_discrepancy_kind kind, const double *xy, uint32_t n,
                              double *out)
{
    int r;
    ss__dwork w;
    uint32_t *ib;
    double *db;
    if ((int)kind < 0 || (int)kind > (int)SS_DISC_WRAPAROUND) return SS_ERR_ARG;
    if (!out) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    if ((size_t)n + 1u > ((size_t)-1) / (6u * sizeof(double))) return SS_ERR_TOO_LARGE;
    ib = (uint32_t *)ss__alloc(4u * (size_t)n * sizeof *ib);
    db = (double *)ss__alloc((6u * (size_t)n + 4u) * sizeof *db);
    if (!ib || !db) {
        ss__free(ib);
        ss__free(db);
        return SS_ERR_NOMEM;
    }
    memset(db, 0, (6u * (size_t)n + 4u) * sizeof *db); /* (also quiets gcc's flow analysis) */
    w.ord = ib;
    w.tmp = ib + n;
    w.rank = ib + 2u * (size_t)n;
    w.sub = ib + 3u * (size_t)n;
    w.u = db;
    w.v = db + n;
    w.f1 = db + 2u * (size_t)n;
    w.f2 = w.f1 + n + 1u;
    w.f3 = w.f2 + n + 1u;
    w.f4 = w.f3 + n + 1u;
    if (kind == SS_DISC_L2STAR) *out = ss__disc_l2star_fast(xy, n, &w);
    else if (kind == SS_DISC_CENTERED) *out = ss__disc_centered_fast(xy, n, &w);
    else *out = ss__disc_wrap_fast(xy, n, &w);
    ss__free(ib);
    ss__free(db);
    return SS_OK;
}

SSDEF int ss_discrepancy(ss_discrepancy_kind kind, const double *xy, uint32_t n, double *out)
{
    if (n <= SS_DISCREPANCY_EXACT_MAX) return ss_discrepancy_exact(kind, xy, n, out);
    return ss_discrepancy_fast(kind, xy, n, out);
}

/* ----- minimum distance ----- */

/* ss_rho is shared with the blue-noise family, which defines it when it is compiled in. */
#ifdef STRATSAMP_NO_BLUENOISE
SSDEF double ss_rho(double min_distance, uint32_t n)
{
    return min_distance * sqrt(0.5 * sqrt(3.0) * (double)n);
}
#endif

SSDEF int ss_min_distance(const double *xy, uint32_t n, int torus, double *out)
{
    uint32_t g, cells, i, *start, *pts;
    double best = HUGE_VAL, h;
    int r;
    if (!out) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    if (n < 2) return SS_ERR_COUNT;
    g = (uint32_t)sqrt((double)n);
    if (g < 1) g = 1;
    if (g > 4096) g = 4096;
    cells = g * g;
    h = 1.0 / (double)g;
    start = (uint32_t *)ss__alloc(((size_t)cells + 1u) * sizeof *start);
    pts = (uint32_t *)ss__alloc((size_t)n * sizeof *pts);
    if (!start || !pts) {
        ss__free(start);
        ss__free(pts);
        return SS_ERR_NOMEM;
    }
#define SS__CELL1(v) ((uint32_t)((v) * (double)g) < g ? (uint32_t)((v) * (double)g) : g - 1u)
    memset(start, 0, ((size_t)cells + 1u) * sizeof *start);
    for (i = 0; i < n; ++i)
        ++start[SS__CELL1(xy[2u * (size_t)i + 1u]) * g + SS__CELL1(xy[2u * (size_t)i]) + 1u];
    for (i = 0; i < cells; ++i) start[i + 1u] += start[i];
    for (i = 0; i < n; ++i) { /* counting sort; start[c] ends as the end of cell c - 1 ... */
        uint32_t c = SS__CELL1(xy[2u * (size_t)i + 1u]) * g + SS__CELL1(xy[2u * (size_t)i]);
        pts[start[c]++] = i;
    }
    for (i = cells; i > 0; --i) start[i] = start[i - 1u]; /* ... so shift back */
    start[0] = 0;
    for (i = 0; i < n && best > 0.0; ++i) {
        double xi = xy[2u * (size_t)i], yi = xy[2u * (size_t)i + 1u];
        int cx = (int)SS__CELL1(xi), cy = (int)SS__CELL1(yi), ring, gi = (int)g;
        for (ring = 0;; ++ring) {
            int a, b;
            if (ring >= 1 && (double)(ring - 1) * h >= best) break;
            if (torus ? (2 * ring - 1 > gi) : (ring > gi)) break;
            for (b = -ring; b <= ring; ++b) {
                int step = (b == -ring || b == ring) ? 1 : 2 * ring;
                for (a = -ring; a <= ring; a += (step ? step : 1)) {
                    int qx = cx + a, qy = cy + b;
                    uint32_t c, k;
                    if (torus) {
                        qx = ((qx % gi) + gi) % gi;
                        qy = ((qy % gi) + gi) % gi;
                    } else if (qx < 0 || qy < 0 || qx >= gi || qy >= gi) {
                        continue;
                    }
                    c = (uint32_t)qy * g + (uint32_t)qx;
                    for (k = start[c]; k < start[c + 1u]; ++k) {
                        uint32_t j = pts[k];
                        double dx, dy, d2;
                        if (j <= i) continue;
                        dx = fabs(xi - xy[2u * (size_t)j]);
                        dy = fabs(yi - xy[2u * (size_t)j + 1u]);
                        if (torus) {
                            if (dx > 0.5) dx = 1.0 - dx;
                            if (dy > 0.5) dy = 1.0 - dy;
                        }
                        d2 = dx * dx + dy * dy;
                        if (d2 < best * best) best = sqrt(d2);
                    }
                    if (ring == 0) break;
                }
            }
        }
    }
#undef SS__CELL1
    ss__free(start);
    ss__free(pts);
    *out = best;
    return SS_OK;
}

/* ----- spectrum ----- */

SSDEF int ss_periodogram_add(const double *xy, uint32_t n, int r, double *p)
{
    size_t w, i, rows, k;
    int fx, fy;
    double *acc, *ex, *ey;
    int res;
    if (!p) return SS_ERR_NULL;
    if (r < 1) return SS_ERR_ARG;
    if (r > SS_PERIODOGRAM_MAX_R) return SS_ERR_TOO_LARGE;
    res = ss__check_points(xy, n);
    if (res != SS_OK) return res;
    w = 2u * (size_t)r + 1u;
    rows = (size_t)r + 1u; /* fy = 0..r */
    acc = (double *)ss__alloc((2u * rows * w + 2u * w + 2u * rows) * sizeof *acc);
    if (!acc) return SS_ERR_NOMEM;
    ex = acc + 2u * rows * w; /* re, im interleaved, fx = -r..r */
    ey = ex + 2u * w;         /* fy = 0..r */
    for (k = 0; k < 2u * rows * w; ++k) acc[k] = 0.0;
    for (i = 0; i < n; ++i) {
        double x = xy[2u * i], y = xy[2u * i + 1u];
        double c1 = cos(2.0 * SS__PI * x), s1 = -sin(2.0 * SS__PI * x);
        double c2 = cos(2.0 * SS__PI * y), s2 = -sin(2.0 * SS__PI * y);
        double cr = 1.0, ci = 0.0;
        /* exp(-2 pi i k x) for k = 0..r by the recurrence e_k = e_{k-1} e_1; e_{-k} = conj */
        for (fx = 0; fx <= r; ++fx) {
            double t;
            ex[2u * (size_t)(r + fx)] = cr;
            ex[2u * (size_t)(r + fx) + 1u] = ci;
            ex[2u * (size_t)(r - fx)] = cr;
            ex[2u * (size_t)(r - fx) + 1u] = -ci;
            t = cr * c1 - ci * s1;
            ci = cr * s1 + ci * c1;
            cr = t;
        }
        cr = 1.0;
        ci = 0.0;
        for (fy = 0; fy <= r; ++fy) {
            double t;
            ey[2u * (size_t)fy] = cr;
            ey[2u * (size_t)fy + 1u] = ci;
            t = cr * c2 - ci * s2;
            ci = cr * s2 + ci * c2;
            cr = t;
        }
        for (fy = 0; fy <= r; ++fy) {
            double br = ey[2u * (size_t)fy], bi = ey[2u * (size_t)fy + 1u];
            double *row = acc + 2u * (size_t)fy * w;
            for (k = 0; k < w; ++k) {
                double ar = ex[2u * k], ai = ex[2u * k + 1u];
                row[2u * k] += ar * br - ai * bi;
                row[2u * k + 1u] += ar * bi + ai * br;
            }
        }
    }
    for (fy = 0; fy <= r; ++fy) {
        const double *row = acc + 2u * (size_t)fy * w;
        for (k = 0; k < w; ++k) {
            double v = (row[2u * k] * row[2u * k] + row[2u * k + 1u] * row[2u * k + 1u]) / (double)n;
            /* P(fx, fy) and its mirror P(-fx, -fy) */
            p[(size_t)(fy + r) * w + k] += v;
            if (fy > 0) p[(size_t)(r - fy) * w + (w - 1u - k)] += v;
        }
    }
    ss__free(acc);
    return SS_OK;
}

SSDEF int ss_periodogram(const double *xy, uint32_t n, int r, double *p)
{
    size_t k, m;
    int res;
    if (!p) return SS_ERR_NULL;
    if (r < 1) return SS_ERR_ARG;
    if (r > SS_PERIODOGRAM_MAX_R) return SS_ERR_TOO_LARGE;
    res = ss__check_points(xy, n);
    if (res != SS_OK) return res;
    m = (2u * (size_t)r + 1u) * (2u * (size_t)r + 1u);
    for (k = 0; k < m; ++k) p[k] = 0.0;
    return ss_periodogram_add(xy, n, r, p);
}

/* The radial bin of frequency (fx, fy): round(|f|), or -1 beyond r. */
SS__INLINE int ss__radial_bin(int fx, int fy, int r)
{
    int b = (int)floor(sqrt((double)fx * fx + (double)fy * fy) + 0.5);
    return b <= r ? b : -1;
}

SSDEF int ss_radial_power(const double *p, int r, double *mean, double *anisotropy)
{
    double *cnt;
    int fx, fy, b, w;
    if (!p || !mean) return SS_ERR_NULL;
    if (r < 1) return SS_ERR_ARG;
    if (r > SS_PERIODOGRAM_MAX_R) return SS_ERR_TOO_LARGE;
    cnt = (double *)ss__alloc(((size_t)r + 1u) * sizeof *cnt);
    if (!cnt) return SS_ERR_NOMEM;
    w = 2 * r + 1;
    for (b = 0; b <= r; ++b) {
        cnt[b] = 0.0;
        mean[b] = 0.0;
        if (anisotropy) anisotropy[b] = 0.0;
    }
    for (fy = -r; fy <= r; ++fy)
        for (fx = -r; fx <= r; ++fx)
            if ((b = ss__radial_bin(fx, fy, r)) >= 0) {
                cnt[b] += 1.0;
                mean[b] += p[(size_t)(fy + r) * (size_t)w + (size_t)(fx + r)];
            }
    for (b = 0; b <= r; ++b) mean[b] = cnt[b] > 0.0 ? mean[b] / cnt[b] : 0.0;
    if (anisotropy) {
        for (fy = -r; fy <= r; ++fy)
            for (fx = -r; fx <= r; ++fx)
                if ((b = ss__radial_bin(fx, fy, r)) >= 0) {
                    double d = p[(size_t)(fy + r) * (size_t)w + (size_t)(fx + r)] - mean[b];
                    anisotropy[b] += d * d;
                }
        for (b = 0; b <= r; ++b)
            anisotropy[b] = (cnt[b] > 1.0 && mean[b] != 0.0)
                                ? anisotropy[b] / (cnt[b] - 1.0) / (mean[b] * mean[b])
                                : 0.0;
    }
    ss__free(cnt);
    return SS_OK;
}

SSDEF int ss_spectral_stats(const double *p, int r, uint32_t n, double *nu_eff,
                            double *oscillation)
{
    double *sum, *cnt, *rad;
    size_t s, smax, start, hi, lo;
    int fx, fy, w, res;
    if (!p) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (r < 1) return SS_ERR_ARG;
    if (r > SS_PERIODOGRAM_MAX_R) return SS_ERR_TOO_LARGE;
    w = 2 * r + 1;
    smax = (size_t)r * (size_t)r;
    sum = (double *)ss__alloc((2u * (smax + 1u) + (size_t)r + 1u) * sizeof *sum);
    if (!sum) return SS_ERR_NOMEM;
    cnt = sum + smax + 1u;
    rad = cnt + smax + 1u;
    if (nu_eff) {
        double cs = 0.0, cc = 0.0, c;
        size_t found;
        for (s = 0; s <= smax; ++s) sum[s] = cnt[s] = 0.0;
        for (fy = -r; fy <= r; ++fy)
            for (fx = -r; fx <= r; ++fx) {
                size_t q = (size_t)((long)fx * fx + (long)fy * fy);
                if (q == 0 || q > smax) continue;
                sum[q] += p[(size_t)(fy + r) * (size_t)w + (size_t)(fx + r)];
                cnt[q] += 1.0;
            }
        /* cumulative mean C over the disc 0 < |f|^2 <= s, stored back into sum[] (populated
           radii only; cnt[s] = 0 marks an empty radius) */
        for (s = 1; s <= smax; ++s) {
            if (cnt[s] == 0.0) continue;
            cs += sum[s];
            cc += cnt[s];
            sum[s] = cs / cc;
        }
        start = (size_t)ceil((double)n / 4.0); /* v = sqrt(n)/2 */
        if (start < 1) start = 1;
        hi = smax;
        for (s = start; s <= smax; ++s)
            if (cnt[s] != 0.0 && sum[s] > 0.5) {
                hi = s;
                break;
            }
        found = 0;
        lo = 0;
        for (s = hi; s-- > 1;)
            if (cnt[s] != 0.0 && sum[s] < 0.1) {
                lo = s;
                found = 1;
                break;
            }
        c = 0.0;
        if (found) { /* v0 = the next populated radius above lo */
            for (s = lo + 1u; s <= smax && cnt[s] == 0.0; ++s) {
            }
            c = sqrt((double)(s <= smax ? s : smax));
        }
        *nu_eff = c / sqrt((double)n);
    }
    if (oscillation) {
        int b, x0 = -1, x1;
        double num = 0.0, den = 0.0;
        res = ss_radial_power(p, r, rad, NULL);
        if (res != SS_OK) {
            ss__free(sum);
            return res;
        }
        for (b = 1; b <= r; ++b)
            if (rad[b] >= 0.98) {
                x0 = b;
                break;
            }
        if (x0 < 0) {
            *oscillation = 0.0;
        } else {
            x1 = x0 + (int)floor(5.0 * sqrt((double)n) + 0.5);
            if (x1 > r) x1 = r;
            for (b = x0; b <= x1; ++b) {
                num += (rad[b] - 1.0) * (rad[b] - 1.0) * b;
                den += b;
            }
            *oscillation = 10.0 * sqrt(num / den);
        }
    }
    ss__free(sum);
    return SS_OK;
}

/* ----- integrands ----- */

static const char *const ss__integrand_names[SS_INT_COUNT] = {"disc", "gaussian", "bilinear",
                                                               "triangle", "step"};

SSDEF const char *ss_integrand_name(ss_integrand f)
{
    if ((int)f < 0 || (int)f >= (int)SS_INT_COUNT) return NULL;
    return ss__integrand_names[f];
}

SSDEF int ss_integrand_reference(ss_integrand f, double *ref)
{
    double g;
    if ((int)f < 0 || (int)f >= (int)SS_INT_COUNT) return SS_ERR_ARG;
    if (!ref) return SS_ERR_NULL;
    switch (f) {
    case SS_INT_DISC: *ref = 0.5; break;
    case SS_INT_GAUSSIAN:
        g = 0.5 * sqrt(SS__PI) * erf(1.0);
        *ref = g * g;
        break;
    case SS_INT_BILINEAR: *ref = 0.25; break;
    case SS_INT_TRIANGLE: *ref = 0.5; break;
    default: *ref = 1.0 / SS__PI; break;
    }
    return SS_OK;
}

SS__INLINE double ss__integrand(ss_integrand f, double x, double y)
{
    switch (f) {
    case SS_INT_DISC: return (x * x + y * y <= 2.0 / SS__PI) ? 1.0 : 0.0;
    case SS_INT_GAUSSIAN: return exp(-(x * x + y * y));
    case SS_INT_BILINEAR: return x * y;
    case SS_INT_TRIANGLE: return (y < x) ? 1.0 : 0.0;
    default: return (x < 1.0 / SS__PI) ? 1.0 : 0.0;
    }
}

SSDEF int ss_integrand_eval(ss_integrand f, double x, double y, double *value)
{
    if ((int)f < 0 || (int)f >= (int)SS_INT_COUNT) return SS_ERR_ARG;
    if (!value) return SS_ERR_NULL;
    *value = ss__integrand(f, x, y);
    return SS_OK;
}

SSDEF int ss_integrate(ss_integrand f, const double *xy, uint32_t n, double *estimate)
{
    ss__ksum s;
    uint32_t i;
    int r;
    if ((int)f < 0 || (int)f >= (int)SS_INT_COUNT) return SS_ERR_ARG;
    if (!estimate) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    ss__kinit(&s);
    for (i = 0; i < n; ++i) ss__kadd(&s, ss__integrand(f, xy[2u * (size_t)i], xy[2u * (size_t)i + 1u]));
    *estimate = ss__kval(&s) / (double)n;
    return SS_OK;
}

#undef SS__PI
