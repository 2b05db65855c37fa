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
    /* on the bits, so that -ffast-math (which may assume no NaN) cannot drop the test:
       [0,1] is +0 .. 0x3ff0000000000000 (1.0), and -0 */
    for (i = 0; i < 2u * (size_t)n; ++i) {
        uint64_t u;
        memcpy(&u, xy + i, sizeof u);
        if (u > ((uint64_t)0x3ff00000u << 32) && u != ((uint64_t)0x80000000u << 32)) return SS_ERR_ARG;
    }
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

/* A record: a merge key k and a payload a. All sorts are stable bottom-up merge sorts over
   contiguous records (sequential memory access, which matters more than the operation count
   once n is past the caches). */
typedef struct ss__rec {
    double k, a;
} ss__rec;

/* Merges sorted runs src[lo..mid) and src[mid..hi) by k into dst[lo..hi), and returns
   sum over right-run elements i of the pair terms with every left-run element j (j earlier in
   the original order):
     mode 0: a_i * min(k_i, k_j)                (the min(u) min(v) kernel, a = u descending)
     mode 1: (a_i - a_j) * |k_i - k_j|          (the |dx| |dy| kernel, a = x ascending)
   From each left element only running sums are needed, so the merge does it in passing. */
static double ss__merge_pairs(const ss__rec *src, ss__rec *dst, uint32_t lo, uint32_t mid,
                              uint32_t hi, int mode)
{
    uint32_t p = lo, q = mid, o = lo, t;
    double c = 0.0, sk = 0.0, sa = 0.0, ska = 0.0, lc = (double)(mid - lo);
    double tk = 0.0, ta = 0.0, tka = 0.0;
    ss__ksum tot;
    ss__kinit(&tot);
    if (mode == 1)
        for (t = lo; t < mid; ++t) {
            tk += src[t].k;
            ta += src[t].a;
            tka += src[t].k * src[t].a;
        }
    while (q < hi) {
        if (p < mid && src[p].k <= src[q].k) { /* left element, below every later right one */
            c += 1.0;
            sk += src[p].k;
            sa += src[p].a;
            ska += src[p].k * src[p].a;
            dst[o++] = src[p++];
        } else {
            double ki = src[q].k, ai = src[q].a;
            if (mode == 0) {
                ss__kadd(&tot, ai * (sk + ki * (lc - c)));
            } else {
                /* below: (ai - aj)(ki - kj); above: (ai - aj)(kj - ki) */
                double lo_t = ai * ki * c - ai * sk - ki * sa + ska;
                double hc = lc - c, hk = tk - sk, ha = ta - sa, hka = tka - ska;
                double hi_t = -(ai * ki * hc - ai * hk - ki * ha + hka);
                ss__kadd(&tot, lo_t + hi_t);
            }
            dst[o++] = src[q++];
        }
    }
    while (p < mid) dst[o++] = src[p++];
    return ss__kval(&tot);
}

/* Sorts r[0..m) by k (stable), tmp holds m records. With mode >= 0 it also returns the sum of
   that mode's pair term over all pairs (j before i in the incoming order), each pair once. */
static double ss__sort_pairs(ss__rec *r, ss__rec *tmp, uint32_t m, int mode)
{
    uint32_t w, i;
    ss__rec *a = r, *b = tmp, *t;
    ss__ksum tot;
    ss__kinit(&tot);
    for (w = 1; w < m; w = (w > m / 2u) ? m : 2u * w) {
        for (i = 0; i < m; i += 2u * w) {
            uint32_t mid = (m - i > w) ? i + w : m, hi = (m - mid > w) ? mid + w : m;
            if (mode >= 0) {
                ss__kadd(&tot, ss__merge_pairs(a, b, i, mid, hi, mode));
            } else {
                uint32_t p = i, q = mid, o = i;
                while (p < mid && q < hi) b[o++] = (a[q].k < a[p].k) ? a[q++] : a[p++];
                while (p < mid) b[o++] = a[p++];
                while (q < hi) b[o++] = a[q++];
            }
        }
        t = a;
        a = b;
        b = t;
    }
    if (a != r) memcpy(r, a, (size_t)m * sizeof *r);
    return ss__kval(&tot);
}

