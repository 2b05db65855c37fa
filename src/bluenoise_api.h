/* ---------------------------------------------------------------------------------------------
   bluenoise family: declarations (Poisson disk by dart throwing, Bridson, dart-throw stratified)

   All generation is in 32-bit fixed point with integer geometry: coordinates are uint32_t
   (u / 2^32), distances are compared as exact 64-bit squared integers, so every minimum
   distance below holds exactly on the u32 and double outputs, on every platform. (A float
   output is the u32 rounded down to 24 bits, which can move a pair closer by < 2^-23.5.)
   The domain is [0,1)^2 without wrap-around: distances are plain Euclidean, not toroidal.
   Batch functions return the number of points written or a negative ss_result (and then the
   buffer content is unspecified). Errors: NULL -> SS_ERR_NULL; n or capacity 0 ->
   SS_ERR_COUNT; radius not in (0, 0.5) or NaN, a bad parameter -> SS_ERR_ARG; a radius
   or n beyond the documented limits, or a capacity too small for the set -> SS_ERR_TOO_LARGE;
   scratch allocation failure -> SS_ERR_NOMEM. Details at the implementation.
   ------------------------------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_BLUENOISE

/* Maximal Poisson disk set by dart throwing (Cook 1986) with minimum distance `radius`
   (a pair is never closer than radius; no point of [0,1)^2 on the 2^-32 lattice is farther
   than radius from the set: maximal). radius in [2^-14, 0.5). Writes at most `capacity`
   points; returns the count, or SS_ERR_TOO_LARGE when the set would need more (size the
   buffer with ss_poisson_capacity). Expected O(N) time. */
SSDEF int ss_poisson_u32(uint32_t seed, double radius, uint32_t capacity, uint32_t *xy);
/* Bridson 2007 with Roberts' 2019 candidates: k candidates per active point, on the circle
   just beyond the radius at k equally spaced angles (k in 1..1024; ss_generate uses 12):
   never closer than radius, near-maximal (see the implementation for the measured
   uncovered fraction: about 0.01% at k = 12). Same radius range, capacity rule and return
   as ss_poisson_u32. */
SSDEF int ss_bridson_u32(uint32_t seed, double radius, uint32_t k, uint32_t capacity,
                         uint32_t *xy);
/* An upper bound on the number of points any set with minimum distance radius can have in
   [0,1)^2 (disjoint disks of radius/2 in the square grown by radius/2); 0 on a bad radius. */
SSDEF uint32_t ss_poisson_capacity(double radius);
/* The radius ss_generate(SS_POISSON / SS_BRIDSON, seed, n) starts from (it is exactly a
   multiple of 2^-32): chosen so that the expected maximal count is a little below n.
   0.0 when n is 0 or beyond the limit (2^27). */
SSDEF double ss_poisson_radius(uint32_t n);
SSDEF double ss_bridson_radius(uint32_t n);

/* Dart-throw stratified sampling (the thesis's chapter 4), exactly n points.
   A square lattice of L x L candidate sampling areas (cells of width 1/L) is thinned by dart
   throwing: areas are chosen in a uniformly random order among those still free, and each
   chosen area flags all areas whose lattice distance is below sqrt(exclusion2) steps; the
   first n chosen areas each get one sample, uniform in the central jitter/256 of the area
   (per axis). L is chosen from n so that the maximal set has at least n areas. */
typedef struct ss_dartstrat_params {
    uint32_t exclusion2; /* squared exclusion distance in lattice steps, 1..64 (default 4) */
    uint32_t jitter;     /* extent of the sample inside its area, in 1/256 of the area's
                            width per axis, 1..256 (default 128: the central half) */
} ss_dartstrat_params;
SSDEF void ss_dartstrat_defaults(ss_dartstrat_params *p);
/* Writes exactly n points (n in 1..2^26); p NULL means the defaults. If lattice is not NULL
   it receives L, the lattice resolution used (for ss_dartstrat_bound). */
SSDEF int ss_dartstrat_u32(uint32_t seed, uint32_t n, const ss_dartstrat_params *p,
                           uint32_t *xy, uint32_t *lattice);
/* The guaranteed minimum distance of a set made on an L x L lattice with parameters p, in
   units of the domain (exact: the sqrt of an integer bound, over 2^32); -1 on bad input. */
SSDEF double ss_dartstrat_bound(const ss_dartstrat_params *p, uint32_t lattice);

/* Minimum distance helpers (shared with the analysis functions).
   ss_min_distance_u32: the exact squared minimum distance of n fixed-point points, in units
   of 2^-64 (saturating at UINT64_MAX; UINT64_MAX when n == 1). Expected O(n) for sets that do
   not cluster (grid of about n/2 cells), O(n^2) at worst. SS_ERR_NULL, SS_ERR_COUNT (n == 0),
   SS_ERR_NOMEM. (For doubles, the analysis section's ss_min_distance, plain or toroidal.)
   ss_rho: the relative radius of Lagae & Dutre 2008, min_distance / sqrt(2 / (sqrt(3) n)). */
SSDEF int ss_min_distance_u32(const uint32_t *xy, uint32_t n, uint64_t *d2);
SSDEF double ss_rho(double min_distance, uint32_t n);

#endif /* STRATSAMP_NO_BLUENOISE */
