/* ---------------------------------------------------------------------------------------------
   stratified family: declarations (jittered, N-rooks, multi-jittered, correlated multi-jittered)

   Every function writes or returns 32-bit fixed point (u / 2^32); ss_generate, ss_generate_d
   and ss_generate_u32 give the same points of dimension 0 as floats, doubles and u32.
   Batch functions return the number of points written (nx * ny or n) or a negative ss_result
   and then write nothing; the _at functions return SS_OK or a negative ss_result.
   Errors: NULL pointer -> SS_ERR_NULL; a count of 0 -> SS_ERR_COUNT; a count or grid beyond
   SS__MAX_N = 2^31 - 1 points (or nx * ny overflowing 32 bits), or i >= the count ->
   SS_ERR_TOO_LARGE. The full guarantees are listed at the implementation; in short:
     sampler          guarantee                                     random access  cost
     jittered         one point per cell of nx x ny (row-major)     yes, O(1)      O(n)
     N-rooks          one per 1/n column and per 1/n row            yes, O(1)      O(n)
     multi-jittered   jittered on nx x ny and N-rooks at once       no             O(n)
     CMJ              one per 1/n row, at most one per 1/(m n2)     yes, O(1)      O(n)
                      column, m x n2 bands; multi-jittered when
                      m = floor(sqrt n) divides n
   Exact in u32 and double; in float for strata at most 2^24 across. No memory beyond the
   output, except CMJ's batch (about 8 sqrt(n) bytes, optional).
   Papers: Cook, Porter, Carpenter, "Distributed ray tracing", SIGGRAPH '84 (Computer
   Graphics 18(3)), 1984, and Cook, "Stochastic sampling in computer graphics", ACM TOG 5(1),
   1986 (jittered); McKay, Beckman, Conover, Technometrics 21(2), 1979, and Shirley,
   "Discrepancy as a quality measure for sample distributions", Eurographics '91 (N-rooks);
   Chiu, Shirley, Wang, "Multi-jittered sampling", Graphics Gems IV, 1994, 370-374;
   Kensler, "Correlated Multi-Jittered Sampling", Pixar Technical Memo 13-01, 2013.
   ------------------------------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_STRATIFIED

/* The grid ss_generate uses for SS_JITTERED and SS_MULTIJITTERED: the most square
   factorisation n = nx * ny with nx >= ny and nx - ny minimal (ny is the largest divisor of n
   not above sqrt(n)); a prime n gives n x 1. Returns SS_OK, or SS_ERR_NULL / SS_ERR_COUNT /
   SS_ERR_TOO_LARGE (n > 2^31 - 1). Costs O(sqrt(n)) divisions at worst (primes). */
SSDEF int ss_jittered_grid(uint32_t n, uint32_t *nx, uint32_t *ny);

/* Jittered: one uniform point in each cell of an nx x ny grid (nx columns across x, ny rows
   across y). Point i is in cell (i % nx, i / nx): row-major, x fastest. Writes 2 * nx * ny
   words. ss_jittered_at gives point i of the same set (random access, O(1)). */
SSDEF int ss_jittered_u32(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t *xy);
SSDEF int ss_jittered_at(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t i, uint32_t out[2]);

/* N-rooks (Latin hypercube): exactly one point in each 1/n column and each 1/n row, in a
   random order. ss_nrooks_at gives point i of the same set (random access, O(1) expected). */
SSDEF int ss_nrooks_u32(uint32_t seed, uint32_t n, uint32_t *xy);
SSDEF int ss_nrooks_at(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2]);

/* Multi-jittered (Chiu, Shirley, Wang 1994) on an nx x ny grid: one point per cell of the
   grid and one point per 1/(nx*ny) column and row. Cell order row-major as ss_jittered_u32.
   Batch only (SS_ERR_NO_ACCESS from ss_sample_u32), O(n) time, no memory beyond the output. */
SSDEF int ss_mj_u32(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t *xy);

/* Correlated multi-jittered (Kensler 2013), any n, random access: ss_cmj_at gives point i
   of the n-point set that ss_cmj_u32 writes whole. m = floor(sqrt(n)) columns and
   ceil(n/m) bands; one point per 1/n row always; multi-jittered when m divides n. The batch
   borrows about 8 sqrt(n) bytes of scratch (and works without it). */
SSDEF int ss_cmj_u32(uint32_t seed, uint32_t n, uint32_t *xy);
SSDEF int ss_cmj_at(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2]);

#endif /* STRATSAMP_NO_STRATIFIED */