/* sum_{i,j} min(u_i,u_j) min(v_i,v_j), ordered pairs with i = j, for the records r (k = u,
   a = v on entry; clobbered). */
static double ss__pair_minmin(ss__rec *r, ss__rec *tmp, uint32_t m)
{
    uint32_t i;
    ss__ksum diag;
    double off;
    ss__kinit(&diag);
    for (i = 0; i < m; ++i) {
        ss__kadd(&diag, r[i].k * r[i].a);
        r[i].k = -r[i].k; /* sort by u descending */
    }
    ss__sort_pairs(r, tmp, m, -1);
    for (i = 0; i < m; ++i) { /* now merge by v, payload u */
        double u = -r[i].k;
        r[i].k = r[i].a;
        r[i].a = u;
    }
    off = ss__sort_pairs(r, tmp, m, 0);
    return ss__kval(&diag) + 2.0 * off;
}

/* sum_{i,j} min(u_i, u_j) for the keys r[].k (ordered pairs with i = j; clobbers order). */
static double ss__pair_min1(ss__rec *r, ss__rec *tmp, uint32_t m)
{
    uint32_t i;
    ss__ksum tot;
    ss__kinit(&tot);
    ss__sort_pairs(r, tmp, m, -1);
    for (i = 0; i < m; ++i) ss__kadd(&tot, r[i].k * (double)(2u * (m - i) - 1u));
    return ss__kval(&tot);
}

static double ss__disc_l2star_fast(const double *xy, uint32_t n, ss__rec *r, ss__rec *tmp)
{
    uint32_t i;
    ss__ksum s1;
    double dn = (double)n, d2;
    ss__kinit(&s1);
    for (i = 0; i < n; ++i) {
        double x = xy[2u * (size_t)i], y = xy[2u * (size_t)i + 1u];
        ss__kadd(&s1, (1.0 - x * x) * (1.0 - y * y));
        r[i].k = 1.0 - x;
        r[i].a = 1.0 - y;
    }
    d2 = 1.0 / 9.0 - ss__kval(&s1) / (2.0 * dn) + ss__pair_minmin(r, tmp, n) / (dn * dn);
    return sqrt(d2 > 0.0 ? d2 : 0.0);
}

static double ss__disc_centered_fast(const double *xy, uint32_t n, ss__rec *r, ss__rec *tmp)
{
    uint32_t i, m, side, q, ax;
    ss__ksum s1, pair;
    double dn = (double)n;
    ss__kinit(&s1);
    ss__kinit(&pair);
    for (i = 0; i < n; ++i) {
        double a = fabs(xy[2u * (size_t)i] - 0.5), b = fabs(xy[2u * (size_t)i + 1u] - 0.5);
        ss__kadd(&s1, (1.0 + 0.5 * a - 0.5 * a * a) * (1.0 + 0.5 * b - 0.5 * b * b));
    }
    ss__kadd(&pair, dn * dn);
    /* 1D terms: per axis and side of 1/2 (a point at exactly 1/2 has a = 0: either side) */
    for (ax = 0; ax < 2; ++ax)
        for (side = 0; side < 2; ++side) {
            for (m = 0, i = 0; i < n; ++i) {
                double v = xy[2u * (size_t)i + ax];
                if ((v > 0.5) == (side == 1u)) r[m++].k = fabs(v - 0.5);
            }
            ss__kadd(&pair, ss__pair_min1(r, tmp, m));
        }
    for (q = 0; q < 4; ++q) {
        for (m = 0, i = 0; i < n; ++i) {
            double x = xy[2u * (size_t)i], y = xy[2u * (size_t)i + 1u];
            if ((x > 0.5) == ((q & 1u) == 1u) && (y > 0.5) == ((q & 2u) == 2u)) {
                r[m].k = fabs(x - 0.5);
                r[m].a = fabs(y - 0.5);
                ++m;
            }
        }
        ss__kadd(&pair, ss__pair_minmin(r, tmp, m));
    }
    return (13.0 / 12.0) * (13.0 / 12.0) - 2.0 * ss__kval(&s1) / dn + ss__kval(&pair) / (dn * dn);
}

