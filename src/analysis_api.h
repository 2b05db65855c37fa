/* ---------------------------------------------------------------------------------------------
   analysis family: declarations

   Measures of a 2D point set, in double precision (analysis is not on the generation path, so
   doubles are fine here; every function takes the points as interleaved doubles x0,y0,x1,...,
   which ss_generate_d gives exactly). All of them validate their input and return an
   ss_result; they never write through a NULL pointer. Links with -lm.
   ------------------------------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_ANALYSIS

/* ssgen --stats is available (examples/ssgen.c tests this macro). */
#define SS_HAVE_STATS 1

/* DISCREPANCY, with exactly the conventions of scipy.stats.qmc.discrepancy (d = 2):
     SS_DISC_L2STAR      sqrt of Warnock's L2-star discrepancy (scipy 'L2-star' returns the
                         square root):
                         D*^2 = 1/9 - (1/(2n)) sum_i (1-x_i^2)(1-y_i^2)
                                + (1/n^2) sum_i sum_j (1-max(x_i,x_j))(1-max(y_i,y_j))
     SS_DISC_CENTERED    the SQUARED centered discrepancy of Hickernell 1998 (scipy 'CD'):
                         CD^2 = (13/12)^2 - (2/n) sum_i prod_k (1 + a_ik/2 - a_ik^2/2)
                                + (1/n^2) sum_i sum_j prod_k (1 + a_ik/2 + a_jk/2 - |x_ik-x_jk|/2)
                         with a = |x - 1/2|
     SS_DISC_WRAPAROUND  the SQUARED wrap-around discrepancy (scipy 'WD'):
                         WD^2 = -(4/3)^2 + (1/n^2) sum_i sum_j prod_k (3/2 - d + d^2),
                         d = |x_ik - x_jk|
   Every coordinate must lie in [0,1] (closed, as scipy requires; NaN is refused): otherwise
   SS_ERR_ARG. For n i.i.d. uniform points E[D*^2] = 5/(36n), E[CD^2] = 7/(18n),
   E[WD^2] = 17/(36n). */
typedef enum ss_discrepancy_kind {
    SS_DISC_L2STAR = 0,
    SS_DISC_CENTERED,
    SS_DISC_WRAPAROUND
} ss_discrepancy_kind;

/* ss_discrepancy uses the exact double sum for n <= SS_DISCREPANCY_EXACT_MAX and the
   O(n log n) decomposition above it. The two agree to a few 1e-15 absolute (tested to 1e-10
   relative + 2e-14 absolute): both end in a cancellation against the constant term (16/9 for
   WD^2), which bounds the relative accuracy of a tiny discrepancy in double precision (as it
   does scipy's). */
#define SS_DISCREPANCY_EXACT_MAX 256u
SSDEF int ss_discrepancy(ss_discrepancy_kind kind, const double *xy, uint32_t n, double *out);
/* The direct O(n^2) sum, as scipy computes it. */
SSDEF int ss_discrepancy_exact(ss_discrepancy_kind kind, const double *xy, uint32_t n,
                               double *out);
/* O(n log n) time, O(n) scratch (SS_ERR_NOMEM when STRATSAMP_MALLOC fails). */
SSDEF int ss_discrepancy_fast(ss_discrepancy_kind kind, const double *xy, uint32_t n,
                              double *out);

/* DISTANCE. The smallest distance between two of the n >= 2 points (SS_ERR_COUNT for n < 2):
   Euclidean in the unit square (torus = 0) or on the unit torus (torus != 0, each coordinate
   difference d taken as min(d, 1 - d)). A bucket grid of about sqrt(n) x sqrt(n) cells: O(n)
   expected for spread-out sets (O(n^2) only when nearly all points share one cell). */
SSDEF int ss_min_distance(const double *xy, uint32_t n, int torus, double *out);
/* Lagae and Dutre's relative radius rho = d_min / d_max, d_max = sqrt(2 / (sqrt(3) n)) the
   distance of n points in hexagonal packing on the unit torus (0 for n = 0). Declared here
   and in the blue-noise section (same prototype); defined by whichever is compiled in. */
SSDEF double ss_rho(double min_distance, uint32_t n);

