/* ---------------------------------------------------------------------------------------------
   qmc family: declarations (Sobol, Halton, Hammersley)

   Every function writes or returns 32-bit fixed-point coordinates (u / 2^32, in [0,1)); the
   float form is ss_generate's (top 24 bits). The batch forms return n or a negative ss_result
   (SS_ERR_NULL, SS_ERR_COUNT for n = 0, SS_ERR_TOO_LARGE for n > 2^31 - 1, SS_ERR_NOMEM when
   Halton's 17.5 KB of scratch cannot be had, for n > 256); the _at forms
   return SS_OK or SS_ERR_NULL (and SS_ERR_COUNT / SS_ERR_TOO_LARGE for Hammersley's n, i).
   The sequences (Sobol, Halton) are functions of (seed, i) alone: the first n points of a
   longer run are the same points. Hammersley is a point SET that depends on n.
   ------------------------------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_QMC

/* Owen-scrambled Sobol (0,2)-sequence: point i of the sequence of `seed`, any i < 2^32.
   Every aligned block of 2^k points (so every power-of-two prefix) is a (0,k,2)-net. */
SSDEF int ss_sobol_at(uint32_t seed, uint32_t i, uint32_t out[2]);
/* The first n points (what ss_generate(SS_SOBOL, seed, n, ...) gives). */
SSDEF int ss_sobol_u32(uint32_t seed, uint32_t n, uint32_t *xy);
/* The same with the index Owen-shuffled first (Burley 2020): a differently ordered sequence
   whose power-of-two prefixes are still (0,k,2)-nets. */
SSDEF int ss_sobol_shuffled_at(uint32_t seed, uint32_t i, uint32_t out[2]);
SSDEF int ss_sobol_shuffled_u32(uint32_t seed, uint32_t n, uint32_t *xy);

/* Scrambled Halton sequence, bases 2 and 3: point i of the sequence of `seed`, any i. Every
   prefix of 2^a * 3^b points (b <= 15) has exactly one point in each cell of the 2^a x 3^b
   grid, in the fixed-point and in the float output. */
SSDEF int ss_halton_at(uint32_t seed, uint32_t i, uint32_t out[2]);
SSDEF int ss_halton_u32(uint32_t seed, uint32_t n, uint32_t *xy);

/* Scrambled Hammersley set of n points: point i has x in the i-th of n equal columns (on the
   2^-24 grid for n <= 2^24, so floats keep it) and y the Owen-scrambled base-2 radical
   inverse of i. For n = 2^k it is a (0,k,2)-net. Needs i < n. */
SSDEF int ss_hammersley_at(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2]);
SSDEF int ss_hammersley_u32(uint32_t seed, uint32_t n, uint32_t *xy);

#endif /* STRATSAMP_NO_QMC */