/* For records sorted by k (payload a): sum_{i,j} |k_i - k_j| over ordered pairs, and
   sum_{i,j} |k_i - k_j| (a_i - a_j)^2. */
static void ss__sorted_abs_terms(const ss__rec *r, uint32_t n, double *abs1, double *abs_sq)
{
    uint32_t i;
    ss__ksum t1, t2;
    double c = 0.0, sk = 0.0, sa = 0.0, saa = 0.0, ska = 0.0, skaa = 0.0, dn = (double)n;
    ss__kinit(&t1);
    ss__kinit(&t2);
    for (i = 0; i < n; ++i) {
        double ki = r[i].k, ai = r[i].a;
        ss__kadd(&t1, 2.0 * ki * (2.0 * i - dn + 1.0));
        /* earlier j: (k_i - k_j)(a_i^2 - 2 a_i a_j + a_j^2) */
        ss__kadd(&t2, 2.0 * (ki * (ai * ai * c - 2.0 * ai * sa + saa) -
                             (ai * ai * sk - 2.0 * ai * ska + skaa)));
        c += 1.0;
        sk += ki;
        sa += ai;
        saa += ai * ai;
        ska += ki * ai;
        skaa += ki * ai * ai;
    }
    *abs1 = ss__kval(&t1);
    *abs_sq = ss__kval(&t2);
}