/* SPECTRUM. The periodogram on the integer frequency grid f = (fx, fy), -r <= fx, fy <= r:
     P(f) = |sum_j exp(-2 pi i f . x_j)|^2 / n,
   written to p[(fy + r) * (2r + 1) + (fx + r)], (2r+1)^2 doubles; P(0) = n. For uniform
   random points E[P(f)] = 1 at every f != 0. 1 <= r <= SS_PERIODOGRAM_MAX_R. Cost
   n (r+1)(2r+1) complex multiply-adds (trig recurrences along each frequency axis; the
   half-plane fy < 0 is the mirror image). ss_periodogram_add adds P to p instead, so that
   K sets averaged (Bartlett) is K calls and a division by K. */
#define SS_PERIODOGRAM_MAX_R 2048
SSDEF int ss_periodogram(const double *xy, uint32_t n, int r, double *p);
SSDEF int ss_periodogram_add(const double *xy, uint32_t n, int r, double *p);
/* Radially averaged power and anisotropy (Lagae and Dutre 2008) of a periodogram p of
   half-width r: bin b = 0..r holds the frequencies with b - 1/2 <= |f| < b + 1/2 (bin 0 is the
   DC term alone). mean[b] is the mean of P over the annulus; anisotropy[b] (may be NULL) is
   its unbiased variance over the annulus divided by mean[b]^2 (0 where undefined): linear,
   10 log10 of it is the dB figure; white noise averaged over K periodograms gives about 1/K.
   Each array holds r + 1 doubles. */
SSDEF int ss_radial_power(const double *p, int r, double *mean, double *anisotropy);
/* Heck, Schlomer and Deussen 2013 ("Blue noise sampling with controlled aliasing", ACM TOG
   32(3)) for a periodogram of n-point sets: with C(v) the mean of P over 0 < |f| <= v, scan
   from v = sqrt(n)/2 up to the first v with C(v) > 0.5, then down to the last radius where
   C < 0.1; v0 is the next radius above it (where the low-power disc ends) and
   *nu_eff = (v0 / 2) * (2 / sqrt(n)), so a sqrt(n) x sqrt(n) regular grid gives 1 and white
   noise 0. *oscillation = 10 sqrt(sum_b (mean_b - 1)^2 b / sum_b b) over radial bins b from
   x0, the first bin with mean >= 0.98, to x1 = x0 + 5 sqrt(n) (clamped to r): the discrete
   form of their 10 sqrt(integral (P - 1)^2 v dv / area). Either output pointer may be NULL.
   Scratch of r^2 + 1 doubles. */
SSDEF int ss_spectral_stats(const double *p, int r, uint32_t n, double *nu_eff,
                            double *oscillation);

/* INTEGRATION on test integrands of [0,1)^2 (pmj-cpp's analyze_error.cc, after the PMJ
   slides; see the manual):
     SS_INT_DISC      1 if x^2 + y^2 <= 2/pi (a quarter disc of area 1/2)   ref 1/2
     SS_INT_GAUSSIAN  exp(-(x^2 + y^2))                                     ref (sqrt(pi)/2 erf 1)^2
     SS_INT_BILINEAR  x y                                                   ref 1/4
     SS_INT_TRIANGLE  1 if y < x                                            ref 1/2
     SS_INT_STEP      1 if x < 1/pi                                         ref 1/pi */
typedef enum ss_integrand {
    SS_INT_DISC = 0,
    SS_INT_GAUSSIAN,
    SS_INT_BILINEAR,
    SS_INT_TRIANGLE,
    SS_INT_STEP,
    SS_INT_COUNT
} ss_integrand;
/* "disc", "gaussian", "bilinear", "triangle", "step"; NULL for a value that is not one. */
SSDEF const char *ss_integrand_name(ss_integrand f);
SSDEF int ss_integrand_reference(ss_integrand f, double *ref);
SSDEF int ss_integrand_eval(ss_integrand f, double x, double y, double *value);
/* The Monte Carlo estimate (1/n) sum_i f(x_i, y_i). */
SSDEF int ss_integrate(ss_integrand f, const double *xy, uint32_t n, double *estimate);

#endif /* STRATSAMP_NO_ANALYSIS */