static double ss__disc_wrap_fast(const double *xy, uint32_t n, ss__rec *r, ss__rec *tmp)
{
    uint32_t i;
    ss__ksum mx, my, t;
    double dn = (double)n, mxv, myv, ax, ay, cxy, cyx, b, qx, qy, e;
    double tx = 0.0, ty = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0, sxxyy = 0.0, sxxy = 0.0, sxyy = 0.0;
    ss__kinit(&mx);
    ss__kinit(&my);
    for (i = 0; i < n; ++i) {
        ss__kadd(&mx, xy[2u * (size_t)i]);
        ss__kadd(&my, xy[2u * (size_t)i + 1u]);
    }
    mxv = ss__kval(&mx) / dn;
    myv = ss__kval(&my) / dn;
    for (i = 0; i < n; ++i) { /* centred coordinates: differences are unchanged */
        double x = xy[2u * (size_t)i] - mxv, y = xy[2u * (size_t)i + 1u] - myv;
        tx += x;
        ty += y;
        sxx += x * x;
        syy += y * y;
        sxy += x * y;
        sxxyy += x * x * y * y;
        sxxy += x * x * y;
        sxyy += x * y * y;
        r[i].k = y;
        r[i].a = x;
    }
    /* dx^2: 2n S(x^2) - 2 S(x)^2; dx^2 dy^2: 2n S(x^2y^2) + 2 S(x^2) S(y^2) + 4 S(xy)^2
       - 4 S(x^2 y) S(y) - 4 S(x y^2) S(x) (the centred S(x), S(y) are ~0, kept anyway) */
    qx = 2.0 * dn * sxx - 2.0 * tx * tx;
    qy = 2.0 * dn * syy - 2.0 * ty * ty;
    e = 2.0 * dn * sxxyy + 2.0 * sxx * syy + 4.0 * sxy * sxy - 4.0 * sxxy * ty - 4.0 * sxyy * tx;
    /* by y: |dy| and |dy| dx^2 */
    ss__sort_pairs(r, tmp, n, -1);
    ss__sorted_abs_terms(r, n, &ay, &cyx);
    /* by x: |dx| and |dx| dy^2 */
    for (i = 0; i < n; ++i) {
        double k = r[i].k;
        r[i].k = r[i].a;
        r[i].a = k;
    }
    ss__sort_pairs(r, tmp, n, -1);
    ss__sorted_abs_terms(r, n, &ax, &cxy);
    /* |dx| |dy|: in x order, merge by y */
    for (i = 0; i < n; ++i) {
        double k = r[i].k;
        r[i].k = r[i].a;
        r[i].a = k;
    }
    b = 2.0 * ss__sort_pairs(r, tmp, n, 1);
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
    ss__rec *rec;
    if ((int)kind < 0 || (int)kind > (int)SS_DISC_WRAPAROUND) return SS_ERR_ARG;
    if (!out) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    if ((double)n * (double)(2u * sizeof(ss__rec)) > (double)((size_t)-1)) return SS_ERR_TOO_LARGE;
    rec = (ss__rec *)ss__alloc(2u * (size_t)n * sizeof *rec);
    if (!rec) return SS_ERR_NOMEM;
    if (kind == SS_DISC_L2STAR) *out = ss__disc_l2star_fast(xy, n, rec, rec + n);
    else if (kind == SS_DISC_CENTERED) *out = ss__disc_centered_fast(xy, n, rec, rec + n);
    else *out = ss__disc_wrap_fast(xy, n, rec, rec + n);
    ss__free(rec);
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
    uint32_t g, cells, i, *start, *cell;
    double best = HUGE_VAL, h, *pt;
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
    cell = (uint32_t *)ss__alloc((size_t)n * sizeof *cell);
    pt = (double *)ss__alloc(2u * (size_t)n * sizeof *pt);
    if (!start || !cell || !pt) {
        ss__free(start);
        ss__free(cell);
        ss__free(pt);
        return SS_ERR_NOMEM;
    }
    /* counting sort of the points into cells; pt holds the coordinates in cell order, so the
       search reads neighbouring cells from contiguous memory */
    memset(start, 0, ((size_t)cells + 1u) * sizeof *start);
    for (i = 0; i < n; ++i) {
        uint32_t cx = (uint32_t)(xy[2u * (size_t)i] * (double)g);
        uint32_t cy = (uint32_t)(xy[2u * (size_t)i + 1u] * (double)g);
        cell[i] = (cy < g ? cy : g - 1u) * g + (cx < g ? cx : g - 1u);
        ++start[cell[i] + 1u];
    }
    for (i = 0; i < cells; ++i) start[i + 1u] += start[i];
    for (i = 0; i < n; ++i) {
        uint32_t k = start[cell[i]]++;
        pt[2u * (size_t)k] = xy[2u * (size_t)i];
        pt[2u * (size_t)k + 1u] = xy[2u * (size_t)i + 1u];
    }
    for (i = cells; i > 0; --i) start[i] = start[i - 1u]; /* start[c] was the end of c */
    start[0] = 0;
    /* each pair is measured from its first point in cell order; the rings around a point stop
       once they cannot hold anything closer than the best so far: (ring - 1) h >= best */
    {
        uint32_t c;
        int gi = (int)g;
        for (c = 0; c < cells && best > 0.0; ++c) {
            int cx = (int)(c % g), cy = (int)(c / g);
            uint32_t k;
            for (k = start[c]; k < start[c + 1u]; ++k) {
                double xi = pt[2u * (size_t)k], yi = pt[2u * (size_t)k + 1u];
                int ring;
                for (ring = 0;; ++ring) {
                    int a, b;
                    if (ring >= 1 && (double)(ring - 1) * h >= best) break;
                    if (torus ? (2 * ring - 1 > gi) : (ring > gi)) break;
                    for (b = -ring; b <= ring; ++b) {
                        int step = (b == -ring || b == ring || ring == 0) ? 1 : 2 * ring;
                        for (a = -ring; a <= ring; a += step) {
                            int qx = cx + a, qy = cy + b;
                            uint32_t qc, j;
                            if (torus) {
                                qx = ((qx % gi) + gi) % gi;
                                qy = ((qy % gi) + gi) % gi;
                            } else if (qx < 0 || qy < 0 || qx >= gi || qy >= gi) {
                                continue;
                            }
                            qc = (uint32_t)qy * g + (uint32_t)qx;
                            for (j = start[qc]; j < start[qc + 1u]; ++j) {
                                double dx, dy, d2;
                                if (j <= k) continue;
                                dx = fabs(xi - pt[2u * (size_t)j]);
                                dy = fabs(yi - pt[2u * (size_t)j + 1u]);
                                if (torus) {
                                    if (dx > 0.5) dx = 1.0 - dx;
                                    if (dy > 0.5) dy = 1.0 - dy;
                                }
                                d2 = dx * dx + dy * dy;
                                if (d2 < best * best) best = sqrt(d2);
                            }
                        }
                    }
                }
            }
        }
    }
    ss__free(start);
    ss__free(cell);
    ss__free(pt);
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
