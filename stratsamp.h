/* stratsamp.h - v0.1 - 2D stochastic sample generators for renderers - public domain or MIT
   (see the end of the file)

   Do this:
      #define STRATSAMP_IMPLEMENTATION
   before you include this file in *one* C or C++ file to create the implementation.

      // i.e. it should look like this:
      #include ...
      #define STRATSAMP_IMPLEMENTATION
      #include "stratsamp.h"

   Every other file just includes "stratsamp.h".

   QUICK START (a complete program; link with -lm)

      #define STRATSAMP_IMPLEMENTATION
      #include "stratsamp.h"
      #include <stdio.h>
      int main(void) {
          float xy[2 * 256];
          int n = ss_generate(SS_PMJ02, 7u, 256, xy);      // seed 7, 256 points
          if (n < 0) { fprintf(stderr, "%s\n", ss_strerror(n)); return 1; }
          for (int i = 0; i < n; ++i)
              printf("%g %g\n", xy[2 * i], xy[2 * i + 1]);  // each coordinate in [0,1)
          return 0;
      }

   USE IN A RENDERER (sample i of pixel (x, y), one 2D slot after another, as floats)

      ss_sampler s;                                     // one per thread
      ss_sampler_init(&s, SS_PMJ02, spp, frame, 0);     // < 0 on bad input
      for (y ...) for (x ...) for (i = 0; i < spp; ++i) {
          float film[2], lens[2], dir[3];
          ss_start_pixel_sample(&s, x, y, i);
          ss_get2f(&s, film);                           // slot 0: position in the pixel
          ss_get2f(&s, lens);                           // slot 1: lens, then light, BSDF...
          ss_hemisphere_cosine(lens, dir);              // warps keep the strata
      }
      ss_sampler_release(&s);

   MANUAL
      1. Options            4. Samplers           7. Limits
      2. The one idea       5. Renderers          8. GPU
      3. Errors             6. Analysis           9. References
                                                 10. Embedded and freestanding
                                                 11. Figures

   CONTENTS (each part opens with an anchor line: grep for the name and its ">>")
      >>api                  declarations: the list of samplers, errors, ss_generate, padding,
                             the renderer sampler, warps, random
      >>api-stratified  >>api-qmc  >>api-progressive  >>api-bluenoise  >>api-analysis
                             each family's declarations
      >>warps                disk, hemisphere, sphere, triangle: inline, in float and double
      >>config               the implementation's configuration (allocator, assert, inline)
      >>core                 the hash, stream keys, conversions, cells, permutations, limits
      >>simd                 block sizes, AVX2 and AVX-512 detection, SS__TWICE, lane helpers
      >>dispatch             the kind tables from SS_KIND_LIST, ss_generate, ss_strerror
      >>padding              padded dimensions: ss_sample_u32, ss_pad_u32
      >>sampler              the renderer sampler's spine (init, start, fill, patterns)
      >>random               independent random
      >>sampler-random       its kernels of the renderer sampler
      >>stratified           the stratified family: one point per cell, row or column
      >>sampler-stratified   their kernels of the renderer sampler
      >>qmc                  the QMC family: scrambled low-discrepancy sequences and nets
      >>sampler-qmc          their kernels of the renderer sampler
      >>progressive          the progressive family: sequences whose every prefix is stratified
      >>sampler-progressive  their kernels of the renderer sampler
      >>distance             the minimum-distance grid and rho (blue noise and analysis)
      >>bluenoise            the blue-noise family: dart throwing, exact minimum distances
      >>sampler-bluenoise    their part of the renderer sampler
      >>analysis             discrepancies, minimum distance, spectra, integrands
      >>licence              MIT or public domain

   1. OPTIONS (define before the implementation include)
      STRATSAMP_STATIC          every function static (private copy per translation unit)
      SSDEF                     linkage of the public functions (default: extern)
      STRATSAMP_ASSERT(x)       your assert (default: assert.h's assert; a trap instruction on
                                bare-metal AVR and Cortex-M and in freestanding builds)
      STRATSAMP_MALLOC(sz)      allocator for the few samplers that need scratch memory;
      STRATSAMP_FREE(p)         define both or neither (default: malloc/free)
      STRATSAMP_MEMCPY(d, s, n) memcpy and memset (default: string.h's; with both given,
      STRATSAMP_MEMSET(d, c, n) string.h is not included)
      STRATSAMP_BLOCK           points per block of the batch loops, a power of two 8..1024
                                (default 256, 128, 64 by family on 64-bit targets, else 16;
                                the largest frame takes 40 to 56 bytes a point of the block;
                                any value gives the same bits)
      STRATSAMP_NO_STRATIFIED   remove a family: the kinds whose family column in
      STRATSAMP_NO_PROGRESSIVE  SS_KIND_LIST names it (section 4 gives each kind's family;
      STRATSAMP_NO_QMC          ssgen --list prints what a build has)
      STRATSAMP_NO_BLUENOISE
      STRATSAMP_NO_ANALYSIS     remove the discrepancy, spectrum and distance functions
      STRATSAMP_NO_SAMPLER      remove the renderer sampler (ss_sampler; the padding and the
                                warps stay)
      STRATSAMP_NO_SIMD         no AVX2 code paths (x86 GCC/Clang pick them at run time; the
                                portable loops give the same bits)
      STRATSAMP_SMALL           1: the short bodies, for the least code: the random, Sobol,
                                Halton and Hammersley batches are loops of their random
                                access (no blocks, no Halton scratch) and ss_generate converts
                                every kind's words in one loop; the same bits, slower batches.
                                0: the fast bodies. Default: 1 when the compiler optimises
                                for size (-Os, -Oz: __OPTIMIZE_SIZE__), else 0
      STRATSAMP_TEST_DARTSTRAT(avx2, scratch, band, rows)
                                for tests only (tests/test_bluenoise.c): a statement at the
                                start of dartstrat's bit-row resolution that may set its
                                locals: avx2 = 0 the portable loops, scratch = 1 the priority
                                list in scratch memory instead of the output buffer, band and
                                rows (a power of two) the window; none of them changes a bit
      STRATSAMP_TEST_BRIDSON_EXACT()
                                for tests only: a statement run each time one of Bridson's
                                AVX2 prefilters leaves a test to exact arithmetic
      Independent random sampling and the core (hash, conversions, ss_generate, padding)
      always stay. A removed kind makes ss_generate return SS_ERR_DISABLED. What each family
      adds to the code: section 11 (FIGURES).

   2. THE ONE IDEA
      Every sampler works in 32-bit fixed point: a coordinate is a uint32_t u meaning u / 2^32.
      Randomness is a counter-based hash of (seed, dimension, index), never a stream that must
      be advanced, so the same bits come out on every platform, compiler and optimisation level
      (no float or double is used on the way to an output bit: -ffast-math, x87, FMA and
      big-endian machines cannot change one), and many samplers give random access to point i.
      Floats and doubles are made only at the edge, by rounding down (float: top 24 bits times
      2^-24; double: u times 2^-32, exact), so no output is ever 1.0. Cells of non-power-of-two
      strata have their lower bound on the 2^-24 grid and their exact upper bound, so a point
      is in its exact cell as u32 and double, and its float rounding stays there too (for at
      most 2^24 strata per axis; a float cannot tell finer strata apart).
      No global mutable state: every function is reentrant and thread-safe.

   3. ERRORS
      Functions that can fail return a negative ss_result (SS_ERR_NULL, SS_ERR_COUNT,
      SS_ERR_TOO_LARGE, SS_ERR_KIND, SS_ERR_DISABLED, SS_ERR_NOMEM, SS_ERR_ARG,
      SS_ERR_NO_ACCESS, SS_ERR_UNSUPPORTED); ss_strerror names each one.
      The caller's buffers after an error, the one rule for every function: nothing outside
      them is ever written, and nothing is leaked. A refused argument (every code except
      SS_ERR_NOMEM, and SS_ERR_TOO_LARGE for a Poisson or Bridson capacity the set outgrows)
      is found before anything is written: the buffers are as they were. After SS_ERR_NOMEM
      or an outgrown capacity their content is unspecified (a generator may have used the
      output buffer as scratch, or written part of a set).

   4. SAMPLERS (ss_generate kind / ssgen name: guarantee; random access; paper), by family:
      the family column of SS_KIND_LIST, whose opt-out removes its kinds
    core (always there)
      SS_RANDOM / random          independent uniform; ss_random_at
    stratified (STRATSAMP_NO_STRATIFIED removes them)
      SS_JITTERED / jittered      one point per cell of the most square nx x ny = n grid
                                  (a prime n gives n x 1); ss_jittered_at; Cook 1986
      SS_NROOKS / nrooks          one per 1/n column and 1/n row; ss_nrooks_at; Shirley 1991
      SS_MULTIJITTERED / mj       jittered and N-rooks at once, any n; batch; Chiu et al. 1994
      SS_CMJ / cmj                one per 1/n row, one per cell of the m x ceil(n/m) bands,
                                  multi-jittered when m = floor(sqrt n) divides n; ss_cmj_at;
                                  Kensler 2013
    qmc (STRATSAMP_NO_QMC)
      SS_HALTON / halton          bases 2, 3, seeded Owen-style scramble; prefixes of 2^a 3^b
                                  points one per cell of 2^a x 3^b (b <= 15); ss_halton_at
      SS_HAMMERSLEY / hammersley  an n-point set: one per 1/n column, 2^k points a (0,k,2)-net;
                                  ss_hammersley_at
      SS_SOBOL / sobol            Owen-scrambled (0,2)-sequence: every power-of-two prefix and
                                  aligned block a (0,k,2)-net; ss_sobol_at, shuffled variant
    progressive (STRATSAMP_NO_PROGRESSIVE)
      SS_PJ / pj                  progressive jittered: every 4^k prefix one per cell of
                                  2^k x 2^k; ss_pj_at in O(log i) (what the GPU builds on)
      SS_PMJ / pmj                PJ plus 1/2^j columns and rows for every 2^j prefix; batch
      SS_PMJ02 / pmj02            every 2^m prefix a (0,m,2)-net; ss_pmj02_at in O(log i)
      SS_PMJ02BN / pmj02bn        PMJ02 under a scramble tree chosen for blue noise over the
                                  first 4096 points: every 2^m prefix a (0,m,2)-net; batch;
                                  a fixed optimisation a call (renderer: best candidate)
    bluenoise (STRATSAMP_NO_BLUENOISE)
      SS_POISSON / poisson        dart throwing, exact minimum distance, maximal; at most n
      SS_BRIDSON / bridson        Bridson's O(N) method, exact minimum distance, near-maximal;
                                  at most n
      SS_DARTSTRAT / dartstrat    the thesis's dart-throw stratified sampler: exactly n points,
                                  minimum distance at least ss_dartstrat_bound
      SS_DARTSTRAT_JITTERED / dartstrat-jittered
                                  jittered and blue noise at once: one point per cell of the
                                  most square nx x ny = n grid, each placed by best candidate
                                  under an exact exclusion floor (minimum distance at least
                                  ss_dartstrat_jittered_bound, rho >= 0.46 on square grids);
                                  batch; Mitchell 1991, the thesis's chapter 4
      The sequences (order SEQ, PRE or IID in SS_KIND_LIST; ss_kind_progressive at run time) are
      prefix-consistent: the first n points of a longer run are the same points. Each
      family's section below states its exact guarantees, cost, random streams and paper.
      Every kind outside the bluenoise family makes each point uniform over the seeds, so an
      estimate from its n points is unbiased (pmj02bn's tree, chosen from the points, to
      within what tests/test_core.c checks). The dart-thrown sets are not uniform: Poisson's
      and Bridson's are denser along the square's edges, dartstrat's follow its lattice and
      dartstrat-jittered's border cells lean outwards, so a small set's estimate carries a
      bias (make bench measures it for every kind: examples/results).

      Adding a sampler touches five places, no more:
        1. its SS_KIND_LIST entry (enum name and value, ssgen name, family, generator,
           access, order, out, limit), which generates its enum value, name, availability,
           limit, every dispatch (ss_generate, padding, ssgen and the scripts, which read
           `ssgen --list`), its GLSL constant and its row of the renderer sampler's table;
        2. its family's code: ss__gen_<fn> (ss__at_<fn> for AT, ss__genf_<fn> for FLOAT, ss__genx_<fn> for ANY)
           with its section comment (guarantee, cost, paper) and its declarations in the
           family's >>api part; its SS__SMP_OPS line in >>sampler-<family> (the renderer
           sampler's choices for it); for a kind with random access, its GLSL twin in
           stratsamp_gl.h's sampler (tests/test_gl.c compares every such kind with the CPU);
        3. its exact properties in tests/test_<family>.c (every other test takes the kinds
           from the header or from `ssgen --list`);
        4. its row in the table above, under its family;
        5. its row in the README's table, in the same place.
      tests/test_source.py checks that both tables name every kind of the list, in this order.

      dartstrat has two resolutions of its dart throw, which give the same set (tested). Bit
      rows decide 64 sites at once, but a site's "earlier neighbour" masks (west, north-west,
      north, north-east) only describe exclusions up to E = exclusion2 = 4, the defaults among
      them; the site-by-site resolution serves every E in 1..64 and costs a priority lookup
      and a branch per neighbour, several times the bit rows' time (section 11). So E <= 4
      runs on bit rows and larger E, which bit rows cannot express, site by site. The bit
      rows have two layouts with the same points (tested): a lattice of up to 62 sites a side
      (n up to about 700: a renderer's pixel) keeps one word a row and is decided in place;
      a larger one sweeps a window of rows in bands.

   5. RENDERERS: ss_sampler (declarations: "THE RENDERER SAMPLER") gives sample i of pixel
      (x, y) slot by slot; every kind works through it (the batch-only ones draw each pixel's
      slot from a pool of the kind's patterns, made once a frame: any loop order is fast).
      Each pixel and slot is a whole spp-point pattern of the kind, with its own seed (the
      random-access kinds) or the pool's (the batch-only kinds), so its strata and nets hold
      per pixel in every slot (its prefixes': below), and two slots pair as independent
      dimensions. What each get guarantees, per pixel and slot:
        2D gets (ss_get2u, ss_get2f, ss_get2d: words, floats, exact doubles): the kind's
          pattern, with every stratum and net of the kind and of its power-of-two prefixes,
          at any spp (the padding's orders map each such prefix onto itself, or for SEQ at
          spp = 2^m onto an aligned block: PADDING); a sequence's other prefixes (Halton's
          of 2^a 3^b points, b >= 1) keep their strata in slot 0 only;
        1D gets (ss_get1u, ss_get1f, ss_get1d): one value per 1/spp interval over a pixel's
          spp samples for every kind but random (independent); for a sequence at spp = 2^m
          every power-of-two prefix too, past spp as well;
        past spp: the sequences continue (progressive rendering: every power-of-two prefix
          of at least spp samples keeps its nets); sets start a new independent pattern every
          spp samples (a round).
      A new frame of an animation: ss_sampler_reseed(&s, frame_seed) (no allocation; the
      same samples as a fresh init). The memory a sampler keeps is taken at init (the
      formula: ss_sampler_buffer_size); ss_sampler_parse reads names such as "sobol+bn".
      SS_SAMPLER_BLUE_NOISE (Sobol, PMJ02, any spp) makes the error of neighbouring pixels
      cancel (screen-space blue noise). Warps (ss_disk_concentric, ss_hemisphere_cosine,
      ...; the _d forms in double) map a 2D sample to disk, hemisphere, sphere and triangle,
      keeping its strata.
      Underneath is the padding (ss_sample_u32 / ss_pad_u32): dimension d of a stream seed is
      the kind's pattern of seed ss_pad_seed(seed, d), its points in an order that pairs the
      dimensions like independent ones (Owen-scrambled by blocks for the sequences, a hashed
      permutation for the sets), as pbrt's PaddedSobol and Cycles do. Dimension 0 keeps the
      kind's own order (raster for jittered): a renderer that gives each sub-pixel a block of
      indices of dimension 0 gets bands, not a filter.

   6. ANALYSIS (declarations: >>api-analysis): measures of any 2D point set, taken as
      interleaved doubles in [0,1] (ss_generate_d gives a kind's points exactly); each
      validates its input and returns an ss_result. ssgen analyse FILE and ssgen converge run
      them on any points file from the shell, examples/python/stratsamp.py on numpy arrays.
      ss_discrepancy(kind, xy, n, &d)   L2-star (the square root), CD and WD (squared): scipy's
                                        qmc.discrepancy methods 'L2-star', 'CD', 'WD' (UTK's
                                        L2 is the L2-star figure, its CenteredL2 the square
                                        root of CD); exact O(n^2) up to 256 points, O(n log n)
                                        above
      ss_discrepancy_exact, _fast       either method alone: O(n^2) (scipy's sum), or
                                        O(n log n) time and O(n) scratch
      ss_min_distance(xy, n, torus, &d) the smallest distance between two points, in the unit
                                        square or on the unit torus; O(n) expected, 18 bytes
                                        of scratch a point (UTK's MinDist)
      ss_rho(d, n)                      Lagae and Dutre's relative radius d / sqrt(2 /
                                        (sqrt(3) n)), ssgen --stats's rho; O(1)
      ss_periodogram, _add              |sum_j exp(-2 pi i f.x_j)|^2 / n for |fx|, |fy| <= r,
                                        n (r+1)(2r+1) complex terms; _add sums sets for a
                                        mean (UTK's Spectrum)
      ss_radial_power(p, r, mean, an)   the radial mean power and anisotropy of a
                                        periodogram; O(r^2) (UTK's RadialSpectrum)
      ss_spectral_stats(p, r, n, ...)   Heck et al.'s effective Nyquist frequency and
                                        oscillation; O(r^2), r^2 + 1 doubles of scratch
      ss_integrate(f, xy, n, &e)        the Monte Carlo estimate of a test integrand (disc,
                                        gaussian, bilinear, triangle, step); O(n); its error
                                        against ss_integrand_reference is what ssgen converge
                                        and make bench average (UTK's integration tests do
                                        the same on their integrands)
      ss_integrand_name, _eval          an integrand's name, its value at (x, y)
      (ss_min_distance_u32, in the blue-noise section, is the distance of fixed-point points.)
      Precision: the points are the same bits everywhere; the analysis is double precision,
      so its values can differ between builds by rounding (x87 extended precision on 32-bit
      x86 without SSE2, FMA contraction, -ffast-math). Measured between x87 and SSE2 builds
      (ssgen --stats, every sampler, n = 100 .. 10^5): minimum distance and rho identical;
      D*^2, CD^2 and WD^2 at most 6e-16 apart (each is a small difference of terms near 1,
      so a tiny discrepancy keeps few exact digits: 1e-6 relative for a CD^2 of 4e-10).

   7. LIMITS
      n: 1 .. 2^31 - 1 points for ss_generate (it returns an int), less where the buffer would
      not be addressable (32-bit machines); Poisson and Bridson up to 2^27, dartstrat 2^26.
      Poisson's practical ceiling is about 2^24 points: 63 bytes of scratch a point (section
      10), taken at the start (too much fails at once), and a time per point that grows with
      n as the darts wait for memory (section 11).
      dartstrat-jittered: any nx x ny up to 2^31 - 1 cells; pmj02bn borrows 102395 bytes of
      scratch for any n (none where size_t has 16 bits: SS_ERR_NOMEM there).
      Random access: any index below 2^32 for the sequences (ss_sobol_at, ss_halton_at,
      ss_pj_at, ss_pmj02_at, ss_random_at), i < n for the sets. Padded dimensions: any 32-bit
      number. Past a limit: SS_ERR_TOO_LARGE. Float output keeps strata up to 2^24 per axis.

   8. GPU: stratsamp_gl.h generates PJ, Sobol and PMJ02 through GLSL (GL 3.3 fragment
      ping-pong or GL 4.3 compute), bit for bit the CPU output, and gives the renderer sampler
      as GLSL for your own shaders (ssgl_sampler_glsl: ss_sampler's bits, every kind with
      random access, both flags).

   9. REFERENCES (full citations in each family's section, except the thesis: here)
      The thesis: Ji-eun Ko, "Efficient and Effective Stratification-Based Technique for
      Stochastic Sampling", thesis, Department of Electrical and Computer Engineering,
      Sungkyunkwan University, undated (its GPU timings are on a GTX 980 Ti, a 2015 card).
      PJ on the GPU: its chapter 3, stratsamp_gl.h; dart-throw stratified sampling: its
      chapter 4, SS_DARTSTRAT. Elsewhere "the thesis" means this one.
      Cook 1986; Chiu, Shirley, Wang 1994; Kensler 2013; Halton 1960; Hammersley 1960;
      Sobol 1967; Owen 1995; Burley 2020; Christensen, Kensler, Kilpatrick 2018; Helmer,
      Christensen, Kensler 2021; Bridson 2007; Roberts 2019; Ebeida et al. 2011; Lagae and
      Dutre 2008; Heck, Schlomer, Deussen 2013; Mitchell 1991; Wei 2008; Ahmed et al. 2016;
      Pharr 2019; Ahmed and Wonka 2021.

   10. EMBEDDED AND FREESTANDING (tested on Cortex-M0, M4 and an ATmega2560: make cross-test)
      Freestanding: define STRATSAMP_MALLOC/FREE, STRATSAMP_ASSERT, STRATSAMP_MEMCPY/MEMSET and
      STRATSAMP_NO_ANALYSIS, and the implementation needs only <stdint.h> and <stddef.h>:
         cc -ffreestanding -nostdinc -isystem "$(cc -print-file-name=include)" ...
      (math.h only comes with the analysis, string.h only without both copy macros, stdlib.h
      only without the allocator macros). The default assert of an AVR or Cortex-M build is
      a trap, so without -DNDEBUG no stdio is linked; define STRATSAMP_ASSERT(x) for your own.
      The bits are those of every other target: no expression depends on the width of int
      (16 bits on AVR) or size_t; sizes that a 16-bit size_t cannot hold are refused
      (SS_ERR_TOO_LARGE or SS_ERR_NOMEM), never wrapped. No function's frame passes 1024
      bytes at -Os with the 32-bit default STRATSAMP_BLOCK = 16 (the stack each kind takes on
      Cortex-M0: section 11). AVR: avr-gcc's GNU dialects (its default, -std=gnu99) keep the
      constant tables in flash (__flash); under -std=c99 they are copied to RAM.
      A 32-bit double (avr-gcc): ss_to_double and ss_generate_d give the float values (the top
      24 bits times 2^-24: never 1.0), ss_poisson_radius, ss_bridson_radius,
      ss_dartstrat_bound and ss_rho are rounded to 24 bits, ss_poisson_u32 and ss_bridson_u32
      take the radius as the float it is; the analysis functions need a 64-bit double and are
      left out there (the header defines STRATSAMP_NO_ANALYSIS itself).
      Scratch (STRATSAMP_MALLOC) per call, n points; every other kind needs none:
         CMJ        4 (m + ceil(n/m)) bytes, m = floor(sqrt n) (optional: works without)
         Halton     0 for n <= 256 (and under STRATSAMP_SMALL), else 8 min(n, 3^7) + 1093 bytes
         PMJ        ss_pmj_scratch_size(n) < 2.25 n + 16 sqrt(n) + 20 bytes (or the caller's)
         Poisson    8 (g + 4)^2 + 8 (g + 1) + 14 g^2 (+ 3 to round to 4 bytes), all taken before
                    the first dart: the grid and one work block of g x g cells of side at most
                    r / sqrt(2), g = max(3, ceil(2^32 / (v + 1))), v = floor(sqrt((d^2 - 1) / 2)),
                    d = r 2^32 for r = ss_poisson_radius(n): about 2.9 cells a point, so 63 n
                    (75 n at n = 64, 64 n at 1024)
         Bridson    the grid 8 (g + 4)^2 + 8 (g + 1), g ~ 1.55 sqrt(n), and 8 n of active list:
                    about 27 n + 110 sqrt(n) + 140, plus 16384 bytes from n = 2048 (a table of
                    the candidates' offsets)
         dartstrat  L ~ 2.3 sqrt(n) lattice rows and a histogram of 4 2^ceil(log2 n) bytes
                    (64 to 2^18). Up to L = 62 (n up to about 700) one word a row: the masks
                    and states 160 (ceil(L/2) + 5) (rows kept by parity), column tables 8 L,
                    two rows of priorities 8 (8 ceil(L/8) + 8), three lists of the most areas
                    a set can choose, 12 bytes for each of ceil(L/2)^2 areas, rounded up to 8
                    areas: 4776 bytes at n = 64. From L = 63 a window of 48 (ceil(L/64) + 2) bytes a row, 128
                    rows from L = 512, else the least power of two >= 2 max(4, L/8) + 4, a bit
                    map of L ceil(L/64) 8 bytes, two rows of priorities 8 (64 ceil(L/64) + 2),
                    10 L + 12: 13272 bytes at 1024, 5.2 n at 10^5
      The heap and stack each kind takes at n = 64 and 1024 on Cortex-M0/M4 and AVR, the code
      size per family and the instructions per point are in examples/results/embedded.md
      (make cross-test measures them: tests/embedded.sh).

   11. FIGURES
      Every measured figure (speed as ratios within one run, errors and convergence, spectra
      and distances, renders, code size, the memory and stack each kind takes on the embedded
      targets, the GPU tables) is in examples/results/README.md, with the command and the
      machine that gave it: `make results` regenerates them in one run (the embedded tables,
      examples/results/embedded.md, come from the cross toolchains and emulators of `make
      cross-test`: its command is in that file). The comments in this file say what and why;
      the bounds, formulas and counts they give are facts of the code.
*/

#ifndef STRATSAMP_H
#define STRATSAMP_H

#define STRATSAMP_VERSION_MAJOR 0
#define STRATSAMP_VERSION_MINOR 1
#define STRATSAMP_VERSION_PATCH 0
#define STRATSAMP_VERSION_STRING "0.1.0"

#include <stddef.h>
#include <stdint.h>

/* The analysis computes in 64-bit double; where double has 32 bits (avr-gcc) it is left out,
   as if STRATSAMP_NO_ANALYSIS had been defined, so the rest builds clean there. */
#if defined(__SIZEOF_DOUBLE__) && __SIZEOF_DOUBLE__ < 8 && !defined(STRATSAMP_NO_ANALYSIS)
#define STRATSAMP_NO_ANALYSIS
#endif
/* A double of 32 bits (avr-gcc's): the double conversions round to float's 24 bits. */
#if defined(__SIZEOF_DOUBLE__) && __SIZEOF_DOUBLE__ < 8
#define SS__DOUBLE32 1
#else
#define SS__DOUBLE32 0
#endif

/* The warps (>>warps) are inline in every translation unit; they copy a float's bits with
   the compiler's builtin, else STRATSAMP_MEMCPY, else string.h's memcpy. */
#if defined(__cplusplus) || (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L)
#define SS__WARPDEF static inline
#elif defined(_MSC_VER)
#define SS__WARPDEF static __inline
#elif defined(__GNUC__)
#define SS__WARPDEF static __inline__
#else
#define SS__WARPDEF static
#endif
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__WCOPY(dst, src, bytes) __builtin_memcpy(dst, src, bytes)
#elif defined(STRATSAMP_MEMCPY)
#define SS__WCOPY(dst, src, bytes) STRATSAMP_MEMCPY(dst, src, bytes)
#else
#include <string.h>
#define SS__WCOPY(dst, src, bytes) memcpy(dst, src, bytes)
#endif

#ifndef SSDEF
#ifdef STRATSAMP_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define SSDEF static __attribute__((unused)) /* a private copy need not use every function */
#else
#define SSDEF static
#endif
#else
#define SSDEF extern
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* >>api ---------------------------------------------------------------------------------------
   Declarations: core
   ------------------------------------------------------------------------------------------- */

/* THE ONE LIST OF SAMPLERS, in ss_kind order. Each entry X(KIND, id, name, family, fn, access,
   order, out, limit) gives the enum value SS_<KIND> = id (its position: stored values and the
   GLSL constants depend on it), the ssgen name, the family whose opt-out macro
   STRATSAMP_NO_<family> removes it (CORE: always there), the batch generator ss__gen_<fn>,
   AT when ss__at_<fn> gives random access to point i (BATCH otherwise), and the order of its
   points, which decides how the padding pairs its dimensions (see PADDING):
     SEQ   a sequence (prefix-consistent, any index) whose every aligned power-of-two block of
           indices keeps the kind's strata: indices permuted within aligned blocks (for n a
           power of two; for other n as PRE);
     PRE   a sequence whose strata hold for its power-of-two prefixes, not for every aligned
           block (PMJ: its blocks keep PJ's grids, its 1/2^j columns and rows only the
           prefixes): indices permuted within [2^k, 2^(k+1)), so every prefix maps onto itself;
     IID   a sequence of independent points: no permutation needed;
     SET   a point set in an order of its own (raster, rows, index): shuffled fully;
     SHUF  a point set already in a hashed order: no permutation needed.
   out is FLOAT when ss__genf_<fn> also writes ss_generate's floats itself (in the same pass,
   while the words are in cache; not under STRATSAMP_SMALL), ANY when ss__genx_<fn>(seed, n,
   xy, fmt) writes the words, the floats or ss_generate_d's doubles itself, a block at a time
   (fmt SS__FMT_U32, _F32, _F64; not under STRATSAMP_SMALL), WORDS when ss_generate and
   ss_generate_d convert the words after the batch.
   limit is the largest n (ss_kind_max_n). The enum, the names, availability, random access,
   the limits, every dispatch, the renderer sampler's table and the GLSL constants are
   generated from it; see "Adding a sampler" in the manual. */
#define SS_KIND_LIST(X)                                                                                              \
    X(RANDOM,              0, "random",            CORE,        random,             AT,    IID,  FLOAT, SS__MAX_N)   \
    X(JITTERED,            1, "jittered",          STRATIFIED,  jittered,           AT,    SET,  FLOAT, SS__MAX_N)   \
    X(NROOKS,              2, "nrooks",            STRATIFIED,  nrooks,             AT,    SHUF, WORDS, SS__MAX_N)   \
    X(MULTIJITTERED,       3, "mj",                STRATIFIED,  mj,                 BATCH, SET,  WORDS, SS__MAX_N)   \
    X(CMJ,                 4, "cmj",               STRATIFIED,  cmj,                AT,    SHUF, WORDS, SS__MAX_N)   \
    X(HALTON,              5, "halton",            QMC,         halton,             AT,    SEQ,  WORDS, SS__MAX_N)   \
    X(HAMMERSLEY,          6, "hammersley",        QMC,         hammersley,         AT,    SET,  ANY,   SS__MAX_N)   \
    X(SOBOL,               7, "sobol",             QMC,         sobol,              AT,    SEQ,  ANY,   SS__MAX_N)   \
    X(PJ,                  8, "pj",                PROGRESSIVE, pj,                 AT,    SEQ,  FLOAT, SS__MAX_N)   \
    X(PMJ,                 9, "pmj",               PROGRESSIVE, pmj,                BATCH, PRE,  WORDS, SS__MAX_N)   \
    X(PMJ02,              10, "pmj02",             PROGRESSIVE, pmj02,              AT,    SEQ,  WORDS, SS__MAX_N)   \
    X(POISSON,            11, "poisson",           BLUENOISE,   poisson,            BATCH, SET,  WORDS, SS__PDISK_NMAX) \
    X(BRIDSON,            12, "bridson",           BLUENOISE,   bridson,            BATCH, SET,  WORDS, SS__PDISK_NMAX) \
    X(DARTSTRAT,          13, "dartstrat",         BLUENOISE,   dartstrat,          BATCH, SET,  WORDS, SS__DART_NMAX) \
    X(DARTSTRAT_JITTERED, 14, "dartstrat-jittered", BLUENOISE,  dartstrat_jittered, BATCH, SET,  WORDS, SS__MAX_N)   \
    X(PMJ02BN,            15, "pmj02bn",           PROGRESSIVE, pmj02bn,            BATCH, SEQ,  WORDS, SS__MAX_N)

typedef enum ss_kind {
#define SS__KIND_ENUM(kind, id, name, family, fn, access, order, out, limit) SS_##kind = id,
    SS_KIND_LIST(SS__KIND_ENUM)
#undef SS__KIND_ENUM
    SS_KIND_COUNT /* the number of kinds, one past the last */
} ss_kind;
/* the ids are the list's positions (every table is indexed by kind): checked here */
enum {
#define SS__KIND_POS(kind, id, name, family, fn, access, order, out, limit) SS__POS_##kind,
    SS_KIND_LIST(SS__KIND_POS)
#undef SS__KIND_POS
    SS__POS_COUNT
};
#define SS__KIND_ID_CHECK(kind, id, name, family, fn, access, order, out, limit) \
    typedef char ss__kind_id_##kind[((int)SS_##kind == (int)SS__POS_##kind && (int)SS__POS_COUNT == (int)SS_KIND_COUNT) ? 1 \
                                                                                          : -1];
SS_KIND_LIST(SS__KIND_ID_CHECK)
#undef SS__KIND_ID_CHECK

typedef enum ss_result {
    SS_OK = 0,
    SS_ERR_NULL = -1,      /* a required pointer is NULL */
    SS_ERR_COUNT = -2,     /* n is 0 (or a count is not positive) */
    SS_ERR_TOO_LARGE = -3, /* n, a grid, an index or a dimension beyond its documented limit */
    SS_ERR_KIND = -4,      /* not an ss_kind */
    SS_ERR_DISABLED = -5,  /* the kind's family was compiled out with STRATSAMP_NO_* */
    SS_ERR_NOMEM = -6,     /* STRATSAMP_MALLOC returned NULL */
    SS_ERR_ARG = -7,       /* another argument out of its domain (e.g. nx * ny != n) */
    SS_ERR_NO_ACCESS = -8, /* the sampler has no random access: generate the whole set */
    SS_ERR_UNSUPPORTED = -9 /* the option does not apply to this kind */
} ss_result;

/* Writes n points as interleaved x,y floats in [0,1) into xy[0 .. 2n-1] and returns how many
   it wrote: exactly n, except SS_POISSON and SS_BRIDSON, which write at most n (the radius
   chosen from n) and return the count. Returns a negative ss_result on bad input (the buffer
   after an error: ERRORS in the manual). The same kind, seed and n give the same bits
   everywhere. */
SSDEF int ss_generate(ss_kind kind, uint32_t seed, uint32_t n, float *xy);
/* The same points as doubles (exactly u / 2^32) and as 32-bit fixed point (u / 2^32). Where
   double has 32 bits (avr-gcc) the doubles are the float values (manual section 10). */
SSDEF int ss_generate_d(ss_kind kind, uint32_t seed, uint32_t n, double *xy);
SSDEF int ss_generate_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t *xy);

SSDEF const char *ss_strerror(int code);
/* The kind's name in SS_KIND_LIST (ssgen's: "sobol", "dartstrat-jittered", ...); NULL for a
   value that is not a kind. */
SSDEF const char *ss_kind_name(ss_kind kind);
/* Looks a name up; returns SS_OK and sets *kind, or SS_ERR_KIND. */
SSDEF int ss_kind_from_name(const char *name, ss_kind *kind);
/* 1 when the kind is compiled in, 0 when its family was opted out or it is not a kind. */
SSDEF int ss_kind_available(ss_kind kind);

/* The counter-based RNG every sampler shares. ss_hash is a 32-bit integer bijection
   (Wellons's lowbias32); ss_key derives the key of one random stream from a seed and a
   dimension number; ss_rand(key, i) is the i-th 32-bit draw of that stream. */
SSDEF uint32_t ss_hash(uint32_t x);
SSDEF uint32_t ss_key(uint32_t seed, uint32_t dim);
SSDEF uint32_t ss_rand(uint32_t key, uint32_t i);

/* Fixed point to float and double by rounding down: never 1.0 (a 32-bit double gets the
   float's value). */
SSDEF float ss_to_float(uint32_t u);
SSDEF double ss_to_double(uint32_t u);

/* Nested uniform (Owen) scrambling of the bits of a 32-bit fraction (Burley 2020, with
   Vegdahl's improved hash): a bijection in which output bit b depends only on input bits
   b..31 and the seed, so it maps every aligned dyadic interval onto one of the same size. */
SSDEF uint32_t ss_owen(uint32_t x, uint32_t seed);
SSDEF uint32_t ss_reverse_bits(uint32_t x);

/* PADDING: independent 2D dimensions for a renderer (pixel, lens, light, BSDF, ...).
   Point i of dimension pair `dim` of a stream `seed` is point j = ss_pad_index(kind, seed, n,
   i, dim) of the n-point pattern that ss_generate gives for the seed ss_pad_seed(seed, dim).
   Dimension 0 keeps the kind's own order (raster for jittered and multi-jittered: a renderer
   that gives each sub-pixel a block of indices of dimension 0 gets bands, not a filter). For
   dim > 0 the order comes from the kind's entry in SS_KIND_LIST:
     SEQ: an Owen scramble of the m = ceil(log2 n) index bits.
       For n = 2^m it maps aligned blocks of 2^k indices onto aligned blocks, so the first 2^k
       points of every dimension are a block of the sequence and nets stay nets; for other n
       it is PRE's scramble, walked to a bijection of [0, n). Indices past n are allowed:
       n <= i < 2^m stay, and from 2^m on every block of 2^m indices is scrambled within
       itself, so every power-of-two prefix of at least 2^m points is exact.
     PRE: the same, with the scramble kept below the index's leading one at every n, so each
       octave [2^k, 2^(k+1)) maps onto itself, and so does every power-of-two prefix (PMJ's
       columns and rows hold for its prefixes, not for every aligned block; a walk to n would
       break up a prefix that an aligned block's scramble sends past n).
     SET: a hashed permutation of [0, n) (Kensler 2013), so that the order of these sets
       (rows, raster, index) does not pair the rows of one dimension with the rows of another.
     IID, SHUF: already in a hashed order, kept.
   Every dimension's n points are the whole pattern (every stratum, net and distance property
   holds), and any two dimensions pair as independently drawn ones would (the tests count the
   cells of a grid that the pairs fill). ss_sample_u32 needs random access (SS_ERR_NO_ACCESS
   otherwise) and i < n, or any i for a sequence (SEQ, PRE, IID); ss_pad_u32 writes the whole
   permuted pattern of one dimension for any kind. ss_sampler (below) is the fast way. */
SSDEF int ss_sample_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t i, uint32_t dim,
                        uint32_t out[2]);
SSDEF int ss_pad_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t dim, uint32_t *xy);
/* The seed of dimension pair dim's pattern, and the permuted index of point i in it. */
SSDEF uint32_t ss_pad_seed(uint32_t seed, uint32_t dim);
SSDEF uint32_t ss_pad_index(ss_kind kind, uint32_t seed, uint32_t n, uint32_t i, uint32_t dim);
/* 1 when kind has random access (ss_sample_u32 works), else 0. */
SSDEF int ss_kind_random_access(ss_kind kind);
/* 1 when kind is a sequence (order SEQ, PRE or IID in SS_KIND_LIST: the first n points of a
   longer run are the same points; ss_sample_u32 and ss_sampler take any index), else 0. */
SSDEF int ss_kind_progressive(ss_kind kind);
/* The largest n that ss_generate takes for kind (2^31 - 1, less for Poisson, Bridson and
   dartstrat: LIMITS in the manual), 0 for a kind compiled out or not a kind; larger n gives
   SS_ERR_TOO_LARGE before anything is allocated. (The buffer must be addressable too: on a
   machine of 32-bit size_t, 2n floats or doubles set a lower bound of their own.) */
SSDEF uint32_t ss_kind_max_n(ss_kind kind);

#ifndef STRATSAMP_NO_SAMPLER
/* THE RENDERER SAMPLER: sample i of pixel (x, y), one dimension after another, as floats.

       ss_sampler s;                                      // plain struct, one per thread
       if (ss_sampler_init(&s, SS_PMJ02, spp, frame_seed, 0) < 0) ...;
       for each pixel (px, py), for i < spp:
           ss_start_pixel_sample(&s, px, py, i);
           float film[2], lens[2];
           ss_get2f(&s, film);                            // slot 0: the pixel jitter
           ss_get2f(&s, lens);                            // slot 1: the lens ...
           float pick = ss_get1f(&s);                     // slot 2: a 1D decision
       ss_sampler_release(&s);                            // (ss_sampler_reseed per frame)

   Each get takes the next dimension slot, in call order: a 2D get (ss_get2u, ss_get2f,
   ss_get2d) the slot's 2D point, a 1D get (ss_get1u, ss_get1f, ss_get1d) the slot as one
   coordinate with 1D strata of its own (below). Pixel seeding is inside: the pattern of
   pixel (px, py) in slot d is the kind's spp-point pattern of its own seed, so every stratum
   and net of the kind, and of its power-of-two prefixes, holds for each pixel in every slot
   (the manual's section 5), and two slots pair as independent ones would (see PADDING).
   Exactly: for a kind with random access, slot d of sample i is
       ss_sample_u32(kind, ss_sampler_pixel_seed(&s, px, py, r), spp, i', d)
   with r = 0, i' = i for the sequences (ss_kind_progressive) and r = i / spp, i' = i % spp for
   the sets; PMJ02 alone takes its digital form instead of ss_pmj02_at's stochastic walk: the
   index j = ss_pad_index of slot d through PMJ02's generator matrices, each axis then
   Owen-scrambled as Sobol's (the Owen seeds of ss_key(ss_pad_seed(seed, d), 0 and 1)). That
   is the same (0,2)-sequence with the same nets (the walk realises an Owen scramble of these
   matrices: Helmer, Christensen, Kensler 2021) at the cost of Sobol instead of O(log i) draws;
   the tests check its nets per pixel and slot directly. PMJ02BN's patterns are its
   best-candidate variation (O(spp), the same nets, weaker blue noise at large spp), not
   ss_pmj02bn_u32's tree, whose fixed optimisation no renderer can pay per pixel and slot. Change the
   seed for every frame of an animation (or every pass that must not repeat the last one's
   samples).
   Indices past spp: for a sequence with random access (SEQ or IID, AT) any index continues
   the pixel's sequence: every power-of-two prefix of at least spp samples (and, for spp a
   power of two, every power-of-two prefix) keeps its strata / nets in every slot, so a
   progressive renderer can go on without a fixed count; spp is only the block the padding is
   tuned for. For a set (and for a BATCH sequence, which has no random access) samples
   r * spp .. r * spp + spp - 1 are round r: a new independent pattern of the pixel.
   Kinds without random access (BATCH) take each pixel's slot from a pool: 2^b patterns of the
   kind per sampler seed and round, b = clamp(16 - ceil(log2 spp), 5, 12) (4096 patterns up to
   16 spp, 1024 at 64, 256 at 256, 32 from 2048 on). The slot's pattern seed c (the one a
   random-access kind takes: ss_pad_seed of the pixel seed) picks the pool's pattern, and the
   slot keeps its own index order, so the slot is still a whole pattern of the kind. Exactly: in
   round r = i / spp, slot d of sample i is point ss_pad_index(kind, ss_sampler_pixel_seed(&s,
   px, py, r), spp, i % spp, d) of the pattern of seed P = ss_sampler_pattern_seed(&s, px, py,
   r, d): ss_generate_u32's points of P (pmj02bn's: above), completed to spp points where the
   set is short (below). A pattern is made when a 2D get first takes a slot that draws it (a
   slot only ever taken as 1D, or past where the pixel's paths end, makes none) and kept until
   reseed: each sampler (each thread's) makes each pool pattern at most once a frame, not one
   pattern a pixel and slot, so in a frame of many more pixel slots per thread than 2^b these
   kinds cost about what the random-access ones do, in any loop order; a smaller frame pays for
   up to 2^b patterns per thread (for Poisson, whose patterns are the dearest, that is most of a
   small frame's time). The price is a correlation: two pixels that draw the same pattern in a
   slot share its points (in different orders, but in slot 0), one pair of pixels in 2^b
   (pbrt-v4's PMJ02BN and Cycles' PMJ tables share a few fixed patterns across the image the
   same way, with a toroidal shift that would break the strata here). Each pattern costs 8 * spp
   + 8 bytes; init takes the whole pool (where that allocation is refused, 32 entries, one a
   slot: the same samples, a slot's pattern made again on each pixel) and the scratch the kind's
   patterns are made in, or the caller's buffer of ss_sampler_init_buffer holds them. No get
   allocates: every kind's working memory is a function of spp, taken at init. Poisson's holds
   its grid, its work block and room for the subdivision levels that outgrow the work block (how
   much those take depends on the darts: a set that would need more than that room, rare, ends
   early, keeping every point, each the radius from the others). Bridson's holds its grid and
   active list; dartstrat's its lattice and three finer ones (the retries of a set that falls
   short, itself rare) with room for the most areas a set can choose (a set still short after
   them keeps every area it chose). Every pattern is otherwise ss_generate's points. Poisson and
   Bridson give fewer than spp points for most seeds (a maximal set of their radius holds about
   spp), and a dartstrat set still short after its retries does too: the missing points come
   from further sets of the same kind, set q = 1, 2, ... of seed ss_hash(P + 0x632be5ab q) for
   the count still missing, until there are spp (after 64 such sets, or an error, independent
   random points), and only then does the index order apply.
   1D gets (the guarantee each gives, per pixel and slot, independent of the other slots):
   random: the slot's x (independent draws). A sequence (order SEQ or PRE) at spp = 2^m: the
   Owen-scrambled radical inverse of the sample index, so every aligned block of 2^j samples
   (every power-of-two prefix, and past spp) has one value in each 1/2^j interval. Every
   other kind, and a sequence at another spp: in round r = i / spp, sample k = i % spp takes
   interval pi(k) of the spp intervals of 1/spp (pi a hashed permutation of the slot and
   round) and a point inside it (exact bounds, the float's too for spp <= 2^24): one value
   in each 1/spp interval per round, as pbrt's stratified sampler gives a 1D dimension.
   With SS_SAMPLER_BLUE_NOISE: the slot's x (its block is a net, so x is stratified). The
   exact steps: ss__sampler_get1; the GLSL twin's ss_sample1u gives the same bits.
   SS_SAMPLER_BLUE_NOISE (Sobol and PMJ02, any spp): screen-space blue-noise error (Ahmed and
   Wonka 2020, as pbrt-v4's ZSobol). Pixels take consecutive blocks of 2^m indices (m =
   ceil(log2 spp): spp rounded up to a power of two, as ZSobol does) of one sequence along a
   Morton curve, Owen-scrambled per slot (a base-2 nested scramble of the whole index: the
   2^k pixels of every aligned 2^(k/2) square take 2^k blocks that form one larger block), so
   each pixel's block is a (0, m, 2)-net in every slot, its first 2^j samples a (0, j, 2)-net
   for every j <= m (what a spp that is not a power of two keeps: every power-of-two prefix,
   not the whole spp), and the errors of neighbouring pixels cancel, which moves the error to
   high screen frequencies. Pixel coordinates wrap at 2^((32 - m) / 2) (8192 for spp = 64).
   Past 2^m the pixel's samples go on progressively (frames: frame f takes samples
   f spp .. (f + 1) spp - 1): block q = s >> m of pixel z's samples is the block of the Morton
   index z ^ q, so every frame at spp = 2^m is a pattern of the same kind (the pixels permuted
   within each aligned square, whose blocks still form one larger block: its error is blue
   noise), and the pixel's first 2^(m + c) samples are the 2^c blocks of an aligned Morton
   group, one (0, m + c, 2)-net: F frames converge like one frame of F spp (make bench
   measures both). Only past 2^((32 - m) & ~1) blocks (2^32 samples, 2^31 for an odd m) does
   a new independent round start. PMJ02 is its digital form here too. */
typedef struct ss_sampler {
    /* Private: set by ss_sampler_init and changed by the functions below; read none of it. */
    uint32_t kind_, spp_, seed_, flags_;
    uint32_t m_;      /* ceil(log2 spp) */
    uint32_t simd_;   /* the AVX2 kernels may run */
    uint32_t how_;    /* how a slot is made (internal) */
    uint32_t hseed_;  /* hashed seed */
    uint32_t gk_;     /* the next slot is gbase_ + gk_ (past the group when gk_ >= 8) */
    uint32_t px_, py_, pr_, pok_; /* the pixel and round of pseed_ (pok_: computed) */
    uint32_t quick_;  /* the inline start may run: 1 with the SEQ index stage, 2 without */
    int (*ff_)(struct ss_sampler *); /* the fill's short way: the kind's AVX2 kernel makes the
                                        whole group (NULL: none) */
    uint32_t pseed_;  /* seed of the current pixel and round */
    uint32_t pidx_;   /* the index within the pattern (blue noise: the round) */
    uint32_t rev_;    /* the reversed index bits the index scrambles start from */
    uint32_t revq_, qk_, ixhow_, jbits_; /* the same for the block number; the index stage */
    uint32_t ctag_;   /* the pixel seed (round) whose slot constants are cached */
    uint32_t cvalid_; /* which groups of them are */
    uint32_t c1valid_; /* which slots' 1D keys (c1_) are */
    uint32_t puse_;   /* PJ: how often each cached group was taken again on the pixel */
    int status_;
    uint32_t gbase_;  /* first slot of grp_ */
    uint32_t lazy_;   /* batch kinds: the lanes of grp_ that hold their slot's index, not its
                         point (its pattern is made when a get takes the lane) */
    uint32_t gend_;   /* the take calls the fill from lane gend_ on: 8, or a lazy lane */
    uint32_t grp_[16];
    float grpf_[16];  /* the same as floats: x of the 8 slots, then their y */
    uint32_t kc_[32];          /* the kind's constants that depend on spp alone */
    uint32_t pw_, padd_;       /* SET kinds: the mask and rotation base of the permutation */
    uint32_t ncache_;          /* batch kinds: pattern entries */
    uint32_t pool_;            /* batch kinds: 1 when the entries hold the whole pool (one an id) */
    void *scr_;                /* batch kinds: the scratch their patterns are made in */
    uint32_t *consts_;         /* slot constants */
    uint32_t *c1_;             /* the 1D gets' keys of the same slots, 3 words a slot */
    uint32_t *qtab_;           /* the inline start's index stage, from the index alone */
    uint32_t *ptab_;           /* jittered, Hammersley: each cached group's index orders, once made */
    uint32_t *cache_;          /* batch kinds: pattern entries */
    void *mem_;                /* what release frees (NULL: the caller's buffer) */
    void *buf_;
    size_t buf_bytes_;
} ss_sampler;

#define SS_SAMPLER_BLUE_NOISE 1u

/* Checks everything: kind (SS_ERR_KIND; SS_ERR_DISABLED when compiled out), spp in
   1 .. 2^24 (SS_ERR_COUNT, SS_ERR_TOO_LARGE), flags (SS_ERR_ARG for an unknown bit;
   SS_ERR_UNSUPPORTED for SS_SAMPLER_BLUE_NOISE with a kind that has no blue-noise form:
   Sobol and PMJ02 have one, at any spp), memory (SS_ERR_NOMEM). Returns
   SS_OK, or the error and leaves a sampler whose gets give 0 (release is still safe). */
SSDEF int ss_sampler_init(ss_sampler *s, ss_kind kind, uint32_t spp, uint32_t seed,
                          unsigned flags);
/* The same in the caller's memory: buf of at least ss_sampler_buffer_size(kind, spp, flags,
   entries) bytes (any alignment) holds everything; a batch-only kind keeps up to `entries`
   patterns there, entries >= 1 (the whole pool of 2^b, section above, when entries >= 2^b;
   fewer: one a slot, slots past them sharing, each use making its pattern again: the same
   samples, slower), as many as the buffer holds. ss_sampler_buffer_size returns 0 on bad
   arguments (a batch kind's entries 0 among them; the other kinds ignore entries); SS_ERR_ARG
   from init when the buffer is too small (for a batch kind: smaller than one entry). ss_sampler_init takes ss_sampler_buffer_size(kind, spp, flags, 2^b)
   less 4 bytes in one allocation (if refused, that of 32 entries; 8 entries where size_t has
   16 bits): for a batch kind 2^b entries of 8 spp + 8 bytes (2^15 (spp + 1) bytes up to
   spp = 16, under 2^19 + 2^15 from there to 2048, 256 (spp + 1) above) and its scratch (PMJ:
   ss_pmj_scratch_size(spp), PMJ02BN: its best-candidate grid, Poisson: its grid, work block
   and 8 g^2 + 2048 bytes for its subdivision (section 10's g), Bridson: its grid, active list
   and table of offsets, dartstrat: its bit rows and lists for the lattice of spp and three
   finer ones; + 16), nothing for the kinds with random access but what follows.
   What a sampler keeps:
   the slot constants of the first 32 slots of the current pixel with their 1D gets' keys
   (1664 bytes, PJ 2304; 8 slots where size_t has 16 bits), and
   where size_t has 32 bits or more, tables that shorten a sample's steps (same bits): 4 spp
   bytes for a sequence at spp = 2^m <= 1024, 64 spp bytes for jittered and Hammersley at
   spp = 2^m, 2 <= spp <= 256 (their orders on the pixel, made once a renderer takes a few
   samples of it in a row). */
SSDEF size_t ss_sampler_buffer_size(ss_kind kind, uint32_t spp, unsigned flags, uint32_t entries);
SSDEF int ss_sampler_init_buffer(ss_sampler *s, ss_kind kind, uint32_t spp, uint32_t seed,
                                 unsigned flags, void *buf, size_t bytes);
/* The 2D gets: the next slot as fixed point (u / 2^32), as floats in [0,1) (the top 24 bits
   of the same words, never 1.0) and as doubles (ss_get2d, below); the 1D gets below. A NULL
   out skips the slot (nothing written); a NULL sampler gives zeros. */
/* (Defined here, inline, so that a renderer's loop pays no call for a get: they read the
   group of 8 slots that ss__sampler_fill, the one call, makes at once. An uninitialised
   sampler's group is zeros that the fill keeps giving.) */
SSDEF void ss__sampler_fill(ss_sampler *s);
SSDEF void ss__sampler_start(ss_sampler *s, uint32_t px, uint32_t py, uint32_t index);
#if defined(__cplusplus) || (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L)
#define SS__GETDEF static inline
#elif defined(_MSC_VER)
#define SS__GETDEF static __inline
#elif defined(__GNUC__)
#define SS__GETDEF static __inline__
#else
#define SS__GETDEF static
#endif
/* The fill is one get in 8: marked rare, so that a compiler keeps the renderer's values in
   registers through the loop and saves them only around the call. */
#if defined(__GNUC__) || defined(__clang__)
#define SS__RARE(c) __builtin_expect(!!(c), 0)
#else
#define SS__RARE(c) (c)
#endif
/* Starts sample `index` of pixel (px, py): the next get is slot 0. Any values; cannot fail.
   (Inline too: the next sample of the same pixel, below spp, of a kind with random access
   needs a few stores; anything else is ss__sampler_start.) */
SS__GETDEF void ss_start_pixel_sample(ss_sampler *s, uint32_t px, uint32_t py, uint32_t index)
{
    if (s && s->quick_ && px == s->px_ && py == s->py_ && index < s->spp_ && s->pr_ == 0u) {
        s->gk_ = 8u;
        s->gbase_ = 0xfffffff8u; /* no group: slot 0 is past it */
        s->pidx_ = index;
        s->ixhow_ = s->quick_ + 2u; /* 3, 4: the index stage still to make (by the fill) */
        return;
    }
    ss__sampler_start(s, px, py, index);
}
/* The next slot's place k in the group (grp_[2k], grp_[2k + 1]; grpf_[k], grpf_[8 + k]),
   which the fill makes when the slot is past the group (or is a batch kind's lane whose
   pattern is not made yet: gend_); the slot is consumed. */
SS__GETDEF uint32_t ss__sampler_take(ss_sampler *s)
{
    uint32_t k = s->gk_;
    if (SS__RARE(k >= s->gend_)) { /* past the group of SS__SMP_G = 8 slots, or a lazy lane */
        ss__sampler_fill(s);
        k = s->gk_;
    }
    s->gk_ = k + 1u;
    return k;
}
SS__GETDEF void ss_get2u(ss_sampler *s, uint32_t out[2])
{
    uint32_t k;
    if (!s) {
        if (out) out[0] = out[1] = 0;
        return;
    }
    k = ss__sampler_take(s);
    if (!out) return; /* the slot is skipped */
    out[0] = s->grp_[2u * k];
    out[1] = s->grp_[2u * k + 1u];
}
SS__GETDEF void ss_get2f(ss_sampler *s, float out[2])
{
    uint32_t k;
    if (!s) {
        if (out) out[0] = out[1] = 0.0f;
        return;
    }
    k = ss__sampler_take(s);
    if (!out) return;
    out[0] = s->grpf_[k]; /* the top 24 bits of grp_'s words: never 1.0 */
    out[1] = (s->grpf_ + 8)[k];
}
/* u / 2^32 as a double, exactly (ss_to_double's value, inline) */
SS__GETDEF double ss__sampler_double(uint32_t u)
{
#if SS__DOUBLE32
    return (double)(u >> 8) * (1.0 / 16777216.0);
#else
    return (double)u * (1.0 / 4294967296.0);
#endif
}
/* The next slot as doubles: exactly its words over 2^32 (where double has 32 bits, the
   floats' values). */
SS__GETDEF void ss_get2d(ss_sampler *s, double out[2])
{
    uint32_t k;
    if (!s) {
        if (out) out[0] = out[1] = 0.0;
        return;
    }
    k = ss__sampler_take(s);
    if (!out) return;
    out[0] = ss__sampler_double(s->grp_[2u * k]);
    out[1] = ss__sampler_double(s->grp_[2u * k + 1u]);
}
/* 1D gets: the next slot as one coordinate with the kind's 1D strata (section 5 of the
   manual: over a pixel's spp samples one value in each 1/spp interval; for a sequence at
   spp = 2^m every power-of-two block of samples; random and blue noise: the slot's x), as a
   word, a float (its top 24 bits, never 1.0) and a double (exact). */
SSDEF uint32_t ss__sampler_get1(ss_sampler *s);
SS__GETDEF uint32_t ss_get1u(ss_sampler *s)
{
    return s ? ss__sampler_get1(s) : 0u;
}
SS__GETDEF float ss_get1f(ss_sampler *s)
{
    return s ? (float)(ss__sampler_get1(s) >> 8) * (1.0f / 16777216.0f) : 0.0f;
}
SS__GETDEF double ss_get1d(ss_sampler *s)
{
    return s ? ss__sampler_double(ss__sampler_get1(s)) : 0.0;
}
/* Frees what init allocated; the sampler is then like a failed one (gets give 0). Safe on a
   released sampler, on one whose init failed, and on a zeroed one (ss_sampler s = {0}, or
   memset): those hold nothing. A sampler is a plain struct, but it may point into itself
   and to its memory: do not copy one (a copy would share the memory and free it twice); make
   a second sampler with init (or reseed one). */
SSDEF void ss_sampler_release(ss_sampler *s);
/* The same samples as a fresh ss_sampler_init with the same kind, spp and flags and this
   seed, without allocating (the memory init took is kept): a renderer's new frame. O(1) for
   the kinds with random access (the batch kinds forget their kept patterns: O(entries), the
   pool's 2^b).
   SS_OK; SS_ERR_NULL; SS_ERR_ARG for a sampler that is not initialised. */
SSDEF int ss_sampler_reseed(ss_sampler *s, uint32_t seed);
/* A sampler's name as users write it: a kind's name (ss_kind_name), then "+bn" for
   SS_SAMPLER_BLUE_NOISE ("sobol", "pmj02+bn"). SS_OK and *kind, *flags set; SS_ERR_NULL;
   SS_ERR_KIND for a name that is no kind, SS_ERR_ARG for a suffix that is no flag (nothing
   written then). Whether the kind takes the flag is ss_sampler_init's to say. */
SSDEF int ss_sampler_parse(const char *name, ss_kind *kind, unsigned *flags);
/* SS_OK, or the first error met since init: SS_ERR_NOMEM when a batch-only kind could not get
   the memory to make a slot's pattern (that pattern was then made of independent random
   points: never a crash, never a point outside [0,1)); SS_ERR_ARG for a sampler that is not
   initialised. Check it after a frame if the kind is batch-only. */
SSDEF int ss_sampler_status(const ss_sampler *s);
/* The seed of pixel (px, py) in round r (see above); without blue noise. (s NULL: the seed
   that a sampler of hashed seed 0 would give; never a crash.) */
SSDEF uint32_t ss_sampler_pixel_seed(const ss_sampler *s, uint32_t px, uint32_t py, uint32_t r);
/* The seed of the pattern that slot d of pixel (px, py) takes in round r: for a batch-only
   kind the seed of its pool pattern (ss_generate's points of that seed; for pmj02bn its
   best-candidate variation, above), for every other kind ss_pad_seed(ss_sampler_pixel_seed(s,
   px, py, r), d); without blue noise. */
SSDEF uint32_t ss_sampler_pattern_seed(const ss_sampler *s, uint32_t px, uint32_t py, uint32_t r,
                                       uint32_t d);

#endif /* STRATSAMP_NO_SAMPLER */

/* WARPS: pure functions of a 2D point u in [0,1)^2 that keep its strata (each maps equal
   areas to equal areas, continuously enough that a stratum stays one piece), with their
   densities. Shirley and Chiu, "A low distortion map between disk and square", JGT 2(3),
   1997 (concentric disk); Malley's method for the cosine hemisphere; Heitz, "A low-distortion
   map between triangle and square", 2019 (triangle). Float in, float out; the _d forms are
   the same maps in double (for a renderer that works in double: ss_get2d's samples, results
   to double precision; where double has 32 bits they are the float maps). A NULL pointer
   makes a warp a no-op. No libm: the sines, cosines and square roots are the header's own. */
/* The unit disk: p inside it (the float form to its rounding: |p| < 1 + 2^-23), density
   1 / pi. */
SS__WARPDEF void ss_disk_concentric(const float u[2], float p[2]);
/* Directions about +z: cosine-weighted (density cos(theta) / pi, through the concentric disk),
   uniform on the hemisphere (1 / (2 pi)) and on the sphere (1 / (4 pi)); unit length. */
SS__WARPDEF void ss_hemisphere_cosine(const float u[2], float dir[3]);
SS__WARPDEF void ss_hemisphere_uniform(const float u[2], float dir[3]);
SS__WARPDEF void ss_sphere_uniform(const float u[2], float dir[3]);
/* Barycentric (b0, b1) of a uniform point of a triangle (b2 = 1 - b0 - b1), density 1 / area. */
SS__WARPDEF void ss_triangle_uniform(const float u[2], float bary[2]);
SS__WARPDEF float ss_disk_concentric_pdf(void);
SS__WARPDEF float ss_hemisphere_cosine_pdf(float cos_theta);
SS__WARPDEF float ss_hemisphere_uniform_pdf(void);
SS__WARPDEF float ss_sphere_uniform_pdf(void);
SS__WARPDEF void ss_disk_concentric_d(const double u[2], double p[2]);
SS__WARPDEF void ss_hemisphere_cosine_d(const double u[2], double dir[3]);
SS__WARPDEF void ss_hemisphere_uniform_d(const double u[2], double dir[3]);
SS__WARPDEF void ss_sphere_uniform_d(const double u[2], double dir[3]);
SS__WARPDEF void ss_triangle_uniform_d(const double u[2], double bary[2]);
SS__WARPDEF double ss_disk_concentric_pdf_d(void);
SS__WARPDEF double ss_hemisphere_cosine_pdf_d(double cos_theta);
SS__WARPDEF double ss_hemisphere_uniform_pdf_d(void);
SS__WARPDEF double ss_sphere_uniform_pdf_d(void);

/* Independent random sampling: point i of the set (seed) alone (any i; SS_OK, or SS_ERR_NULL),
   and n points in a batch. */
SSDEF int ss_random_at(uint32_t seed, uint32_t i, uint32_t out[2]);
SSDEF int ss_random_u32(uint32_t seed, uint32_t n, uint32_t *xy);

/* Family declarations follow, one block per family. */
/* >>api-stratified ----------------------------------------------------------------------------
   stratified family: declarations (jittered, N-rooks, multi-jittered, correlated multi-jittered)

   Every function writes or returns 32-bit fixed point (u / 2^32); ss_generate, ss_generate_d
   and ss_generate_u32 give the same points of dimension 0 as floats, doubles and u32.
   Batch functions return the number of points written (nx * ny or n) or a negative ss_result
   and then write nothing (ERRORS in the manual); the _at functions return SS_OK or a
   negative ss_result.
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
/* >>api-qmc -----------------------------------------------------------------------------------
   qmc family: declarations (Sobol, Halton, Hammersley)

   Every function writes or returns 32-bit fixed-point coordinates (u / 2^32, in [0,1)); the
   float form is ss_generate's (top 24 bits). The batch forms return n or a negative ss_result
   (SS_ERR_NULL, SS_ERR_COUNT for n = 0, SS_ERR_TOO_LARGE for n > 2^31 - 1, SS_ERR_NOMEM when
   Halton's scratch of 8 min(n, 3^7) + 1093 bytes cannot be had, for n > 256 without
   STRATSAMP_SMALL); the _at forms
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
/* >>api-progressive ---------------------------------------------------------------------------
   progressive family: declarations

   Progressive sequences: the first n points of a longer run are the same n points, for every
   n, so a renderer can stop at any count. All three write 32-bit fixed point (u / 2^32);
   ss_generate / ss_generate_d give the same points as float / double. See the section
   comment of the implementation for the guarantees, the papers, the cost and the dims.
   ------------------------------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_PROGRESSIVE

/* PJ, progressive jittered (Christensen, Kensler, Kilpatrick 2018). Every prefix of 4^k points
   has one point in each cell of the 2^k x 2^k grid, and every prefix of 2 * 4^k points one in
   each cell of the 2^(k+1) x 2^k and of the 2^k x 2^(k+1) grids.
   ss_pj_u32 writes points 0 .. n-1 (1 <= n <= 2^31-1) as x,y pairs; ss_pj_at gives point i
   alone (any i < 2^32) in O(log i) time, the same bits as the batch. */
SSDEF int ss_pj_u32(uint32_t seed, uint32_t n, uint32_t *xy);
SSDEF int ss_pj_at(uint32_t seed, uint32_t i, uint32_t out[2]);

/* PMJ, progressive multi-jittered (same paper): PJ's 2D strata, and in addition every prefix
   of 2^j points has one point in each of the 2^j columns and in each of the 2^j rows.
   Batch only; it needs scratch memory. ss_pmj_u32 allocates it (STRATSAMP_MALLOC; returns
   SS_ERR_NOMEM when that fails); ss_pmj_u32_scratch uses the caller's buffer of at least
   ss_pmj_scratch_size(n) bytes (any alignment; SS_ERR_ARG when it is too small), below
   2.25 * n + 16 * sqrt(n) + 20 bytes; ss_pmj_scratch_size returns 0 for n = 0 or n > 2^31-1. */
SSDEF int ss_pmj_u32(uint32_t seed, uint32_t n, uint32_t *xy);
SSDEF size_t ss_pmj_scratch_size(uint32_t n);
SSDEF int ss_pmj_u32_scratch(uint32_t seed, uint32_t n, uint32_t *xy, void *scratch,
                             size_t scratch_bytes);

/* PMJ02, progressive multi-jittered (0,2) (same paper; generated by the method of Helmer,
   Christensen, Kensler 2021): every prefix of 2^m points is a (0,m,2)-net in base 2, one point
   in each elementary interval of every shape 2^a x 2^b with a + b = m (which contains PMJ's
   columns and rows and PJ's grids); it also follows PJ's subquadrant rule, with c = 0.
   ss_pmj02_u32 writes points 0 .. n-1 in O(n); ss_pmj02_at gives point i alone (any
   i < 2^32) in O(log i), the same bits as the batch. */
SSDEF int ss_pmj02_u32(uint32_t seed, uint32_t n, uint32_t *xy);
SSDEF int ss_pmj02_at(uint32_t seed, uint32_t i, uint32_t out[2]);

/* PMJ02BN: PMJ02 with blue noise, generated: PMJ02's (0,2)-sequence under a nested (Owen)
   scramble whose flips on the top 11 digits of each axis are chosen, per seed, for blue noise
   over the prefixes of 4, 16, ..., 4096 points (greedy energy descent, then a repair of close
   pairs); so every prefix of 2^m points is a (0,m,2)-net and the sequence is prefix-consistent.
   Batch only (no random access). Cost: a fixed optimisation of the first 4096 points whatever
   n, then O(n); scratch of SS__PMJ02BN_BYTES + 3 = 102395 bytes for any n, from
   STRATSAMP_MALLOC or the caller (ss_pmj02bn_u32_scratch, any alignment, SS_ERR_ARG when too
   small; ss_pmj02bn_scratch_size returns 0 for n = 0, n > 2^31 - 1, and where size_t has 16
   bits, where both calls give SS_ERR_NOMEM). ss_sampler's pmj02bn patterns, one per pixel and
   slot, are the best-candidate variation instead (see the section). */
SSDEF int ss_pmj02bn_u32(uint32_t seed, uint32_t n, uint32_t *xy);
SSDEF size_t ss_pmj02bn_scratch_size(uint32_t n);
SSDEF int ss_pmj02bn_u32_scratch(uint32_t seed, uint32_t n, uint32_t *xy, void *scratch,
                                 size_t scratch_bytes);

#endif /* STRATSAMP_NO_PROGRESSIVE */
/* >>api-bluenoise -----------------------------------------------------------------------------
   bluenoise family: declarations (Poisson disk by dart throwing, Bridson, dart-throw stratified)

   All generation is in 32-bit fixed point with integer geometry: coordinates are uint32_t
   (u / 2^32), distances are compared as exact 64-bit squared integers, so every minimum
   distance below holds exactly on the u32 and double outputs, on every platform. (A float
   output is the u32 rounded down to 24 bits, which can move a pair closer by < 2^-23.5.)
   The domain is [0,1)^2 without wrap-around: distances are plain Euclidean, not toroidal.
   Batch functions return the number of points written or a negative ss_result (the buffer
   after an error: ERRORS in the manual). Errors: NULL -> SS_ERR_NULL; n or capacity 0 ->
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
   never closer than radius, near-maximal (see the implementation; the uncovered fraction is
   measured in section 11). Same radius range, capacity rule and return as ss_poisson_u32. */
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
   (per axis), written in raster order of the areas (row by row). L is chosen from n so that
   the maximal set has at least n areas. Expected O(n) time; exclusion2 <= 4 (the defaults)
   is the fast path (bit rows), larger values resolve site by site at several times the
   cost (section 11). */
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

/* Dart-throw jittered sampling: exactly one point in each cell of the nx x ny grid (nx columns
   across x, ny rows across y), point i in cell (i % nx, i / nx) as ss_jittered_u32, each
   placed by best candidate among positions of its cell (Mitchell 1991) with an exclusion floor
   (dart throwing), so that the set is jittered and blue noise at once; see the implementation.
   ss_generate(SS_DARTSTRAT_JITTERED, seed, n) uses the grid of ss_jittered_grid(n). Any nx, ny
   with nx * ny <= 2^31 - 1. Expected O(n) time, no memory beyond the output. */
SSDEF int ss_dartstrat_jittered_u32(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t *xy);
/* The guaranteed minimum distance of every nx x ny set (exact on the u32 and double outputs):
   127/256 of the narrowest cell side less 2^-24 (less 2^-32 past 2^24 cells on the axis);
   -1 on a bad grid. */
SSDEF double ss_dartstrat_jittered_bound(uint32_t nx, uint32_t ny);

/* Minimum distance helpers (shared with the analysis functions).
   ss_min_distance_u32: the exact squared minimum distance of n fixed-point points, in units
   of 2^-64 (saturating at UINT64_MAX; UINT64_MAX when n == 1). Expected O(n) for sets that do
   not cluster (grid of about n/2 cells), O(n^2) at worst. SS_ERR_NULL, SS_ERR_COUNT (n == 0),
   SS_ERR_NOMEM. (For doubles, the analysis section's ss_min_distance, plain or toroidal.) */
SSDEF int ss_min_distance_u32(const uint32_t *xy, uint32_t n, uint64_t *d2);

#endif /* STRATSAMP_NO_BLUENOISE */
#if !defined(STRATSAMP_NO_BLUENOISE) || !defined(STRATSAMP_NO_ANALYSIS)
/* Lagae and Dutre's relative radius rho = d_min / d_max, d_max = sqrt(2 / (sqrt(3) n)) the
   distance of n points in hexagonal packing on the unit torus (0 for n = 0); with the
   blue-noise family or the analysis family (it needs no libm). */
SSDEF double ss_rho(double min_distance, uint32_t n);
#endif
/* >>api-analysis ------------------------------------------------------------------------------
   analysis family: declarations

   Measures of a 2D point set, in double precision (analysis is not on the generation path, so
   doubles are fine here; every function takes the points as interleaved doubles x0,y0,x1,...,
   which ss_generate_d gives exactly). All of them validate their input and return an
   ss_result; they never write through a NULL pointer. Links with -lm.
   ------------------------------------------------------------------------------------------- */
#ifndef STRATSAMP_NO_ANALYSIS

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
   difference d taken as min(d, 1 - d)). The bucket grid of ss_min_distance_u32 (about n/2
   cells; 18 bytes of scratch a point): O(n) expected for spread-out sets (O(n^2) only when
   nearly all points share a few cells). */
SSDEF int ss_min_distance(const double *xy, uint32_t n, int torus, double *out);
/* (ss_rho, the relative radius, is declared above the blue-noise and analysis sections.) */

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
   Each array holds r + 1 doubles. A NaN or infinite value in p: SS_ERR_ARG. */
SSDEF int ss_radial_power(const double *p, int r, double *mean, double *anisotropy);
/* Heck, Schlomer and Deussen 2013 ("Blue noise sampling with controlled aliasing", ACM TOG
   32(3)) for a periodogram of n-point sets: with C(v) the mean of P over 0 < |f| <= v, scan
   from v = sqrt(n)/2 up to the first v with C(v) > 0.5, then down to the last radius where
   C < 0.1; v0 is the next radius above it (where the low-power disc ends) and
   *nu_eff = (v0 / 2) * (2 / sqrt(n)), so a sqrt(n) x sqrt(n) regular grid gives 1 and white
   noise 0. *oscillation = 10 sqrt(sum_b (mean_b - 1)^2 b / sum_b b) over radial bins b from
   x0, the first bin with mean >= 0.98, to x1 = x0 + 5 sqrt(n) (clamped to r): the discrete
   form of their 10 sqrt(integral (P - 1)^2 v dv / area). Either output pointer may be NULL.
   Scratch of r^2 + 1 doubles. A NaN or infinite value in p: SS_ERR_ARG. */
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
/* f at (x, y); x and y in [0,1] (SS_ERR_ARG otherwise, NaN included). */
SSDEF int ss_integrand_eval(ss_integrand f, double x, double y, double *value);
/* The Monte Carlo estimate (1/n) sum_i f(x_i, y_i). */
SSDEF int ss_integrate(ss_integrand f, const double *xy, uint32_t n, double *estimate);

#endif /* STRATSAMP_NO_ANALYSIS */

/* >>warps -------------------------------------------------------------------------------------
   Warps: defined here, with the declarations and inline, so that a build pays only for the
   warps it calls (a Cortex-M0 firmware that never warps, nor in double, carries none of them).
   ------------------------------------------------------------------------------------------- */

/* Sine and cosine of t in [-pi/4, pi/4] and a square root, the warps' only functions (no
   libm). Float: Taylor terms to t^9 and t^10 (errors below 2e-9 and 3e-8, under the float
   rounding of the result). Double: to t^17 and t^18 (below 1e-19 and 2e-18). */
SS__WARPDEF float ss__sin_f(float t)
{
    float t2 = t * t;
    return t + t * t2 * (-1.0f / 6.0f +
                         t2 * (1.0f / 120.0f + t2 * (-1.0f / 5040.0f + t2 * (1.0f / 362880.0f))));
}

SS__WARPDEF float ss__cos_f(float t)
{
    float t2 = t * t;
    return 1.0f + t2 * (-0.5f + t2 * (1.0f / 24.0f +
                                      t2 * (-1.0f / 720.0f + t2 * (1.0f / 40320.0f))));
}

SS__WARPDEF double ss__sin_d(double t)
{
    double t2 = t * t, p = 1.0 / 355687428096000.0; /* 1 / 17! */
    p = 1.0 / 1307674368000.0 - t2 * p;
    p = 1.0 / 6227020800.0 - t2 * p;
    p = 1.0 / 39916800.0 - t2 * p;
    p = 1.0 / 362880.0 - t2 * p;
    p = 1.0 / 5040.0 - t2 * p;
    p = 1.0 / 120.0 - t2 * p;
    p = 1.0 / 6.0 - t2 * p;
    return t - t * t2 * p;
}

SS__WARPDEF double ss__cos_d(double t)
{
    double t2 = t * t, p = 1.0 / 6402373705728000.0; /* 1 / 18! */
    p = 1.0 / 20922789888000.0 - t2 * p;
    p = 1.0 / 87178291200.0 - t2 * p;
    p = 1.0 / 479001600.0 - t2 * p;
    p = 1.0 / 3628800.0 - t2 * p;
    p = 1.0 / 40320.0 - t2 * p;
    p = 1.0 / 720.0 - t2 * p;
    p = 1.0 / 24.0 - t2 * p;
    p = 0.5 - t2 * p;
    return 1.0 - t2 * p;
}

/* sqrt(x) for x >= 0: the exponent halved in the bits as a first guess (within 1/25), then
   Newton steps (quadratic: 6e-4, 2e-7, then float's rounding after three; double's after
   five). */
SS__WARPDEF float ss__sqrt_f(float x)
{
    uint32_t b;
    float g;
    if (!(x > 1e-30f)) return 0.0f; /* also NaN */
    if (!(x < 1e30f)) return x;
    SS__WCOPY(&b, &x, sizeof b);
    b = 0x1fbd1df5u + (b >> 1);
    SS__WCOPY(&g, &b, sizeof g);
    g = 0.5f * (g + x / g);
    g = 0.5f * (g + x / g);
    g = 0.5f * (g + x / g);
    return g;
}

SS__WARPDEF double ss__sqrt_d(double x)
{
#if SS__DOUBLE32
    return (double)ss__sqrt_f((float)x);
#else
    uint64_t b;
    double g;
    int k;
    if (!(x > 1e-300)) return 0.0; /* also NaN */
    if (!(x < 1e300)) return x;
    SS__WCOPY(&b, &x, sizeof b);
    b = (((uint64_t)0x1ff7a3beu << 32) | 0xa91d9b1bu) + (b >> 1);
    SS__WCOPY(&g, &b, sizeof g);
    for (k = 0; k < 5; ++k) g = 0.5 * (g + x / g);
    return g;
#endif
}

/* The warps, one body for float (suffix f, the public names as they are) and double (suffix
   d, the names with _d): ty the type, K(x) a literal of the type, sf the helpers' suffix. */
#define SS__WARP_NAME_f(name) name
#define SS__WARP_NAME_d(name) name##_d
#define SS__WARP_K_f(x) x##f
#define SS__WARP_K_d(x) x
#define SS__WARPS(ty, sf)                                                                          \
    /* cos and sin of 2 pi u, u in [0, 1): the octant and a reduced angle in [-pi/4, pi/4] */      \
    SS__WARPDEF void ss__cos_sin_turn_##sf(ty u, ty *c, ty *s)                                     \
    {                                                                                              \
        ty q = u * SS__WARP_K_##sf(4.0), t;                                                        \
        int k = (int)(q + SS__WARP_K_##sf(0.5)); /* nearest quarter turn, 0..4 */                  \
        ty cs, sn;                                                                                 \
        t = (q - (ty)k) * SS__WARP_K_##sf(1.5707963267948966);                                     \
        cs = ss__cos_##sf(t);                                                                      \
        sn = ss__sin_##sf(t);                                                                      \
        if (k & 1) { /* a quarter turn: (cos, sin) -> (-sin, cos) */                               \
            t = cs;                                                                                \
            cs = -sn;                                                                              \
            sn = t;                                                                                \
        }                                                                                          \
        if (k & 2) { /* a half turn */                                                             \
            cs = -cs;                                                                              \
            sn = -sn;                                                                              \
        }                                                                                          \
        *c = cs;                                                                                   \
        *s = sn;                                                                                   \
    }                                                                                              \
    SS__WARPDEF void SS__WARP_NAME_##sf(ss_disk_concentric)(const ty u[2], ty p[2])                \
    {                                                                                              \
        ty a, b, r, t;                                                                             \
        if (!u || !p) return;                                                                      \
        a = SS__WARP_K_##sf(2.0) * u[0] - SS__WARP_K_##sf(1.0);                                    \
        b = SS__WARP_K_##sf(2.0) * u[1] - SS__WARP_K_##sf(1.0);                                    \
        if (a == SS__WARP_K_##sf(0.0) && b == SS__WARP_K_##sf(0.0)) {                              \
            p[0] = p[1] = SS__WARP_K_##sf(0.0);                                                    \
            return;                                                                                \
        }                                                                                          \
        if (a * a > b * b) { /* the wedge |b| < |a|: angle (pi/4) b/a */                           \
            r = a;                                                                                 \
            t = SS__WARP_K_##sf(0.78539816339744831) * (b / a);                                    \
            p[0] = r * ss__cos_##sf(t);                                                            \
            p[1] = r * ss__sin_##sf(t);                                                            \
        } else { /* angle pi/2 - (pi/4) a/b: cos and sin swap */                                   \
            r = b;                                                                                 \
            t = SS__WARP_K_##sf(0.78539816339744831) * (a / b);                                    \
            p[0] = r * ss__sin_##sf(t);                                                            \
            p[1] = r * ss__cos_##sf(t);                                                            \
        }                                                                                          \
    }                                                                                              \
    SS__WARPDEF void SS__WARP_NAME_##sf(ss_hemisphere_cosine)(const ty u[2], ty dir[3])            \
    {                                                                                              \
        ty p[2], z2;                                                                               \
        if (!u || !dir) return;                                                                    \
        SS__WARP_NAME_##sf(ss_disk_concentric)(u, p);                                              \
        z2 = SS__WARP_K_##sf(1.0) - p[0] * p[0] - p[1] * p[1];                                     \
        dir[0] = p[0];                                                                             \
        dir[1] = p[1];                                                                             \
        dir[2] = ss__sqrt_##sf(z2 > SS__WARP_K_##sf(0.0) ? z2 : SS__WARP_K_##sf(0.0));             \
    }                                                                                              \
    /* the unit direction of height z and azimuth 2 pi t (z uniform: Archimedes, equal heights     \
       have equal areas) */                                                                        \
    SS__WARPDEF void ss__dir_zt_##sf(ty z, ty t, ty dir[3])                                        \
    {                                                                                              \
        ty r2 = SS__WARP_K_##sf(1.0) - z * z, c, s;                                                \
        ty r = ss__sqrt_##sf(r2 > SS__WARP_K_##sf(0.0) ? r2 : SS__WARP_K_##sf(0.0));               \
        ss__cos_sin_turn_##sf(t, &c, &s);                                                          \
        dir[0] = r * c;                                                                            \
        dir[1] = r * s;                                                                            \
        dir[2] = z;                                                                                \
    }                                                                                              \
    SS__WARPDEF void SS__WARP_NAME_##sf(ss_hemisphere_uniform)(const ty u[2], ty dir[3])           \
    {                                                                                              \
        if (u && dir) ss__dir_zt_##sf(u[0], u[1], dir);                                            \
    }                                                                                              \
    SS__WARPDEF void SS__WARP_NAME_##sf(ss_sphere_uniform)(const ty u[2], ty dir[3])               \
    {                                                                                              \
        if (u && dir) ss__dir_zt_##sf(SS__WARP_K_##sf(1.0) - SS__WARP_K_##sf(2.0) * u[0], u[1], dir); \
    }                                                                                              \
    /* Heitz 2019: the half of the square above the diagonal is sheared onto the triangle by       \
       halving x, the other half by halving y; both maps have Jacobian 1/2 (equal areas) */        \
    SS__WARPDEF void SS__WARP_NAME_##sf(ss_triangle_uniform)(const ty u[2], ty bary[2])            \
    {                                                                                              \
        ty b0, b1;                                                                                 \
        if (!u || !bary) return;                                                                   \
        b0 = u[0];                                                                                 \
        b1 = u[1];                                                                                 \
        if (b1 > b0) {                                                                             \
            b0 *= SS__WARP_K_##sf(0.5);                                                            \
            b1 -= b0;                                                                              \
        } else {                                                                                   \
            b1 *= SS__WARP_K_##sf(0.5);                                                            \
            b0 -= b1;                                                                              \
        }                                                                                          \
        bary[0] = b0;                                                                              \
        bary[1] = b1;                                                                              \
    }                                                                                              \
    SS__WARPDEF ty SS__WARP_NAME_##sf(ss_disk_concentric_pdf)(void)                                \
    {                                                                                              \
        return SS__WARP_K_##sf(0.31830988618379067);                                               \
    }                                                                                              \
    SS__WARPDEF ty SS__WARP_NAME_##sf(ss_hemisphere_cosine_pdf)(ty cos_theta)                      \
    {                                                                                              \
        return cos_theta > SS__WARP_K_##sf(0.0) ? cos_theta * SS__WARP_K_##sf(0.31830988618379067) \
                                               : SS__WARP_K_##sf(0.0);                             \
    }                                                                                              \
    SS__WARPDEF ty SS__WARP_NAME_##sf(ss_hemisphere_uniform_pdf)(void)                             \
    {                                                                                              \
        return SS__WARP_K_##sf(0.15915494309189534);                                               \
    }                                                                                              \
    SS__WARPDEF ty SS__WARP_NAME_##sf(ss_sphere_uniform_pdf)(void)                                 \
    {                                                                                              \
        return SS__WARP_K_##sf(0.079577471545947668);                                              \
    }

SS__WARPS(float, f)
SS__WARPS(double, d)

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_H */

/* =============================================================================================
   Implementation
   =========================================================================================== */

#ifdef STRATSAMP_IMPLEMENTATION
#ifndef STRATSAMP_IMPLEMENTATION_DONE
#define STRATSAMP_IMPLEMENTATION_DONE

/* >>config ------------------------------------------------------------------------------------
   Configuration: the C library or the caller's replacements, assert, inline and attribute
   macros, libm for the analysis
   ------------------------------------------------------------------------------------------- */

/* The short bodies: where a batch is a faster second way to what the kind's random access
   computes (Halton, Hammersley, Sobol) or a loop unrolled into blocks (random),
   STRATSAMP_SMALL = 1 keeps only the short way: the same bits, less code, slower batches.
   Default: 1 when the compiler optimises for size (__OPTIMIZE_SIZE__: -Os, -Oz), else 0. */
#if !defined(STRATSAMP_SMALL)
#ifdef __OPTIMIZE_SIZE__
#define SS__SMALL 1
#else
#define SS__SMALL 0
#endif
#elif (0 - STRATSAMP_SMALL - 1) == 1 /* defined empty: on, like the NO_ options */
#define SS__SMALL 1
#elif (STRATSAMP_SMALL + 0) == 0 || (STRATSAMP_SMALL + 0) == 1
#define SS__SMALL (STRATSAMP_SMALL + 0)
#else
#error "stratsamp.h: STRATSAMP_SMALL must be 0 or 1"
#endif

#if !defined(STRATSAMP_MEMCPY) || !defined(STRATSAMP_MEMSET)
#include <string.h>
#endif
#ifndef STRATSAMP_MEMCPY
#define STRATSAMP_MEMCPY(dst, src, bytes) memcpy(dst, src, bytes)
#endif
#ifndef STRATSAMP_MEMSET
#define STRATSAMP_MEMSET(dst, val, bytes) memset(dst, val, bytes)
#endif

#if defined(STRATSAMP_MALLOC) && defined(STRATSAMP_FREE)
#elif !defined(STRATSAMP_MALLOC) && !defined(STRATSAMP_FREE)
#include <stdlib.h>
#define STRATSAMP_MALLOC(sz) malloc(sz)
#define STRATSAMP_FREE(p) free(p)
#else
#error "stratsamp.h: define both STRATSAMP_MALLOC and STRATSAMP_FREE, or neither"
#endif

/* The default assert: assert.h's on hosted targets; on bare-metal AVR and Cortex-M, and in
   freestanding builds, a trap instruction instead, since a C library's assert prints through
   stdio (newlib's pulls in fiprintf and its buffers); -DNDEBUG removes the checks either way. */
#ifndef STRATSAMP_ASSERT
#if defined(NDEBUG)
#define STRATSAMP_ASSERT(x) ((void)0)
#elif defined(__AVR__) || (defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M') || \
    (defined(__STDC_HOSTED__) && __STDC_HOSTED__ == 0)
#if defined(__GNUC__) || defined(__clang__)
#define STRATSAMP_ASSERT(x) ((x) ? (void)0 : __builtin_trap())
#else
#define STRATSAMP_ASSERT(x) ((void)0)
#endif
#else
#include <assert.h>
#define STRATSAMP_ASSERT(x) assert(x)
#endif
#endif

/* Copies of 4 or 8 bytes between objects of different types (the strict-aliasing-safe way to
   read and write the buffers): the compiler's builtin where it has one, which becomes a
   single move and needs no library, else STRATSAMP_MEMCPY. */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__COPY(dst, src, bytes) __builtin_memcpy(dst, src, bytes)
#else
#define SS__COPY(dst, src, bytes) STRATSAMP_MEMCPY(dst, src, bytes)
#endif

/* Where the constant tables live: AVR copies const data into its few KB of RAM unless it is
   in flash, which avr-gcc's __flash does in its GNU dialects (-std=gnu99 or later). */
#if defined(__AVR__) && defined(__FLASH) && !defined(__STRICT_ANSI__) && !defined(__cplusplus)
#define SS__ROM __flash
#else
#define SS__ROM
#endif

#if defined(__cplusplus) || (defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L)
#define SS__INLINE static inline
#else
#define SS__INLINE static
#endif
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__NOINLINE __attribute__((noinline))
#else
#define SS__NOINLINE
#endif
/* The few steps every kernel is made of, always inlined: the vectorised kernels (and their
   AVX2 copies) can only be vectorised with them inside. At -Os (__OPTIMIZE_SIZE__) the
   compiler decides: a build for size keeps one copy of each step. */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__) && !defined(__OPTIMIZE_SIZE__)
#define SS__STEP static inline __attribute__((always_inline))
#else
#define SS__STEP SS__INLINE
#endif

/* the analysis and the square root of rho need libm (section 6) */
#ifndef STRATSAMP_NO_ANALYSIS
#include <math.h>
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* >>core --------------------------------------------------------------------------------------
   Core: the hash, the stream keys, conversions, cells on the 24-bit grid, buffers
   ------------------------------------------------------------------------------------------- */

/* lowbias32 (C. Wellons, hash-prospector): a bijection of 32-bit integers, bias ~0.17. */
SS__STEP uint32_t ss__hash(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/* The key of stream (seed, dim). Distinct dims of one seed give unrelated keys. */
SS__STEP uint32_t ss__key(uint32_t seed, uint32_t dim)
{
    return ss__hash(ss__hash(seed ^ 0xa511e9b3u) + 0x9e3779b9u * (dim + 1u));
}

/* Draw i of a stream. The index is xored with the key and multiplied by an odd number taken
   from the key before hashing: with a plain hash(key ^ i), two keys that differ only in
   their low bits would give the same values in another order. */
SS__STEP uint32_t ss__rand(uint32_t key, uint32_t i)
{
    return ss__hash((i ^ key) * ((key >> 1) | 1u));
}

/* r[j] = ss__rand(key, i0 + j step) for j < m rounded up to 8 (r has room for them): loops of
   8, which compilers vectorise where they leave a loop of m scalar (GCC's -O2 among them), so
   that a short batch (a renderer's pixel of 64 points) pays for its draws what a long one
   does. The draws past m are never read. */
SS__STEP void ss__draws(uint32_t key, uint32_t i0, uint32_t step, uint32_t *r, uint32_t m)
{
    uint32_t j, j0;
    for (j0 = 0; j0 < m; j0 += 8u) {
        uint32_t *rr = r + j0, b = i0 + j0 * step;
        for (j = 0; j < 8u; ++j) rr[j] = ss__rand(key, b + j * step);
    }
}

SS__INLINE float ss__to_float(uint32_t u)
{
    return (float)(u >> 8) * (1.0f / 16777216.0f);
}

/* Exact where double holds 32 bits; a 32-bit double gets the float value (never 1.0 either). */
SS__INLINE double ss__to_double(uint32_t u)
{
#if SS__DOUBLE32
    return (double)(u >> 8) * (1.0 / 16777216.0);
#else
    return (double)u * (1.0 / 4294967296.0);
#endif
}

/* r * w / 2^32, the uniform choice of [0, w) by a 32-bit draw r. */
SS__INLINE uint32_t ss__scale(uint32_t r, uint32_t w)
{
    return (uint32_t)(((uint64_t)r * w) >> 32);
}

/* Cell c of m equal cells of [0,1), as the fixed-point range [lo, hi):
       lo = ceil(c * 2^32 / m), rounded up to a multiple of 256 (the 2^-24 grid) when m <= 2^24,
       hi = ceil((c + 1) * 2^32 / m), the exact bound (2^32 for the last cell).
   So the u32 (and the double, u / 2^32 exactly) lies in the exact cell [c/m, (c+1)/m), and
   its float rounding (u >> 8) / 2^24 does too when m <= 2^24 (a float cannot tell finer cells
   apart). The range is never empty: its width is at least 2^32/m - 255 > 0 for m < 2^24, and
   the grids agree from m = 2^24 on. */
SS__INLINE uint32_t ss__cell_lo(uint32_t c, uint32_t m)
{
    /* ceil(c * 2^24 / m) * 256 = ceil(ceil(c * 2^32 / m) / 256) * 256, or ceil(c * 2^32 / m) */
    if (m <= ((uint32_t)1 << 24)) {
        uint64_t num = ((uint64_t)c << 24) + (m - 1u);
        return (uint32_t)((num / m) << 8);
    } else {
        uint64_t num = ((uint64_t)c << 32) + (m - 1u);
        return (uint32_t)(num / m);
    }
}

/* A uniform point of cell c (< m) of m, from the 32-bit draw r. Setup-speed (two 64-bit
   divisions); hot loops step the same bounds incrementally. */
SS__INLINE uint32_t ss__cell_point(uint32_t c, uint32_t m, uint32_t r)
{
    uint32_t lo = ss__cell_lo(c, m);
    uint64_t hi = (((uint64_t)(c + 1u) << 32) + (m - 1u)) / m;
    return lo + (uint32_t)(((uint64_t)r * (hi - lo)) >> 32);
}

/* Which of m cells the fixed-point coordinate u is in, on the grid of ss__cell_lo (for every
   point ss__cell_point makes, the exact cell and this one agree). */
SS__INLINE uint32_t ss__cell_of(uint32_t u, uint32_t m)
{
    if (m <= ((uint32_t)1 << 24))
        return (uint32_t)(((uint64_t)(u >> 8) * m) >> 24);
    return (uint32_t)(((uint64_t)u * m) >> 32);
}

/* floor(sqrt(v)), digit by digit: exact on every platform, for the 32-bit counts and the
   64-bit squared distances alike. Each digit is taken by a mask, not a branch on v (a
   renderer's sampler computes a lattice a pattern; its digits would defeat a predictor). */
SS__INLINE uint64_t ss__isqrt(uint64_t v)
{
    uint64_t r = 0, b = (uint64_t)1 << 62;
    while (b > v) b >>= 2;
    while (b) {
        uint64_t t = r + b, ge = (uint64_t)0 - (uint64_t)(v >= t);
        v -= t & ge;
        r = (r >> 1) + (b & ge);
        b >>= 2;
    }
    return r;
}

/* The most square n = nx * ny, nx >= ny (n >= 1): the grid of SS_JITTERED, SS_MULTIJITTERED
   and SS_DARTSTRAT_JITTERED (in the core because families on both sides of an opt-out use it). */
SS__INLINE void ss__grid(uint32_t n, uint32_t *nx, uint32_t *ny)
{
    uint32_t d = (uint32_t)ss__isqrt(n);
    while (n % d) --d;
    *ny = d;
    *nx = n / d;
}

/* Bit reversal as a swap of the halves and four delta swaps, a form compilers vectorise. */
SS__STEP uint32_t ss__reverse(uint32_t x)
{
    uint32_t t;
#if SS__SMALL && (defined(__GNUC__) || defined(__clang__))
    x = __builtin_bswap32(x); /* one instruction on most targets, the same as the two swaps */
#else
    x = (x >> 16) | (x << 16);
    t = (x ^ (x >> 8)) & 0x00ff00ffu;
    x ^= t ^ (t << 8);
#endif
    t = (x ^ (x >> 4)) & 0x0f0f0f0fu;
    x ^= t ^ (t << 4);
    t = (x ^ (x >> 2)) & 0x33333333u;
    x ^= t ^ (t << 2);
    t = (x ^ (x >> 1)) & 0x55555555u;
    x ^= t ^ (t << 1);
    return x;
}

/* On bit-reversed input, so that the carries of adds and multiplies (which move only
   towards higher bits) make each bit depend only on the bits below it: after reversing
   back, on the bits above it, which is the Owen property. Constants from Vegdahl's
   "Building a better LK hash" (2021, final version); the seed is hashed first, as the hash
   works best with random seeds. */
/* (its first step, which depends on r alone) */
SS__INLINE uint32_t ss__owen_rev_pre(uint32_t r)
{
    return r ^ (r * 0x3d20adeau);
}

SS__STEP uint32_t ss__owen_rev(uint32_t r, uint32_t hseed)
{
    r = ss__owen_rev_pre(r);
    r += hseed;
    r *= (hseed >> 16) | 1u;
    r ^= r * 0x05526c56u;
    r ^= r * 0x53a22864u;
    return r;
}

/* The top k bits of x as a number, k in 0 .. 32 (0 for k = 0): x >> (32 - k) without a shift
   by 32, which C leaves undefined; branch-free, so that the lane loops still vectorise. */
SS__INLINE uint32_t ss__top_bits(uint32_t x, uint32_t k)
{
    return (x >> ((32u - k) & 31u)) & (0u - (uint32_t)(k != 0u));
}

SS__STEP uint32_t ss__owen_seed(uint32_t seed)
{
    return ss__hash(seed ^ 0x79c68e4au);
}

SS__INLINE uint32_t ss__owen(uint32_t x, uint32_t seed)
{
    return ss__reverse(ss__owen_rev(ss__reverse(x), ss__owen_seed(seed)));
}

/* Kensler's permutation of [0, l) (Correlated Multi-Jittered Sampling, 2013, section 3):
   a hash made of steps that are each invertible on the w-bit integers (xor with a constant,
   multiply by an odd constant, xor with a right shift of the masked value), so a bijection
   of [0, 2^bits(l-1)); cycle walking (repeat while the value is >= l) restricts it to a
   bijection of [0, l); a final rotation by p mod l. Expected walks < 2. */
typedef struct ss__perm {
    uint32_t l, w, p, add;
} ss__perm;

/* 2^bits(l - 1) - 1: the least all-ones mask that covers l - 1 (0 for l = 1) */
SS__INLINE uint32_t ss__perm_mask(uint32_t l)
{
    uint32_t w = l - 1u;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    return w;
}

SS__INLINE void ss__perm_init(ss__perm *q, uint32_t l, uint32_t p)
{
    q->l = l;
    q->w = ss__perm_mask(l);
    q->p = p;
    q->add = p % l;
}

/* One round of the hash, a bijection of [0, w]. */
SS__STEP uint32_t ss__perm_round(uint32_t i, uint32_t w, uint32_t p)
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

/* Output buffers. Internally every generator writes fixed-point words; ss_generate and
   ss_generate_d let it write them into the caller's float or double buffer and convert in
   place. All access to such a buffer goes through memcpy, so no object is ever read through
   an lvalue of another type (strict aliasing holds, and -O2 makes each memcpy one move). */
SS__INLINE void ss__st(void *buf, size_t i, uint32_t v)
{
    SS__COPY((unsigned char *)buf + 4u * i, &v, 4);
}

SS__INLINE uint32_t ss__ld(const void *buf, size_t i)
{
    uint32_t v;
    SS__COPY(&v, (const unsigned char *)buf + 4u * i, 4);
    return v;
}

/* 1 when 2n words of size 'elem' are addressable. */
SS__INLINE int ss__fits(uint32_t n, size_t elem)
{
    return (size_t)n <= ((size_t)-1) / (2u * elem);
}

/* The largest count ss_generate accepts (it returns int), and the argument checks that
   the families' batch and random-access functions share. */
#define SS__MAX_N 0x7fffffffu
/* Poisson and Bridson (ss_poisson_radius, the grid), dartstrat (its lattice): their n */
#define SS__PDISK_NMAX ((uint32_t)1 << 27)
#define SS__DART_NMAX ((uint32_t)1 << 26)

SS__INLINE int ss__args_batch(const void *xy, uint32_t n)
{
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || !ss__fits(n, 4)) return SS_ERR_TOO_LARGE;
    return SS_OK;
}

SS__INLINE int ss__args_at(const void *out, uint32_t n, uint32_t i)
{
    if (!out) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || i >= n) return SS_ERR_TOO_LARGE;
    return SS_OK;
}

/* The checks of a batch in the caller's scratch (ss_pmj_u32_scratch and the like), in this
   order: SS_OK or the error (need 0: no scratch size exists here, SS_ERR_NOMEM) */
SS__INLINE int ss__args_scratch(const void *xy, uint32_t n, const void *scratch, size_t have,
                                size_t need)
{
    int r = scratch ? ss__args_batch(xy, n) : SS_ERR_NULL;
    if (r < 0) return r;
    if (need == 0) return SS_ERR_NOMEM;
    return have < need ? SS_ERR_ARG : SS_OK;
}

/* ss__at_<fn> of a kind whose point i comes from a state of (seed, n), ss__<fn>, made by
   ss__<fn>_init and read by ss__<fn>_point */
#define SS__AT_FROM_STATE(fn)                                                                      \
    static int ss__at_##fn(uint32_t ss__seed, uint32_t ss__n, uint32_t ss__i, uint32_t ss__out[2]) \
    {                                                                                              \
        ss__##fn ss__g;                                                                            \
        ss__##fn##_init(&ss__g, ss__seed, ss__n);                                                  \
        ss__##fn##_point(&ss__g, ss__i, ss__out);                                                  \
        return SS_OK;                                                                              \
    }

/* The public batch and random-access functions of a kind whose work is its dispatch's
   generator (ss__gen_<fn>, ss__at_<fn>): the arguments checked first, by one body each */
typedef int (*ss__genfn)(uint32_t seed, uint32_t n, void *xy);
/* a generator writing the points in the format fmt: */
#define SS__FMT_U32 0u /* the words */
#define SS__FMT_F32 1u /* ss_generate's floats */
#define SS__FMT_F64 2u /* ss_generate_d's doubles */
typedef int (*ss__genxfn)(uint32_t seed, uint32_t n, void *xy, unsigned fmt);
typedef int (*ss__atfn)(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2]);

SS__INLINE int ss__checked_u32(ss__genfn gen, uint32_t seed, uint32_t n, uint32_t *xy)
{
    int e = ss__args_batch(xy, n);
    return e != SS_OK ? e : gen(seed, n, xy);
}

SS__INLINE int ss__checked_at(ss__atfn at, uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    int e = ss__args_at(out, n, i);
    return e != SS_OK ? e : at(seed, n, i, out);
}

#define SS__PUBLIC_U32(fn)                                                                         \
    SSDEF int ss_##fn##_u32(uint32_t ss__seed, uint32_t ss__n, uint32_t *ss__xy)                   \
    {                                                                                              \
        return ss__checked_u32(ss__gen_##fn, ss__seed, ss__n, ss__xy);                             \
    }
#define SS__PUBLIC_AT(fn)                                                                          \
    SSDEF int ss_##fn##_at(uint32_t ss__seed, uint32_t ss__n, uint32_t ss__i, uint32_t ss__out[2]) \
    {                                                                                              \
        return ss__checked_at(ss__at_##fn, ss__seed, ss__n, ss__i, ss__out);                       \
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

/* bytes in 64 bits, so that no size wraps where size_t is narrower (16 bits on AVR): a size
   that size_t cannot hold is refused like a failed allocation */
SS__INLINE void *ss__alloc(uint64_t bytes)
{
    return bytes && (uint64_t)(size_t)bytes == bytes ? STRATSAMP_MALLOC((size_t)bytes) : NULL;
}

SS__INLINE void ss__free(void *p)
{
    if (p) STRATSAMP_FREE(p);
}

/* Working memory from a block the caller took before (the renderer sampler's scratch, so
   that no get allocates): ar NULL allocates and frees as above; else each request takes the
   next bytes of the block, 8-byte aligned (NULL once it is used up), and frees nothing. */
typedef struct ss__arena {
    unsigned char *at;
    size_t left;
} ss__arena;

SS__INLINE void *ss__aalloc(ss__arena *ar, uint64_t bytes)
{
    size_t pad;
    void *p;
    if (!ar) return ss__alloc(bytes);
    pad = (size_t)((8u - ((uintptr_t)ar->at & 7u)) & 7u);
    if (!bytes || pad > ar->left || bytes > (uint64_t)(ar->left - pad)) return NULL;
    p = ar->at + pad;
    ar->at += pad + (size_t)bytes;
    ar->left -= pad + (size_t)bytes;
    return p;
}

SS__INLINE void ss__afree(ss__arena *ar, void *p)
{
    if (!ar) ss__free(p);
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
        while (((uint32_t)1 << f->k) < m) ++f->k;
    }
    f->m = m;
    f->rcp = (~(uint64_t)0) / m;
    f->a = ((uint64_t)1 << 32) / m;
    f->b = (uint32_t)(((uint64_t)1 << 32) % m);
    f->round = m <= ((uint32_t)1 << 24) ? 255u : 0u;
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

/* >>simd --------------------------------------------------------------------------------------
   Block sizes and SIMD: AVX2 and AVX-512 detection, SS__TWICE (one loop body compiled portable
   and for AVX2), the 8-lane helpers the kernels share
   ------------------------------------------------------------------------------------------- */

/* 1 on 64-bit targets: large stacks, and 64-bit products in one instruction */
#if (defined(SIZE_MAX) && SIZE_MAX > 0xffffffffu) || defined(__LP64__) || defined(_WIN64)
#define SS__WIDE 1
#else
#define SS__WIDE 0
#endif

/* Points per block of the batch loops that run over local arrays (stratified, progressive,
   QMC): STRATSAMP_BLOCK if the user sets it (a power of two, 8 to 1024), else the family's own
   size on 64-bit targets, whose stacks are large and whose vector units the long fixed-count
   loops feed, and 16 on the others, so that no frame passes 1024 bytes. Any size gives the
   same bits. */
#if defined(STRATSAMP_BLOCK)
#if STRATSAMP_BLOCK < 8 || STRATSAMP_BLOCK > 1024 || (STRATSAMP_BLOCK & (STRATSAMP_BLOCK - 1)) != 0
#error "stratsamp.h: STRATSAMP_BLOCK must be a power of two from 8 to 1024"
#endif
#define SS__BLOCK(big) ((uint32_t)(STRATSAMP_BLOCK))
#elif SS__WIDE
#define SS__BLOCK(big) (big)
#else
#define SS__BLOCK(big) 16u
#endif

/* x86 with GCC or Clang: some loops also exist as AVX2 code (integer operations only, the
   same bits as the portable loops), picked at run time; STRATSAMP_NO_SIMD removes them.
   Under the MSVC ABI (clang-cl, clang for *-windows-msvc: _MSC_VER) <immintrin.h> declares
   the AVX2 types only for an AVX2 target and __builtin_cpu_supports needs compiler-rt, so
   there the AVX2 loops exist only when the whole build targets AVX2 (/arch:AVX2, -mavx2)
   and run without a check. */
#if !defined(STRATSAMP_NO_SIMD) && !defined(__TINYC__) && \
    !(defined(__STDC_HOSTED__) && __STDC_HOSTED__ == 0) && \
    (defined(__x86_64__) || defined(__i386__)) && \
    (defined(__clang__) ||                                                                   \
     (defined(__GNUC__) && (__GNUC__ > 4 || (__GNUC__ == 4 && __GNUC_MINOR__ >= 9)))) && \
    (!defined(_MSC_VER) || defined(__AVX2__))
#define SS__X86_AVX2 1
#include <immintrin.h>
#define SS__AVX2 __attribute__((target("avx2")))
#else
#define SS__X86_AVX2 0
#endif

/* AVX-512 (F and BW) loops, where a kernel gains from 32 lanes (dartstrat-jittered): GCC 7 or
   later or clang, not under the MSVC ABI; picked at run time like AVX2's, the same bits. */
#if SS__X86_AVX2 && !defined(_MSC_VER) && (defined(__clang__) || __GNUC__ >= 7)
#define SS__X86_AVX512 1
#define SS__AVX512 __attribute__((target("avx512f,avx512bw")))
#else
#define SS__X86_AVX512 0
#endif

/* 1 when the AVX2 loops may run here. (__builtin_cpu_init is idempotent; it makes the
   check valid even when called from a constructor that runs before the runtime's own.) */
SS__INLINE int ss__avx2(void)
{
#if SS__X86_AVX2 && defined(_MSC_VER)
    return 1; /* the build targets AVX2 */
#elif SS__X86_AVX2
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
    return 0;
#endif
}

/* 1 when the AVX-512 (F, BW) loops may run here (the CPU has them and the OS keeps their
   registers: the compiler's check reads both). */
SS__INLINE int ss__avx512(void)
{
#if SS__X86_AVX512
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") ? 1 : 0;
#else
    return 0;
#endif
}

/* The widest loops that may run here: 2 AVX-512, 1 AVX2, 0 the portable ones (a kernel with
   all three takes the level as an argument, so that the tests run each). */
SS__INLINE int ss__simd(void)
{
    return ss__avx512() ? 2 : ss__avx2();
}

/* SS__TWICE(fill, run, params, args) defines `static void fill params`, which runs the
   always-inlined `run args` compiled for AVX2 where the CPU has it and as portable code
   otherwise: one C loop, two instruction sets (8 lanes of 32-bit products instead of SSE2's
   emulated ones), the same bits. */
#if SS__X86_AVX2
#define SS__TWICE(fill, run, params, args)                                                   \
    static SS__AVX2 void fill##_avx2 params { run args; }                                   \
    static void fill params                                                                 \
    {                                                                                       \
        if (ss__avx2()) fill##_avx2 args;                                                   \
        else run args;                                                                      \
    }
#else
#define SS__TWICE(fill, run, params, args) \
    static void fill params { run args; }
#endif

#if SS__X86_AVX2
/* The AVX2 steps' constants, 8 lanes each, read through ss__vk: GCC otherwise makes every
   _mm256_set1_epi32 of a constant with a move from a general register and a broadcast (three
   instructions where a memory operand costs none, in loops that are short of issue slots). */
enum {
    SS__VK_OWEN1 = 0,
    SS__VK_OWEN2,
    SS__VK_OWEN3,
    SS__VK_ONE,
    SS__VK_NIB,
    SS__VK_M1,
    SS__VK_M2,
    SS__VK_M8,
    SS__VK_H1,
    SS__VK_H2,
    SS__VK_TWO,
    SS__VK_THREE,
    SS__VK_P1,
    SS__VK_P2,
    SS__VK_P3,
    SS__VK_P4,
    SS__VK_P5,
    SS__VK_P6,
    SS__VK_COUNT
};
static const uint32_t ss__vk_tab[SS__VK_COUNT][8] __attribute__((aligned(32))) = {
    {0x3d20adeau, 0x3d20adeau, 0x3d20adeau, 0x3d20adeau, 0x3d20adeau, 0x3d20adeau, 0x3d20adeau, 0x3d20adeau},
    {0x05526c56u, 0x05526c56u, 0x05526c56u, 0x05526c56u, 0x05526c56u, 0x05526c56u, 0x05526c56u, 0x05526c56u},
    {0x53a22864u, 0x53a22864u, 0x53a22864u, 0x53a22864u, 0x53a22864u, 0x53a22864u, 0x53a22864u, 0x53a22864u},
    {0x00000001u, 0x00000001u, 0x00000001u, 0x00000001u, 0x00000001u, 0x00000001u, 0x00000001u, 0x00000001u},
    {0x0f0f0f0fu, 0x0f0f0f0fu, 0x0f0f0f0fu, 0x0f0f0f0fu, 0x0f0f0f0fu, 0x0f0f0f0fu, 0x0f0f0f0fu, 0x0f0f0f0fu},
    {0x55555555u, 0x55555555u, 0x55555555u, 0x55555555u, 0x55555555u, 0x55555555u, 0x55555555u, 0x55555555u},
    {0x33333333u, 0x33333333u, 0x33333333u, 0x33333333u, 0x33333333u, 0x33333333u, 0x33333333u, 0x33333333u},
    {0x00ff00ffu, 0x00ff00ffu, 0x00ff00ffu, 0x00ff00ffu, 0x00ff00ffu, 0x00ff00ffu, 0x00ff00ffu, 0x00ff00ffu},
    {0x7feb352du, 0x7feb352du, 0x7feb352du, 0x7feb352du, 0x7feb352du, 0x7feb352du, 0x7feb352du, 0x7feb352du},
    {0x846ca68bu, 0x846ca68bu, 0x846ca68bu, 0x846ca68bu, 0x846ca68bu, 0x846ca68bu, 0x846ca68bu, 0x846ca68bu},
    {0x00000002u, 0x00000002u, 0x00000002u, 0x00000002u, 0x00000002u, 0x00000002u, 0x00000002u, 0x00000002u},
    {0x00000003u, 0x00000003u, 0x00000003u, 0x00000003u, 0x00000003u, 0x00000003u, 0x00000003u, 0x00000003u},
    {0xe170893du, 0xe170893du, 0xe170893du, 0xe170893du, 0xe170893du, 0xe170893du, 0xe170893du, 0xe170893du},
    {0x0929eb3fu, 0x0929eb3fu, 0x0929eb3fu, 0x0929eb3fu, 0x0929eb3fu, 0x0929eb3fu, 0x0929eb3fu, 0x0929eb3fu},
    {0x6935fa69u, 0x6935fa69u, 0x6935fa69u, 0x6935fa69u, 0x6935fa69u, 0x6935fa69u, 0x6935fa69u, 0x6935fa69u},
    {0x74dcb303u, 0x74dcb303u, 0x74dcb303u, 0x74dcb303u, 0x74dcb303u, 0x74dcb303u, 0x74dcb303u, 0x74dcb303u},
    {0x9e501cc3u, 0x9e501cc3u, 0x9e501cc3u, 0x9e501cc3u, 0x9e501cc3u, 0x9e501cc3u, 0x9e501cc3u, 0x9e501cc3u},
    {0xc860a3dfu, 0xc860a3dfu, 0xc860a3dfu, 0xc860a3dfu, 0xc860a3dfu, 0xc860a3dfu, 0xc860a3dfu, 0xc860a3dfu},
};

/* Constant i of ss__vk_tab; the empty asm hides the table's values from the compiler, so that
   it reads them from memory (a memory operand of the instruction that uses them). */
SS__INLINE SS__AVX2 __m256i ss__vk(unsigned i)
{
    const uint32_t *t = &ss__vk_tab[0][0];
    __asm__("" : "+r"(t));
    return _mm256_load_si256((const __m256i *)(const void *)(t + 8u * i));
}

/* The core's steps 8 lanes at a time (the same bits as the scalar steps), for the AVX2 loops
   of the families and the sampler. Bit reversal: each byte through two nibble tables, then
   the bytes of each 32-bit lane in reverse order. */
SS__INLINE SS__AVX2 __m256i ss__v_rev(__m256i v)
{
    const __m256i m4 = ss__vk(SS__VK_NIB);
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

/* ss__owen_rev from its first step's result p (ss__owen_rev_pre), with hv = the hashed seed
   and mv = (hseed >> 16) | 1 in every lane */
SS__INLINE SS__AVX2 __m256i ss__v_owen_rev_post(__m256i r, __m256i hv, __m256i mv)
{
    r = _mm256_add_epi32(r, hv);
    r = _mm256_mullo_epi32(r, mv);
    r = _mm256_xor_si256(r, _mm256_mullo_epi32(r, ss__vk(SS__VK_OWEN2)));
    r = _mm256_xor_si256(r, _mm256_mullo_epi32(r, ss__vk(SS__VK_OWEN3)));
    return r;
}

/* ss__owen_rev lane by lane, hv and mv as above */
SS__INLINE SS__AVX2 __m256i ss__v_owen_rev(__m256i r, __m256i hv, __m256i mv)
{
    return ss__v_owen_rev_post(_mm256_xor_si256(r, _mm256_mullo_epi32(r, ss__vk(SS__VK_OWEN1))), hv, mv);
}

/* Stores the lanes of x and y interleaved, x0 y0 x1 y1 ... x7 y7, at b. */
SS__INLINE SS__AVX2 void ss__v_store_xy(uint32_t *b, __m256i x, __m256i y)
{
    __m256i lo = _mm256_unpacklo_epi32(x, y), hi = _mm256_unpackhi_epi32(x, y);
    _mm256_storeu_si256((__m256i *)(void *)b, _mm256_permute2x128_si256(lo, hi, 0x20));
    _mm256_storeu_si256((__m256i *)(void *)(b + 8), _mm256_permute2x128_si256(lo, hi, 0x31));
}

/* 8 words as ss__to_float's floats: the top 24 bits times 2^-24 */
SS__INLINE SS__AVX2 __m256 ss__v_tof(__m256i w)
{
    return _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_srli_epi32(w, 8)), _mm256_set1_ps(1.0f / 16777216.0f));
}

/* 4 words u, given as u ^ 2^31 (the signed word u - 2^31: AVX2 converts only signed words),
   as ss__to_double's u / 2^32: times 2^-32 plus 1/2, each step exact */
SS__INLINE SS__AVX2 __m256d ss__v_tod(__m128i flipped)
{
    return _mm256_add_pd(_mm256_mul_pd(_mm256_cvtepi32_pd(flipped), _mm256_set1_pd(1.0 / 4294967296.0)),
                         _mm256_set1_pd(0.5));
}

/* ss__v_store_xy, and the same words as floats: the 8 x at f, the 8 y at f + 8 (straight
   from the registers, so a get's floats wait on no shuffle) */
SS__INLINE SS__AVX2 void ss__v_store_xyf(uint32_t *b, float *f, __m256i x, __m256i y)
{
    _mm256_storeu_ps(f, ss__v_tof(x));
    _mm256_storeu_ps(f + 8, ss__v_tof(y));
    ss__v_store_xy(b, x, y);
}

/* ss__put_words' conversions (cnt a multiple of 8) */
SS__INLINE SS__AVX2 void ss__v_put_f(float *f, const uint32_t *b, uint32_t cnt)
{
    uint32_t j;
    for (j = 0; j < cnt; j += 8u)
        _mm256_storeu_ps(f + j, ss__v_tof(_mm256_loadu_si256((const __m256i *)(const void *)(b + j))));
}

SS__INLINE SS__AVX2 void ss__v_put_d(double *d, const uint32_t *b, uint32_t cnt)
{
    const __m128i flip = _mm_set1_epi32((int)0x80000000u);
    uint32_t j;
    for (j = 0; j < cnt; j += 4u)
        _mm256_storeu_pd(d + j, ss__v_tod(_mm_xor_si128(_mm_loadu_si128((const __m128i *)(const void *)(b + j)), flip)));
}

/* Lanes x and y as 8 interleaved points x0 y0 ... x7 y7 at element e of the output o, in the
   format fmt (the conversions of ss__put_words, straight from the registers). */
SS__INLINE SS__AVX2 void ss__v_put_xy(void *o, size_t e, __m256i x, __m256i y, unsigned fmt)
{
    if (fmt == SS__FMT_U32) {
        ss__v_store_xy((uint32_t *)o + e, x, y);
    } else if (fmt == SS__FMT_F32) {
        __m256 fx = ss__v_tof(x), fy = ss__v_tof(y);
        __m256 lo = _mm256_unpacklo_ps(fx, fy), hi = _mm256_unpackhi_ps(fx, fy);
        _mm256_storeu_ps((float *)o + e, _mm256_permute2f128_ps(lo, hi, 0x20));
        _mm256_storeu_ps((float *)o + e + 8, _mm256_permute2f128_ps(lo, hi, 0x31));
    } else {
        const __m256i flip = _mm256_set1_epi32((int)0x80000000u);
        __m256i xf = _mm256_xor_si256(x, flip), yf = _mm256_xor_si256(y, flip);
        __m256i lo = _mm256_unpacklo_epi32(xf, yf), hi = _mm256_unpackhi_epi32(xf, yf);
        double *d = (double *)o + e;
        /* lo: x0 y0 x1 y1 | x4 y4 x5 y5; hi: x2 y2 x3 y3 | x6 y6 x7 y7 */
        _mm256_storeu_pd(d, ss__v_tod(_mm256_castsi256_si128(lo)));
        _mm256_storeu_pd(d + 4, ss__v_tod(_mm256_castsi256_si128(hi)));
        _mm256_storeu_pd(d + 8, ss__v_tod(_mm256_extracti128_si256(lo, 1)));
        _mm256_storeu_pd(d + 12, ss__v_tod(_mm256_extracti128_si256(hi, 1)));
    }
}

SS__AVX2 static void ss__put_words_avx2(void *xy, size_t at, const uint32_t *b, uint32_t cnt,
                                        unsigned fmt)
{
    uint32_t v = cnt & ~7u, j;
    if (fmt == SS__FMT_F32) {
        ss__v_put_f((float *)xy + at, b, v);
        for (j = v; j < cnt; ++j) ((float *)xy)[at + j] = ss__to_float(b[j]);
    } else {
        ss__v_put_d((double *)xy + at, b, v);
        for (j = v; j < cnt; ++j) ((double *)xy)[at + j] = ss__to_double(b[j]);
    }
}

/* ss__v_hash without its last step (x ^= x >> 16), which moves no bit of the top 16: for
   a draw of which only the top bits are read */
SS__INLINE SS__AVX2 __m256i ss__v_hash_top(__m256i x)
{
    x = _mm256_xor_si256(x, _mm256_srli_epi32(x, 16));
    x = _mm256_mullo_epi32(x, ss__vk(SS__VK_H1));
    x = _mm256_xor_si256(x, _mm256_srli_epi32(x, 15));
    return _mm256_mullo_epi32(x, ss__vk(SS__VK_H2));
}

SS__INLINE SS__AVX2 __m256i ss__v_hash(__m256i x)
{
    x = ss__v_hash_top(x);
    return _mm256_xor_si256(x, _mm256_srli_epi32(x, 16));
}

/* ss__rand(key, i) lane by lane; the multiplier (key >> 1) | 1 made once for a loop */
SS__INLINE SS__AVX2 __m256i ss__v_rand_mul(__m256i key)
{
    return _mm256_or_si256(_mm256_srli_epi32(key, 1), ss__vk(SS__VK_ONE));
}

SS__INLINE SS__AVX2 __m256i ss__v_rand_odd(__m256i key, __m256i odd, __m256i i)
{
    return ss__v_hash(_mm256_mullo_epi32(_mm256_xor_si256(i, key), odd));
}

SS__INLINE SS__AVX2 __m256i ss__v_rand(__m256i key, __m256i i)
{
    return ss__v_rand_odd(key, ss__v_rand_mul(key), i);
}

/* 8 words as a float vector's bits (for the blends that choose by a lane's sign bit) */
SS__INLINE SS__AVX2 __m256 ss__v_ldf(const uint32_t *p)
{
    return _mm256_castsi256_ps(_mm256_loadu_si256((const __m256i *)(const void *)p));
}

/* (h >> 16) | 1, the multiplier ss__owen_rev takes from its seed */
SS__INLINE SS__AVX2 __m256i ss__v_owen_mul(__m256i h)
{
    return _mm256_or_si256(_mm256_srli_epi32(h, 16), ss__vk(SS__VK_ONE));
}

/* ss__perm_round lane by lane: w the mask, p the keys */
SS__INLINE SS__AVX2 __m256i ss__v_perm_round(__m256i i, __m256i w, __m256i p)
{
#define SS__V_MUL(v, k) _mm256_mullo_epi32((v), ss__vk(k))
#define SS__V_XSR(v, k) _mm256_xor_si256((v), _mm256_srli_epi32(_mm256_and_si256((v), w), (k)))
    i = _mm256_xor_si256(i, p);
    i = SS__V_MUL(i, SS__VK_P1);
    i = _mm256_xor_si256(i, _mm256_srli_epi32(p, 16));
    i = SS__V_XSR(i, 4);
    i = _mm256_xor_si256(i, _mm256_srli_epi32(p, 8));
    i = SS__V_MUL(i, SS__VK_P2);
    i = _mm256_xor_si256(i, _mm256_srli_epi32(p, 23));
    i = SS__V_XSR(i, 1);
    i = _mm256_mullo_epi32(i, _mm256_or_si256(_mm256_srli_epi32(p, 27), ss__vk(SS__VK_ONE)));
    i = SS__V_MUL(i, SS__VK_P3);
    i = SS__V_XSR(i, 11);
    i = SS__V_MUL(i, SS__VK_P4);
    i = SS__V_XSR(i, 2);
    i = SS__V_MUL(i, SS__VK_P5);
    i = SS__V_XSR(i, 2);
    i = SS__V_MUL(i, SS__VK_P6);
    i = _mm256_and_si256(i, w);
    return _mm256_xor_si256(i, _mm256_srli_epi32(i, 5));
#undef SS__V_MUL
#undef SS__V_XSR
}

/* ss__permute lane by lane (per-lane keys p and rotations add, one length l < 2^31): every
   lane at or past l takes another round, as the scalar walk does */
SS__INLINE SS__AVX2 __m256i ss__v_permute(__m256i i, uint32_t w, __m256i p, __m256i add,
                                          uint32_t l)
{
    __m256i wv = _mm256_set1_epi32((int)w), lv = _mm256_set1_epi32((int)l), out;
    i = ss__v_perm_round(i, wv, p);
    out = _mm256_cmpeq_epi32(_mm256_max_epu32(i, lv), i);
    while (_mm256_movemask_epi8(out)) {
        i = _mm256_blendv_epi8(i, ss__v_perm_round(i, wv, p), out);
        out = _mm256_cmpeq_epi32(_mm256_max_epu32(i, lv), i);
    }
    i = _mm256_add_epi32(i, add);
    return _mm256_sub_epi32(i, _mm256_and_si256(lv, _mm256_cmpeq_epi32(_mm256_max_epu32(i, lv), i)));
}
/* the 8 lanes of the kernels: a load, shifts by a count, a broadcast, lane indices */
SS__INLINE SS__AVX2 __m256i ss__v_ld(const uint32_t *p)
{
    return _mm256_loadu_si256((const __m256i *)(const void *)p);
}

SS__INLINE SS__AVX2 __m256i ss__v_srl(__m256i v, uint32_t k) /* k >= 32 gives 0 */
{
    return _mm256_srl_epi32(v, _mm_cvtsi32_si128((int)k));
}

SS__INLINE SS__AVX2 __m256i ss__v_sll(__m256i v, uint32_t k)
{
    return _mm256_sll_epi32(v, _mm_cvtsi32_si128((int)k));
}

SS__INLINE SS__AVX2 __m256i ss__v_u(uint32_t v)
{
    return _mm256_set1_epi32((int)v);
}

SS__INLINE SS__AVX2 __m256i ss__v_index(uint32_t i0)
{
    return _mm256_add_epi32(_mm256_set1_epi32((int)i0), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
}

#endif
/* >>dispatch ----------------------------------------------------------------------------------
   ss_generate: the one dispatch table
   ------------------------------------------------------------------------------------------- */

/* Generated from SS_KIND_LIST. A kind's batch generator ss__gen_<fn> is
   int f(uint32_t seed, uint32_t n, void *xy): it writes 2n fixed-point words through ss__st,
   may read them back through ss__ld, and returns the count or a negative ss_result; it is
   called only with xy != NULL and 1 <= n <= SS__MAX_N. Its random access ss__at_<fn>
   (access AT) is int f(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2]): point i of
   the n-point set exactly as the batch writes it, called only with out != NULL and
   i < n <= SS__MAX_N. A family compiled out leaves 0 in both tables. */
#define SS__IF_CORE(x) x
#ifdef STRATSAMP_NO_STRATIFIED
#define SS__IF_STRATIFIED(x) 0
#else
#define SS__IF_STRATIFIED(x) x
#endif
#ifdef STRATSAMP_NO_PROGRESSIVE
#define SS__IF_PROGRESSIVE(x) 0
#else
#define SS__IF_PROGRESSIVE(x) x
#endif
#ifdef STRATSAMP_NO_QMC
#define SS__IF_QMC(x) 0
#else
#define SS__IF_QMC(x) x
#endif
#ifdef STRATSAMP_NO_BLUENOISE
#define SS__IF_BLUENOISE(x) 0
#else
#define SS__IF_BLUENOISE(x) x
#endif
/* SS__DECL_<family>(x): x where the family is compiled in, nothing where it is not */
#define SS__DECL_CORE(x) x
#ifdef STRATSAMP_NO_STRATIFIED
#define SS__DECL_STRATIFIED(x)
#else
#define SS__DECL_STRATIFIED(x) x
#endif
#ifdef STRATSAMP_NO_PROGRESSIVE
#define SS__DECL_PROGRESSIVE(x)
#else
#define SS__DECL_PROGRESSIVE(x) x
#endif
#ifdef STRATSAMP_NO_QMC
#define SS__DECL_QMC(x)
#else
#define SS__DECL_QMC(x) x
#endif
#ifdef STRATSAMP_NO_BLUENOISE
#define SS__DECL_BLUENOISE(x)
#else
#define SS__DECL_BLUENOISE(x) x
#endif
/* Every kind's generators, declared here from the list: their definitions are in the
   families' parts, after the spine that calls them. */
#define SS__PROTO_AT_AT(fn) static int ss__at_##fn(uint32_t, uint32_t, uint32_t, uint32_t[2]);
#define SS__PROTO_AT_BATCH(fn)
#define SS__PROTO_OUT_FLOAT(fn) static int ss__genf_##fn(uint32_t, uint32_t, void *);
#define SS__PROTO_OUT_WORDS(fn)
#define SS__PROTO_OUT_ANY(fn) static int ss__genx_##fn(uint32_t, uint32_t, void *, unsigned);
#define SS__KIND_PROTO(kind, id, name, family, fn, access, order, out, limit)                       \
    SS__DECL_##family(static int ss__gen_##fn(uint32_t, uint32_t, void *);                      \
                      SS__PROTO_AT_##access(fn) SS__PROTO_OUT_##out(fn))
SS_KIND_LIST(SS__KIND_PROTO)
#undef SS__KIND_PROTO
#define SS__ACCESS_AT(fn) ss__at_##fn
#define SS__ACCESS_BATCH(fn) 0
/* (STRATSAMP_SMALL: ss_generate's own conversion loop serves every kind) */
#define SS__OUT_FLOAT(fn) (SS__SMALL ? 0 : ss__genf_##fn)
#define SS__OUT_WORDS(fn) 0
#define SS__OUT_ANY(fn) 0
#define SS__OUTX_FLOAT(fn) 0
#define SS__OUTX_WORDS(fn) 0
#define SS__OUTX_ANY(fn) (SS__SMALL ? 0 : ss__genx_##fn)
/* bit 0: a sequence (any index); bit 1: the padding permutes the indices; bit 2: within
   octaves only (PRE) */
#define SS__ORDER_SEQ 3u
#define SS__ORDER_PRE 7u
#define SS__ORDER_IID 1u
#define SS__ORDER_SET 2u
#define SS__ORDER_SHUF 0u

#define SS__KIND_GEN(kind, id, name, family, fn, access, order, out, limit) SS__IF_##family(ss__gen_##fn),
static const ss__genfn ss__gen_table[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_GEN)};
#undef SS__KIND_GEN
#define SS__KIND_AT(kind, id, name, family, fn, access, order, out, limit) \
    SS__IF_##family(SS__ACCESS_##access(fn)),
static const ss__atfn ss__at_table[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_AT)};
#undef SS__KIND_AT
#define SS__KIND_GENF(kind, id, name, family, fn, access, order, out, limit) SS__IF_##family(SS__OUT_##out(fn)),
static const ss__genfn ss__genf_table[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_GENF)};
#undef SS__KIND_GENF
#define SS__KIND_GENX(kind, id, name, family, fn, access, order, out, limit) SS__IF_##family(SS__OUTX_##out(fn)),
static const ss__genxfn ss__genx_table[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_GENX)};
#undef SS__KIND_GENX
#define SS__KIND_NAME(kind, id, name, family, fn, access, order, out, limit) name,
static const char *const ss__kind_names[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_NAME)};
#undef SS__KIND_NAME
#define SS__KIND_ORDER(kind, id, name, family, fn, access, order, out, limit) SS__ORDER_##order,
static const unsigned char ss__kind_order[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_ORDER)};
#undef SS__KIND_ORDER
#define SS__KIND_LIMIT(kind, id, name, family, fn, access, order, out, limit) SS__IF_##family(limit),
static const uint32_t ss__kind_limit[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_LIMIT)};
#undef SS__KIND_LIMIT

/* A kind in range, tested on uint32_t: with -fshort-enums the enum may be unsigned, where
   "kind < 0" is always false. */
SS__INLINE int ss__kind_ok(ss_kind kind)
{
    return (uint32_t)kind < (uint32_t)SS_KIND_COUNT;
}

/* strcmp(a, b) == 0, without <string.h> */
SS__INLINE int ss__streq(const char *a, const char *b)
{
    while (*a && *a == *b) ++a, ++b;
    return *a == *b;
}

SSDEF const char *ss_kind_name(ss_kind kind)
{
    if (!ss__kind_ok(kind)) return NULL;
    return ss__kind_names[kind];
}

SSDEF int ss_kind_from_name(const char *name, ss_kind *kind)
{
    uint32_t k;
    if (!name || !kind) return SS_ERR_NULL;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k)
        if (ss__streq(name, ss__kind_names[k])) {
            *kind = (ss_kind)k;
            return SS_OK;
        }
    return SS_ERR_KIND;
}

SSDEF int ss_kind_available(ss_kind kind)
{
    if (!ss__kind_ok(kind)) return 0;
    return ss__gen_table[kind] != 0;
}

SSDEF int ss_kind_random_access(ss_kind kind)
{
    if (!ss__kind_ok(kind)) return 0;
    return ss__at_table[kind] != 0;
}

SSDEF int ss_kind_progressive(ss_kind kind)
{
    if (!ss__kind_ok(kind)) return 0;
    return (ss__kind_order[kind] & 1u) != 0u;
}

SSDEF uint32_t ss_kind_max_n(ss_kind kind)
{
    return ss__kind_ok(kind) ? ss__kind_limit[kind] : 0u;
}

SSDEF const char *ss_strerror(int code)
{
    if (code >= 0) return "success";
    switch (code) {
    case SS_ERR_NULL: return "a required pointer is NULL";
    case SS_ERR_COUNT: return "the count must be at least 1";
    case SS_ERR_TOO_LARGE: return "a count, grid, index or dimension is beyond its limit";
    case SS_ERR_KIND: return "not a sampler kind";
    case SS_ERR_DISABLED: return "this sampler's family was compiled out (STRATSAMP_NO_*)";
    case SS_ERR_NOMEM: return "out of memory";
    case SS_ERR_ARG: return "an argument is out of its domain";
    case SS_ERR_NO_ACCESS: return "this sampler has no random access; generate the whole set";
    case SS_ERR_UNSUPPORTED: return "this option does not apply to this sampler";
    default: break;
    }
    return "unknown error code";
}

/* Words b[0 .. cnt - 1] into the output xy at its element `at`, in the format fmt: copied,
   or as ss_generate's floats or ss_generate_d's doubles (simd: the AVX2 loop may run). The
   batches that put a block at a time convert it here while it is in cache. */
SS__INLINE void ss__put_words(void *xy, size_t at, const uint32_t *b, uint32_t cnt, unsigned fmt,
                              int simd)
{
    uint32_t j;
    if (fmt == SS__FMT_U32) {
        STRATSAMP_MEMCPY((uint32_t *)xy + at, b, 4u * (size_t)cnt);
        return;
    }
#if SS__X86_AVX2
    if (simd) {
        ss__put_words_avx2(xy, at, b, cnt, fmt);
        return;
    }
#endif
    (void)simd;
    for (j = 0; j < cnt; ++j) {
        if (fmt == SS__FMT_F32) {
            float f = ss__to_float(b[j]);
            SS__COPY((float *)xy + at + j, &f, sizeof f);
        } else {
            double d = ss__to_double(b[j]);
            SS__COPY((double *)xy + at + j, &d, sizeof d);
        }
    }
}

/* ss_generate's checks, in the order the manual gives them: SS_OK or the error. */
static int ss__gen_args(ss_kind kind, uint32_t n, const void *xy, size_t elem)
{
    if (!ss__kind_ok(kind)) return SS_ERR_KIND;
    if (!ss__gen_table[kind]) return SS_ERR_DISABLED;
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > ss__kind_limit[kind] || !ss__fits(n, elem)) return SS_ERR_TOO_LARGE;
    return SS_OK;
}

static int ss__dispatch(ss_kind kind, uint32_t seed, uint32_t n, void *xy, size_t elem)
{
    int e = ss__gen_args(kind, n, xy, elem);
    if (e != SS_OK) return e;
    return ss__gen_table[kind](seed, n, xy);
}

SSDEF int ss_generate_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t *xy)
{
    return ss__dispatch(kind, seed, n, xy, sizeof(uint32_t));
}

/* The r points' words in xy to floats, in place; r itself (an error passes through) */
static int ss__to_floats(int r, void *xy)
{
    size_t i, m = r > 0 ? 2u * (size_t)r : 0u;
    for (i = 0; i < m; ++i) {
        float f = ss__to_float(ss__ld(xy, i));
        SS__COPY((float *)xy + i, &f, sizeof f);
    }
    return r;
}

SSDEF int ss_generate(ss_kind kind, uint32_t seed, uint32_t n, float *xy)
{
    int r = ss__gen_args(kind, n, xy, sizeof(float));
    if (r != SS_OK) return r;
    if (ss__genx_table[kind]) return ss__genx_table[kind](seed, n, xy, SS__FMT_F32);
    if (ss__genf_table[kind]) return ss__genf_table[kind](seed, n, xy); /* it writes floats */
    return ss__to_floats(ss__gen_table[kind](seed, n, xy), xy);
}

#define SS__WIDEN_BLOCK (2u * SS__BLOCK(64u)) /* words a step of ss_generate_d's widening */

SSDEF int ss_generate_d(ss_kind kind, uint32_t seed, uint32_t n, double *xy)
{
    int r = ss__gen_args(kind, n, xy, sizeof(double)), simd = ss__avx2();
    uint32_t b[SS__WIDEN_BLOCK];
    size_t end;
    if (r != SS_OK) return r;
    if (ss__genx_table[kind]) return ss__genx_table[kind](seed, n, xy, SS__FMT_F64);
    r = ss__gen_table[kind](seed, n, xy);
    /* The words fill the first half of the buffer; widen a block at a time from the end, so
       that no word is overwritten before it is read (doubles [e, e + k) cover the bytes of
       words [2e, 2e + 2k), none of them below e). */
    for (end = r > 0 ? 2u * (size_t)r : 0u; end > 0;) {
        uint32_t k = end < SS__WIDEN_BLOCK ? (uint32_t)end : SS__WIDEN_BLOCK;
        end -= k;
        STRATSAMP_MEMCPY(b, (uint32_t *)(void *)xy + end, 4u * (size_t)k);
        ss__put_words(xy, end, b, k, SS__FMT_F64, simd);
    }
    return r;
}

/* >>padding -----------------------------------------------------------------------------------
   Padding
   ------------------------------------------------------------------------------------------- */

SSDEF uint32_t ss_pad_seed(uint32_t seed, uint32_t dim)
{
    return dim ? ss__key(seed ^ 0x2545f491u, dim) : seed;
}

/* ceil(log2 n) for n >= 1 */
SS__INLINE uint32_t ss__log2_ceil(uint32_t n)
{
    uint32_t m = 0;
    while (m < 32u && ((n - 1u) >> m) != 0u) ++m;
    return m;
}

/* The Owen scramble of the low m bits of j (1 <= m <= 32) with the pre-hashed seed h: bit b
   of the result depends only on bits b..m-1 of j, so aligned 2^k blocks map onto aligned
   2^k blocks. */
SS__INLINE uint32_t ss__owen_low(uint32_t j, uint32_t m, uint32_t h)
{
    return ss__reverse(ss__owen_rev(ss__reverse(j << (32u - m)), h)) >> (32u - m);
}

/* The pre-hashed keys of dimension dim's index order (SEQ and PRE kinds): the Owen scramble
   of the low m bits, and that of the bits above them. */
SS__INLINE uint32_t ss__pad_owen_key(uint32_t seed, uint32_t dim)
{
    return ss__owen_seed(ss__key(ss_pad_seed(seed, dim), 0x7fffffffu));
}

SS__INLINE uint32_t ss__pad_high_key(uint32_t seed, uint32_t dim)
{
    return ss__owen_seed(ss__key(ss_pad_seed(seed, dim), 0x7ffffffdu));
}

/* The mask of the bits below the leading one of j (0 for j = 0, 1) */
SS__INLINE uint32_t ss__below_lead(uint32_t j)
{
    j |= j >> 1;
    j |= j >> 2;
    j |= j >> 4;
    j |= j >> 8;
    j |= j >> 16;
    return j >> 1;
}

/* The PRE order's scramble: ss__owen_low's flips kept below j's leading one only. Bit b's
   flip is still a function of the bits above b (a bijection), j stays in its octave
   [2^k, 2^(k+1)) (0 and 1 stay), so every prefix [0, 2^k) maps onto itself; the flips
   depend on the leading one's place, so each octave takes a scramble of its own. */
SS__INLINE uint32_t ss__owen_pre(uint32_t j, uint32_t m, uint32_t h)
{
    return j ^ ((ss__owen_low(j, m, h) ^ j) & ss__below_lead(j));
}

SS__INLINE uint32_t ss__pad_low(uint32_t j, uint32_t m, uint32_t h, uint32_t pre)
{
    return pre ? ss__owen_pre(j, m, h) : ss__owen_low(j, m, h);
}

/* floor(log2 x) for x >= 1 */
SS__INLINE uint32_t ss__log2_floor(uint32_t x)
{
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
    return x ? (uint32_t)(8u * sizeof(unsigned long) - 1u) - (uint32_t)__builtin_clzl((unsigned long)x) : 0u;
#else
    uint32_t r = 0;
    if (x >> 16) { x >>= 16; r += 16u; }
    if (x >> 8) { x >>= 8; r += 8u; }
    if (x >> 4) { x >>= 4; r += 4u; }
    if (x >> 2) { x >>= 2; r += 2u; }
    if (x >> 1) r += 1u;
    return r;
#endif
}

/* The index of the lowest set bit of x != 0 */
SS__INLINE uint32_t ss__ctz32(uint32_t x)
{
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
    return (uint32_t)__builtin_ctzl((unsigned long)x);
#else
    return ss__log2_floor(x & (0u - x));
#endif
}

/* SEQ order, m = ceil(log2 n), h and hh the pre-hashed keys. For n = 2^m index i < n goes
   to the Owen scramble of its m bits (aligned blocks go to aligned blocks). For other n, and
   for the PRE order (pre != 0) at any n, it goes to ss__owen_pre of its m bits instead,
   walked until it lands below n: the walk stays in i's octave, so every power-of-two prefix
   maps onto itself (the aligned blocks' walk would break up a prefix that the scramble sends
   past n). n <= i < 2^m stays. From 2^m on, the low m bits go through the same scramble and
   the block number q = i >> m >= 1 to another block of its octave [2^k, 2^(k+1)),
   k = floor(log2 q), by the Owen scramble of its k low bits: every power-of-two prefix of at
   least 2^m indices maps onto itself (the same prefix of the sequence, in another order),
   while two dimensions visit the blocks in unrelated orders. */
SS__INLINE uint32_t ss__pad_seq(uint32_t n, uint32_t m, uint32_t h, uint32_t hh, uint32_t i,
                                uint32_t pre)
{
    uint32_t mask = m < 32u ? ((uint32_t)1 << m) - 1u : 0xffffffffu, j;
    pre |= n & (n - 1u);
    if (i >= n) {
        uint32_t q, k;
        if (i <= mask) return i;
        q = i >> m;
        k = ss__log2_floor(q);
        if (k) q = ((uint32_t)1 << k) | ss__owen_low(q ^ ((uint32_t)1 << k), k, hh);
        return m ? (q << m) | ss__pad_low(i & mask, m, h, pre) : q;
    }
    if (m == 0u) return i;
    j = i;
    do j = ss__pad_low(j, m, h, pre);
    while (j >= n);
    return j;
}

/* The index order of one dimension: SEQ kinds the scramble above, SET kinds a Kensler
   permutation of [0, n) (a hashed bijection: every pairing of two dimensions is as likely),
   PRE kinds the scramble within octaves, the others (and dimension 0) the identity. */
typedef struct ss__pad {
    uint32_t how, n, m, h, hh; /* how: 0 identity, 1 SEQ scramble, 2 SET permutation, 3 PRE */
    ss__perm q;
} ss__pad;

static void ss__pad_init(ss__pad *p, ss_kind kind, uint32_t seed, uint32_t n, uint32_t dim)
{
    uint32_t order = ss__kind_ok(kind) ? ss__kind_order[kind] : SS__ORDER_SHUF;
    p->how = 0;
    p->n = n;
    p->m = p->h = p->hh = 0;
    ss__perm_init(&p->q, 1u, 0u);
    if (dim == 0 || n == 0u) return;
    if ((order & SS__ORDER_SEQ) == SS__ORDER_SEQ) {
        p->how = order == SS__ORDER_PRE ? 3u : 1u;
        p->m = ss__log2_ceil(n);
        p->h = ss__pad_owen_key(seed, dim);
        p->hh = ss__pad_high_key(seed, dim);
    } else if (order == SS__ORDER_SET && n > 1u) {
        p->how = 2;
        ss__perm_init(&p->q, n, ss__key(ss_pad_seed(seed, dim), 0x7ffffffeu));
    }
}

SS__INLINE uint32_t ss__pad_apply(const ss__pad *p, uint32_t i)
{
    if (p->how == 1u || p->how == 3u) return ss__pad_seq(p->n, p->m, p->h, p->hh, i, p->how == 3u);
    if (p->how == 2u && i < p->n) return ss__permute(&p->q, i);
    return i;
}

SSDEF uint32_t ss_pad_index(ss_kind kind, uint32_t seed, uint32_t n, uint32_t i, uint32_t dim)
{
    ss__pad p;
    ss__pad_init(&p, kind, seed, n, dim);
    return ss__pad_apply(&p, i);
}

SSDEF int ss_sample_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t i, uint32_t dim,
                        uint32_t out[2])
{
    if (!ss__kind_ok(kind)) return SS_ERR_KIND;
    if (!ss__gen_table[kind]) return SS_ERR_DISABLED;
    if (!ss__at_table[kind]) return SS_ERR_NO_ACCESS;
    if (!out) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n > SS__MAX_N || (i >= n && !(ss__kind_order[kind] & 1u))) return SS_ERR_TOO_LARGE;
    return ss__at_table[kind](ss_pad_seed(seed, dim), n, ss_pad_index(kind, seed, n, i, dim),
                              out);
}

SSDEF int ss_pad_u32(ss_kind kind, uint32_t seed, uint32_t n, uint32_t dim, uint32_t *xy)
{
    unsigned char seen_buf[256], *seen;
    uint32_t i;
    ss__pad pad;
    int r = ss__dispatch(kind, ss_pad_seed(seed, dim), n, xy, sizeof(uint32_t));
    if (r <= 0 || dim == 0) return r;
    n = (uint32_t)r; /* Poisson and Bridson may give fewer: permute what there is */
    ss__pad_init(&pad, kind, seed, n, dim);
    if (pad.how == 0u) return r;
    seen = (n <= 8u * sizeof seen_buf) ? seen_buf : (unsigned char *)ss__alloc(((uint64_t)n + 7u) / 8u);
    if (!seen) return SS_ERR_NOMEM;
    STRATSAMP_MEMSET(seen, 0, (n + 7u) / 8u);
    /* xy[i] <- xy[pi(i)], one cycle at a time */
    for (i = 0; i < n; ++i) {
        uint32_t j = i, tx, ty;
        if (seen[i >> 3] & ((uint32_t)1 << (i & 7u))) continue;
        tx = xy[2u * (size_t)i];
        ty = xy[2u * (size_t)i + 1u];
        for (;;) {
            uint32_t k = ss__pad_apply(&pad, j);
            seen[j >> 3] |= (unsigned char)((uint32_t)1 << (j & 7u));
            if (k == i) {
                xy[2u * (size_t)j] = tx;
                xy[2u * (size_t)j + 1u] = ty;
                break;
            }
            xy[2u * (size_t)j] = xy[2u * (size_t)k];
            xy[2u * (size_t)j + 1u] = xy[2u * (size_t)k + 1u];
            j = k;
        }
    }
    if (seen != seen_buf) ss__free(seen);
    return r;
}

#ifndef STRATSAMP_NO_SAMPLER
/* >>sampler -----------------------------------------------------------------------------------
   The renderer sampler: the spine (init, start, the fill, the batch kinds' patterns, the
   tables). Each kind's own steps (its slot constants, its group kernels, portable and AVX2)
   are in its family's part, under ">>family: the sampler's kernels"; the spine reaches them
   through ss__smp_ops_table, made from SS_KIND_LIST.
   ------------------------------------------------------------------------------------------- */

/* A get reads the group of SS__SMP_G slots that holds its slot, made all at once: the slot
   constants (pattern seed, index order, kind keys) of the current pixel are kept for the first
   SS__SMP_CSLOTS slots, so a renderer that stays on a pixel pays for them once per pixel (8
   where size_t has 16 bits: an AVR's RAM; the tests may set it, the bits never depend on it). */
#define SS__SMP_G 8u
#ifndef SS__SMP_CSLOTS
#if defined(SIZE_MAX) && SIZE_MAX <= 0xffffu
#define SS__SMP_CSLOTS 8u
#else
#define SS__SMP_CSLOTS 32u
#endif
#endif
/* the slots whose 1D gets' keys are kept too (c1valid_ has a bit a slot) */
#define SS__SMP_C1 (SS__SMP_CSLOTS < 32u ? SS__SMP_CSLOTS : 32u)
#define SS__SMP_NC 15u /* rows at most (PJ's; every other kind has SS__SMP_NC_LESS) */
#define SS__SMP_NC_LESS 10u
#define SS__SMP_MAX_SPP 0x1000000u
#define SS__SMP_EMPTY 0xfffffff8u /* gbase_ of no group: slot - gbase_ >= SS__SMP_G for every
                                     slot below 2^32 - 8 */
/* how_ */
#define SS__SMP_OFF 0u   /* not initialised (or released): gets give 0 */
#define SS__SMP_AT 1u    /* random access */
#define SS__SMP_BATCH 2u /* patterns made whole and kept */
#define SS__SMP_BN 3u    /* blue noise */
/* The group kernels are compiled twice, as they are and for AVX2 (picked at run time; the
   same integer steps, so the same bits): their bodies are forced inline into both. */
#define SS__SMP_BODY SS__STEP

/* A kind's part of the sampler (ss__smp_ops_<fn>, in its family's part). Slot constants are
   rows of SS__SMP_G lanes, one lane a slot: row 0 the pattern seed, rows 1, 2 the index order
   (the two Owen keys of a sequence, the permutation's key and rotation of a set), rows 3 and
   on the kind's own keys. Every pointer but make may be NULL: the spine then does without. */
typedef struct ss__smp_ops {
    uint32_t rows; /* rows of slot constants: SS__SMP_NC_LESS, or SS__SMP_NC (PJ) */
    /* s->kc_ from spp alone (grids, cell steppers, divisors), and s->ff_ (the AVX2 fill) */
    void (*setup)(ss_sampler *s);
    /* rows 3 .. rows - 1 of one slot, c[k * SS__SMP_G] (rows 0 .. 2 are there; zeros above) */
    void (*consts)(const ss_sampler *s, uint32_t *c);
    /* random access: the points of the group's 8 slots at their padded indices j, as x, y pairs
       (each exactly ss__at_<fn>(pattern seed, spp, j)) */
    void (*lanes)(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o);
    /* blue noise (SS_SAMPLER_BLUE_NOISE): the group's points from ss__smp_bn_index */
    void (*bn)(const ss_sampler *s, const uint32_t *c, uint32_t *o);
    /* a cached group taken again on the same pixel (portable fill): what the kind makes ahead */
    void (*revisit)(ss_sampler *s, uint32_t *c, uint32_t g0);
    /* batch kinds: a slot's pattern in the sampler's scratch (NULL: the kind's ss__gen_<fn>),
       and the scratch's bytes for n points (NULL: none); the scratch is taken at init */
    int (*make)(uint32_t seed, uint32_t n, void *xy, void *scratch);
    size_t (*scratch)(uint32_t n);
    /* 1: with the AVX2 kernels each cached group keeps its slots' index orders (ss__smp_ptab) */
    uint32_t orders;
#if SS__X86_AVX2
    /* the same constants, 8 slots at once (0: not for this sampler, the portable ones then) */
    int (*consts_avx2)(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c);
    /* the group with its floats (0: the portable kernel made the words; the caller makes the
       floats) */
    int (*group_avx2)(const ss_sampler *s, const uint32_t *c, uint32_t g0, uint32_t *o, float *of);
    void (*bn_avx2)(const ss_sampler *s, const uint32_t *c, uint32_t *o);
    /* the fill's short way (SS__SMP_AVX2_FILLS), offered where ss__smp_fast_ok holds; the
       kind's setup may take it back */
    int (*fast)(ss_sampler *s);
#endif
} ss__smp_ops;
/* s->kc_: what a kind keeps of spp alone (its setup fills it), at these words */
enum {
    SS__KC_M = 0,   /* a grid's columns (jittered's nx, CMJ's m) */
    SS__KC_N2 = 1,  /* CMJ's bands */
    SS__KC_INV = 2, /* with SS__KC_ISH, j / m = (j * inv) >> ish for every j < 2^31 */
    SS__KC_ISH = 3,
    SS__KC_FX = 4,  /* a cell stepper (ss__fcell) of x, 10 words */
    SS__KC_FY = 14, /* one of y */
    SS__KC_PS = 24, /* CMJ's permutations P0, P1, P2: their masks */
    SS__KC_PC = 25,
    SS__KC_PD = 26,
    SS__KC_KX = 27, /* CMJ: log2 of power-of-two cell grids (99: not a power of two) */
    SS__KC_KY = 28,
    SS__KC_LX = 29, /* jittered: log2 of a power-of-two grid's sides */
    SS__KC_LY = 30
};
typedef char ss__kc_fits[sizeof(ss__fcell) <= 10u * sizeof(uint32_t) &&
                         sizeof(((ss_sampler *)0)->kc_) > SS__KC_LY * sizeof(uint32_t) ? 1 : -1];

#if SS__X86_AVX2
#define SS__SMP_OPS_AVX2(consts, group, bn, fast) , consts, group, bn, fast
#else
#define SS__SMP_OPS_AVX2(consts, group, bn, fast)
#endif
/* Defines a kind's ops, ss__smp_ops_<fn> (the fields in ss__smp_ops's order, the four AVX2
   ones last: dropped where there is no AVX2), and a batch kind's: its patterns from make
   (0: its ss__gen_<fn>) */
#define SS__SMP_OPS_ALL(fn, rows, setup, consts, lanes, bn, revisit, make, scratch, orders, consts2, \
                        group2, bn2, fast)                                                         \
    static const ss__smp_ops *ss__smp_ops_##fn(void)                                               \
    {                                                                                              \
        static const ss__smp_ops ss__smp_ops_##fn##_o = {                                          \
            rows, setup, consts, lanes, bn, revisit, make, scratch, orders SS__SMP_OPS_AVX2(consts2, group2, bn2, fast)}; \
        return &ss__smp_ops_##fn##_o;                                                              \
    }
#define SS__SMP_OPS(fn, rows, setup, consts, lanes, bn, revisit, make, orders, consts2, group2, bn2, \
                    fast)                                                                          \
    SS__SMP_OPS_ALL(fn, rows, setup, consts, lanes, bn, revisit, 0, 0, orders, consts2, group2, bn2, fast)
#define SS__SMP_BATCH_OPS(fn, make, scratch)                                                       \
    SS__SMP_OPS_ALL(fn, SS__SMP_NC_LESS, 0, ss__smp_consts_pool, 0, 0, 0, make, scratch, 0, 0, 0, 0, 0)

/* every kind's ops, in ss_kind order (a family compiled out leaves 0) */
#define SS__KIND_SMP_DECL(kind, id, name, family, fn, access, order, out, limit) \
    SS__DECL_##family(static const ss__smp_ops *ss__smp_ops_##fn(void);)
SS_KIND_LIST(SS__KIND_SMP_DECL)
#undef SS__KIND_SMP_DECL
typedef const ss__smp_ops *(*ss__smp_opsfn)(void);
#define SS__KIND_SMP(kind, id, name, family, fn, access, order, out, limit) SS__IF_##family(ss__smp_ops_##fn),
static const ss__smp_opsfn ss__smp_ops_table[SS_KIND_COUNT] = {SS_KIND_LIST(SS__KIND_SMP)};
#undef SS__KIND_SMP

SS__INLINE const ss__smp_ops *ss__smp_ops_of(uint32_t kind)
{
    return ss__smp_ops_table[kind]();
}

/* The rows of a kind's slot constants (the words of a group: rows x SS__SMP_G) */
SS__INLINE uint32_t ss__smp_nc(uint32_t kind)
{
    return ss__smp_ops_of(kind)->rows;
}

/* The first lazy lane from lane k on (8: none) */
SS__INLINE uint32_t ss__smp_next_lazy(const ss_sampler *s, uint32_t k)
{
    uint32_t z = s->lazy_ & ~(((uint32_t)1 << k) - 1u);
    return z ? ss__ctz32(z) : SS__SMP_G;
}

/* The group just made holds slot `slot` and starts at g0: the gets go on from there. */
SS__INLINE void ss__smp_took(ss_sampler *s, uint32_t slot, uint32_t g0)
{
    s->gk_ = slot - g0;
    s->gbase_ = g0;
}

/* The cached constants of the group of slot g0 (g0 < SS__SMP_CSLOTS) of a sampler of `kind` */
SS__INLINE uint32_t *ss__smp_cgroup(const ss_sampler *s, uint32_t kind, uint32_t g0)
{
    return s->consts_ + (size_t)(g0 / SS__SMP_G) * ss__smp_nc(kind) * SS__SMP_G;
}

/* A kind with orders (ss__smp_ops) at spp = 2^m <= SS__SMP_PMAX: each cached group keeps a
   table of its slots' index orders on the pixel, 8 16-bit entries (the slots' permuted index)
   per index, made once the renderer has come back to the group on the pixel three times, and
   marked by row 9 of the group's constants (1: made). A sample then starts from a load, not
   from the permutation's chain of multiplies. 64 spp bytes; none where size_t has 16 bits. */
#if defined(SIZE_MAX) && SIZE_MAX <= 0xffffu
#define SS__SMP_PMAX 0u
#else
#define SS__SMP_PMAX 256u
#endif
SS__INLINE uint32_t ss__smp_pwords(ss_kind kind, uint32_t spp)
{
    return ss__smp_ops_of((uint32_t)kind)->orders && spp > 1u && (spp & (spp - 1u)) == 0u &&
                   spp <= SS__SMP_PMAX
               ? (SS__SMP_CSLOTS / SS__SMP_G) * spp * (SS__SMP_G / 2u)
               : 0u;
}

/* The entries of index i of the group of slot g0 */
SS__INLINE const uint16_t *ss__smp_ptab(const ss_sampler *s, uint32_t g0, uint32_t i)
{
    return (const uint16_t *)(const void *)s->ptab_ + ((size_t)(g0 / SS__SMP_G) * s->spp_ + i) * SS__SMP_G;
}

/* 1 when the group constants c have their table of orders (row 9) */
SS__INLINE int ss__smp_ptab_made(const uint32_t *c)
{
    return c[9u * SS__SMP_G] == 1u;
}

/* 1 when the cached group g0's extra table (PJ's flips, jittered's orders) is to be made now:
   the third time the renderer takes the group again on the same pixel, so that a renderer
   that comes for one or two samples a visit never pays for it (made: it is there already) */
SS__INLINE int ss__smp_due(ss_sampler *s, int made, uint32_t g0)
{
    uint32_t sh = 8u * (g0 / SS__SMP_G), n;
    if (made) return 0;
    n = ((s->puse_ >> sh) & 0xffu) + 1u;
    s->puse_ = (s->puse_ & ~((uint32_t)0xffu << sh)) | (n << sh);
    return n >= 3u;
}

/* d[0] = m, d[2], d[3]: a multiplier and shift with (j * d[2]) >> d[3] == j / m for every
   j < 2^31 (Granlund-Montgomery, as ss__cmj_init's). */
SS__INLINE void ss__smp_divisor(uint32_t m, uint32_t *d)
{
    uint32_t l = 0;
    while (((uint64_t)1 << l) < m) ++l;
    d[0] = m;
    d[3] = 31u + l;
    d[2] = (uint32_t)(((((uint64_t)1) << d[3]) + m - 1u) / m);
}

SS__INLINE uint32_t ss__smp_round_seed(uint32_t ps, uint32_t r)
{
    return r ? ss__hash(ps + 0x9e3779b9u * r) : ps;
}

SSDEF uint32_t ss_sampler_pixel_seed(const ss_sampler *s, uint32_t px, uint32_t py, uint32_t r)
{
    uint32_t h = s ? s->hseed_ : 0u;
    return ss__smp_round_seed(ss__hash(ss__hash(h ^ px) + ss__hash(py ^ 0x510e527fu)), r);
}

/* The order of a slot's indices, as ss_pad_index gives it (d = 0: none). */
SS__INLINE uint32_t ss__smp_pad(const ss_sampler *s, uint32_t h, uint32_t hh, uint32_t d,
                                uint32_t i)
{
    uint32_t order = ss__kind_order[s->kind_];
    if (d == 0u) return i;
    if ((order & SS__ORDER_SEQ) == SS__ORDER_SEQ)
        return ss__pad_seq(s->spp_, s->m_, h, hh, i, order == SS__ORDER_PRE);
    if (order == SS__ORDER_SET && s->spp_ > 1u) {
        ss__perm q;
        q.l = s->spp_;
        q.w = s->pw_;
        q.p = h;
        q.add = hh;
        return ss__permute(&q, i);
    }
    return i;
}

/* The constants of the group of slots g0 .. g0 + 7 of the pixel seed ps (see ss__smp_ops):
   the pattern seeds and index orders here, the kind's rows from its consts. */
static void ss__smp_consts(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    const ss__smp_ops *ops = ss__smp_ops_of(s->kind_);
    uint32_t order = ss__kind_order[s->kind_], l, k;
    for (l = 0; l < SS__SMP_G; ++l) {
        uint32_t d = g0 + l, c0 = ss_pad_seed(ps, d), c1 = 0, c2 = 0;
        if (d != 0u) {
            if ((order & SS__ORDER_SEQ) == SS__ORDER_SEQ) {
                c1 = ss__pad_owen_key(ps, d);
                c2 = ss__pad_high_key(ps, d);
            } else if (order == SS__ORDER_SET && s->spp_ > 1u) {
                c1 = ss__key(c0, 0x7ffffffeu);
                c2 = c1 % s->spp_;
            }
        }
        c[l] = c0;
        c[SS__SMP_G + l] = c1;
        c[2u * SS__SMP_G + l] = c2;
        for (k = 3; k < ops->rows; ++k) c[k * SS__SMP_G + l] = 0u;
        if (ops->consts) ops->consts(s, c + l);
    }
}

/* The constants of the kinds that scramble a digital sequence with Owen's scramble (Sobol,
   PMJ02's digital form; their ops take these): rows 3, 4 the pre-hashed Owen seeds of x and y,
   ss_sobol_at's */
#if !defined(STRATSAMP_NO_QMC) || !defined(STRATSAMP_NO_PROGRESSIVE)
static void ss__smp_consts_owen2(const ss_sampler *s, uint32_t *c)
{
    (void)s;
    c[3u * SS__SMP_G] = ss__owen_seed(ss__key(c[0], 0u));
    c[4u * SS__SMP_G] = ss__owen_seed(ss__key(c[0], 1u));
}
#endif

/* Blue noise: the Morton index of the pixel (the low (32 - m) / 2 bits of each coordinate,
   x in the even bits) above the sample's m bits, Owen-scrambled as a whole by the slot's key
   (rows: c[0] the pattern seed, c[1] the key, c[2], c[3] the pre-hashed Owen seeds of x and
   y of the kind's digital form). */
SS__INLINE uint32_t ss__smp_bn_bits(uint32_t m)
{
    return m + ((32u - m) & ~(uint32_t)1);
}

static void ss__smp_bn_consts(const ss_sampler *s, uint32_t round, uint32_t g0, uint32_t *c)
{
    uint32_t base = ss__hash(s->hseed_ ^ 0x9b05688cu ^ (0x9e3779b9u * round)), l;
    for (l = 0; l < SS__SMP_G; ++l) {
        uint32_t c0 = ss_pad_seed(base, g0 + l + 1u);
        c[l] = c0;
        c[SS__SMP_G + l] = ss__owen_seed(ss__key(c0, 0x7fffffffu));
        c[2u * SS__SMP_G + l] = ss__owen_seed(ss__key(c0, 0u));
        c[3u * SS__SMP_G + l] = ss__owen_seed(ss__key(c0, 1u));
        c[4u * SS__SMP_G + l] = c[5u * SS__SMP_G + l] = 0u;
    }
}

SS__INLINE uint32_t ss__smp_morton(uint32_t x, uint32_t y, uint32_t bits)
{
    uint32_t v = 0, b;
    for (b = 0; b < bits; ++b) {
        v |= ((x >> b) & 1u) << (2u * b);
        v |= ((y >> b) & 1u) << (2u * b + 1u);
    }
    return v;
}

/* Blue noise: index g of slot l's sequence, from the scramble of the pixel's index bits */
SS__INLINE uint32_t ss__smp_bn_index(const ss_sampler *s, const uint32_t *c, uint32_t l)
{
    return ss__reverse(ss__owen_rev(s->rev_, c[SS__SMP_G + l])) >> (32u - ss__smp_bn_bits(s->m_));
}

/* The group in blue-noise mode: the kind's (the flag needs one that has bn) */
static void ss__smp_bn_group(const ss_sampler *s, const uint32_t *c, uint32_t *o)
{
    const ss__smp_ops *ops = ss__smp_ops_of(s->kind_);
    uint32_t l;
    if (ops->bn) {
        ops->bn(s, c, o);
        return;
    }
    for (l = 0; l < 2u * SS__SMP_G; ++l) o[l] = 0u;
}

/* Batch kinds: the pool of 2^b patterns per sampler seed and round (the section's BATCH
   paragraph). b, from spp: */
SS__INLINE uint32_t ss__smp_pool_bits(uint32_t spp)
{
    uint32_t m = ss__log2_ceil(spp);
    return m >= 11u ? 5u : m <= 4u ? 12u : 16u - m;
}

/* The pool id of the slot of pattern seed c0 */
SS__INLINE uint32_t ss__smp_pool_id(uint32_t spp, uint32_t c0)
{
    return ss__hash(c0 ^ 0x7c3a91d5u) >> (32u - ss__smp_pool_bits(spp));
}

/* The seed of pattern id of round r of the sampler of hashed seed hs */
SS__INLINE uint32_t ss__smp_pool_seed(uint32_t hs, uint32_t r, uint32_t id)
{
    return ss__key(ss__smp_round_seed(ss__hash(hs ^ 0x3c6ef372u), r), id);
}

/* A batch kind's rows 3, 4 (ss__smp_ops' consts): the slot's pool id and pattern seed */
SS__INLINE void ss__smp_consts_pool(const ss_sampler *s, uint32_t *c)
{
    uint32_t id = ss__smp_pool_id(s->spp_, c[0]);
    c[3u * SS__SMP_G] = id;
    c[4u * SS__SMP_G] = ss__smp_pool_seed(s->hseed_, s->pr_, id);
}

SSDEF uint32_t ss_sampler_pattern_seed(const ss_sampler *s, uint32_t px, uint32_t py, uint32_t r,
                                       uint32_t d)
{
    uint32_t c0 = ss_pad_seed(ss_sampler_pixel_seed(s, px, py, r), d);
    if (!s || s->how_ != SS__SMP_BATCH) return c0;
    return ss__smp_pool_seed(s->hseed_, r, ss__smp_pool_id(s->spp_, c0));
}

/* Batch kinds: the pattern entry of a slot (2 tag words, the pattern's seed and id, then 2 spp
   point words). */
SS__INLINE size_t ss__smp_entry_words(uint32_t spp)
{
    return 2u + 2u * (size_t)spp;
}

/* Makes the slot's pattern: the kind's make (ss_generate's points of the pattern seed, by
   default); a Poisson or Bridson set short of spp points is completed by further sets of the
   same kind, each made for the count still missing (a few rounds; independent random points if
   one ever fails). */
static int ss__smp_make(const ss_sampler *s, uint32_t seed, uint32_t *w)
{
    uint32_t spp = s->spp_, have = 0, round = 0;
    int (*make)(uint32_t, uint32_t, void *, void *) = ss__smp_ops_of(s->kind_)->make;
    int err = SS_OK;
    while (have < spp) {
        uint32_t rs = round ? ss__hash(seed + 0x632be5abu * round) : seed;
        int r = make ? make(rs, spp - have, w + 2u * (size_t)have, s->scr_)
                     : ss__gen_table[s->kind_](rs, spp - have, w + 2u * (size_t)have);
        if (r < 0 && err == SS_OK) err = r;
        if (r <= 0 || ++round > 64u) break;
        have += (uint32_t)r;
    }
    if (have < spp) {
        uint32_t kx = ss__key(seed, 0x5eedu), ky = ss__key(seed, 0x5eeeu), i;
        for (i = have; i < spp; ++i) {
            w[2u * (size_t)i] = ss__rand(kx, i);
            w[2u * (size_t)i + 1u] = ss__rand(ky, i);
        }
    }
    return err;
}

/* The cache entry of slot d (lane constants c): the entry of its pool id when the entries
   hold the whole pool, else the slot's own (slots past the entries share them: a pattern is
   made again when its entry holds another, more time, never more memory) */
SS__INLINE uint32_t *ss__smp_entry_of(const ss_sampler *s, const uint32_t *c, uint32_t d)
{
    size_t k = s->pool_ ? c[3u * SS__SMP_G] : d < s->ncache_ ? d : d % s->ncache_;
    return s->cache_ + k * ss__smp_entry_words(s->spp_);
}

/* 1 when entry e holds the slot's pattern (the seed alone decides the points: a match is
   never another pattern's) */
SS__INLINE int ss__smp_entry_has(const uint32_t *e, const uint32_t *c)
{
    return e[0] == c[4u * SS__SMP_G] && e[1] == c[3u * SS__SMP_G];
}

/* The points of slot d's pattern (lane constants c), made into its entry when it holds
   another (ncache_ > 0) */
SS__INLINE const uint32_t *ss__smp_batch_entry(ss_sampler *s, const uint32_t *c, uint32_t d)
{
    uint32_t *e = ss__smp_entry_of(s, c, d);
    if (!ss__smp_entry_has(e, c)) {
        int r = ss__smp_make(s, c[4u * SS__SMP_G], e + 2);
        e[0] = c[4u * SS__SMP_G];
        e[1] = c[3u * SS__SMP_G];
        if (r < 0) s->status_ = r;
    }
    return e + 2;
}

/* Lane l of the group (slot g0 + l, lane constants c) from its index j: the point, or with
   `defer` and no pattern made yet the index itself, the lane left to ss__smp_lane */
SS__INLINE void ss__smp_batch_lane(ss_sampler *s, const uint32_t *c, uint32_t g0, uint32_t l, uint32_t j,
                                   int defer)
{
    uint32_t d = g0 + l;
    const uint32_t *e = ss__smp_entry_of(s, c, d);
    if (!ss__smp_entry_has(e, c)) {
        if (defer) {
            s->grp_[2u * l] = j;
            s->lazy_ |= (uint32_t)1 << l;
            return;
        }
        e = ss__smp_batch_entry(s, c, d); /* (its points) */
    } else {
        e += 2;
    }
    s->grp_[2u * l] = e[2u * (size_t)j];
    s->grp_[2u * l + 1u] = e[2u * (size_t)j + 1u];
}

static void ss__smp_batch_point(ss_sampler *s, const uint32_t *c, uint32_t g0, uint32_t l, int defer)
{
    uint32_t d = g0 + l;
    if (s->ncache_ == 0u) { /* no memory at all: independent random points */
        s->grp_[2u * l] = ss__rand(ss__key(c[0], 0x5eedu), s->pidx_);
        s->grp_[2u * l + 1u] = ss__rand(ss__key(c[0], 0x5eeeu), s->pidx_);
        s->status_ = SS_ERR_NOMEM;
        return;
    }
    ss__smp_batch_lane(s, c, g0, l, ss__smp_pad(s, c[SS__SMP_G], c[2u * SS__SMP_G], d, s->pidx_), defer);
}

/* Random access: the index stage of the group (each slot's padded index, the steps of
   ss__pad_seq written as fixed-count loops over the lanes with the keys precomputed, which
   compilers vectorise), then the kind's lanes. */
SS__SMP_BODY void ss__smp_at_group(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                   uint32_t *o)
{
    const ss__smp_ops *ops = ss__smp_ops_of(s->kind_);
    uint32_t j[SS__SMP_G], l, i = s->pidx_, m = s->m_;
    if (s->ixhow_ == 1u || s->ixhow_ == 2u) { /* SEQ, spp = 2^m: ss__pad_seq without walks */
        uint32_t rl = s->rev_, rq = s->revq_, k = s->qk_;
        uint32_t qb = (uint32_t)1 << k;
        for (l = 0; l < SS__SMP_G; ++l)
            j[l] = ss__top_bits(ss__reverse(ss__owen_rev(rl, c[SS__SMP_G + l])), m);
        if (s->ixhow_ == 2u) {
            for (l = 0; l < SS__SMP_G; ++l) {
                uint32_t hi = ss__top_bits(ss__reverse(ss__owen_rev(rq, c[2u * SS__SMP_G + l])), k);
                j[l] |= (k ? (qb | hi) : 1u) << m;
            }
        }
        if (g0 == 0u) j[0] = i;
    } else {
        for (l = 0; l < SS__SMP_G; ++l)
            j[l] = ss__smp_pad(s, c[SS__SMP_G + l], c[2u * SS__SMP_G + l], g0 + l, i);
    }
    if (ops->lanes) {
        ops->lanes(s, c, j, o);
        return;
    }
    for (l = 0; l < SS__SMP_G; ++l) ss__at_table[s->kind_](c[l], s->spp_, j[l], o + 2u * l);
}

/* kept out of ss__smp_fill (which holds two constant blocks of its own), so that neither
   frame passes 1024 bytes on 8-bit targets */
SS__NOINLINE static void ss__smp_at_group_plain(const ss_sampler *s, const uint32_t *c,
                                                uint32_t g0, uint32_t *o)
{
    ss__smp_at_group(s, c, g0, o);
}

#if SS__X86_AVX2
/* The index stage of a PRE kind, or of a SEQ kind at spp not a power of two, index below spp
   (m >= 1): ss__pad_seq's walk, every lane's ss__owen_pre of m bits until it lands below spp,
   the lanes that have landed kept (the walk ends: each lane's scramble is a bijection of its
   octave; at spp = 2^m after one step) */
SS__INLINE SS__AVX2 __m256i ss__smp_v_seq_walk(const ss_sampler *s, __m256i h)
{
    uint32_t m = s->m_;
    __m256i mul = ss__v_owen_mul(h), n = ss__v_u(s->spp_), j = ss__v_u(s->pidx_), go = ss__v_u(0xffffffffu);
    do {
        __m256i v = ss__v_srl(ss__v_rev(ss__v_owen_rev(ss__v_rev(ss__v_sll(j, 32u - m)), h, mul)), 32u - m);
        __m256i b = _mm256_or_si256(j, _mm256_srli_epi32(j, 1));
        b = _mm256_or_si256(b, _mm256_srli_epi32(b, 2));
        b = _mm256_or_si256(b, _mm256_srli_epi32(b, 4));
        b = _mm256_or_si256(b, _mm256_srli_epi32(b, 8));
        b = _mm256_or_si256(b, _mm256_srli_epi32(b, 16)); /* ss__below_lead: b >> 1 */
        v = _mm256_xor_si256(j, _mm256_and_si256(_mm256_xor_si256(v, j), _mm256_srli_epi32(b, 1)));
        j = _mm256_blendv_epi8(j, v, go);
        go = _mm256_cmpeq_epi32(_mm256_max_epu32(j, n), j); /* j >= spp: another step */
    } while (!_mm256_testz_si256(go, go));
    return j;
}

/* The AVX2 side of the spine, for the kinds' AVX2 kernels (ss__smp_ops): the SEQ index stage
   of spp = 2^m (ixhow_ 1, 2, or 3: the inline start's, from the sampler's table or the index)
   and of other spp below spp (ixhow_ 0: the walk above), the `levels` of the index bits it
   leaves, slot 0's own index, and the fill's short way. */
SS__SMP_BODY SS__AVX2 int ss__smp_v_seq(const ss_sampler *s, const uint32_t *c, __m256i *jo)
{
    uint32_t m = s->m_, ix = s->ixhow_;
    __m256i h, rl, j, zero = _mm256_setzero_si256();
    if (ix == 0u && ss__kind_order[s->kind_] == SS__ORDER_SEQ && s->how_ == SS__SMP_AT &&
        (s->spp_ & (s->spp_ - 1u)) != 0u && s->pidx_ < s->spp_) {
        *jo = ss__smp_v_seq_walk(s, ss__v_ld(c + SS__SMP_G));
        return 1;
    }
    if (ix != 1u && ix != 2u && ix != 3u) return 0;
    h = ss__v_ld(c + SS__SMP_G);
    if (ix == 3u && s->qtab_) {
        j = ss__v_owen_rev_post(ss__v_u(s->qtab_[s->pidx_]), h, ss__v_owen_mul(h));
    } else {
        if (ix == 3u)
            rl = m ? ss__v_rev(ss__v_u((s->pidx_ & (((uint32_t)1 << m) - 1u)) << (32u - m))) : zero;
        else
            rl = ss__v_u(s->rev_);
        j = ss__v_owen_rev(rl, h, ss__v_owen_mul(h));
    }
    j = ss__v_rev(j);
    j = m ? ss__v_srl(j, 32u - m) : zero;
    if (ix == 2u) {
        uint32_t k = s->qk_;
        __m256i hh = ss__v_ld(c + 2u * SS__SMP_G), q;
        q = ss__v_rev(ss__v_owen_rev(ss__v_u(s->revq_), hh, ss__v_owen_mul(hh)));
        q = k ? _mm256_or_si256(ss__v_srl(q, 32u - k), ss__v_u((uint32_t)1 << k)) : ss__v_u(1u);
        j = _mm256_or_si256(j, ss__v_sll(q, m));
    }
    *jo = j;
    return 1;
}

/* the index bits the SEQ stage's indices have */
SS__INLINE uint32_t ss__smp_v_levels(const ss_sampler *s)
{
    return s->ixhow_ >= 3u ? s->m_ : s->jbits_;
}

/* slot 0 takes the index itself (dimension 0 keeps the kind's own order) */
SS__INLINE SS__AVX2 __m256i ss__smp_v_slot0(const ss_sampler *s, __m256i j, uint32_t g0)
{
    return g0 == 0u ? _mm256_blend_epi32(j, ss__v_u(s->pidx_), 1) : j;
}

/* The group of the sampler's kind through its AVX2 kernel, or the portable one (0). */
SS__AVX2 static int ss__smp_at_group_avx2(const ss_sampler *s, const uint32_t *c,
                                          uint32_t g0, uint32_t *o, float *of)
{
    const ss__smp_ops *ops = ss__smp_ops_of(s->kind_);
    if (ops->group_avx2) return ops->group_avx2(s, c, g0, o, of);
    ss__smp_at_group_plain(s, c, g0, o);
    return 0;
}

/* A batch kind's group with a SET order (spp > 1), or a SEQ or PRE order (spp > 1): the 8
   slots' orders of the index at once (ss__smp_pad: a permutation, ss__pad_seq's scramble of
   the m bits for SEQ at spp = 2^m, which needs no walk there, or its walk), then each slot's
   point from its pattern; 0 where the portable way is taken */
SS__AVX2 static int ss__smp_batch_group_avx2(ss_sampler *s, const uint32_t *c, uint32_t g0, int defer)
{
    uint32_t j[SS__SMP_G], l, order = ss__kind_order[s->kind_], m = s->m_;
    __m256i v;
    if (s->spp_ < 2u || s->ncache_ == 0u) return 0;
    if (order == SS__ORDER_SET) {
        v = ss__v_permute(ss__v_u(s->pidx_), s->pw_, ss__v_ld(c + SS__SMP_G), ss__v_ld(c + 2u * SS__SMP_G),
                          s->spp_);
    } else if ((order & SS__ORDER_SEQ) == SS__ORDER_SEQ && s->pidx_ < s->spp_) {
        __m256i h = ss__v_ld(c + SS__SMP_G);
        if (order == SS__ORDER_SEQ && s->spp_ == (uint32_t)1 << m) { /* aligned blocks: no walk */
            v = ss__v_owen_rev(ss__v_u(ss__reverse(s->pidx_ << (32u - m))), h, ss__v_owen_mul(h));
            v = ss__v_srl(ss__v_rev(v), 32u - m);
        } else {
            v = ss__smp_v_seq_walk(s, h);
        }
    } else {
        return 0;
    }
    _mm256_storeu_si256((__m256i *)(void *)j, ss__smp_v_slot0(s, v, g0));
    for (l = 0; l < SS__SMP_G; ++l) ss__smp_batch_lane(s, c + l, g0, l, j[l], defer);
    return 1;
}

/* The fill's short way for one kind (its AVX2 group kernel a constant, so the fill runs a
   small function that keeps only the kind's steps): the group of the next slot when its
   constants are kept, 0 when they are not (ss__smp_fill then does everything). A kind's
   setup puts it in s->ff_ where ss__smp_fast_ok holds. rows: the kind's; `extra` runs before
   the kernel, with cs the group's constants (PJ's flips, jittered's orders when due). */
#define SS__SMP_FASTFILL(name, kernel, rows, s, g0, cs, extra)                                     \
    SS__AVX2 static int name(ss_sampler *s)                                                        \
    {                                                                                              \
        uint32_t g0 = (s->gbase_ + s->gk_) & ~(SS__SMP_G - 1u), *cs;                               \
        if (g0 >= SS__SMP_CSLOTS || !((s->cvalid_ >> (g0 / SS__SMP_G)) & 1u)) return 0;            \
        cs = s->consts_ + (size_t)(g0 / SS__SMP_G) * (rows) * SS__SMP_G;                           \
        extra;                                                                                     \
        if (!kernel(s, cs, g0, s->grp_, s->grpf_)) return 0;                                       \
        ss__smp_took(s, s->gbase_ + s->gk_, g0);                                                   \
        return 1;                                                                                  \
    }

/* A kind's AVX2 group (ss__smp_group_<fn>_avx2, its ops' group) and its fill's short way
   (ss__smp_ff_<fn>, its ops' fast) from its kernel ss__smp_kernel_<fn>_avx2.
   Why a kernel is a second body of the kind's lanes (ss__smp_lanes_<fn>), not the lanes
   compiled twice as SS__TWICE does: the kernel keeps a group's index stage, the kind's steps
   and the float conversion in eight-lane registers from the constants to the interleaved
   store, where the compiler vectorises each lane loop of the portable body on its own,
   through memory; the lanes compiled for AVX2 take several times the kernel's time per
   sample on the renderer pattern (make bench: the comparison table of examples/results).
   tests/test_sampler.c compares every kernel with the lanes bit for bit. */
#define SS__SMP_AVX2_FILLS(fn, rows, s, g0, cs, extra)                                             \
    SS__AVX2 static int ss__smp_group_##fn##_avx2(const ss_sampler *ss__s, const uint32_t *ss__c,  \
                                                  uint32_t ss__g0, uint32_t *ss__o, float *ss__of) \
    {                                                                                              \
        return ss__smp_kernel_##fn##_avx2(ss__s, ss__c, ss__g0, ss__o, ss__of);                    \
    }                                                                                              \
    SS__SMP_FASTFILL(ss__smp_ff_##fn, ss__smp_kernel_##fn##_avx2, rows, s, g0, cs, extra)

/* ss__key(seed, dim) lane by lane for a vector of dims: ss__hash(ss__hash(seed ^ a) + g (dim + 1)) */
SS__INLINE SS__AVX2 __m256i ss__v_key_h(__m256i h0, uint32_t dim)
{
    return ss__v_hash(_mm256_add_epi32(h0, ss__v_u(0x9e3779b9u * (dim + 1u))));
}

/* The common rows of ss__smp_consts for 8 slots at once (for the kinds' consts_avx2): c0 the
   pattern seeds ss_pad_seed(ps, d), h0 their first hash (ss__v_key_h's), d0 the mask of slot 0,
   and for a sequence (seq) the Owen keys of the index order, stored as rows 0 .. 2. */
SS__SMP_BODY SS__AVX2 __m256i ss__smp_v_consts_base(uint32_t ps, uint32_t g0, int seq,
                                                    uint32_t *c, __m256i *d0o)
{
    __m256i d = _mm256_add_epi32(ss__v_u(g0), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    __m256i c0, h0, z = _mm256_setzero_si256(), c1 = z, c2 = z;
    __m256i d0 = _mm256_cmpeq_epi32(d, z);
    /* c0 = ss_pad_seed(ps, d): ss__key(ps ^ 0x2545f491, d), ps itself for d = 0 */
    c0 = ss__v_hash(_mm256_add_epi32(ss__v_u(ss__hash(ps ^ 0x2545f491u ^ 0xa511e9b3u)),
                                     _mm256_mullo_epi32(ss__v_u(0x9e3779b9u),
                                                        _mm256_add_epi32(d, ss__v_u(1u)))));
    c0 = _mm256_blendv_epi8(c0, ss__v_u(ps), d0);
    h0 = ss__v_hash(_mm256_xor_si256(c0, ss__v_u(0xa511e9b3u)));
    if (seq) { /* ss__pad_owen_key, ss__pad_high_key: owen seeds of keys 0x7fffffff, 0x7ffffffd */
        c1 = ss__v_hash(_mm256_xor_si256(ss__v_key_h(h0, 0x7fffffffu), ss__v_u(0x79c68e4au)));
        c2 = ss__v_hash(_mm256_xor_si256(ss__v_key_h(h0, 0x7ffffffdu), ss__v_u(0x79c68e4au)));
    }
    _mm256_storeu_si256((__m256i *)(void *)c, c0);
    _mm256_storeu_si256((__m256i *)(void *)(c + SS__SMP_G), _mm256_andnot_si256(d0, c1));
    _mm256_storeu_si256((__m256i *)(void *)(c + 2u * SS__SMP_G), _mm256_andnot_si256(d0, c2));
    *d0o = d0;
    return h0;
}

/* rows 3 .. rows - 1 of the group: r3, r4, r5, then zeros */
SS__INLINE SS__AVX2 void ss__smp_v_consts_rest(uint32_t *c, uint32_t rows, __m256i r3, __m256i r4,
                                              __m256i r5)
{
    uint32_t k;
    _mm256_storeu_si256((__m256i *)(void *)(c + 3u * SS__SMP_G), r3);
    _mm256_storeu_si256((__m256i *)(void *)(c + 4u * SS__SMP_G), r4);
    _mm256_storeu_si256((__m256i *)(void *)(c + 5u * SS__SMP_G), r5);
    for (k = 6; k < rows; ++k) _mm256_storeu_si256((__m256i *)(void *)(c + k * SS__SMP_G), _mm256_setzero_si256());
}

#if !defined(STRATSAMP_NO_QMC) || !defined(STRATSAMP_NO_PROGRESSIVE)
/* ss__smp_consts_owen2, 8 slots at once */
SS__AVX2 static int ss__smp_consts_owen2_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i d0, h0 = ss__smp_v_consts_base(ps, g0, 1, c, &d0);
    (void)s;
    ss__smp_v_consts_rest(c, SS__SMP_NC_LESS,
                          ss__v_hash(_mm256_xor_si256(ss__v_key_h(h0, 0u), ss__v_u(0x79c68e4au))),
                          ss__v_hash(_mm256_xor_si256(ss__v_key_h(h0, 1u), ss__v_u(0x79c68e4au))),
                          _mm256_setzero_si256());
    return 1;
}
#endif

/* Rows 0 .. 2 of a SET kind's slots at a power-of-two spp (the rotation p % spp a mask): the
   pattern seeds and the permutation's key and rotation; returns the seeds' first hash
   (ss__v_key_h's). Jittered's and Hammersley's consts_avx2. */
SS__SMP_BODY SS__AVX2 __m256i ss__smp_v_consts_set(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i d0, h0 = ss__smp_v_consts_base(ps, g0, 0, c, &d0), c1 = ss__v_key_h(h0, 0x7ffffffeu);
    _mm256_storeu_si256((__m256i *)(void *)(c + SS__SMP_G), _mm256_andnot_si256(d0, c1));
    _mm256_storeu_si256((__m256i *)(void *)(c + 2u * SS__SMP_G),
                        _mm256_andnot_si256(d0, _mm256_and_si256(c1, ss__v_u(s->spp_ - 1u))));
    return h0;
}

/* 1 when spp is a power of two above 1: the AVX2 kernels' grids of 2^k cells */
SS__INLINE int ss__smp_pow2(const ss_sampler *s)
{
    return s->spp_ >= 2u && (s->spp_ & (s->spp_ - 1u)) == 0u;
}

/* A SET kind's orders (jittered's, Hammersley's: ss__smp_ops' orders, ss__smp_ptab): the table of the group g0's orders on the
   pixel, entry i of slot l the slot's Kensler permutation of i, as the kernel makes it */
SS__INLINE SS__AVX2 void ss__smp_ptab_make(ss_sampler *s, uint32_t *c, uint32_t g0)
{
    uint16_t *t = (uint16_t *)(void *)s->ptab_ + (size_t)(g0 / SS__SMP_G) * s->spp_ * SS__SMP_G;
    __m256i p = ss__v_ld(c + SS__SMP_G), add = ss__v_ld(c + 2u * SS__SMP_G);
    uint32_t i;
    for (i = 0; i < s->spp_; ++i) {
        __m256i v = ss__v_permute(ss__v_u(i), s->pw_, p, add, s->spp_);
        /* the 8 words as 16-bit entries (each < spp <= 2^16), in order */
        v = _mm256_permute4x64_epi64(_mm256_packus_epi32(v, v), 0x08);
        _mm_storeu_si128((__m128i *)(void *)(t + (size_t)i * SS__SMP_G), _mm256_castsi256_si128(v));
    }
    c[9u * SS__SMP_G] = 1u;
}

/* A SET kind's padded indices of the group at a power-of-two spp: each slot's Kensler
   permutation of the index, or its entry in the group's table of orders once made */
SS__SMP_BODY SS__AVX2 __m256i ss__smp_v_set_index(const ss_sampler *s, const uint32_t *c, uint32_t g0)
{
    __m256i j;
    if (ss__smp_ptab_made(c))
        j = _mm256_cvtepu16_epi32(_mm_loadu_si128((const __m128i *)(const void *)ss__smp_ptab(s, g0, s->pidx_)));
    else
        j = ss__v_permute(ss__v_u(s->pidx_), s->pw_, ss__v_ld(c + SS__SMP_G),
                          ss__v_ld(c + 2u * SS__SMP_G), s->spp_);
    return ss__smp_v_slot0(s, j, g0);
}

/* ss__smp_consts through the kind's AVX2 form, 0 where it has none for this sampler */
SS__AVX2 static int ss__smp_consts_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    const ss__smp_ops *ops = ss__smp_ops_of(s->kind_);
    return ops->consts_avx2 ? ops->consts_avx2(s, ps, g0, c) : 0;
}

/* Blue noise, AVX2: index g of the 8 slots' sequences (ss__smp_bn_index) */
SS__INLINE SS__AVX2 __m256i ss__smp_v_bn_index(const ss_sampler *s, const uint32_t *c)
{
    __m256i h = ss__v_ld(c + SS__SMP_G);
    return ss__v_srl(ss__v_rev(ss__v_owen_rev(ss__v_u(s->rev_), h, ss__v_owen_mul(h))),
                     32u - ss__smp_bn_bits(s->m_));
}

SS__AVX2 static void ss__smp_bn_group_avx2(const ss_sampler *s, const uint32_t *c, uint32_t *o)
{
    const ss__smp_ops *ops = ss__smp_ops_of(s->kind_);
    if (ops->bn_avx2) ops->bn_avx2(s, c, o);
    else ss__smp_bn_group(s, c, o);
}
#endif

/* 1 when the fill's short way may serve the sampler (a kind's setup then sets s->ff_): the
   AVX2 kernels, random access, spp = 2^m */
SS__INLINE int ss__smp_fast_ok(const ss_sampler *s)
{
    return s->simd_ && s->how_ == SS__SMP_AT && (s->spp_ & (s->spp_ - 1u)) == 0u;
}

/* The inline start's index stage, as ss__sampler_start makes it for an index below spp
   (ixhow_ 3: a sequence at spp = 2^m, 4: any other kind with random access). */
SS__INLINE void ss__smp_ready(ss_sampler *s)
{
    if (s->ixhow_ >= 3u) {
        uint32_t m = s->m_;
        s->jbits_ = m;
        if (s->ixhow_ == 3u) {
            s->rev_ = m ? ss__reverse((s->pidx_ & (((uint32_t)1 << m) - 1u)) << (32u - m)) : 0u;
            s->ixhow_ = 1u;
        } else
            s->ixhow_ = 0u;
    }
}

/* The group of slot `slot` from its constants at w (have: they are made already; kept: w is
   the sampler's own, so a batch kind's lanes may wait for their patterns until a 2D get reads
   them, ss__smp_lane). */
static void ss__smp_fill_from(ss_sampler *s, uint32_t slot, uint32_t *w, int have, int kept)
{
    uint32_t g0 = slot & ~(SS__SMP_G - 1u), l;
    const uint32_t *cs = w;
    int fl = 0; /* fl: the kernel wrote grpf_ too */
    s->lazy_ = 0;
    if (!have) {
        if (s->how_ == SS__SMP_BN) ss__smp_bn_consts(s, s->pidx_, g0, w);
#if SS__X86_AVX2
        else if (s->simd_ && ss__smp_consts_avx2(s, s->pseed_, g0, w)) (void)0;
#endif
        else ss__smp_consts(s, s->pseed_, g0, w);
    }
    if (s->how_ == SS__SMP_AT) {
#if SS__X86_AVX2
        if (s->simd_) fl = ss__smp_at_group_avx2(s, cs, g0, s->grp_, s->grpf_);
        else
#endif
            ss__smp_at_group_plain(s, cs, g0, s->grp_);
    } else if (s->how_ == SS__SMP_BN) {
#if SS__X86_AVX2
        if (s->simd_) ss__smp_bn_group_avx2(s, cs, s->grp_);
        else
#endif
            ss__smp_bn_group(s, cs, s->grp_);
    } else {
#if SS__X86_AVX2
        if (s->simd_ && ss__smp_batch_group_avx2(s, cs, g0, kept)) (void)0;
        else
#endif
            for (l = 0; l < SS__SMP_G; ++l) /* lane l's constants: (cs + l)[k * SS__SMP_G] */
                ss__smp_batch_point(s, cs + l, g0, l, kept);
    }
    if (!fl)
        for (l = 0; l < SS__SMP_G; ++l) {
            s->grpf_[l] = ss__to_float(s->grp_[2u * l]);
            s->grpf_[SS__SMP_G + l] = ss__to_float(s->grp_[2u * l + 1u]);
        }
    ss__smp_took(s, slot, g0);
    s->gend_ = ss__smp_next_lazy(s, slot - g0); /* (8 but for a batch kind's lazy lanes) */
}

/* A slot past the cached groups: its constants made in a frame of its own, so that the
   common way's frame (under a batch kind's pattern, the deepest) holds none of them; on an
   8-bit target that is 480 bytes of the AVR's 8192 */
SS__NOINLINE static void ss__smp_fill_far(ss_sampler *s, uint32_t slot)
{
    uint32_t cl[SS__SMP_NC * SS__SMP_G];
    ss__smp_fill_from(s, slot, cl, 0, 0);
}

static void ss__smp_fill(ss_sampler *s)
{
    uint32_t slot = s->gbase_ + s->gk_, g0 = slot & ~(SS__SMP_G - 1u), l;
    ss__smp_ready(s);
    if (s->how_ == SS__SMP_OFF) {
        for (l = 0; l < 2u * SS__SMP_G; ++l) {
            s->grp_[l] = 0u;
            s->grpf_[l] = 0.0f;
        }
        s->lazy_ = 0;
        s->gend_ = SS__SMP_G;
        ss__smp_took(s, slot, g0);
        return;
    }
    if (g0 < SS__SMP_CSLOTS && s->consts_) {
        uint32_t bit = (uint32_t)1 << (g0 / SS__SMP_G);
        int have = (s->cvalid_ & bit) != 0u;
        uint32_t *cs = ss__smp_cgroup(s, s->kind_, g0);
        void (*revisit)(ss_sampler *, uint32_t *, uint32_t) = ss__smp_ops_of(s->kind_)->revisit;
        s->cvalid_ |= bit;
        if (have && revisit && s->how_ == SS__SMP_AT) revisit(s, cs, g0);
        ss__smp_fill_from(s, slot, cs, have, 1);
    } else {
        ss__smp_fill_far(s, slot);
    }
}

static void ss__smp_clear(ss_sampler *s)
{
    STRATSAMP_MEMSET(s, 0, sizeof *s);
    s->ff_ = 0;
    s->how_ = SS__SMP_OFF;
    s->gk_ = SS__SMP_G;
    s->gend_ = SS__SMP_G;
    s->gbase_ = SS__SMP_EMPTY;
    s->status_ = SS_OK;
}

/* The checks of init; SS_OK or the error. */
static int ss__smp_check(ss_kind kind, uint32_t spp, unsigned flags)
{
    if (!ss__kind_ok(kind)) return SS_ERR_KIND;
    if (!ss__gen_table[kind]) return SS_ERR_DISABLED;
    if (spp == 0) return SS_ERR_COUNT;
    if (spp > SS__SMP_MAX_SPP) return SS_ERR_TOO_LARGE;
    if (flags & ~(unsigned)SS_SAMPLER_BLUE_NOISE) return SS_ERR_ARG;
    if ((flags & SS_SAMPLER_BLUE_NOISE) && !ss__smp_ops_of((uint32_t)kind)->bn) return SS_ERR_UNSUPPORTED;
    return SS_OK;
}

/* The inline start's table (qtab_): for a sequence with random access at spp = 2^m <=
   SS__SMP_QMAX, entry i is the first step of the index scramble of sample i, from i alone
   (ss__owen_rev_pre of the reversed index, as ss__smp_ready makes it): a renderer's sample
   then starts its index stage from a load, not from a chain of dependent steps. spp words;
   none where size_t has 16 bits. */
#if defined(SIZE_MAX) && SIZE_MAX <= 0xffffu
#define SS__SMP_QMAX 0u
#else
#define SS__SMP_QMAX 1024u
#endif
SS__INLINE uint32_t ss__smp_qwords(ss_kind kind, uint32_t spp)
{
    return ss__at_table[kind] && ss__kind_order[kind] == SS__ORDER_SEQ && (spp & (spp - 1u)) == 0u &&
                   spp <= SS__SMP_QMAX
               ? spp
               : 0u;
}

/* Words of the slot constants (the kind's rows, then 3 a slot for the 1D gets' keys: c1_) */
SS__INLINE size_t ss__smp_cwords(uint32_t kind)
{
    return (size_t)SS__SMP_CSLOTS * ss__smp_nc(kind) + 3u * (size_t)SS__SMP_C1;
}

/* Words of the constants and of the tables (qtab_, ptab_) */
SS__INLINE size_t ss__smp_fixed(ss_kind kind, uint32_t spp)
{
    return ss__smp_cwords((uint32_t)kind) + ss__smp_qwords(kind, spp) + ss__smp_pwords(kind, spp);
}

/* The tables the sampler has (after ss__smp_setup), at t: the inline start's, made here, and
   the room for a kind's orders (with the AVX2 kernels) */
static void ss__smp_tables(ss_sampler *s, uint32_t *t)
{
    uint32_t i, m = s->m_, q = ss__smp_qwords((ss_kind)s->kind_, s->spp_);
    if (s->how_ != SS__SMP_AT) return;
    if (q && s->quick_ == 1u) {
        for (i = 0; i < s->spp_; ++i) t[i] = ss__owen_rev_pre(m ? ss__reverse(i << (32u - m)) : 0u);
        s->qtab_ = t;
    }
    if (ss__smp_pwords((ss_kind)s->kind_, s->spp_) && s->simd_) s->ptab_ = t + q;
}

/* The patterns a batch kind keeps in ss_sampler_init's memory: the whole pool (ss__smp_pool_bits),
   or 8 where size_t has 16 bits (an AVR's little RAM also holds the pattern's own scratch:
   one entry a slot then, made again on each pixel) */
SS__INLINE uint32_t ss__smp_entries(uint32_t spp)
{
#if defined(SIZE_MAX) && SIZE_MAX <= 0xffffu
    (void)spp;
    return 8u;
#else
    return (uint32_t)1 << ss__smp_pool_bits(spp);
#endif
}

/* A batch kind's pattern scratch: its make's bytes for spp points, and 16 to align them */
SS__INLINE size_t ss__smp_scratch(ss_kind kind, uint32_t spp)
{
    size_t (*sz)(uint32_t) = ss__smp_ops_of((uint32_t)kind)->scratch;
    return sz ? sz(spp) + 16u : 0u;
}

/* Bytes of the constants, the table, `entries` pattern entries and their scratch (0: too many
   for a size_t). */
static size_t ss__smp_bytes(ss_kind kind, uint32_t spp, uint32_t entries)
{
    size_t b = ss__smp_fixed(kind, spp) * sizeof(uint32_t);
    if (!ss__at_table[kind]) {
        size_t ew = ss__smp_entry_words(spp) * sizeof(uint32_t), sc = ss__smp_scratch(kind, spp);
        if (entries == 0u || (size_t)entries > (((size_t)-1) - b) / ew) return 0;
        b += (size_t)entries * ew;
        if (sc > ((size_t)-1) - b) return 0;
        b += sc;
    }
    return b;
}

SSDEF size_t ss_sampler_buffer_size(ss_kind kind, uint32_t spp, unsigned flags, uint32_t entries)
{
    size_t b;
    if (ss__smp_check(kind, spp, flags) != SS_OK) return 0;
    b = ss__smp_bytes(kind, spp, entries);
    return b ? b + sizeof(uint32_t) : 0; /* room to align */
}

/* Fills the fields every mode shares; the memory is placed by the callers. */
static void ss__smp_setup(ss_sampler *s, ss_kind kind, uint32_t spp, uint32_t seed,
                          unsigned flags)
{
    s->kind_ = (uint32_t)kind;
    s->spp_ = spp;
    s->seed_ = seed;
    s->flags_ = (uint32_t)flags;
    s->m_ = ss__log2_ceil(spp);
    s->hseed_ = ss__hash(seed ^ 0x6a09e667u);
    s->pw_ = ss__perm_mask(spp);
    s->how_ = (flags & SS_SAMPLER_BLUE_NOISE) ? SS__SMP_BN
              : ss__at_table[kind]            ? SS__SMP_AT
                                              : SS__SMP_BATCH;
    s->simd_ = (uint32_t)ss__avx2();
    /* the kind's fill's short way, offered, then its setup (its constants of spp; it may take
       the short way back) */
    STRATSAMP_MEMSET(s->kc_, 0, sizeof s->kc_);
    s->ff_ = 0;
#if SS__X86_AVX2
    if (ss__smp_fast_ok(s)) s->ff_ = ss__smp_ops_of(s->kind_)->fast;
#endif
    if (ss__smp_ops_of(s->kind_)->setup) ss__smp_ops_of(s->kind_)->setup(s);
    /* what ss__sampler_start does for an index below spp of the same pixel (round 0), done
       inline: a sequence at spp = 2^m takes the index stage of ixhow_ 1, every other kind with
       random access none */
    s->quick_ = 0;
    if (s->how_ == SS__SMP_AT)
        s->quick_ = ss__kind_order[kind] == SS__ORDER_SEQ && (spp & (spp - 1u)) == 0u ? 1u : 2u;
    s->pok_ = 0;
    s->cvalid_ = 0;
    s->c1valid_ = 0;
    s->puse_ = 0;
    ss__sampler_start(s, 0, 0, 0);
}

/* 4-byte aligned start of a caller's buffer */
SS__INLINE uint32_t *ss__smp_align(void *buf)
{
    unsigned char *p = (unsigned char *)buf;
    while (((size_t)p & (sizeof(uint32_t) - 1u)) != 0u) ++p;
    return (uint32_t *)(void *)p;
}

/* The sampler in `bytes` of memory at p (4-byte aligned, at least ss__smp_bytes of one
   pattern entry): the constants, the tables, then for a batch kind as many pattern entries
   as fit (at most the pool's, which init takes) and the scratch they are made in */
static void ss__smp_place(ss_sampler *s, ss_kind kind, uint32_t spp, uint32_t seed, unsigned flags,
                          uint32_t *p, size_t bytes)
{
    size_t cw = ss__smp_cwords((uint32_t)kind);
    s->consts_ = p;
    s->c1_ = p + (size_t)SS__SMP_CSLOTS * ss__smp_nc((uint32_t)kind);
    ss__smp_setup(s, kind, spp, seed, flags);
    ss__smp_tables(s, p + cw);
    if (s->how_ == SS__SMP_BATCH) {
        size_t ew = ss__smp_entry_words(spp), sc = ss__smp_scratch(kind, spp), n, i;
        unsigned char *q;
        size_t pool = (size_t)1 << ss__smp_pool_bits(spp);
        n = (bytes - cw * sizeof(uint32_t) - sc) / (ew * sizeof(uint32_t));
        if (n > pool) n = pool;
        s->cache_ = p + cw;
        s->ncache_ = (uint32_t)n;
        s->pool_ = n == pool;
        for (i = 0; i < n; ++i) {
            s->cache_[i * ew] = 0u;
            s->cache_[i * ew + 1u] = 0xffffffffu;
        }
        q = (unsigned char *)(s->cache_ + n * ew); /* the scratch, 16-byte aligned */
        while (sc && ((size_t)q & 15u) != 0u) ++q;
        s->scr_ = sc ? (void *)q : NULL;
    }
}

SSDEF int ss_sampler_init(ss_sampler *s, ss_kind kind, uint32_t spp, uint32_t seed,
                          unsigned flags)
{
    int e;
    size_t bytes;
    if (!s) return SS_ERR_NULL;
    ss__smp_clear(s);
    if ((e = ss__smp_check(kind, spp, flags)) != SS_OK) return e;
    /* everything the sampler will need, now: no get allocates. A batch kind's whole pool, or
       where that is refused (a microcontroller's heap) 32 entries, one a slot: the same
       samples, each pattern made again on every pixel */
    bytes = ss__smp_bytes(kind, spp, ss__smp_entries(spp));
    s->mem_ = bytes ? ss__alloc(bytes) : NULL;
    if (!s->mem_ && !ss__at_table[kind] && ss__smp_entries(spp) > 32u) {
        bytes = ss__smp_bytes(kind, spp, 32u);
        s->mem_ = bytes ? ss__alloc(bytes) : NULL;
    }
    if (!s->mem_) return SS_ERR_NOMEM;
    ss__smp_place(s, kind, spp, seed, flags, (uint32_t *)s->mem_, bytes);
    return SS_OK;
}

SSDEF int ss_sampler_init_buffer(ss_sampler *s, ss_kind kind, uint32_t spp, uint32_t seed,
                                 unsigned flags, void *buf, size_t bytes)
{
    size_t fixed;
    uint32_t *p;
    int e;
    if (!s) return SS_ERR_NULL;
    ss__smp_clear(s);
    if ((e = ss__smp_check(kind, spp, flags)) != SS_OK) return e;
    if (!buf) return SS_ERR_NULL;
    fixed = ss__smp_bytes(kind, spp, 1u);
    if (!fixed || bytes < fixed + sizeof(uint32_t)) return SS_ERR_ARG;
    p = ss__smp_align(buf);
    bytes -= (size_t)((unsigned char *)p - (unsigned char *)buf);
    ss__smp_place(s, kind, spp, seed, flags, p, bytes);
    s->buf_ = buf;
    s->buf_bytes_ = bytes;
    return SS_OK;
}

SSDEF void ss_sampler_release(ss_sampler *s)
{
    if (!s) return;
    if (s->mem_) ss__free(s->mem_); /* (a zeroed or released sampler has none) */
    ss__smp_clear(s);
}

SSDEF int ss_sampler_status(const ss_sampler *s)
{
    if (!s) return SS_ERR_NULL;
    if (s->how_ == SS__SMP_OFF) return SS_ERR_ARG;
    return s->status_;
}

SSDEF void ss__sampler_start(ss_sampler *s, uint32_t px, uint32_t py, uint32_t index)
{
    uint32_t r = 0, i = index;
    if (!s) return;
    s->gk_ = SS__SMP_G; /* slot 0, past the empty group */
    s->gbase_ = SS__SMP_EMPTY;
    if (s->how_ == SS__SMP_OFF) return;
    if (s->how_ == SS__SMP_BN) {
        /* the index bits (Morton index above the sample's m bits), reversed for the scramble;
           the slot constants depend on the round only */
        uint32_t m = s->m_, kbits = ss__smp_bn_bits(m), zb = kbits - m, q = index >> m;
        uint32_t zm = zb < 32u ? ((uint32_t)1 << zb) - 1u : ~(uint32_t)0;
        /* block q of the pixel's samples is the block of the Morton index z ^ q (its low zb
           bits; past them, round q >> zb) */
        uint32_t v = (((ss__smp_morton(px, py, zb / 2u) ^ q) & zm) << m) | (index & (((uint32_t)1 << m) - 1u));
        r = zb < 32u ? q >> zb : 0u;
        s->rev_ = ss__reverse(v << (32u - kbits));
        if (!s->pok_ || r != s->ctag_) {
            s->cvalid_ = 0;
            s->c1valid_ = 0;
            s->puse_ = 0;
            s->ctag_ = r;
            s->pok_ = 1;
        }
        s->pidx_ = r;
        return;
    }
    if ((ss__kind_order[s->kind_] & 1u) == 0u || s->how_ == SS__SMP_BATCH) {
        if (i >= s->spp_) { /* sets and batch kinds: round r of the pixel */
            r = i / s->spp_;
            i -= r * s->spp_;
        }
    }
    s->ixhow_ = 0;
    s->jbits_ = s->m_;
    if (ss__kind_order[s->kind_] == SS__ORDER_SEQ && s->how_ == SS__SMP_AT) {
        /* the index scramble's reversed inputs, shared by the group's slots (SEQ alone: a PRE
           kind's order goes through ss__smp_pad) */
        uint32_t m = s->m_, q = m < 32u ? i >> m : 0u, k = q ? ss__log2_floor(q) : 0u;
        uint32_t mask = ((uint32_t)1 << m) - 1u;
        if (q) s->jbits_ = m + k + 1u;
        if (s->spp_ == mask + 1u) {
            s->ixhow_ = q ? 2u : 1u;
            s->rev_ = m ? ss__reverse((i & mask) << (32u - m)) : 0u;
            s->revq_ = k ? ss__reverse((q ^ ((uint32_t)1 << k)) << (32u - k)) : 0u;
            s->qk_ = k;
        }
    }
    if (!s->pok_ || px != s->px_ || py != s->py_ || r != s->pr_) {
        uint32_t ps = ss_sampler_pixel_seed(s, px, py, r);
        s->px_ = px;
        s->py_ = py;
        s->pr_ = r;
        s->pok_ = 1;
        s->pseed_ = ps;
        if (ps != s->ctag_) {
            s->cvalid_ = 0;
            s->c1valid_ = 0;
            s->puse_ = 0;
            s->ctag_ = ps;
        }
    }
    s->pidx_ = i;
}

/* The gets (ss_get2u, ss_get2f, ss_get1f) are defined inline with the declarations; this is
   their one call. (A sampler that is not initialised has a group of zeros that ss__smp_fill
   keeps refilling, so the common path needs no test of its state.) */
typedef char ss__smp_group_is_8[(SS__SMP_G == 8u && sizeof(((ss_sampler *)0)->grp_) ==
                                 2u * SS__SMP_G * sizeof(uint32_t)) ? 1 : -1];

/* never inlined: a renderer's loop then holds one plain call, on its rare path (a compiler
   that inlined the fill's calls there kept the loop's own values in memory) */
/* Lane k of a batch kind's group, reached by the take (gend_): its slot's pattern made now,
   the point at the index the fill left in the lane; the lazy lanes the gets went past (taken
   as 1D) stay unmade */
static void ss__smp_lane(ss_sampler *s, uint32_t k)
{
    if ((s->lazy_ >> k) & 1u) {
        uint32_t j = s->grp_[2u * k];
        const uint32_t *e = ss__smp_batch_entry(s, ss__smp_cgroup(s, s->kind_, s->gbase_) + k, s->gbase_ + k);
        s->grp_[2u * k] = e[2u * (size_t)j];
        s->grp_[2u * k + 1u] = e[2u * (size_t)j + 1u];
        s->grpf_[k] = ss__to_float(s->grp_[2u * k]);
        s->grpf_[SS__SMP_G + k] = ss__to_float(s->grp_[2u * k + 1u]);
        s->lazy_ &= ~((uint32_t)1 << k);
    }
    s->gend_ = ss__smp_next_lazy(s, k + 1u);
}

SS__NOINLINE SSDEF void ss__sampler_fill(ss_sampler *s)
{
#if SS__X86_AVX2
    /* the common case first: the AVX2 kernel of a kind it makes whole, the slot's constants
       kept (ss__smp_fill does the same with every check on the way) */
    if (s->ff_ && s->ff_(s)) return;
#endif
    if (!s->lazy_ || s->gk_ >= SS__SMP_G) ss__smp_fill(s); /* else a lane of this group */
    if (s->gk_ >= s->gend_ && s->gk_ < SS__SMP_G) ss__smp_lane(s, s->gk_); /* a lazy lane */
}


/* A 1D get: slot d (consumed without its 2D group) as one coordinate. Random (IID) and blue
   noise take the slot's x (independent; a pixel's blue-noise block is a net, so its x is
   stratified already). A sequence at spp = 2^m: the Owen-scrambled radical inverse of the
   sample index (Sobol's first dimension: every aligned power-of-two block of samples, so
   every power-of-two prefix, one value per interval), of the slot's own key. Every other
   kind and spp: round r = i / spp of the pixel, k = i % spp goes to interval pi(k) of spp
   by a hashed permutation pi of the slot, jittered inside it (exact bounds, as ss__cell_point
   gives a stratum): one value per 1/spp interval in each round. Keys: c = ss_pad_seed(pixel
   seed of round r, d), dims 0x30 (the scramble), 0x31 (pi), 0x32 (the jitter). The keys of
   the first SS__SMP_C1 slots on the current pixel seed are kept (c1_): a get then hashes
   once and permutes once. */
SSDEF uint32_t ss__sampler_get1(ss_sampler *s)
{
    uint32_t d, spp = s->spp_, m = s->m_, pow2 = (spp & (spp - 1u)) == 0u, full, r, k, c, x;
    uint32_t kw[3], *w = kw, bit = 0;
    ss__perm q;
    if (s->how_ == SS__SMP_OFF || s->how_ == SS__SMP_BN || ss__kind_order[s->kind_] == SS__ORDER_IID)
        return s->grp_[2u * ss__sampler_take(s)];
    d = s->gbase_ + s->gk_;
    s->gk_ += 1u;
    full = s->pr_ * spp + s->pidx_; /* the sample index the renderer gave */
    if ((ss__kind_order[s->kind_] & SS__ORDER_SEQ) == SS__ORDER_SEQ && pow2) {
        if (s->pr_ == 0u && d < SS__SMP_C1) { /* the key of round 0's pixel seed: kept */
            w = s->c1_ + 3u * (size_t)d;
            bit = (uint32_t)1 << d;
            if ((s->c1valid_ & bit) != 0u) return ss__reverse(ss__owen_rev(full, w[0]));
            s->c1valid_ |= bit;
        }
        c = ss_pad_seed(s->pr_ == 0u ? s->pseed_ : ss_sampler_pixel_seed(s, s->px_, s->py_, 0u), d);
        w[0] = ss__owen_seed(ss__key(c, 0x30u));
        return ss__reverse(ss__owen_rev(full, w[0]));
    }
    r = pow2 ? full >> m : full / spp;
    k = full - r * spp;
    if (r == s->pr_ && d < SS__SMP_C1) {
        w = s->c1_ + 3u * (size_t)d;
        bit = (uint32_t)1 << d;
    }
    if (bit == 0u || (s->c1valid_ & bit) == 0u) { /* pi's key and rotation, the jitter's key */
        c = ss_pad_seed(r == s->pr_ ? s->pseed_ : ss_sampler_pixel_seed(s, s->px_, s->py_, r), d);
        w[0] = ss__key(c, 0x31u);
        w[1] = w[0] % spp;
        w[2] = ss__key(c, 0x32u);
        s->c1valid_ |= bit;
    }
    q.l = spp;
    q.w = s->pw_;
    q.p = w[0];
    q.add = w[1];
    x = ss__rand(w[2], k);
    k = ss__permute(&q, k);
    if (pow2) /* ss__cell_point's bounds at spp = 2^m: k 2^(32 - m) and the next */
        return m ? (k << (32u - m)) + (x >> m) : x;
    return ss__cell_point(k, spp, x);
}

SSDEF int ss_sampler_reseed(ss_sampler *s, uint32_t seed)
{
    uint32_t i;
    if (!s) return SS_ERR_NULL;
    if (s->how_ == SS__SMP_OFF) return SS_ERR_ARG;
    /* what init derives from the seed; the rest (the kind's constants of spp, the tables of
       the index alone, the memory) stays */
    s->seed_ = seed;
    s->hseed_ = ss__hash(seed ^ 0x6a09e667u);
    s->status_ = SS_OK;
    s->pok_ = 0;
    s->cvalid_ = 0;
    s->c1valid_ = 0;
    s->puse_ = 0;
    s->ctag_ = 0;
    if (s->cache_) { /* the kept patterns: none (init's state) */
        size_t ew = ss__smp_entry_words(s->spp_);
        for (i = 0; i < s->ncache_; ++i) {
            s->cache_[(size_t)i * ew] = 0u;
            s->cache_[(size_t)i * ew + 1u] = 0xffffffffu;
        }
    }
    ss__sampler_start(s, 0, 0, 0);
    return SS_OK;
}

SSDEF int ss_sampler_parse(const char *name, ss_kind *kind, unsigned *flags)
{
    char base[32];
    size_t n = 0;
    unsigned f = 0;
    ss_kind k;
    if (!name || !kind || !flags) return SS_ERR_NULL;
    while (name[n] && name[n] != '+') {
        if (n + 1u >= sizeof base) return SS_ERR_KIND;
        base[n] = name[n];
        ++n;
    }
    base[n] = '\0';
    if (ss_kind_from_name(base, &k) != SS_OK) return SS_ERR_KIND;
    while (name[n] == '+') { /* the flags, each once */
        const char *t = name + n + 1;
        if (t[0] == 'b' && t[1] == 'n' && (t[2] == '\0' || t[2] == '+') && !(f & SS_SAMPLER_BLUE_NOISE)) {
            f |= SS_SAMPLER_BLUE_NOISE;
            n += 3u;
        } else {
            return SS_ERR_ARG;
        }
    }
    *kind = k;
    *flags = f;
    return SS_OK;
}

#endif /* STRATSAMP_NO_SAMPLER */

/* >>random ------------------------------------------------------------------------------------
   Independent random
   ------------------------------------------------------------------------------------------- */

SSDEF uint32_t ss_hash(uint32_t x) { return ss__hash(x); }
SSDEF uint32_t ss_key(uint32_t seed, uint32_t dim) { return ss__key(seed, dim); }
SSDEF uint32_t ss_rand(uint32_t key, uint32_t i) { return ss__rand(key, i); }
SSDEF float ss_to_float(uint32_t u) { return ss__to_float(u); }
SSDEF uint32_t ss_owen(uint32_t x, uint32_t seed) { return ss__owen(x, seed); }
SSDEF uint32_t ss_reverse_bits(uint32_t x) { return ss__reverse(x); }
SSDEF double ss_to_double(uint32_t u) { return ss__to_double(u); }

/* Dimensions 0 and 1 of the seed are x and y. */
SSDEF int ss_random_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    out[0] = ss__rand(ss__key(seed, 0), i);
    out[1] = ss__rand(ss__key(seed, 1), i);
    return SS_OK;
}

static int ss__at_random(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    ss_random_at(seed, i, out);
    return SS_OK;
}

/* The words (asf = 0) or ss_generate's floats (asf = 1), in one pass; compiled twice where
   AVX2 may exist (8 lanes of 32-bit products instead of SSE2's emulated ones). */
#define SS__RANDOM_BLOCK SS__BLOCK(256u) /* points a block of the random loops */
SS__STEP void ss__random_run(uint32_t seed, uint32_t n, void *xy, unsigned asf)
{
    uint32_t kx = ss__key(seed, 0), ky = ss__key(seed, 1), i0, j, full = n & ~(SS__RANDOM_BLOCK - 1u);
    /* whole blocks of a fixed count (they vectorise), then the rest */
    for (i0 = 0; i0 < full; i0 += SS__RANDOM_BLOCK) {
        if (asf) {
            float *f = (float *)xy + 2u * (size_t)i0;
            for (j = 0; j < SS__RANDOM_BLOCK; ++j) {
                f[2u * j] = ss__to_float(ss__rand(kx, i0 + j));
                f[2u * j + 1u] = ss__to_float(ss__rand(ky, i0 + j));
            }
        } else {
            uint32_t *w = (uint32_t *)xy + 2u * (size_t)i0;
            for (j = 0; j < SS__RANDOM_BLOCK; ++j) {
                w[2u * j] = ss__rand(kx, i0 + j);
                w[2u * j + 1u] = ss__rand(ky, i0 + j);
            }
        }
    }
    for (j = full; j < n; ++j) {
        uint32_t x = ss__rand(kx, j), y = ss__rand(ky, j);
        if (asf) {
            float *f = (float *)xy + 2u * (size_t)j;
            f[0] = ss__to_float(x);
            f[1] = ss__to_float(y);
        } else {
            ss__st(xy, 2u * (size_t)j, x);
            ss__st(xy, 2u * (size_t)j + 1u, y);
        }
    }
}

SS__TWICE(ss__random_fill, ss__random_run, (uint32_t seed, uint32_t n, void *xy, unsigned asf),
          (seed, n, xy, asf))

/* A batch as a loop of the kind's random access: the short body of random, Sobol, Halton
   and Hammersley under STRATSAMP_SMALL, and Halton's first points */
static int ss__gen_by_at(ss__atfn at, uint32_t seed, uint32_t n, void *xy)
{
    uint32_t i, o[2];
    for (i = 0; i < n; ++i) {
        at(seed, n, i, o);
        ss__st(xy, 2u * (size_t)i, o[0]);
        ss__st(xy, 2u * (size_t)i + 1u, o[1]);
    }
    return (int)n;
}

static int ss__gen_random(uint32_t seed, uint32_t n, void *xy)
{
    if (SS__SMALL) return ss__gen_by_at(ss__at_random, seed, n, xy);
    ss__random_fill(seed, n, xy, 0u);
    return (int)n;
}

/* o[j] <- the bits of ss__to_float(o[j]) for j < cnt (a fixed count vectorises): the kinds
   marked FLOAT convert each block while it is in cache instead of in a pass of their own. */
SS__INLINE void ss__words_to_float(uint32_t *o, uint32_t cnt)
{
    uint32_t j;
    for (j = 0; j < cnt; ++j) {
        float f = ss__to_float(o[j]);
        SS__COPY(o + j, &f, sizeof f);
    }
}

static int ss__genf_random(uint32_t seed, uint32_t n, void *xy)
{
    if (SS__SMALL) return ss__to_floats(ss__gen_by_at(ss__at_random, seed, n, xy), xy);
    ss__random_fill(seed, n, xy, 1u);
    return (int)n;
}

SS__PUBLIC_U32(random) /* ss_random_u32 */

#ifndef STRATSAMP_NO_SAMPLER
/* >>sampler-random ----------------------------------------------------------------------------
   The renderer sampler's kernels of random (see ss__smp_ops): rows 3, 4 the keys of x and y.
   ------------------------------------------------------------------------------------------- */
static void ss__smp_consts_random(const ss_sampler *s, uint32_t *c)
{
    (void)s;
    c[3u * SS__SMP_G] = ss__key(c[0], 0u);
    c[4u * SS__SMP_G] = ss__key(c[0], 1u);
}

static void ss__smp_lanes_random(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    uint32_t l;
    (void)s;
    for (l = 0; l < SS__SMP_G; ++l) {
        o[2u * l] = ss__rand(c[3u * SS__SMP_G + l], j[l]);
        o[2u * l + 1u] = ss__rand(c[4u * SS__SMP_G + l], j[l]);
    }
}

#if SS__X86_AVX2
SS__AVX2 static int ss__smp_consts_random_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i d0, h0 = ss__smp_v_consts_base(ps, g0, 0, c, &d0);
    ss__smp_v_consts_rest(c, SS__SMP_NC_LESS, ss__v_key_h(h0, 0u), ss__v_key_h(h0, 1u),
                          _mm256_setzero_si256());
    (void)s;
    return 1;
}

/* IID: no permutation, every slot at the index itself */
SS__SMP_BODY SS__AVX2 int ss__smp_kernel_random_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                            uint32_t *o, float *of)
{
    __m256i j = ss__v_u(s->pidx_);
    (void)g0;
    ss__v_store_xyf(o, of, ss__v_rand(ss__v_ld(c + 3u * SS__SMP_G), j),
                    ss__v_rand(ss__v_ld(c + 4u * SS__SMP_G), j));
    return 1;
}
SS__SMP_AVX2_FILLS(random, SS__SMP_NC_LESS, s, g0, cs, (void)0)
#endif

SS__SMP_OPS(random, SS__SMP_NC_LESS, 0, ss__smp_consts_random, ss__smp_lanes_random, 0, 0, 0,
            0, ss__smp_consts_random_avx2, ss__smp_group_random_avx2, 0, ss__smp_ff_random)
#endif

#ifndef STRATSAMP_NO_STRATIFIED
/* >>stratified --------------------------------------------------------------------------------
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
   Speed: the batch loops work in blocks of SS__STRAT_BLOCK points (256 on 64-bit targets, 16 on
   the others: STRATSAMP_BLOCK) with fixed-count inner loops that compilers vectorise (about
   40 bytes of stack a point of the block); power-of-two cell counts take the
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
     hash draws and two products per point; the cell bounds of a chunk of SS__STRAT_BLOCK columns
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

/* The draw streams of each sampler start at its own dimension number, so that two samplers
   given the same seed (or independent random sampling, which uses dims 0 and 1) do not share
   jitter draws: a jittered x would otherwise be a scaled copy of the random x. */
#define SS__DIM_JIT 0x10u
#define SS__DIM_NROOKS 0x20u
#define SS__DIM_MJ 0x30u
#define SS__DIM_CMJ 0x40u

/* Block loops: the hot loops run over local arrays of SS__STRAT_BLOCK entries and a fixed count, which
   compilers vectorise at -O2; a partial block computes a few values that are not copied out. */
#define SS__STRAT_BLOCK SS__BLOCK(256u)

/* o[2j + odd] = ss__fcell_point(f, c[j], r[j]) for j < cnt; for m = 2^k the same bits are
   the cell's top k bits and the draw's top 32 - k. */
SS__INLINE void ss__fcell_block(const ss__fcell *f, const uint32_t *c, const uint32_t *r,
                                uint32_t cnt, uint32_t *o, unsigned odd)
{
    uint32_t j;
    if (f->k < 32u) {
        unsigned k = f->k, up = 32u - f->k;
        for (j = 0; j < SS__STRAT_BLOCK; ++j)
            o[2u * j + odd] = (uint32_t)((uint64_t)c[j] << up) + (r[j] >> k);
    } else {
        ss__fcell g = *f; /* a local copy: o may alias *f as far as the compiler knows */
        for (j = 0; j < cnt; ++j) o[2u * j + odd] = ss__fcell_point(&g, c[j], r[j]);
    }
}

/* v[j] = ss__permute(q, i0 + j) for j < SS__STRAT_BLOCK: the first round for the whole block in a
   fixed-count loop, then the walks of the few that need one. Indices at or past l (a partial
   block) are replaced by 0 (an index outside [0, l) could walk a cycle that never enters
   [0, l)); their values are not used. */
SS__STEP void ss__permute_block(const ss__perm *q, uint32_t i0, uint32_t *v)
{
    /* the fields in locals: v may alias *q as far as the compiler knows */
    uint32_t j, walk = 0, l = q->l, w = q->w, p = q->p, add = q->add;
    for (j = 0; j < SS__STRAT_BLOCK; ++j) {
        uint32_t i = i0 + j < l ? i0 + j : 0u;
        v[j] = ss__perm_round(i, w, p);
        walk |= (uint32_t)(v[j] >= l);
    }
    if (walk)
        for (j = 0; j < SS__STRAT_BLOCK; ++j)
            while (v[j] >= l) v[j] = ss__perm_round(v[j], w, p);
    for (j = 0; j < SS__STRAT_BLOCK; ++j) {
        uint32_t t = v[j] + add;
        v[j] = t >= l ? t - l : t;
    }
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

/* Grids narrower than a block (nx < SS__STRAT_BLOCK): blocks of SS__STRAT_BLOCK consecutive points; the
   bounds of all nx columns in a table, each lane's row bounds stepped as the rows go by.
   asf: write ss_generate's floats instead of the words (each block converted in place). */
static int ss__jit_fill_narrow(uint32_t seed, uint32_t nx, uint32_t ny, void *xy, unsigned asf)
{
    uint32_t kx = ss__key(seed, SS__DIM_JIT + 0u), ky = ss__key(seed, SS__DIM_JIT + 1u);
    uint32_t n = nx * ny, i0, j, cx = 0;
    uint32_t fullx = nx == 1u ? ~(uint32_t)0 : 0u, fully = ny == 1u ? ~(uint32_t)0 : 0u;
    uint32_t tlo[SS__STRAT_BLOCK], tw[SS__STRAT_BLOCK], xlo[SS__STRAT_BLOCK], xw[SS__STRAT_BLOCK], ylo[SS__STRAT_BLOCK];
    uint32_t yw[SS__STRAT_BLOCK], rx[SS__STRAT_BLOCK], ry[SS__STRAT_BLOCK], o[2u * SS__STRAT_BLOCK], y0, w0;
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
    for (i0 = 0; i0 < n; i0 += SS__STRAT_BLOCK) {
        uint32_t cnt = n - i0 < SS__STRAT_BLOCK ? n - i0 : SS__STRAT_BLOCK;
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
        for (; j < SS__STRAT_BLOCK; ++j) xlo[j] = xw[j] = ylo[j] = yw[j] = 0;
        for (j = 0; j < SS__STRAT_BLOCK; ++j) {
            rx[j] = ss__rand(kx, i0 + j);
            ry[j] = ss__rand(ky, i0 + j);
        }
        for (j = 0; j < SS__STRAT_BLOCK; ++j) {
            o[2u * j] = xlo[j] + ss__mulw(rx[j], xw[j], fullx);
            o[2u * j + 1u] = ylo[j] + ss__mulw(ry[j], yw[j], fully);
        }
        if (asf) ss__words_to_float(o, 2u * SS__STRAT_BLOCK);
        STRATSAMP_MEMCPY(buf + 8u * (size_t)i0, o, 8u * (size_t)cnt);
    }
    return (int)n;
}

/* Power-of-two grids, nx >= SS__STRAT_BLOCK (so nx is a multiple of the block): row by row, the
   buffer written in order, a cell's bounds its index shifted (ss__cell_point's bits), blocks
   of a fixed count (they vectorise); asf: the floats straight into the buffer. Compiled twice
   where AVX2 may exist (8 lanes of 32-bit products instead of SSE2's emulated ones). */
SS__STEP void ss__jit_pow2_run(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t lx,
                               uint32_t ly, void *xy, unsigned asf)
{
    uint32_t kx = ss__key(seed, SS__DIM_JIT + 0u), ky = ss__key(seed, SS__DIM_JIT + 1u);
    uint32_t p0, j, n = nx * ny, upx = 32u - lx, upy = ly ? 32u - ly : 0u; /* ly = 0: one row */
    for (p0 = 0; p0 < n; p0 += SS__STRAT_BLOCK) {
        uint32_t cy = p0 >> lx, x0 = p0 & (nx - 1u), ylo = cy << upy;
        if (asf) {
            float *f = (float *)xy + 2u * (size_t)p0;
            for (j = 0; j < SS__STRAT_BLOCK; ++j) {
                f[2u * j] = ss__to_float(((x0 + j) << upx) + (ss__rand(kx, p0 + j) >> lx));
                f[2u * j + 1u] = ss__to_float(ylo + (ss__rand(ky, p0 + j) >> ly));
            }
        } else {
            uint32_t *w = (uint32_t *)xy + 2u * (size_t)p0;
            for (j = 0; j < SS__STRAT_BLOCK; ++j) {
                w[2u * j] = ((x0 + j) << upx) + (ss__rand(kx, p0 + j) >> lx);
                w[2u * j + 1u] = ylo + (ss__rand(ky, p0 + j) >> ly);
            }
        }
    }
}

SS__TWICE(ss__jit_fill_pow2, ss__jit_pow2_run,
          (uint32_t seed, uint32_t nx, uint32_t ny, uint32_t lx, uint32_t ly, void *xy,
           unsigned asf),
          (seed, nx, ny, lx, ly, xy, asf))

/* Column-chunk major: the bounds of SS__STRAT_BLOCK columns are stepped once (as ss__fcell_step, so
   the bits are ss__cell_point's) and serve every row; each row of the chunk is one block
   (a partial chunk wastes less than one block per row: at most as much work again). */
static int ss__jit_fill(uint32_t seed, uint32_t nx, uint32_t ny, void *xy, unsigned asf)
{
    uint32_t kx = ss__key(seed, SS__DIM_JIT + 0u), ky = ss__key(seed, SS__DIM_JIT + 1u);
    uint32_t c0, cy, j;
    uint32_t fullx = nx == 1u ? ~(uint32_t)0 : 0u, fully = ny == 1u ? ~(uint32_t)0 : 0u;
    uint32_t lo[SS__STRAT_BLOCK], w[SS__STRAT_BLOCK], rx[SS__STRAT_BLOCK], ry[SS__STRAT_BLOCK], o[2u * SS__STRAT_BLOCK];
    unsigned char *buf = (unsigned char *)xy;
    ss__fcell fx, fy;
    if (nx < SS__STRAT_BLOCK) return ss__jit_fill_narrow(seed, nx, ny, xy, asf);
    ss__fcell_init(&fx, nx);
    ss__fcell_init(&fy, ny);
    if (fx.k < 32u && fy.k < 32u) {
        ss__jit_fill_pow2(seed, nx, ny, fx.k, fy.k, xy, asf);
        return (int)(nx * ny);
    }
    for (c0 = 0; c0 < nx; c0 += SS__STRAT_BLOCK) {
        uint32_t cnt = nx - c0 < SS__STRAT_BLOCK ? nx - c0 : SS__STRAT_BLOCK;
        uint64_t q, r, yq = 0, yr = 0;
        q = ss__fcell_div(&fx, c0, &r);
        for (j = 0; j < cnt; ++j) {
            uint64_t l = ss__fcell_lo(&fx, q, r);
            ss__fcell_step(&fx, &q, &r);
            lo[j] = (uint32_t)l;
            w[j] = (uint32_t)(ss__fcell_hi(q, r) - l);
        }
        for (; j < SS__STRAT_BLOCK; ++j) lo[j] = w[j] = 0;
        for (cy = 0; cy < ny; ++cy) {
            uint64_t yl = ss__fcell_lo(&fy, yq, yr);
            uint32_t ylo = (uint32_t)yl, yw, p0 = cy * nx + c0;
            ss__fcell_step(&fy, &yq, &yr);
            yw = (uint32_t)(ss__fcell_hi(yq, yr) - yl);
            for (j = 0; j < SS__STRAT_BLOCK; ++j) {
                rx[j] = ss__rand(kx, p0 + j);
                ry[j] = ss__rand(ky, p0 + j);
            }
            /* a power-of-two count 2^k: the width is 2^(32-k), the product a shift */
            if (fx.k < 32u)
                for (j = 0; j < SS__STRAT_BLOCK; ++j) o[2u * j] = lo[j] + (rx[j] >> fx.k);
            else
                for (j = 0; j < SS__STRAT_BLOCK; ++j) o[2u * j] = lo[j] + ss__mulw(rx[j], w[j], fullx);
            if (fy.k < 32u)
                for (j = 0; j < SS__STRAT_BLOCK; ++j) o[2u * j + 1u] = ylo + (ry[j] >> fy.k);
            else
                for (j = 0; j < SS__STRAT_BLOCK; ++j) o[2u * j + 1u] = ylo + ss__mulw(ry[j], yw, fully);
            if (asf) ss__words_to_float(o, 2u * SS__STRAT_BLOCK);
            STRATSAMP_MEMCPY(buf + 8u * (size_t)p0, o, 8u * (size_t)cnt);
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
    return ss__jit_fill(seed, nx, ny, xy, 0u);
}

static int ss__genf_jittered(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t nx, ny;
    ss__grid(n, &nx, &ny);
    return ss__jit_fill(seed, nx, ny, xy, 1u);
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
    return ss__jit_fill(seed, nx, ny, xy, 0u);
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
   fixed-count loops (the same bits as ss__nrooks_point), compiled portable and for AVX2. */
SS__STEP void ss__nrooks_run(const ss__nrooks *gp, uint32_t n, void *xy)
{
    ss__nrooks g = *gp;
    uint32_t i0, j, cx[SS__STRAT_BLOCK], cy[SS__STRAT_BLOCK], rx[SS__STRAT_BLOCK], ry[SS__STRAT_BLOCK], o[2u * SS__STRAT_BLOCK];
    unsigned char *buf = (unsigned char *)xy;
    for (i0 = 0; i0 < n; i0 += SS__STRAT_BLOCK) {
        uint32_t cnt = n - i0 < SS__STRAT_BLOCK ? n - i0 : SS__STRAT_BLOCK;
        ss__permute_block(&g.px, i0, cx);
        ss__permute_block(&g.py, i0, cy);
        for (j = 0; j < SS__STRAT_BLOCK; ++j) {
            rx[j] = ss__rand(g.kx, i0 + j);
            ry[j] = ss__rand(g.ky, i0 + j);
        }
        ss__fcell_block(&g.f, cx, rx, cnt, o, 0);
        ss__fcell_block(&g.f, cy, ry, cnt, o, 1);
        STRATSAMP_MEMCPY(buf + 8u * (size_t)i0, o, 8u * (size_t)cnt);
    }
}

SS__TWICE(ss__nrooks_fill, ss__nrooks_run, (const ss__nrooks *g, uint32_t n, void *xy), (g, n, xy))

static int ss__gen_nrooks(uint32_t seed, uint32_t n, void *xy)
{
    ss__nrooks g;
    ss__nrooks_init(&g, seed, n);
    ss__nrooks_fill(&g, n, xy);
    return (int)n;
}

SS__AT_FROM_STATE(nrooks) /* ss__at_nrooks */

SS__PUBLIC_U32(nrooks) /* ss_nrooks_u32 */

SS__PUBLIC_AT(nrooks) /* ss_nrooks_at */

/* ----- multi-jittered ----- */

/* The jitter of one coordinate (odd: y) of every point: xy's word there is the point's 1/n
   row or column, which becomes a point in it (ss__fcell_point's bits), in blocks whose draws
   and cells run in fixed-count loops */
SS__STEP void ss__mj_jitter(const ss__fcell *fp, uint32_t key, uint32_t n, void *xy, unsigned odd)
{
    ss__fcell f = *fp;
    uint32_t p0, j, r[SS__STRAT_BLOCK];
    unsigned k = f.k, up = 32u - f.k;
    for (p0 = 0; p0 < n; p0 += SS__STRAT_BLOCK) {
        uint32_t cnt = n - p0 < SS__STRAT_BLOCK ? n - p0 : SS__STRAT_BLOCK;
        ss__draws(key, p0, 1u, r, cnt);
        if (k < 32u) /* n = 2^k: the cell's top k bits, the draw's top 32 - k */
            for (j = 0; j < cnt; ++j) {
                size_t w = 2u * (size_t)(p0 + j) + odd;
                ss__st(xy, w, (uint32_t)((uint64_t)ss__ld(xy, w) << up) + (r[j] >> k));
            }
        else
            for (j = 0; j < cnt; ++j) {
                size_t w = 2u * (size_t)(p0 + j) + odd;
                ss__st(xy, w, ss__fcell_point(&f, ss__ld(xy, w), r[j]));
            }
    }
}

/* Chiu, Shirley and Wang's multi-jittered set: the canonical arrangement's sub-rows shuffled
   within each row, the sub-columns within each column, then jittered. The shuffles' draws are
   made a block at a time in fixed-count loops (the swaps that use them are sequential). Each
   word starts as its canonical value, so a swap needs no test of k == j (a branch taken at
   random, 1 in j + 1: its mispredictions were most of a small set's time). */
SS__STEP void ss__mj_run(uint32_t seed, uint32_t nx, uint32_t ny, void *xy)
{
    uint32_t n = nx * ny, kx = ss__key(seed, SS__DIM_MJ + 0u), ky = ss__key(seed, SS__DIM_MJ + 1u);
    uint32_t ks = ss__key(seed, SS__DIM_MJ + 2u), kr = ss__key(seed, SS__DIM_MJ + 3u);
    uint32_t cx, cy, p, k, c0, j, d[SS__STRAT_BLOCK];
    ss__fcell f;
    ss__fcell_init(&f, n);
    /* Rows: sub-rows cy * nx + cx, shuffled within the row (inside-out Fisher-Yates: the
       word at j gets its canonical value, then swaps with a uniform earlier slot k <= j). */
    for (cy = 0, p = 0; cy < ny; ++cy, p += nx)
        for (c0 = 0; c0 < nx; c0 += SS__STRAT_BLOCK) {
            uint32_t cnt = nx - c0 < SS__STRAT_BLOCK ? nx - c0 : SS__STRAT_BLOCK;
            ss__draws(kr, p + c0, 1u, d, cnt);
            for (j = 0; j < cnt; ++j) {
                cx = c0 + j;
                ss__st(xy, 2u * (size_t)(p + cx) + 1u, p + cx);
                ss__st(xy, 2u * (size_t)(p + cx), cx * ny + cy);
            }
            for (j = 0; j < cnt; ++j) {
                cx = c0 + j;
                k = ss__scale(d[j], cx + 1u);
                ss__st(xy, 2u * (size_t)(p + cx) + 1u, ss__ld(xy, 2u * (size_t)(p + k) + 1u));
                ss__st(xy, 2u * (size_t)(p + k) + 1u, p + cx);
            }
        }
    ss__mj_jitter(&f, ky, n, xy, 1u); /* each in its 1/n row */
    /* Columns: sub-columns cx * ny + cy, shuffled within the column the same way (stride
       nx points: the ny cache lines of one column are reused by the next). */
    for (cx = 0; cx < nx; ++cx) {
        uint32_t base = cx * ny;
        for (c0 = 0; c0 < ny; c0 += SS__STRAT_BLOCK) {
            uint32_t cnt = ny - c0 < SS__STRAT_BLOCK ? ny - c0 : SS__STRAT_BLOCK;
            ss__draws(ks, c0 * nx + cx, nx, d, cnt);
            for (j = 0; j < cnt; ++j) {
                cy = c0 + j;
                p = cy * nx + cx;
                k = ss__scale(d[j], cy + 1u);
                ss__st(xy, 2u * (size_t)p, ss__ld(xy, 2u * ((size_t)k * nx + cx)));
                ss__st(xy, 2u * ((size_t)k * nx + cx), base + cy);
            }
        }
    }
    ss__mj_jitter(&f, kx, n, xy, 0u); /* each in its 1/n column */
}

SS__TWICE(ss__mj_fill2, ss__mj_run, (uint32_t seed, uint32_t nx, uint32_t ny, void *xy), (seed, nx, ny, xy))

static int ss__mj_fill(uint32_t seed, uint32_t nx, uint32_t ny, void *xy)
{
    ss__mj_fill2(seed, nx, ny, xy);
    return (int)(nx * ny);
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
    uint32_t m = (uint32_t)ss__isqrt(n), n2 = (n + m - 1u) / m;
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
/* The batch's blocks (compiled portable and for AVX2: SS__TWICE) */
SS__STEP void ss__cmj_run(const ss__cmj *gp, const uint32_t *tab, uint32_t n, void *xy)
{
    ss__cmj g = *gp;
    uint32_t i0, j, s[SS__STRAT_BLOCK], c[SS__STRAT_BLOCK], rx[SS__STRAT_BLOCK], ry[SS__STRAT_BLOCK], o[2u * SS__STRAT_BLOCK];
    unsigned char *buf = (unsigned char *)xy;
    for (i0 = 0; i0 < n; i0 += SS__STRAT_BLOCK) {
        uint32_t cnt = n - i0 < SS__STRAT_BLOCK ? n - i0 : SS__STRAT_BLOCK;
        ss__permute_block(&g.ps, i0, s);
        if (tab) {
            const uint32_t *td = tab + g.m;
            for (j = 0; j < SS__STRAT_BLOCK; ++j) {
                uint32_t b = (uint32_t)(((uint64_t)s[j] * g.inv) >> g.ish);
                c[j] = tab[s[j] - b * g.m] + td[b];
            }
        } else {
            for (j = 0; j < SS__STRAT_BLOCK; ++j) {
                uint32_t b = (uint32_t)(((uint64_t)s[j] * g.inv) >> g.ish);
                c[j] = ss__permute(&g.pc, s[j] - b * g.m) * g.n2 + ss__permute(&g.pd, b);
            }
        }
        for (j = 0; j < SS__STRAT_BLOCK; ++j) {
            rx[j] = ss__rand(g.kx, s[j]);
            ry[j] = ss__rand(g.ky, s[j]);
        }
        ss__fcell_block(&g.fx, c, rx, cnt, o, 0);
        ss__fcell_block(&g.fy, s, ry, cnt, o, 1);
        STRATSAMP_MEMCPY(buf + 8u * (size_t)i0, o, 8u * (size_t)cnt);
    }
}

SS__TWICE(ss__cmj_fill, ss__cmj_run, (const ss__cmj *g, const uint32_t *tab, uint32_t n, void *xy),
          (g, tab, n, xy))

static int ss__gen_cmj(uint32_t seed, uint32_t n, void *xy)
{
    ss__cmj g;
    uint32_t j, *tab;
    ss__cmj_init(&g, seed, n);
    tab = (uint32_t *)ss__alloc(sizeof(uint32_t) * ((uint64_t)g.m + g.n2));
    if (tab) {
        for (j = 0; j < g.m; ++j) tab[j] = ss__permute(&g.pc, j) * g.n2;
        for (j = 0; j < g.n2; ++j) tab[g.m + j] = ss__permute(&g.pd, j);
    }
    ss__cmj_fill(&g, tab, n, xy);
    ss__free(tab);
    return (int)n;
}

SS__AT_FROM_STATE(cmj) /* ss__at_cmj */

SS__PUBLIC_U32(cmj) /* ss_cmj_u32 */

SS__PUBLIC_AT(cmj) /* ss_cmj_at */

#ifndef STRATSAMP_NO_SAMPLER
/* >>sampler-stratified ------------------------------------------------------------------------
   The renderer sampler's kernels of the stratified family (see ss__smp_ops): s->kc_ holds what
   spp alone decides (the grid, its cell steppers and its divisor, at the SS__KC_ indices);
   rows 3 and on the slot's keys (and a permutation's rotations, key % l), as
   ss__at_<fn> derives them.
   ------------------------------------------------------------------------------------------- */

/* Jittered: rows 3, 4 the jitter keys; kc_ the grid nx x ny (nx at SS__KC_M with its divisor,
   SS__KC_LX, SS__KC_LY log2 of a power-of-two grid) and its two cell steppers. */
static void ss__smp_consts_jittered(const ss_sampler *s, uint32_t *c)
{
    (void)s;
    c[3u * SS__SMP_G] = ss__key(c[0], SS__DIM_JIT + 0u);
    c[4u * SS__SMP_G] = ss__key(c[0], SS__DIM_JIT + 1u);
}

/* ss__jit_point: cell (j % nx, j / nx), ss__cell_point's bits */
static void ss__smp_lanes_jittered(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    ss__fcell fx, fy;
    uint32_t nx = s->kc_[SS__KC_M], inv = s->kc_[SS__KC_INV], ish = s->kc_[SS__KC_ISH], l;
    STRATSAMP_MEMCPY(&fx, s->kc_ + SS__KC_FX, sizeof fx);
    STRATSAMP_MEMCPY(&fy, s->kc_ + SS__KC_FY, sizeof fy);
    for (l = 0; l < SS__SMP_G; ++l) {
        uint32_t cy = (uint32_t)(((uint64_t)j[l] * inv) >> ish), cx = j[l] - cy * nx;
        o[2u * l] = ss__fcell_point(&fx, cx, ss__rand(c[3u * SS__SMP_G + l], j[l]));
        o[2u * l + 1u] = ss__fcell_point(&fy, cy, ss__rand(c[4u * SS__SMP_G + l], j[l]));
    }
}

#if SS__X86_AVX2

SS__AVX2 static int ss__smp_consts_jittered_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i h0;
    if (!ss__smp_pow2(s)) return 0;
    h0 = ss__smp_v_consts_set(s, ps, g0, c);
    ss__smp_v_consts_rest(c, SS__SMP_NC_LESS, ss__v_key_h(h0, SS__DIM_JIT + 0u),
                          ss__v_key_h(h0, SS__DIM_JIT + 1u), _mm256_setzero_si256());
    return 1;
}


/* A power-of-two spp (grid 2^kx x 2^ky: cells are the top bits): the slot's Kensler
   permutation lane by lane, or its entry in the group's table of orders once made */

SS__SMP_BODY SS__AVX2 int ss__smp_kernel_jittered_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                              uint32_t *o, float *of)
{
    uint32_t nx = s->kc_[SS__KC_M], kx = s->kc_[SS__KC_LX], ky = s->kc_[SS__KC_LY];
    __m256i j, cx, cy, rx, ry;
    if (!ss__smp_pow2(s)) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    j = ss__smp_v_set_index(s, c, g0);
    cx = _mm256_and_si256(j, ss__v_u(nx - 1u));
    cy = ss__v_srl(j, kx);
    rx = ss__v_rand(ss__v_ld(c + 3u * SS__SMP_G), j);
    ry = ss__v_rand(ss__v_ld(c + 4u * SS__SMP_G), j);
    ss__v_store_xyf(o, of, _mm256_add_epi32(ss__v_sll(cx, 32u - kx), ss__v_srl(rx, kx)),
                    _mm256_add_epi32(ss__v_sll(cy, 32u - ky), ss__v_srl(ry, ky)));
    return 1;
}
/* (its orders made ahead, when they are due) */
SS__SMP_AVX2_FILLS(jittered, SS__SMP_NC_LESS, s, g0, cs,
                 if (s->ptab_ && ss__smp_due(s, ss__smp_ptab_made(cs), g0)) ss__smp_ptab_make(s, cs, g0))
#endif

static void ss__smp_setup_jittered(ss_sampler *s)
{
    ss__fcell f;
    uint32_t nx, ny;
    ss__grid(s->spp_, &nx, &ny);
    ss__smp_divisor(nx, s->kc_);
    s->kc_[SS__KC_LX] = ss__log2_floor(nx); /* for a power-of-two grid (the AVX2 kernel's) */
    s->kc_[SS__KC_LY] = ss__log2_floor(ny);
    ss__fcell_init(&f, nx);
    STRATSAMP_MEMCPY(s->kc_ + SS__KC_FX, &f, sizeof f);
    ss__fcell_init(&f, ny);
    STRATSAMP_MEMCPY(s->kc_ + SS__KC_FY, &f, sizeof f);
    if (s->spp_ < 2u) s->ff_ = 0; /* one cell: the portable kernel */
}

SS__SMP_OPS(jittered, SS__SMP_NC_LESS, ss__smp_setup_jittered, ss__smp_consts_jittered,
            ss__smp_lanes_jittered, 0, 0, 0, 1, ss__smp_consts_jittered_avx2,
            ss__smp_group_jittered_avx2, 0, ss__smp_ff_jittered)

/* N-rooks: rows 3, 4 the permutations' keys, 5, 6 their rotations, 7, 8 the jitter keys;
   kc_'s SS__KC_FX the 1/spp cell stepper. */
static void ss__smp_setup_nrooks(ss_sampler *s)
{
    ss__fcell f;
    ss__fcell_init(&f, s->spp_);
    STRATSAMP_MEMCPY(s->kc_ + SS__KC_FX, &f, sizeof f);
}

static void ss__smp_consts_nrooks(const ss_sampler *s, uint32_t *c)
{
    uint32_t c3 = ss__key(c[0], SS__DIM_NROOKS + 2u), c4 = ss__key(c[0], SS__DIM_NROOKS + 3u);
    c[3u * SS__SMP_G] = c3;
    c[4u * SS__SMP_G] = c4;
    c[5u * SS__SMP_G] = c3 % s->spp_;
    c[6u * SS__SMP_G] = c4 % s->spp_;
    c[7u * SS__SMP_G] = ss__key(c[0], SS__DIM_NROOKS + 0u);
    c[8u * SS__SMP_G] = ss__key(c[0], SS__DIM_NROOKS + 1u);
}

/* ss__nrooks_point */
static void ss__smp_lanes_nrooks(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    ss__fcell f;
    ss__perm px, py;
    uint32_t l;
    STRATSAMP_MEMCPY(&f, s->kc_ + SS__KC_FX, sizeof f);
    px.l = py.l = s->spp_;
    px.w = py.w = s->pw_;
    for (l = 0; l < SS__SMP_G; ++l) {
        px.p = c[3u * SS__SMP_G + l];
        py.p = c[4u * SS__SMP_G + l];
        px.add = c[5u * SS__SMP_G + l];
        py.add = c[6u * SS__SMP_G + l];
        o[2u * l] = ss__fcell_point(&f, ss__permute(&px, j[l]), ss__rand(c[7u * SS__SMP_G + l], j[l]));
        o[2u * l + 1u] = ss__fcell_point(&f, ss__permute(&py, j[l]), ss__rand(c[8u * SS__SMP_G + l], j[l]));
    }
}

#if SS__X86_AVX2
/* (a power-of-two spp: the rotations are masks) */
SS__AVX2 static int ss__smp_consts_nrooks_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i d0, h0, c3, c4, m = ss__v_u(s->spp_ - 1u);
    uint32_t k;
    if (!ss__smp_pow2(s)) return 0;
    h0 = ss__smp_v_consts_base(ps, g0, 0, c, &d0);
    c3 = ss__v_key_h(h0, SS__DIM_NROOKS + 2u);
    c4 = ss__v_key_h(h0, SS__DIM_NROOKS + 3u);
    ss__smp_v_consts_rest(c, SS__SMP_NC_LESS, c3, c4, _mm256_and_si256(c3, m));
    _mm256_storeu_si256((__m256i *)(void *)(c + 6u * SS__SMP_G), _mm256_and_si256(c4, m));
    _mm256_storeu_si256((__m256i *)(void *)(c + 7u * SS__SMP_G), ss__v_key_h(h0, SS__DIM_NROOKS + 0u));
    _mm256_storeu_si256((__m256i *)(void *)(c + 8u * SS__SMP_G), ss__v_key_h(h0, SS__DIM_NROOKS + 1u));
    for (k = 9; k < SS__SMP_NC_LESS; ++k) _mm256_storeu_si256((__m256i *)(void *)(c + k * SS__SMP_G), _mm256_setzero_si256());
    return 1;
}

/* A power-of-two spp = 2^k: the two permutations of the index (their cycle walk needs no
   step there), each the top k bits of its coordinate, the jitter draws the rest */
SS__SMP_BODY SS__AVX2 int ss__smp_kernel_nrooks_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                            uint32_t *o, float *of)
{
    uint32_t k = s->m_;
    __m256i j, px, py;
    if (!ss__smp_pow2(s)) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    j = ss__smp_v_slot0(s, ss__v_u(s->pidx_), g0);
    px = ss__v_permute(j, s->pw_, ss__v_ld(c + 3u * SS__SMP_G), ss__v_ld(c + 5u * SS__SMP_G), s->spp_);
    py = ss__v_permute(j, s->pw_, ss__v_ld(c + 4u * SS__SMP_G), ss__v_ld(c + 6u * SS__SMP_G), s->spp_);
    ss__v_store_xyf(o, of,
                    _mm256_add_epi32(ss__v_sll(px, 32u - k), ss__v_srl(ss__v_rand(ss__v_ld(c + 7u * SS__SMP_G), j), k)),
                    _mm256_add_epi32(ss__v_sll(py, 32u - k), ss__v_srl(ss__v_rand(ss__v_ld(c + 8u * SS__SMP_G), j), k)));
    return 1;
}
SS__SMP_AVX2_FILLS(nrooks, SS__SMP_NC_LESS, s, g0, cs, (void)0)
#endif

SS__SMP_OPS(nrooks, SS__SMP_NC_LESS, ss__smp_setup_nrooks, ss__smp_consts_nrooks,
            ss__smp_lanes_nrooks, 0, 0, 0, 0, ss__smp_consts_nrooks_avx2, ss__smp_group_nrooks_avx2,
            0, ss__smp_ff_nrooks)

SS__SMP_BATCH_OPS(mj, 0, 0)

/* CMJ (SHUF: its own point permutation P0 is the order, rows 1, 2): rows 3, 4 P1's key and
   rotation, 5, 6 P2's, 7, 8 the jitter keys; kc_ the spp-dependent part of ss__cmj_init
   (m, n2, the divisor, the cell steppers, the permutations' masks; SS__KC_KX, SS__KC_KY log2
   of power-of-two cell grids, 99 otherwise). */
static void ss__smp_consts_cmj(const ss_sampler *s, uint32_t *c)
{
    uint32_t c0 = c[0], c1 = ss__key(c0, SS__DIM_CMJ + 2u), c3 = ss__key(c0, SS__DIM_CMJ + 3u);
    uint32_t c5 = ss__key(c0, SS__DIM_CMJ + 4u);
    c[SS__SMP_G] = c1;
    c[2u * SS__SMP_G] = c1 % s->spp_;
    c[3u * SS__SMP_G] = c3;
    c[4u * SS__SMP_G] = c3 % s->kc_[SS__KC_M];
    c[5u * SS__SMP_G] = c5;
    c[6u * SS__SMP_G] = c5 % s->kc_[SS__KC_N2];
    c[7u * SS__SMP_G] = ss__key(c0, SS__DIM_CMJ + 0u);
    c[8u * SS__SMP_G] = ss__key(c0, SS__DIM_CMJ + 1u);
}

/* ss__cmj_point, its state from kc_ and the slot's keys */
static void ss__smp_lanes_cmj(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    ss__cmj g;
    uint32_t l;
    g.m = s->kc_[SS__KC_M];
    g.n2 = s->kc_[SS__KC_N2];
    g.inv = s->kc_[SS__KC_INV];
    g.ish = s->kc_[SS__KC_ISH];
    STRATSAMP_MEMCPY(&g.fx, s->kc_ + SS__KC_FX, sizeof g.fx);
    STRATSAMP_MEMCPY(&g.fy, s->kc_ + SS__KC_FY, sizeof g.fy);
    g.ps.l = s->spp_;
    g.pc.l = g.m;
    g.pd.l = g.n2;
    g.ps.w = s->kc_[SS__KC_PS];
    g.pc.w = s->kc_[SS__KC_PC];
    g.pd.w = s->kc_[SS__KC_PD];
    for (l = 0; l < SS__SMP_G; ++l) {
        g.ps.p = c[SS__SMP_G + l];
        g.ps.add = c[2u * SS__SMP_G + l];
        g.pc.p = c[3u * SS__SMP_G + l];
        g.pc.add = c[4u * SS__SMP_G + l];
        g.pd.p = c[5u * SS__SMP_G + l];
        g.pd.add = c[6u * SS__SMP_G + l];
        g.kx = c[7u * SS__SMP_G + l];
        g.ky = c[8u * SS__SMP_G + l];
        ss__cmj_point(&g, j[l], o + 2u * l);
    }
}

#if SS__X86_AVX2
/* Both cell grids of power-of-two size: P0, then s / m, s % m through P1 and P2 (kc_ as set
   up), the cells the top bits */
SS__SMP_BODY SS__AVX2 int ss__smp_kernel_cmj_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                         uint32_t *o, float *of)
{
    uint32_t cm = s->kc_[SS__KC_M], cn2 = s->kc_[SS__KC_N2], kfx = s->kc_[SS__KC_KX], kfy = s->kc_[SS__KC_KY];
    __m256i inv = ss__v_u(s->kc_[SS__KC_INV]), j, sv, b, a, cc, d, lo, hi;
    __m128i ish = _mm_cvtsi32_si128((int)s->kc_[SS__KC_ISH]);
    if (kfx >= 32u || kfy >= 32u) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    j = ss__smp_v_slot0(s, ss__v_u(s->pidx_), g0);
    sv = ss__v_permute(j, s->kc_[SS__KC_PS], ss__v_ld(c + SS__SMP_G), ss__v_ld(c + 2u * SS__SMP_G),
                       s->spp_);
    /* b = (s * inv) >> ish per lane: the even lanes' 64-bit products, then the odd ones' */
    lo = _mm256_srl_epi64(_mm256_mul_epu32(sv, inv), ish);
    hi = _mm256_srl_epi64(_mm256_mul_epu32(_mm256_srli_epi64(sv, 32), inv), ish);
    b = _mm256_blend_epi32(lo, _mm256_slli_epi64(hi, 32), 0xaa);
    a = _mm256_sub_epi32(sv, _mm256_mullo_epi32(b, ss__v_u(cm)));
    cc = ss__v_permute(a, s->kc_[SS__KC_PC], ss__v_ld(c + 3u * SS__SMP_G), ss__v_ld(c + 4u * SS__SMP_G), cm);
    d = ss__v_permute(b, s->kc_[SS__KC_PD], ss__v_ld(c + 5u * SS__SMP_G), ss__v_ld(c + 6u * SS__SMP_G), cn2);
    cc = _mm256_add_epi32(_mm256_mullo_epi32(cc, ss__v_u(cn2)), d);
    /* ss__fcell_point on grids of 2^k cells: the cell's top k bits, the draw's top 32 - k */
    ss__v_store_xyf(o, of,
                    _mm256_add_epi32(ss__v_sll(cc, 32u - kfx),
                                     ss__v_srl(ss__v_rand(ss__v_ld(c + 7u * SS__SMP_G), sv), kfx)),
                    _mm256_add_epi32(ss__v_sll(sv, 32u - kfy),
                                     ss__v_srl(ss__v_rand(ss__v_ld(c + 8u * SS__SMP_G), sv), kfy)));
    return 1;
}
SS__SMP_AVX2_FILLS(cmj, SS__SMP_NC_LESS, s, g0, cs, (void)0)
#endif

static void ss__smp_setup_cmj(ss_sampler *s)
{
    ss__cmj g;
    ss__cmj_init(&g, 0u, s->spp_);
    s->kc_[SS__KC_M] = g.m;
    s->kc_[SS__KC_N2] = g.n2;
    s->kc_[SS__KC_INV] = g.inv;
    s->kc_[SS__KC_ISH] = (uint32_t)g.ish;
    STRATSAMP_MEMCPY(s->kc_ + SS__KC_FX, &g.fx, sizeof g.fx);
    STRATSAMP_MEMCPY(s->kc_ + SS__KC_FY, &g.fy, sizeof g.fy);
    s->kc_[SS__KC_PS] = g.ps.w;
    s->kc_[SS__KC_PC] = g.pc.w;
    s->kc_[SS__KC_PD] = g.pd.w;
    s->kc_[SS__KC_KX] = (uint32_t)g.fx.k; /* 2^k cells (99: not a power of two) */
    s->kc_[SS__KC_KY] = (uint32_t)g.fy.k;
    if (s->kc_[SS__KC_KX] >= 32u || s->kc_[SS__KC_KY] >= 32u) s->ff_ = 0; /* cells not 2^k */
}

SS__SMP_OPS(cmj, SS__SMP_NC_LESS, ss__smp_setup_cmj, ss__smp_consts_cmj, ss__smp_lanes_cmj, 0,
            0, 0, 0, 0, ss__smp_group_cmj_avx2, 0, ss__smp_ff_cmj)
#endif /* STRATSAMP_NO_SAMPLER */

#endif
#ifndef STRATSAMP_NO_QMC
/* >>qmc ---------------------------------------------------------------------------------------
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
   3^7 points; 8 min(n, 3^7) + 1093 bytes of scratch through STRATSAMP_MALLOC for n > 256,
   at most 18589; none under STRATSAMP_SMALL, whose batch is the random access), random access
   about twenty hashes (the ones the batch tabulates).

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

   SPEED. The batches work in blocks of 64 points (16 on 32-bit and smaller targets:
   STRATSAMP_BLOCK) in local arrays; on x86 with GCC or Clang
   the Sobol and Hammersley blocks also exist as AVX2 code, used when the processor has AVX2
   (__builtin_cpu_supports). Integer operations only: both give the same bits, and the tests
   compare them. Define STRATSAMP_NO_SIMD to compile the portable loops alone.
   ------------------------------------------------------------------------------------------- */

/* The batches work in blocks of SS__QMC_BLOCK points written to a local array by a loop the
   compiler vectorizes, then copied out. On x86 with GCC or Clang the block loops are also
   compiled for AVX2 (8 lanes with a native 32-bit multiply) and picked at run time when the
   processor has it; integer operations only, so both give the same bits (define
   STRATSAMP_NO_SIMD to keep only the portable loop). */
#define SS__QMC_BLOCK SS__BLOCK(64u)

/* ---- Halton ---------------------------------------------------------------------------- */

#define SS__POW3_7 2187u      /* 3^7 */
#define SS__POW3_8 6561u      /* 3^8 */
#define SS__POW3_15 14348907u /* 3^15 */

/* The 6 permutations of {0,1,2} in lexicographic order, three entries each; the AVX2 kernel
   takes them packed 2 bits an entry (SS__PERM3_PACKED, from the same list). */
#define SS__PERM3_LIST(x_) x_(0, 1, 2) x_(0, 2, 1) x_(1, 0, 2) x_(1, 2, 0) x_(2, 0, 1) x_(2, 1, 0)
#define SS__PERM3_BYTES(a, b, c) a, b, c,
#define SS__PERM3_PACKED(a, b, c) (int)((a) | (b) << 2 | (c) << 4),
static const SS__ROM unsigned char ss__perm3[18] = {SS__PERM3_LIST(SS__PERM3_BYTES)};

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
SS__INLINE uint32_t ss__halton_place(uint32_t dc, uint32_t r)
{
    uint32_t lo = (uint32_t)((((uint64_t)dc << 24) + (SS__POW3_15 - 1u)) / SS__POW3_15) << 8;
    uint64_t hi = (((uint64_t)(dc + 1u) << 32) + (SS__POW3_15 - 1u)) / SS__POW3_15;
    return lo + (uint32_t)(((uint64_t)r * (hi - lo)) >> 32);
}

/* Point i from the seed's keys: kn the node permutations, kw the low digits' choices, hx
   the pre-hashed Owen seed of x, kt the tail draws. */
SS__INLINE void ss__halton_point(uint32_t kn, uint32_t kw, uint32_t hx, uint32_t kt, uint32_t i,
                                 uint32_t out[2])
{
    uint32_t sels, t = i, p = 0, w = 1, dc = 0, k;
    sels = ss__halton_low_sels(kw, i % SS__POW3_7);
    for (k = 0; k < 15u; ++k) {
        uint32_t d = t % 3u, s;
        t /= 3u;
        s = k < 7u ? ss__halton_node(kn, k, p) : (sels >> (3u * (k - 7u))) & 7u;
        dc = dc * 3u + ss__perm3[3u * s + d];
        p += d * w;
        w *= 3u;
    }
    out[0] = ss__reverse(ss__owen_rev(i, hx));
    out[1] = ss__halton_place(dc, ss__rand(kt, i));
}

SSDEF int ss_halton_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    ss__halton_point(ss__key(seed, 4), ss__key(seed, 5), ss__owen_seed(ss__key(seed, 3)),
                     ss__key(seed, 6), i, out);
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
    uint32_t *cell, *sel, hx, kt, i, p, k, m, dq[8];
    if (n <= 256u || SS__SMALL) return ss__gen_by_at(ss__at_halton, seed, n, xy);
    /* the leading cells that occur: all 3^7 from n = 3^7 on, else the first n */
    m = n < SS__POW3_7 ? n : SS__POW3_7;
    cell = (uint32_t *)ss__alloc(2u * sizeof(uint32_t) * (uint64_t)m + 1093u);
    if (!cell) return SS_ERR_NOMEM;
    sel = cell + m;
    {
        /* leading 7 digits: the node permutations of the 3^0 + ... + 3^6 = 1093 nodes */
        unsigned char *node = (unsigned char *)(sel + m);
        uint32_t kn = ss__key(seed, 4), kw = ss__key(seed, 5), base = 0, cnt = 1;
        for (k = 0; k < 7u; ++k) {
            for (p = 0; p < cnt; ++p) node[base + p] = (unsigned char)ss__halton_node(kn, k, p);
            base += cnt;
            cnt *= 3u;
        }
        for (p = 0; p < m; ++p) {
            uint32_t t = p, q = 0, w = 1, dc = 0, j;
            base = 0;
            for (k = 0; k < 7u; ++k) {
                uint32_t d = t % 3u;
                t /= 3u;
                dc = dc * 3u + ss__perm3[3u * node[base + q] + d];
                q += d * w;
                base += w;
                w *= 3u;
            }
            sel[p] = ss__halton_low_sels(kw, p);
            for (j = 0; j < 8u; ++j) dc = dc * 3u + ss__perm3[3u * ((sel[p] >> (3u * j)) & 7u)];
            cell[p] = dc;
        }
    }
    for (k = 0; k < 8u; ++k) dq[k] = 0;
    hx = ss__owen_seed(ss__key(seed, 3));
    kt = ss__key(seed, 6);
    for (i = 0, p = 0; i < n; ++i) {
        if (p == SS__POW3_7) {
            uint32_t j = 0, wj = SS__POW3_8 / 3u; /* digit 7 + j has weight 3^(7 - j) */
            p = 0;
            for (;;) {
                uint32_t od = dq[j], nd = od == 2u ? 0u : od + 1u, c;
                dq[j] = nd;
                for (c = 0; c < SS__POW3_7; ++c) {
                    const SS__ROM unsigned char *pm = ss__perm3 + 3u * ((sel[c] >> (3u * j)) & 7u);
                    cell[c] = cell[c] + wj * pm[nd] - wj * pm[od];
                }
                if (nd != 0u || ++j == 8u) break;
                wj /= 3u;
            }
        }
        ss__st(xy, 2u * (size_t)i, ss__reverse(ss__owen_rev(i, hx)));
        ss__st(xy, 2u * (size_t)i + 1u, ss__halton_place(cell[p], ss__rand(kt, i)));
        ++p;
    }
    ss__free(cell);
    return (int)n;
}

SS__PUBLIC_U32(halton) /* ss_halton_u32 */

/* ---- Hammersley ------------------------------------------------------------------------ */

SSDEF int ss_hammersley_at(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    int e = ss__args_at(out, n, i);
    if (e != SS_OK) return e;
    out[0] = ss__cell_point(i, n, ss__rand(ss__key(seed, 7), i));
    out[1] = ss__reverse(ss__owen_rev(i, ss__owen_seed(ss__key(seed, 8))));
    return SS_OK;
}

static int ss__at_hammersley(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    return ss_hammersley_at(seed, n, i, out);
}

/* Block of the hash draws of x (in the x slots) and the y coordinates of points i0 ..
   i0 + SS__QMC_BLOCK - 1. */
static void ss__hammersley_block(uint32_t i0, uint32_t kx, uint32_t hy, uint32_t *b)
{
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; ++j) {
        b[2u * j] = ss__rand(kx, i0 + j);
        b[2u * j + 1u] = ss__reverse(ss__owen_rev(i0 + j, hy));
    }
}

/* The column bounds are stepped as quotient and remainder: for a grid G (2^24 or 2^32),
   i G + n - 1 = L n + R with 0 <= R < n gives L = ceil(i G / n); adding d points adds
   d G = A n + B, so L += A + [R + B >= n] and R = (R + B) mod n. All R, B < n < 2^31. */
#if SS__X86_AVX2
/* 8 lanes, lane k at point i = i0 + 8t + k. st: L, R of the lo grid (G = 2^(32-sh)), then
   H, R' of the 2^32 grid (H = ceil(i 2^32 / n)), 8 words each, carried from block to block.
   c = {n, A8, B8, A8', B8', A1', B1', sh}: 8 G = A8 n + B8, 2^35 = A8' n + B8',
   2^32 = A1' n + B1'. Needs n >= 2 (a width below 2^32). */
SS__AVX2 SS__INLINE __m256i ss__v_ge(__m256i a, __m256i b) /* a >= b, unsigned */
{
    return _mm256_cmpeq_epi32(_mm256_max_epu32(a, b), a);
}

SS__AVX2 static void ss__hammersley_block_avx2(uint32_t i0, uint32_t kx, uint32_t hy, uint32_t *st,
                                         const uint32_t *c, uint32_t *b)
{
    const __m256i vk = _mm256_set1_epi32((int)kx), vkm = _mm256_set1_epi32((int)((kx >> 1) | 1u));
    const __m256i vh = _mm256_set1_epi32((int)hy), vhm = _mm256_set1_epi32((int)((hy >> 16) | 1u));
    const __m256i vc1 = _mm256_set1_epi32((int)0x7feb352du);
    const __m256i vc2 = _mm256_set1_epi32((int)0x846ca68bu);
    const __m256i vn = _mm256_set1_epi32((int)c[0]), va8 = _mm256_set1_epi32((int)c[1]);
    const __m256i vb8 = _mm256_set1_epi32((int)c[2]), va8x = _mm256_set1_epi32((int)c[3]);
    const __m256i vb8x = _mm256_set1_epi32((int)c[4]), va1x = _mm256_set1_epi32((int)c[5]);
    const __m256i vb1x = _mm256_set1_epi32((int)c[6]), vhimask = _mm256_set1_epi64x(-((int64_t)1 << 32));
    const __m128i vsh = _mm_cvtsi32_si128((int)c[7]);
    __m256i vl = _mm256_loadu_si256((const __m256i *)(const void *)st);
    __m256i vr = _mm256_loadu_si256((const __m256i *)(const void *)(st + 8));
    __m256i vhx = _mm256_loadu_si256((const __m256i *)(const void *)(st + 16));
    __m256i vrx = _mm256_loadu_si256((const __m256i *)(const void *)(st + 24));
    __m256i iv = ss__v_index(i0);
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; j += 8u) {
        __m256i r, x, lo, w, ge, pe, po;
        r = _mm256_mullo_epi32(_mm256_xor_si256(iv, vk), vkm); /* ss__rand = lowbias32 of */
        r = _mm256_xor_si256(r, _mm256_srli_epi32(r, 16));
        r = _mm256_mullo_epi32(r, vc1);
        r = _mm256_xor_si256(r, _mm256_srli_epi32(r, 15));
        r = _mm256_mullo_epi32(r, vc2);
        r = _mm256_xor_si256(r, _mm256_srli_epi32(r, 16));
        /* hi = H(i+1) = H + A1' + [R' + B1' >= n] (mod 2^32), lo = L << sh, w = hi - lo */
        ge = ss__v_ge(_mm256_add_epi32(vrx, vb1x), vn);
        lo = _mm256_sll_epi32(vl, vsh);
        w = _mm256_sub_epi32(_mm256_sub_epi32(_mm256_add_epi32(vhx, va1x), ge), lo);
        /* x = lo + ((r * w) >> 32): the high words of the even and odd lane products */
        pe = _mm256_srli_epi64(_mm256_mul_epu32(r, w), 32);
        po = _mm256_and_si256(_mm256_mul_epu32(_mm256_srli_epi64(r, 32), _mm256_srli_epi64(w, 32)),
                              vhimask);
        x = _mm256_add_epi32(lo, _mm256_or_si256(pe, po));
        ss__v_store_xy(b + 2u * j, x, ss__v_rev(ss__v_owen_rev(iv, vh, vhm)));
        /* every lane 8 points on */
        vr = _mm256_add_epi32(vr, vb8);
        ge = ss__v_ge(vr, vn);
        vr = _mm256_sub_epi32(vr, _mm256_and_si256(ge, vn));
        vl = _mm256_sub_epi32(_mm256_add_epi32(vl, va8), ge);
        vrx = _mm256_add_epi32(vrx, vb8x);
        ge = ss__v_ge(vrx, vn);
        vrx = _mm256_sub_epi32(vrx, _mm256_and_si256(ge, vn));
        vhx = _mm256_sub_epi32(_mm256_add_epi32(vhx, va8x), ge);
        iv = _mm256_add_epi32(iv, _mm256_set1_epi32(8));
    }
    _mm256_storeu_si256((__m256i *)(void *)st, vl);
    _mm256_storeu_si256((__m256i *)(void *)(st + 8), vr);
    _mm256_storeu_si256((__m256i *)(void *)(st + 16), vhx);
    _mm256_storeu_si256((__m256i *)(void *)(st + 24), vrx);
}
#endif

/* Batch: the same bits as ss__cell_point, the bounds stepped (simd = 0: portable loop only). */
static int ss__gen_hammersley_any(uint32_t seed, uint32_t n, void *xy, int simd, unsigned fmt)
{
    uint32_t kx = ss__key(seed, 7), hy = ss__owen_seed(ss__key(seed, 8)), i0, j;
    uint32_t b[2u * SS__QMC_BLOCK];
    unsigned sh = n <= ((uint32_t)1 << 24) ? 8u : 0u;
    uint64_t gl = (uint64_t)1 << (32u - sh), e32 = (uint64_t)1 << 32, lo = 0, h = 0, ln;
    uint32_t qa = (uint32_t)(gl / n), qb = (uint32_t)(gl % n), rem = n - 1u;
    uint64_t qax = e32 / n; /* 2^32 when n = 1 */
    uint32_t qbx = (uint32_t)(e32 % n), remx = n - 1u;
#if SS__X86_AVX2
    if (simd && n >= SS__QMC_BLOCK && ss__avx2()) {
        uint32_t st[32], c[8];
        for (j = 0; j < 8u; ++j) {
            uint64_t tx = j * gl + (n - 1u), ty = j * e32 + (n - 1u);
            st[j] = (uint32_t)(tx / n);
            st[8u + j] = (uint32_t)(tx % n);
            st[16u + j] = (uint32_t)(ty / n);
            st[24u + j] = (uint32_t)(ty % n);
        }
        c[0] = n;
        c[1] = (uint32_t)((8u * gl) / n);
        c[2] = (uint32_t)((8u * gl) % n);
        c[3] = (uint32_t)((8u * e32) / n);
        c[4] = (uint32_t)((8u * e32) % n);
        c[5] = (uint32_t)qax;
        c[6] = qbx;
        c[7] = sh;
        for (i0 = 0; i0 < n; i0 += SS__QMC_BLOCK) {
            uint32_t m = n - i0 < SS__QMC_BLOCK ? n - i0 : SS__QMC_BLOCK;
            ss__hammersley_block_avx2(i0, kx, hy, st, c, b);
            ss__put_words(xy, 2u * (size_t)i0, b, 2u * m, fmt, 1);
        }
        return (int)n;
    }
#endif
    /* lo = L(i) << sh with L(0) = 0, R(0) = n - 1; h = H(i) with the same start */
    for (i0 = 0; i0 < n; i0 += SS__QMC_BLOCK) {
        uint32_t m = n - i0 < SS__QMC_BLOCK ? n - i0 : SS__QMC_BLOCK;
        ss__hammersley_block(i0, kx, hy, b);
        for (j = 0; j < m; ++j) {
            uint32_t cy;
            rem += qb;
            cy = rem >= n;
            rem -= n & (0u - cy);
            ln = (lo >> sh) + qa + cy; /* L(i+1) */
            remx += qbx;
            cy = remx >= n;
            remx -= n & (0u - cy);
            h += qax + cy; /* H(i+1), the exact upper bound of column i */
            b[2u * j] = (uint32_t)lo + (uint32_t)(((uint64_t)b[2u * j] * (h - lo)) >> 32);
            lo = ln << sh;
        }
        ss__put_words(xy, 2u * (size_t)i0, b, 2u * m, fmt, 0);
    }
    (void)simd;
    return (int)n;
}

static int ss__gen_hammersley(uint32_t seed, uint32_t n, void *xy)
{
    if (SS__SMALL) return ss__gen_by_at(ss__at_hammersley, seed, n, xy);
    return ss__gen_hammersley_any(seed, n, xy, 1, SS__FMT_U32);
}

static int ss__genx_hammersley(uint32_t seed, uint32_t n, void *xy, unsigned fmt)
{
    return ss__gen_hammersley_any(seed, n, xy, 1, fmt);
}

SS__PUBLIC_U32(hammersley) /* ss_hammersley_u32 */

/* ---- Sobol ---------------------------------------------------------------------------- */

/* reverse(d1(i)): bit k of the result is the XOR of the bits j of i with k subset of j. */
SS__STEP uint32_t ss__sobol_d1r(uint32_t i)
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
    out[0] = ss__reverse(ss__owen_rev(i, ss__owen_seed(ss__key(seed, 0))));
    out[1] = ss__reverse(ss__owen_rev(ss__sobol_d1r(i), ss__owen_seed(ss__key(seed, 1))));
    return SS_OK;
}

SSDEF int ss_sobol_shuffled_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    return ss_sobol_at(seed, ss__owen(i, ss__key(seed, 2)), out);
}

/* Block of Sobol points i0 .. i0 + SS__QMC_BLOCK - 1 (h0, h1, h2 the pre-hashed scramble seeds
   of x, y and the index shuffle) into b[0 .. 2 SS__QMC_BLOCK - 1]. */
static void ss__sobol_block(uint32_t i0, uint32_t h0, uint32_t h1, uint32_t h2, int shuffled,
                            uint32_t *b)
{
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; ++j) {
        uint32_t i = i0 + j;
        if (shuffled) i = ss__reverse(ss__owen_rev(ss__reverse(i), h2));
        b[2u * j] = ss__reverse(ss__owen_rev(i, h0));
        b[2u * j + 1u] = ss__reverse(ss__owen_rev(ss__sobol_d1r(i), h1));
    }
}

#if SS__X86_AVX2

/* ss__v_sobol_d1r for v < 2^bits: the steps that move no bit left out */
SS__INLINE SS__AVX2 __m256i ss__v_sobol_d1r_bits(__m256i v, uint32_t bits)
{
    const __m256i m1 = ss__vk(SS__VK_M1), m2 = ss__vk(SS__VK_M2);
    const __m256i m4 = ss__vk(SS__VK_NIB), m8 = ss__vk(SS__VK_M8);
    v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 1), m1));
    v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 2), m2));
    v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 4), m4));
    if (bits > 8u) v = _mm256_xor_si256(v, _mm256_and_si256(_mm256_srli_epi32(v, 8), m8));
    if (bits > 16u) v = _mm256_xor_si256(v, _mm256_srli_epi32(v, 16));
    return v;
}

SS__INLINE SS__AVX2 __m256i ss__v_sobol_d1r(__m256i v)
{
    return ss__v_sobol_d1r_bits(v, 32u);
}

/* The block of points i0 .. i0 + SS__QMC_BLOCK - 1 (as ss__sobol_block) at element 2 i0 of
   xy in the format fmt. Unshuffled, y's d1r(i) is d1r(i0 + 8k) ^ d1r(j) for lane j (d1r is
   linear over GF(2) and i0 + 8k has no bit below 3): one scalar d1r a vector. */
SS__AVX2 static void ss__sobol_block_avx2(uint32_t i0, uint32_t h0, uint32_t h1, uint32_t h2,
                                          int shuffled, void *xy, unsigned fmt)
{
    const __m256i hv0 = _mm256_set1_epi32((int)h0), mv0 = _mm256_set1_epi32((int)((h0 >> 16) | 1u));
    const __m256i hv1 = _mm256_set1_epi32((int)h1), mv1 = _mm256_set1_epi32((int)((h1 >> 16) | 1u));
    const __m256i hv2 = _mm256_set1_epi32((int)h2), mv2 = _mm256_set1_epi32((int)((h2 >> 16) | 1u));
    const __m256i dj = ss__v_sobol_d1r_bits(ss__v_index(0), 3u);
    __m256i iv = ss__v_index(i0);
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; j += 8u) {
        __m256i i = iv, d;
        if (shuffled) {
            i = ss__v_rev(ss__v_owen_rev(ss__v_rev(i), hv2, mv2));
            d = ss__v_sobol_d1r(i);
        } else {
            d = _mm256_xor_si256(_mm256_set1_epi32((int)ss__sobol_d1r(i0 + j)), dj);
        }
        ss__v_put_xy(xy, 2u * ((size_t)i0 + j), ss__v_rev(ss__v_owen_rev(i, hv0, mv0)),
                     ss__v_rev(ss__v_owen_rev(d, hv1, mv1)), fmt);
        iv = _mm256_add_epi32(iv, _mm256_set1_epi32(8));
    }
}
#endif

#if SS__X86_AVX512
#if defined(__cplusplus) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push /* g++ 12's AVX-512 headers: see the dartstrat-jittered kernel */
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
/* ss__v_rev in 16 lanes */
SS__INLINE SS__AVX512 __m512i ss__w_rev(__m512i v)
{
    const __m512i m4 = _mm512_set1_epi8(0x0f);
    const __m512i lo_t = _mm512_broadcast_i32x4(_mm_setr_epi8(0, 8, 4, 12, 2, 10, 6, 14, 1, 9, 5, 13, 3, 11, 7, 15));
    const __m512i hi_t = _mm512_broadcast_i32x4(_mm_setr_epi8(0, -128, 64, -64, 32, -96, 96, -32, 16, -112, 80,
                                                              -48, 48, -80, 112, -16));
    const __m512i bs = _mm512_broadcast_i32x4(_mm_setr_epi8(3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8, 15, 14, 13, 12));
    __m512i l = _mm512_and_si512(v, m4), h = _mm512_and_si512(_mm512_srli_epi16(v, 4), m4);
    v = _mm512_or_si512(_mm512_shuffle_epi8(hi_t, l), _mm512_shuffle_epi8(lo_t, h));
    return _mm512_shuffle_epi8(v, bs);
}

/* ss__owen_rev in 16 lanes (hv the hashed seed, mv (hseed >> 16) | 1) */
SS__INLINE SS__AVX512 __m512i ss__w_owen_rev(__m512i r, __m512i hv, __m512i mv)
{
    r = _mm512_xor_si512(r, _mm512_mullo_epi32(r, _mm512_set1_epi32(0x3d20adea)));
    r = _mm512_mullo_epi32(_mm512_add_epi32(r, hv), mv);
    r = _mm512_xor_si512(r, _mm512_mullo_epi32(r, _mm512_set1_epi32(0x05526c56)));
    return _mm512_xor_si512(r, _mm512_mullo_epi32(r, _mm512_set1_epi32(0x53a22864)));
}

/* Lanes x and y as 16 interleaved points at element e of the output o in the format fmt
   (ss__v_put_xy in 16 lanes; the doubles converted unsigned, u times 2^-32, exact). */
SS__INLINE SS__AVX512 void ss__w_put_xy(void *o, size_t e, __m512i x, __m512i y, unsigned fmt)
{
    const __m512i il = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
    const __m512i ih = _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
    if (fmt == SS__FMT_F32) {
        const __m512 sc = _mm512_set1_ps(1.0f / 16777216.0f);
        __m512 fx = _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_srli_epi32(x, 8)), sc);
        __m512 fy = _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_srli_epi32(y, 8)), sc);
        _mm512_storeu_ps((float *)o + e, _mm512_permutex2var_ps(fx, il, fy));
        _mm512_storeu_ps((float *)o + e + 16, _mm512_permutex2var_ps(fx, ih, fy));
    } else {
        __m512i lo = _mm512_permutex2var_epi32(x, il, y), hi = _mm512_permutex2var_epi32(x, ih, y);
        if (fmt == SS__FMT_U32) {
            _mm512_storeu_si512((void *)((uint32_t *)o + e), lo);
            _mm512_storeu_si512((void *)((uint32_t *)o + e + 16), hi);
        } else {
            const __m512d sc = _mm512_set1_pd(1.0 / 4294967296.0);
            double *d = (double *)o + e;
            _mm512_storeu_pd(d, _mm512_mul_pd(_mm512_cvtepu32_pd(_mm512_castsi512_si256(lo)), sc));
            _mm512_storeu_pd(d + 8, _mm512_mul_pd(_mm512_cvtepu32_pd(_mm512_extracti64x4_epi64(lo, 1)), sc));
            _mm512_storeu_pd(d + 16, _mm512_mul_pd(_mm512_cvtepu32_pd(_mm512_castsi512_si256(hi)), sc));
            _mm512_storeu_pd(d + 24, _mm512_mul_pd(_mm512_cvtepu32_pd(_mm512_extracti64x4_epi64(hi, 1)), sc));
        }
    }
}

/* ss__sobol_block_avx2 in 16 lanes (unshuffled: the lanes' d1r(j), j < 16, from a table) */
SS__AVX512 static void ss__sobol_block_avx512(uint32_t i0, uint32_t h0, uint32_t h1, uint32_t h2,
                                              int shuffled, void *xy, unsigned fmt)
{
    const __m512i hv0 = _mm512_set1_epi32((int)h0), mv0 = _mm512_set1_epi32((int)((h0 >> 16) | 1u));
    const __m512i hv1 = _mm512_set1_epi32((int)h1), mv1 = _mm512_set1_epi32((int)((h1 >> 16) | 1u));
    const __m512i hv2 = _mm512_set1_epi32((int)h2), mv2 = _mm512_set1_epi32((int)((h2 >> 16) | 1u));
    const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const __m512i dj = _mm512_setr_epi32(0, 1, 3, 2, 5, 4, 6, 7, 15, 14, 12, 13, 10, 11, 9, 8);
    uint32_t j;
    for (j = 0; j < SS__QMC_BLOCK; j += 16u) {
        __m512i i = _mm512_add_epi32(_mm512_set1_epi32((int)(i0 + j)), lane), d;
        if (shuffled) {
            i = ss__w_rev(ss__w_owen_rev(ss__w_rev(i), hv2, mv2));
            d = i; /* d1r below, lane by lane as the words are: the same steps in 16 lanes */
            d = _mm512_xor_si512(d, _mm512_and_si512(_mm512_srli_epi32(d, 1), _mm512_set1_epi32(0x55555555)));
            d = _mm512_xor_si512(d, _mm512_and_si512(_mm512_srli_epi32(d, 2), _mm512_set1_epi32(0x33333333)));
            d = _mm512_xor_si512(d, _mm512_and_si512(_mm512_srli_epi32(d, 4), _mm512_set1_epi32(0x0f0f0f0f)));
            d = _mm512_xor_si512(d, _mm512_and_si512(_mm512_srli_epi32(d, 8), _mm512_set1_epi32(0x00ff00ff)));
            d = _mm512_xor_si512(d, _mm512_srli_epi32(d, 16));
        } else {
            d = _mm512_xor_si512(_mm512_set1_epi32((int)ss__sobol_d1r(i0 + j)), dj);
        }
        ss__w_put_xy(xy, 2u * ((size_t)i0 + j), ss__w_rev(ss__w_owen_rev(i, hv0, mv0)),
                     ss__w_rev(ss__w_owen_rev(d, hv1, mv1)), fmt);
    }
}
#if defined(__cplusplus) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

/* simd: the loops' level (ss__simd; the tests run each level the CPU has). */
static int ss__gen_sobol_any(uint32_t seed, uint32_t n, void *xy, int shuffled, int simd,
                             unsigned fmt)
{
    uint32_t h0 = ss__owen_seed(ss__key(seed, 0)), h1 = ss__owen_seed(ss__key(seed, 1));
    uint32_t h2 = ss__owen_seed(ss__key(seed, 2)), i0, b[2u * SS__QMC_BLOCK];
    for (i0 = 0; i0 < n; i0 += SS__QMC_BLOCK) {
        uint32_t m = n - i0 < SS__QMC_BLOCK ? n - i0 : SS__QMC_BLOCK;
        if (m == SS__QMC_BLOCK) { /* a whole block straight into the output */
#if SS__X86_AVX512
            if (simd == 2 && SS__QMC_BLOCK >= 16u) { /* (16 lanes a step) */
                ss__sobol_block_avx512(i0, h0, h1, h2, shuffled, xy, fmt);
                continue;
            }
#endif
#if SS__X86_AVX2
            if (simd >= 1) {
                ss__sobol_block_avx2(i0, h0, h1, h2, shuffled, xy, fmt);
                continue;
            }
#endif
        }
        ss__sobol_block(i0, h0, h1, h2, shuffled, b);
        ss__put_words(xy, 2u * (size_t)i0, b, 2u * m, fmt, simd >= 1);
    }
    return (int)n;
}

static int ss__at_sobol(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    return ss_sobol_at(seed, i, out);
}

static int ss__at_sobol_shuffled(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    return ss_sobol_shuffled_at(seed, i, out);
}

static int ss__gen_sobol(uint32_t seed, uint32_t n, void *xy)
{
    if (SS__SMALL) return ss__gen_by_at(ss__at_sobol, seed, n, xy);
    return ss__gen_sobol_any(seed, n, xy, 0, ss__simd(), SS__FMT_U32);
}

static int ss__genx_sobol(uint32_t seed, uint32_t n, void *xy, unsigned fmt)
{
    return ss__gen_sobol_any(seed, n, xy, 0, ss__simd(), fmt);
}

static int ss__gen_sobol_shuffled(uint32_t seed, uint32_t n, void *xy)
{
    if (SS__SMALL) return ss__gen_by_at(ss__at_sobol_shuffled, seed, n, xy);
    return ss__gen_sobol_any(seed, n, xy, 1, ss__simd(), SS__FMT_U32);
}

SS__PUBLIC_U32(sobol) /* ss_sobol_u32 */

SS__PUBLIC_U32(sobol_shuffled) /* ss_sobol_shuffled_u32 */

#ifndef STRATSAMP_NO_SAMPLER
/* >>sampler-qmc -------------------------------------------------------------------------------
   The renderer sampler's kernels of the QMC family (see ss__smp_ops): rows 3 and on the keys
   ss__at_<fn> derives from the pattern seed (pre-hashed Owen seeds where it Owen-scrambles).
   ------------------------------------------------------------------------------------------- */

/* Halton: rows 3, 4, 6 the keys of the base-3 digits' selection, 5 the Owen seed of x */
static void ss__smp_consts_halton(const ss_sampler *s, uint32_t *c)
{
    (void)s;
    c[3u * SS__SMP_G] = ss__key(c[0], 4u);
    c[4u * SS__SMP_G] = ss__key(c[0], 5u);
    c[5u * SS__SMP_G] = ss__owen_seed(ss__key(c[0], 3u));
    c[6u * SS__SMP_G] = ss__key(c[0], 6u);
}

static void ss__smp_lanes_halton(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    uint32_t l;
    (void)s;
    for (l = 0; l < SS__SMP_G; ++l)
        ss__halton_point(c[3u * SS__SMP_G + l], c[4u * SS__SMP_G + l], c[5u * SS__SMP_G + l],
                         c[6u * SS__SMP_G + l], j[l], o + 2u * l);
}

#if SS__X86_AVX2
/* ss__smp_consts_halton, 8 slots at once */
SS__AVX2 static int ss__smp_consts_halton_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i d0, h0 = ss__smp_v_consts_base(ps, g0, 1, c, &d0);
    (void)s;
    ss__smp_v_consts_rest(c, SS__SMP_NC_LESS, ss__v_key_h(h0, 4u), ss__v_key_h(h0, 5u),
                          ss__v_hash(_mm256_xor_si256(ss__v_key_h(h0, 3u), ss__v_u(0x79c68e4au))));
    _mm256_storeu_si256((__m256i *)(void *)(c + 6u * SS__SMP_G), ss__v_key_h(h0, 6u));
    return 1;
}

/* The high words of the lanes' 64-bit products a b */
SS__INLINE SS__AVX2 __m256i ss__v_mulhi(__m256i a, __m256i b)
{
    __m256i ev = _mm256_srli_epi64(_mm256_mul_epu32(a, b), 32);
    __m256i od = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), _mm256_srli_epi64(b, 32));
    return _mm256_blend_epi32(ev, od, 0xaa);
}

/* ss__halton_place of 8 cells in 32-bit lanes (exact), with no 64-bit quotient: a float
   gives each bound within one, an integer product says which of the three it is. With
   3^15 < 2^24, L = lo / 256 = ceil(dc 2^24 / 3^15) = dc + ceil(dc c1) for c1 = (2^24 - 3^15)
   / 3^15, and hi = ceil((dc + 1) 2^32 / 3^15) = 299 (dc + 1) + ceil((dc + 1) c2) for c2 =
   (2^32 - 299 3^15) / 3^15; dc + 1 <= 3^15 < 2^24 converts exactly, and dc c1, (dc + 1) c2
   are below 2^23, so the float product (in any rounding mode, c1 and c2 rounded too) is off
   by less than one, and so is its ceiling. The exact bound B of x / 3^15 (x = dc 2^24, or
   (dc + 1) 2^32) has e = B 3^15 - x in [0, 3^15); an estimate one above has e in
   [3^15, 2 3^15), one below in [-3^15, 0). e mod 2^32 is a 32-bit product less x's low word
   (hi's x has none), so read as signed it shows which, and the compares mend it. (hi is 2^32
   for the last cell, 0 as a word: hi - lo still comes out right mod 2^32.) */
SS__INLINE SS__AVX2 __m256i ss__v_halton_bound(__m256i est, __m256i xlo)
{
    const __m256i top = ss__v_u(SS__POW3_15 - 1u);
    __m256i e = _mm256_sub_epi32(_mm256_mullo_epi32(est, ss__v_u(SS__POW3_15)), xlo);
    return _mm256_sub_epi32(_mm256_add_epi32(est, _mm256_cmpgt_epi32(e, top)),
                            _mm256_cmpgt_epi32(_mm256_setzero_si256(), e)); /* masks: -1 */
}

/* ceil(v c) of 8 integers v below 2^24 (exact as floats), through the float product */
SS__INLINE SS__AVX2 __m256i ss__v_ceil_mul(__m256i v, float c)
{
    return _mm256_cvttps_epi32(_mm256_ceil_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(v), _mm256_set1_ps(c))));
}

SS__SMP_BODY SS__AVX2 __m256i ss__v_halton_place(__m256i dc, __m256i r)
{
    __m256i d1 = _mm256_add_epi32(dc, ss__v_u(1u));
    __m256i l = _mm256_add_epi32(dc, ss__v_ceil_mul(dc, (float)((16777216.0 - SS__POW3_15) / SS__POW3_15)));
    __m256i h = _mm256_add_epi32(_mm256_mullo_epi32(d1, ss__v_u(299u)),
                                 ss__v_ceil_mul(d1, (float)((4294967296.0 - 299.0 * SS__POW3_15) / SS__POW3_15)));
    l = ss__v_sll(ss__v_halton_bound(l, ss__v_sll(dc, 24u)), 8u);
    h = ss__v_halton_bound(h, _mm256_setzero_si256());
    return _mm256_add_epi32(l, ss__v_mulhi(r, _mm256_sub_epi32(h, l)));
}

/* minus floor(3 w / 2^32) of 8 words: the masks of w >= ceil(2^32 / 3) and w >= ceil(2^33 / 3)
   (-1 each), compared signed with the top bits flipped (AVX2 compares only signed words) */
SS__INLINE SS__AVX2 __m256i ss__v_floor3_neg(__m256i w)
{
    w = _mm256_xor_si256(w, ss__v_u(0x80000000u));
    return _mm256_add_epi32(_mm256_cmpgt_epi32(w, ss__v_u(0x55555555u ^ 0x80000000u)),
                            _mm256_cmpgt_epi32(w, ss__v_u(0xaaaaaaaau ^ 0x80000000u)));
}

/* dc (the images of digits 0 .. 6) followed by those of digits 7 .. 14 of 8 indices whose
   digits there are all 0 (indices below 3^7, any pixel of up to 2048 spp): perm3's
   permutation s takes 0 to s >> 1 (the table is in lexicographic order), and
   floor(floor(6 w / 2^32) / 2) = floor(3 w / 2^32), so the image of digit 7 + b is
   f_b = floor(3 w_b / 2^32) for the words of ss__halton_low_sels's base-6 digits, w_b = 6^b w
   mod 2^32. Each w_b is its own product, so the 8 digits do not wait on one another, and
   3^7 f_0 + ... + f_7 is summed as a tree (ss__v_floor3_neg also gives the kernel's digits
   below 7 that are 0 in every lane). */
SS__SMP_BODY SS__AVX2 __m256i ss__v_halton_zero_tail(__m256i dc, __m256i w)
{
    __m256i f[8]; /* minus the digits */
    uint32_t b, m = 1;
    for (b = 0; b < 8u; ++b) {
        f[b] = ss__v_floor3_neg(b ? _mm256_mullo_epi32(w, ss__v_u(m)) : w);
        m *= 6u;
    }
    for (b = 0; b < 8u; b += 2u) f[b] = _mm256_add_epi32(_mm256_add_epi32(f[b], _mm256_add_epi32(f[b], f[b])), f[b + 1u]);
    f[0] = _mm256_add_epi32(_mm256_mullo_epi32(f[0], ss__v_u(9u)), f[2]);
    f[4] = _mm256_add_epi32(_mm256_mullo_epi32(f[4], ss__v_u(9u)), f[6]);
    f[0] = _mm256_add_epi32(_mm256_mullo_epi32(f[0], ss__v_u(81u)), f[4]);
    return _mm256_sub_epi32(_mm256_mullo_epi32(dc, ss__v_u(SS__POW3_8)), f[0]);
}

/* ss__halton_point of the group's 8 indices: the 15 base-3 digits lane by lane (t / 3 as a
   multiply), each digit's permutation from the 6 of {0,1,2} packed 2 bits an entry; digits 7
   and on by ss__v_halton_zero_tail where every lane's are 0 */
SS__SMP_BODY SS__AVX2 int ss__smp_kernel_halton_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                            uint32_t *o, float *of)
{
    __m256i j, t, p, dc, sels, perms, kn = ss__v_ld(c + 3u * SS__SMP_G), hx = ss__v_ld(c + 5u * SS__SMP_G);
    __m256i third = ss__v_u(0xaaaaaaabu), six = ss__v_u(6u), three = ss__v_u(3u);
    uint32_t k, w = 1, narrow;
    if (!ss__smp_v_seq(s, c, &j)) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    j = ss__smp_v_slot0(s, j, g0);
    narrow = ss__smp_v_levels(s) <= 16u;
    perms = _mm256_setr_epi32(SS__PERM3_LIST(SS__PERM3_PACKED) 0, 0);
    t = j;
    p = dc = sels = _mm256_setzero_si256();
    for (k = 0; k < 15u; ++k) {
        __m256i q = t, d = t, sel; /* the digits above every lane's index: 0 (t = 0: no division) */
        int zero = _mm256_testz_si256(t, t);
        if (!zero) {
            /* t / 3: for t < 2^16 (indices of 16 bits or fewer) (43691 t) >> 17, whose excess over
               t / 3 is below 2^16 / (3 2^17), so its floor is exact */
            q = narrow ? ss__v_srl(_mm256_mullo_epi32(t, ss__v_u(43691u)), 17u) : ss__v_srl(ss__v_mulhi(t, third), 1u);
            d = _mm256_sub_epi32(t, _mm256_add_epi32(q, _mm256_add_epi32(q, q)));
        }
        if (k < 7u) {
            __m256i h = ss__v_rand(kn, _mm256_add_epi32(ss__v_sll(p, 3u), ss__v_u(k)));
            if (zero) { /* digit 0 in every lane: its image s >> 1 (see ss__v_halton_zero_tail) */
                dc = _mm256_sub_epi32(_mm256_add_epi32(dc, _mm256_add_epi32(dc, dc)), ss__v_floor3_neg(h));
                w *= 3u;
                continue;
            }
            sel = ss__v_mulhi(h, six);
        } else {
            if (k == 7u) { /* ss__halton_low_sels of p = i mod 3^7: base-6 digits of a hash */
                __m256i wv = ss__v_rand(ss__v_ld(c + 4u * SS__SMP_G), p);
                uint32_t b;
                if (zero) {
                    dc = ss__v_halton_zero_tail(dc, wv);
                    break;
                }
                for (b = 0; b < 8u; ++b) {
                    sels = _mm256_or_si256(sels, ss__v_sll(ss__v_mulhi(wv, six), 3u * b));
                    wv = _mm256_add_epi32(ss__v_sll(wv, 2u), _mm256_add_epi32(wv, wv)); /* 6 wv */
                }
            }
            sel = _mm256_and_si256(ss__v_srl(sels, 3u * (k - 7u)), ss__v_u(7u));
        }
        dc = _mm256_add_epi32(_mm256_add_epi32(dc, _mm256_add_epi32(dc, dc)),
                              _mm256_and_si256(_mm256_srlv_epi32(_mm256_permutevar8x32_epi32(perms, sel),
                                                                 _mm256_add_epi32(d, d)),
                                               three));
        if (k < 7u) p = _mm256_add_epi32(p, _mm256_mullo_epi32(d, ss__v_u(w)));
        w *= 3u;
        t = q;
    }
    ss__v_store_xyf(o, of, ss__v_rev(ss__v_owen_rev(j, hx, ss__v_owen_mul(hx))),
                    ss__v_halton_place(dc, ss__v_rand(ss__v_ld(c + 6u * SS__SMP_G), j)));
    return 1;
}
SS__SMP_AVX2_FILLS(halton, SS__SMP_NC_LESS, s, g0, cs, (void)0)
#endif

SS__SMP_OPS(halton, SS__SMP_NC_LESS, 0, ss__smp_consts_halton, ss__smp_lanes_halton, 0, 0, 0,
            0, ss__smp_consts_halton_avx2, ss__smp_group_halton_avx2, 0, ss__smp_ff_halton)

/* Hammersley (ss_hammersley_at): row 3 the jitter key, 4 the Owen seed of y; SS__KC_FX the
   1/spp cell stepper. */
static void ss__smp_setup_hammersley(ss_sampler *s)
{
    ss__fcell f;
    ss__fcell_init(&f, s->spp_);
    STRATSAMP_MEMCPY(s->kc_ + SS__KC_FX, &f, sizeof f);
}

static void ss__smp_consts_hammersley(const ss_sampler *s, uint32_t *c)
{
    (void)s;
    c[3u * SS__SMP_G] = ss__key(c[0], 7u);
    c[4u * SS__SMP_G] = ss__owen_seed(ss__key(c[0], 8u));
}

static void ss__smp_lanes_hammersley(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    ss__fcell f;
    uint32_t l;
    STRATSAMP_MEMCPY(&f, s->kc_ + SS__KC_FX, sizeof f);
    for (l = 0; l < SS__SMP_G; ++l) {
        o[2u * l] = ss__fcell_point(&f, j[l], ss__rand(c[3u * SS__SMP_G + l], j[l]));
        o[2u * l + 1u] = ss__reverse(ss__owen_rev(j[l], c[4u * SS__SMP_G + l]));
    }
}

#if SS__X86_AVX2
/* (a power-of-two spp: the SET order as jittered's) */
SS__AVX2 static int ss__smp_consts_hammersley_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i h0;
    if (!ss__smp_pow2(s)) return 0;
    h0 = ss__smp_v_consts_set(s, ps, g0, c);
    ss__smp_v_consts_rest(c, SS__SMP_NC_LESS, ss__v_key_h(h0, 7u),
                          ss__v_hash(_mm256_xor_si256(ss__v_key_h(h0, 8u), ss__v_u(0x79c68e4au))),
                          _mm256_setzero_si256());
    return 1;
}

/* A power-of-two spp = 2^k: x the column j (its top k bits) and the jitter draw, y the
   Owen-scrambled bit reversal of j */
SS__SMP_BODY SS__AVX2 int ss__smp_kernel_hammersley_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                                uint32_t *o, float *of)
{
    uint32_t k = s->m_;
    __m256i j, hy = ss__v_ld(c + 4u * SS__SMP_G);
    if (!ss__smp_pow2(s)) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    j = ss__smp_v_set_index(s, c, g0);
    ss__v_store_xyf(o, of,
                    _mm256_add_epi32(ss__v_sll(j, 32u - k), ss__v_srl(ss__v_rand(ss__v_ld(c + 3u * SS__SMP_G), j), k)),
                    ss__v_rev(ss__v_owen_rev(j, hy, ss__v_owen_mul(hy))));
    return 1;
}
/* (its orders made ahead, when they are due, as jittered's) */
SS__SMP_AVX2_FILLS(hammersley, SS__SMP_NC_LESS, s, g0, cs,
                 if (s->ptab_ && ss__smp_due(s, ss__smp_ptab_made(cs), g0)) ss__smp_ptab_make(s, cs, g0))
#endif

SS__SMP_OPS(hammersley, SS__SMP_NC_LESS, ss__smp_setup_hammersley, ss__smp_consts_hammersley,
            ss__smp_lanes_hammersley, 0, 0, 0, 1, ss__smp_consts_hammersley_avx2,
            ss__smp_group_hammersley_avx2, 0, ss__smp_ff_hammersley)

/* Sobol: rows 3, 4 the Owen seeds of x and y (ss_sobol_at's steps) */

static void ss__smp_lanes_sobol(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    uint32_t l;
    (void)s;
    for (l = 0; l < SS__SMP_G; ++l) {
        o[2u * l] = ss__reverse(ss__owen_rev(j[l], c[3u * SS__SMP_G + l]));
        o[2u * l + 1u] = ss__reverse(ss__owen_rev(ss__sobol_d1r(j[l]), c[4u * SS__SMP_G + l]));
    }
}

/* blue noise: index g of the slot's sequence through ss_sobol_at's steps (rows 2, 3 its
   pre-hashed x, y seeds) */
static void ss__smp_bn_sobol(const ss_sampler *s, const uint32_t *c, uint32_t *o)
{
    uint32_t l;
    for (l = 0; l < SS__SMP_G; ++l) {
        uint32_t g = ss__smp_bn_index(s, c, l);
        o[2u * l] = ss__reverse(ss__owen_rev(g, c[2u * SS__SMP_G + l]));
        o[2u * l + 1u] = ss__reverse(ss__owen_rev(ss__sobol_d1r(g), c[3u * SS__SMP_G + l]));
    }
}

#if SS__X86_AVX2

SS__SMP_BODY SS__AVX2 int ss__smp_kernel_sobol_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                           uint32_t *o, float *of)
{
    __m256i j, hx = ss__v_ld(c + 3u * SS__SMP_G), hy = ss__v_ld(c + 4u * SS__SMP_G);
    if (!ss__smp_v_seq(s, c, &j)) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    j = ss__smp_v_slot0(s, j, g0);
    ss__v_store_xyf(o, of, ss__v_rev(ss__v_owen_rev(j, hx, ss__v_owen_mul(hx))),
                    ss__v_rev(ss__v_owen_rev(ss__v_sobol_d1r_bits(j, ss__smp_v_levels(s)), hy,
                                             ss__v_owen_mul(hy))));
    return 1;
}
SS__SMP_AVX2_FILLS(sobol, SS__SMP_NC_LESS, s, g0, cs, (void)0)

SS__AVX2 static void ss__smp_bn_sobol_avx2(const ss_sampler *s, const uint32_t *c, uint32_t *o)
{
    __m256i g = ss__smp_v_bn_index(s, c), hx = ss__v_ld(c + 2u * SS__SMP_G), hy = ss__v_ld(c + 3u * SS__SMP_G);
    ss__v_store_xy(o, ss__v_rev(ss__v_owen_rev(g, hx, ss__v_owen_mul(hx))),
                   ss__v_rev(ss__v_owen_rev(ss__v_sobol_d1r(g), hy, ss__v_owen_mul(hy))));
}
#endif

SS__SMP_OPS(sobol, SS__SMP_NC_LESS, 0, ss__smp_consts_owen2, ss__smp_lanes_sobol,
            ss__smp_bn_sobol, 0, 0, 0, ss__smp_consts_owen2_avx2, ss__smp_group_sobol_avx2,
            ss__smp_bn_sobol_avx2, ss__smp_ff_sobol)
#endif /* STRATSAMP_NO_SAMPLER */

#endif
#ifndef STRATSAMP_NO_PROGRESSIVE
/* >>progressive -------------------------------------------------------------------------------
   progressive family: implementation

   Three progressive sequences (and PMJ02BN, a variation of PMJ02, at the end) from
     Per Christensen, Andrew Kensler, Charlie Kilpatrick, "Progressive Multi-Jittered Sample
     Sequences", Computer Graphics Forum 37(4) (Proc. Eurographics Symposium on Rendering
     2018), pp. 21-33, doi:10.1111/cgf.13472.
   PMJ02 is generated by the O(n) method of
     Andrew Helmer, Per Christensen, Andrew Kensler, "Stochastic Generation of (t, s) Sample
     Sequences", Eurographics Symposium on Rendering 2021 (DL-only track),
     doi:10.2312/sr.20211287.
   All three are sequences: the first n points of a run of any length are the same n points,
   for every n and every seed. Every decision is an integer operation on 32-bit fixed point and
   an ss__rand draw, so the bits are the same on every platform; float output keeps the top 24
   bits, so every stratum property below holds for the float output as long as the strata are
   at least 2^-24 wide (the u32 and double outputs are exact at every resolution).

   PJ (progressive jittered). Point 0 is uniform. Point i >= 1 is written i = b*4^k + s with
   b in {1,2,3} and s < 4^k; its parent is point s. The child keeps the parent's cell of the
   2^k x 2^k grid (its top k bits per axis) and takes another of the cell's four subquadrants
   (bit 31-k): b = 1 the diagonally opposite one, b = 2 one of the two others, chosen by a
   random bit c, b = 3 the last free one; the bits below are uniform. So every prefix of 4^k
   points has exactly one point in each cell of the 2^k x 2^k grid, and every prefix of
   2 * 4^k points one point in each cell of the 2^(k+1) x 2^k and 2^k x 2^(k+1) grids.
   Exactly (the GPU generator of stratsamp_gl.h computes the same bits):
     kx = ss__key(S,0), ky = ss__key(S,1), kc = ss__key(S,2) (dims 0, 1: x and y jitter,
     dim 2: the choice bit c = ss__rand(kc, 4^k + s) >> 31, shared by b = 2 and b = 3);
     point 0: (ss__rand(kx,0), ss__rand(ky,0));
     (hx, hy) = bit 31-k of the parent's (x, y); the child's subquadrant (hx', hy') is
       b = 1: (1-hx, 1-hy);
       b = 2: c ? (1-hx, hy) : (hx, 1-hy);
       b = 3: c ? (hx, 1-hy) : (1-hx, hy);
     child x = (parent x & top k bits) | hx' << (31-k) | ss__rand(kx, i) >> (k+1), y likewise.
   Cost: batch O(n) (one level from the previous one, in blocks), 7/3 draws a point, no
   memory; random access: ss_pj_at in O(log i) (walks the parent chain i -> s -> ... -> 0 and
   back down, at most 16 steps), for every i < 2^32.

   PMJ (progressive multi-jittered). PJ's subquadrant rule, with one choice bit per level:
   c_k = ss__rand(kc, k) >> 31, so all points 2*4^k + s of level k flip the half of the same
   axis (x for c_k = 1), and all points 3*4^k + s the other's. This balances the prefixes
   between powers of two, the part the paper leaves to optional balanced choices (pmj-cpp's
   "ox-plowing"): every prefix of 3*4^k points (k >= 1) has exactly 3*2^(k-1) points in each
   column and each row of width 2^-(k+1), where independent bits give binomial counts, so
   the error of the prefixes between 2*4^k and 4^(k+1) is lower than with independent bits,
   and that at the powers of two the same. Each new coordinate is also
   placed in a free 1D stratum: the points 4^k .. 2*4^k - 1 at resolution 2*4^k, the points
   2*4^k .. 4^(k+1) - 1 at resolution 4^(k+1), so every prefix of 2^j points has one point in
   each 1/2^j column and each 1/2^j row (and PJ's 2D strata). An aligned block of 2^j points
   past the first keeps PJ's strata but not always the columns and rows (so the padding's
   order for PMJ, PRE in SS_KIND_LIST, maps every prefix onto itself instead). The new
   point's column of width 2^-(k+1) (cell and subquadrant) holds as many free strata as
   points still to come into it in this half level, so the strata are drawn, per column,
   uniformly among those still free (no rejection): a list of the free strata of every column is built once per half level
   from an occupancy bitmap, a draw picks an entry and the last entry takes its place. Dims:
   0, 1 = x, y jitter inside the stratum, 2 = the choice bits (draw k for level k), 3, 4 = the
   choice of the x, y stratum (draw i of point i). The x coordinates of a half level are
   placed first, then the y coordinates, so the scratch serves one axis at a time:
   1.125 R + 8 sqrt(2R) + 20 bytes at most, R = n rounded up to a power of two (below
   2.25 n + 16 sqrt(n) + 20), from STRATSAMP_MALLOC or the caller (ss_pmj_u32_scratch).
   Cost: O(n) time, 4 draws a point plus two list updates; batch only (no random access).

   PMJ02 (progressive multi-jittered (0,2)). Every prefix of 2^m points is a (0,m,2)-net in
   base 2: exactly one point in every elementary interval [a/2^p, (a+1)/2^p) x [b/2^q,
   (b+1)/2^q), p + q = m (so also PMJ's rows and columns and PJ's grids). The points are those
   of an Owen-scrambled (0,2)-sequence whose generator matrices are the unsigned Stirling
   numbers of the first kind mod 2, C_x[r][c] = [c r] mod 2 and C_y[r][c] = [c+1 r+1] mod 2
   (output digit r, index digit c), the choice of the stochastic-generation paper for PMJ02:
   point 2^k + i is point i ^ t_d[k]'s 1D stratum at resolution 2^(k+1) with its lowest bit
   flipped, jittered uniformly inside it (top k+1 bits kept, the rest random), where t_d[k] is
   column k of C_d^-1 without its diagonal bit: the index whose point shares the first k
   digits of point 2^k + i and differs in digit k+1, so the scramble of each prefix stays
   consistent and the set is an Owen scramble of the digital net. The tables below were
   written by a small program that builds the two 32 x 32 matrices by the Stirling recurrence
   [n k] = [n-1 k-1] + (n-1)[n-1 k] mod 2, inverts them over GF(2) by back-substitution and
   prints each column without its diagonal; tests/test_progressive.c does the same and compares,
   checks that the matrix pair generates a (0,2)-sequence (every a + b = m <= 32 row choice has
   full rank), and checks the nets exhaustively. The matrices also give PJ's subquadrant rule
   with c = 0 (point 4^k + s diagonally opposite to point s in s's 2^k cell, point 2*4^k + s
   in s's cell with y's half flipped, point 3*4^k + s in the last one), checked from the
   matrices for every k < 16 by the test. As any (0,2)-sequence, every aligned block of 2^m
   indices (not only the prefixes) is a (0,m,2)-net too. Dims: 0, 1 = x, y jitter (draw i of
   point i). Cost: batch O(n), 2 draws a point, no memory; random access: ss_pmj02_at in
   O(log i), for every i < 2^32 (Helmer et al. 2021, section 5.3: per axis, walk
   i -> (i - 2^k) ^ t_d[k] -> ... -> 0, at most 32 steps, and back).
   PMJ02BN (ss_pmj02bn_u32, SS_PMJ02BN): PMJ02 with blue noise, generated rather than read
   from tables (pbrt-v4 ships 5 sets of 65536). The published method (Christensen, Kensler,
   Kilpatrick 2018: best candidate, Mitchell 1991, among the positions the (0,2) structure
   leaves each new point) is weak for the large prefixes, and this is the method's limit:
   given the first 2^(m-1) points, the cells of side 2^-m of the next 2^(m-1) are fixed, so a
   candidate moves its point only inside a square of side 2^-(k+1), while the closest pairs of
   2^m points come from bits of older points, chosen when the prefix was about the square root
   of 2^m (measured with 16 candidates: least rho over 8 seeds 0.05 at 4096 points, PMJ02
   0.07; low-frequency power 0.91 of PMJ02's). Those bits are the flips of an Owen scramble:
   every flip tree keeps every prefix of 2^m points (and every aligned block) a (0,m,2)-net,
   and one tree for the whole sequence keeps it prefix-consistent. So here the tree is chosen,
   as Ahmed and Wonka choose the flips of a single net (A. G. M. Ahmed, P. Wonka, "Optimizing
   dyadic nets", ACM TOG 40(4), 2021), but for the prefixes of the sequence: PMJ02's digital
   form (ss__pmj02_digital, the same (0,2)-sequence), the tree's nodes on the top
   SS__PMJ02BN_D = 11 digits of each axis start from the seed's draws and are kept or flipped,
   coarse to fine, one sweep, when the flip lowers the energy of the node's points (the
   compact kernel of ss__pmj02bn_e, on the torus, radius sqrt(3) spacings) in the prefixes
   4^k <= 4096 where it moves them by 1 to 1/32 of their spacing; then, in two sweeps, every
   pair of points of a prefix 4^k closer than that prefix's radius (rho = 0.5, 0.45, 0.33 for
   4, 16, 64 points, 0.25 from 256 on: ss__pmj02bn_repair) takes the flip, among the nodes of
   depth k - 2 .. k + 4 on the two points' paths, that most raises the least distance of the
   points it moves in every prefix, each prefix's relative to its radius. The digits below
   the tree take ss__owen's scramble. Points within a 2^k x 2^k prefix grid hold one point a
   cell, so each energy is 8 neighbours (AVX2: one gather).
   The tree needs the first 4096 points whatever n, the price of prefix consistency: a flip of
   an early point's path moves later points too. Its least rho over the prefixes and its
   low-frequency power against PMJ02's are measured by make bench (section 11); convergence
   stays PMJ02's. Cost: a fixed optimisation of the 4096-point prefix (AVX2, or the portable
   loops with the same bits), then O(1) a point. Prefix-consistent O(n) variants that decide
   each node when its first point appears, looking a few prefixes ahead, cannot get there:
   the early points' flips must see the 4096-point prefix. Scratch:
   102395 bytes for any n (u of the first 4096 points, their positions, the grids, the tree).
   Streams: dims 0x20, 0x21 (draw j: the starting flip of node j of x, y: node 2^(d-1) + v
   for digit d under the digits v above it), 0x22, 0x23 (the seeds of the scramble below).
   In ss_sampler, where each pixel and slot is a pattern of its own seed, the fixed
   optimisation would be paid for every pattern (make demo's image takes some 28 a pixel), so
   pmj02bn's patterns are the best-candidate ones (ss__bestcand_run, O(n): the streams 0x20 + j for
   candidate j, 0x30, 0x31 for the bits below).
   M. Pharr, "Efficient generation of points that satisfy two-dimensional elementary
   intervals", Journal of Computer Graphics Techniques 8(1), 2019.
   ------------------------------------------------------------------------------------------- */

/* (PMJ, PMJ02BN) A batch that runs in `bytes` of scratch from STRATSAMP_MALLOC (0: none exists
   here), and in the caller's scratch of `have` bytes (the checks of ss__args_scratch first) */
static int ss__gen_scratch(size_t bytes, void (*run)(uint32_t, uint32_t, void *, void *),
                           uint32_t seed, uint32_t n, void *xy)
{
    void *scratch = bytes ? ss__alloc(bytes) : NULL;
    if (!scratch) return SS_ERR_NOMEM;
    run(seed, n, xy, scratch);
    ss__free(scratch);
    return (int)n;
}

static int ss__run_scratch(void (*run)(uint32_t, uint32_t, void *, void *), uint32_t seed,
                           uint32_t n, void *xy, void *scratch, size_t have, size_t need)
{
    int r = ss__args_scratch(xy, n, scratch, have, need);
    if (r < 0) return r;
    run(seed, n, xy, scratch);
    return (int)n;
}

/* ---- PJ ---------------------------------------------------------------------------------- */

/* Point i of PJ in O(log i): the parent chain i -> i mod 4^k -> ... -> 0, then down again. */
SS__INLINE void ss__pj_point(uint32_t kx, uint32_t ky, uint32_t kc, uint32_t i, uint32_t out[2])
{
    uint32_t chain[16], x, y;
    int d = 0;
    while (i) {
        uint32_t k = ss__log2_floor(i) >> 1;
        chain[d++] = i;
        i &= ((uint32_t)1 << (2u * k)) - 1u;
    }
    x = ss__rand(kx, 0);
    y = ss__rand(ky, 0);
    while (d-- > 0) {
        uint32_t j = chain[d], k = ss__log2_floor(j) >> 1, pw = (uint32_t)1 << (2u * k);
        uint32_t b = j >> (2u * k), s = j & (pw - 1u), sh = 31u - k;
        uint32_t bit = (uint32_t)1 << sh, top = ~(uint32_t)0 << sh, fx = bit, fy = bit;
        if (b != 1u) {
            uint32_t c = ss__rand(kc, pw + s) >> 31;
            if ((b == 2u) == (c != 0u)) fy = 0; /* b = 2, c = 1 or b = 3, c = 0: flip x */
            else fx = 0;                        /* b = 2, c = 0 or b = 3, c = 1: flip y */
        }
        x = ((x ^ fx) & top) | (ss__rand(kx, j) >> (k + 1u));
        y = ((y ^ fy) & top) | (ss__rand(ky, j) >> (k + 1u));
    }
    out[0] = x;
    out[1] = y;
}

SSDEF int ss_pj_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    ss__pj_point(ss__key(seed, 0), ss__key(seed, 1), ss__key(seed, 2), i, out);
    return SS_OK;
}

static int ss__at_pj(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    return ss_pj_at(seed, i, out);
}

/* Level by level from the stored words, in blocks of SS__PJ_BLOCK parents: the parents are copied
   to a local array and every block loop runs over local arrays only and a fixed count, which
   compilers vectorise (a partial block computes a few words that are not copied out). Point
   3N+s takes the subquadrant diagonally opposite to point 2N+s's: the b = 3 rule. */
#define SS__PJ_BLOCK SS__BLOCK(128u)

/* A cache hint only (no effect on any bit); compilers without the builtin skip it. */
#if defined(__GNUC__) || defined(__clang__)
#define SS__PJ_PREFETCH(p) __builtin_prefetch(p)
#else
#define SS__PJ_PREFETCH(p) ((void)(p))
#endif

/* Copies between the output buffer and local arrays: word loops (which compile to vector
   moves) rather than memcpy, which some compilers turn into a slow string instruction. */
SS__INLINE void ss__pj_get(const void *xy, size_t w0, uint32_t *d)
{
    uint32_t j;
    for (j = 0; j < 2u * SS__PJ_BLOCK; ++j) d[j] = ss__ld(xy, w0 + j);
}

SS__INLINE void ss__pj_put(void *xy, size_t w0, const uint32_t *o, uint32_t m)
{
    uint32_t j;
    if (m == SS__PJ_BLOCK)
        for (j = 0; j < 2u * SS__PJ_BLOCK; ++j) ss__st(xy, w0 + j, o[j]);
    else
        for (j = 0; j < 2u * m; ++j) ss__st(xy, w0 + j, o[j]);
}

/* Words w0 .. w0 + cnt - 1 of the buffer to ss_generate's floats, in place. */
SS__INLINE void ss__pj_tail_to_float(void *xy, size_t w0, size_t cnt)
{
    unsigned char *buf = (unsigned char *)xy;
    size_t j;
    for (j = 0; j < cnt; ++j) {
        float f = ss__to_float(ss__ld(xy, w0 + j));
        SS__COPY(buf + 4u * (w0 + j), &f, sizeof f);
    }
}

/* r[j] = ss__rand(key, i0 + j) for j < SS__PJ_BLOCK (ss__draws' loop at one fixed count: the
   whole block, which its loops then read; compilers vectorise it into one unrolled body) */
SS__INLINE void ss__pj_draws(uint32_t key, uint32_t i0, uint32_t *r)
{
    uint32_t j;
    for (j = 0; j < SS__PJ_BLOCK; ++j) r[j] = ss__rand(key, i0 + j);
}

/* o[2j], o[2j+1] = ((p[2j] ^ fx[j]) & top) | rx[j] >> js, ((p[2j+1] ^ fx[j] ^ fy) & top) |
   ry[j] >> js */
SS__INLINE void ss__pj_child(const uint32_t *p, const uint32_t *rx, const uint32_t *ry,
                             const uint32_t *fx, uint32_t fy, uint32_t top, uint32_t js,
                             uint32_t *o)
{
    uint32_t j;
    for (j = 0; j < SS__PJ_BLOCK; ++j) {
        o[2u * j] = ((p[2u * j] ^ fx[j]) & top) | (rx[j] >> js);
        o[2u * j + 1u] = ((p[2u * j + 1u] ^ fx[j] ^ fy) & top) | (ry[j] >> js);
    }
}

/* asf: ss_generate's floats instead of the words. The last level (n <= 4 pw) writes its
   children as floats and its parents as floats once it has read them; the parents it does
   not read (n < 2 pw) are converted after it, and so is point 0 when it is alone. */
SS__STEP void ss__pj_run(uint32_t seed, uint32_t n, void *xy, unsigned asf)
{
    uint32_t kx = ss__key(seed, 0), ky = ss__key(seed, 1), kc = ss__key(seed, 2);
    uint32_t k, par[2u * SS__PJ_BLOCK], o[2u * SS__PJ_BLOCK], rx[SS__PJ_BLOCK], ry[SS__PJ_BLOCK],
        fx[SS__PJ_BLOCK];
    unsigned char *buf = (unsigned char *)xy;
    ss__st(xy, 0, ss__rand(kx, 0));
    ss__st(xy, 1, ss__rand(ky, 0));
    if (asf && n == 1u) ss__pj_tail_to_float(xy, 0, 2u);
    for (k = 0; k < 16u; ++k) {
        uint32_t pw = (uint32_t)1 << (2u * k), sh = 31u - k, bit = (uint32_t)1 << sh;
        uint32_t top = ~(uint32_t)0 << sh, js = k + 1u, s0, smax, j;
        unsigned fl;
        if (pw >= n) break;
        smax = (n - pw < pw) ? n - pw : pw;
        fl = asf && n - pw <= 3u * pw; /* the last level: n <= 4 pw (3 pw fits 32 bits) */
        for (s0 = 0; s0 < smax; s0 += SS__PJ_BLOCK) {
            uint32_t m = (smax - s0 < SS__PJ_BLOCK) ? smax - s0 : SS__PJ_BLOCK, m2 = 0, m3 = 0;
            if (n > 2u * pw && n - 2u * pw > s0) m2 = n - 2u * pw - s0;
            if (m2 > m) m2 = m;
            if (n > 3u * pw && n - 3u * pw > s0) m3 = n - 3u * pw - s0;
            if (m3 > m) m3 = m;
            if (m < SS__PJ_BLOCK) {
                STRATSAMP_MEMSET(par, 0, sizeof par);
                STRATSAMP_MEMCPY(par, buf + 8u * (size_t)s0, 8u * (size_t)m);
            } else {
                ss__pj_get(xy, 2u * (size_t)s0, par);
            }
            if (fl) { /* the parents are final: back as floats */
                for (j = 0; j < 2u * SS__PJ_BLOCK; ++j) o[j] = par[j];
                ss__words_to_float(o, 2u * SS__PJ_BLOCK);
                ss__pj_put(xy, 2u * (size_t)s0, o, m);
            }
            /* b = 1: point N+s, diagonally opposite to s */
            for (j = 0; j < SS__PJ_BLOCK; ++j) fx[j] = bit;
            ss__pj_draws(kx, pw + s0, rx);
            ss__pj_draws(ky, pw + s0, ry);
            ss__pj_child(par, rx, ry, fx, 0u, top, js, o);
            if (fl) ss__words_to_float(o, 2u * SS__PJ_BLOCK);
            ss__pj_put(xy, 2u * ((size_t)pw + s0), o, m);
            if (!m2) continue;
            /* b = 2: point 2N+s flips x (c = 1) or y (c = 0); fx holds the flip of x */
            ss__pj_draws(kc, pw + s0, fx);
            for (j = 0; j < SS__PJ_BLOCK; ++j) fx[j] = (0u - (fx[j] >> 31)) & bit;
            ss__pj_draws(kx, 2u * pw + s0, rx);
            ss__pj_draws(ky, 2u * pw + s0, ry);
            ss__pj_child(par, rx, ry, fx, bit, top, js, o);
            if (fl) ss__words_to_float(o, 2u * SS__PJ_BLOCK);
            ss__pj_put(xy, 2u * ((size_t)2u * pw + s0), o, m2);
            if (!m3) continue;
            /* b = 3: point 3N+s, the last free subquadrant (opposite to point 2N+s's) */
            for (j = 0; j < SS__PJ_BLOCK; ++j) fx[j] ^= bit;
            ss__pj_draws(kx, 3u * pw + s0, rx);
            ss__pj_draws(ky, 3u * pw + s0, ry);
            ss__pj_child(par, rx, ry, fx, bit, top, js, o);
            if (fl) ss__words_to_float(o, 2u * SS__PJ_BLOCK);
            ss__pj_put(xy, 2u * ((size_t)3u * pw + s0), o, m3);
        }
        if (fl) ss__pj_tail_to_float(xy, 2u * (size_t)smax, 2u * (size_t)(pw - smax));
    }
}

SS__TWICE(ss__pj_fill, ss__pj_run, (uint32_t seed, uint32_t n, void *xy, unsigned asf),
          (seed, n, xy, asf))

static int ss__gen_pj(uint32_t seed, uint32_t n, void *xy)
{
    ss__pj_fill(seed, n, xy, 0u);
    return (int)n;
}

static int ss__genf_pj(uint32_t seed, uint32_t n, void *xy)
{
    ss__pj_fill(seed, n, xy, 1u);
    return (int)n;
}

SS__PUBLIC_U32(pj) /* ss_pj_u32 */

/* ---- PMJ --------------------------------------------------------------------------------- */

/* The scratch of one axis for resolution R = 2^r: the occupancy bitmap (R bits), the first
   free-list entry and the number of free strata left of each of the C columns, and the free
   lists (R/2 entries of 16 bits: strata per column <= 2^15). */
SS__INLINE uint32_t ss__pmj_res_log2(uint32_t n)
{
    /* the largest resolution any half level of an n-point run uses: 2^ceil(log2 n) */
    uint32_t r = ss__log2_floor(n);
    return (((uint32_t)1 << r) < n) ? r + 1u : r;
}

SSDEF size_t ss_pmj_scratch_size(uint32_t n)
{
    uint32_t r, cols;
    uint64_t rn, bytes;
    if (n == 0 || n > SS__MAX_N) return 0;
    if (n == 1) return 1; /* nothing is needed; 1 so that a size is never 0 */
    r = ss__pmj_res_log2(n);
    rn = (uint64_t)1 << r;
    cols = (uint32_t)1 << ((r + 1u) / 2u); /* 2^(k+1) columns for r = 2k+1 or 2k+2 */
    bytes = 16u + 4u * ((rn + 31u) / 32u) + 8u * (uint64_t)cols + 2u * (rn / 2u);
    return (uint64_t)(size_t)bytes == bytes ? (size_t)bytes : 0; /* 0: beyond size_t */
}

/* One axis of one half level: places coordinate a (0 = x, 1 = y) of points lo .. hi-1 (hi <= n)
   of level k, whose strata have resolution 2^r, given that points 0 .. lo-1 are complete. */
SS__STEP void ss__pmj_axis(uint32_t kj, uint32_t kc, uint32_t ks, uint32_t k, uint32_t r, uint32_t lo,
                           uint32_t hi, uint32_t a, void *xy, uint32_t *bm, uint32_t *start, uint32_t *cnt,
                           uint16_t *list)
{
    uint32_t pw = (uint32_t)1 << (2u * k), sh = 31u - k, bit = (uint32_t)1 << sh;
    uint32_t top = ~(uint32_t)0 << sh, ncol = (uint32_t)2 << k, lgL = r - k - 1u;
    uint32_t per = (uint32_t)1 << lgL, rsh = 32u - r;
    uint32_t p, c, pos, i0, cx, f2, rs[SS__PJ_BLOCK], rj[SS__PJ_BLOCK];
    if (r <= 6u) { /* up to 64 strata: the bitmap in a register (no chain through memory) */
        uint64_t w = 0;
        for (p = 0; p < lo; ++p) w |= (uint64_t)1 << (ss__ld(xy, 2u * (size_t)p + a) >> rsh);
        bm[0] = (uint32_t)w;
        if (r == 6u) bm[1] = (uint32_t)(w >> 32);
    } else {
        STRATSAMP_MEMSET(bm, 0, 4u * ((((size_t)1 << r) + 31u) / 32u));
        for (p = 0; p < lo; ++p) {
            uint32_t st = ss__ld(xy, 2u * (size_t)p + a) >> rsh;
            bm[st >> 5] |= (uint32_t)1 << (st & 31u);
        }
    }
    pos = 0;
    for (c = 0; c < ncol; ++c) {
        uint32_t st0 = c << lgL, l;
        start[c] = pos;
        /* the free strata of the column, a bitmap word (or the column's bits of one) at a time */
        for (l = 0; l < per; l += 32u) {
            uint32_t w = ~bm[(st0 + l) >> 5];
            if (per < 32u) w = (w >> (st0 & 31u)) & (((uint32_t)1 << per) - 1u);
            while (w) {
                list[pos++] = (uint16_t)(l + ss__ctz32(w));
                w &= w - 1u;
            }
        }
        cnt[c] = pos - start[c];
    }
    /* the level's choice: x flipped (c = 1) or y flipped (c = 0) for all its b = 2 points,
       the other axis for its b = 3 points */
    cx = (ss__rand(kc, k) >> 31) ? bit : 0u;
    f2 = a ? cx ^ bit : cx;
    /* the draws of a block first (vectorised loops over local arrays), then the choices */
    for (i0 = lo; i0 < hi; i0 += SS__PJ_BLOCK) {
        uint32_t mb = (hi - i0 < SS__PJ_BLOCK) ? hi - i0 : SS__PJ_BLOCK, j;
        ss__draws(ks, i0, 1u, rs, mb); /* (the small levels: mb draws, not a block's) */
        ss__draws(kj, i0, 1u, rj, mb);
        for (j = 0; j < mb; ++j) {
            uint32_t i = i0 + j, b = i >> (2u * k), s = i & (pw - 1u), v, m, e, col;
            uint32_t pv = ss__ld(xy, 2u * (size_t)s + a);
            v = pv ^ (b == 1u ? bit : b == 2u ? f2 : f2 ^ bit);
            col = (v & top) >> sh;
            m = cnt[col];
            STRATSAMP_ASSERT(m > 0u);
            e = start[col] + ss__scale(rs[j], m);
            v = (v & top) | ((uint32_t)list[e] << rsh) | (rj[j] >> r);
            list[e] = list[start[col] + m - 1u];
            cnt[col] = m - 1u;
            ss__st(xy, 2u * (size_t)i + a, v);
        }
    }
}

/* The half levels h = 0, 1, ...: points 2^h .. min(n, 2^(h+1)) - 1 at resolution 2^(h+1), x
   then y, in one body compiled portable and for AVX2 (the draws' loops) */
SS__STEP void ss__pmj_body(uint32_t seed, uint32_t n, void *xy, void *scratch)
{
    uint32_t h, r, rn, cols, kj[2], ks[2], kc = ss__key(seed, 2);
    uint32_t *bm, *start, *cnt;
    uint16_t *list;
    unsigned char *base = (unsigned char *)scratch;
    kj[0] = ss__key(seed, 0);
    kj[1] = ss__key(seed, 1);
    ks[0] = ss__key(seed, 3);
    ks[1] = ss__key(seed, 4);
    ss__st(xy, 0, ss__rand(kj[0], 0));
    ss__st(xy, 1, ss__rand(kj[1], 0));
    if (n == 1) return;
    /* 4-byte alignment for the arrays inside a caller's buffer of any alignment */
    base += (4u - (unsigned)((uintptr_t)base & 3u)) & 3u;
    r = ss__pmj_res_log2(n);
    rn = (uint32_t)1 << r;
    cols = (uint32_t)1 << ((r + 1u) / 2u);
    bm = (uint32_t *)(void *)base;
    start = bm + (rn + 31u) / 32u;
    cnt = start + cols;
    list = (uint16_t *)(void *)(cnt + cols);
    for (h = 0; h < 31u; ++h) {
        uint32_t lo = (uint32_t)1 << h, hi, a;
        if (lo >= n) break;
        hi = (n - lo < lo) ? n : 2u * lo;
        for (a = 0; a < 2u; ++a) ss__pmj_axis(kj[a], kc, ks[a], h / 2u, h + 1u, lo, hi, a, xy, bm, start, cnt, list);
    }
}

SS__TWICE(ss__pmj_run, ss__pmj_body, (uint32_t seed, uint32_t n, void *xy, void *scratch), (seed, n, xy, scratch))

static int ss__gen_pmj(uint32_t seed, uint32_t n, void *xy)
{
    return ss__gen_scratch(ss_pmj_scratch_size(n), ss__pmj_run, seed, n, xy);
}

SS__PUBLIC_U32(pmj) /* ss_pmj_u32 */

SSDEF int ss_pmj_u32_scratch(uint32_t seed, uint32_t n, uint32_t *xy, void *scratch,
                             size_t scratch_bytes)
{
    return ss__run_scratch(ss__pmj_run, seed, n, xy, scratch, scratch_bytes, ss_pmj_scratch_size(n));
}

/* ---- PMJ02 ------------------------------------------------------------------------------- */

/* t_d[k]: see the section comment (generated from the Stirling matrices; checked by the test). */
static const SS__ROM uint32_t ss__pmj02_xor[2][32] = {
    {0x0u, 0x0u, 0x2u, 0x6u, 0x6u, 0xeu, 0x36u, 0x4eu, 0x16u, 0x2eu, 0x276u, 0x6ceu, 0x716u,
     0xc2eu, 0x3076u, 0x40ceu, 0x116u, 0x22eu, 0x20676u, 0x60eceu, 0x61716u, 0xe2c2eu,
     0x367076u, 0x4ec0ceu, 0x170116u, 0x2c022eu, 0x2700676u, 0x6c00eceu, 0x7001716u,
     0xc002c2eu, 0x30007076u, 0x4000c0ceu},
    {0x0u, 0x1u, 0x3u, 0x3u, 0x7u, 0x1bu, 0x27u, 0xbu, 0x17u, 0x13bu, 0x367u, 0x38bu, 0x617u,
     0x183bu, 0x2067u, 0x8bu, 0x117u, 0x1033bu, 0x30767u, 0x30b8bu, 0x71617u, 0x1b383bu,
     0x276067u, 0xb808bu, 0x160117u, 0x138033bu, 0x3600767u, 0x3800b8bu, 0x6001617u,
     0x1800383bu, 0x20006067u, 0x808bu}};

/* Coordinate a of point i: the chain i -> (i - 2^k) ^ t_a[k] -> ... -> 0, then back. */
SS__INLINE uint32_t ss__pmj02_coord(uint32_t key, uint32_t a, uint32_t i)
{
    uint32_t chain[32], v;
    int d = 0;
    while (i) {
        uint32_t k = ss__log2_floor(i);
        chain[d++] = i;
        i = (i - ((uint32_t)1 << k)) ^ ss__pmj02_xor[a][k];
    }
    v = ss__rand(key, 0);
    while (d-- > 0) {
        uint32_t j = chain[d], k = ss__log2_floor(j), sh = 31u - k;
        v = ((v ^ ((uint32_t)1 << sh)) & (~(uint32_t)0 << sh));
        if (k < 31u) v |= ss__rand(key, j) >> (k + 1u);
    }
    return v;
}

SSDEF int ss_pmj02_at(uint32_t seed, uint32_t i, uint32_t out[2])
{
    if (!out) return SS_ERR_NULL;
    out[0] = ss__pmj02_coord(ss__key(seed, 0), 0, i);
    out[1] = ss__pmj02_coord(ss__key(seed, 1), 1, i);
    return SS_OK;
}

static int ss__at_pmj02(uint32_t seed, uint32_t n, uint32_t i, uint32_t out[2])
{
    (void)n;
    return ss_pmj02_at(seed, i, out);
}

/* Level by level. From level 2^k >= SS__PJ_BLOCK on, in blocks: block [i0, i0 + B) reads the
   aligned block that contains i0 ^ t (t's low bits permute inside it), gathered into local
   arrays, so that the draws and the bit operations run vectorised over local arrays. */
static int ss__gen_pmj02(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t kx = ss__key(seed, 0), ky = ss__key(seed, 1), k;
    uint32_t px[2u * SS__PJ_BLOCK], py[2u * SS__PJ_BLOCK], rx[SS__PJ_BLOCK], ry[SS__PJ_BLOCK],
        o[2u * SS__PJ_BLOCK];
    ss__st(xy, 0, ss__rand(kx, 0));
    ss__st(xy, 1, ss__rand(ky, 0));
    for (k = 0; k < 31u && ((uint32_t)1 << k) < n; ++k) {
        uint32_t pw = (uint32_t)1 << k, sh = 31u - k, bit = (uint32_t)1 << sh;
        uint32_t top = ~(uint32_t)0 << sh, js = k + 1u;
        uint32_t tx = ss__pmj02_xor[0][k], ty = ss__pmj02_xor[1][k], i, j;
        uint32_t end = (n - pw < pw) ? n - pw : pw;
        if (pw < SS__PJ_BLOCK) {
            for (i = 0; i < end; ++i) {
                uint32_t q = pw + i;
                uint32_t x = ss__ld(xy, 2u * (size_t)(i ^ tx));
                uint32_t y = ss__ld(xy, 2u * (size_t)(i ^ ty) + 1u);
                ss__st(xy, 2u * (size_t)q, ((x ^ bit) & top) | (ss__rand(kx, q) >> js));
                ss__st(xy, 2u * (size_t)q + 1u, ((y ^ bit) & top) | (ss__rand(ky, q) >> js));
            }
            continue;
        }
        for (i = 0; i < end; i += SS__PJ_BLOCK) {
            uint32_t m = (end - i < SS__PJ_BLOCK) ? end - i : SS__PJ_BLOCK;
            uint32_t bx = (i ^ tx) & ~(SS__PJ_BLOCK - 1u), lx = tx & (SS__PJ_BLOCK - 1u);
            uint32_t by = (i ^ ty) & ~(SS__PJ_BLOCK - 1u), ly = ty & (SS__PJ_BLOCK - 1u);
            if (i + 2u * SS__PJ_BLOCK < end) {
                /* the source blocks two blocks ahead: they are far behind in memory */
                uint32_t fx = ((i + 2u * SS__PJ_BLOCK) ^ tx) & ~(SS__PJ_BLOCK - 1u);
                uint32_t fy = ((i + 2u * SS__PJ_BLOCK) ^ ty) & ~(SS__PJ_BLOCK - 1u), c;
                for (c = 0; c < 8u * SS__PJ_BLOCK; c += 64u) {
                    SS__PJ_PREFETCH((const unsigned char *)xy + 8u * (size_t)fx + c);
                    SS__PJ_PREFETCH((const unsigned char *)xy + 8u * (size_t)fy + c);
                }
            }
            ss__pj_get(xy, 2u * (size_t)bx, px);
            ss__pj_get(xy, 2u * (size_t)by, py);
            ss__pj_draws(kx, pw + i, rx);
            ss__pj_draws(ky, pw + i, ry);
            for (j = 0; j < SS__PJ_BLOCK; ++j) {
                o[2u * j] = ((px[2u * (j ^ lx)] ^ bit) & top) | (rx[j] >> js);
                o[2u * j + 1u] = ((py[2u * (j ^ ly) + 1u] ^ bit) & top) | (ry[j] >> js);
            }
            ss__pj_put(xy, 2u * ((size_t)pw + i), o, m);
        }
    }
    return (int)n;
}

SS__PUBLIC_U32(pmj02) /* ss_pmj02_u32 */

/* PMJ02's generator matrices in the digital form: column c of C_x is the polynomial
   t^ceil(c/2) (1 + t)^floor(c/2) over GF(2) (the unsigned Stirling numbers of the first kind
   mod 2, [c r] for r = 0..c, digit r in bit r), and column c of C_y is column c + 1 of C_x
   without its lowest bit: the matrices of the progressive section (there as xor tables of
   their inverses; the tests compare the two). The product with an index, with digit r of the
   result in bit r: the reversed coordinate, as ss__owen_rev takes it. */
/* The columns: col_0 = 1, col_{c+1} = (col_c << 1) ^ (c odd ? col_c : 0) for C_x, and
   (c even ? col_c : 0) for C_y (C_x's column c + 1 shifted down), so no bit leaves the word
   (test_progressive checks them against the matrices it builds). */
static const uint32_t ss__pmj02_col[2][32] = {
    {0x1u, 0x2u, 0x6u, 0xcu, 0x14u, 0x28u, 0x78u, 0xf0u, 0x110u, 0x220u, 0x660u, 0xcc0u,
     0x1540u, 0x2a80u, 0x7f80u, 0xff00u, 0x10100u, 0x20200u, 0x60600u, 0xc0c00u, 0x141400u,
     0x282800u, 0x787800u, 0xf0f000u, 0x1111000u, 0x2222000u, 0x6666000u, 0xcccc000u,
     0x15554000u, 0x2aaa8000u, 0x7fff8000u, 0xffff0000u},
    {0x1u, 0x3u, 0x6u, 0xau, 0x14u, 0x3cu, 0x78u, 0x88u, 0x110u, 0x330u, 0x660u, 0xaa0u,
     0x1540u, 0x3fc0u, 0x7f80u, 0x8080u, 0x10100u, 0x30300u, 0x60600u, 0xa0a00u, 0x141400u,
     0x3c3c00u, 0x787800u, 0x888800u, 0x1111000u, 0x3333000u, 0x6666000u, 0xaaaa000u,
     0x15554000u, 0x3fffc000u, 0x7fff8000u, 0x80008000u}};

SS__INLINE uint32_t ss__pmj02_digital(uint32_t g, uint32_t a)
{
    uint32_t acc = 0, c;
    for (c = 0; g != 0u; ++c, g >>= 1)
        if (g & 1u) acc ^= ss__pmj02_col[a][c];
    return acc;
}

/* ---- PMJ02BN ------------------------------------------------------------------------------ */

/* PMJ02BN proper: */

/* The sequence is PMJ02's digital form (ss__pmj02_digital) under a nested scramble whose flips
   down to depth SS__PMJ02BN_D are a tree chosen for blue noise over the first SS__PMJ02BN_M points;
   the digits below take ss__owen's scramble. Any flips keep every prefix of 2^m points a
   (0,m,2)-net, so the choice only moves points among the positions the nets allow, and as
   the tree does not depend on n the sequence is prefix-consistent. Streams: dims
   SS__PMJ02BN_DIM + a (draw j: the flip the tree starts with at node j of axis a, the node of
   the digits u_1 .. u_(d-1) being 2^(d-1) + their value) and SS__PMJ02BN_DIM + 2 + a (the seed of
   the scramble below the tree). */
#define SS__PMJ02BN_M 4096u   /* points whose prefixes 4^k (k = 1 .. 6) are optimised */
#define SS__PMJ02BN_K 6u      /* log4 of SS__PMJ02BN_M */
#define SS__PMJ02BN_D 11u     /* depth of the tree: digits 1 .. 11 of each axis */
#define SS__PMJ02BN_DIM 0x20u
#define SS__PMJ02BN_CELLS 5460u /* cells of the grids of the prefixes 4^1 .. 4^6 */
/* The least plain distance the repair wants in the prefix of 4^k points, as rho^2 n 2 / sqrt(3)
   in units of 2^-32 (floor(rho^2 2 / sqrt(3) 2^32)): rho = 0.5, 0.45, 0.33 for 4, 16, 64
   points, 0.25 from 256 on. The small prefixes ask for more, where PMJ02's own distances are
   largest, and the large ones can give it (a flip that helps a small prefix may bring a
   large one's pair to that one's radius, not below it). 4 points ask for less than their
   nets allow: a repair that wants much more pushes them to the square's edges, and the
   points would no longer be uniform over the seeds (test_core's unbiasedness). (A function,
   not a table: an AVR keeps tables in its RAM.) */
SS__INLINE uint64_t ss__pmj02bn_repair(uint32_t k)
{
    return k == 1u ? 1239850262u : k == 2u ? 1004278712u : k == 3u ? 540078774u : 309962565u;
}

/* The working memory: per axis u of the first 4096 points (lo), the packed position
   x | y << 16 of each (top 16 bits, pk), the grids of each prefix 4^k (one point a cell: the
   2^k x 2^k squares are elementary intervals) as packed positions (gp) and as point indices
   (gi), per axis the point of each value of the top 12
   digits (inv: a node's points are a run of it) and the tree (fl, nodes 1 .. 2^D - 1). */
typedef struct ss__pmj02bn {
    uint32_t *lo[2], *pk, *gp;
    uint16_t *gi, *inv[2];
    uint8_t *fl[2];
} ss__pmj02bn;

#define SS__PMJ02BN_BYTES (4u * (2u * SS__PMJ02BN_M + SS__PMJ02BN_M + SS__PMJ02BN_CELLS) + \
                        2u * (SS__PMJ02BN_CELLS + 2u * SS__PMJ02BN_M) + 2u * ((size_t)1 << SS__PMJ02BN_D))

SSDEF size_t ss_pmj02bn_scratch_size(uint32_t n)
{
    /* 0 also where size_t cannot count the bytes (16-bit targets: no PMJ02BN there) */
    if (n == 0 || n > SS__MAX_N || (size_t)-1 < (size_t)0xffffffu) return 0;
    return (size_t)SS__PMJ02BN_BYTES + 3u;
}

/* where the grid of prefix 4^k starts: (4^k - 4) / 3 */
SS__INLINE uint32_t ss__pmj02bn_goff(uint32_t k)
{
    return (((uint32_t)1 << (2u * k)) - 4u) / 3u;
}

/* the smallest k with p < 4^k (k >= 1): the first prefix that holds point p */
SS__INLINE uint32_t ss__pmj02bn_stage(uint32_t p)
{
    return p < 4u ? 1u : (ss__log2_floor(p) >> 1) + 1u;
}

/* the cell of packed position v in the grid of prefix 4^k */
SS__INLINE uint32_t ss__pmj02bn_cell(uint32_t v, uint32_t k)
{
    return ((v >> (32u - k)) << k) | ((v & 0xffffu) >> (16u - k));
}

/* The energy of the point at packed position v in prefix 4^k: over the 8 cells around its
   own (on the torus), sum of K(r) = (1 - r^2 / R^2)^4 (0 past R = sqrt(3) cells), in
   integers: r^2 in units of 2^-32, (R^2 - min(r^2, R^2)) >> (18 - 2k) < 49152, squared
   >> 17, squared again (at most 3.4e8 a neighbour, so 32 bits hold the sum). A compact
   stand-in for the Gaussian of sigma about half a cell that blue-noise optimisers use (the
   kernel of Ahmed and Wonka's dyadic-net optimisation, of Gaussian blue noise). */
static uint32_t ss__pmj02bn_e(const uint32_t *g, uint32_t v, uint32_t k)
{
    uint32_t m = ((uint32_t)1 << k) - 1u, cx = (v & 0xffffu) >> (16u - k), cy = v >> (32u - k);
    uint32_t r2 = (uint32_t)12 << (30u - 2u * k), sh = 18u - 2u * k, e = 0, j;
    for (j = 0; j < 9u; ++j) {
        uint32_t q, ax, ay, t;
        if (j == 4u) continue;
        q = g[(((cy + j / 3u - 1u) & m) << k) | ((cx + j % 3u - 1u) & m)];
        ax = (v - q) & 0xffffu;
        ay = ((v >> 16) - (q >> 16)) & 0xffffu;
        ax = ax < 0x10000u - ax ? ax : 0x10000u - ax;
        ay = ay < 0x10000u - ay ? ay : 0x10000u - ay;
        t = ax * ax + ay * ay;
        t = (r2 - (t < r2 ? t : r2)) >> sh;
        t = (t * t) >> 17;
        e += t * t;
    }
    return e;
}

#if SS__X86_AVX2
/* ss__pmj02bn_e with the 8 neighbours in the lanes of one register (the same sums) */
static SS__AVX2 uint32_t ss__pmj02bn_e_avx2(const uint32_t *g, uint32_t v, uint32_t k)
{
    const __m256i dx = _mm256_setr_epi32(-1, 0, 1, -1, 1, -1, 0, 1);
    const __m256i dy = _mm256_setr_epi32(-1, -1, -1, 0, 0, 1, 1, 1);
    const __m256i lo16 = _mm256_set1_epi32(0xffff), full = _mm256_set1_epi32(0x10000);
    __m256i m = _mm256_set1_epi32((int)(((uint32_t)1 << k) - 1u));
    __m128i kv = _mm_cvtsi32_si128((int)k);
    __m256i r2 = _mm256_set1_epi32((int)((uint32_t)12 << (30u - 2u * k)));
    __m128i shv = _mm_cvtsi32_si128((int)(18u - 2u * k)), s17 = _mm_cvtsi32_si128(17);
    __m256i cx = _mm256_set1_epi32((int)((v & 0xffffu) >> (16u - k)));
    __m256i cy = _mm256_set1_epi32((int)(v >> (32u - k)));
    __m256i idx = _mm256_or_si256(_mm256_sll_epi32(_mm256_and_si256(_mm256_add_epi32(cy, dy), m), kv),
                                  _mm256_and_si256(_mm256_add_epi32(cx, dx), m));
    __m256i q = _mm256_i32gather_epi32((const int *)(const void *)g, idx, 4);
    __m256i vv = _mm256_set1_epi32((int)v), ax, ay, t;
    __m128i h;
    ax = _mm256_and_si256(_mm256_sub_epi32(vv, q), lo16);
    ay = _mm256_and_si256(_mm256_sub_epi32(_mm256_srli_epi32(vv, 16), _mm256_srli_epi32(q, 16)), lo16);
    ax = _mm256_min_epu32(ax, _mm256_sub_epi32(full, ax));
    ay = _mm256_min_epu32(ay, _mm256_sub_epi32(full, ay));
    t = _mm256_add_epi32(_mm256_mullo_epi32(ax, ax), _mm256_mullo_epi32(ay, ay));
    t = _mm256_srl_epi32(_mm256_sub_epi32(r2, _mm256_min_epu32(t, r2)), shv);
    t = _mm256_srl_epi32(_mm256_mullo_epi32(t, t), s17);
    t = _mm256_mullo_epi32(t, t);
    h = _mm_add_epi32(_mm256_castsi256_si128(t), _mm256_extracti128_si256(t, 1));
    h = _mm_add_epi32(h, _mm_shuffle_epi32(h, 0x4e));
    h = _mm_add_epi32(h, _mm_shuffle_epi32(h, 0xb1));
    return (uint32_t)_mm_cvtsi128_si32(h);
}
#endif

/* The least plain squared distance of the point at packed position v to its 8 neighbours in
   prefix 4^k, times 4^k (so that prefixes compare: rho^2 2 / sqrt(3) in units of 2^-32), and
   the index of that neighbour in *q (when q is not NULL). */
static uint64_t ss__pmj02bn_near(const ss__pmj02bn *w, uint32_t v, uint32_t k, uint32_t *q)
{
    uint32_t m = ((uint32_t)1 << k) - 1u, cx = (v & 0xffffu) >> (16u - k), cy = v >> (32u - k);
    uint32_t o = ss__pmj02bn_goff(k), j, x = v & 0xffffu, y = v >> 16;
    uint64_t best = ~(uint64_t)0;
    for (j = 0; j < 9u; ++j) {
        uint32_t c, u, ax, ay;
        uint64_t t;
        if (j == 4u) continue;
        c = o + ((((cy + j / 3u - 1u) & m) << k) | ((cx + j % 3u - 1u) & m));
        u = w->gp[c];
        ax = x > (u & 0xffffu) ? x - (u & 0xffffu) : (u & 0xffffu) - x;
        ay = y > (u >> 16) ? y - (u >> 16) : (u >> 16) - y;
        t = ((uint64_t)ax * ax + (uint64_t)ay * ay) << (2u * k);
        if (t < best) {
            best = t;
            if (q) *q = w->gi[c];
        }
    }
    return best;
}

/* Flips node (d, pre) of axis a: digit d of that axis of every point whose digits above are
   pre (a run of inv), and writes their new positions into the grids of the prefixes that
   hold them (in those of 4^k, k >= d, they change cells: the node's points swap the halves
   of its interval, so the cells they leave are the cells they take). */
static void ss__pmj02bn_flip(ss__pmj02bn *w, uint32_t a, uint32_t d, uint32_t pre)
{
    uint32_t t0 = pre << (13u - d), t1 = (pre + 1u) << (13u - d), t;
    uint32_t bit = (uint32_t)1 << (16u * a + 16u - d);
    for (t = t0; t < t1; ++t) {
        uint32_t p = w->inv[a][t], v = w->pk[p] ^ bit, k = ss__pmj02bn_stage(p);
        w->pk[p] = v;
        for (; k <= SS__PMJ02BN_K; ++k) {
            uint32_t c = ss__pmj02bn_goff(k) + ss__pmj02bn_cell(v, k);
            w->gp[c] = v;
            w->gi[c] = (uint16_t)p;
        }
    }
    w->fl[a][((uint32_t)1 << (d - 1u)) | pre] ^= 1u;
}

/* The energy of node (d, pre)'s points in the prefixes 4^k, d - 5 <= k <= d: where a flip
   of digit d moves points by 1 to 1/32 of their spacing (coarser prefixes see it as jitter;
   in finer ones it swaps two blocks of points, which keep most of their inner distances). */
static uint64_t ss__pmj02bn_node_e(const ss__pmj02bn *w, uint32_t a, uint32_t d, uint32_t pre, int simd)
{
    uint32_t t0 = pre << (13u - d), t1 = (pre + 1u) << (13u - d), t, k;
    uint32_t klo = d > 5u ? d - 5u : 1u, khi = d < SS__PMJ02BN_K ? d : SS__PMJ02BN_K;
    uint64_t e = 0;
    (void)simd;
    for (t = t0; t < t1; ++t) {
        uint32_t p = w->inv[a][t], v = w->pk[p];
        k = ss__pmj02bn_stage(p);
        for (k = k > klo ? k : klo; k <= khi; ++k) {
#if SS__X86_AVX2
            if (simd) e += ss__pmj02bn_e_avx2(w->gp + ss__pmj02bn_goff(k), v, k); else
#endif
            e += ss__pmj02bn_e(w->gp + ss__pmj02bn_goff(k), v, k);
        }
    }
    return e;
}

/* The least distance between node (d, pre)'s points and their neighbours in every prefix that
   holds them, each relative to its prefix's repair radius: ss__pmj02bn_near's figure in prefix
   4^k times 2^16 over ss__pmj02bn_repair(k) (2^16: at the radius); stops once it is at most
   floor. */
static uint64_t ss__pmj02bn_node_score(const ss__pmj02bn *w, uint32_t a, uint32_t d, uint32_t pre,
                                       uint64_t floor)
{
    uint32_t t0 = pre << (13u - d), t1 = (pre + 1u) << (13u - d), t, k;
    uint64_t m = ~(uint64_t)0;
    for (t = t0; t < t1; ++t) {
        uint32_t p = w->inv[a][t], v = w->pk[p];
        for (k = ss__pmj02bn_stage(p); k <= SS__PMJ02BN_K; ++k) {
            uint64_t s = (ss__pmj02bn_near(w, v, k, NULL) << 16) / ss__pmj02bn_repair(k);
            if (s < m) m = s;
            if (m <= floor) return m;
        }
    }
    return m;
}

/* A coordinate from u (PMJ02's digital coordinate, digit 1 in bit 31): the tree's flips m on
   digits 1 .. D (m's bit D - d for digit d), ss__owen's scramble below (hs: its hashed seed). */
SS__INLINE uint32_t ss__pmj02bn_coord(uint32_t m, uint32_t hs, uint32_t u)
{
    return ((u ^ (m << (32u - SS__PMJ02BN_D))) & (~(uint32_t)0 << (32u - SS__PMJ02BN_D))) |
           (ss__reverse(ss__owen_rev(ss__reverse(u), hs)) & ((uint32_t)-1 >> SS__PMJ02BN_D));
}

/* The tree's mask of digits 1 .. D for the top D digits t of u */
static uint32_t ss__pmj02bn_mask(const ss__pmj02bn *w, uint32_t a, uint32_t t)
{
    uint32_t m = 0, d;
    for (d = 1; d <= SS__PMJ02BN_D; ++d)
        m |= (uint32_t)w->fl[a][((uint32_t)1 << (d - 1u)) | (t >> (SS__PMJ02BN_D + 1u - d))]
             << (SS__PMJ02BN_D - d);
    return m;
}

static void ss__pmj02bn_run(uint32_t seed, uint32_t n, void *xy, void *scratch, int simd)
{
    ss__pmj02bn w;
    uint32_t kf[2], hs[2], a, i, d, k, pre, sweep;
    uint16_t *mask;
    unsigned char *base = (unsigned char *)scratch;
    base += (4u - (unsigned)((uintptr_t)base & 3u)) & 3u;
    w.lo[0] = (uint32_t *)(void *)base;
    w.lo[1] = w.lo[0] + SS__PMJ02BN_M;
    w.pk = w.lo[1] + SS__PMJ02BN_M;
    w.gp = w.pk + SS__PMJ02BN_M;
    w.gi = (uint16_t *)(void *)(w.gp + SS__PMJ02BN_CELLS);
    w.inv[0] = w.gi + SS__PMJ02BN_CELLS;
    w.inv[1] = w.inv[0] + SS__PMJ02BN_M;
    w.fl[0] = (uint8_t *)(void *)(w.inv[1] + SS__PMJ02BN_M);
    w.fl[1] = w.fl[0] + ((size_t)1 << SS__PMJ02BN_D);
    for (a = 0; a < 2u; ++a) {
        kf[a] = ss__key(seed, SS__PMJ02BN_DIM + a);
        hs[a] = ss__owen_seed(ss__key(seed, SS__PMJ02BN_DIM + 2u + a));
        for (i = 1; i < ((uint32_t)1 << SS__PMJ02BN_D); ++i) w.fl[a][i] = (uint8_t)(ss__rand(kf[a], i) >> 31);
    }
    /* the first 4096 points under the tree the seed starts with */
    for (a = 0; a < 2u; ++a) {
        for (i = 0; i < SS__PMJ02BN_M; ++i) {
            uint32_t u = ss__reverse(ss__pmj02_digital(i, a));
            w.lo[a][i] = u;
            w.inv[a][u >> 20] = (uint16_t)i;
        }
    }
    for (i = 0; i < SS__PMJ02BN_M; ++i) {
        uint32_t v = 0;
        for (a = 0; a < 2u; ++a) {
            uint32_t u = w.lo[a][i];
            v |= (ss__pmj02bn_coord(ss__pmj02bn_mask(&w, a, u >> (32u - SS__PMJ02BN_D)), hs[a], u) >> 16) << (16u * a);
        }
        w.pk[i] = v;
    }
    for (k = 1; k <= SS__PMJ02BN_K; ++k)
        for (i = 0; i < ((uint32_t)1 << (2u * k)); ++i) {
            uint32_t c = ss__pmj02bn_goff(k) + ss__pmj02bn_cell(w.pk[i], k);
            w.gp[c] = w.pk[i];
            w.gi[c] = (uint16_t)i;
        }
    /* greedy, coarse to fine: keep a node's flip when it lowers the energy of its points */
    for (d = 1; d <= SS__PMJ02BN_D; ++d)
        for (a = 0; a < 2u; ++a)
            for (pre = 0; pre < ((uint32_t)1 << (d - 1u)); ++pre) {
                uint64_t e0 = ss__pmj02bn_node_e(&w, a, d, pre, simd), e1;
                ss__pmj02bn_flip(&w, a, d, pre);
                e1 = ss__pmj02bn_node_e(&w, a, d, pre, simd);
                if (e1 >= e0) ss__pmj02bn_flip(&w, a, d, pre);
            }
    /* repair, twice over: a pair closer than its prefix's radius (ss__pmj02bn_repair) takes
       the flip, among the nodes of depth k - 2 .. k + 4 on either point's paths, that most
       raises the least distance of the points it moves (in every prefix, each relative to
       its radius: ss__pmj02bn_node_score), when it raises it (the second sweep mends what
       the first one's later flips undid) */
    for (sweep = 0; sweep < 2u; ++sweep)
        for (k = 1; k <= SS__PMJ02BN_K; ++k) {
            uint32_t np = (uint32_t)1 << (2u * k), p;
            for (p = 0; p < np; ++p) {
                uint32_t q = 0, c, ca, cd, bc = 2u, ba = 0, bd = 0, dlo = k > 2u ? k - 2u : 1u;
                uint32_t dhi = k + 4u < SS__PMJ02BN_D ? k + 4u : SS__PMJ02BN_D;
                uint64_t best = ss__pmj02bn_near(&w, w.pk[p], k, &q);
                if (best >= ss__pmj02bn_repair(k)) continue;
                best = (best << 16) / ss__pmj02bn_repair(k);
                for (c = 0; c < 2u; ++c)
                    for (ca = 0; ca < 2u; ++ca)
                        for (cd = dlo; cd <= dhi; ++cd) {
                            uint32_t pt = c ? q : p, pr = cd == 1u ? 0u : w.lo[ca][pt] >> (33u - cd);
                            uint64_t s;
                            ss__pmj02bn_flip(&w, ca, cd, pr);
                            s = ss__pmj02bn_node_score(&w, ca, cd, pr, best);
                            ss__pmj02bn_flip(&w, ca, cd, pr);
                            if (s > best) {
                                best = s;
                                bc = c;
                                ba = ca;
                                bd = cd;
                            }
                        }
                if (bc < 2u)
                    ss__pmj02bn_flip(&w, ba, bd, bd == 1u ? 0u : w.lo[ba][bc ? q : p] >> (33u - bd));
            }
        }
    /* the points: u of point i from the table of the low 12 bits of i (the digital form is
       linear), the tree's masks for the top D digits (in inv, free now) */
    mask = w.inv[0];
    for (a = 0; a < 2u; ++a)
        for (i = 0; i < ((uint32_t)1 << SS__PMJ02BN_D); ++i) mask[((size_t)a << SS__PMJ02BN_D) + i] = (uint16_t)ss__pmj02bn_mask(&w, a, i);
    for (i = 0; i < n; i += SS__PMJ02BN_M) {
        uint32_t hx = ss__reverse(ss__pmj02_digital(i, 0u)), hy = ss__reverse(ss__pmj02_digital(i, 1u));
        uint32_t e = n - i < SS__PMJ02BN_M ? n - i : SS__PMJ02BN_M, j;
        for (j = 0; j < e; ++j) {
            uint32_t ux = hx ^ w.lo[0][j], uy = hy ^ w.lo[1][j];
            ss__st(xy, 2u * ((size_t)i + j), ss__pmj02bn_coord(mask[ux >> (32u - SS__PMJ02BN_D)], hs[0], ux));
            ss__st(xy, 2u * ((size_t)i + j) + 1u,
                   ss__pmj02bn_coord(mask[((size_t)1 << SS__PMJ02BN_D) + (uy >> (32u - SS__PMJ02BN_D))], hs[1], uy));
        }
    }
}

/* the tree with the AVX2 loops where they may run */
static void ss__pmj02bn_run_here(uint32_t seed, uint32_t n, void *xy, void *scratch)
{
    ss__pmj02bn_run(seed, n, xy, scratch, ss__avx2());
}

static int ss__gen_pmj02bn(uint32_t seed, uint32_t n, void *xy)
{
    return ss__gen_scratch(ss_pmj02bn_scratch_size(n), ss__pmj02bn_run_here, seed, n, xy);
}

SS__PUBLIC_U32(pmj02bn) /* ss_pmj02bn_u32 */

SSDEF int ss_pmj02bn_u32_scratch(uint32_t seed, uint32_t n, uint32_t *xy, void *scratch,
                                 size_t scratch_bytes)
{
    /* (a size of 0: where size_t has 16 bits, SS_ERR_NOMEM) */
    return ss__run_scratch(ss__pmj02bn_run_here, seed, n, xy, scratch, scratch_bytes,
                           ss_pmj02bn_scratch_size(n));
}

#ifndef STRATSAMP_NO_SAMPLER
/* >>sampler-progressive -----------------------------------------------------------------------
   The renderer sampler's kernels of the progressive family (see ss__smp_ops).
   ------------------------------------------------------------------------------------------- */

/* PJ: rows 3, 4, 5 the keys of x, y and the flips (ss_pj_at's), rows 6 .. 13 its first level
   (ss__smp_pj_level0), row 14 its flips of levels 1 and 2 once made (ss__smp_pj_flips). */
#define SS__SMP_PJ_ROWS SS__SMP_NC

/* PJ's first level, made per slot with its constants: point b (b < 4) of the slot's pattern
   (ss__pj_point: point 0 and its three children), x at t[8 b], y at t[8 (4 + b)] (rows of
   SS__SMP_G lanes). A point's walk starts from point (index & 3) and goes on from level 1. */
static void ss__smp_pj_level0(uint32_t kx, uint32_t ky, uint32_t kc, uint32_t *t)
{
    uint32_t x0 = ss__rand(kx, 0u), y0 = ss__rand(ky, 0u), cbit = ss__rand(kc, 1u) >> 31, b;
    t[0] = x0;
    t[4u * SS__SMP_G] = y0;
    for (b = 1; b < 4u; ++b) {
        uint32_t flx = (b == 1u || (b == 2u) == (cbit != 0u)) ? 0x80000000u : 0u;
        uint32_t fly = (b == 1u || (b == 2u) != (cbit != 0u)) ? 0x80000000u : 0u;
        t[b * SS__SMP_G] = ((x0 ^ flx) & 0x80000000u) | (ss__rand(kx, b) >> 1);
        t[(4u + b) * SS__SMP_G] = ((y0 ^ fly) & 0x80000000u) | (ss__rand(ky, b) >> 1);
    }
}

/* PJ's flips of levels 1 and 2 in row 14 of a cached group (the same for every sample of the
   pixel): bit s the top bit of draw 4 + s of kc (level 1, parent s < 4), bit 4 + s that of
   draw 16 + s (level 2, parent s < 16), bit 31 set once made. Made when the renderer has come
   back to the group on the same pixel three times (ss__smp_due), so that a renderer that
   comes for one or two samples a visit never pays for them. */
SS__INLINE uint32_t ss__smp_pj_flip_draw(uint32_t t) /* the draw of kc that bit t takes */
{
    return t < 4u ? 4u + t : 12u + t;
}

/* 1 when the group's flips are made */
SS__INLINE int ss__smp_pj_made(const uint32_t *c)
{
    return (c[14u * SS__SMP_G] >> 31) != 0u;
}

static void ss__smp_pj_flips(uint32_t *c)
{
    uint32_t l, t;
    for (l = 0; l < SS__SMP_G; ++l) {
        uint32_t kc = c[5u * SS__SMP_G + l], w = 0x80000000u;
        for (t = 0; t < 20u; ++t) w |= (ss__rand(kc, ss__smp_pj_flip_draw(t)) >> 31) << t;
        c[14u * SS__SMP_G + l] = w;
    }
}

static void ss__smp_consts_pj(const ss_sampler *s, uint32_t *c)
{
    uint32_t c3 = ss__key(c[0], 0u), c4 = ss__key(c[0], 1u), c5 = ss__key(c[0], 2u);
    (void)s;
    c[3u * SS__SMP_G] = c3;
    c[4u * SS__SMP_G] = c4;
    c[5u * SS__SMP_G] = c5;
    ss__smp_pj_level0(c3, c4, c5, c + 6u * SS__SMP_G);
}

/* ss__pj_point with the levels in a fixed loop: the element of level k is the index cut to
   its digits 0..k (base 4), present when digit k is not 0 */
static void ss__smp_lanes_pj(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    uint32_t x[SS__SMP_G], y[SS__SMP_G], kk, l, levels = s->jbits_, b0m = levels ? 3u : 0u;
    for (l = 0; l < SS__SMP_G; ++l) { /* level 0 from the slot's table */
        uint32_t b0 = j[l] & b0m;
        x[l] = c[(6u + b0) * SS__SMP_G + l];
        y[l] = c[(10u + b0) * SS__SMP_G + l];
    }
    for (kk = 1; 2u * kk < levels; ++kk) {
        uint32_t sh = 31u - kk, bit = (uint32_t)1 << sh, top = 0xffffffffu << sh;
        uint32_t nn = (uint32_t)1 << (2u * kk), lowm = nn - 1u, cutm = kk < 15u ? 4u * nn - 1u : 0xffffffffu;
        for (l = 0; l < SS__SMP_G; ++l) {
            uint32_t jl = j[l], b = (jl >> (2u * kk)) & 3u, e = jl & cutm;
            uint32_t w = c[14u * SS__SMP_G + l], cbit;
            if ((w >> 31) && kk <= 2u) /* the flips made ahead (ss__smp_pj_flips) */
                cbit = (w >> ((kk == 1u ? 0u : 4u) + (jl & lowm))) & 1u;
            else
                cbit = ss__rand(c[5u * SS__SMP_G + l], nn + (jl & lowm)) >> 31;
            {
                uint32_t flx = (b == 1u || (b == 2u) == (cbit != 0u)) ? bit : 0u;
                uint32_t fly = (b == 1u || (b == 2u) != (cbit != 0u)) ? bit : 0u;
                uint32_t nx = ((x[l] ^ flx) & top) | (ss__rand(c[3u * SS__SMP_G + l], e) >> (kk + 1u));
                uint32_t ny = ((y[l] ^ fly) & top) | (ss__rand(c[4u * SS__SMP_G + l], e) >> (kk + 1u));
                x[l] = b ? nx : x[l];
                y[l] = b ? ny : y[l];
            }
        }
    }
    for (l = 0; l < SS__SMP_G; ++l) {
        o[2u * l] = x[l];
        o[2u * l + 1u] = y[l];
    }
}

#if SS__X86_AVX2
/* ss__smp_pj_flips with AVX2 intrinsics, the 8 slots at once (the tests compare the two) */
SS__AVX2 static void ss__smp_pj_flips_avx2(uint32_t *c)
{
    __m256i kc = ss__v_ld(c + 5u * SS__SMP_G), w = ss__v_u(0x80000000u);
    uint32_t t;
    for (t = 0; t < 20u; ++t)
        w = _mm256_or_si256(w, ss__v_sll(ss__v_srl(ss__v_rand(kc, ss__v_u(ss__smp_pj_flip_draw(t))), 31u), t));
    _mm256_storeu_si256((__m256i *)(void *)(c + 14u * SS__SMP_G), w);
}

/* and ss__smp_pj_level0's table */
SS__AVX2 static int ss__smp_consts_pj_avx2(const ss_sampler *s, uint32_t ps, uint32_t g0, uint32_t *c)
{
    __m256i d0, h0 = ss__smp_v_consts_base(ps, g0, 1, c, &d0), c3, c4, c5, x0, y0, cb;
    __m256i z = _mm256_setzero_si256(), top = ss__v_u(0x80000000u);
    uint32_t k;
    (void)s;
    c3 = ss__v_key_h(h0, 0u);
    c4 = ss__v_key_h(h0, 1u);
    c5 = ss__v_key_h(h0, 2u);
    ss__smp_v_consts_rest(c, SS__SMP_PJ_ROWS, c3, c4, c5); /* row 14: no flips made ahead */
    x0 = ss__v_rand(c3, z);
    y0 = ss__v_rand(c4, z);
    cb = _mm256_and_si256(ss__v_rand(c5, ss__v_u(1u)), top); /* c: the top bit */
    _mm256_storeu_si256((__m256i *)(void *)(c + 6u * SS__SMP_G), x0);
    _mm256_storeu_si256((__m256i *)(void *)(c + 10u * SS__SMP_G), y0);
    for (k = 1; k < 4u; ++k) {
        /* b = 1: both halves flip; b = 2: x's when c, else y's; b = 3: the other */
        __m256i fx = k == 1u ? top : k == 2u ? cb : _mm256_xor_si256(cb, top);
        __m256i fy = k == 1u ? top : k == 2u ? _mm256_xor_si256(cb, top) : cb;
        __m256i bk = ss__v_u(k);
        _mm256_storeu_si256((__m256i *)(void *)(c + (6u + k) * SS__SMP_G),
                            _mm256_or_si256(_mm256_and_si256(_mm256_xor_si256(x0, fx), top),
                                            ss__v_srl(ss__v_rand(c3, bk), 1u)));
        _mm256_storeu_si256((__m256i *)(void *)(c + (10u + k) * SS__SMP_G),
                            _mm256_or_si256(_mm256_and_si256(_mm256_xor_si256(y0, fy), top),
                                            ss__v_srl(ss__v_rand(c4, bk), 1u)));
    }
    return 1;
}

SS__SMP_BODY SS__AVX2 int ss__smp_kernel_pj_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                        uint32_t *o, float *of)
{
    __m256i j, x, y, zero = _mm256_setzero_si256(), one = ss__v_u(1u);
    __m256i kx = ss__v_ld(c + 3u * SS__SMP_G), ky = ss__v_ld(c + 4u * SS__SMP_G);
    __m256i kc = ss__v_ld(c + 5u * SS__SMP_G), two = ss__vk(SS__VK_TWO), three = ss__vk(SS__VK_THREE);
    __m256 m0, m1;
    __m256i bit, nnv, jb, fw, ox, oy, oc;
    uint32_t kk, flips, levels;
    if (!ss__smp_v_seq(s, c, &j)) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    j = ss__smp_v_slot0(s, j, g0);
    levels = ss__smp_v_levels(s);
    /* the index's digit 0 (none for levels = 0): bit 0 and bit 1 as sign masks */
    m0 = _mm256_castsi256_ps(levels ? _mm256_slli_epi32(j, 31) : zero);
    m1 = _mm256_castsi256_ps(levels ? _mm256_slli_epi32(j, 30) : zero);
    /* level kk's masks, stepped from kk = 1 by a shift each: bit = 2^(31-kk), nn = 4^kk,
       jb = j >> 2kk; from them top = -bit (the bits from bit up), nn - 1 and the index bits
       below the next level, 4 nn - 1 (all of them from kk = 15, where 4 nn wraps to 0) */
    bit = _mm256_slli_epi32(one, 30);
    nnv = _mm256_slli_epi32(one, 2);
    jb = _mm256_srli_epi32(j, 2);
    fw = ss__v_ld(c + 14u * SS__SMP_G);
    flips = (uint32_t)ss__smp_pj_made(c);
    ox = ss__v_rand_mul(kx);
    oy = ss__v_rand_mul(ky);
    oc = ss__v_rand_mul(kc);
    /* level 0 from the slot's table (ss__smp_pj_level0): a two-step choice by the bits */
    x = _mm256_castps_si256(_mm256_blendv_ps(
        _mm256_blendv_ps(ss__v_ldf(c + 6u * SS__SMP_G), ss__v_ldf(c + 7u * SS__SMP_G), m0),
        _mm256_blendv_ps(ss__v_ldf(c + 8u * SS__SMP_G), ss__v_ldf(c + 9u * SS__SMP_G), m0), m1));
    y = _mm256_castps_si256(_mm256_blendv_ps(
        _mm256_blendv_ps(ss__v_ldf(c + 10u * SS__SMP_G), ss__v_ldf(c + 11u * SS__SMP_G), m0),
        _mm256_blendv_ps(ss__v_ldf(c + 12u * SS__SMP_G), ss__v_ldf(c + 13u * SS__SMP_G), m0), m1));
    for (kk = 1; 2u * kk < levels; ++kk) {
        __m256i ones = _mm256_cmpeq_epi32(zero, zero), top = _mm256_sub_epi32(zero, bit);
        __m256i nm1 = _mm256_add_epi32(nnv, ones), b = _mm256_and_si256(jb, three);
        __m256i e = _mm256_and_si256(j, _mm256_add_epi32(_mm256_slli_epi32(nnv, 2), ones));
        /* c as a mask (the draw's top bit spread by an arithmetic shift; levels 1 and 2 from
           the flips made ahead, when they are: bit (0 or 4) + (j & (nn - 1)) of row 14) */
        __m256i cs = kk <= 2u && flips
                         ? _mm256_srai_epi32(_mm256_sllv_epi32(fw, _mm256_sub_epi32(ss__v_u(kk == 1u ? 31u : 27u),
                                                                                    _mm256_and_si256(j, nm1))),
                                             31)
                         : _mm256_srai_epi32(ss__v_hash_top(_mm256_mullo_epi32(
                                                 _mm256_xor_si256(_mm256_or_si256(nnv, _mm256_and_si256(j, nm1)), kc), oc)),
                                             31);
        __m256i is1 = _mm256_cmpeq_epi32(b, one), is2 = _mm256_cmpeq_epi32(b, two);
        __m256i d2 = _mm256_xor_si256(is2, cs), absent = _mm256_cmpeq_epi32(b, zero);
        /* x flips for b = 1 or when (b == 2) == c: bit & (is1 | ~d2); y: bit & (is1 | d2) */
        __m256i flx = _mm256_andnot_si256(_mm256_andnot_si256(is1, d2), bit);
        __m256i fly = _mm256_and_si256(bit, _mm256_or_si256(is1, d2));
        __m256i nx = _mm256_or_si256(_mm256_and_si256(_mm256_xor_si256(x, flx), top),
                                     ss__v_srl(ss__v_rand_odd(kx, ox, e), kk + 1u));
        __m256i ny = _mm256_or_si256(_mm256_and_si256(_mm256_xor_si256(y, fly), top),
                                     ss__v_srl(ss__v_rand_odd(ky, oy, e), kk + 1u));
        x = _mm256_blendv_epi8(nx, x, absent);
        y = _mm256_blendv_epi8(ny, y, absent);
        bit = _mm256_srli_epi32(bit, 1);
        nnv = _mm256_slli_epi32(nnv, 2);
        jb = _mm256_srli_epi32(jb, 2);
    }
    ss__v_store_xyf(o, of, x, y);
    return 1;
}
/* (its flips made ahead, when they are due) */
SS__SMP_AVX2_FILLS(pj, SS__SMP_PJ_ROWS, s, g0, cs,
                 if (ss__smp_due(s, ss__smp_pj_made(cs), g0)) ss__smp_pj_flips_avx2(cs))
#endif

/* a group taken again on the pixel: its flips, once due */
static void ss__smp_revisit_pj(ss_sampler *s, uint32_t *c, uint32_t g0)
{
    if (!ss__smp_due(s, ss__smp_pj_made(c), g0)) return;
#if SS__X86_AVX2
    if (s->simd_) ss__smp_pj_flips_avx2(c);
    else
#endif
        ss__smp_pj_flips(c);
}

SS__SMP_OPS(pj, SS__SMP_PJ_ROWS, 0, ss__smp_consts_pj, ss__smp_lanes_pj, 0, ss__smp_revisit_pj,
            0, 0, ss__smp_consts_pj_avx2, ss__smp_group_pj_avx2, 0, ss__smp_ff_pj)

/* PMJ's patterns in the sampler's scratch (ss_pmj_u32_scratch: ss_pmj_u32's bits) */
static int ss__smp_make_pmj(uint32_t seed, uint32_t n, void *xy, void *scratch)
{
    return ss_pmj_u32_scratch(seed, n, (uint32_t *)xy, scratch, ss_pmj_scratch_size(n));
}
SS__SMP_BATCH_OPS(pmj, ss__smp_make_pmj, ss_pmj_scratch_size)

/* PMJ02 in its digital form (see ss_sampler): Sobol's steps with PMJ02's matrices; rows 3, 4
   the Owen seeds of x and y */

static void ss__smp_lanes_pmj02(const ss_sampler *s, const uint32_t *c, const uint32_t *j, uint32_t *o)
{
    uint32_t l;
    (void)s;
    for (l = 0; l < SS__SMP_G; ++l) {
        o[2u * l] = ss__reverse(ss__owen_rev(ss__pmj02_digital(j[l], 0u), c[3u * SS__SMP_G + l]));
        o[2u * l + 1u] = ss__reverse(ss__owen_rev(ss__pmj02_digital(j[l], 1u), c[4u * SS__SMP_G + l]));
    }
}

/* blue noise: index g of the slot's sequence in the digital form (rows 2, 3 its Owen seeds) */
static void ss__smp_bn_pmj02(const ss_sampler *s, const uint32_t *c, uint32_t *o)
{
    uint32_t l;
    for (l = 0; l < SS__SMP_G; ++l) {
        uint32_t g = ss__smp_bn_index(s, c, l);
        o[2u * l] = ss__reverse(ss__owen_rev(ss__pmj02_digital(g, 0u), c[2u * SS__SMP_G + l]));
        o[2u * l + 1u] = ss__reverse(ss__owen_rev(ss__pmj02_digital(g, 1u), c[3u * SS__SMP_G + l]));
    }
}

#if SS__X86_AVX2

/* ss__pmj02_digital over the index's `levels` bits, then Sobol's steps */
SS__SMP_BODY SS__AVX2 int ss__smp_kernel_pmj02_avx2(const ss_sampler *s, const uint32_t *c, uint32_t g0,
                                           uint32_t *o, float *of)
{
    __m256i j, v, x, y, hx = ss__v_ld(c + 3u * SS__SMP_G), hy = ss__v_ld(c + 4u * SS__SMP_G);
    uint32_t b, levels;
    if (!ss__smp_v_seq(s, c, &j)) {
        ss__smp_at_group_plain(s, c, g0, o);
        return 0;
    }
    v = ss__smp_v_slot0(s, j, g0);
    levels = ss__smp_v_levels(s);
    x = y = _mm256_setzero_si256();
    for (b = 0; b < levels; ++b) {
        __m256i mk = _mm256_srai_epi32(_mm256_slli_epi32(v, 31), 31);
        x = _mm256_xor_si256(x, _mm256_and_si256(mk, ss__v_u(ss__pmj02_col[0][b])));
        y = _mm256_xor_si256(y, _mm256_and_si256(mk, ss__v_u(ss__pmj02_col[1][b])));
        v = _mm256_srli_epi32(v, 1);
    }
    ss__v_store_xyf(o, of, ss__v_rev(ss__v_owen_rev(x, hx, ss__v_owen_mul(hx))),
                    ss__v_rev(ss__v_owen_rev(y, hy, ss__v_owen_mul(hy))));
    return 1;
}
SS__SMP_AVX2_FILLS(pmj02, SS__SMP_NC_LESS, s, g0, cs, (void)0)

/* ss__pmj02_digital for both axes: the columns stepped as there */
SS__AVX2 static void ss__smp_bn_pmj02_avx2(const ss_sampler *s, const uint32_t *c, uint32_t *o)
{
    __m256i g = ss__smp_v_bn_index(s, c), hx = ss__v_ld(c + 2u * SS__SMP_G), hy = ss__v_ld(c + 3u * SS__SMP_G);
    __m256i ax = _mm256_setzero_si256(), ay = ax, one = ss__v_u(1u);
    uint32_t colx = 1u, coly = 1u, cc;
    for (cc = 0; cc < 32u; ++cc) {
        __m256i bit = _mm256_sub_epi32(_mm256_setzero_si256(), _mm256_and_si256(ss__v_srl(g, cc), one));
        ax = _mm256_xor_si256(ax, _mm256_and_si256(bit, ss__v_u(colx)));
        ay = _mm256_xor_si256(ay, _mm256_and_si256(bit, ss__v_u(coly)));
        colx = (colx << 1) ^ ((cc & 1u) ? colx : 0u);
        coly = (coly << 1) ^ ((cc & 1u) ? 0u : coly);
    }
    ss__v_store_xy(o, ss__v_rev(ss__v_owen_rev(ax, hx, ss__v_owen_mul(hx))),
                   ss__v_rev(ss__v_owen_rev(ay, hy, ss__v_owen_mul(hy))));
}
#endif

SS__SMP_OPS(pmj02, SS__SMP_NC_LESS, 0, ss__smp_consts_owen2, ss__smp_lanes_pmj02,
            ss__smp_bn_pmj02, 0, 0, 0, ss__smp_consts_owen2_avx2, ss__smp_group_pmj02_avx2,
            ss__smp_bn_pmj02_avx2, ss__smp_ff_pmj02)

/* PMJ02BN's renderer patterns (ss_sampler, where each pixel and slot is a pattern of its own
   seed and the tree below would cost its 4096-point optimisation per pattern): PMJ02 with each
   point's free bits chosen by best candidate among SS__BESTCAND_K draws, Christensen, Kensler and
   Kilpatrick's method, O(n). */

/* Candidates per point. Streams (dims of the seed, indexed by the point): SS__BESTCAND_DIM + j for
   candidate j (its draw: the top 16 free bits of x in the high half, of y in the low half),
   SS__BESTCAND_DIM + 16 and + 17 the free bits of x and y below those 16. */
#define SS__BESTCAND_K 16u
#define SS__BESTCAND_DIM 0x20u

/* the 8 neighbouring cells' steps (any order: only the least distance is kept) */
static const SS__ROM uint32_t ss__bestcand_dx[8] = {0xffffffffu, 0u, 1u, 0xffffffffu, 1u, 0xffffffffu, 0u, 1u};
static const SS__ROM uint32_t ss__bestcand_dy[8] = {0xffffffffu, 0xffffffffu, 0xffffffffu, 0u, 0u, 1u, 1u, 1u};

static size_t ss__bestcand_scratch_size(uint32_t n)
{
    uint32_t r;
    uint64_t b;
    if (n == 0 || n > SS__MAX_N) return 0;
    if (n == 1) return 1; /* nothing is needed; 1 so that a size is never 0 */
    r = ss__log2_floor(n - 1u) + 1u; /* the last level fills the cells of the 2^r-point net */
    /* its grid of 2^ceil(r/2) x 2^floor(r/2) cells with a border of empty ones */
    b = 4u * ((((uint64_t)1 << ((r + 1u) / 2u)) + 2u) * (((uint64_t)1 << (r / 2u)) + 2u)) + 3u;
    return (uint64_t)(size_t)b == b ? (size_t)b : 0u;
}

/* The place in ss__bestcand_run's bordered grid of the cell of (x, y) in the grid of ax x ay
   bits: an elementary interval of the 2^(ax+ay)-point net, which holds exactly one of its
   points. */
SS__INLINE size_t ss__bestcand_at(uint32_t x, uint32_t y, uint32_t ax, uint32_t ay, uint32_t pitch)
{
    uint32_t cx = ax ? x >> (32u - ax) : 0u, cy = ay ? y >> (32u - ay) : 0u;
    return (size_t)(cy + 1u) * pitch + cx + 1u;
}

/* Level k places points 2^k .. 2^(k+1) - 1 as PMJ02 does (top k + 1 bits of each coordinate
   from the parents), choosing the free bits below by best candidate. The neighbours of a new
   point are the points in the 8 cells around its cell of the ax x ay grid (ax + ay = k + 1),
   whose cells hold one point each at most. Distances are measured in units of 2^s
   (3 cells of height 2^(32 - ay) fit 16 bits) relative to the corner of the 3 x 3 block: a
   score, not a bound, so any rounding is fine as long as it is the same everywhere. */
#if SS__X86_AVX2
/* The same pick as the portable loops of ss__bestcand_run, the 16 candidates in the lanes of one
   register: their draws (written to r), their positions rbx + (h >> hs) per axis, the least
   over the neighbours of (dx^2 >> 17) + (dy^2 >> 17), the first largest. */
static SS__AVX2 uint32_t ss__bestcand_pick_avx2(const uint32_t *kc, uint32_t q, uint32_t rbx,
                                            uint32_t rby, uint32_t hs, const uint32_t *nx_,
                                            const uint32_t *ny_, uint32_t nn, uint32_t *r)
{
    const __m256i ones = _mm256_set1_epi16(-1);
    const __m128i hsv = _mm_cvtsi32_si128((int)hs);
    __m256i k0 = _mm256_loadu_si256((const __m256i *)(const void *)kc);
    __m256i k1 = _mm256_loadu_si256((const __m256i *)(const void *)(kc + 8));
    __m256i qv = _mm256_set1_epi32((int)q), r0, r1, hx, hy, cx, cy, m = ones;
    __m128i lo, hi;
    uint32_t j, a, b;
    /* ss__rand(kc[c], q) for the 16 keys */
    r0 = ss__v_rand(k0, qv);
    r1 = ss__v_rand(k1, qv);
    _mm256_storeu_si256((__m256i *)(void *)r, r0);
    _mm256_storeu_si256((__m256i *)(void *)(r + 8), r1);
    /* the 16 candidates as 16-bit lanes in order (packus works per 128-bit half) */
    hx = _mm256_permute4x64_epi64(_mm256_packus_epi32(_mm256_srli_epi32(r0, 16), _mm256_srli_epi32(r1, 16)), 0xd8);
    hy = _mm256_permute4x64_epi64(_mm256_packus_epi32(_mm256_and_si256(r0, _mm256_set1_epi32(0xffff)),
                                                      _mm256_and_si256(r1, _mm256_set1_epi32(0xffff))), 0xd8);
    cx = _mm256_add_epi16(_mm256_set1_epi16((short)(uint16_t)rbx), _mm256_srl_epi16(hx, hsv));
    cy = _mm256_add_epi16(_mm256_set1_epi16((short)(uint16_t)rby), _mm256_srl_epi16(hy, hsv));
    for (j = 0; j < nn; ++j) {
        __m256i ux = _mm256_set1_epi16((short)(uint16_t)nx_[j]), uy = _mm256_set1_epi16((short)(uint16_t)ny_[j]);
        __m256i dx = _mm256_or_si256(_mm256_subs_epu16(cx, ux), _mm256_subs_epu16(ux, cx));
        __m256i dy = _mm256_or_si256(_mm256_subs_epu16(cy, uy), _mm256_subs_epu16(uy, cy));
        __m256i d2 = _mm256_add_epi16(_mm256_srli_epi16(_mm256_mulhi_epu16(dx, dx), 1),
                                      _mm256_srli_epi16(_mm256_mulhi_epu16(dy, dy), 1));
        m = _mm256_min_epu16(m, d2);
    }
    m = _mm256_xor_si256(m, ones);
    lo = _mm_minpos_epu16(_mm256_castsi256_si128(m));
    hi = _mm_minpos_epu16(_mm256_extracti128_si256(m, 1));
    a = (uint32_t)_mm_cvtsi128_si32(lo);
    b = (uint32_t)_mm_cvtsi128_si32(hi);
    if ((b & 0xffffu) < (a & 0xffffu)) a = b + 0x80000u;
    return (a >> 16) & 15u;
}
#endif

static void ss__bestcand_run(uint32_t seed, uint32_t n, void *xy, void *scratch, int simd)
{
    uint32_t kc[SS__BESTCAND_K], kfx = ss__key(seed, SS__BESTCAND_DIM + SS__BESTCAND_K);
    uint32_t kfy = ss__key(seed, SS__BESTCAND_DIM + SS__BESTCAND_K + 1u), k, j;
    uint32_t *grid, lx[8], ly[8];
    size_t nb[8];
    unsigned char *base = (unsigned char *)scratch;
    base += (4u - (unsigned)((uintptr_t)base & 3u)) & 3u;
    grid = (uint32_t *)(void *)base;
    (void)simd;
    for (j = 0; j < SS__BESTCAND_K; ++j) kc[j] = ss__key(seed, SS__BESTCAND_DIM + j);
    ss__st(xy, 0, ss__rand(kfx, 0));
    ss__st(xy, 1, ss__rand(kfy, 0));
    for (k = 0; k < 31u && ((uint32_t)1 << k) < n; ++k) {
        uint32_t half = (uint32_t)1 << k, sh = 31u - k, bit = (uint32_t)1 << sh, top = ~(uint32_t)0 << sh;
        uint32_t tx = ss__pmj02_xor[0][k], ty = ss__pmj02_xor[1][k], i, p;
        uint32_t ax = (k + 2u) / 2u, ay = (k + 1u) / 2u, gy = (uint32_t)1 << ay, pitch = ((uint32_t)1 << ax) + 2u;
        uint32_t s = 18u - ay, end = (n - half < half) ? n - half : half;
        uint64_t wx = (uint64_t)1 << (32u - ax), wy = (uint64_t)1 << (32u - ay);
        /* the grid of the 2^(k+1)-point net, with the points placed so far: cell (cx, cy) at
           (cy + 1) pitch + cx + 1, inside a border of empty cells (no bounds to test) */
        STRATSAMP_MEMSET(grid, 0, 4u * ((size_t)pitch * (gy + 2u)));
        for (j = 0; j < 8u; ++j) nb[j] = (size_t)((ss__bestcand_dy[j] + 1u) * pitch + ss__bestcand_dx[j] + 1u);
        for (p = 0; p < half; ++p)
            grid[ss__bestcand_at(ss__ld(xy, 2u * (size_t)p), ss__ld(xy, 2u * (size_t)p + 1u), ax, ay, pitch)] = p + 1u;
        for (i = 0; i < end; ++i) {
            uint32_t q = half + i, bx, by, cx, cy, nx_[8], ny_[8], nn = 0, best = 0, c, r[SS__BESTCAND_K];
            uint32_t fx, fy;
            uint16_t sc[SS__BESTCAND_K], vcx[SS__BESTCAND_K], vcy[SS__BESTCAND_K];
            uint64_t ox, oy;
            if (k < 15u && (i & 7u) == 0) { /* the free bits below the 16 of 8 points at once */
                ss__draws(kfx, q, 1u, lx, 8u);
                ss__draws(kfy, q, 1u, ly, 8u);
            }
            bx = (ss__ld(xy, 2u * (size_t)(i ^ tx)) ^ bit) & top;
            by = (ss__ld(xy, 2u * (size_t)(i ^ ty) + 1u) ^ bit) & top;
            cx = ax ? bx >> (32u - ax) : 0u;
            cy = ay ? by >> (32u - ay) : 0u;
            /* the origin of the 3 x 3 block: one cell before the new point's (exact in 64 bits) */
            ox = (uint64_t)cx * wx;
            oy = (uint64_t)cy * wy;
            {
                /* the 8 cells around (cx, cy): corner (cx - 1, cy - 1) at cy pitch + cx */
                const uint32_t *g = grid + (size_t)cy * pitch + cx;
                uint64_t sx = wx - ox, sy = wy - oy; /* (mod 2^64: a neighbour's x + sx is exact) */
                for (j = 0; j < 8u; ++j) {
                    uint32_t e = g[nb[j]];
                    if (!e) continue;
                    nx_[nn] = (uint32_t)((ss__ld(xy, 2u * (size_t)(e - 1u)) + sx) >> s);
                    ny_[nn] = (uint32_t)((ss__ld(xy, 2u * (size_t)(e - 1u) + 1u) + sy) >> s);
                    ++nn;
                }
            }
#if SS__X86_AVX2
            if (simd) {
                best = ss__bestcand_pick_avx2(kc, q, (uint32_t)(((uint64_t)bx + wx - ox) >> s),
                                          (uint32_t)(((uint64_t)by + wy - oy) >> s), s + k - 15u,
                                          nx_, ny_, nn, r);
            } else
#endif
            {
            /* the candidates, their top 16 free bits per axis, in the same units */
            {
                uint32_t rbx = (uint32_t)(((uint64_t)bx + wx - ox) >> s);
                uint32_t rby = (uint32_t)(((uint64_t)by + wy - oy) >> s);
                /* the 16 bits h sit at bits 15 - k .. 30 - k (k < 15) or are cut to the 31 - k
                   free bits: h 2^(15-k) / 2^s units, a shift right by s + k - 15 (s + k >= 15) */
                uint32_t hs = s + k - 15u;
                for (c = 0; c < SS__BESTCAND_K; ++c) r[c] = ss__rand(kc[c], q);
                for (c = 0; c < SS__BESTCAND_K; ++c) {
                    vcx[c] = (uint16_t)(rbx + ((r[c] >> 16) >> hs));
                    vcy[c] = (uint16_t)(rby + ((r[c] & 0xffffu) >> hs));
                    sc[c] = 0xffffu;
                }
            }
            /* 16-bit arithmetic on local arrays (compilers vectorise it): squares >> 17 */
            for (p = 0; p < nn; ++p) {
                uint16_t ux = (uint16_t)nx_[p], uy = (uint16_t)ny_[p];
                for (c = 0; c < SS__BESTCAND_K; ++c) {
                    uint16_t a = vcx[c], b = vcy[c];
                    uint16_t ddx = (uint16_t)((a > ux ? (uint16_t)(a - ux) : 0u) | (ux > a ? (uint16_t)(ux - a) : 0u));
                    uint16_t ddy = (uint16_t)((b > uy ? (uint16_t)(b - uy) : 0u) | (uy > b ? (uint16_t)(uy - b) : 0u));
                    uint16_t qx = (uint16_t)(((uint32_t)ddx * ddx) >> 16), qy = (uint16_t)(((uint32_t)ddy * ddy) >> 16);
                    uint16_t d2 = (uint16_t)((qx >> 1) + (qy >> 1));
                    sc[c] = sc[c] < d2 ? sc[c] : d2;
                }
            }
            for (c = 1; c < SS__BESTCAND_K; ++c)
                if (sc[c] > sc[best]) best = c;
            }
            /* the chosen candidate's 16 bits, then the free bits below them */
            fx = r[best] >> 16;
            fy = r[best] & 0xffffu;
            if (k < 15u) {
                bx |= (fx << (15u - k)) | (lx[i & 7u] >> (k + 17u));
                by |= (fy << (15u - k)) | (ly[i & 7u] >> (k + 17u));
            } else {
                bx |= fx >> (k - 15u);
                by |= fy >> (k - 15u);
            }
            ss__st(xy, 2u * (size_t)q, bx);
            ss__st(xy, 2u * (size_t)q + 1u, by);
            grid[ss__bestcand_at(bx, by, ax, ay, pitch)] = q + 1u;
        }
    }
}

/* a renderer pattern of PMJ02BN (best candidate), in the sampler's scratch of
   ss__bestcand_scratch_size(n) bytes */
static int ss__smp_make_pmj02bn(uint32_t seed, uint32_t n, void *xy, void *scratch)
{
    ss__bestcand_run(seed, n, xy, scratch, ss__avx2());
    return (int)n;
}

/* pmj02bn's patterns in the sampler: the best-candidate variation (its scramble tree costs a
   fixed optimisation per set, too much for a pattern per pixel and slot) */
SS__SMP_BATCH_OPS(pmj02bn, ss__smp_make_pmj02bn, ss__bestcand_scratch_size)
#endif /* STRATSAMP_NO_SAMPLER */

#endif
#if !defined(STRATSAMP_NO_BLUENOISE) || !defined(STRATSAMP_NO_ANALYSIS)
/* >>distance ----------------------------------------------------------------------------------
   The minimum-distance grid of ss_min_distance_u32 (blue noise) and ss_min_distance
   (analysis). The n >= 2 points go into g x g cells, g = floor(sqrt(n/2)) (at least 1), so
   g^2 < n and some cell holds two points: the closest pair, in the square or on the torus, is
   closer than a cell diagonal sqrt(2)/g < 2/g, so its cells are at most 2 apart on each axis
   (cyclically on the torus). Every cell is searched with itself and with the 12 cells at most
   2 apart that come after it in raster order (on the torus the offsets wrap; one that lands
   on the cell itself is skipped), so every such pair of cells is searched: expected O(n) for
   sets that do not cluster, O(n^2) at worst. Scratch: 4 (g^2 + 1) bytes and a copy of the points.
   ------------------------------------------------------------------------------------------- */
static const SS__ROM signed char ss__mindist_fwd[12][2] = {{1, 0},  {2, 0},  {-2, 1}, {-1, 1},
                                                      {0, 1},  {1, 1},  {2, 1},  {-2, 2},
                                                      {-1, 2}, {0, 2},  {1, 2},  {2, 2}};

/* cell c holds the points start[c] .. start[c + 1] - 1 of pts, the points in cell order (a
   copy, so that the search reads each cell from contiguous memory) */
typedef struct ss__mindist_grid {
    uint32_t g, *start;
    void *pts;
} ss__mindist_grid;

/* the cell (row-major, of g x g) of point i of src */
typedef uint32_t (*ss__mindist_cellfn)(const void *src, uint32_t i, uint32_t g);
/* point i of src to slot k of dst */
typedef void (*ss__mindist_copyfn)(void *dst, uint32_t k, const void *src, uint32_t i);
/* the pairs of the points a0 .. a0 + na - 1 and b0 .. b0 + nb - 1 of pts (each pair once when
   b0 == a0); nonzero: distance 0 found, stop */
typedef int (*ss__mindist_pairfn)(void *ctx, const void *pts, uint32_t a0, uint32_t na, uint32_t b0,
                             uint32_t nb);

static void ss__mindist_free(ss__mindist_grid *gr)
{
    ss__free(gr->start);
    ss__free(gr->pts);
}

/* Sorts the n >= 2 points (elem bytes each) into their cells, a counting sort: SS_OK or
   SS_ERR_NOMEM. */
static int ss__mindist_build(ss__mindist_grid *gr, const void *src, uint32_t n, size_t elem,
                        ss__mindist_cellfn cell_of, ss__mindist_copyfn copy)
{
    uint32_t g = (uint32_t)ss__isqrt(n / 2u), cells, i, c;
    if (g < 1u) g = 1u;
    cells = g * g;
    gr->g = g;
    gr->start = (uint32_t *)ss__alloc(sizeof(uint32_t) * ((uint64_t)cells + 1u));
    gr->pts = ss__alloc((uint64_t)elem * n);
    if (!gr->start || !gr->pts) {
        ss__mindist_free(gr);
        return SS_ERR_NOMEM;
    }
    STRATSAMP_MEMSET(gr->start, 0, sizeof(uint32_t) * ((size_t)cells + 1u));
    for (i = 0; i < n; ++i) gr->start[cell_of(src, i, g) + 1u]++;
    for (c = 0; c < cells; ++c) gr->start[c + 1u] += gr->start[c];
    for (i = 0; i < n; ++i) copy(gr->pts, gr->start[cell_of(src, i, g)]++, src, i);
    for (c = cells; c > 0; --c) gr->start[c] = gr->start[c - 1u]; /* start[c] was c's end */
    gr->start[0] = 0;
    return SS_OK;
}

static void ss__mindist_search(const ss__mindist_grid *gr, int torus, void *ctx, ss__mindist_pairfn pairs)
{
    uint32_t g = gr->g, c, k;
    for (c = 0; c < g * g; ++c) {
        uint32_t cx = c % g, cy = c / g, a0 = gr->start[c], na = gr->start[c + 1u] - a0;
        if (!na) continue;
        if (pairs(ctx, gr->pts, a0, na, a0, na)) return;
        for (k = 0; k < 12u; ++k) {
            /* cx + dx modulo 2^32 (whatever int's width): beyond the grid when below 0 */
            uint32_t nx = cx + (uint32_t)(int32_t)ss__mindist_fwd[k][0];
            uint32_t ny = cy + (uint32_t)ss__mindist_fwd[k][1], nc, b0;
            if (torus) {
                nx = (nx + g) % g; /* + g: -1 and -2 become g - 1 and g - 2 */
                ny %= g;
            } else if (nx >= g || ny >= g) {
                continue;
            }
            nc = ny * g + nx;
            if (nc == c) continue;
            b0 = gr->start[nc];
            if (pairs(ctx, gr->pts, a0, na, b0, gr->start[nc + 1u] - b0)) return;
        }
    }
}
#endif

#if !defined(STRATSAMP_NO_BLUENOISE) || !defined(STRATSAMP_NO_ANALYSIS)
/* sqrt(v), v >= 0. With the analysis (which includes <math.h>) the library's sqrt: correctly
   rounded, so rho is the same in x87 and SSE2 builds (section 6). Without it, blue noise
   must not need libm: Newton's iteration from above, which decreases to the root and stops
   within an ulp of it (a few steps here, where v >= 0.86 or v = 0). */
SS__INLINE double ss__sqrt(double v)
{
#ifndef STRATSAMP_NO_ANALYSIS
    return v > 0.0 ? sqrt(v) : 0.0;
#else
    double x = 1.0, y;
    if (!(v > 0.0)) return 0.0;
    while (x * x < v) x *= 2.0;
    for (;;) {
        y = 0.5 * (x + v / x);
        if (!(y < x)) return x;
        x = y;
    }
#endif
}

SSDEF double ss_rho(double min_distance, uint32_t n)
{
    return min_distance * ss__sqrt(0.8660254037844386 * (double)n);
}
#endif

#ifndef STRATSAMP_NO_BLUENOISE
/* >>bluenoise ---------------------------------------------------------------------------------
   bluenoise family: Poisson disk by dart throwing, Bridson, dart-throw stratified (dartstrat),
   dart-throw jittered (dartstrat-jittered)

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
   - D. P. Mitchell, "Spectrally optimal sampling for distribution ray tracing", Computer
     Graphics (SIGGRAPH '91) 25(4), 157-164, 1991 (best candidate: dartstrat-jittered).
   - L.-Y. Wei, "Parallel Poisson disk sampling", ACM TOG 27(3), 2008 (phase groups).
   - A. G. M. Ahmed, H. Perrier, D. Coeurjolly, V. Ostromoukhov, J. Guo, D.-M. Yan, H. Huang,
     O. Deussen, "Low-discrepancy blue noise sampling", ACM TOG 35(6), 2016 (stratified and
     blue noise).
   - The dart-throw stratified sampler is chapter 4 of the thesis (cited in the manual):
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
   closer than D to the set (tested with random probes: none lands). Expected O(N) time.
   Memory: 22 bytes per grid cell (the grid 8, a work block 14 for the free-cell list and
   the rectangles of phase 2), about 2.9 cells per point at the target radius: 63 bytes a
   point (66 at n = 1000), taken before the first dart, so a size beyond the memory fails at
   once. Time grows with n because the darts land at random cells, so each waits for memory
   (the loops ask the cache for the next darts' cells ahead of time).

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
   uncovered (random probes that would land) falls fast with k, and the test bounds it at
   k = 12 and k = 30 (its measure per k: section 11). Candidates on the circle pack far
   denser than Bridson's annulus (a larger rho, and a larger a below); k = 12 (30 degree
   steps, the 60 degree hexagonal angles among them) is denser than its neighbours k = 10 and
   14. Cost: exactly k candidate tests per point; 8 bytes per grid cell (about 2.4 cells per
   point) and 8 per point, and from an active list of 2048 points on a table of the offsets
   at all 1024 angles (16384 bytes; below it each candidate computes its own, the same
   integers). From 20 grid cells a side, on 64-bit targets or with AVX2, the neighbours that
   can stop an active point's candidates are gathered once from its 7 x 7 cells and each
   candidate is tested against that short list, with AVX2 against 8 of them at once in 16
   bits, exact where the 16 bits cannot decide; up to 18 cells a side (sets of up to about
   130 points) the AVX2 path tests each candidate against the whole set that way. The same
   set as testing each candidate on the grid (tested).

   TARGET COUNT (ss_generate, at most n points). A maximal set of radius d has on average
   a/d^2 + b/d points in [0,1)^2 and a spread of about S sqrt(count), the constants fitted by
   measurement over d = 0.08 .. 0.0025: dart throwing a = 0.6962 (the torus density of
   maximal sets, 0.6965), b = 0.950, S = 0.30; Bridson k = 12 a = 0.8363, b = 0.844, S = 0.22
   (above the spread measured).
   The start radius solves a/d^2 + b/d = m with m = n - 2 S sqrt(n) - 1, in integers:
   D = ceil(2^33 A / (isqrt(B^2 + 4 A m 2^12) - B)) with A = a 2^12, B = b 2^12
   (ss_poisson_radius, ss_bridson_radius give it). If the set still has more than n points the
   radius grows by D/512 + 1 and the set is made again (2 standard deviations: a call now
   and then makes the set twice); at the largest radius, just below 1/2 (only n <= 4 gets
   there), the first n points are kept. The counts ss_generate gives: section 11.
   Limits: radius in [2^-14, 0.5), n <= 2^27.

   DARTSTRAT (ss_dartstrat_u32, SS_DARTSTRAT). Parameters: exclusion2 = E (squared exclusion,
   in lattice steps) and jitter = J (the sample's extent, J/256 of the area's width per axis;
   the thesis's h = (J/256) step/2). An L x L lattice of areas (cells of width 1/L, step 1/L);
   areas are chosen by dart throwing in a uniformly random order over the areas still free
   (never at a flagged one), a chosen area flagging every area closer than sqrt(E) steps. The
   dart order is a random priority per site (ties broken by the site's index), and the throw
   is resolved locally: a site is chosen when every earlier neighbour is rejected, rejected
   when an earlier neighbour is chosen, which is the same random sequential process in
   expected O(1) work per site. For E <= 4 (the defaults; neighbourhoods of 0, 4 or 8 sites)
   this runs 64 sites at a time on bit rows: one word a row, the whole lattice at once, up to
   L = 62, else swept in bands (AVX2 for the priorities and masks where the processor has
   it); larger E resolve site by site, following chains of
   earlier neighbours on a stack. Both give the same set (tested; why both: the manual's
   section 4). Exactly n points for every n in 1..2^26: L is the least lattice whose maximal
   set has on average at least n + 2 sqrt(n) + n/2048 + 2 areas (measured sizes for every E in
   1..64, spread below 0.31 sqrt(count); E = 2..4 up to L = 8000, 12 seeds: the n/2048 covers
   the size model's error, about 3e-4 of the count at E = 4, which a set of 2^26 would
   otherwise fall short by); if a set still falls short, L grows by 1 + L/128 and the set is
   made again; of the chosen areas the first n darts are kept (a
   random sequential subset). One sample per kept area, uniform in its central J/256 per axis;
   the points come in raster order of their areas (row by row, bottom to top).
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
   (Poisson disk: 0.32, Bridson k = 12: 0.31.) A larger E
   makes the areas a finer lattice (closer to continuous dart throwing: lower low-frequency
   power, larger rho) at a cost in time and memory of 1/c2 lattice sites per point (2.7 for
   E = 2, 5.4 for E = 4, 13 for E = 9, 35 for E = 21); a larger J trades minimum distance for
   less lattice regularity. E = 4, J = 128 meets low <= 0.6 and rho >= 0.4 with margin at the
   least cost among the settings that do (E = 2 is faster but at the limit of the low
   frequencies; beyond E = 4 the resolution is site by site, several times slower).
   Cost: O(n) expected. E <= 4 and L <= 62: eight masks and two state words a row (kept
   by parity: the rows a half sweep decides are independent, four at a time with AVX2), the
   chosen areas' places and priorities (section 10). Larger L: a window of 128 or more
   lattice rows of six bit rows each (0.75 bytes a site, grown only when
   a chain of decisions spans it; lattices below 512 rows sweep bands of L/8 rows, at least 4,
   in a window of the next power of two above twice that, so the memory of a small set stays
   proportional to it), a bit map of the chosen areas (1 bit a site, 0.7 bytes a point), the
   chosen areas' priorities (4 bytes each, held in the output buffer itself while its 2n
   words suffice) and a histogram of 2^ceil(log2 n) counts (16 to 2^16).
   E > 4: 1 byte per lattice site, held in the output buffer when its 8n bytes suffice, 4
   bytes per point, the same histogram, and a ring of the priorities of the 32 or more
   lattice rows ahead of the raster cursor (4 bytes a site; each priority is hashed once in
   the ring, a site beyond it is hashed where needed, with the same value).
   DART-THROW JITTERED (ss_dartstrat_jittered_u32, SS_DARTSTRAT_JITTERED). Blue noise that
   keeps the strata of jittered sampling, the aim of the thesis's chapter 4: exactly one point
   in each cell of the nx x ny grid (ss_generate: the most square nx x ny = n, as SS_JITTERED;
   point i in cell (i % nx, i / nx)), each point placed by best candidate (Mitchell 1991: of
   several candidate positions, the one farthest from the points already placed around it)
   among 8 positions of its cell, under an exclusion floor (dart throwing, Cook 1986): no
   point closer than rg (127/256 of the narrowest cell side, less 2^-24) to any other.
   How it differs from dartstrat: dartstrat chooses WHICH areas of a lattice get a sample
   (so some jittered cells get none and some two: not stratified, RMSE like random); here
   every cell gets one, and only WHERE in its cell is chosen. Prior work it builds on:
   Mitchell 1991 (best candidate), Cook 1986 (jittered, dart throwing), the phase groups of
   parallel Poisson disk sampling (L.-Y. Wei, "Parallel Poisson disk sampling", ACM TOG 27(3),
   2008: cells two apart in both axes never interact, so each phase is order-free), the
   stratified-and-blue-noise sets of A. G. M. Ahmed et al., "Low-discrepancy blue noise
   sampling", ACM TOG 35(6), 2016 (which permute a low-discrepancy set instead) and the
   best-candidate variants of Christensen, Kensler, Kilpatrick 2018 (pmjbn).
   Construction: the cells are placed in 4 phases of the 2x2 parity classes, (even, even),
   (odd, odd), (odd, even), (even, odd); a cell looks at its 8 neighbours of earlier phases
   (none, the 4 diagonal ones, the 4 edge ones, all 8), never at later ones. A wavefront
   (step j: phase 0 of row 2j, 1 of row 2j - 1, 2 of row 2j - 2, 3 of row 2j - 3) keeps every
   dependency satisfied in one sweep over the rows, with the data in cache. Phase 0 is plain
   jitter. The candidates come from POOLS of 8 that carry over from cell to cell: a candidate
   is one byte per axis, one of the 256 x 256 sub-boxes of the cell; a cell takes the best
   one, its point is that sub-box plus the low 24 bits of the cell's own draw per axis (so
   uniform inside the sub-box: no sub-lattice shows), and the draw's top 8 bits refill the
   slot. So the offsets that are used have the distribution of the draws (uniform in the
   cell; the few left in the pools at the end aside): fresh candidates per cell would choose
   the centre-most ones (mean cos(2 pi offset) -0.19 instead of 0), which puts the lattice of
   the cells into the spectrum as a spike at sqrt(n) and its multiples. The cells of one
   phase of a row take 32 pools in turn (column x: pool ((x - 1) / 2) mod 32), so that no
   cell waits for another's choice and 16 (AVX2) or 32 (AVX-512) of them are placed at once;
   the bits do not depend on the instruction set (tested). Scores: 16-bit distances in
   units of 2^s (3 widest cells fit 16 bits), each a lower bound of the exact one (floors,
   and a margin of 56 units, of which 51 are needed: 8 for the floors of the neighbours' and
   the candidates' units, 43 for half a candidate's sub-box, at most 21667 / 512); a score of
   floor_q or more proves a distance of at least rg. When no candidate reaches it, the point
   is drawn in the cell's inner box [lo + rg, hi - rg) per axis (always at least rg from any
   point of another cell), and the pool is left as it is (a few cells in a thousand).
   GUARANTEES (exact, u32 and double outputs; tested): one point per cell; every pair at
   least rg apart, rg = 127/256 of the narrowest cell side less 2^-24
   (ss_dartstrat_jittered_bound): rho >= 0.4616 on square grids up to n = 2^22, 0.4603 at
   46340 x 46340. make bench measures the rest (section 11): the low-frequency power against
   jittered's, the least rho, the radially averaged power (no spike), the anisotropy (no peaks
   at the lattice frequencies) and RMSE slopes those of jittered.
   COST: expected O(n), exactly: one pass, 4 neighbours and 8 candidates per cell on average,
   512 bytes of pools on the stack and no memory beyond the output. The vector loops place the
   16 or 32 cells of a block in the lanes of 16-bit words (the neighbours unpacked from the
   rows by vector loads, the draws 8 or 16 at a time); the cells outside the blocks (the
   borders, narrow rows) score their 8 candidates in the lanes of one register. AVX-512 (F,
   BW) takes rows of more than 33 columns, AVX2 the rest (and all where AVX-512 is missing),
   else the portable loops, all with the same bits (make bench times the one the machine
   picks).
   Streams: dims 0x60 (x) and 0x61 (y) of the seed, indexed by cell: phase 0's jitter and
   each placed cell's draw (draw n + 32 k + j: slot k of pool j's first fill); 0x62, 0x63:
   the inner-box fallback.

   Random streams (dims of the seed): Poisson dim 0 (in order: cell, x, y per dart); Bridson
   dim 1 (in order); dartstrat dim 0 = site priorities, 1 = x jitter, 2 = y jitter, each
   indexed by the site's position in the padded lattice.

   SPEED: make bench measures each as a ratio within one run (section 11): dartstrat on bit
   rows and site by site against the library's jittered, Bridson k = 12 against the npm
   package fast-2d-poisson-disk-sampling (tries = 30) at the same radius, dart throwing
   against Bridson.

   UNIFORMITY. Dart throwing picks a grid cell uniformly and then a point uniformly in it; the
   cells' widths are floor or ceil of 2^32 / g, so the density of darts differs between cells
   by up to one part in 2^32 / g (g <= 2^15: at most 2^-17, about 2^-21 near n = 2^20).
   Likewise each dartstrat sample is uniform in its own area, the areas' widths floor or ceil
   of 2^32 / L (one part in about 2^20 at n = 2^20). Bridson's candidates are offsets from
   their active point (the first point is uniform over the 2^32 lattice). So the distribution
   over the area is uniform to about 2^-20 relative, not exactly; the float output can bring
   a pair closer than the radius (or the dartstrat bound) by less than 2^-23.5 (it rounds each
   coordinate down to 24 bits); the u32 and double outputs keep every bound exactly.

   MINIMUM DISTANCE HELPERS. ss_min_distance_u32: exact squared distances on the grid shared
   with the analysis's ss_min_distance (above this section). ss_rho = d / sqrt(2 / (sqrt(3) n)).
   ------------------------------------------------------------------------------------------- */

/* ---- integer helpers ---------------------------------------------------------------------- */

/* One random stream (seed, dim) read in order; after 2^32 draws it moves to another dim. */
typedef struct ss__pdisk_rng {
    uint32_t seed, dim, key, i;
} ss__pdisk_rng;

SS__INLINE void ss__pdisk_rng_init(ss__pdisk_rng *g, uint32_t seed, uint32_t dim)
{
    g->seed = seed;
    g->dim = dim;
    g->key = ss__key(seed, dim);
    g->i = 0;
}

SS__INLINE uint32_t ss__pdisk_next(ss__pdisk_rng *g)
{
    uint32_t r = ss__rand(g->key, g->i);
    if (++g->i == 0) {
        g->dim += 0x100u;
        g->key = ss__key(g->seed, g->dim);
    }
    return r;
}

SS__INLINE uint32_t ss__pdisk_absdiff(uint32_t a, uint32_t b)
{
    return a > b ? a - b : b - a;
}

/* 1 when the offset with absolute components (ax, ay) is strictly shorter than sqrt(d2):
   exact, and no sum can overflow. */
SS__INLINE int ss__pdisk_near(uint32_t ax, uint32_t ay, uint64_t d2)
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
typedef struct ss__pdisk_grid {
    uint32_t g, stride, d, count, cap;
    uint64_t d2;
    uint64_t *lo;
    uint32_t *cell; /* 2 (g + 4)^2 words: the grid and a border of 2 empty cells */
    void *xy;
} ss__pdisk_grid;

#define SS__PDISK_DMAX 0x7fffffffu   /* radius < 1/2 */
#define SS__PDISK_DMIN 0x40000u      /* radius >= 2^-14 */
#define SS__PDISK_GMAX 32768u
#define SS__PDISK_EMPTY(c) ((c) ? 0u : 0xffffffffu)
/* the two words of cell (i, j), i and j from -2 to g + 1 (as uint32_t) */
#define SS__PDISK_CELL(gr, i, j) \
    ((gr)->cell + 2u * ((size_t)((j) + 2u) * (gr)->stride + (size_t)((i) + 2u)))

SS__INLINE uint32_t ss__pdisk_cell_of(uint32_t u, uint32_t g)
{
    return (uint32_t)(((uint64_t)u * g) >> 32);
}

static void ss__pdisk_grid_free(ss__pdisk_grid *gr, ss__arena *ar)
{
    ss__afree(ar, gr->lo);
    ss__afree(ar, gr->cell);
    gr->lo = NULL;
    gr->cell = NULL;
}

/* the grid's cells per axis for the radius d (0: more than SS__PDISK_GMAX) */
SS__INLINE uint32_t ss__pdisk_grid_dim(uint32_t d)
{
    uint64_t d2 = (uint64_t)d * d, v = ss__isqrt((d2 - 1u) / 2u);
    uint64_t g64 = (((uint64_t)1 << 32) + v) / (v + 1u); /* ceil(2^32 / (v + 1)): wmax - 1 <= v */
    if (g64 < 3u) g64 = 3u;
    return g64 > SS__PDISK_GMAX ? 0u : (uint32_t)g64;
}

static int ss__pdisk_grid_init(ss__pdisk_grid *gr, uint32_t d, uint32_t cap, void *xy, ss__arena *ar)
{
    uint64_t d2 = (uint64_t)d * d, c;
    uint32_t g = ss__pdisk_grid_dim(d), i, j;
    gr->lo = NULL;
    gr->cell = NULL;
    if (!g) return SS_ERR_TOO_LARGE;
    if ((size_t)(g + 4u) * (g + 4u) > ((size_t)-1) / (2u * sizeof(uint32_t))) return SS_ERR_TOO_LARGE;
    gr->g = g;
    gr->stride = g + 4u;
    gr->d = d;
    gr->d2 = d2;
    gr->count = 0;
    gr->cap = cap;
    gr->xy = xy;
    gr->lo = (uint64_t *)ss__aalloc(ar, sizeof(uint64_t) * ((uint64_t)g + 1u));
    gr->cell = (uint32_t *)ss__aalloc(ar, 2u * sizeof(uint32_t) * (uint64_t)(g + 4u) * (g + 4u));
    if (!gr->lo || !gr->cell) {
        ss__pdisk_grid_free(gr, ar);
        return SS_ERR_NOMEM;
    }
    for (c = 0; c <= g; ++c) gr->lo[c] = ((c << 32) + g - 1u) / g;
    for (j = 0; j < g + 4u; ++j) {
        uint32_t *row = gr->cell + 2u * (size_t)j * (g + 4u);
        for (i = 0; i < g + 4u; ++i) {
            row[2u * i] = SS__PDISK_EMPTY(i - 2u);
            row[2u * i + 1u] = 0;
        }
    }
    return SS_OK;
}

/* The 5 x 5 cell offsets nearest first (a conflict is usually found in the first few). */
static const SS__ROM signed char ss__pdisk_ring[24][2] = {
    {1, 0},   {-1, 0},  {0, 1},   {0, -1}, {1, 1},  {-1, 1},  {1, -1}, {-1, -1},
    {2, 0},   {-2, 0},  {0, 2},   {0, -2}, {2, 1},  {2, -1},  {-2, 1}, {-2, -1},
    {1, 2},   {-1, 2},  {1, -2},  {-1, -2}, {2, 2}, {-2, 2},  {2, -2}, {-2, -2}};

#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__PDISK_HOT static inline __attribute__((always_inline))
#else
#define SS__PDISK_HOT static
#endif

/* 1 when a point of the set is closer than d to (x, y) (it is then stored in *hx, *hy).
   Only the cells that meet [x - d, x + d] x [y - d, y + d] are looked at, nearest first.
   The test per cell is branch-free: both offsets clamped to d (so the squares stay below
   2^62), near when the sum of squares is below d^2. */
SS__PDISK_HOT int ss__pdisk_hit(const ss__pdisk_grid *gr, uint32_t x, uint32_t y, uint32_t *hx,
                      uint32_t *hy)
{
    uint32_t g = gr->g, d = gr->d, cx = ss__pdisk_cell_of(x, g), cy = ss__pdisk_cell_of(y, g);
    uint32_t x0 = ss__pdisk_cell_of(x >= d ? x - d + 1u : 0, g);
    uint32_t x1 = ss__pdisk_cell_of(x <= 0xffffffffu - d ? x + d - 1u : 0xffffffffu, g);
    uint32_t y0 = ss__pdisk_cell_of(y >= d ? y - d + 1u : 0, g);
    uint32_t y1 = ss__pdisk_cell_of(y <= 0xffffffffu - d ? y + d - 1u : 0xffffffffu, g), i, j, k;
    uint64_t d2 = gr->d2;
    const uint32_t *c = SS__PDISK_CELL(gr, cx, cy);
    if (c[0] != SS__PDISK_EMPTY(cx)) {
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
            i = cx + (uint32_t)(int)ss__pdisk_ring[k][0];
            c = SS__PDISK_CELL(gr, i, cy + (uint32_t)(int)ss__pdisk_ring[k][1]);
            px = c[0];
            py = c[1];
            ax = ss__pdisk_absdiff(x, px);
            ay = ss__pdisk_absdiff(y, py);
            ax = ax < d ? ax : d;
            ay = ay < d ? ay : d;
            if ((ax * ax + ay * ay < d2) & (px != SS__PDISK_EMPTY(i))) {
                *hx = px;
                *hy = py;
                return 1;
            }
        }
        return 0;
    }
    for (j = y0; j <= y1; ++j) {
        const uint32_t *row = SS__PDISK_CELL(gr, 0u, j);
        for (i = x0; i <= x1; ++i) {
            uint32_t px = row[2u * i], py = row[2u * i + 1u];
            uint64_t ax = ss__pdisk_absdiff(x, px), ay = ss__pdisk_absdiff(y, py);
            ax = ax < d ? ax : d;
            ay = ay < d ? ay : d;
            if ((ax * ax + ay * ay < d2) & (px != SS__PDISK_EMPTY(i))) {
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
#define SS__PDISK_PREFETCH(p) __builtin_prefetch(p)
#else
#define SS__PDISK_PREFETCH(p) ((void)(p))
#endif
SS__INLINE void ss__pdisk_prefetch_block(const ss__pdisk_grid *gr, uint32_t x, uint32_t y)
{
    uint32_t g = gr->g, cx = ss__pdisk_cell_of(x, g), cy = ss__pdisk_cell_of(y, g), j;
    uint32_t i0 = cx > 3u ? cx - 3u : 0, i1 = cx + 3u < g ? cx + 3u : g - 1u;
    uint32_t j0 = cy > 3u ? cy - 3u : 0, j1 = cy + 3u < g ? cy + 3u : g - 1u;
    for (j = j0; j <= j1; ++j) {
        SS__PDISK_PREFETCH(SS__PDISK_CELL(gr, i0, j));
        SS__PDISK_PREFETCH(SS__PDISK_CELL(gr, i1, j));
    }
}

/* Adds a point known to be free. Returns 0, or 1 when the buffer is full. */
static int ss__pdisk_add(ss__pdisk_grid *gr, uint32_t x, uint32_t y)
{
    uint32_t g = gr->g, *c;
    if (gr->count == gr->cap) return 1;
    ss__st(gr->xy, 2u * (size_t)gr->count, x);
    ss__st(gr->xy, 2u * (size_t)gr->count + 1u, y);
    gr->count++;
    c = SS__PDISK_CELL(gr, ss__pdisk_cell_of(x, g), ss__pdisk_cell_of(y, g));
    c[0] = x;
    c[1] = y;
    return 0;
}

/* 1 when (px, py) is closer than d to all four corners of [x0,x1] x [y0,y1]: then (a disk
   being convex) to every point of the rectangle. */
static int ss__pdisk_covers(const ss__pdisk_grid *gr, uint32_t px, uint32_t py, uint32_t x0,
                         uint32_t y0, uint32_t x1, uint32_t y1)
{
    uint32_t ax = ss__pdisk_absdiff(x0, px), bx = ss__pdisk_absdiff(x1, px);
    uint32_t ay = ss__pdisk_absdiff(y0, py), by = ss__pdisk_absdiff(y1, py);
    uint64_t d2 = gr->d2;
    return ss__pdisk_near(ax, ay, d2) && ss__pdisk_near(bx, ay, d2) && ss__pdisk_near(ax, by, d2) &&
           ss__pdisk_near(bx, by, d2);
}

/* 1 when one point covers the whole rectangle (which lies inside one grid cell). */
static int ss__pdisk_covered(const ss__pdisk_grid *gr, uint32_t x0, uint32_t y0, uint32_t x1,
                          uint32_t y1)
{
    uint32_t g = gr->g, d = gr->d, cx = ss__pdisk_cell_of(x0, g), cy = ss__pdisk_cell_of(y0, g);
    uint32_t i0 = ss__pdisk_cell_of(x0 >= d ? x0 - d + 1u : 0, g);
    uint32_t i1 = ss__pdisk_cell_of(x1 <= 0xffffffffu - d ? x1 + d - 1u : 0xffffffffu, g);
    uint32_t j0 = ss__pdisk_cell_of(y0 >= d ? y0 - d + 1u : 0, g);
    uint32_t j1 = ss__pdisk_cell_of(y1 <= 0xffffffffu - d ? y1 + d - 1u : 0xffffffffu, g), i, j;
    if (SS__PDISK_CELL(gr, cx, cy)[0] != SS__PDISK_EMPTY(cx)) return 1;
    for (j = j0; j <= j1; ++j)
        for (i = i0; i <= i1; ++i) {
            const uint32_t *c = SS__PDISK_CELL(gr, i, j);
            if (c[0] != SS__PDISK_EMPTY(i) && ss__pdisk_covers(gr, c[0], c[1], x0, y0, x1, y1))
                return 1;
        }
    return 0;
}

/* Fixed-point radius of a double radius: ceil(radius 2^32) (exact). Returns SS_OK, SS_ERR_ARG
   (not in (0, 0.5), NaN; tested on the bits, so -ffast-math cannot drop the test) or
   SS_ERR_TOO_LARGE (below 2^-14). */
static int ss__pdisk_radius_check(double radius, uint32_t *d)
{
    double s;
#if SS__DOUBLE32
    uint32_t bits; /* a 32-bit double has float's layout */
    SS__COPY(&bits, &radius, sizeof bits);
    *d = 0;
    if ((bits >> 31) || ((bits >> 23) & 0xffu) == 0xffu || bits == 0) return SS_ERR_ARG;
#else
    uint64_t bits;
    SS__COPY(&bits, &radius, sizeof bits);
    *d = 0;
    if ((bits >> 63) || ((bits >> 52) & 0x7ffu) == 0x7ffu || bits == 0) return SS_ERR_ARG;
#endif
    if (!(radius < 0.5)) return SS_ERR_ARG;
    s = radius * 4294967296.0; /* exact: a power of two */
    if (s < (double)SS__PDISK_DMIN) return SS_ERR_TOO_LARGE;
    *d = (double)(uint32_t)s < s ? (uint32_t)s + 1u : (uint32_t)s;
    return SS_OK;
}

static uint32_t ss__pdisk_radius_fixed(double radius)
{
    uint32_t d;
    return ss__pdisk_radius_check(radius, &d) == SS_OK ? d : 0;
}

/* ---- Poisson disk by dart throwing --------------------------------------------------------- */

/* Rectangles [x0,x1] x [y0,y1] (inclusive) still possibly uncovered, in phase 2. */
typedef struct ss__pdisk_rect {
    uint32_t x0, y0, x1, y1;
} ss__pdisk_rect;

#define SS__PDISK_PHASE1_DARTS 1u /* darts per grid cell in phase 1 */
#define SS__PDISK_PHASE2_DARTS 1u /* darts per remaining rectangle at each later level */
/* The work block, in bytes per grid cell: phase 1's free-cell list (4) in the first part,
   then phase 2's lists of rectangles (8 bytes each) and their split masks (1) alternating
   between the two parts. Measured at n = 10^3 .. 2^20: 0.65 free cells per grid cell after
   phase 1, 0.83 rectangles per cell at the first level of phase 2 (7.3 bytes a cell with
   the masks), 0.47 at the second (4.6 bytes); a level that does not fit gets its own block. */
#define SS__PDISK_WORK_A 5u
#define SS__PDISK_WORK_B 9u

/* The upper end of the rectangle of phase-2 level lev that starts at u, in the cell span
   [a, b] of one axis: the split below halved the span lev times (the lower part
   [a, a + (b - a) / 2]; a span of one lattice point is not split). So a rectangle is stored
   as its lower corner alone. */
SS__INLINE uint32_t ss__pdisk_span_end(uint32_t a, uint32_t b, uint32_t u, uint32_t lev)
{
    while (lev-- && b > a) {
        uint32_t m = a + (b - a) / 2u;
        if (u > m) a = m + 1u;
        else b = m;
    }
    return b;
}

/* The rectangle of level lev (0: the whole cell) whose lower corner is (x0, y0). */
static ss__pdisk_rect ss__pdisk_rect_at(const ss__pdisk_grid *gr, uint32_t x0, uint32_t y0, uint32_t lev)
{
    ss__pdisk_rect r;
    uint32_t cx = ss__pdisk_cell_of(x0, gr->g), cy = ss__pdisk_cell_of(y0, gr->g);
    r.x0 = x0;
    r.y0 = y0;
    r.x1 = ss__pdisk_span_end((uint32_t)gr->lo[cx], (uint32_t)(gr->lo[cx + 1u] - 1u), x0, lev);
    r.y1 = ss__pdisk_span_end((uint32_t)gr->lo[cy], (uint32_t)(gr->lo[cy + 1u] - 1u), y0, lev);
    return r;
}

/* The children of r (in four, or two along a side of one lattice point, or r itself) in the
   order b (y) outer, a (x) inner; returns how many. */
static uint32_t ss__pdisk_children(ss__pdisk_rect r, ss__pdisk_rect *q)
{
    uint32_t xm = r.x0 + (r.x1 - r.x0) / 2u, ym = r.y0 + (r.y1 - r.y0) / 2u;
    uint32_t a, b, k = 0, na = r.x1 > r.x0 ? 2u : 1u, nb = r.y1 > r.y0 ? 2u : 1u;
    for (b = 0; b < nb; ++b)
        for (a = 0; a < na; ++a, ++k) {
            q[k].x0 = na == 1u ? r.x0 : (a ? xm + 1u : r.x0);
            q[k].x1 = na == 1u ? r.x1 : (a ? r.x1 : xm);
            q[k].y0 = nb == 1u ? r.y0 : (b ? ym + 1u : r.y0);
            q[k].y1 = nb == 1u ? r.y1 : (b ? r.y1 : ym);
        }
    return k;
}

/* Bit k set: child k of r is not covered by one point (ss__pdisk_covered of each child). The
   points that can cover a child are gathered once for r: all of them lie in the at most
   5 x 5 cells around r's cell (a cell is at least d / sqrt(2) wide). */
static unsigned ss__pdisk_split_mask(const ss__pdisk_grid *gr, ss__pdisk_rect r)
{
    ss__pdisk_rect q[4];
    uint32_t g = gr->g, d = gr->d, px[25], py[25], np = 0, i, j, k, nq = ss__pdisk_children(r, q);
    uint32_t cx = ss__pdisk_cell_of(r.x0, g), cy = ss__pdisk_cell_of(r.y0, g);
    uint32_t i0 = ss__pdisk_cell_of(r.x0 >= d ? r.x0 - d + 1u : 0, g);
    uint32_t i1 = ss__pdisk_cell_of(r.x1 <= 0xffffffffu - d ? r.x1 + d - 1u : 0xffffffffu, g);
    uint32_t j0 = ss__pdisk_cell_of(r.y0 >= d ? r.y0 - d + 1u : 0, g);
    uint32_t j1 = ss__pdisk_cell_of(r.y1 <= 0xffffffffu - d ? r.y1 + d - 1u : 0xffffffffu, g);
    unsigned mask = 0;
    if (SS__PDISK_CELL(gr, cx, cy)[0] != SS__PDISK_EMPTY(cx)) return 0; /* its own point covers it */
    if (i1 - i0 >= 5u || j1 - j0 >= 5u) { /* not for any radius; kept for safety */
        for (k = 0; k < nq; ++k)
            if (!ss__pdisk_covered(gr, q[k].x0, q[k].y0, q[k].x1, q[k].y1)) mask |= (unsigned)((uint32_t)1 << k);
        return mask;
    }
    for (j = j0; j <= j1; ++j)
        for (i = i0; i <= i1; ++i) {
            const uint32_t *c = SS__PDISK_CELL(gr, i, j);
            if (c[0] != SS__PDISK_EMPTY(i)) {
                px[np] = c[0];
                py[np++] = c[1];
            }
        }
    for (k = 0; k < nq; ++k) {
        for (i = 0; i < np; ++i)
            if (ss__pdisk_covers(gr, px[i], py[i], q[k].x0, q[k].y0, q[k].x1, q[k].y1)) break;
        if (i == np) mask |= (unsigned)((uint32_t)1 << k);
    }
    return mask;
}

/* A hint to the cache (no effect on any result): the 5 x 5 cells around cell (cx, cy), which
   a dart or a split there reads. */
SS__INLINE void ss__pdisk_prefetch_cell(const ss__pdisk_grid *gr, uint32_t cx, uint32_t cy)
{
    uint32_t j;
    for (j = cy - 2u; j != cy + 3u; ++j) { /* rows -2 .. g + 1 exist (the border) */
        SS__PDISK_PREFETCH(SS__PDISK_CELL(gr, cx - 2u, j));
        SS__PDISK_PREFETCH(SS__PDISK_CELL(gr, cx + 2u, j) + 1);
    }
}

/* Random stream: dim 0 of the seed, read in order (cell choice, x, y for every dart). The
   darts' cells are random, so each dart would wait for memory: the loops look ahead in the
   stream (it is a counter-based hash) and ask the cache for the list entry of the dart two
   ahead and the grid cells of the next one.
   Memory: the grid (8 bytes a cell) and one work block of 14 bytes a cell, both taken
   before the first dart (so a size beyond the memory fails at once); about 2.9 cells a
   point at ss_generate's radius, so 63 bytes a point. A level whose rectangles outgrow the
   work block takes blocks of its own. With an arena (ar: the renderer sampler's memory from
   init, ss__poisson_scratch_size) every block comes from it, and a level whose blocks it
   cannot hold ends the set there: every point kept (each still d from the others), the set
   no longer maximal. */
static int ss__pdisk_darts(uint32_t seed, uint32_t d, uint32_t cap, int truncate, void *xy,
                           ss__arena *ar)
{
    ss__pdisk_grid gr;
    ss__pdisk_rng rng;
    unsigned char *work = NULL, *part[2], *own = NULL;
    size_t cells, size[2], nr, t, darts;
    uint32_t *fl, *list, nfree, g, j, lev;
    int res = ss__pdisk_grid_init(&gr, d, cap, xy, ar), in;
    if (res < 0) return res;
    g = gr.g;
    cells = (size_t)g * g;
    if (cells > ((size_t)-1 - 3u) / (SS__PDISK_WORK_A + SS__PDISK_WORK_B)) {
        ss__pdisk_grid_free(&gr, ar);
        return SS_ERR_TOO_LARGE;
    }
    /* the second part holds words too: it starts 4-byte aligned (Cortex-M0 faults otherwise) */
    size[0] = (cells * SS__PDISK_WORK_A + 3u) & ~(size_t)3;
    size[1] = cells * SS__PDISK_WORK_B;
    work = (unsigned char *)ss__aalloc(ar, size[0] + size[1]);
    if (!work) {
        ss__pdisk_grid_free(&gr, ar);
        return SS_ERR_NOMEM;
    }
    part[0] = work;
    part[1] = work + size[0];
    ss__pdisk_rng_init(&rng, seed, 0);
    /* Phase 1: darts at uniformly chosen free cells (swap-remove when a point lands or one
       point covers the cell). Cells are packed as cy << 16 | cx (g <= 2^15). */
    fl = (uint32_t *)(void *)part[0];
    nfree = 0;
    for (j = 0; j < g; ++j) {
        uint32_t i;
        for (i = 0; i < g; ++i) fl[nfree++] = (j << 16) | i;
    }
    darts = (size_t)nfree * SS__PDISK_PHASE1_DARTS;
    while (nfree && darts--) {
        uint32_t c1 = fl[ss__scale(ss__rand(rng.key, rng.i + 3u), nfree)], jj, c, cx, cy, x, y, hx, hy;
        uint64_t xl, yl;
        SS__PDISK_PREFETCH(fl + ss__scale(ss__rand(rng.key, rng.i + 6u), nfree));
        ss__pdisk_prefetch_cell(&gr, c1 & 0xffffu, c1 >> 16);
        jj = ss__scale(ss__pdisk_next(&rng), nfree);
        c = fl[jj];
        cx = c & 0xffffu;
        cy = c >> 16;
        xl = gr.lo[cx];
        yl = gr.lo[cy];
        x = (uint32_t)(xl + (((uint64_t)ss__pdisk_next(&rng) * (gr.lo[cx + 1u] - xl)) >> 32));
        y = (uint32_t)(yl + (((uint64_t)ss__pdisk_next(&rng) * (gr.lo[cy + 1u] - yl)) >> 32));
        if (!ss__pdisk_hit(&gr, x, y, &hx, &hy)) {
            if (ss__pdisk_add(&gr, x, y)) goto full;
            fl[jj] = fl[--nfree];
        } else if (ss__pdisk_covers(&gr, hx, hy, (uint32_t)xl, (uint32_t)yl,
                                 (uint32_t)(gr.lo[cx + 1u] - 1u), (uint32_t)(gr.lo[cy + 1u] - 1u))) {
            fl[jj] = fl[--nfree];
        }
    }
    /* Phase 2 (Ebeida et al. 2011 style): split every rectangle left in four, keep the
       children no single point covers, throw darts at uniformly chosen children; repeat until
       none is left. A 1 x 1 rectangle is one lattice point: either covered or a dart there
       lands, so the loop ends with every lattice point of [0, 2^32)^2 within d of the set.
       The free cells are level 0; a rectangle of level lev >= 1 is its lower corner (two
       words), its upper corner found by ss__pdisk_rect_at. Each split first records a mask of
       the uncovered children of every parent (at the end of the part the children go to),
       then writes the children, in the same order as one pass would. */
    nr = nfree;
    list = fl;
    in = 0; /* the part that holds the parents (-1: their own block) */
    for (lev = 0; nr; ++lev) {
        int to = in == 1 ? 0 : 1;
        unsigned char *mask, *dst = part[to], *blk = NULL;
        size_t nn = 0, k, room;
        uint32_t *kids;
        if (nr > size[to]) { /* the masks themselves do not fit: a block of their own */
            blk = (unsigned char *)ss__aalloc(ar, nr);
            if (!blk) {
                if (ar) break; /* the arena's set ends here (see above) */
                res = SS_ERR_NOMEM;
                goto done;
            }
            mask = blk;
            room = size[to];
        } else {
            mask = dst + size[to] - nr;
            room = size[to] - nr;
        }
        for (t = 0; t < nr; ++t) {
            ss__pdisk_rect r = lev ? ss__pdisk_rect_at(&gr, list[2u * t], list[2u * t + 1u], lev)
                                : ss__pdisk_rect_at(&gr, (uint32_t)gr.lo[list[t] & 0xffffu],
                                                 (uint32_t)gr.lo[list[t] >> 16], 0);
            unsigned m;
            if (t + 4u < nr) { /* the cells of the parent four ahead */
                if (lev) ss__pdisk_prefetch_cell(&gr, ss__pdisk_cell_of(list[2u * (t + 4u)], g),
                                              ss__pdisk_cell_of(list[2u * (t + 4u) + 1u], g));
                else ss__pdisk_prefetch_cell(&gr, list[t + 4u] & 0xffffu, list[t + 4u] >> 16);
            }
            m = ss__pdisk_split_mask(&gr, r);
            mask[t] = (unsigned char)m;
            nn += (m & 1u) + ((m >> 1) & 1u) + ((m >> 2) & 1u) + (m >> 3);
        }
        /* the children are written from the start of dst; they must end before the masks */
        if (nn * 8u > room) {
            unsigned char *nb = (unsigned char *)ss__aalloc(ar, nn * 8u);
            if (!nb) {
                ss__afree(ar, blk);
                if (ar) break;
                res = SS_ERR_NOMEM;
                goto done;
            }
            dst = nb;
            to = -1;
        }
        kids = (uint32_t *)(void *)dst;
        for (t = 0, k = 0; t < nr; ++t) {
            ss__pdisk_rect r, q[4];
            uint32_t nq, c;
            if (!mask[t]) continue;
            r = lev ? ss__pdisk_rect_at(&gr, list[2u * t], list[2u * t + 1u], lev)
                    : ss__pdisk_rect_at(&gr, (uint32_t)gr.lo[list[t] & 0xffffu],
                                     (uint32_t)gr.lo[list[t] >> 16], 0);
            nq = ss__pdisk_children(r, q);
            for (c = 0; c < nq; ++c)
                if ((uint32_t)mask[t] & ((uint32_t)1 << c)) {
                    kids[2u * k] = q[c].x0;
                    kids[2u * k + 1u] = q[c].y0;
                    ++k;
                }
        }
        ss__afree(ar, blk);
        ss__afree(ar, own); /* the parents' own block, if they had one */
        own = to < 0 ? dst : NULL;
        list = kids;
        in = to;
        nr = nn;
        /* darts at uniformly chosen children of this level (lev + 1) */
        darts = nr * SS__PDISK_PHASE2_DARTS;
        while (nr && darts--) {
            size_t jj, j1 = (size_t)ss__scale(ss__rand(rng.key, rng.i + 3u), (uint32_t)nr);
            ss__pdisk_rect r;
            uint32_t x, y, hx, hy;
            int gone = 0;
            SS__PDISK_PREFETCH(list + 2u * ss__scale(ss__rand(rng.key, rng.i + 6u), (uint32_t)nr));
            ss__pdisk_prefetch_cell(&gr, ss__pdisk_cell_of(list[2u * j1], g), ss__pdisk_cell_of(list[2u * j1 + 1u], g));
            jj = (size_t)ss__scale(ss__pdisk_next(&rng), (uint32_t)nr);
            r = ss__pdisk_rect_at(&gr, list[2u * jj], list[2u * jj + 1u], lev + 1u);
            x = r.x0 + (uint32_t)(((uint64_t)ss__pdisk_next(&rng) * ((uint64_t)r.x1 - r.x0 + 1u)) >> 32);
            y = r.y0 + (uint32_t)(((uint64_t)ss__pdisk_next(&rng) * ((uint64_t)r.y1 - r.y0 + 1u)) >> 32);
            if (!ss__pdisk_hit(&gr, x, y, &hx, &hy)) {
                if (ss__pdisk_add(&gr, x, y)) goto full;
                gone = 1;
            } else if (ss__pdisk_covers(&gr, hx, hy, r.x0, r.y0, r.x1, r.y1)) {
                gone = 1;
            }
            if (gone) {
                --nr;
                list[2u * jj] = list[2u * nr];
                list[2u * jj + 1u] = list[2u * nr + 1u];
            }
        }
    }
    res = (int)gr.count;
    goto done;
full:
    res = truncate ? (int)gr.count : SS_ERR_TOO_LARGE;
done:
    ss__afree(ar, own);
    ss__afree(ar, work);
    ss__pdisk_grid_free(&gr, ar);
    return res;
}

/* ---- Bridson ------------------------------------------------------------------------------- */

/* sin(2 pi i / 1024) 2^30, rounded, i = 0 .. 256 (a quarter turn; the rest by symmetry). */
static const SS__ROM uint32_t ss__pdisk_sin[257] = {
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
SS__INLINE int64_t ss__pdisk_polar(uint32_t a, uint32_t rr)
{
    uint32_t q = (a >> 8) & 3u, i = a & 255u;
    uint64_t t = q & 1u ? ss__pdisk_sin[256u - i] : ss__pdisk_sin[i];
    int64_t m = (int64_t)(((uint64_t)rr * t + ((uint64_t)1 << 29)) >> 30);
    return q & 2u ? -m : m;
}

#define SS__PDISK_EPS_SHIFT 10u /* candidates at distance d (1 + 2^-10) + 1 */
#define SS__PDISK_OFS_MIN 2048u /* the least active-list capacity that tabulates the offsets */

/* ---- one active point's candidates: the grid walk, the gathered neighbours ------------------
   Only a point closer than d + rr to the active point P can stop one of its candidates (each
   lies rr from P). Where the grid has at least 20 cells a side, a cell is wider than
   0.67 d, so all such points lie in the 7 x 7 cells around P's: they are gathered once, and
   the candidates are tested against them and against P's children added so far (at most 6:
   they are rr from P and d apart), instead of walking the grid for every candidate. The
   decisions are the exact tests of the grid walk, so the set is the same. */
typedef struct ss__bri {
    ss__pdisk_grid *gr;
    const int64_t *ofs;     /* the candidates' offsets at all 1024 angles, or NULL */
    uint32_t *act, nact;    /* the active list */
    uint32_t kc, sq, sr;    /* candidates per point; the angle step floor(1024 / k), its rest */
    uint32_t rr, hx, hy;    /* the candidates' distance; the point that stopped the last one */
    uint32_t s, tn, tf, tr; /* the AVX2 prefilter's unit 2^s and thresholds */
    uint32_t tail[16], tn8; /* the small sets' AVX2 path: the points past the last 8 in the output
                               (tn8 of them), the rest of the 8 the first point again */
} ss__bri;

/* The offset of the candidate at angle a: from the table, or computed (the same integers). */
SS__INLINE void ss__bri_offset(const ss__bri *b, uint32_t a, int64_t *ox, int64_t *oy)
{
    *ox = b->ofs ? b->ofs[2u * a] : ss__pdisk_polar(a + 256u, b->rr);
    *oy = b->ofs ? b->ofs[2u * a + 1u] : ss__pdisk_polar(a, b->rr);
}

/* Adds the candidate (cx, cy): to the set, to the active list. 1 when the buffer is full. */
SS__INLINE int ss__bri_take(ss__bri *b, int64_t cx, int64_t cy)
{
    if (ss__pdisk_add(b->gr, (uint32_t)cx, (uint32_t)cy)) return 1;
    b->act[2u * (size_t)b->nact] = (uint32_t)cx; /* nact < count <= amax */
    b->act[2u * (size_t)b->nact + 1u] = (uint32_t)cy;
    b->nact++;
    return 0;
}

/* The next candidate's step floor(t 1024 / k) from the last one's (st, and its rest srem). */
SS__INLINE void ss__bri_next(const ss__bri *b, uint32_t *st, uint32_t *srem)
{
    *st += b->sq;
    *srem += b->sr;
    if (*srem >= b->kc) {
        *srem -= b->kc;
        ++*st;
    }
}

/* 1 when (cx, cy) lies outside [0, 2^32)^2 (a macro, so that the walk branches on the plain
   condition: GCC -Os for Cortex-M made a function's returned value into a longer loop) */
#define SS__BRI_OUT(cx, cy) ((cx) < 0 || (cy) < 0 || (cx) > (int64_t)0xffffffffu || (cy) > (int64_t)0xffffffffu)

/* The grid walk: each candidate tested on the grid (ss__pdisk_hit), the point that stopped
   the last candidate first. Returns 1 when the buffer is full. */
SS__STEP int ss__bri_walk(ss__bri *b, ss__pdisk_grid *gr, uint32_t px, uint32_t py, uint32_t a0)
{
    /* the last rival in locals (the stores of a new point could alias it, for all the compiler
       knows), the grid the caller's own */
    uint32_t t, st = 0, srem = 0, hx = b->hx, hy = b->hy;
    uint64_t d2 = gr->d2;
    int full = 0;
    for (t = 0; t < b->kc && !full; ++t, ss__bri_next(b, &st, &srem)) {
        int64_t ox, oy, cx, cy;
        ss__bri_offset(b, (a0 + st) & 1023u, &ox, &oy);
        cx = (int64_t)px + ox;
        cy = (int64_t)py + oy;
        if (SS__BRI_OUT(cx, cy)) continue;
        if (ss__pdisk_near(ss__pdisk_absdiff((uint32_t)cx, hx), ss__pdisk_absdiff((uint32_t)cy, hy), d2)) continue;
        if (ss__pdisk_hit(gr, (uint32_t)cx, (uint32_t)cy, &hx, &hy)) continue;
        full = ss__bri_take(b, cx, cy);
        hx = (uint32_t)cx; /* the next candidate's nearest rival */
        hy = (uint32_t)cy;
    }
    b->hx = hx;
    b->hy = hy;
    return full;
}

#if SS__WIDE
/* The gathered neighbours, portable: their offsets from P in 32-bit integers (|offset| < 4
   cells < 2^31), every test exact in 64 bits, the one that stopped the last candidate first.
   Only on 64-bit targets: with 32-bit registers its 64-bit products cost more than the grid
   walk saves. Returns 1 when the buffer is full. */
static int ss__bri_expand(ss__bri *b, uint32_t px, uint32_t py, uint32_t a0)
{
    ss__pdisk_grid *gr = b->gr;
    int32_t nbx[56], nby[56]; /* 49 cells and 6 children at the most */
    uint32_t nn = 0, hi = 0, t, st = 0, srem = 0, g = gr->g;
    int32_t i0 = (int32_t)ss__pdisk_cell_of(px, g) - 3, j0 = (int32_t)ss__pdisk_cell_of(py, g) - 3;
    int32_t i1 = i0 + 6, j1 = j0 + 6, i, j;
    uint64_t d2 = gr->d2;
    if (i0 < -2) i0 = -2; /* the grid's border: 2 empty cells */
    if (j0 < -2) j0 = -2;
    if (i1 > (int32_t)g + 1) i1 = (int32_t)g + 1;
    if (j1 > (int32_t)g + 1) j1 = (int32_t)g + 1;
    for (j = j0; j <= j1; ++j) {
        const uint32_t *row = SS__PDISK_CELL(gr, 0u, (uint32_t)j);
        for (i = i0; i <= i1; ++i) {
            uint32_t qx = row[2 * i], qy = row[2 * i + 1];
            nbx[nn] = (int32_t)(qx - px); /* kept only when the cell holds a point */
            nby[nn] = (int32_t)(qy - py);
            nn += qx != SS__PDISK_EMPTY((uint32_t)i);
        }
    }
    for (t = 0; t < b->kc; ++t, ss__bri_next(b, &st, &srem)) {
        uint32_t m;
        int64_t ox, oy;
        int stop = 0;
        ss__bri_offset(b, (a0 + st) & 1023u, &ox, &oy);
        if (SS__BRI_OUT((int64_t)px + ox, (int64_t)py + oy)) continue;
        for (m = 0; m < nn && !stop; ++m) {
            uint32_t k = m + hi < nn ? m + hi : m + hi - nn;
            int64_t ex = nbx[k] - ox, ey = nby[k] - oy;
            if ((uint64_t)(ex * ex + ey * ey) < d2) {
                stop = 1;
                hi = k;
            }
        }
        if (stop) continue;
        if (ss__bri_take(b, (int64_t)px + ox, (int64_t)py + oy)) return 1;
        nbx[nn] = (int32_t)ox; /* a child is a neighbour of the candidates after it */
        nby[nn] = (int32_t)oy;
        hi = nn++;
    }
    return 0;
}
#endif

#if SS__X86_AVX2
/* The test-only hook of the AVX2 prefilters below: by default nothing happens. */
#ifndef STRATSAMP_TEST_BRIDSON_EXACT
#define STRATSAMP_TEST_BRIDSON_EXACT() ((void)0)
#endif

/* For each 8-bit mask: its set lanes in order, 3 bits each, and from bit 24 their count. */
static const uint32_t ss__bri_pack[256] = {
    0x0000000u, 0x1000000u, 0x1000001u, 0x2000008u, 0x1000002u, 0x2000010u, 0x2000011u, 0x3000088u,
    0x1000003u, 0x2000018u, 0x2000019u, 0x30000c8u, 0x200001au, 0x30000d0u, 0x30000d1u, 0x4000688u,
    0x1000004u, 0x2000020u, 0x2000021u, 0x3000108u, 0x2000022u, 0x3000110u, 0x3000111u, 0x4000888u,
    0x2000023u, 0x3000118u, 0x3000119u, 0x40008c8u, 0x300011au, 0x40008d0u, 0x40008d1u, 0x5004688u,
    0x1000005u, 0x2000028u, 0x2000029u, 0x3000148u, 0x200002au, 0x3000150u, 0x3000151u, 0x4000a88u,
    0x200002bu, 0x3000158u, 0x3000159u, 0x4000ac8u, 0x300015au, 0x4000ad0u, 0x4000ad1u, 0x5005688u,
    0x200002cu, 0x3000160u, 0x3000161u, 0x4000b08u, 0x3000162u, 0x4000b10u, 0x4000b11u, 0x5005888u,
    0x3000163u, 0x4000b18u, 0x4000b19u, 0x50058c8u, 0x4000b1au, 0x50058d0u, 0x50058d1u, 0x602c688u,
    0x1000006u, 0x2000030u, 0x2000031u, 0x3000188u, 0x2000032u, 0x3000190u, 0x3000191u, 0x4000c88u,
    0x2000033u, 0x3000198u, 0x3000199u, 0x4000cc8u, 0x300019au, 0x4000cd0u, 0x4000cd1u, 0x5006688u,
    0x2000034u, 0x30001a0u, 0x30001a1u, 0x4000d08u, 0x30001a2u, 0x4000d10u, 0x4000d11u, 0x5006888u,
    0x30001a3u, 0x4000d18u, 0x4000d19u, 0x50068c8u, 0x4000d1au, 0x50068d0u, 0x50068d1u, 0x6034688u,
    0x2000035u, 0x30001a8u, 0x30001a9u, 0x4000d48u, 0x30001aau, 0x4000d50u, 0x4000d51u, 0x5006a88u,
    0x30001abu, 0x4000d58u, 0x4000d59u, 0x5006ac8u, 0x4000d5au, 0x5006ad0u, 0x5006ad1u, 0x6035688u,
    0x30001acu, 0x4000d60u, 0x4000d61u, 0x5006b08u, 0x4000d62u, 0x5006b10u, 0x5006b11u, 0x6035888u,
    0x4000d63u, 0x5006b18u, 0x5006b19u, 0x60358c8u, 0x5006b1au, 0x60358d0u, 0x60358d1u, 0x71ac688u,
    0x1000007u, 0x2000038u, 0x2000039u, 0x30001c8u, 0x200003au, 0x30001d0u, 0x30001d1u, 0x4000e88u,
    0x200003bu, 0x30001d8u, 0x30001d9u, 0x4000ec8u, 0x30001dau, 0x4000ed0u, 0x4000ed1u, 0x5007688u,
    0x200003cu, 0x30001e0u, 0x30001e1u, 0x4000f08u, 0x30001e2u, 0x4000f10u, 0x4000f11u, 0x5007888u,
    0x30001e3u, 0x4000f18u, 0x4000f19u, 0x50078c8u, 0x4000f1au, 0x50078d0u, 0x50078d1u, 0x603c688u,
    0x200003du, 0x30001e8u, 0x30001e9u, 0x4000f48u, 0x30001eau, 0x4000f50u, 0x4000f51u, 0x5007a88u,
    0x30001ebu, 0x4000f58u, 0x4000f59u, 0x5007ac8u, 0x4000f5au, 0x5007ad0u, 0x5007ad1u, 0x603d688u,
    0x30001ecu, 0x4000f60u, 0x4000f61u, 0x5007b08u, 0x4000f62u, 0x5007b10u, 0x5007b11u, 0x603d888u,
    0x4000f63u, 0x5007b18u, 0x5007b19u, 0x603d8c8u, 0x5007b1au, 0x603d8d0u, 0x603d8d1u, 0x71ec688u,
    0x200003eu, 0x30001f0u, 0x30001f1u, 0x4000f88u, 0x30001f2u, 0x4000f90u, 0x4000f91u, 0x5007c88u,
    0x30001f3u, 0x4000f98u, 0x4000f99u, 0x5007cc8u, 0x4000f9au, 0x5007cd0u, 0x5007cd1u, 0x603e688u,
    0x30001f4u, 0x4000fa0u, 0x4000fa1u, 0x5007d08u, 0x4000fa2u, 0x5007d10u, 0x5007d11u, 0x603e888u,
    0x4000fa3u, 0x5007d18u, 0x5007d19u, 0x603e8c8u, 0x5007d1au, 0x603e8d0u, 0x603e8d1u, 0x71f4688u,
    0x30001f5u, 0x4000fa8u, 0x4000fa9u, 0x5007d48u, 0x4000faau, 0x5007d50u, 0x5007d51u, 0x603ea88u,
    0x4000fabu, 0x5007d58u, 0x5007d59u, 0x603eac8u, 0x5007d5au, 0x603ead0u, 0x603ead1u, 0x71f5688u,
    0x4000facu, 0x5007d60u, 0x5007d61u, 0x603eb08u, 0x5007d62u, 0x603eb10u, 0x603eb11u, 0x71f5888u,
    0x5007d63u, 0x603eb18u, 0x603eb19u, 0x71f58c8u, 0x603eb1au, 0x71f58d0u, 0x71f58d1u, 0x8fac688u};

/* The gathered neighbours with an AVX2 prefilter in 16 bits, 8 neighbours a step. Offsets
   from P floored to units of 2^s, with D = d / 2^s in [2^11, 2^12), packed as 16-bit pairs
   (|q| below 2^15: the cells read lie within 6 cells of P's), so that _mm256_madd_epi16
   gives 8 squared distances E of a candidate. Each axis's flooring moves it by less than one
   unit, so the true distance lies within sqrt(2) units of sqrt(E): E < tn = (floor(D) - 2)^2
   is surely closer than d, E >= tf = (ceil(D) + 2)^2 surely not, and a candidate with some
   E between them (rare) gets the grid walk's exact test. The neighbours kept are those
   within sqrt(tr) of P (d + rr, widened the same way), packed by ss__bri_pack; children are
   tested exactly. Returns 1 when the buffer is full. */
SS__AVX2 static int ss__bri_expand_avx2(ss__bri *b, uint32_t px, uint32_t py, uint32_t a0)
{
    ss__pdisk_grid *gr = b->gr;
    uint32_t nb[64], g = gr->g, k = 0, t, st = 0, srem = 0, nk = 0, hx, hy, j, nv;
    int64_t kx[7], ky[7];
    int32_t c0 = (int32_t)ss__pdisk_cell_of(px, g) - 3, r0 = (int32_t)ss__pdisk_cell_of(py, g) - 3;
    uint64_t d2 = gr->d2;
    const __m128i sh = _mm_cvtsi32_si128((int)b->s);
    const __m256i vfar = _mm256_set1_epi32(0x5000), zero = _mm256_setzero_si256();
    const __m256i trv = _mm256_set1_epi32((int)b->tr), tnv = _mm256_set1_epi32((int)b->tn);
    const __m256i tfv = _mm256_set1_epi32((int)b->tf), seven = _mm256_set1_epi32(7);
    const __m256i sft = _mm256_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21);
    const __m256i pv = _mm256_setr_epi32((int)px, (int)py, (int)px, (int)py, (int)px, (int)py, (int)px, (int)py);
    __m256i eva, evb;
    /* 7 rows of 8 cells around P's, inside the bordered grid */
    if (c0 < -2) c0 = -2;
    if (c0 > (int32_t)g - 6) c0 = (int32_t)g - 6;
    if (r0 < -2) r0 = -2;
    if (r0 > (int32_t)g - 5) r0 = (int32_t)g - 5;
    /* the x an empty cell holds: 2^32 - 1 in column 0, else 0 */
    eva = _mm256_cmpeq_epi32(_mm256_add_epi32(_mm256_set1_epi32(c0), _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3)), zero);
    evb = _mm256_cmpeq_epi32(_mm256_add_epi32(_mm256_set1_epi32(c0), _mm256_setr_epi32(4, 4, 5, 5, 6, 6, 7, 7)), zero);
    for (j = 0; j < 7u; ++j) {
        const uint32_t *row = SS__PDISK_CELL(gr, (uint32_t)c0, (uint32_t)(r0 + (int32_t)j));
        __m256i va = _mm256_loadu_si256((const __m256i *)(const void *)row);
        __m256i vb = _mm256_loadu_si256((const __m256i *)(const void *)(row + 8));
        __m256i ema = _mm256_shuffle_epi32(_mm256_cmpeq_epi32(va, eva), 0xA0); /* x's answer on x and y */
        __m256i emb = _mm256_shuffle_epi32(_mm256_cmpeq_epi32(vb, evb), 0xA0);
        __m256i q, e, keep, idx;
        uint32_t m, lm;
        va = _mm256_blendv_epi8(_mm256_sra_epi32(_mm256_sub_epi32(va, pv), sh), vfar, ema);
        vb = _mm256_blendv_epi8(_mm256_sra_epi32(_mm256_sub_epi32(vb, pv), sh), vfar, emb);
        q = _mm256_packs_epi32(va, vb); /* (qx, qy) 16-bit pairs of 8 cells */
        e = _mm256_madd_epi16(q, q);
        keep = _mm256_and_si256(_mm256_cmpgt_epi32(trv, e), _mm256_cmpgt_epi32(e, zero)); /* not P itself */
        m = (uint32_t)_mm256_movemask_ps(_mm256_castsi256_ps(keep));
        lm = ss__bri_pack[m];
        idx = _mm256_and_si256(_mm256_srlv_epi32(_mm256_set1_epi32((int)lm), sft), seven);
        _mm256_storeu_si256((__m256i *)(void *)(nb + k), _mm256_permutevar8x32_epi32(q, idx));
        k += lm >> 24;
    }
    _mm256_storeu_si256((__m256i *)(void *)(nb + k), _mm256_packs_epi32(vfar, vfar)); /* the last step's rest */
    nv = (k + 7u) >> 3;
    for (t = 0; t < b->kc; ++t, ss__bri_next(b, &st, &srem)) {
        uint32_t v, i, qx, qy;
        int64_t ox, oy, cx, cy;
        __m256i cv, nr = zero, am = zero;
        int stop = 0;
        ss__bri_offset(b, (a0 + st) & 1023u, &ox, &oy);
        cx = (int64_t)px + ox;
        cy = (int64_t)py + oy;
        if (SS__BRI_OUT(cx, cy)) continue;
        /* floor(o / 2^s) with no shift of a negative number (|o| < 2^30) */
        qx = ((uint32_t)(ox + 0x40000000) >> b->s) - (0x40000000u >> b->s);
        qy = ((uint32_t)(oy + 0x40000000) >> b->s) - (0x40000000u >> b->s);
        cv = _mm256_set1_epi32((int)((qx & 0xffffu) | (qy << 16)));
        for (v = 0; v < nv; ++v) {
            __m256i df = _mm256_sub_epi16(_mm256_loadu_si256((const __m256i *)(const void *)(nb + 8u * v)), cv);
            __m256i e = _mm256_madd_epi16(df, df);
            nr = _mm256_or_si256(nr, _mm256_cmpgt_epi32(tnv, e));
            am = _mm256_or_si256(am, _mm256_cmpgt_epi32(tfv, e));
        }
        if (!_mm256_testz_si256(nr, nr)) continue;
        for (i = 0; i < nk; ++i) {
            int64_t ex = kx[i] - ox, ey = ky[i] - oy;
            stop |= (uint64_t)(ex * ex + ey * ey) < d2;
        }
        if (stop) continue;
        if (!_mm256_testz_si256(am, am)) {
            STRATSAMP_TEST_BRIDSON_EXACT();
            if (ss__pdisk_hit(gr, (uint32_t)cx, (uint32_t)cy, &hx, &hy)) continue;
        }
        if (ss__bri_take(b, cx, cy)) return 1;
        kx[nk] = ox;
        ky[nk] = oy;
        nk += nk < 6u; /* at most 6 children: a seventh cannot be added */
    }
    return 0;
}

/* The small sets' tail: no point past the last full 8, every lane the first point */
static void ss__bri_tail_reset(ss__bri *b)
{
    uint32_t v;
    for (v = 0; v < 16u; ++v) b->tail[v] = ss__ld(b->gr->xy, v & 1u);
    b->tn8 = 0;
}

/* The small sets' AVX2 path (d >= 2^28 and at most 18 cells a side: at most 324 points):
   every candidate against every point of the set, 8 at a time, with the same 16-bit
   prefilter on the points' own coordinates floored to units of 2^s (s >= 17: below 2^15),
   read from the output in groups of 8 and from b->tail for the rest. The points it cannot
   decide (among them the children at 60 degrees, rr (1 + 2^-10) apart) get the exact test
   one by one; P itself (the only point with P's 16-bit pair) is skipped, being rr away.
   Returns 1 when the buffer is full. */
SS__AVX2 static int ss__bri_small_avx2(ss__bri *b, uint32_t px, uint32_t py, uint32_t a0)
{
    static const unsigned char lane_pt[8] = {0, 1, 4, 5, 2, 3, 6, 7}; /* _mm256_packs_epi32's order */
    ss__pdisk_grid *gr = b->gr;
    uint32_t t, st = 0, srem = 0;
    unsigned char amb[41]; /* per group of 8: the lanes to test exactly */
    const __m128i sh = _mm_cvtsi32_si128((int)b->s);
    const __m256i tnv = _mm256_set1_epi32((int)b->tn), tfv = _mm256_set1_epi32((int)b->tf);
    const __m256i pq = _mm256_set1_epi32((int)((px >> b->s) | ((py >> b->s) << 16)));
    for (t = 0; t < b->kc; ++t, ss__bri_next(b, &st, &srem)) {
        uint32_t v, nf = gr->count >> 3, any = 0;
        int64_t ox, oy, cx, cy;
        const unsigned char *w = (const unsigned char *)gr->xy;
        __m256i cv, nr = _mm256_setzero_si256();
        int stop = 0;
        ss__bri_offset(b, (a0 + st) & 1023u, &ox, &oy);
        cx = (int64_t)px + ox;
        cy = (int64_t)py + oy;
        if (SS__BRI_OUT(cx, cy)) continue;
        cv = _mm256_set1_epi32((int)(((uint32_t)cx >> b->s) | (((uint32_t)cy >> b->s) << 16)));
        for (v = 0; v <= nf; ++v, w += 64) { /* group nf: the tail */
            const unsigned char *src = v < nf ? w : (const unsigned char *)b->tail;
            __m256i q = _mm256_packs_epi32(_mm256_srl_epi32(_mm256_loadu_si256((const __m256i *)(const void *)src), sh),
                                           _mm256_srl_epi32(_mm256_loadu_si256((const __m256i *)(const void *)(src + 32)), sh));
            __m256i df = _mm256_sub_epi16(q, cv), e = _mm256_madd_epi16(df, df);
            nr = _mm256_or_si256(nr, _mm256_cmpgt_epi32(tnv, e));
            amb[v] = (unsigned char)_mm256_movemask_ps(
                _mm256_castsi256_ps(_mm256_andnot_si256(_mm256_cmpeq_epi32(q, pq), _mm256_cmpgt_epi32(tfv, e))));
            any |= amb[v];
        }
        if (!_mm256_testz_si256(nr, nr)) continue;
        for (v = 0; any && v <= nf && !stop; ++v) {
            uint32_t m = amb[v];
            while (m && !stop) {
                uint32_t i = lane_pt[ss__ctz32(m)], qx, qy;
                m &= m - 1u;
                if (v < nf) {
                    qx = ss__ld(gr->xy, 16u * (size_t)v + 2u * i);
                    qy = ss__ld(gr->xy, 16u * (size_t)v + 2u * i + 1u);
                } else {
                    qx = b->tail[2u * i];
                    qy = b->tail[2u * i + 1u];
                }
                STRATSAMP_TEST_BRIDSON_EXACT();
                stop = ss__pdisk_near(ss__pdisk_absdiff((uint32_t)cx, qx), ss__pdisk_absdiff((uint32_t)cy, qy), gr->d2);
            }
        }
        if (stop) continue;
        if (ss__bri_take(b, cx, cy)) return 1;
        b->tail[2u * b->tn8] = (uint32_t)cx;
        b->tail[2u * b->tn8 + 1u] = (uint32_t)cy;
        if (++b->tn8 == 8u) ss__bri_tail_reset(b); /* a full group of the output */
    }
    return 0;
}
#endif

/* Bridson's method with Roberts' candidates: an active point chosen uniformly at random from
   the active list is processed once: its k candidates lie on the circle of radius
   d (1 + 2^-10) + 1 around it, at the k equally spaced angles floor(j 1024 / k) / 1024 turns
   from a random start (1/1024 turn steps), tried in order; every candidate no point is
   closer than d to is added (and becomes active); then the point leaves the list.
   Random stream: dim 1 of the seed, read in order (first point x, y; then for every active
   point: the list choice, the start angle).
   level: 0 tests every candidate by the grid walk; 1 gathers each active point's neighbours
   where the grid allows on 64-bit targets (ss__bri_expand); 2 does so with the AVX2 prefilter where the CPU has
   it, and takes the small sets' AVX2 path. All give the same set (tested). */
static int ss__pdisk_bridson_at(uint32_t seed, uint32_t d, uint32_t kc, uint32_t cap, int truncate,
                                void *xy, ss__arena *ar, int level)
{
    ss__pdisk_grid gr;
    ss__pdisk_rng rng;
    ss__bri bb;
    uint32_t *act = NULL, amax, x, y, t, sb = 0, dl, dh, rh;
    int64_t *ofs = NULL; /* 1024 (dx, dy): the offsets at every angle, made once */
    int res = ss__pdisk_grid_init(&gr, d, cap, xy, ar), mode;
    if (res < 0) return res;
    amax = cap;
    if ((uint64_t)amax > (uint64_t)gr.g * gr.g) amax = gr.g * gr.g;
    act = (uint32_t *)ss__aalloc(ar, 2u * sizeof(uint32_t) * (uint64_t)amax); /* x, y pairs */
    if (!act) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    bb.gr = &gr;
    bb.act = act;
    bb.nact = 0;
    bb.kc = kc;
    bb.sq = 1024u / kc;
    bb.sr = 1024u % kc;
    bb.rr = d + (d >> SS__PDISK_EPS_SHIFT) + 1u; /* < 2^32: d < 2^31 */
    /* the AVX2 prefilter's unit 2^sb (d / 2^sb in [2^11, 2^12)) and thresholds */
    while ((d >> sb) >= 4096u) ++sb;
    dl = d >> sb;
    dh = (uint32_t)(((uint64_t)d + ((uint64_t)1 << sb) - 1u) >> sb);
    rh = (uint32_t)(((uint64_t)d + bb.rr + ((uint64_t)1 << sb) - 1u) >> sb);
    bb.s = sb;
    bb.tn = (dl - 2u) * (dl - 2u);
    bb.tf = (dh + 2u) * (dh + 2u);
    bb.tr = (rh + 2u) * (rh + 2u);
    /* the offsets of all 1024 angles in a table (16384 bytes) once the set is large enough for
       the table to be small beside the rest; below that each candidate computes its own (the
       same integers) */
    if (amax >= SS__PDISK_OFS_MIN) {
        ofs = (int64_t *)ss__aalloc(ar, 2048u * sizeof(int64_t));
        if (!ofs) {
            res = SS_ERR_NOMEM;
            goto done;
        }
        for (t = 0; t < 1024u; ++t) {
            ofs[2u * t] = ss__pdisk_polar(t + 256u, bb.rr);
            ofs[2u * t + 1u] = ss__pdisk_polar(t, bb.rr);
        }
    }
    bb.ofs = ofs;
#if SS__X86_AVX2
    if (level == 2 && !ss__avx2()) level = 1;
#else
    if (level == 2) level = 1;
#endif
    /* 0 the grid walk, 1 the gathered neighbours (a cell wider than 0.67 d: see above),
       2 with AVX2, 3 the small sets' AVX2 path: every coordinate over 2^s below 2^15, and
       up to 18 cells a side (about 130 points), past which the other paths cost less */
    mode = level == 0 || gr.g < 20u || (level == 1 && !SS__WIDE) ? 0 : level;
    if (level == 2 && sb >= 17u && gr.g <= 18u) mode = 3;
    (void)mode; /* (read only where a path besides the grid walk exists) */
    ss__pdisk_rng_init(&rng, seed, 1);
    x = ss__pdisk_next(&rng);
    y = ss__pdisk_next(&rng);
    bb.hx = x;
    bb.hy = y;
    if (ss__pdisk_add(&gr, x, y)) goto full;
    act[0] = x;
    act[1] = y;
    bb.nact = 1;
#if SS__X86_AVX2
    if (mode == 3) {
        ss__bri_tail_reset(&bb);
        bb.tn8 = 1; /* the first point, in lane 0 */
    }
#endif
    while (bb.nact) {
        uint32_t ja = ss__scale(ss__pdisk_next(&rng), bb.nact), a0 = ss__pdisk_next(&rng) >> 22;
        uint32_t px = act[2u * (size_t)ja], py = act[2u * (size_t)ja + 1u];
        int f;
        --bb.nact;
        act[2u * (size_t)ja] = act[2u * (size_t)bb.nact];
        act[2u * (size_t)ja + 1u] = act[2u * (size_t)bb.nact + 1u];
        ss__pdisk_prefetch_block(&gr, px, py);
#if SS__X86_AVX2
        if (mode == 3) f = ss__bri_small_avx2(&bb, px, py, a0);
        else if (mode == 2) f = ss__bri_expand_avx2(&bb, px, py, a0);
        else
#endif
#if SS__WIDE
        if (mode == 1) f = ss__bri_expand(&bb, px, py, a0);
        else
#endif
            f = ss__bri_walk(&bb, &gr, px, py, a0);
        if (f) goto full;
    }
    res = (int)gr.count;
    goto done;
full:
    res = truncate ? (int)gr.count : SS_ERR_TOO_LARGE;
done:
    ss__afree(ar, act);
    ss__afree(ar, ofs);
    ss__pdisk_grid_free(&gr, ar);
    return res;
}

static int ss__pdisk_bridson(uint32_t seed, uint32_t d, uint32_t kc, uint32_t cap, int truncate,
                             void *xy, ss__arena *ar)
{
    return ss__pdisk_bridson_at(seed, d, kc, cap, truncate, xy, ar, 2);
}

/* ---- the radius from a target count --------------------------------------------------------- */

/* A maximal set of radius d in [0,1)^2 has on average about a / d^2 + b / d points (a from the
   torus density, b the boundary excess), fitted by measurement; the spread of the count is
   about S sqrt(n). Constants times 2^12. ss_generate aims at n - 2 S sqrt(n) - 1, and if the
   set still comes out larger than n, grows the radius by 1/512 and tries again. */
#define SS__PDISK_POI_A 2852u /* a = 0.6962 (the torus density 0.6965 of maximal sets) */
#define SS__PDISK_POI_B 3892u /* b = 0.950 */
#define SS__PDISK_POI_S 1229u /* S = 0.30 */
#define SS__PDISK_BRI_A 3425u /* a = 0.8363 (k = 12) */
#define SS__PDISK_BRI_B 3457u /* b = 0.844 */
#define SS__PDISK_BRI_S 901u  /* S = 0.22 (above the measured spread) */
#define SS__PDISK_BRI_K 12u   /* ss_generate's candidates per active point */

static uint32_t ss__pdisk_target_radius(uint32_t n, uint64_t a, uint64_t b, uint64_t s)
{
    uint64_t margin = ((2u * s * ss__isqrt((uint64_t)n << 8)) >> 16) + 1u, m, sq, den, dd;
    if (n == 0 || n > SS__PDISK_NMAX) return 0;
    if ((uint64_t)n <= margin) return SS__PDISK_DMAX;
    m = n - margin;
    /* 1/d = (sqrt(b^2 + 4 a m) - b) / (2 a), all times 2^12: d 2^32 = 2^33 A / (S - B) */
    sq = ss__isqrt(b * b + 4u * a * (m << 12));
    if (sq <= b) return SS__PDISK_DMAX;
    den = sq - b;
    dd = (((uint64_t)a << 33) + den - 1u) / den;
    if (dd > SS__PDISK_DMAX) return SS__PDISK_DMAX;
    if (dd < SS__PDISK_DMIN) dd = SS__PDISK_DMIN;
    return (uint32_t)dd;
}

/* method 0: dart throwing, 1: Bridson with k = 12. At most n points: tries radii from the
   target upward; if even the largest radius (just below 1/2) gives more than n points (tiny
   n), the first n points of that set are kept. */
/* (ar: the working memory from that block, each try from its start; the first try takes
   the most, as each next one has a larger radius: ss__bridson_scratch_size,
   ss__poisson_scratch_size) */
static int ss__pdisk_gen_target(int method, uint32_t seed, uint32_t n, void *xy, const ss__arena *ar)
{
    uint32_t d = method ? ss__pdisk_target_radius(n, SS__PDISK_BRI_A, SS__PDISK_BRI_B, SS__PDISK_BRI_S)
                        : ss__pdisk_target_radius(n, SS__PDISK_POI_A, SS__PDISK_POI_B, SS__PDISK_POI_S);
    if (!d) return SS_ERR_TOO_LARGE;
    for (;;) {
        int last = d == SS__PDISK_DMAX;
        ss__arena a;
        int r;
        if (ar) a = *ar;
        r = method ? ss__pdisk_bridson(seed, d, SS__PDISK_BRI_K, n, last, xy, ar ? &a : NULL)
                   : ss__pdisk_darts(seed, d, n, last, xy, ar ? &a : NULL);
        if (r != SS_ERR_TOO_LARGE) return r;
        d = (uint64_t)d + d / 512u + 1u > SS__PDISK_DMAX ? SS__PDISK_DMAX : d + d / 512u + 1u;
    }
}

static int ss__gen_poisson(uint32_t seed, uint32_t n, void *xy)
{
    return ss__pdisk_gen_target(0, seed, n, xy, NULL);
}

static int ss__gen_bridson(uint32_t seed, uint32_t n, void *xy)
{
    return ss__pdisk_gen_target(1, seed, n, xy, NULL);
}

SSDEF double ss_poisson_radius(uint32_t n)
{
    return (double)ss__pdisk_target_radius(n, SS__PDISK_POI_A, SS__PDISK_POI_B, SS__PDISK_POI_S) *
           (1.0 / 4294967296.0);
}

SSDEF double ss_bridson_radius(uint32_t n)
{
    return (double)ss__pdisk_target_radius(n, SS__PDISK_BRI_A, SS__PDISK_BRI_B, SS__PDISK_BRI_S) *
           (1.0 / 4294967296.0);
}

SSDEF uint32_t ss_poisson_capacity(double radius)
{
    double b;
    if (!ss__pdisk_radius_fixed(radius)) return 0;
    b = 4.0 * (1.0 + radius) * (1.0 + radius) / (3.14159265358979 * radius * radius) + 2.0;
    return b >= 4294967295.0 ? 0xffffffffu : (uint32_t)b;
}

SSDEF int ss_poisson_u32(uint32_t seed, double radius, uint32_t capacity, uint32_t *xy)
{
    uint32_t d;
    int r;
    if (!xy) return SS_ERR_NULL;
    if (capacity == 0) return SS_ERR_COUNT;
    r = ss__pdisk_radius_check(radius, &d);
    if (r != SS_OK) return r;
    if (capacity > SS__MAX_N || !ss__fits(capacity, 4)) return SS_ERR_TOO_LARGE;
    return ss__pdisk_darts(seed, d, capacity, 0, xy, NULL);
}

SSDEF int ss_bridson_u32(uint32_t seed, double radius, uint32_t k, uint32_t capacity,
                         uint32_t *xy)
{
    uint32_t d;
    int r;
    if (!xy) return SS_ERR_NULL;
    if (capacity == 0) return SS_ERR_COUNT;
    if (k < 1u || k > 1024u) return SS_ERR_ARG;
    r = ss__pdisk_radius_check(radius, &d);
    if (r != SS_OK) return r;
    if (capacity > SS__MAX_N || !ss__fits(capacity, 4)) return SS_ERR_TOO_LARGE;
    return ss__pdisk_bridson(seed, d, k, capacity, 0, xy, NULL);
}

/* ---- dart-throw stratified ------------------------------------------------------------------ */

/* Measured size of a maximal set of areas on an L x L lattice: about c2 L^2 + c1 L areas
   (6 seeds each at L = 200 and 800; c2 of exclusion2 = 2..4 from 6 to 12 seeds at L = 1000,
   4000 and 8000), for exclusion2 = 1..64, times 2^16 (c2) and 2^8 (c1). The spread is below
   0.31 sqrt(count). */
static const SS__ROM uint32_t ss__dart_c2[64] = {
    65536, 23863, 12254, 12254, 9167, 5686, 5686, 5686, 4956, 4334, 3446, 3446, 3446, 2829,
    2829, 2829, 2664, 2305, 2141, 2141, 1875, 1875, 1875, 1875, 1875, 1645, 1490, 1490, 1490,
    1361, 1361, 1361, 1313, 1313, 1217, 1217, 1191, 1106, 1106, 1106, 1042, 978, 978, 978, 978,
    923, 923, 923, 923, 912, 847, 847, 804, 765, 765, 765, 765, 765, 732, 732, 732, 702, 702,
    702};
static const SS__ROM uint32_t ss__dart_c1[64] = {
    0, 30, 41, 41, 35, 60, 60, 60, 49, 39, 26, 26, 26, 44, 44, 44, 49, 53, 43, 43, 47, 47, 47,
    47, 47, 38, 42, 42, 42, 41, 41, 41, 44, 44, 40, 40, 34, 31, 31, 31, 28, 29, 29, 29, 29, 26,
    26, 26, 26, 22, 17, 17, 20, 22, 22, 22, 22, 22, 18, 18, 18, 25, 25, 25};

#define SS__DART_PAD 8u    /* border of rejected sites: > max offset 7 */
#define SS__DART_LMAX (65535u - 2u * SS__DART_PAD)

SSDEF void ss_dartstrat_defaults(ss_dartstrat_params *p)
{
    if (!p) return;
    p->exclusion2 = 4;
    p->jitter = 128;
}

static int ss__dart_check(const ss_dartstrat_params *p)
{
    return p->exclusion2 >= 1u && p->exclusion2 <= 64u && p->jitter >= 1u && p->jitter <= 256u;
}

/* The exact squared bound (units 2^-64) of the minimum distance on an L x L lattice: two
   areas whose lattice offset is v have samples at least g(|vx|), g(|vy|) apart per axis, with
   g(0) = 0 and g(m) = (m - 1) wmin + 2 amin + 1 (wmin the narrowest area, amin its margin);
   the bound is the least g(vx)^2 + g(vy)^2 over vx^2 + vy^2 >= exclusion2. */
static uint64_t ss__dart_bound2(uint32_t e2, uint32_t jit, uint32_t lat)
{
    uint64_t wmin = ((uint64_t)1 << 32) / lat, amin = (wmin * (256u - jit)) >> 9, best = ~(uint64_t)0;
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
    if (!ss__dart_check(p) || lattice == 0) return -1.0;
    return (double)ss__isqrt(ss__dart_bound2(p->exclusion2, p->jitter, lattice)) *
           (1.0 / 4294967296.0);
}

/* The first lattice tried for n: the least L with c2 L^2 + c1 L >= n + 2 sqrt(n) + n/2048 + 2
   (over 6 standard deviations above n, and the model's own error). */
static uint32_t ss__dart_lattice(uint32_t n, uint32_t e2)
{
    uint64_t c2 = ss__dart_c2[e2 - 1u], c1 = ss__dart_c1[e2 - 1u];
    uint64_t want = (uint64_t)n + 2u * ss__isqrt(n) + n / 2048u + 2u, lat, b = 256u * c1;
    /* from the real root of c2 L^2 + 256 c1 L = 2^16 want, rounded down (the floors of the
       test below can only raise the least L) */
    lat = (ss__isqrt(b * b + 4u * c2 * (want << 16)) - b) / (2u * c2);
    if (lat < 1u) lat = 1u;
    while (((c2 * lat * lat) >> 16) + ((c1 * lat) >> 8) < want) ++lat;
    return lat > 0xffffffffu ? 0xffffffffu : (uint32_t)lat;
}

/* The sites live in a (L + 16) x (L + 16) array with a border of 8 sites marked rejected
   (so that neighbour lookups need no bounds checks); a site is named by its index u in that
   array, (j + 8)(L + 16) + i + 8. Random streams (dims of the seed), each indexed by u:
   0 = the site priority (the order of the darts), 1 = x jitter, 2 = y jitter. */
SS__INLINE uint32_t ss__dart_prio(uint32_t prio_key, size_t u)
{
    return ss__rand(prio_key, (uint32_t)u);
}

/* the priority of site u from the ring pr of the rows ahead of the cursor (the sites below
   pend_fill, each hashed once), else hashed where it is needed: the same value */
SS__INLINE uint32_t ss__dart_pri(const uint32_t *pr, size_t pmask, size_t pend_fill,
                               uint32_t prio_key, size_t u)
{
    return u < pend_fill ? pr[u & pmask] : ss__dart_prio(prio_key, u);
}

/* v sifted down a max-heap a[0 .. hn-1] from position c */
SS__INLINE void ss__dart_sift(uint32_t *a, uint32_t hn, uint32_t c, uint32_t v)
{
    while (2u * c + 1u < hn) {
        uint32_t ch = 2u * c + 1u;
        if (ch + 1u < hn && a[ch + 1u] > a[ch]) ++ch;
        if (a[ch] <= v) break;
        a[c] = a[ch];
        c = ch;
    }
    a[c] = v;
}

static uint32_t ss__dart_heapsort(uint32_t *a, uint32_t na, uint32_t k)
{
    /* the k-th smallest (1-based) of a[0 .. na-1], by heap sort (O(na log na)) */
    uint32_t hn = na, i, v;
    for (i = na / 2u; i-- > 0;) ss__dart_sift(a, hn, i, a[i]);
    while (hn > 1u) {
        v = a[--hn];
        a[hn] = a[0];
        ss__dart_sift(a, hn, 0u, v);
    }
    return a[k - 1u];
}

/* The cut shared by both resolutions, which keep the n darts thrown first: the histogram
   bucket b of the n-th smallest chosen priority (*want of the n fall in it) ... */
static uint32_t ss__dart_bucket(const uint32_t *hist, uint32_t n, uint32_t *want)
{
    uint32_t b, cum = 0;
    for (b = 0; cum + hist[b] < n; ++b) cum += hist[b];
    *want = n - cum;
    return b;
}

/* ... then, from that bucket's nt priorities, the n-th smallest thr (returned), *neq of them
   equal to thr and *eq of those kept (never more than n in all) */
static uint32_t ss__dart_threshold(uint32_t *tie, uint32_t nt, uint32_t want, uint32_t *eq,
                                 uint32_t *neq)
{
    uint32_t thr = ss__dart_heapsort(tie, nt, want), lt, k; /* sorts tie */
    for (lt = 0; tie[lt] < thr; ++lt) {}
    for (k = lt; k < nt && tie[k] == thr; ++k) {}
    *neq = k - lt;
    *eq = want - lt;
    return thr;
}

/* lo[i] = ceil(i 2^32 / L), i = 0..L: area i spans [lo[i], lo[i + 1]) per axis */
/* The edges lo_i = ceil(i 2^32 / L) in order, by steps of 2^32 / L with a carried remainder
   (one division for them all): lo_0 = 0, then each ss__dart_edge_next gives the next. */
typedef struct ss__dart_edge {
    uint64_t q, r, rem, at;
    uint32_t lat;
} ss__dart_edge;

SS__INLINE void ss__dart_edge_init(ss__dart_edge *s, uint32_t lat)
{
    s->q = ((uint64_t)1 << 32) / lat;
    s->r = ((uint64_t)1 << 32) % lat;
    s->rem = lat - 1u; /* (i 2^32 + L - 1) mod L at i = 0 */
    s->at = 0;
    s->lat = lat;
}

SS__INLINE uint64_t ss__dart_edge_next(ss__dart_edge *s)
{
    s->rem += s->r;
    s->at += s->q;
    if (s->rem >= s->lat) {
        s->rem -= s->lat;
        ++s->at;
    }
    return s->at;
}

/* the histogram's 2^hb buckets for a set of n: n or more, 16 to 2^16 */
SS__INLINE uint32_t ss__dart_hist_bits(uint32_t n)
{
    uint32_t hb = 4;
    while (hb < 16u && ((uint32_t)1 << hb) < n) ++hb;
    return hb;
}

static void ss__dart_edges(uint64_t *lo, uint32_t lat)
{
    ss__dart_edge s;
    uint32_t i;
    ss__dart_edge_init(&s, lat);
    lo[0] = 0;
    for (i = 1; i <= lat; ++i) lo[i] = ss__dart_edge_next(&s);
}

/* one coordinate of the sample of area c: uniform (draw h) in its central jit/256 */
SS__INLINE uint32_t ss__dart_coord(const uint64_t *lo, uint32_t c, uint32_t jit, uint32_t h)
{
    uint64_t w = lo[c + 1u] - lo[c], a = (w * (256u - jit)) >> 9;
    return (uint32_t)(lo[c] + a + (((uint64_t)h * (w - 2u * a)) >> 32));
}

/* The resolution of the whole lattice (below); always inlined, so that the calls with the
   offset counts of exclusion2 = 2 .. 4 (2 forward, 4 in all; 4 and 8) run fixed-length,
   unrolled loops. */
typedef struct ss__dart_ctx {
    unsigned char *state;
    uint32_t *pr, *stack, *acc_list, *hist;
    const ptrdiff_t *off;
    size_t pbuf, pmask, pend_fill, nsite;
    uint32_t scap, acap, nacc, wpad, lat, prio_key, hist_shift;
} ss__dart_ctx;

#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
#define SS__DART_HOT static inline __attribute__((always_inline))
#else
#define SS__DART_HOT static
#endif

SS__DART_HOT int ss__dart_resolve(ss__dart_ctx *cx, uint32_t nfut, uint32_t noff)
{
    unsigned char *state = cx->state;
    uint32_t *pr = cx->pr, *stack = cx->stack, *acc_list = cx->acc_list, *hist = cx->hist;
    const ptrdiff_t *off = cx->off;
    size_t pbuf = cx->pbuf, pmask = cx->pmask, pend_fill = cx->pend_fill, nsite = cx->nsite;
    uint32_t scap = cx->scap, acap = cx->acap, nacc = cx->nacc, wpad = cx->wpad, lat = cx->lat;
    uint32_t prio_key = cx->prio_key;
    uint32_t hist_shift = cx->hist_shift;
    uint32_t i, j, sp;
    int res = SS_OK;
    for (j = 0; j < lat; ++j) {
        size_t row = (size_t)(j + SS__DART_PAD) * wpad + SS__DART_PAD;
        size_t fill_to = (size_t)(j + SS__DART_PAD + 17u) * wpad;
        if (fill_to > nsite) fill_to = nsite;
        while (pend_fill < fill_to) {
            size_t s0 = pend_fill & pmask, cnt = fill_to - pend_fill, q;
            if (cnt > pbuf - s0) cnt = pbuf - s0;
            for (q = 0; q < cnt; ++q) pr[s0 + q] = ss__dart_prio(prio_key, pend_fill + q);
            pend_fill += cnt;
        }
        for (i = 0; i < lat; ++i) {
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
            if (!pend0 && nacc < acap) {
                ch = acc0 ^ 1u; /* chosen: no forward neighbour is chosen (none is) */
                state[t0] = (unsigned char)(2u - ch);
                /* the backward neighbours are resolved and not chosen: only the forward
                   ones need the flag (they are 0 or 2) */
                for (k0 = 0; k0 < nfut; ++k0)
                    state[(size_t)((ptrdiff_t)t0 + off[k0])] |= (unsigned char)(ch << 1);
                acc_list[nacc] = t0;
                nacc += ch;
                hist[p0 >> hist_shift] += ch;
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
                pt = ss__dart_pri(pr, pmask, pend_fill, prio_key, t);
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
                        uint32_t su = state[u], pu = ss__dart_pri(pr, pmask, pend_fill, prio_key, u);
                        /* the dart order: priority, then index (backward offsets come
                           first on a tie), a strict total order */
                        uint32_t lower = (pu < pt) | ((pu == pt) & (k >= nfut));
                        acc |= lower & (su == 1u);
                        pend = (lower & (su == 0u)) ? u : pend;
                    }
                }
                if (acc) {
                    state[t] = 2;
                    --sp;
                } else if (pend) {
                    if (sp == scap) {
                        uint32_t *ns = (uint32_t *)ss__alloc(sizeof(uint32_t) * 2u * (uint64_t)scap);
                        if (!ns) {
                            res = SS_ERR_NOMEM;
                            goto out;
                        }
                        STRATSAMP_MEMCPY(ns, stack, sizeof(uint32_t) * scap);
                        ss__free(stack);
                        stack = ns;
                        scap *= 2u;
                    }
                    stack[sp++] = pend;
                } else {
                    state[t] = 1;
                    if (nacc == acap) {
                        uint32_t *na = (uint32_t *)ss__alloc(sizeof(uint32_t) * 2u * (uint64_t)acap);
                        if (!na) {
                            res = SS_ERR_NOMEM;
                            goto out;
                        }
                        STRATSAMP_MEMCPY(na, acc_list, sizeof(uint32_t) * (size_t)acap);
                        ss__free(acc_list);
                        acc_list = na;
                        acap *= 2u;
                    }
                    acc_list[nacc++] = t;
                    hist[pt >> hist_shift]++;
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
    cx->nacc = nacc;
    return res;
}

static int ss__dart_run(uint32_t seed, uint32_t n, uint32_t e2, uint32_t jit, uint32_t lat,
                      void *xy, uint32_t *chosen)
{
    uint32_t wpad = lat + 2u * SS__DART_PAD, *hist = NULL, *stack = NULL, *tie = NULL, *pr = NULL;
    unsigned char *state = NULL, *state_mem = NULL;
    size_t pbuf, pmask, pend_fill;
    uint64_t *lo = NULL;
    ptrdiff_t *off = (ptrdiff_t *)ss__alloc(sizeof(ptrdiff_t) * 224u); /* |di|, |dj| <= 7 */
    uint32_t noff = 0, nfut, i, j, nacc = 0, scap = 64, prio_key = ss__key(seed, 0), hb;
    uint32_t *acc_list = NULL, acap;
    uint32_t kx = ss__key(seed, 1), ky = ss__key(seed, 2), thr, need, b, nt, k, eq, neq;
    size_t nsite = (size_t)wpad * wpad, out;
    int res = SS_OK, di, dj, norm;
    if (!off) return SS_ERR_NOMEM;
    if ((uint64_t)wpad * wpad != (uint64_t)nsite) { /* a narrow size_t: the states would not fit */
        ss__free(off);
        return SS_ERR_NOMEM;
    }
    /* the exclusion offsets, nearest first; the first nfut of them point forward in raster
       order (a larger index), the rest backward */
    for (norm = 1; norm < (int)e2; ++norm)
        for (dj = -7; dj <= 7; ++dj)
            for (di = -7; di <= 7; ++di)
                if (di * di + dj * dj == norm && (dj > 0 || (dj == 0 && di > 0)))
                    off[noff++] = (ptrdiff_t)dj * (ptrdiff_t)wpad + di;
    nfut = noff;
    for (norm = 1; norm < (int)e2; ++norm)
        for (dj = -7; dj <= 7; ++dj)
            for (di = -7; di <= 7; ++di)
                if (di * di + dj * dj == norm && !(dj > 0 || (dj == 0 && di > 0)))
                    off[noff++] = (ptrdiff_t)dj * (ptrdiff_t)wpad + di;
    /* the site states live in the output buffer while it is big enough (its 8n bytes are
       only written after the states are no longer needed), else in scratch memory */
    if (nsite <= 8u * (size_t)n) {
        state = (unsigned char *)xy;
    } else {
        state_mem = (unsigned char *)ss__alloc(nsite);
        state = state_mem;
    }
    /* a ring of the priorities of the rows ahead of the raster cursor (each hashed once):
       pbuf >= 32 rows, a power of two; sites below pend_fill (and within pbuf of it) are in
       pr[u & pmask], any other site's priority is hashed where it is needed */
    pbuf = 64u;
    while (pbuf < 32u * (size_t)wpad) pbuf *= 2u;
    pmask = pbuf - 1u;
    pend_fill = (size_t)(SS__DART_PAD - 1u) * wpad;
    pr = (uint32_t *)ss__alloc(sizeof(uint32_t) * (uint64_t)pbuf);
    hb = ss__dart_hist_bits(n);
    hist = (uint32_t *)ss__alloc((uint64_t)sizeof(uint32_t) << hb);
    stack = (uint32_t *)ss__alloc(sizeof(uint32_t) * (uint64_t)scap);
    lo = (uint64_t *)ss__alloc(sizeof(uint64_t) * ((uint64_t)lat + 1u));
    acap = n + n / 8u + 64u;
    acc_list = (uint32_t *)ss__alloc(sizeof(uint32_t) * (uint64_t)acap);
    if (!state || !pr || !hist || !stack || !lo || !acc_list) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    STRATSAMP_MEMSET(state, 2, nsite); /* the border stays "rejected" */
    for (j = 0; j < lat; ++j) STRATSAMP_MEMSET(state + (size_t)(j + SS__DART_PAD) * wpad + SS__DART_PAD, 0, lat);
    STRATSAMP_MEMSET(hist, 0, sizeof(uint32_t) << hb);
    /* Dart throwing in priority order: a site is chosen when no neighbour of lower priority
       is chosen. This is exactly the uniformly random order of darts over the free sites (a
       dart never lands on a flagged site), resolved locally: raster order, and a site's
       unresolved lower-priority neighbours first, on an explicit stack (the chain of
       decreasing priorities is short). A chosen site flags all its neighbours. */
    {
        /* in the fields' order */
        ss__dart_ctx cx = {state, pr, stack, acc_list, hist, off, pbuf, pmask, pend_fill, nsite,
                           scap, acap, 0u, wpad, lat, prio_key, 32u - hb};
        if (nfut == 4u && noff == 8u)
            res = ss__dart_resolve(&cx, 4u, 8u);
        else if (nfut == 2u && noff == 4u)
            res = ss__dart_resolve(&cx, 2u, 4u);
        else
            res = ss__dart_resolve(&cx, nfut, noff);
        stack = cx.stack;
        acc_list = cx.acc_list;
        nacc = cx.nacc;
        if (res < 0) goto done;
    }
    *chosen = nacc;
    if (nacc < n) {
        res = -100; /* shortfall: the caller retries on a finer lattice */
        goto done;
    }
    /* keep the n chosen first: priorities up to the n-th smallest chosen one */
    b = ss__dart_bucket(hist, n, &need);
    tie = (uint32_t *)ss__alloc(sizeof(uint32_t) * (uint64_t)hist[b]);
    if (!tie) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    nt = 0;
    for (i = 0; i < nacc; ++i) {
        uint32_t pu = ss__dart_prio(prio_key, acc_list[i]);
        if ((pu >> (32u - hb)) == b) tie[nt++] = pu;
    }
    thr = ss__dart_threshold(tie, nt, need, &eq, &neq);
    /* the samples, in the order the areas were resolved: uniform in the central jit/256 of
       each kept area, per axis */
    ss__dart_edges(lo, lat);
    out = 0;
    for (k = 0; k < nacc; ++k) {
        uint32_t u = acc_list[k], ci, cj, pu = ss__dart_prio(prio_key, u);
        if (pu > thr) continue;
        if (pu == thr) {
            if (!eq) continue;
            --eq;
        }
        cj = u / wpad - SS__DART_PAD;
        ci = u - (cj + SS__DART_PAD) * wpad - SS__DART_PAD;
        ss__st(xy, out++, ss__dart_coord(lo, ci, jit, ss__rand(kx, u)));
        ss__st(xy, out++, ss__dart_coord(lo, cj, jit, ss__rand(ky, u)));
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
    ss__free(off);
    return res;
}

/* ---- dartstrat on bit rows (exclusion2 <= 4) ------------------------------------------------
   The same random sequential process as above, for the neighbourhoods of exclusion2 <= 4
   (none, the 4 or the 8 nearest sites), decided 64 sites at a time. Each lattice row keeps
   six bit rows: four "lower" masks, bit i set when the neighbour west, north-west, north or
   north-east of site i exists and comes earlier in the dart order (priority, then index:
   a strict total order, so ties cannot choose two neighbours), and the chosen (C) and
   rejected (R) sites. The forward neighbours' masks are the complements of those
   neighbours' own masks. A site is chosen when each earlier neighbour is rejected, rejected
   when an earlier neighbour is chosen: both are final, so the rows may be swept in any order
   and as often as needed (Blelloch, Fineman and Shun 2012: the greedy maximal set in random
   order is decided in few such rounds). The rows are made and swept in bands of
   SS__DARTROW_BAND, down then up, re-sweeping only rows next to a change, and a row leaves the
   window (a ring) once all its sites are decided; its chosen sites go to a bit map. Sites
   outside the lattice are rejected; the row below the window counts as earlier and
   undecided, so nothing is decided that depends on it. The set is the one the site-by-site
   resolution gives (the tests compare them). */
SS__INLINE uint32_t ss__ctz64(uint64_t m)
{
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
    return (uint32_t)__builtin_ctzll(m);
#else
    /* de Bruijn: the lowest set bit times the sequence indexes a table */
    static const unsigned char t[64] = {
        0,  1,  2,  53, 3,  7,  54, 27, 4,  38, 41, 8,  34, 55, 48, 28, 62, 5,  39, 46, 44, 42,
        22, 9,  24, 35, 59, 56, 49, 18, 29, 11, 63, 52, 6,  26, 37, 40, 33, 47, 61, 45, 43, 21,
        23, 58, 17, 10, 51, 25, 36, 32, 60, 20, 57, 16, 50, 31, 19, 15, 30, 14, 13, 12};
    return t[((m & (0u - m)) * (((uint64_t)0x022fdd63u << 32) | 0xcc95386du)) >> 58];
#endif
}

#define SS__DARTROW_BAND 64u

typedef struct ss__dartrow {
    uint64_t *ring, *bits;
    uint32_t *pcur, *pprev, *hist;
    uint32_t *pr; /* the chosen sites' priorities in raster order; NULL: in the output buffer */
    void *xy;
    uint32_t pcap;
    unsigned char *need, *und;
    size_t rmask;
    uint32_t stride, words, lat, wpad; /* words: 64-site words a bit row, ceil(L/64) */
    uint32_t prio_key, hist_shift;     /* the priorities' stream key; bucket p >> hist_shift */
    uint32_t pn, pmax;                 /* the set's n; the most areas it can choose */
    uint32_t nacc, nbhood;             /* chosen so far; 0 no neighbour, 1 the 4 edge, 2 all 8 */
    uint32_t band;
    int avx2;
    ss__arena *ar; /* the working memory's block (NULL: STRATSAMP_MALLOC) */
} ss__dartrow;

/* record r (lattice row r - 1; records 0 and L + 1 are the borders): Mw, Mnw, Mn, Mne, C, R */
#define SS__DARTROW_ROW(d, r) ((d)->ring + ((size_t)(r) & (d)->rmask) * 6u * (d)->stride)

/* R of a row: the sites beyond the lattice (guard words, the tail of the last word) */
static void ss__dartrow_edge(const ss__dartrow *d, uint64_t *rej)
{
    uint32_t tb = d->lat & 63u;
    STRATSAMP_MEMSET(rej, 0, sizeof(uint64_t) * d->stride);
    rej[0] = ~(uint64_t)0;
    rej[d->stride - 1u] = ~(uint64_t)0;
    if (tb) rej[d->words] = ~(uint64_t)0 << tb;
}

/* a border record (every site rejected), or the unknown row below the window (every site
   earlier and undecided: masks 0, so the forward masks are all ones) */
static void ss__dartrow_blank(const ss__dartrow *d, uint32_t r, int border)
{
    uint64_t *p = SS__DARTROW_ROW(d, r);
    STRATSAMP_MEMSET(p, 0, sizeof(uint64_t) * 5u * d->stride);
    if (border)
        STRATSAMP_MEMSET(p + 5u * d->stride, 0xff, sizeof(uint64_t) * d->stride);
    else
        ss__dartrow_edge(d, p + 5u * d->stride);
}

/* 8 bytes (0 or 1 each) to 8 bits, byte k to bit k: the products land in distinct bits */
SS__INLINE uint64_t ss__dartrow_pack8(const unsigned char *c)
{
    uint64_t v = (uint64_t)c[0] | (uint64_t)c[1] << 8 | (uint64_t)c[2] << 16 |
                 (uint64_t)c[3] << 24 | (uint64_t)c[4] << 32 | (uint64_t)c[5] << 40 |
                 (uint64_t)c[6] << 48 | (uint64_t)c[7] << 56;
    return (v * (((uint64_t)0x01020408u << 32) | 0x10204080u)) >> 56;
}

#if SS__X86_AVX2
/* The masks of ss__dartrow_masks, 8 sites at a time (the same bits: integer operations). */
static SS__AVX2 void ss__dartrow_masks_avx2(ss__dartrow *d, uint64_t *p, uint32_t base)
{
    const __m256i bias = _mm256_set1_epi32((int)0x80000000u), lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i key = _mm256_set1_epi32((int)d->prio_key);
    const __m256i mul = _mm256_set1_epi32((int)((d->prio_key >> 1) | 1u));
    const __m256i c1 = _mm256_set1_epi32(0x7feb352d), c2 = _mm256_set1_epi32((int)0x846ca68bu);
    uint32_t *pcur = d->pcur, *pprev = d->pprev, w, g, stride = d->stride, n8 = 8u * d->words;
    for (g = 0; g < n8; ++g) {
        __m256i x = _mm256_add_epi32(_mm256_set1_epi32((int)(base + 8u * g)), lane);
        x = _mm256_mullo_epi32(_mm256_xor_si256(x, key), mul);
        x = _mm256_xor_si256(x, _mm256_srli_epi32(x, 16));
        x = _mm256_mullo_epi32(x, c1);
        x = _mm256_xor_si256(x, _mm256_srli_epi32(x, 15));
        x = _mm256_mullo_epi32(x, c2);
        x = _mm256_xor_si256(x, _mm256_srli_epi32(x, 16));
        _mm256_storeu_si256((__m256i *)(void *)(pcur + 1u + 8u * g), x);
    }
    for (w = 0; w < d->words; ++w) {
        uint64_t m0 = 0, m1 = 0, m2 = 0, m3 = 0;
        for (g = 0; g < 8u; ++g) {
            const uint32_t *pp = pcur + 1u + 64u * w + 8u * g, *qq = pprev + 1u + 64u * w + 8u * g;
            __m256i x = _mm256_xor_si256(_mm256_loadu_si256((const __m256i *)(const void *)pp), bias);
#define SS__DARTROW_LE(src) (uint64_t)(~_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(      \
                             _mm256_xor_si256(_mm256_loadu_si256((const __m256i *)(const void *)(src)), bias), x))) & 0xffu)
            m0 |= SS__DARTROW_LE(pp - 1) << (8u * g);
            m1 |= SS__DARTROW_LE(qq - 1) << (8u * g);
            m2 |= SS__DARTROW_LE(qq) << (8u * g);
            m3 |= SS__DARTROW_LE(qq + 1) << (8u * g);
#undef SS__DARTROW_LE
        }
        if (d->nbhood == 1u) m1 = m3 = 0;
        p[1u + w] = m0;
        p[stride + 1u + w] = m1;
        p[2u * stride + 1u + w] = m2;
        p[3u * stride + 1u + w] = m3;
    }
}
#endif
/* priorities of lattice row j into P[1 ..] (the index u of the site-by-site resolution),
   then the four masks of record j + 1 against the previous row Q */
static void ss__dartrow_masks(ss__dartrow *d, uint32_t j)
{
    uint32_t *pcur = d->pcur, *pprev = d->pprev, w, b, k, stride = d->stride;
    uint32_t prio_key = d->prio_key;
    uint32_t base = (j + SS__DART_PAD) * d->wpad + SS__DART_PAD;
    uint64_t *p = SS__DARTROW_ROW(d, j + 1u);
    unsigned char c[4][64];
#if SS__X86_AVX2
    if (d->avx2 && d->nbhood) {
        ss__dartrow_masks_avx2(d, p, base);
        goto edges;
    }
#endif
    for (w = 0; w < d->words; ++w)
        for (b = 0; b < 64u; ++b) pcur[1u + 64u * w + b] = ss__rand(prio_key, base + 64u * w + b);
    for (w = 0; w < d->words; ++w) {
        const uint32_t *pp = pcur + 1u + 64u * w, *pw = pp - 1, *qq = pprev + 1u + 64u * w, *qw = qq - 1,
                       *qe = qq + 1;
        uint64_t m[4] = {0, 0, 0, 0};
        if (d->nbhood) {
            for (b = 0; b < 64u; ++b) {
                uint32_t x = pp[b];
                c[0][b] = (unsigned char)(pw[b] <= x);
                c[1][b] = (unsigned char)(qw[b] <= x);
                c[2][b] = (unsigned char)(qq[b] <= x);
                c[3][b] = (unsigned char)(qe[b] <= x);
            }
            for (k = 0; k < 8u; ++k) {
                m[0] |= ss__dartrow_pack8(c[0] + 8u * k) << (8u * k);
                m[1] |= ss__dartrow_pack8(c[1] + 8u * k) << (8u * k);
                m[2] |= ss__dartrow_pack8(c[2] + 8u * k) << (8u * k);
                m[3] |= ss__dartrow_pack8(c[3] + 8u * k) << (8u * k);
            }
            if (d->nbhood == 1u) m[1] = m[3] = 0;
        }
        p[1u + w] = m[0];
        p[stride + 1u + w] = m[1];
        p[2u * stride + 1u + w] = m[2];
        p[3u * stride + 1u + w] = m[3];
    }
#if SS__X86_AVX2
edges:
#endif
    p[0] = p[stride - 1u] = p[stride] = p[2u * stride - 1u] = p[2u * stride] = p[3u * stride - 1u] = p[3u * stride] =
        p[4u * stride - 1u] = 0;
    STRATSAMP_MEMSET(p + 4u * stride, 0, sizeof(uint64_t) * stride);
    ss__dartrow_edge(d, p + 5u * stride);
    d->pcur = pprev;
    d->pprev = pcur;
}

SS__INLINE uint64_t ss__dartrow_w(const uint64_t *p) { return (p[0] << 1) | (p[-1] >> 63); } /* at i-1 */
SS__INLINE uint64_t ss__dartrow_e(const uint64_t *p) { return (p[0] >> 1) | (p[1] << 63); } /* at i+1 */

/* One sweep of record r: returns bit 0 if anything changed, bit 1 if a change reached bit 0
   of a word (the word before, already swept, may then move); *und: some site undecided. */
static int ss__dartrow_sweep(ss__dartrow *d, uint32_t r, int *und)
{
    uint32_t stride = d->stride, w, nb = d->nbhood;
    const uint64_t *a = SS__DARTROW_ROW(d, r - 1u), *c = SS__DARTROW_ROW(d, r + 1u);
    uint64_t *b = SS__DARTROW_ROW(d, r), anyu = 0;
    int ch = 0;
    for (w = 1; w <= d->words; ++w) {
        uint64_t *cb = b + 4u * stride + w, *rb = b + 5u * stride + w, um = ~(*cb | *rb), ob = 0, oh = 0, mw, me;
        const uint64_t *ca = a + 4u * stride + w, *ra = a + 5u * stride + w, *cc = c + 4u * stride + w,
                       *rc = c + 5u * stride + w;
        if (!um) continue;
        if (nb) {
            uint64_t m = b[2u * stride + w];
            ob = m & ~*ra;
            oh = m & *ca;
            m = ~c[2u * stride + w];
            ob |= m & ~*rc;
            oh |= m & *cc;
            if (nb == 2u) {
                m = b[stride + w];
                ob |= m & ~ss__dartrow_w(ra);
                oh |= m & ss__dartrow_w(ca);
                m = b[3u * stride + w];
                ob |= m & ~ss__dartrow_e(ra);
                oh |= m & ss__dartrow_e(ca);
                m = ~ss__dartrow_e(c + stride + w);
                ob |= m & ~ss__dartrow_e(rc);
                oh |= m & ss__dartrow_e(cc);
                m = ~ss__dartrow_w(c + 3u * stride + w);
                ob |= m & ~ss__dartrow_w(rc);
                oh |= m & ss__dartrow_w(cc);
            }
        }
        mw = b[w];
        me = nb ? ~ss__dartrow_e(b + w) : 0;
        for (;;) { /* west and east lie in this word: repeat until it settles */
            uint64_t blk = ob | (mw & ~ss__dartrow_w(rb)) | (me & ~ss__dartrow_e(rb));
            uint64_t hit = oh | (mw & ss__dartrow_w(cb)) | (me & ss__dartrow_e(cb));
            uint64_t nc = um & ~blk, nr = um & hit;
            if (!(nc | nr)) break;
            *cb |= nc;
            *rb |= nr;
            ch |= 1 | (int)((nc | nr) & 1u) << 1;
            um &= ~(nc | nr);
            if (!um) break;
        }
        anyu |= um;
    }
    *und = anyu != 0;
    return ch;
}

static int ss__dartrow_grow(ss__dartrow *d, uint32_t lo, uint32_t hi)
{
    size_t cap = (d->rmask + 1u) * 2u, rs = 6u * (size_t)d->stride;
    uint64_t *nr;
    uint32_t r;
    if (cap > (size_t)-1 / sizeof(uint64_t) / rs) return SS_ERR_NOMEM; /* 32-bit size_t */
    nr = (uint64_t *)ss__aalloc(d->ar, sizeof(uint64_t) * (uint64_t)rs * cap);
    if (!nr) return SS_ERR_NOMEM;
    for (r = lo; r <= hi; ++r)
        STRATSAMP_MEMCPY(nr + (r & (cap - 1u)) * rs, SS__DARTROW_ROW(d, r), sizeof(uint64_t) * rs);
    ss__afree(d->ar, d->ring);
    d->ring = nr;
    d->rmask = cap - 1u;
    return SS_OK;
}

/* a decided row leaves the window: its chosen sites to the bit map, their priorities to the
   list (in the output buffer while its 2n words hold them, then in scratch memory) and the
   histogram */
static int ss__dartrow_retire(ss__dartrow *d, uint32_t r)
{
    const uint64_t *cm = SS__DARTROW_ROW(d, r) + 4u * d->stride + 1u;
    uint64_t *out = d->bits + (size_t)(r - 1u) * d->words;
    uint32_t w, base = (r - 1u + SS__DART_PAD) * d->wpad + SS__DART_PAD;
    for (w = 0; w < d->words; ++w) {
        uint64_t m = cm[w];
        out[w] = m;
        while (m) {
            uint32_t pu = ss__rand(d->prio_key, base + 64u * w + ss__ctz64(m));
            m &= m - 1u;
            d->hist[pu >> d->hist_shift]++;
            if (d->nacc == d->pcap) {
                /* (in a block: room for every area a set can choose at once, and n + 64 more:
                   ss__dartrow_bytes' l2) */
                uint64_t cap = d->ar ? d->pmax + d->pn + 64u : 2u * (uint64_t)d->pcap + 64u;
                uint32_t *np;
                if (cap > 0xffffffffu) return SS_ERR_TOO_LARGE;
                np = (uint32_t *)ss__aalloc(d->ar, sizeof(uint32_t) * cap);
                if (!np) return SS_ERR_NOMEM;
                STRATSAMP_MEMCPY(np, d->pr ? (const void *)d->pr : d->xy, sizeof(uint32_t) * d->nacc);
                ss__afree(d->ar, d->pr);
                d->pr = np;
                d->pcap = (uint32_t)cap;
            }
            if (d->pr)
                d->pr[d->nacc++] = pu;
            else
                ss__st(d->xy, d->nacc++, pu);
        }
    }
    return SS_OK;
}

SS__INLINE uint32_t ss__dartrow_pr(const ss__dartrow *d, uint32_t k)
{
    return d->pr ? d->pr[k] : ss__ld(d->xy, k);
}

/* sweeps record r if it is marked; a change marks the rows above and below (and r again
   when the word before may move). Returns 1 on a change. */
static int ss__dartrow_visit(ss__dartrow *d, uint32_t r)
{
    int u, c;
    if (!d->need[r]) return 0;
    d->need[r] = 0;
    c = ss__dartrow_sweep(d, r, &u);
    d->und[r] = (unsigned char)u;
    if (!c) return 0;
    d->need[r - 1u] = d->need[r + 1u] = 1;
    d->need[r] = (unsigned char)(c >> 1);
    return 1;
}

static int ss__dartrow_resolve(ss__dartrow *d)
{
    uint32_t lat = d->lat, top = 0, lo = 1, r;
    int res;
    ss__dartrow_blank(d, 0, 1);
    STRATSAMP_MEMSET(d->pprev, 0, sizeof(uint32_t) * (64u * (size_t)d->words + 2u));
    STRATSAMP_MEMSET(d->pcur, 0, sizeof(uint32_t) * (64u * (size_t)d->words + 2u));
    while (lo <= lat) {
        uint32_t topn = lat - top > d->band ? top + d->band : lat, top0 = top;
        if ((size_t)topn + 2u - (lo - 1u) > d->rmask + 1u) {
            res = ss__dartrow_grow(d, lo - 1u, top + 1u);
            if (res < 0) return res;
            continue;
        }
        for (; top < topn; ++top) {
            ss__dartrow_masks(d, top);
            d->need[top + 1u] = 1;
        }
        ss__dartrow_blank(d, top + 1u, top == lat);
        if (top0 >= lo) d->need[top0] = 1; /* the row that was above the unknown one */
        for (;;) {
            int any = 0;
            for (r = lo; r <= top; ++r) any |= ss__dartrow_visit(d, r);
            for (r = top; r >= lo; --r) any |= ss__dartrow_visit(d, r);
            if (!any) break;
        }
        STRATSAMP_MEMSET(d->need + lo - 1u, 0, (size_t)top + 3u - lo);
        while (lo <= top && !d->und[lo]) {
            res = ss__dartrow_retire(d, lo++);
            if (res < 0) return res;
        }
        if (top == lat && lo <= lat) return SS_ERR_ARG; /* cannot happen: the earliest undecided site is decidable */
    }
    return SS_OK;
}

/* the index of the highest set bit of m (m != 0) */
SS__INLINE uint32_t ss__top64(uint64_t m)
{
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__TINYC__)
    return 63u - (uint32_t)__builtin_clzll(m);
#else
    uint32_t t = 0;
    if (m >> 32) { m >>= 32; t += 32u; }
    if (m >> 16) { m >>= 16; t += 16u; }
    if (m >> 8) { m >>= 8; t += 8u; }
    if (m >> 4) { m >>= 4; t += 4u; }
    if (m >> 2) { m >>= 2; t += 2u; }
    return t + (uint32_t)(m >> 1);
#endif
}

/* Writes the n kept areas' points (the list holds the M chosen areas' priorities; kept: below
   thr, and of the neq equal to thr the first eq). The points are written backwards (last area
   first), point q in words 2q and 2q + 1, over the list that the same words may hold (entry k
   for the k-th chosen area): the q-th kept area is at least the q-th chosen one, so the writes
   stay at or above the entries still to be read, except near the start when many early
   entries are dropped; those first T entries are copied aside first. */
static int ss__dartrow_emit(ss__dartrow *d, uint32_t n, uint32_t jit, uint32_t seed, uint32_t thr,
                        uint32_t eq, uint32_t neq)
{
    uint32_t lat = d->lat, kx = ss__key(seed, 1), ky = ss__key(seed, 2), ncopy = 0, j, k, q, w, eb;
    uint32_t *tmp = NULL;
    uint64_t *lo = (uint64_t *)ss__aalloc(d->ar, sizeof(uint64_t) * ((uint64_t)lat + 1u));
    void *xy = d->xy;
    if (!lo) return SS_ERR_NOMEM;
    if (!d->pr) {
        /* kept entry k has q >= k - (M - n): from k = 2 (M - n) on, 2q >= k needs no copy */
        uint32_t kend = d->nacc - n < d->nacc / 2u ? 2u * (d->nacc - n) : d->nacc;
        for (k = 0, q = 0, eb = 0; k < kend; ++k) {
            uint32_t pu = ss__ld(xy, k);
            if (pu > thr || (pu == thr && eb++ >= eq)) continue;
            if (2u * q + 1u < k) { /* both words below k: entries still to be read */
                if (2u * q + 2u > ncopy) ncopy = 2u * q + 2u;
            } else if (2u * q < k && k > ncopy) { /* word 2q only (2q + 1 = k, read already) */
                ncopy = k;
            }
            ++q;
        }
        tmp = ncopy ? (uint32_t *)ss__aalloc(d->ar, sizeof(uint32_t) * (uint64_t)ncopy) : NULL;
        if (ncopy && !tmp) {
            ss__afree(d->ar, lo);
            return SS_ERR_NOMEM;
        }
        for (k = 0; k < ncopy; ++k) tmp[k] = ss__ld(xy, k);
    }
    ss__dart_edges(lo, lat);
    k = d->nacc;
    q = n;
    eb = 0; /* equal ones seen (from the end) */
    for (j = lat; j-- > 0;) {
        uint32_t base = (j + SS__DART_PAD) * d->wpad + SS__DART_PAD;
        for (w = d->words; w-- > 0;) {
            uint64_t m = d->bits[(size_t)j * d->words + w];
            while (m && k) {
                uint32_t t = ss__top64(m), ci = 64u * w + t, u = base + ci, pu;
                m ^= (uint64_t)1 << t;
                --k;
                pu = k < ncopy ? tmp[k] : ss__dartrow_pr(d, k);
                if (pu > thr) continue;
                if (pu == thr && neq - 1u - eb++ >= eq) continue; /* its rank from the start */
                if (!q) break;
                --q;
                ss__st(xy, 2u * (size_t)q, ss__dart_coord(lo, ci, jit, ss__rand(kx, u)));
                ss__st(xy, 2u * (size_t)q + 1u, ss__dart_coord(lo, j, jit, ss__rand(ky, u)));
            }
        }
    }
    ss__afree(d->ar, lo);
    ss__afree(d->ar, tmp);
    return q == 0 && k == 0 ? (int)n : SS_ERR_ARG; /* the counts always meet */
}

/* The test-only hook of the manual's options: by default nothing changes. */
#ifndef STRATSAMP_TEST_DARTSTRAT
#define STRATSAMP_TEST_DARTSTRAT(avx2, scratch, band, rows) ((void)0)
#endif

/* The whole bit-row dartstrat, the contract of ss__dart_run (above). The window: bands of 64
   rows in 128 for large lattices; a small lattice's bands of L/8 rows (at least 4) in a ring
   of at least twice as many, so that its memory stays proportional to n (the window grows
   where it must). The priority list lives in the output buffer while its 2n words suffice. */
/* The window's rows for lattice lat (band its band): a ring of a power of two rows, twice the
   band and more; whole (a run in a block of memory): all the lattice's, so that it never
   grows. */
SS__INLINE size_t ss__dartrow_rows(uint32_t lat, uint32_t band, int whole)
{
    size_t rows = 8u;
    while (rows < 2u * (size_t)band + 4u || (whole && rows < (size_t)lat + 2u)) rows *= 2u;
    return rows;
}

SS__INLINE uint32_t ss__dartrow_band(uint32_t lat)
{
    return lat / 8u < 4u ? 4u : lat / 8u < SS__DARTROW_BAND ? lat / 8u : SS__DARTROW_BAND;
}

/* The bytes a set of n points on lattice lat (exclusion e2) takes at most in a block
   (ss__dartrow_build with ar): its ring, bit map, priority rows, histogram, marks, the list of
   priorities (the most areas a set can choose; the test hook's list too), the ties, the edges
   and the copy of emit, 8 bytes of alignment each. 0 where size_t cannot hold it. */
/* the most areas a set on lattice lat can choose: every site (no neighbour), a checkerboard
   (the 4 edge ones) or one in each 2 x 2 block (all 8) */
SS__INLINE uint64_t ss__dart_most(uint32_t lat, uint32_t e2)
{
    uint64_t h = (lat + 1u) / 2u;
    return e2 <= 1u ? (uint64_t)lat * lat : e2 == 2u ? ((uint64_t)lat * lat + 1u) / 2u : h * h;
}

SS__INLINE size_t ss__dartrow_bytes(uint32_t n, uint32_t lat, uint32_t e2)
{
    uint64_t words = (lat + 63u) / 64u, stride = words + 2u, b, l2 = ss__dart_most(lat, e2);
    uint32_t hb;
    hb = ss__dart_hist_bits(n);
    b = 8u * 6u * stride * (uint64_t)ss__dartrow_rows(lat, ss__dartrow_band(lat), 1) + 8u * words * lat +
        2u * 4u * (64u * words + 2u) + ((uint64_t)4u << hb) + 2u * ((uint64_t)lat + 2u) +
        4u * (l2 + n + 64u) + 4u * ((uint64_t)n + n / 8u + 64u) + 4u * l2 + 8u * ((uint64_t)lat + 1u) +
        4u * (2u * (uint64_t)n + 2u) + 16u * 8u;
    return (uint64_t)(size_t)b == b ? (size_t)b : 0u;
}

/* ar: the working memory from that block (NULL: STRATSAMP_MALLOC); short_ok: a set of fewer
   than n areas is kept whole (its count returned) instead of asking for a finer lattice */
static int ss__dartrow_build(uint32_t seed, uint32_t n, uint32_t e2, uint32_t jit, uint32_t lat,
                             void *xy, uint32_t *chosen, const ss__arena *ar, int short_ok)
{
    ss__dartrow d;
    ss__arena a;
    uint32_t hb, k, b, want, nt, thr, eq, neq, *tie = NULL;
    uint32_t band = ss__dartrow_band(lat);
    size_t rows;
    int res, avx2 = 1, scratch = 0;
    if (ar) a = *ar;
    rows = ss__dartrow_rows(lat, band, ar != NULL);
    STRATSAMP_TEST_DARTSTRAT(avx2, scratch, band, rows);
    STRATSAMP_MEMSET(&d, 0, sizeof d);
    d.ar = ar ? &a : NULL;
    d.pn = n;
    d.pmax = (uint32_t)ss__dart_most(lat, e2);
    d.lat = lat;
    d.words = (lat + 63u) / 64u;
    d.stride = d.words + 2u;
    d.wpad = lat + 2u * SS__DART_PAD;
    d.prio_key = ss__key(seed, 0);
    d.nbhood = e2 <= 1u ? 0u : e2 == 2u ? 1u : 2u;
    hb = ss__dart_hist_bits(n);
    d.hist_shift = 32u - hb;
    d.rmask = rows - 1u;
    d.avx2 = avx2 && ss__avx2();
    d.band = band;
    d.xy = xy;
    d.pcap = 2u * n; /* the output buffer's words */
    d.ring = (uint64_t *)ss__aalloc(d.ar, sizeof(uint64_t) * 6u * (uint64_t)d.stride * rows);
    d.bits = (uint64_t *)ss__aalloc(d.ar, sizeof(uint64_t) * (uint64_t)d.words * lat);
    d.pcur = (uint32_t *)ss__aalloc(d.ar, sizeof(uint32_t) * (64u * (uint64_t)d.words + 2u));
    d.pprev = (uint32_t *)ss__aalloc(d.ar, sizeof(uint32_t) * (64u * (uint64_t)d.words + 2u));
    d.hist = (uint32_t *)ss__aalloc(d.ar, (uint64_t)sizeof(uint32_t) << hb);
    d.need = (unsigned char *)ss__aalloc(d.ar, (uint64_t)lat + 2u);
    d.und = (unsigned char *)ss__aalloc(d.ar, (uint64_t)lat + 2u);
    if (scratch) {
        d.pcap = n + n / 8u + 64u;
        d.pr = (uint32_t *)ss__aalloc(d.ar, sizeof(uint32_t) * (uint64_t)d.pcap);
    }
    if (!d.ring || !d.bits || !d.pcur || !d.pprev || !d.hist || !d.need || !d.und ||
        (scratch && !d.pr)) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    STRATSAMP_MEMSET(d.hist, 0, sizeof(uint32_t) << hb);
    STRATSAMP_MEMSET(d.need, 0, (size_t)lat + 2u);
    STRATSAMP_MEMSET(d.und, 0, (size_t)lat + 2u);
    res = ss__dartrow_resolve(&d);
    if (res < 0) goto done;
    *chosen = d.nacc;
    if (d.nacc < n) {
        if (!short_ok || !d.nacc) {
            res = -100;
            goto done;
        }
        n = d.nacc; /* every area chosen, kept */
    }
    /* keep the n darts thrown first: the n smallest priorities, of those equal to the n-th
       the first eq in raster order */
    b = ss__dart_bucket(d.hist, n, &want);
    tie = (uint32_t *)ss__aalloc(d.ar, sizeof(uint32_t) * (uint64_t)d.hist[b]);
    if (!tie) {
        res = SS_ERR_NOMEM;
        goto done;
    }
    nt = 0;
    for (k = 0; k < d.nacc; ++k) {
        uint32_t pu = ss__dartrow_pr(&d, k);
        if ((pu >> d.hist_shift) == b) tie[nt++] = pu;
    }
    thr = ss__dart_threshold(tie, nt, want, &eq, &neq);
    res = ss__dartrow_emit(&d, n, jit, seed, thr, eq, neq);
done:
    ss__afree(d.ar, d.ring);
    ss__afree(d.ar, d.bits);
    ss__afree(d.ar, d.pcur);
    ss__afree(d.ar, d.pprev);
    ss__afree(d.ar, d.hist);
    ss__afree(d.ar, d.pr);
    ss__afree(d.ar, d.need);
    ss__afree(d.ar, d.und);
    ss__afree(d.ar, tie);
    return res;
}

/* the bit rows on any lattice (ss__dart_words takes one word a row where it can; the tests
   compare the two) */
SS__INLINE int ss__dartrow_run(uint32_t seed, uint32_t n, uint32_t e2, uint32_t jit, uint32_t lat,
                               void *xy, uint32_t *chosen)
{
    return ss__dartrow_build(seed, n, e2, jit, lat, xy, chosen, NULL, 0);
}

/* ---- dartstrat on one word a row (lattices up to SS__DARTW_LMAX a side) --------------------
   The same process as the bit rows above, for the small lattices of a renderer's pixel (spp
   up to about 700 with the defaults): lattice row j is one 64-bit word, site i at bit i + 1,
   so that west and east are shifts within the word and the whole lattice is decided in place,
   with no window. Each site's eight "earlier" masks (which neighbours come before it in the
   dart order) are made once, from two rows of priorities; then the rows are swept, one parity
   and then the other, until every site is decided: each sweep decides at least the earliest
   undecided site, whose earlier neighbours are all decided. The set and the points are
   ss__dartrow_build's (the tests compare them, and the set with the site-by-site
   resolution's). */
#define SS__DARTW_LMAX 62u

/* the priority rows' stride: a row's sites at [1 .. lat], drawn in groups of 8 and read up
   to two past the last group */
SS__INLINE uint32_t ss__dartw_stride(uint32_t lat)
{
    return 8u * ((lat + 7u) / 8u) + 8u;
}

/* Rows are kept by parity: row j at index 1 + j/2 of its parity's run of rs = ceil(L/2) + 5
   words (a guard before, and after the last row a guard and room for a 4-row vector), so that
   the rows a half sweep updates, and their neighbours, lie next to each other. Mask d
   (0 .. 7: W, NW, N, NE, E, SW, S, SE) of row j is word SS__DARTW_AT(rs, 2 d + j % 2, j). */
#define SS__DARTW_AT(rs, run, j) ((size_t)(run) * (rs) + 1u + ((j) >> 1))

SS__INLINE uint32_t ss__dartw_run_len(uint32_t lat)
{
    return (lat + 1u) / 2u + 5u;
}

/* The bytes of a set of n points on lattice lat <= SS__DARTW_LMAX (exclusion e2) in one
   block: the masks and the two state words of each row (ss__dartw_run_len words a parity
   each), the priority rows, three lists of the chosen areas (at most l2, the most areas a set
   can choose: their places, their priorities, and the ties; the last two then hold the kept
   areas' x and y draws), the histogram, the columns' two tables and the block's alignment. */
SS__INLINE size_t ss__dartw_bytes(uint32_t n, uint32_t lat, uint32_t e2)
{
    uint32_t l2 = (uint32_t)ss__dart_most(lat, e2), hb;
    uint64_t b;
    hb = ss__dart_hist_bits(n);
    b = 8u * 20u * (uint64_t)ss__dartw_run_len(lat) +
        4u * (2u * (uint64_t)ss__dartw_stride(lat) + 3u * (8u * ((l2 + 7u) / 8u)) + 2u * lat) +
        ((uint64_t)4u << hb) + 8u;
    return (uint64_t)(size_t)b == b ? (size_t)b : 0u; /* 0: more than size_t holds */
}

/* The eight earlier masks of each row j (mask d at SS__DARTW_AT(rs, 2 d + j % 2, j)): W, NW,
   N, NE (the neighbour's priority is at most the site's: a backward neighbour comes first on
   a tie), then E, SW, S, SE, read off those neighbours' own backward masks. nb: 1 the 4 edge neighbours, 2 all 8. A row's
   priorities (site i of row j: ss__rand(key, (j + 8) wpad + i + 8)) go to pa and pb in turn;
   the portable and AVX2 loops (side by side below) give the same bits. */

/* row j's backward masks from its comparisons (bit i + 1 for site i), kept where the
   neighbour exists */
SS__STEP void ss__dartw_back(uint64_t *e, uint32_t j, uint32_t lat, uint32_t nb, uint64_t mw, uint64_t mnw,
                             uint64_t mn, uint64_t mne)
{
    uint64_t v = (((uint64_t)1 << lat) - 1u) << 1, vw = v & (v << 1), ve = v & (v >> 1);
    uint32_t rs = ss__dartw_run_len(lat), p = j & 1u;
    e[SS__DARTW_AT(rs, p, j)] = mw & vw;
    e[SS__DARTW_AT(rs, 2u + p, j)] = j && nb == 2u ? mnw & vw : 0;
    e[SS__DARTW_AT(rs, 4u + p, j)] = j ? mn & v : 0;
    e[SS__DARTW_AT(rs, 6u + p, j)] = j && nb == 2u ? mne & ve : 0;
}

static void ss__dartw_forward(uint64_t *e, uint32_t lat, uint32_t nb)
{
    uint64_t v = (((uint64_t)1 << lat) - 1u) << 1;
    uint32_t j, rs = ss__dartw_run_len(lat);
    for (j = 0; j < lat; ++j) {
        uint32_t p = j & 1u, q = p ^ 1u;
        uint64_t sw = 0, s = 0, se = 0;
        if (j + 1u < lat) {
            s = ~e[SS__DARTW_AT(rs, 4u + q, j + 1u)] & v;
            if (nb == 2u) {
                sw = ((~e[SS__DARTW_AT(rs, 6u + q, j + 1u)] & v) << 1) & v;
                se = ((~e[SS__DARTW_AT(rs, 2u + q, j + 1u)] & v) >> 1) & v;
            }
        }
        e[SS__DARTW_AT(rs, 8u + p, j)] = ((~e[SS__DARTW_AT(rs, p, j)] & v) >> 1) & v;
        e[SS__DARTW_AT(rs, 10u + p, j)] = sw;
        e[SS__DARTW_AT(rs, 12u + p, j)] = s;
        e[SS__DARTW_AT(rs, 14u + p, j)] = se;
    }
}

/* row j's priorities into *p (pa and pb in turn), the row before's in *q */
SS__STEP void ss__dartw_prios(uint32_t *pa, uint32_t *pb, uint32_t j, uint32_t lat, uint32_t key, uint32_t **p,
                              const uint32_t **q)
{
    *p = (j & 1u) ? pb : pa;
    *q = (j & 1u) ? pa : pb;
    ss__draws(key, (j + SS__DART_PAD) * (lat + 2u * SS__DART_PAD) + SS__DART_PAD, 1u, *p + 1, lat);
}

/* The masks' loop, one body for the reference and AVX2 variants: group_(x, y, sh, w, nw, n,
   ne) ors the comparisons of the 8 sites at x (this row) against y (the row before) into the
   four masks w .. ne at bits sh .. sh + 7. */
#define SS__DARTW_MASKS(name_, attr_, group_)                                                     \
    attr_ void name_(uint64_t *e, uint32_t *pa, uint32_t *pb, uint32_t lat, uint32_t key, uint32_t nb)        \
    {                                                                                              \
        uint32_t ng = (lat + 7u) / 8u, j, g;                                                       \
        for (j = 0; j < lat; ++j) {                                                                \
            uint32_t *p;                                                                           \
            const uint32_t *q;                                                                     \
            uint64_t mw = 0, mnw = 0, mn = 0, mne = 0;                                             \
            ss__dartw_prios(pa, pb, j, lat, key, &p, &q);                                          \
            for (g = 0; g < ng; ++g)                                                               \
                group_(p + 1u + 8u * g, q + 1u + 8u * g, 1u + 8u * g, mw, mnw, mn, mne);           \
            ss__dartw_back(e, j, lat, nb, mw, mnw, mn, mne);                                       \
        }                                                                                          \
        ss__dartw_forward(e, lat, nb);                                                             \
    }

/* the reference: 8 comparisons a direction in a fixed-count loop (compilers vectorise it) */
#define SS__DARTW_GROUP_REF(x_, y_, sh_, w_, nw_, n_, ne_)                                        \
    do {                                                                                           \
        const uint32_t *ss__x = (x_), *ss__y = (y_);                                               \
        uint32_t ss__k, ss__bw = 0, ss__bnw = 0, ss__bn = 0, ss__bne = 0;                          \
        for (ss__k = 0; ss__k < 8u; ++ss__k) {                                                     \
            ss__bw |= (uint32_t)((ss__x - 1)[ss__k] <= ss__x[ss__k]) << ss__k;                     \
            ss__bnw |= (uint32_t)((ss__y - 1)[ss__k] <= ss__x[ss__k]) << ss__k;                    \
            ss__bn |= (uint32_t)(ss__y[ss__k] <= ss__x[ss__k]) << ss__k;                           \
            ss__bne |= (uint32_t)((ss__y + 1)[ss__k] <= ss__x[ss__k]) << ss__k;                    \
        }                                                                                          \
        (w_) |= (uint64_t)ss__bw << (sh_);                                                         \
        (nw_) |= (uint64_t)ss__bnw << (sh_);                                                       \
        (n_) |= (uint64_t)ss__bn << (sh_);                                                         \
        (ne_) |= (uint64_t)ss__bne << (sh_);                                                       \
    } while (0)
SS__DARTW_MASKS(ss__dartw_masks__reference, static, SS__DARTW_GROUP_REF)

#if SS__X86_AVX2
/* AVX2: a <= x as not a > x (unsigned, by the biased signed compare), 8 bits by movemask */
#define SS__DARTW_LE(a_, xv_)                                                                     \
    ((uint64_t)(~(uint32_t)_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(             \
                    _mm256_xor_si256(_mm256_loadu_si256((const __m256i *)(const void *)(a_)),      \
                                     _mm256_set1_epi32((int)0x80000000u)),                         \
                    (xv_)))) &                                                                     \
                0xffu))
#define SS__DARTW_GROUP_AVX2(x_, y_, sh_, w_, nw_, n_, ne_)                                       \
    do {                                                                                           \
        const uint32_t *ss__x = (x_), *ss__y = (y_);                                               \
        __m256i ss__xv = _mm256_xor_si256(_mm256_loadu_si256((const __m256i *)(const void *)ss__x), \
                                          _mm256_set1_epi32((int)0x80000000u));                    \
        (w_) |= SS__DARTW_LE(ss__x - 1, ss__xv) << (sh_);                                          \
        (nw_) |= SS__DARTW_LE(ss__y - 1, ss__xv) << (sh_);                                         \
        (n_) |= SS__DARTW_LE(ss__y, ss__xv) << (sh_);                                              \
        (ne_) |= SS__DARTW_LE(ss__y + 1, ss__xv) << (sh_);                                         \
    } while (0)
SS__DARTW_MASKS(ss__dartw_masks__avx2, static SS__AVX2, SS__DARTW_GROUP_AVX2)
#endif

static void ss__dartw_masks(uint64_t *e, uint32_t *pa, uint32_t *pb, uint32_t lat, uint32_t key, uint32_t nb,
                            int simd)
{
#if SS__X86_AVX2
    if (simd && ss__avx2()) {
        ss__dartw_masks__avx2(e, pa, pb, lat, key, nb);
        return;
    }
#endif
    (void)simd;
    ss__dartw_masks__reference(e, pa, pb, lat, key, nb);
}

/* Sweeps the rows that still hold an undecided site until none does (c, r: the chosen and
   rejected words; the guards and the room past the last row "rejected", so that they never
   count as undecided), each sweep the rows of one parity and then the others: a row's
   neighbours above and below have the other parity, so the rows of a half sweep are
   independent, and the AVX2 loop takes 4 of them at a time with the same results. A visit
   applies the rule twice (the second for the west and east links the first decided) and never
   branches on the data: each sweep still decides the earliest undecided site, whose earlier
   neighbours are all decided, so the sweeps end. (i0, i1): the rows 2 i + p of a half sweep;
   the loops return the least and one past the greatest row left undecided. */
SS__STEP void ss__dartw_visit(const uint64_t *e, uint64_t *c, uint64_t *r, uint32_t rs, uint32_t p, uint32_t i,
                              uint64_t v, uint32_t *nlo, uint32_t *nhi)
{
    size_t o = (size_t)p * rs + 1u + i, a = (size_t)(p ^ 1u) * rs + i + p; /* the row, the one below */
    uint64_t cw = c[o], rw = r[o], um = v & ~(cw | rw), ob, oh;
    uint32_t it, j = 2u * i + p;
    const uint64_t *m = e + o;
    ob = (m[2u * rs] & ~(r[a] << 1)) | (m[4u * rs] & ~r[a]) | (m[6u * rs] & ~(r[a] >> 1)) |
         (m[10u * rs] & ~(r[a + 1u] << 1)) | (m[12u * rs] & ~r[a + 1u]) | (m[14u * rs] & ~(r[a + 1u] >> 1));
    oh = (m[2u * rs] & (c[a] << 1)) | (m[4u * rs] & c[a]) | (m[6u * rs] & (c[a] >> 1)) |
         (m[10u * rs] & (c[a + 1u] << 1)) | (m[12u * rs] & c[a + 1u]) | (m[14u * rs] & (c[a + 1u] >> 1));
    for (it = 0; it < 2u; ++it) {
        /* chosen: no earlier neighbour left unrejected; rejected: an earlier one chosen */
        uint64_t blk = ob | (m[0] & ~(rw << 1)) | (m[8u * rs] & ~(rw >> 1));
        uint64_t hit = oh | (m[0] & (cw << 1)) | (m[8u * rs] & (cw >> 1));
        uint64_t nc = um & ~blk, nr = um & hit;
        cw |= nc;
        rw |= nr;
        um &= ~(nc | nr);
    }
    c[o] = cw;
    r[o] = rw;
    *nlo = um && j < *nlo ? j : *nlo;
    *nhi = um && j + 1u > *nhi ? j + 1u : *nhi;
}

static void ss__dartw_half__reference(const uint64_t *e, uint64_t *c, uint64_t *r, uint32_t rs, uint32_t p,
                                      uint32_t i0, uint32_t i1, uint64_t v, uint32_t *nlo, uint32_t *nhi)
{
    uint32_t i;
    for (i = i0; i < i1; ++i) ss__dartw_visit(e, c, r, rs, p, i, v, nlo, nhi);
}

#if SS__X86_AVX2
static SS__AVX2 void ss__dartw_half__avx2(const uint64_t *e, uint64_t *c, uint64_t *r, uint32_t rs, uint32_t p,
                                         uint32_t i0, uint32_t i1, uint64_t v, uint32_t *nlo, uint32_t *nhi)
{
    const __m256i vv = _mm256_set1_epi64x((int64_t)v), zero = _mm256_setzero_si256();
    uint32_t i;
#define SS__DARTW_LD(a) _mm256_loadu_si256((const __m256i *)(const void *)(a))
#define SS__DARTW_AN(a, b) _mm256_andnot_si256((b), (a)) /* a & ~b */
    for (i = i0; i < i1; i += 4u) {
        size_t o = (size_t)p * rs + 1u + i, a = (size_t)(p ^ 1u) * rs + i + p;
        const uint64_t *m = e + o;
        __m256i cw = SS__DARTW_LD(c + o), rw = SS__DARTW_LD(r + o);
        __m256i ca = SS__DARTW_LD(c + a), ra = SS__DARTW_LD(r + a), cb = SS__DARTW_LD(c + a + 1u),
                rb = SS__DARTW_LD(r + a + 1u);
        __m256i m0 = SS__DARTW_LD(m), m1 = SS__DARTW_LD(m + 2u * rs), m2 = SS__DARTW_LD(m + 4u * rs),
                m3 = SS__DARTW_LD(m + 6u * rs), m4 = SS__DARTW_LD(m + 8u * rs), m5 = SS__DARTW_LD(m + 10u * rs),
                m6 = SS__DARTW_LD(m + 12u * rs), m7 = SS__DARTW_LD(m + 14u * rs);
        __m256i um = SS__DARTW_AN(vv, _mm256_or_si256(cw, rw)), ob, oh;
        uint32_t it, und;
        ob = _mm256_or_si256(_mm256_or_si256(SS__DARTW_AN(m1, _mm256_slli_epi64(ra, 1)), SS__DARTW_AN(m2, ra)),
                             _mm256_or_si256(SS__DARTW_AN(m3, _mm256_srli_epi64(ra, 1)),
                                             SS__DARTW_AN(m5, _mm256_slli_epi64(rb, 1))));
        ob = _mm256_or_si256(ob, _mm256_or_si256(SS__DARTW_AN(m6, rb), SS__DARTW_AN(m7, _mm256_srli_epi64(rb, 1))));
        oh = _mm256_or_si256(_mm256_or_si256(_mm256_and_si256(m1, _mm256_slli_epi64(ca, 1)), _mm256_and_si256(m2, ca)),
                             _mm256_or_si256(_mm256_and_si256(m3, _mm256_srli_epi64(ca, 1)),
                                             _mm256_and_si256(m5, _mm256_slli_epi64(cb, 1))));
        oh = _mm256_or_si256(oh, _mm256_or_si256(_mm256_and_si256(m6, cb), _mm256_and_si256(m7, _mm256_srli_epi64(cb, 1))));
        for (it = 0; it < 2u; ++it) {
            __m256i blk = _mm256_or_si256(ob, _mm256_or_si256(SS__DARTW_AN(m0, _mm256_slli_epi64(rw, 1)),
                                                              SS__DARTW_AN(m4, _mm256_srli_epi64(rw, 1))));
            __m256i hit = _mm256_or_si256(oh, _mm256_or_si256(_mm256_and_si256(m0, _mm256_slli_epi64(cw, 1)),
                                                              _mm256_and_si256(m4, _mm256_srli_epi64(cw, 1))));
            __m256i nc = SS__DARTW_AN(um, blk), nr = _mm256_and_si256(um, hit);
            cw = _mm256_or_si256(cw, nc);
            rw = _mm256_or_si256(rw, nr);
            um = SS__DARTW_AN(um, _mm256_or_si256(nc, nr));
        }
        _mm256_storeu_si256((__m256i *)(void *)(c + o), cw);
        _mm256_storeu_si256((__m256i *)(void *)(r + o), rw);
        /* lanes left undecided (the room past the last row never is) */
        und = ~(uint32_t)_mm256_movemask_pd(_mm256_castsi256_pd(_mm256_cmpeq_epi64(um, zero))) & 15u;
        if (und) {
            uint32_t jl = 2u * (i + ss__ctz64(und)) + p, jh = 2u * (i + ss__top64(und)) + p + 1u;
            if (jl < *nlo) *nlo = jl;
            if (jh > *nhi) *nhi = jh;
        }
    }
#undef SS__DARTW_LD
#undef SS__DARTW_AN
}
#endif

static int ss__dartw_resolve(const uint64_t *e, uint64_t *c, uint64_t *r, uint32_t lat, int simd)
{
    uint64_t v = (((uint64_t)1 << lat) - 1u) << 1;
    uint32_t lo = 0, hi = lat, rs = ss__dartw_run_len(lat), p, sweeps = 0;
#if SS__X86_AVX2
    simd = simd && ss__avx2();
#endif
    while (lo < hi) {
        if (sweeps++ == lat * lat) return SS_ERR_ARG; /* cannot happen: a sweep decides a site */
        uint32_t nlo = hi, nhi = lo;
        for (p = 0; p < 2u; ++p) {
            uint32_t i0 = (lo + 1u - p) / 2u, i1 = (hi + 1u - p) / 2u; /* 2 i + p in [lo, hi) */
            if (i0 >= i1) continue;
#if SS__X86_AVX2
            if (simd) {
                ss__dartw_half__avx2(e, c, r, rs, p, i0, i1, v, &nlo, &nhi);
                continue;
            }
#endif
            ss__dartw_half__reference(e, c, r, rs, p, i0, i1, v, &nlo, &nhi);
        }
        (void)simd;
        lo = nlo;
        hi = nhi;
    }
    return SS_OK;
}

/* out[k] = draw of the area at sel[k] = row << 8 | column from the stream key (indexed by the
   site, as in ss__dart_run), for k < m rounded up to 8 */
SS__STEP void ss__dartw_draws_run(const uint32_t *sel, uint32_t m, uint32_t wpad, uint32_t key, uint32_t *out)
{
    uint32_t g, k, u[8];
    for (g = 0; g < m; g += 8u) { /* (the sites first: out may be sel, for all the compiler knows) */
        uint32_t *o = out + g;
        for (k = 0; k < 8u; ++k) u[k] = ((sel[g + k] >> 8) + SS__DART_PAD) * wpad + SS__DART_PAD + (sel[g + k] & 0xffu);
        for (k = 0; k < 8u; ++k) o[k] = ss__rand(key, u[k]);
    }
}
SS__TWICE(ss__dartw_draws, ss__dartw_draws_run,
          (const uint32_t *sel, uint32_t m, uint32_t wpad, uint32_t key, uint32_t *out),
          (sel, m, wpad, key, out))

/* The contract of ss__dartrow_build for 2 <= lat <= SS__DARTW_LMAX and e2 <= 4; simd: the
   loops compiled for AVX2 where the machine has it (the same bits either way). */
static int ss__dartw_build(uint32_t seed, uint32_t n, uint32_t e2, uint32_t jit, uint32_t lat,
                           void *xy, uint32_t *chosen, const ss__arena *ar, int short_ok, int simd)
{
    ss__arena a, *pa = NULL;
    uint32_t wpad = lat + 2u * SS__DART_PAD, st = ss__dartw_stride(lat), key = ss__key(seed, 0);
    uint32_t rs = ss__dartw_run_len(lat);
    uint32_t kx = ss__key(seed, 1), ky = ss__key(seed, 2), hb, nacc = 0, j, k, q, b, want, nt;
    uint32_t thr, eq, neq, seen, *pr, *sel, *pri, *hist, *tie, *off, *span;
    uint32_t l8 = 8u * (((uint32_t)ss__dart_most(lat, e2) + 7u) / 8u);
    uint64_t *e, *c, *r, lo;
    ss__dart_edge eg;
    unsigned char *blk;
    int res;
    if (ar) {
        a = *ar;
        pa = &a;
    }
    blk = ss__dartw_bytes(n, lat, e2) ? (unsigned char *)ss__aalloc(pa, ss__dartw_bytes(n, lat, e2) - 8u) : NULL;
    if (!blk) return SS_ERR_NOMEM;
    hb = ss__dart_hist_bits(n);
    e = (uint64_t *)(void *)blk;
    c = e + 16u * (size_t)rs;
    r = c + 2u * (size_t)rs;
    pr = (uint32_t *)(void *)(r + 2u * (size_t)rs);
    sel = pr + 2u * st;
    pri = sel + l8;
    tie = pri + l8;
    hist = tie + l8;
    off = hist + ((size_t)1 << hb);
    span = off + lat;
    STRATSAMP_MEMSET(e, 0, sizeof(uint64_t) * 18u * (size_t)rs); /* the masks and c */
    STRATSAMP_MEMSET(r, 0xff, sizeof(uint64_t) * 2u * (size_t)rs);
    for (j = 0; j < lat; ++j) r[SS__DARTW_AT(rs, j & 1u, j)] = 0;
    STRATSAMP_MEMSET(pr, 0, sizeof(uint32_t) * 2u * st);
    STRATSAMP_MEMSET(hist, 0, (size_t)4u << hb);
    if (e2 <= 1u) { /* no neighbour: every site is chosen */
        for (j = 0; j < lat; ++j) c[SS__DARTW_AT(rs, j & 1u, j)] = (((uint64_t)1 << lat) - 1u) << 1;
    } else {
        ss__dartw_masks(e, pr, pr + st, lat, key, e2 == 2u ? 1u : 2u, simd);
        res = ss__dartw_resolve(e, c, r, lat, simd);
        if (res != SS_OK) goto done;
    }
    /* the chosen areas in raster order (the group of 8 past the last one padded), their
       priorities and the histogram of those */
    for (j = 0; j < lat; ++j) {
        uint64_t m = c[SS__DARTW_AT(rs, j & 1u, j)];
        while (m) {
            if (nacc == l8) { /* cannot happen: no set chooses more */
                res = SS_ERR_ARG;
                goto done;
            }
            sel[nacc++] = j << 8 | (ss__ctz64(m) - 1u);
            m &= m - 1u;
        }
    }
    for (k = nacc; k < l8; ++k) sel[k] = 0;
    if (simd)
        ss__dartw_draws(sel, nacc, wpad, key, pri);
    else
        ss__dartw_draws_run(sel, nacc, wpad, key, pri);
    for (k = 0; k < nacc; ++k) hist[pri[k] >> (32u - hb)]++;
    *chosen = nacc;
    if (nacc < n) {
        if (!short_ok || !nacc) {
            res = -100; /* shortfall: the caller retries on a finer lattice */
            goto done;
        }
        n = nacc; /* every area chosen, kept */
    }
    /* keep the n darts thrown first: the n smallest priorities, of those equal to the n-th
       the first eq in raster order */
    b = ss__dart_bucket(hist, n, &want);
    for (k = 0, nt = 0; k < nacc; ++k) { /* (written always, kept for the bucket: no branch) */
        tie[nt] = pri[k];
        nt += (pri[k] >> (32u - hb)) == b;
    }
    thr = ss__dart_threshold(tie, nt, want, &eq, &neq);
    (void)neq;
    /* area i spans [lo_i, lo_(i+1)) per axis (ss__dart_edges' steps); its sample lies in the
       central jit/256: off[i] + (h span[i]) / 2^32 (ss__dart_coord's terms; both fit 32 bits
       from L = 2 on) */
    ss__dart_edge_init(&eg, lat);
    lo = 0;
    for (j = 0; j < lat; ++j) {
        uint64_t acc = ss__dart_edge_next(&eg), w, am;
        w = acc - lo;
        am = (w * (256u - jit)) >> 9;
        off[j] = (uint32_t)(lo + am);
        span[j] = (uint32_t)(w - 2u * am);
        lo = acc;
    }
    /* the kept areas, in raster order, to the front of sel (each chosen one is written at q,
       which moves on only for a kept one), then their x and y draws (over pri and tie, no
       longer needed) and points */
    for (k = 0, q = 0, seen = 0; k < nacc; ++k) { /* (no exit at the n-th kept: none after it is kept) */
        uint32_t pu = pri[k], tied = pu == thr;
        sel[q] = sel[k];
        q += (pu < thr) | (tied & (seen < eq));
        seen += tied;
    }
    if (q != n) { /* the counts always meet */
        res = SS_ERR_ARG;
        goto done;
    }
    for (k = n; k < 8u * ((n + 7u) / 8u); ++k) sel[k] = 0;
    if (simd) {
        ss__dartw_draws(sel, n, wpad, kx, pri);
        ss__dartw_draws(sel, n, wpad, ky, tie);
    } else {
        ss__dartw_draws_run(sel, n, wpad, kx, pri);
        ss__dartw_draws_run(sel, n, wpad, ky, tie);
    }
    for (k = 0; k < n; ++k) {
        uint32_t ci = sel[k] & 0xffu, cj = sel[k] >> 8;
        ss__st(xy, 2u * (size_t)k, off[ci] + (uint32_t)(((uint64_t)pri[k] * span[ci]) >> 32));
        ss__st(xy, 2u * (size_t)k + 1u, off[cj] + (uint32_t)(((uint64_t)tie[k] * span[cj]) >> 32));
    }
    res = (int)n;
done:
    ss__afree(pa, blk);
    return res;
}

/* exclusion2 <= 4: one word a row where the lattice allows, else bit rows; the bytes either
   takes in a block */
static int ss__dart_words(uint32_t seed, uint32_t n, uint32_t e2, uint32_t jit, uint32_t lat, void *xy,
                          uint32_t *chosen, const ss__arena *ar, int short_ok)
{
    if (lat >= 2u && lat <= SS__DARTW_LMAX)
        return ss__dartw_build(seed, n, e2, jit, lat, xy, chosen, ar, short_ok, 1);
    return ss__dartrow_build(seed, n, e2, jit, lat, xy, chosen, ar, short_ok);
}

SS__INLINE size_t ss__dart_words_bytes(uint32_t n, uint32_t lat, uint32_t e2)
{
    return lat >= 2u && lat <= SS__DARTW_LMAX ? ss__dartw_bytes(n, lat, e2) : ss__dartrow_bytes(n, lat, e2);
}

static int ss__dart_generate(uint32_t seed, uint32_t n, const ss_dartstrat_params *p, void *xy,
                           uint32_t *lattice)
{
    uint32_t lat, nacc = 0;
    if (n > SS__DART_NMAX) return SS_ERR_TOO_LARGE;
    lat = ss__dart_lattice(n, p->exclusion2);
    for (;;) {
        int r;
        if (lat > SS__DART_LMAX) return SS_ERR_TOO_LARGE;
        if (p->exclusion2 <= 4u)
            r = ss__dart_words(seed, n, p->exclusion2, p->jitter, lat, xy, &nacc, NULL, 0);
        else
            r = ss__dart_run(seed, n, p->exclusion2, p->jitter, lat, xy, &nacc);
        if (r > -100) {
            if (r > 0 && lattice) *lattice = lat;
            return r;
        }
        lat += 1u + lat / 128u; /* too few areas (rare): a finer lattice */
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
    if (!ss__dart_check(p)) return SS_ERR_ARG;
    if (!ss__fits(n, 4)) return SS_ERR_TOO_LARGE;
    return ss__dart_generate(seed, n, p, xy, lattice);
}

static int ss__gen_dartstrat(uint32_t seed, uint32_t n, void *xy)
{
    ss_dartstrat_params p;
    ss_dartstrat_defaults(&p);
    return ss__dart_generate(seed, n, &p, xy, NULL);
}

#ifndef STRATSAMP_NO_SAMPLER
/* The renderer sampler's dartstrat patterns: ss__gen_dartstrat's points (the defaults), their
   memory from the scratch init took, ss__dartstrat_scratch_size(spp): room for the lattice and
   three finer ones (the retries of a set that falls short), on one word a row or bit rows as
   ss__dart_generate takes them. A set still short on the last of them (three rare events in a
   row) is kept whole, and ss__smp_make completes it with further sets, as it does Poisson's. */
/* (for a set of n on lattice lat = ss__dart_lattice(n, 4), which the pattern computes once) */
static size_t ss__dartstrat_scratch_lat(uint32_t n, uint32_t lat)
{
    uint32_t i;
    size_t most = 0, b;
    for (i = 0; i < 4u; ++i, lat += 1u + lat / 128u) {
        b = ss__dart_words_bytes(n, lat, 4u);
        if (!b) return 0;
        if (b > most) most = b;
    }
    return most;
}

static size_t ss__dartstrat_scratch_size(uint32_t n)
{
    if (n == 0 || n > SS__DART_NMAX) return 0;
    return ss__dartstrat_scratch_lat(n, ss__dart_lattice(n, 4u));
}

static int ss__smp_make_dartstrat(uint32_t seed, uint32_t n, void *xy, void *scratch)
{
    ss__arena a;
    uint32_t lat = ss__dart_lattice(n, 4u), nacc = 0, i;
    a.at = (unsigned char *)scratch;
    a.left = ss__dartstrat_scratch_lat(n, lat);
    for (i = 0;; ++i, lat += 1u + lat / 128u) {
        int r = ss__dart_words(seed, n, 4u, 128u, lat, xy, &nacc, &a, i == 3u);
        if (r > -100) return r;
    }
}
#endif

/* ---- dart-throw jittered (dartstrat-jittered) ---------------------------------------------- */

/* SS__DARTJIT_L pools of SS__DARTJIT_K candidates each: the cells of one phase of a row take them in
   turn (lane j = ((x - 1) / 2) mod 32 for column x), so that 16 or 32 cells of a row can be
   placed at once and none waits for another's choice. A candidate is the top 8 bits of a draw
   per axis (a sub-box of 1/256 of the cell); the point placed there takes the low 24 bits of
   the cell's own draw, whose top 8 bits refill the slot. SS__DARTJIT_E is the margin, in units of
   2^s, for the errors of the 16-bit geometry (see ss__dartjit_nbr); streams are dims SS__DARTJIT_DIM +
   0 (x), + 1 (y): the refills and the first phase's jitter, indexed by cell, slot k of lane
   j's first fill by n + 32 k + j (the lane, not its storage place, so the layouts agree);
   + 2, + 3: the fallback x, y by cell. */
#define SS__DARTJIT_K 8u
#define SS__DARTJIT_L 32u
#define SS__DARTJIT_E 56u
#define SS__DARTJIT_DIM 0x60u

/* The pools: slot k of lane j at [k][ss__dartjit_slot(lay, j)], in the order in which the run's
   vector loop holds its lanes (chosen per run; the portable loops take AVX2's). */
typedef struct ss__dartjit_pool {
    uint8_t hx[SS__DARTJIT_K][SS__DARTJIT_L], hy[SS__DARTJIT_K][SS__DARTJIT_L];
} ss__dartjit_pool;

typedef struct ss__dartjit {
    uint32_t nx, ny, s, floor_q, lgx; /* lgx: log2 nx, or 32 when nx is not a power of two */
    uint32_t lay;               /* the pools' layout: 0 AVX2's (and the portable loops'), 1 AVX-512's */
    uint64_t whx, why, rg;      /* the widest cell of each axis (plus slack), the floor distance */
    uint32_t kx, ky, kfx, kfy, bx, by; /* bx, by: floor(wh / 2^s) + 1 per axis */
    ss__dartjit_pool *pool;
    void *xy;
#if SS__X86_AVX2
    uint32_t lw[64]; /* the vector loops' column bounds, where they are stepped */
#endif
} ss__dartjit;

/* The exact upper bound of cell c of m: floor(((c + 1) 2^32 + m - 1) / m) (its lower one is
   ss__cell_lo; ss__dartjit_step steps both). */
SS__INLINE uint64_t ss__dartjit_hi(uint32_t c, uint32_t m)
{
    return (((uint64_t)(c + 1u) << 32) + (m - 1u)) / m;
}

/* The slot position of lane j (of column x: j = ((x - 1) / 2) mod 32) in the pools: AVX2's
   order holds each half of 16 lanes as its even lanes then its odd ones, AVX-512's holds lane
   4u + t at 8t + u (the orders in which the loops unpack the points). */
SS__INLINE uint32_t ss__dartjit_slot(uint32_t lay, uint32_t j)
{
    if (lay) return ((j & 3u) << 3) | (j >> 2);
    return (j & 16u) | ((j >> 1) & 7u) | ((j & 1u) << 3);
}

/* The bounds of cells c, c + 2, c + 4, ... of m, stepped without a division: lo = ss__cell_lo
   = floor((c 2^k + m - 1) / m) 2^(32-k) (k = 24, or 32 beyond 2^24 cells) and the exact
   hi = floor(((c + 1) 2^32 + m - 1) / m), each kept as quotient and remainder. */
typedef struct ss__dartjit_step {
    uint64_t lq, lr, hq, hr, ldq, ldr, hdq, hdr, m;
    unsigned lk;
} ss__dartjit_step;

static void ss__dartjit_step_init(ss__dartjit_step *t, uint32_t c, uint32_t m)
{
    unsigned k = m <= ((uint32_t)1 << 24) ? 24u : 32u;
    uint64_t tl = ((uint64_t)c << k) + (m - 1u), th = ((uint64_t)c << 32) + ((uint64_t)1 << 32) + (m - 1u);
    uint64_t dl = (uint64_t)2 << k, dh = (uint64_t)2 << 32;
    t->m = m;
    t->lk = 32u - k;
    t->lq = tl / m;
    t->lr = tl % m;
    t->hq = th / m;
    t->hr = th % m;
    t->ldq = dl / m;
    t->ldr = dl % m;
    t->hdq = dh / m;
    t->hdr = dh % m;
}

SS__INLINE void ss__dartjit_step_next(ss__dartjit_step *t)
{
    t->lq += t->ldq;
    t->lr += t->ldr;
    if (t->lr >= t->m) {
        t->lr -= t->m;
        t->lq++;
    }
    t->hq += t->hdq;
    t->hr += t->hdr;
    if (t->hr >= t->m) {
        t->hr -= t->m;
        t->hq++;
    }
}

/* The pick. Candidate k of the lane at slot position p lies at (B + (h_k w) >> 16) per axis,
   in units of 2^s relative to the cell's origin (B the axis's B = wh >> s, w = the cell's
   width >> s, h_k the slot's 8 bits << 8 | 0x80: its sub-box's middle); neighbour j is given by thresholds t[4j .. 4j+3] =
   (x1, x2, y1, y2): per axis a = max(c - x1, 0) | max(x2 - c, 0), a lower bound of the
   distance in units (one term is always 0), and the score of candidate k is the least over
   the neighbours of min((ax^2 >> 16) + (ay^2 >> 16), 65535). Returns the first candidate of
   the largest score and that score in *best. */
SS__STEP uint32_t ss__dartjit_pick(const ss__dartjit *d, uint32_t p, uint32_t wux, uint32_t wuy,
                            const uint16_t *t, uint32_t nn, uint32_t *best)
{
    /* uint16_t arithmetic on local arrays: compilers vectorise the candidate loops */
    uint32_t j, k, bk = 0;
    uint16_t cx[SS__DARTJIT_K], cy[SS__DARTJIT_K], sc[SS__DARTJIT_K];
    for (k = 0; k < SS__DARTJIT_K; ++k) {
        cx[k] = (uint16_t)(d->bx + (((((uint32_t)d->pool->hx[k][p] << 8) | 0x80u) * wux) >> 16));
        cy[k] = (uint16_t)(d->by + (((((uint32_t)d->pool->hy[k][p] << 8) | 0x80u) * wuy) >> 16));
        sc[k] = 0xffffu;
    }
    for (j = 0; j < nn; ++j) {
        uint16_t x1 = t[4u * j], x2 = t[4u * j + 1u], y1 = t[4u * j + 2u], y2 = t[4u * j + 3u];
        for (k = 0; k < SS__DARTJIT_K; ++k) {
            uint16_t a = cx[k], b = cy[k], qx, qy, v;
            uint16_t ax = (uint16_t)((a > x1 ? (uint16_t)(a - x1) : 0u) | (x2 > a ? (uint16_t)(x2 - a) : 0u));
            uint16_t ay = (uint16_t)((b > y1 ? (uint16_t)(b - y1) : 0u) | (y2 > b ? (uint16_t)(y2 - b) : 0u));
            qx = (uint16_t)(((uint32_t)ax * ax) >> 16);
            qy = (uint16_t)(((uint32_t)ay * ay) >> 16);
            v = (uint16_t)(qx + qy);
            if (v < qx) v = 0xffffu;
            sc[k] = sc[k] < v ? sc[k] : v;
        }
    }
    { /* the first largest, by selects (the scores' order is random: a branch would miss) */
        uint32_t sb = sc[0];
        for (k = 1; k < SS__DARTJIT_K; ++k) {
            uint32_t gt = sc[k] > sb;
            bk = gt ? k : bk;
            sb = gt ? sc[k] : sb;
        }
        *best = sb;
    }
    return bk;
}

/* The thresholds of the neighbour stored at q on both axes, sx, sy its side per axis: < 0 when
   it lies below the candidates (a cell before this one on that axis), > 0 above, 0 in the same
   column or row. Its position in units relative to the cell's origin lo - wh - 2^s is
   floor(v / 2^s) + base with base = floor(wh / 2^s) + 1 - floor(lo / 2^s), within (-1, 2) of
   the exact (v - lo + wh) / 2^s + 1 (so never below 0, and below 65003); the candidates'
   positions are within [-1, 4) of their points' plus half a sub-box (at most 21667 / 512 <
   43 units), so a margin of 56 units (51 needed) keeps every score a lower bound. */
SS__PDISK_HOT void ss__dartjit_nbr(const ss__dartjit *d, size_t q, int sx, int sy, uint32_t basex,
                       uint32_t basey, uint16_t *t)
{
    uint32_t rx = ((ss__ld(d->xy, 2u * q) >> d->s) + basex) & 0xffffu;
    uint32_t ry = ((ss__ld(d->xy, 2u * q + 1u) >> d->s) + basey) & 0xffffu;
    t[0] = (uint16_t)(sx > 0 ? 0xffffu : rx + SS__DARTJIT_E);
    t[1] = (uint16_t)(sx < 0 ? 0u : (rx > SS__DARTJIT_E ? rx - SS__DARTJIT_E : 0u));
    t[2] = (uint16_t)(sy > 0 ? 0xffffu : ry + SS__DARTJIT_E);
    t[3] = (uint16_t)(sy < 0 ? 0u : (ry > SS__DARTJIT_E ? ry - SS__DARTJIT_E : 0u));
}

/* The neighbours each phase looks at (dx, dy): phase 1 (odd x, odd y) the 4 diagonal ones,
   phase 2 (odd x, even y) the 4 edge ones, phase 3 (even x, odd y) all 8. */
static const signed char ss__dartjit_nb[8][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1},
                                            {-1, 0},  {1, 0},  {0, -1}, {0, 1}};
/* the bits of ss__dartjit_nb's entries with dx < 0, dy < 0, dx > 0, dy > 0 */
#define SS__DARTJIT_WEST 0x15u
#define SS__DARTJIT_SOUTH 0x43u
#define SS__DARTJIT_EAST 0x2au
#define SS__DARTJIT_NORTH 0x8cu

#if SS__X86_AVX2
/* The lanes (bit j: lane j) of a movemask of 16 words in AVX2's slot order. */
SS__INLINE uint32_t ss__dartjit_lanes16(uint32_t m)
{
    uint32_t j, r = 0;
    if (!m) return 0;
    for (j = 0; j < 16u; ++j)
        if ((m >> (2u * ss__dartjit_slot(0, j))) & 1u) r |= (uint32_t)1 << j;
    return r;
}
#endif

/* The fallback: no candidate keeps the floor, so a point at least rg inside the cell on both
   axes (at least rg from any point of another cell); the pool stays as it is. */
static void ss__dartjit_fallback(ss__dartjit *d, uint32_t c, uint32_t lox, uint64_t wx, uint32_t loy, uint64_t wy)
{
    uint64_t gx = wx - 2u * d->rg, gy = wy - 2u * d->rg;
    ss__st(d->xy, 2u * (size_t)c, lox + (uint32_t)d->rg + (uint32_t)(((uint64_t)ss__rand(d->kfx, c) * gx) >> 32));
    ss__st(d->xy, 2u * (size_t)c + 1u,
           loy + (uint32_t)d->rg + (uint32_t)(((uint64_t)ss__rand(d->kfy, c) * gy) >> 32));
}

#if SS__X86_AVX2
/* The fallback of the lanes set in m (bit j: cell x0 + 2j of row y) of a vector block; the
   cells' bounds from ss__cell_lo (those the blocks step to). */
static void ss__dartjit_fallbacks(ss__dartjit *d, uint32_t y, uint32_t x0, uint32_t cnt, uint32_t m, uint32_t loy,
                             uint64_t wy)
{
    uint32_t j;
    for (j = 0; j < cnt; ++j)
        if ((m >> j) & 1u) {
            uint32_t x = x0 + 2u * j, lox = ss__cell_lo(x, d->nx);
            ss__dartjit_fallback(d, y * d->nx + x, lox, ss__dartjit_hi(x, d->nx) - lox, loy, wy);
        }
}
#endif

/* Places the point of cell (x, y) of phase 1..3, bounds lo + [0, w) per axis: one body, with
   the portable pick (ss__dartjit_place) or AVX2's (ss__dartjit_place_avx2), the same point. */
#define SS__DARTJIT_PLACE(name_, attr_, pick_)                                                     \
    attr_ void name_(ss__dartjit *d, uint32_t x, uint32_t y, unsigned phase, uint32_t lox, uint64_t wx, \
                     uint32_t loy, uint64_t wy)                                                    \
    {                                                                                              \
        uint32_t nn = 0, j, bk, score, c = y * d->nx + x, rx, ry;                                  \
        uint32_t p = ss__dartjit_slot(d->lay, ((x - 1u) >> 1) & 31u);                              \
        uint32_t basex = d->bx - (lox >> d->s), basey = d->by - (loy >> d->s);                     \
        /* the phase's neighbours (bit j: ss__dartjit_nb[j]) less those past the grid's edges */   \
        uint32_t has = phase == 2u ? 0xf0u : phase == 1u ? 0x0fu : 0xffu;                          \
        ss__dartjit_pool *pl = d->pool;                                                            \
        uint16_t t[32];                                                                            \
        has &= (x == 0 ? 0xffu ^ SS__DARTJIT_WEST : 0xffu) & (y == 0 ? 0xffu ^ SS__DARTJIT_SOUTH : 0xffu); \
        has &= (x + 1u >= d->nx ? 0xffu ^ SS__DARTJIT_EAST : 0xffu) &                              \
               (y + 1u >= d->ny ? 0xffu ^ SS__DARTJIT_NORTH : 0xffu);                              \
        while (has) {                                                                              \
            int dx, dy;                                                                            \
            j = ss__ctz32(has);                                                                    \
            has &= has - 1u;                                                                       \
            dx = ss__dartjit_nb[j][0];                                                             \
            dy = ss__dartjit_nb[j][1];                                                             \
            ss__dartjit_nbr(d, (size_t)(y + (uint32_t)dy) * d->nx + (x + (uint32_t)dx), dx, dy, basex, basey, \
                       t + 4u * nn);                                                               \
            ++nn;                                                                                  \
        }                                                                                          \
        bk = pick_(d, p, (uint32_t)(wx >> d->s), (uint32_t)(wy >> d->s), t, nn, &score);           \
        if (score < d->floor_q) {                                                                  \
            ss__dartjit_fallback(d, c, lox, wx, loy, wy);                                          \
            return;                                                                                \
        }                                                                                          \
        rx = ss__rand(d->kx, c);                                                                   \
        ry = ss__rand(d->ky, c);                                                                   \
        ss__st(d->xy, 2u * (size_t)c,                                                              \
               lox + (uint32_t)(((uint64_t)(((uint32_t)pl->hx[bk][p] << 24) | (rx & 0xffffffu)) * wx) >> 32)); \
        ss__st(d->xy, 2u * (size_t)c + 1u,                                                         \
               loy + (uint32_t)(((uint64_t)(((uint32_t)pl->hy[bk][p] << 24) | (ry & 0xffffffu)) * wy) >> 32)); \
        pl->hx[bk][p] = (uint8_t)(rx >> 24);                                                       \
        pl->hy[bk][p] = (uint8_t)(ry >> 24);                                                       \
    }
SS__DARTJIT_PLACE(ss__dartjit_place, SS__STEP, ss__dartjit_pick)

#if SS__X86_AVX2
#if (defined(__GNUC__) || defined(__clang__))
#define SS__DARTJIT_AVX2_HOT static inline __attribute__((always_inline, target("avx2")))
#else
#define SS__DARTJIT_AVX2_HOT static inline
#endif

/* ss__dartjit_pick with the 8 candidates in the 16-bit lanes of one register: the same scores
   (the sum's saturation is the portable test), the first largest by the minimum position of
   their complements */
typedef char ss__dartjit_k_is_8[SS__DARTJIT_K == 8u ? 1 : -1];
SS__DARTJIT_AVX2_HOT uint32_t ss__dartjit_pick_avx2(const ss__dartjit *d, uint32_t p, uint32_t wux,
                                                    uint32_t wuy, const uint16_t *t, uint32_t nn,
                                                    uint32_t *best)
{
    const ss__dartjit_pool *pl = d->pool;
    const __m128i ones = _mm_set1_epi16(-1), mid = _mm_set1_epi16(0x80);
    __m128i hx = _mm_setr_epi16(pl->hx[0][p], pl->hx[1][p], pl->hx[2][p], pl->hx[3][p], pl->hx[4][p],
                                pl->hx[5][p], pl->hx[6][p], pl->hx[7][p]);
    __m128i hy = _mm_setr_epi16(pl->hy[0][p], pl->hy[1][p], pl->hy[2][p], pl->hy[3][p], pl->hy[4][p],
                                pl->hy[5][p], pl->hy[6][p], pl->hy[7][p]);
    __m128i cx = _mm_add_epi16(_mm_set1_epi16((short)(uint16_t)d->bx),
                               _mm_mulhi_epu16(_mm_or_si128(_mm_slli_epi16(hx, 8), mid), _mm_set1_epi16((short)(uint16_t)wux)));
    __m128i cy = _mm_add_epi16(_mm_set1_epi16((short)(uint16_t)d->by),
                               _mm_mulhi_epu16(_mm_or_si128(_mm_slli_epi16(hy, 8), mid), _mm_set1_epi16((short)(uint16_t)wuy)));
    __m128i sc = ones, m;
    uint32_t j, r;
    for (j = 0; j < nn; ++j) {
        const uint16_t *q = t + 4u * j;
        __m128i ax = _mm_or_si128(_mm_subs_epu16(cx, _mm_set1_epi16((short)q[0])), _mm_subs_epu16(_mm_set1_epi16((short)q[1]), cx));
        __m128i ay = _mm_or_si128(_mm_subs_epu16(cy, _mm_set1_epi16((short)q[2])), _mm_subs_epu16(_mm_set1_epi16((short)q[3]), cy));
        sc = _mm_min_epu16(sc, _mm_adds_epu16(_mm_mulhi_epu16(ax, ax), _mm_mulhi_epu16(ay, ay)));
    }
    m = _mm_minpos_epu16(_mm_xor_si128(sc, ones));
    r = (uint32_t)_mm_cvtsi128_si32(m);
    *best = 0xffffu - (r & 0xffffu);
    return (r >> 16) & 7u;
}
SS__DARTJIT_PLACE(ss__dartjit_place_avx2, SS__DARTJIT_AVX2_HOT, ss__dartjit_pick_avx2)

/* The candidates' scores of a block (ss__dartjit_block_avx2 and _avx512: one body, its lanes'
   ops in each width): for each of the SS__DARTJIT_K candidates of each lane, its position
   (cx, cy) in units from the pool's bytes, the least squared distance (in units, less the
   margin E) to the neighbours the phase has, and the first candidate of the largest score
   (bs its score, bi its slot, bhx, bhy its bits as words). lo, mid, hi: the neighbours in rows
   y - 1, y, y + 1; h: the pools' half (AVX2 takes 16 of the 32 lanes' bytes). */
#define SS__DARTJIT_SCORES(w_, vec_, hot_)                                                         \
    hot_ void ss__dartjit_scores_##w_(const ss__dartjit_pool *pl, uint32_t h, unsigned phase,      \
                                    const ss__dartjit_rowpts_##w_ *lo, const ss__dartjit_rowpts_##w_ *mid, \
                                    const ss__dartjit_rowpts_##w_ *hi, vec_ cbx, vec_ cby, vec_ wuv, vec_ wuy, \
                                    vec_ *bs, vec_ *bi, vec_ *bhx, vec_ *bhy)                      \
    {                                                                                              \
        const vec_ ev = ss__dartjit_w_##w_((uint16_t)SS__DARTJIT_E), ones = ss__dartjit_w_##w_(0xffffu); \
        /* the thresholds: below (+ E), above (- E) */                                             \
        vec_ lopx = ss__dartjit_adds_##w_(lo->ox, ev), lopy = ss__dartjit_adds_##w_(lo->oy, ev);   \
        vec_ lorx = ss__dartjit_subs_##w_(lo->rx, ev), lory = ss__dartjit_adds_##w_(lo->ry, ev);   \
        vec_ hipx = ss__dartjit_adds_##w_(hi->ox, ev), himy = ss__dartjit_subs_##w_(hi->oy, ev);   \
        vec_ hirx = ss__dartjit_subs_##w_(hi->rx, ev), hiry = ss__dartjit_subs_##w_(hi->ry, ev);   \
        vec_ lspy = ss__dartjit_adds_##w_(lo->sy, ev), hsmy = ss__dartjit_subs_##w_(hi->sy, ev);   \
        vec_ mpx = ss__dartjit_adds_##w_(mid->ox, ev), mrx = ss__dartjit_subs_##w_(mid->rx, ev);   \
        vec_ rs = ones, ri = ones, rhx = ones, rhy = ones; /* (the loop's values; *bs .. at the end) */ \
        uint32_t k;                                                                                \
        for (k = 0; k < SS__DARTJIT_K; ++k) {                                                      \
            vec_ hx = ss__dartjit_h_##w_(pl->hx[k] + h), hy = ss__dartjit_h_##w_(pl->hy[k] + h);   \
            vec_ cx = ss__dartjit_add16_##w_(cbx, ss__dartjit_mulhi16_##w_(hx, wuv));              \
            vec_ cy = ss__dartjit_add16_##w_(cby, ss__dartjit_mulhi16_##w_(hy, wuy));              \
            vec_ m = ones;                                                                         \
            if (phase != 2u) { /* the diagonal neighbours: row y - 1 below in y, row y + 1 above */ \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(cx, lopx), ss__dartjit_subs_##w_(cy, lopy)); \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(lorx, cx), ss__dartjit_subs_##w_(cy, lory)); \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(cx, hipx), ss__dartjit_subs_##w_(himy, cy)); \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(hirx, cx), ss__dartjit_subs_##w_(hiry, cy)); \
            }                                                                                      \
            if (phase != 1u) { /* the same column in rows y - 1, y + 1, the same row: max(|c - r| - E, 0) */ \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(ss__dartjit_absd_##w_(cx, lo->sx), ev), \
                                         ss__dartjit_subs_##w_(cy, lspy));                         \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(ss__dartjit_absd_##w_(cx, hi->sx), ev), \
                                         ss__dartjit_subs_##w_(hsmy, cy));                         \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(cx, mpx),                       \
                                         ss__dartjit_subs_##w_(ss__dartjit_absd_##w_(cy, mid->oy), ev)); \
                m = ss__dartjit_near_##w_(m, ss__dartjit_subs_##w_(mrx, cx),                       \
                                         ss__dartjit_subs_##w_(ss__dartjit_absd_##w_(cy, mid->ry), ev)); \
            }                                                                                      \
            if (k == 0) {                                                                          \
                rs = m;                                                                            \
                ri = ss__dartjit_w_##w_(0u);                                                       \
                rhx = hx;                                                                          \
                rhy = hy;                                                                          \
            } else /* the first largest: a later candidate wins only when strictly larger */       \
                ss__dartjit_best_##w_(&rs, &ri, &rhx, &rhy, m, hx, hy, k);                         \
        }                                                                                          \
        *bs = rs;                                                                                  \
        *bi = ri;                                                                                  \
        *bhx = rhx;                                                                                \
        *bhy = rhy;                                                                                \
    }

/* The lane ops of SS__DARTJIT_SCORES and SS__DARTJIT_ROWS that are the same in both widths:
   their intrinsics' prefix PFX (_mm256, _mm512) and the vector's bits */
#define SS__DARTJIT_OPS(w_, vec_, pfx_, bits_, hot_)                                               \
    hot_ vec_ ss__dartjit_w_##w_(uint32_t ss__v) { return pfx_##_set1_epi16((short)(uint16_t)ss__v); } \
    hot_ vec_ ss__dartjit_adds_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_adds_epu16(ss__a, ss__b); } \
    hot_ vec_ ss__dartjit_subs_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_subs_epu16(ss__a, ss__b); } \
    hot_ vec_ ss__dartjit_add16_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_add_epi16(ss__a, ss__b); } \
    hot_ vec_ ss__dartjit_mulhi16_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_mulhi_epu16(ss__a, ss__b); } \
    /* |a - b| (unsigned words) */                                                                 \
    hot_ vec_ ss__dartjit_absd_##w_(vec_ ss__a, vec_ ss__b)                                        \
    {                                                                                              \
        return pfx_##_or_si##bits_(pfx_##_subs_epu16(ss__a, ss__b), pfx_##_subs_epu16(ss__b, ss__a)); \
    }                                                                                              \
    /* min(m, ax^2 + ay^2), the squares' high words, saturating */                                 \
    hot_ vec_ ss__dartjit_near_##w_(vec_ ss__m, vec_ ss__ax, vec_ ss__ay)                          \
    {                                                                                              \
        return pfx_##_min_epu16(ss__m, pfx_##_adds_epu16(pfx_##_mulhi_epu16(ss__ax, ss__ax),       \
                                                        pfx_##_mulhi_epu16(ss__ay, ss__ay)));      \
    }                                                                                              \
    hot_ vec_ ss__dartjit_unpacklo64_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_unpacklo_epi64(ss__a, ss__b); } \
    hot_ vec_ ss__dartjit_unpackhi64_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_unpackhi_epi64(ss__a, ss__b); } \
    hot_ vec_ ss__dartjit_srl32_##w_(vec_ ss__a, __m128i ss__sh) { return pfx_##_srl_epi32(ss__a, ss__sh); } \
    hot_ vec_ ss__dartjit_add32_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_add_epi32(ss__a, ss__b); } \
    hot_ vec_ ss__dartjit_packus32_##w_(vec_ ss__a, vec_ ss__b) { return pfx_##_packus_epi32(ss__a, ss__b); } \
    hot_ vec_ ss__dartjit_lo16_##w_(vec_ ss__a) { return pfx_##_and_si##bits_(ss__a, pfx_##_set1_epi32(0xffff)); } \
    hot_ vec_ ss__dartjit_hi16_##w_(vec_ ss__a) { return pfx_##_srli_epi32(ss__a, 16); }           \
    hot_ vec_ ss__dartjit_zero_##w_(void) { return pfx_##_setzero_si##bits_(); }

/* The rows of neighbours a block reads (see ss__dartjit_strip_<w>) and its loads' bases:
   (base x, base y) of lanes 4i, 4i + 2 | 4i + 1, 4i + 3 in b[i] (AVX2; AVX-512 its own) */
#define SS__DARTJIT_TYPES(w_, vec_)                                                                \
    typedef struct ss__dartjit_rowpts_##w_ {                                                       \
        vec_ ox, oy, rx, ry, sx, sy;                                                               \
    } ss__dartjit_rowpts_##w_;                                                                     \
    typedef struct ss__dartjit_bases_##w_ {                                                        \
        vec_ b0, b1, b2, b3;                                                                       \
    } ss__dartjit_bases_##w_;

/* The neighbours' rows of a block (ss__dartjit_rowpts_<w>, one body for both widths, over the
   lane ops of each: loadpts, the 64-bit unpacks, srl, add, packus, and, hi16, zero and right,
   P points a vector). quad_<w>: loads i and their O (q) and S (r) points in units (AVX2: columns
   x0 - 1 + 8i .. x0 + 6 + 8i, O 4i, S 4i, O 4i+1, S 4i+1 | O 4i+2, ...; AVX-512: loads 2i,
   2i + 1, O 4m + t, S 4m + t in the 128-bit lane t of load m). strip_<w>: the rows' O, R, S
   (see ss__dartjit_rowpts_avx2): the points from cell c0 (column x0 - 1), only the first lim
   columns read when lim <= 8 P; bxl, basey the bases of the block's last lane, ridx R's
   sources (AVX-512). */
#define SS__DARTJIT_ROWS(w_, vec_, np_, hot_)                                                      \
    hot_ void ss__dartjit_quad_##w_(const unsigned char *v, uint32_t i, uint32_t lim, __m128i sh, vec_ bq, \
                                  int ws, vec_ *q, vec_ *r)                                        \
    {                                                                                              \
        vec_ a = ss__dartjit_loadpts_##w_(v + 16u * np_ * i, 2u * np_ * i, lim);                   \
        vec_ b = ss__dartjit_loadpts_##w_(v + 16u * np_ * i + 8u * np_, 2u * np_ * i + np_, lim);  \
        *q = ss__dartjit_add32_##w_(ss__dartjit_srl32_##w_(ss__dartjit_unpacklo64_##w_(a, b), sh), bq); \
        *r = ws ? ss__dartjit_add32_##w_(ss__dartjit_srl32_##w_(ss__dartjit_unpackhi64_##w_(a, b), sh), bq) \
                : *q;                                                                              \
    }                                                                                              \
    hot_ void ss__dartjit_strip_##w_(const ss__dartjit *d, size_t c0, const ss__dartjit_bases_##w_ *bq, vec_ dl, \
                                   vec_ ridx, uint32_t bxl, uint32_t basey, int wo, int ws, uint32_t lim, \
                                   ss__dartjit_rowpts_##w_ *o)                                     \
    {                                                                                              \
        const __m128i sh = _mm_cvtsi32_si128((int)d->s);                                           \
        const unsigned char *v = (const unsigned char *)d->xy + 8u * c0;                           \
        vec_ q0, q1, q2, q3, r0, r1, r2, r3;                                                       \
        uint32_t ex = 0, ey = 0;                                                                   \
        if (lim > 8u * np_) { /* the next block's first O, for the last lane's R */                \
            ex = ((ss__ld(d->xy, 2u * (c0 + 8u * np_)) >> d->s) + bxl) & 0xffffu;                  \
            ey = ((ss__ld(d->xy, 2u * (c0 + 8u * np_) + 1u) >> d->s) + basey) & 0xffffu;           \
        }                                                                                          \
        /* written out (no loop), so that no compiler keeps q and r in memory */                   \
        ss__dartjit_quad_##w_(v, 0u, lim, sh, bq->b0, ws, &q0, &r0);                               \
        ss__dartjit_quad_##w_(v, 1u, lim, sh, bq->b1, ws, &q1, &r1);                               \
        ss__dartjit_quad_##w_(v, 2u, lim, sh, bq->b2, ws, &q2, &r2);                               \
        ss__dartjit_quad_##w_(v, 3u, lim, sh, bq->b3, ws, &q3, &r3);                               \
        o->ox = o->oy = o->rx = o->ry = o->sx = o->sy = ss__dartjit_zero_##w_();                   \
        if (wo) { /* (x | y << 16) words of the O points, then the axes apart, then R */           \
            vec_ p0 = ss__dartjit_packus32_##w_(q0, q1), p1 = ss__dartjit_packus32_##w_(q2, q3);   \
            o->ox = ss__dartjit_packus32_##w_(ss__dartjit_lo16_##w_(p0), ss__dartjit_lo16_##w_(p1)); \
            o->oy = ss__dartjit_packus32_##w_(ss__dartjit_hi16_##w_(p0), ss__dartjit_hi16_##w_(p1)); \
            ss__dartjit_right_##w_(o, ex, ey, dl, ridx);                                           \
        }                                                                                          \
        if (ws) {                                                                                  \
            vec_ p0 = ss__dartjit_packus32_##w_(r0, r1), p1 = ss__dartjit_packus32_##w_(r2, r3);   \
            o->sx = ss__dartjit_packus32_##w_(ss__dartjit_lo16_##w_(p0), ss__dartjit_lo16_##w_(p1)); \
            o->sy = ss__dartjit_packus32_##w_(ss__dartjit_hi16_##w_(p0), ss__dartjit_hi16_##w_(p1)); \
        }                                                                                          \
    }                                                                                              \
    /* the neighbours of the block at cell c: rows y - 1, y, y + 1 as the phase needs them */      \
    hot_ void ss__dartjit_rows_##w_(const ss__dartjit *d, size_t c, unsigned phase,                \
                                  const ss__dartjit_bases_##w_ *bq, vec_ dl, vec_ ridx, uint32_t bxl, \
                                  uint32_t basey, uint32_t lim, ss__dartjit_rowpts_##w_ *lo,       \
                                  ss__dartjit_rowpts_##w_ *mid, ss__dartjit_rowpts_##w_ *hi)       \
    {                                                                                              \
        ss__dartjit_strip_##w_(d, c - d->nx - 1u, bq, dl, ridx, bxl, basey, phase != 2u, phase != 1u, lim, lo); \
        ss__dartjit_strip_##w_(d, c + d->nx - 1u, bq, dl, ridx, bxl, basey, phase != 2u, phase != 1u, lim, hi); \
        *mid = *lo;                                                                                \
        if (phase != 1u) ss__dartjit_strip_##w_(d, c - 1u, bq, dl, ridx, bxl, basey, 1, 0, lim, mid); \
    }

/* The block's kernel for each phase 1..3 (the phase a constant in each, its own frame), and the
   choice among them */
#define SS__DARTJIT_PHASE(w_, attr_, k_)                                                           \
    static attr_ SS__NOINLINE void ss__dartjit_block##k_##_##w_(ss__dartjit *ss__d, uint32_t ss__y, \
                                                            uint32_t ss__x0, uint32_t ss__cnt,     \
                                                            ss__dartjit_step *ss__st,              \
                                                            uint32_t ss__loy, uint64_t ss__wy)     \
    {                                                                                              \
        ss__dartjit_block_##w_##_in(ss__d, ss__y, k_##u, ss__x0, ss__cnt, ss__st, ss__loy, ss__wy); \
    }
#define SS__DARTJIT_PHASES(w_, attr_)                                                              \
    SS__DARTJIT_PHASE(w_, attr_, 1)                                                                \
    SS__DARTJIT_PHASE(w_, attr_, 2)                                                                \
    SS__DARTJIT_PHASE(w_, attr_, 3)                                                                \
    static void ss__dartjit_block_##w_(ss__dartjit *ss__d, uint32_t ss__y, unsigned ss__phase,     \
                                      uint32_t ss__x0, uint32_t ss__cnt, ss__dartjit_step *ss__st, \
                                      uint32_t ss__loy, uint64_t ss__wy)                           \
    {                                                                                              \
        if (ss__phase == 1u)                                                                       \
            ss__dartjit_block1_##w_(ss__d, ss__y, ss__x0, ss__cnt, ss__st, ss__loy, ss__wy);       \
        else if (ss__phase == 2u)                                                                  \
            ss__dartjit_block2_##w_(ss__d, ss__y, ss__x0, ss__cnt, ss__st, ss__loy, ss__wy);       \
        else                                                                                       \
            ss__dartjit_block3_##w_(ss__d, ss__y, ss__x0, ss__cnt, ss__st, ss__loy, ss__wy);       \
    }

/* Draws ss__rand(key, i0 + st j) for j < 8, in the lanes (the core's vector hash). */
SS__DARTJIT_AVX2_HOT __m256i ss__dartjit_draws_avx2(uint32_t key, uint32_t i0, __m256i st)
{
    return ss__v_rand(_mm256_set1_epi32((int)key), _mm256_add_epi32(_mm256_set1_epi32((int)i0), st));
}

/* The high words of the 32 x 32-bit products of the lanes. */
SS__DARTJIT_AVX2_HOT __m256i ss__dartjit_mulhi_avx2(__m256i a, __m256i b)
{
    __m256i e = _mm256_srli_epi64(_mm256_mul_epu32(a, b), 32);
    __m256i o = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), _mm256_srli_epi64(b, 32));
    return _mm256_blend_epi32(e, o, 0xaa);
}

/* The neighbours of a block in row r: O, the columns x0 - 1 + 2j (left of lane j), S, the
   columns x0 + 2j (lane j's own), as 16-bit positions in each lane's units (ss__dartjit_nbr), the
   lanes in slot order; R, the columns x0 + 1 + 2j (right of lane j): O moved by one lane, the
   next block's first O in lane 15, and moved into each lane's own units by dl. The points
   start at cell c0 (column x0 - 1); lim < 33 (a block at the row's end): only the first lim
   columns are read. */
SS__DARTJIT_TYPES(avx2, __m256i)
SS__DARTJIT_OPS(avx2, __m256i, _mm256, 256, SS__DARTJIT_AVX2_HOT)

/* the lanes' ops of SS__DARTJIT_ROWS of AVX2's own, 4 points a vector */
SS__DARTJIT_AVX2_HOT __m256i ss__dartjit_loadpts_avx2(const unsigned char *v, uint32_t col0, uint32_t lim)
{
    const __m256i col = _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3);
    if (lim > 32u) return _mm256_loadu_si256((const __m256i *)(const void *)v);
    return _mm256_maskload_epi32((const int *)(const void *)v,
                                 _mm256_cmpgt_epi32(_mm256_set1_epi32((int)lim),
                                                    _mm256_add_epi32(col, _mm256_set1_epi32((int)col0))));
}
/* R: slot p < 8 (lane 2p) is O of slot p + 8, slot p >= 8 (lane 2p - 15) O of slot p - 7, the
   last the next block's first (ex, ey); in each lane's own units by dl */
SS__DARTJIT_AVX2_HOT void ss__dartjit_right_avx2(ss__dartjit_rowpts_avx2 *o, uint32_t ex, uint32_t ey, __m256i dl,
                                                 __m256i ridx)
{
    (void)ridx;
    o->rx = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm256_extracti128_si256(o->ox, 1)),
                                    _mm_alignr_epi8(_mm_cvtsi32_si128((int)ex), _mm256_castsi256_si128(o->ox), 2), 1);
    o->rx = _mm256_add_epi16(o->rx, dl);
    o->ry = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm256_extracti128_si256(o->oy, 1)),
                                    _mm_alignr_epi8(_mm_cvtsi32_si128((int)ey), _mm256_castsi256_si128(o->oy), 2), 1);
}
SS__DARTJIT_ROWS(avx2, __m256i, 4u, SS__DARTJIT_AVX2_HOT)

/* Stores the point in the low (hi = 0) or high half of u at w when slot p is set in okm
   (2 bits a slot). */
SS__DARTJIT_AVX2_HOT void ss__dartjit_put_avx2(uint32_t *w, __m128i u, int hi, uint32_t okm, uint32_t p)
{
    if (okm == 0xffffffffu || ((okm >> (2u * p)) & 1u))
        _mm_storel_epi64((__m128i *)(void *)w, hi ? _mm_unpackhi_epi64(u, u) : u);
}

/* A slot row of 16 bytes as 16-bit words (bits << 8 | 0x80: the middle of the byte's 1/256
   of the cell). */
SS__DARTJIT_AVX2_HOT __m256i ss__dartjit_h_avx2(const uint8_t *p)
{
    __m256i w = _mm256_cvtepu8_epi16(_mm_loadu_si128((const __m128i *)(const void *)p));
    return _mm256_or_si256(_mm256_slli_epi16(w, 8), _mm256_set1_epi16(0x80));
}

/* 16 words (each 0 .. 127, or -1) to 16 bytes. */
SS__DARTJIT_AVX2_HOT __m128i ss__dartjit_bytes_avx2(__m256i w)
{
    return _mm_packs_epi16(_mm256_castsi256_si128(w), _mm256_extracti128_si256(w, 1));
}

/* Two vectors of 8 words to 16 words in order (each word below 2^16). */
SS__DARTJIT_AVX2_HOT __m256i ss__dartjit_pack_avx2(__m256i a, __m256i b)
{
    return _mm256_permute4x64_epi64(_mm256_packus_epi32(a, b), 0xd8);
}

SS__DARTJIT_AVX2_HOT void ss__dartjit_best_avx2(__m256i *bs, __m256i *bi, __m256i *bhx, __m256i *bhy, __m256i m,
                                                __m256i hx, __m256i hy, uint32_t k)
{
    __m256i keep = _mm256_cmpeq_epi16(_mm256_max_epu16(*bs, m), *bs);
    *bs = _mm256_max_epu16(*bs, m);
    *bi = _mm256_blendv_epi8(_mm256_set1_epi16((short)k), *bi, keep);
    *bhx = _mm256_blendv_epi8(hx, *bhx, keep);
    *bhy = _mm256_blendv_epi8(hy, *bhy, keep);
}
SS__DARTJIT_SCORES(avx2, __m256i, SS__DARTJIT_AVX2_HOT)

/* The cells x0, x0 + 2, ..., x0 + 2 (cnt - 1) of row y (lanes 0 .. cnt - 1 of a block; each
   inside the grid, so every neighbour exists: x0 + 2 cnt - 1 < nx, 0 < y < ny - 1), phase
   1..3: the same points as ss__dartjit_place, with every lane's candidates scored at once. st steps
   the columns' bounds (not needed for a power-of-two count of columns). */
SS__DARTJIT_AVX2_HOT void ss__dartjit_block_avx2_in(ss__dartjit *d, uint32_t y, unsigned phase, uint32_t x0,
                                          uint32_t cnt, ss__dartjit_step *st, uint32_t loy, uint64_t wy)
{
    const __m256i st4 = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
    const __m128i sh = _mm_cvtsi32_si128((int)d->s);
    uint32_t s = d->s, nx = d->nx, basey = d->by - (loy >> s), j, k, okm, c = y * nx + x0;
    uint32_t bx15, lim = nx - x0 + 1u, fbm;
    ss__dartjit_bases_avx2 bqv;
    __m256i wuv, cbx, cby, wuy, bs, bi, bhx, bhy, ok, ra, rb, nhx, nhy, dl, la, lb, wa, wb, valid;
    ss__dartjit_rowpts_avx2 lo, mid, hi;
    const uint32_t h = x0 & 32u ? 16u : 0u; /* the half of the pools: lanes 16.. of 32 */
    ss__dartjit_pool *pl = d->pool;
    /* the lanes' bounds in slot order (a: lanes 0, 2, .., 14; b: 1, 3, .., 15); lanes past
       cnt repeat lane cnt - 1 (so that every R is of a real column in units that fit) */
    if (d->lgx < 32u) {
        __m128i gs = _mm_cvtsi32_si128((int)(32u - d->lgx));
        __m256i xa = _mm256_add_epi32(_mm256_set1_epi32((int)x0), st4);
        __m256i xb = _mm256_add_epi32(xa, _mm256_set1_epi32(2));
        if (cnt < 16u) {
            __m256i xl = _mm256_set1_epi32((int)(x0 + 2u * (cnt - 1u)));
            xa = _mm256_min_epu32(xa, xl);
            xb = _mm256_min_epu32(xb, xl);
        }
        la = _mm256_sll_epi32(xa, gs);
        lb = _mm256_sll_epi32(xb, gs);
        wa = wb = _mm256_sll_epi32(_mm256_set1_epi32(1), gs);
    } else {
        uint32_t *lw = d->lw;
        for (j = 0; j < 16u; ++j) {
            uint32_t p = ss__dartjit_slot(0, j);
            if (j < cnt) {
                lw[p] = (uint32_t)(st->lq << st->lk);
                lw[16u + p] = (uint32_t)(st->hq - (uint64_t)lw[p]);
                ss__dartjit_step_next(st);
            } else {
                uint32_t q = ss__dartjit_slot(0, cnt - 1u);
                lw[p] = lw[q];
                lw[16u + p] = lw[16u + q];
            }
        }
        la = _mm256_loadu_si256((const __m256i *)(const void *)lw);
        lb = _mm256_loadu_si256((const __m256i *)(const void *)(lw + 8));
        wa = _mm256_loadu_si256((const __m256i *)(const void *)(lw + 16));
        wb = _mm256_loadu_si256((const __m256i *)(const void *)(lw + 24));
    }
    {
        /* per lane: base x = bx - floor(lo / 2^s); bq[i] = (base x, base y) of lanes 4i, 4i + 2
           | 4i + 1, 4i + 3 (the order of ss__dartjit_strip_avx2's loads); dl = floor(lo' / 2^s) -
           floor(lo / 2^s), lo' the next lane's (lane 15: 0) */
        __m256i cb = _mm256_set1_epi32((int)d->bx), by = _mm256_set1_epi32((int)basey);
        __m256i sa = _mm256_srl_epi32(la, sh), sb = _mm256_srl_epi32(lb, sh);
        __m256i ba = _mm256_sub_epi32(cb, sa), bb = _mm256_sub_epi32(cb, sb);
        __m256i ula = _mm256_unpacklo_epi32(ba, by), uha = _mm256_unpackhi_epi32(ba, by);
        __m256i ulb = _mm256_unpacklo_epi32(bb, by), uhb = _mm256_unpackhi_epi32(bb, by);
        __m256i san = _mm256_blend_epi32(_mm256_permutevar8x32_epi32(sa, _mm256_setr_epi32(1, 2, 3, 4, 5, 6, 7, 7)), sb, 0x80);
        bqv.b0 = _mm256_permute2x128_si256(ula, ulb, 0x20);
        bqv.b1 = _mm256_permute2x128_si256(uha, uhb, 0x20);
        bqv.b2 = _mm256_permute2x128_si256(ula, ulb, 0x31);
        bqv.b3 = _mm256_permute2x128_si256(uha, uhb, 0x31);
        dl = ss__dartjit_pack_avx2(_mm256_sub_epi32(sb, sa), _mm256_sub_epi32(san, sb));
        wuv = ss__dartjit_pack_avx2(_mm256_srl_epi32(wa, sh), _mm256_srl_epi32(wb, sh));
        bx15 = (uint32_t)_mm256_extract_epi32(bb, 7);
        /* the valid lanes, slot order */
        valid = _mm256_permute4x64_epi64(
            _mm256_packs_epi32(_mm256_cmpgt_epi32(_mm256_set1_epi32((int)cnt), _mm256_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14)),
                               _mm256_cmpgt_epi32(_mm256_set1_epi32((int)cnt), _mm256_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15))),
            0xd8);
    }
    cbx = _mm256_set1_epi16((short)(uint16_t)d->bx);
    cby = _mm256_set1_epi16((short)(uint16_t)d->by);
    wuy = _mm256_set1_epi16((short)(uint16_t)(wy >> s));
    ss__dartjit_rows_avx2(d, c, phase, &bqv, dl, dl, bx15, basey, lim, &lo, &mid, &hi);
    ss__dartjit_scores_avx2(pl, h, phase, &lo, &mid, &hi, cbx, cby, wuv, wuy, &bs, &bi, &bhx, &bhy);
    ok = _mm256_cmpeq_epi16(_mm256_max_epu16(bs, _mm256_set1_epi16((short)(uint16_t)d->floor_q)), bs);
    fbm = ss__dartjit_lanes16((uint32_t)_mm256_movemask_epi8(_mm256_andnot_si256(ok, valid)));
    ok = _mm256_and_si256(ok, valid);
    okm = (uint32_t)_mm256_movemask_epi8(ok);
    /* the cells' draws: slots 0..7 lanes 0, 2, .., 14 (cells c + 4i), 8..15 lanes 1, 3, .. */
    ra = ss__dartjit_draws_avx2(d->kx, c, st4);
    rb = ss__dartjit_draws_avx2(d->kx, c + 2u, st4);
    nhx = ss__dartjit_pack_avx2(_mm256_srli_epi32(ra, 24), _mm256_srli_epi32(rb, 24));
    {
        __m256i ya = ss__dartjit_draws_avx2(d->ky, c, st4), yb = ss__dartjit_draws_avx2(d->ky, c + 2u, st4);
        const __m256i top8 = _mm256_set1_epi32((int)0xff000000u), wyv = _mm256_set1_epi32((int)(uint32_t)wy);
        const __m256i loyv = _mm256_set1_epi32((int)loy);
        __m256i xa, xb, ya2, yb2, pa, pb;
        nhy = ss__dartjit_pack_avx2(_mm256_srli_epi32(ya, 24), _mm256_srli_epi32(yb, 24));
        {
            /* the slots' bytes: the chosen ones take the cells' draws' top 8 bits */
            __m128i b8 = ss__dartjit_bytes_avx2(bi), o8 = ss__dartjit_bytes_avx2(ok);
            __m128i nx8 = _mm_packus_epi16(_mm256_castsi256_si128(nhx), _mm256_extracti128_si256(nhx, 1));
            __m128i ny8 = _mm_packus_epi16(_mm256_castsi256_si128(nhy), _mm256_extracti128_si256(nhy, 1));
            for (k = 0; k < SS__DARTJIT_K; ++k) {
                __m128i sel = _mm_and_si128(_mm_cmpeq_epi8(b8, _mm_set1_epi8((char)k)), o8);
                __m128i *px8 = (__m128i *)(void *)(pl->hx[k] + h), *py8 = (__m128i *)(void *)(pl->hy[k] + h);
                _mm_storeu_si128(px8, _mm_blendv_epi8(_mm_loadu_si128(px8), nx8, sel));
                _mm_storeu_si128(py8, _mm_blendv_epi8(_mm_loadu_si128(py8), ny8, sel));
            }
        }
        /* the points: (slot's 8 bits << 24 | the draw's low 24) x w >> 32, plus lo (bhx holds
           each slot's bits << 8 | 0x80) */
        xa = _mm256_blendv_epi8(ra, _mm256_slli_epi32(_mm256_cvtepu16_epi32(_mm256_castsi256_si128(bhx)), 16), top8);
        xb = _mm256_blendv_epi8(rb, _mm256_slli_epi32(_mm256_cvtepu16_epi32(_mm256_extracti128_si256(bhx, 1)), 16), top8);
        ya2 = _mm256_blendv_epi8(ya, _mm256_slli_epi32(_mm256_cvtepu16_epi32(_mm256_castsi256_si128(bhy)), 16), top8);
        yb2 = _mm256_blendv_epi8(yb, _mm256_slli_epi32(_mm256_cvtepu16_epi32(_mm256_extracti128_si256(bhy, 1)), 16), top8);
        if (d->lgx < 32u) { /* w = 2^(32 - lgx) */
            __m128i gs = _mm_cvtsi32_si128((int)d->lgx);
            xa = _mm256_add_epi32(la, _mm256_srl_epi32(xa, gs));
            xb = _mm256_add_epi32(lb, _mm256_srl_epi32(xb, gs));
        } else {
            xa = _mm256_add_epi32(la, ss__dartjit_mulhi_avx2(xa, wa));
            xb = _mm256_add_epi32(lb, ss__dartjit_mulhi_avx2(xb, wb));
        }
        ya2 = _mm256_add_epi32(loyv, ss__dartjit_mulhi_avx2(ya2, wyv));
        yb2 = _mm256_add_epi32(loyv, ss__dartjit_mulhi_avx2(yb2, wyv));
        {
            /* slot i of a: column x0 + 4i (word 8i from the block's first), of b: x0 + 2 + 4i;
               at the row's end or without a candidate at the floor (rare) a lane is skipped */
            uint32_t *w = (uint32_t *)d->xy + 2u * (size_t)c;
            for (j = 0; j < 2u; ++j) {
                pa = _mm256_unpacklo_epi32(j ? xb : xa, j ? yb2 : ya2); /* slots 0, 1 | 4, 5 */
                pb = _mm256_unpackhi_epi32(j ? xb : xa, j ? yb2 : ya2); /* 2, 3 | 6, 7 */
                ss__dartjit_put_avx2(w + 0, _mm256_castsi256_si128(pa), 0, okm, 8u * j + 0u);
                ss__dartjit_put_avx2(w + 8, _mm256_castsi256_si128(pa), 1, okm, 8u * j + 1u);
                ss__dartjit_put_avx2(w + 32, _mm256_extracti128_si256(pa, 1), 0, okm, 8u * j + 4u);
                ss__dartjit_put_avx2(w + 40, _mm256_extracti128_si256(pa, 1), 1, okm, 8u * j + 5u);
                ss__dartjit_put_avx2(w + 16, _mm256_castsi256_si128(pb), 0, okm, 8u * j + 2u);
                ss__dartjit_put_avx2(w + 24, _mm256_castsi256_si128(pb), 1, okm, 8u * j + 3u);
                ss__dartjit_put_avx2(w + 48, _mm256_extracti128_si256(pb, 1), 0, okm, 8u * j + 6u);
                ss__dartjit_put_avx2(w + 56, _mm256_extracti128_si256(pb, 1), 1, okm, 8u * j + 7u);
                w += 4;
            }
        }
    }
    if (fbm) ss__dartjit_fallbacks(d, y, x0, cnt, fbm, loy, wy);
}

SS__DARTJIT_PHASES(avx2, SS__AVX2)

/* Phase 0 of row y (plain jitter in the cells of even x) for a power-of-two number of columns,
   8 cells at a time: the same points as the portable loop. */
static SS__AVX2 void ss__dartjit_row0_avx2(ss__dartjit *d, uint32_t y, uint32_t loy, uint64_t wy)
{
    const __m128i kx = _mm_cvtsi32_si128((int)d->lgx);
    const __m256i step = _mm256_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14);
    const __m256i wyv = _mm256_set1_epi64x((int64_t)wy), loyv = _mm256_set1_epi32((int)loy);
    uint32_t x, j, nx = d->nx, c0 = y * d->nx, o[16];
    for (x = 0; x < nx; x += 16u) {
        uint32_t cnt = (nx - x + 1u) / 2u < 8u ? (nx - x + 1u) / 2u : 8u;
        __m256i rx = ss__dartjit_draws_avx2(d->kx, c0 + x, step), ry = ss__dartjit_draws_avx2(d->ky, c0 + x, step);
        /* x: the column's lower bound x 2^(32 - lgx) plus the draw's top bits (wx = 2^(32-lgx)) */
        __m256i vx = _mm256_add_epi32(_mm256_sll_epi32(_mm256_add_epi32(_mm256_set1_epi32((int)x), step),
                                                       _mm_cvtsi32_si128((int)(32u - d->lgx))),
                                      _mm256_srl_epi32(rx, kx));
        /* y: loy + (ry wy) >> 32, the products of the even and the odd lanes */
        __m256i pe = _mm256_srli_epi64(_mm256_mul_epu32(ry, wyv), 32);
        __m256i po = _mm256_mul_epu32(_mm256_srli_epi64(ry, 32), wyv);
        __m256i vy = _mm256_add_epi32(loyv, _mm256_blend_epi32(pe, po, 0xaa));
        if (d->lgx == 0) vx = rx; /* one column: wx = 2^32 */
        if (wy >> 32) vy = ry;    /* one row */
        _mm256_storeu_si256((__m256i *)(void *)o, _mm256_unpacklo_epi32(vx, vy));
        _mm256_storeu_si256((__m256i *)(void *)(o + 8), _mm256_unpackhi_epi32(vx, vy));
        /* o holds the pairs of lanes 0 1 4 5 | 2 3 6 7 */
        for (j = 0; j < cnt; ++j) {
            static const unsigned char at[8] = {0, 2, 8, 10, 4, 6, 12, 14};
            size_t c = (size_t)c0 + x + 2u * j;
            ss__st(d->xy, 2u * c, o[at[j]]);
            ss__st(d->xy, 2u * c + 1u, o[at[j] + 1u]);
        }
    }
}
#endif

#if SS__X86_AVX512
/* g++ 12 reads its own AVX-512 headers' placeholder operands (x = x) as uninitialised */
#if defined(__cplusplus) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#define SS__DARTJIT_AVX512_HOT static inline __attribute__((always_inline, target("avx512f,avx512bw")))

/* The 16-bit words of two vectors of 16 words (each below 2^16), in order. */
SS__DARTJIT_AVX512_HOT __m512i ss__dartjit_pack_avx512(__m512i a, __m512i b)
{
    return _mm512_inserti64x4(_mm512_castsi256_si512(_mm512_cvtepi32_epi16(a)), _mm512_cvtepi32_epi16(b), 1);
}

/* ss__dartjit_draws_avx2 with 16 lanes (ss__v_rand's steps). */
SS__DARTJIT_AVX512_HOT __m512i ss__dartjit_draws_avx512(uint32_t key, uint32_t i0, __m512i st)
{
    __m512i i = _mm512_add_epi32(_mm512_set1_epi32((int)i0), st);
    __m512i x = _mm512_mullo_epi32(_mm512_xor_si512(i, _mm512_set1_epi32((int)key)),
                                   _mm512_set1_epi32((int)((key >> 1) | 1u)));
    x = _mm512_xor_si512(x, _mm512_srli_epi32(x, 16));
    x = _mm512_mullo_epi32(x, _mm512_set1_epi32(0x7feb352d));
    x = _mm512_xor_si512(x, _mm512_srli_epi32(x, 15));
    x = _mm512_mullo_epi32(x, _mm512_set1_epi32((int)0x846ca68bu));
    return _mm512_xor_si512(x, _mm512_srli_epi32(x, 16));
}

SS__DARTJIT_AVX512_HOT __m512i ss__dartjit_mulhi_avx512(__m512i a, __m512i b)
{
    __m512i e = _mm512_srli_epi64(_mm512_mul_epu32(a, b), 32);
    __m512i o = _mm512_mul_epu32(_mm512_srli_epi64(a, 32), _mm512_srli_epi64(b, 32));
    return _mm512_mask_blend_epi32(0xaaaa, e, o);
}

/* A slot row of 32 bytes as words (bits << 8 | 0x80). */
SS__DARTJIT_AVX512_HOT __m512i ss__dartjit_h_avx512(const uint8_t *p)
{
    __m512i w = _mm512_cvtepu8_epi16(_mm256_loadu_si256((const __m256i *)(const void *)p));
    return _mm512_or_si512(_mm512_slli_epi16(w, 8), _mm512_set1_epi16(0x80));
}

/* 16 points on one axis: lo + ((the slots' 8 bits h << 24 | the draw's low 24 bits) w >> 32),
   the slots' bits as 16-bit words h << 8 | 0x80. */
SS__DARTJIT_AVX512_HOT __m512i ss__dartjit_point_avx512(__m256i h8, __m512i r, __m512i lo, __m512i w)
{
    __m512i p = _mm512_mask_blend_epi8(((uint64_t)0x88888888u << 32) | 0x88888888u, r, _mm512_slli_epi32(_mm512_cvtepu16_epi32(h8), 16));
    return _mm512_add_epi32(lo, ss__dartjit_mulhi_avx512(p, w));
}

/* (the rows and bases of a block of 32 lanes: slot 8t + u holds lane t + 4u) */
SS__DARTJIT_TYPES(avx512, __m512i)
SS__DARTJIT_OPS(avx512, __m512i, _mm512, 512, SS__DARTJIT_AVX512_HOT)

/* the lanes' ops of SS__DARTJIT_ROWS of AVX-512's own, 8 points a vector */
SS__DARTJIT_AVX512_HOT __m512i ss__dartjit_loadpts_avx512(const unsigned char *v, uint32_t col0, uint32_t lim)
{
    const __m512i col = _mm512_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7);
    if (lim > 64u) return _mm512_loadu_si512((const void *)v);
    return _mm512_maskz_loadu_epi32(
        _mm512_cmplt_epu32_mask(_mm512_add_epi32(col, _mm512_set1_epi32((int)col0)), _mm512_set1_epi32((int)lim)),
        (const void *)v);
}
/* R from O by ridx (the next block's first O at index 32), in each lane's own units by dl */
SS__DARTJIT_AVX512_HOT void ss__dartjit_right_avx512(ss__dartjit_rowpts_avx512 *o, uint32_t ex, uint32_t ey, __m512i dl,
                                                     __m512i ridx)
{
    o->rx = _mm512_add_epi16(_mm512_permutex2var_epi16(o->ox, ridx, _mm512_set1_epi16((short)(uint16_t)ex)), dl);
    o->ry = _mm512_permutex2var_epi16(o->oy, ridx, _mm512_set1_epi16((short)(uint16_t)ey));
}
SS__DARTJIT_ROWS(avx512, __m512i, 8u, SS__DARTJIT_AVX512_HOT)

SS__DARTJIT_AVX512_HOT void ss__dartjit_best_avx512(__m512i *bs, __m512i *bi, __m512i *bhx, __m512i *bhy, __m512i m,
                                                    __m512i hx, __m512i hy, uint32_t k)
{
    __mmask32 keep = _mm512_cmple_epu16_mask(m, *bs);
    *bs = _mm512_max_epu16(*bs, m);
    *bi = _mm512_mask_blend_epi16(keep, _mm512_set1_epi16((short)k), *bi);
    *bhx = _mm512_mask_blend_epi16(keep, hx, *bhx);
    *bhy = _mm512_mask_blend_epi16(keep, hy, *bhy);
}
SS__DARTJIT_SCORES(avx512, __m512i, SS__DARTJIT_AVX512_HOT)

/* Constants of the AVX-512 block: per slot s its lane (s >> 3) + 4 (s & 7), per lane j its
   slot; R's sources (slot s + 8, then u + 1, then the next block's first O). */
static const uint16_t ss__dartjit_z_lane[32] = {0, 4, 8, 12, 16, 20, 24, 28, 1, 5, 9, 13, 17, 21, 25, 29,
                                           2, 6, 10, 14, 18, 22, 26, 30, 3, 7, 11, 15, 19, 23, 27, 31};
static const uint16_t ss__dartjit_z_slot[32] = {0, 8, 16, 24, 1, 9, 17, 25, 2, 10, 18, 26, 3, 11, 19, 27,
                                           4, 12, 20, 28, 5, 13, 21, 29, 6, 14, 22, 30, 7, 15, 23, 31};
static const uint16_t ss__dartjit_z_r[32] = {8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23,
                                        24, 25, 26, 27, 28, 29, 30, 31, 1, 2, 3, 4, 5, 6, 7, 32};
/* the word mask of a store of 8 points from 4 bits of lanes */
static const uint16_t ss__dartjit_z_wm[16] = {0x0000, 0x0003, 0x0030, 0x0033, 0x0300, 0x0303, 0x0330, 0x0333,
                                         0x3000, 0x3003, 0x3030, 0x3033, 0x3300, 0x3303, 0x3330, 0x3333};

/* The cells x0, x0 + 2, ..., x0 + 2 (cnt - 1) of row y (lanes 0 .. cnt - 1 of a block of 32,
   x0 = 1 or 2 mod 64, every neighbour inside the grid), phase 1..3: ss__dartjit_block_avx2 with 32
   lanes and the pools in AVX-512's layout. */
SS__DARTJIT_AVX512_HOT void ss__dartjit_block_avx512_in(ss__dartjit *d, uint32_t y, unsigned phase, uint32_t x0,
                                              uint32_t cnt, ss__dartjit_step *st, uint32_t loy, uint64_t wy)
{
    const __m512i j2 = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
    const __m512i zlane = _mm512_loadu_si512((const void *)ss__dartjit_z_lane);
    const __m512i zslot = _mm512_loadu_si512((const void *)ss__dartjit_z_slot);
    const __m512i ridx = _mm512_loadu_si512((const void *)ss__dartjit_z_r);
    const __m128i sh = _mm_cvtsi32_si128((int)d->s);
    uint32_t s = d->s, nx = d->nx, basey = d->by - (loy >> s), j, k, m, c = y * nx + x0;
    uint32_t bx31, lim = nx - x0 + 1u, okl, fb;
    ss__dartjit_bases_avx512 bqv;
    __m512i lx0, lx1, wx0, wx1, wuv, cbx, cby, wuy, bs, bi, bhx, bhy, dl, byv;
    __mmask32 valid, ok;
    ss__dartjit_rowpts_avx512 lo, mid, hi;
    ss__dartjit_pool *pl = d->pool;
    if (d->lgx < 32u) {
        __m128i gs = _mm_cvtsi32_si128((int)(32u - d->lgx));
        __m512i xl = _mm512_set1_epi32((int)(x0 + 2u * (cnt - 1u)));
        lx0 = _mm512_sll_epi32(_mm512_min_epu32(_mm512_add_epi32(_mm512_set1_epi32((int)x0), j2), xl), gs);
        lx1 = _mm512_sll_epi32(_mm512_min_epu32(_mm512_add_epi32(_mm512_set1_epi32((int)(x0 + 32u)), j2), xl), gs);
        wx0 = wx1 = _mm512_sll_epi32(_mm512_set1_epi32(1), gs);
    } else {
        uint32_t *lw = d->lw;
        for (j = 0; j < 32u; ++j) {
            if (j < cnt) {
                lw[j] = (uint32_t)(st->lq << st->lk);
                lw[32u + j] = (uint32_t)(st->hq - (uint64_t)lw[j]);
                ss__dartjit_step_next(st);
            } else {
                lw[j] = lw[cnt - 1u];
                lw[32u + j] = lw[32u + cnt - 1u];
            }
        }
        lx0 = _mm512_loadu_si512((const void *)lw);
        lx1 = _mm512_loadu_si512((const void *)(lw + 16));
        wx0 = _mm512_loadu_si512((const void *)(lw + 32));
        wx1 = _mm512_loadu_si512((const void *)(lw + 48));
    }
    {
        /* per lane: base x, dl (the next lane's floor(lo / 2^s) less its own; lane 31: 0), w >> s */
        __m512i cb = _mm512_set1_epi32((int)d->bx), sa = _mm512_srl_epi32(lx0, sh), sb = _mm512_srl_epi32(lx1, sh);
        __m512i ba = _mm512_sub_epi32(cb, sa), bb = _mm512_sub_epi32(cb, sb);
        __m512i n1 = _mm512_setr_epi32(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
        __m512i n2 = _mm512_setr_epi32(17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 31);
        __m512i da = _mm512_sub_epi32(_mm512_permutex2var_epi32(sa, n1, sb), sa);
        __m512i db = _mm512_sub_epi32(_mm512_permutex2var_epi32(sa, n2, sb), sb);
        byv = _mm512_set1_epi32((int)basey);
        {
            /* words of Q_j: lane t: (base of lane 8j + t, by, base of 8j + 4 + t, by) */
            const __m512i jw = _mm512_setr_epi32(0, 0, 4, 0, 1, 0, 5, 0, 2, 0, 6, 0, 3, 0, 7, 0);
            bqv.b0 = _mm512_mask_blend_epi32(0xaaaa, _mm512_permutex2var_epi32(ba, jw, bb), byv);
            bqv.b1 = _mm512_mask_blend_epi32(0xaaaa, _mm512_permutex2var_epi32(ba, _mm512_add_epi32(jw, _mm512_set1_epi32(8)), bb), byv);
            bqv.b2 = _mm512_mask_blend_epi32(0xaaaa, _mm512_permutex2var_epi32(ba, _mm512_add_epi32(jw, _mm512_set1_epi32(16)), bb), byv);
            bqv.b3 = _mm512_mask_blend_epi32(0xaaaa, _mm512_permutex2var_epi32(ba, _mm512_add_epi32(jw, _mm512_set1_epi32(24)), bb), byv);
        }
        dl = _mm512_permutexvar_epi16(zlane, ss__dartjit_pack_avx512(da, db));
        wuv = _mm512_permutexvar_epi16(zlane, ss__dartjit_pack_avx512(_mm512_srl_epi32(wx0, sh), _mm512_srl_epi32(wx1, sh)));
        bx31 = (uint32_t)_mm_extract_epi32(_mm512_extracti32x4_epi32(bb, 3), 3);
    }
    valid = _mm512_cmplt_epu16_mask(zlane, _mm512_set1_epi16((short)cnt));
    cbx = _mm512_set1_epi16((short)(uint16_t)d->bx);
    cby = _mm512_set1_epi16((short)(uint16_t)d->by);
    wuy = _mm512_set1_epi16((short)(uint16_t)(wy >> s));
    ss__dartjit_rows_avx512(d, c, phase, &bqv, dl, ridx, bx31, basey, lim, &lo, &mid, &hi);
    ss__dartjit_scores_avx512(pl, 0u, phase, &lo, &mid, &hi, cbx, cby, wuv, wuy, &bs, &bi, &bhx, &bhy);
    ok = _mm512_cmpge_epu16_mask(bs, _mm512_set1_epi16((short)(uint16_t)d->floor_q)) & valid;
    okl = (uint32_t)_mm512_movepi16_mask(_mm512_permutexvar_epi16(zslot, _mm512_movm_epi16(ok)));
    fb = (uint32_t)_mm512_movepi16_mask(_mm512_permutexvar_epi16(zslot, _mm512_movm_epi16(valid & ~ok)));
    {
        /* the cells' draws in lane order (cells c + 2j), the slots' refills in slot order */
        __m512i rx0 = ss__dartjit_draws_avx512(d->kx, c, j2), rx1 = ss__dartjit_draws_avx512(d->kx, c + 32u, j2);
        __m512i ry0 = ss__dartjit_draws_avx512(d->ky, c, j2), ry1 = ss__dartjit_draws_avx512(d->ky, c + 32u, j2);
        __m512i nhx = _mm512_permutexvar_epi16(zlane, ss__dartjit_pack_avx512(_mm512_srli_epi32(rx0, 24), _mm512_srli_epi32(rx1, 24)));
        __m512i nhy = _mm512_permutexvar_epi16(zlane, ss__dartjit_pack_avx512(_mm512_srli_epi32(ry0, 24), _mm512_srli_epi32(ry1, 24)));
        __m512i bxl = _mm512_permutexvar_epi16(zslot, bhx), byl = _mm512_permutexvar_epi16(zslot, bhy);
        const __m512i wyv = _mm512_set1_epi32((int)(uint32_t)wy);
        const __m512i loyv = _mm512_set1_epi32((int)loy);
        __m512i vx0, vx1, vy0, vy1;
        uint32_t *w = (uint32_t *)d->xy + 2u * (size_t)c;
        for (k = 0; k < SS__DARTJIT_K; ++k) {
            __mmask32 sel = _mm512_cmpeq_epi16_mask(bi, _mm512_set1_epi16((short)k)) & ok;
            __m256i *px8 = (__m256i *)(void *)pl->hx[k], *py8 = (__m256i *)(void *)pl->hy[k];
            _mm256_storeu_si256(px8, _mm512_cvtepi16_epi8(_mm512_mask_blend_epi16(sel, _mm512_cvtepu8_epi16(_mm256_loadu_si256(px8)), nhx)));
            _mm256_storeu_si256(py8, _mm512_cvtepi16_epi8(_mm512_mask_blend_epi16(sel, _mm512_cvtepu8_epi16(_mm256_loadu_si256(py8)), nhy)));
        }
        vx0 = ss__dartjit_point_avx512(_mm512_castsi512_si256(bxl), rx0, lx0, wx0);
        vx1 = ss__dartjit_point_avx512(_mm512_extracti64x4_epi64(bxl, 1), rx1, lx1, wx1);
        vy0 = ss__dartjit_point_avx512(_mm512_castsi512_si256(byl), ry0, loyv, wyv);
        vy1 = ss__dartjit_point_avx512(_mm512_extracti64x4_epi64(byl, 1), ry1, loyv, wyv);
        /* store m: columns x0 + 8m .. x0 + 8m + 7, lanes 4m .. 4m + 3 at points 0, 2, 4, 6 */
        for (m = 0; m < 8u; ++m) {
            __mmask16 wm = (__mmask16)ss__dartjit_z_wm[(okl >> (4u * m)) & 15u];
            __m512i id = _mm512_add_epi32(_mm512_set1_epi32((int)(4u * (m & 3u))),
                                          _mm512_setr_epi32(0, 16, 0, 0, 1, 17, 0, 0, 2, 18, 0, 0, 3, 19, 0, 0));
            if (wm) _mm512_mask_storeu_epi32(w + 16u * m, wm, _mm512_permutex2var_epi32(m < 4u ? vx0 : vx1, id, m < 4u ? vy0 : vy1));
        }
    }
    if (fb) ss__dartjit_fallbacks(d, y, x0, cnt, fb, loy, wy); /* lanes without a candidate at the floor (rare) */
}

SS__DARTJIT_PHASES(avx512, __attribute__((target("avx512f,avx512bw"))))
#if defined(__cplusplus) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

/* The cells x, x + 2, ... of row y by ss__dartjit_place, or its AVX2 form where simd (the same
   points) */
#define SS__DARTJIT_PLACES(name_, attr_, place_)                                                   \
    attr_ void name_(ss__dartjit *d, uint32_t x, uint32_t y, unsigned phase, ss__dartjit_step *st, \
                     uint32_t loy, uint64_t wy)                                                    \
    {                                                                                              \
        for (; x < d->nx; x += 2u, ss__dartjit_step_next(st)) {                                    \
            uint32_t lox = (uint32_t)(st->lq << st->lk);                                           \
            place_(d, x, y, phase, lox, st->hq - (uint64_t)lox, loy, wy);                          \
        }                                                                                          \
    }
SS__DARTJIT_PLACES(ss__dartjit_places__reference, static, ss__dartjit_place)
#if SS__X86_AVX2
SS__DARTJIT_PLACES(ss__dartjit_places__avx2, static SS__AVX2, ss__dartjit_place_avx2)

/* cell x alone (the first column's, before a row's vector blocks), st stepped past it */
static SS__AVX2 void ss__dartjit_place1__avx2(ss__dartjit *d, uint32_t x, uint32_t y, unsigned phase,
                                              ss__dartjit_step *st, uint32_t loy, uint64_t wy)
{
    uint32_t lox = (uint32_t)(st->lq << st->lk);
    ss__dartjit_place_avx2(d, x, y, phase, lox, st->hq - (uint64_t)lox, loy, wy);
    ss__dartjit_step_next(st);
}
#endif

static void ss__dartjit_places(ss__dartjit *d, uint32_t x, uint32_t y, unsigned phase, ss__dartjit_step *st,
                               uint32_t loy, uint64_t wy, int simd)
{
#if SS__X86_AVX2
    if (simd) {
        ss__dartjit_places__avx2(d, x, y, phase, st, loy, wy);
        return;
    }
#endif
    (void)simd;
    ss__dartjit_places__reference(d, x, y, phase, st, loy, wy);
}

/* One phase of one row: the cells of row y whose column parity is px. */
static void ss__dartjit_row(ss__dartjit *d, uint32_t y, unsigned phase, uint32_t px, int simd)
{
    uint32_t x = px, loy = ss__cell_lo(y, d->ny);
    uint64_t wy = ss__dartjit_hi(y, d->ny) - loy;
    ss__dartjit_step st;
    if (px >= d->nx) return;
    ss__dartjit_step_init(&st, px, d->nx);
    if (phase == 0u) {
#if SS__X86_AVX2
        if (simd && d->lgx < 32u) {
            ss__dartjit_row0_avx2(d, y, loy, wy);
            return;
        }
#endif
        for (; x < d->nx; x += 2u, ss__dartjit_step_next(&st)) {
            uint32_t lox = (uint32_t)(st.lq << st.lk), c = y * d->nx + x;
            uint64_t wx = st.hq - ((uint64_t)lox);
            ss__st(d->xy, 2u * (size_t)c, lox + (uint32_t)(((uint64_t)ss__rand(d->kx, c) * wx) >> 32));
            ss__st(d->xy, 2u * (size_t)c + 1u,
                   loy + (uint32_t)(((uint64_t)ss__rand(d->ky, c) * wy) >> 32));
        }
        return;
    }
#if SS__X86_AVX2
    if (simd && y >= 1u && y + 1u < d->ny && d->nx > 6u) { /* (below 7 columns a short block costs more) */
        if (x == 0) { /* the first column: a border cell */
            ss__dartjit_place1__avx2(d, 0u, y, phase, &st, loy, wy);
            x += 2u;
        }
        /* blocks of 16 (AVX2) or 32 (AVX-512) interior cells, lane 0 at x = 1 or 2 mod 32 or
           64, the last one of those left before the row's last column */
        while (x + 2u < d->nx) {
            uint32_t lanes = simd == 2 ? 32u : 16u, cnt = (d->nx - x) / 2u < lanes ? (d->nx - x) / 2u : lanes;
#if SS__X86_AVX512
            if (simd == 2)
                ss__dartjit_block_avx512(d, y, phase, x, cnt, &st, loy, wy);
            else
#endif
                ss__dartjit_block_avx2(d, y, phase, x, cnt, &st, loy, wy);
            x += 2u * cnt;
        }
        if (d->lgx < 32u) ss__dartjit_step_init(&st, x, d->nx); /* blocks do not step it then */
    }
#else
    (void)simd;
#endif
    ss__dartjit_places(d, x, y, phase, &st, loy, wy, simd);
}

/* The widest cell of m (plus the 2^-24 rounding of ss__cell_lo) and the narrowest. */
SS__INLINE uint64_t ss__dartjit_wmax(uint32_t m)
{
    return (((uint64_t)1 << 32) + m - 1u) / m + 256u;
}

SS__INLINE uint64_t ss__dartjit_wmin(uint32_t m)
{
    uint64_t w = ((uint64_t)1 << 32) / m;
    if (m == 1u) return w;
    return m <= ((uint32_t)1 << 24) ? w - 256u : w - 1u;
}

/* The floor distance rg (units of 2^-32): 127/256 of the narrowest cell side less its
   rounding (ss__dartjit_wmin). */
SS__INLINE uint64_t ss__dartjit_rg(uint32_t nx, uint32_t ny)
{
    uint64_t a = ss__dartjit_wmin(nx), b = ss__dartjit_wmin(ny), w = a < b ? a : b;
    return (w * 127u) >> 8;
}

static int ss__dartjit_run(uint32_t seed, uint32_t nx, uint32_t ny, void *xy, int simd)
{
    ss__dartjit d;
    ss__dartjit_pool pool;
    uint32_t j, k, l, lmax, n = nx * ny;
    uint64_t wh;
    d.nx = nx;
    d.ny = ny;
    d.xy = xy;
    d.lgx = 32u;
    if ((nx & (nx - 1u)) == 0)
        for (d.lgx = 0; ((uint32_t)1 << d.lgx) < nx; ++d.lgx) {
        }
    d.whx = ss__dartjit_wmax(nx);
    d.why = ss__dartjit_wmax(ny);
    wh = d.whx > d.why ? d.whx : d.why;
    d.s = 0;
    while (((3u * wh) >> d.s) > 65000u) d.s++;
    /* the origin of a cell's units is lo - wh - 2^s: one unit of slack keeps every floored
       neighbour position (within 2 units of the exact one) at 0 or more */
    d.bx = (uint32_t)(d.whx >> d.s) + 1u;
    d.by = (uint32_t)(d.why >> d.s) + 1u;
    d.rg = ss__dartjit_rg(nx, ny);
    /* a score of floor_q or more proves a distance of at least rg (see ss__dartjit_pick) */
    d.floor_q = (uint32_t)(((d.rg * d.rg) >> (2u * d.s + 16u)) + 1u);
    d.kx = ss__key(seed, SS__DARTJIT_DIM + 0u);
    d.ky = ss__key(seed, SS__DARTJIT_DIM + 1u);
    d.kfx = ss__key(seed, SS__DARTJIT_DIM + 2u);
    d.kfy = ss__key(seed, SS__DARTJIT_DIM + 3u);
    d.pool = &pool;
    d.lay = simd == 2;
    if (nx <= 33u) STRATSAMP_MEMSET(&pool, 0, sizeof pool); /* (the lanes left below) */
    /* up to 33 columns cell x reads lane ((x - 1) >> 1) mod 32 alone (a vector block's lanes
       past its cells score the zeroed rest, and their results are dropped): the lanes no cell
       reads, past lmax but for the last, are left (a small pattern's pool costs its columns) */
    lmax = nx <= 33u && nx >= 2u ? (nx - 2u) >> 1 : SS__DARTJIT_L - 1u;
    for (l = 0; l < SS__DARTJIT_L; l = l == lmax ? SS__DARTJIT_L - 1u : l + 1u) {
        uint32_t p = ss__dartjit_slot(d.lay, l);
        for (k = 0; k < SS__DARTJIT_K; ++k) {
            pool.hx[k][p] = (uint8_t)(ss__rand(d.kx, n + k * SS__DARTJIT_L + l) >> 24);
            pool.hy[k][p] = (uint8_t)(ss__rand(d.ky, n + k * SS__DARTJIT_L + l) >> 24);
        }
        if (l == SS__DARTJIT_L - 1u) break;
    }
    /* the wavefront: step j places phase 0 of row 2j, 1 of row 2j - 1, 2 of row 2j - 2 and 3 of
       row 2j - 3, so that every cell's earlier-phase neighbours are placed before it and its
       later-phase ones after */
    for (j = 0; 2u * j < ny + 4u; ++j) {
        uint32_t r = 2u * j;
        if (r < ny) ss__dartjit_row(&d, r, 0u, 0u, simd);
        if (r >= 1u && r - 1u < ny) ss__dartjit_row(&d, r - 1u, 1u, 1u, simd);
        if (r >= 2u && r - 2u < ny) ss__dartjit_row(&d, r - 2u, 2u, 1u, simd);
        if (r >= 3u && r - 3u < ny) ss__dartjit_row(&d, r - 3u, 3u, 0u, simd);
    }
    return (int)n;
}

/* The loops a run takes: AVX-512's 32 lanes where a row's phase has more cells than AVX2's 16
   (more than 33 columns; on narrower rows the wider blocks cost more than they save), else
   AVX2's, else the portable ones (the same bits each way) */
static int ss__dartjit_simd(uint32_t nx)
{
    return nx > 33u && ss__avx512() ? 2 : ss__avx2();
}

static int ss__gen_dartstrat_jittered(uint32_t seed, uint32_t n, void *xy)
{
    uint32_t nx, ny;
    ss__grid(n, &nx, &ny);
    return ss__dartjit_run(seed, nx, ny, xy, ss__dartjit_simd(nx));
}

SSDEF int ss_dartstrat_jittered_u32(uint32_t seed, uint32_t nx, uint32_t ny, uint32_t *xy)
{
    int e;
    if (!xy) return SS_ERR_NULL;
    if ((e = ss__grid_check(nx, ny)) != SS_OK) return e;
    return ss__dartjit_run(seed, nx, ny, xy, ss__dartjit_simd(nx));
}

SSDEF double ss_dartstrat_jittered_bound(uint32_t nx, uint32_t ny)
{
    if (ss__grid_args(nx, ny) != SS_OK) return -1.0;
    return (double)ss__dartjit_rg(nx, ny) * (1.0 / 4294967296.0);
}

/* ---- minimum distance ------------------------------------------------------------------------ */

static uint32_t ss__mindist_cell_u32(const void *src, uint32_t i, uint32_t g)
{
    const uint32_t *xy = (const uint32_t *)src;
    return ss__pdisk_cell_of(xy[2u * (size_t)i + 1u], g) * g + ss__pdisk_cell_of(xy[2u * (size_t)i], g);
}

static void ss__mindist_copy_u32(void *dst, uint32_t k, const void *src, uint32_t i)
{
    ((uint32_t *)dst)[2u * (size_t)k] = ((const uint32_t *)src)[2u * (size_t)i];
    ((uint32_t *)dst)[2u * (size_t)k + 1u] = ((const uint32_t *)src)[2u * (size_t)i + 1u];
}

/* exact squared distances (saturating at UINT64_MAX); ctx: the least so far */
static int ss__mindist_pairs_u32(void *ctx, const void *pts, uint32_t a0, uint32_t na, uint32_t b0,
                            uint32_t nb)
{
    const uint32_t *xy = (const uint32_t *)pts;
    uint64_t best = *(uint64_t *)ctx;
    uint32_t i, j;
    for (i = a0; i < a0 + na; ++i) {
        uint32_t px = xy[2u * (size_t)i], py = xy[2u * (size_t)i + 1u];
        for (j = b0 == a0 ? i + 1u : b0; j < b0 + nb; ++j) {
            uint64_t ax = ss__pdisk_absdiff(px, xy[2u * (size_t)j]);
            uint64_t ay = ss__pdisk_absdiff(py, xy[2u * (size_t)j + 1u]), sum;
            ax *= ax;
            ay *= ay;
            sum = ax + ay;
            if (sum < ax) sum = ~(uint64_t)0;
            if (sum < best) best = sum;
        }
    }
    *(uint64_t *)ctx = best;
    return best == 0;
}

SSDEF int ss_min_distance_u32(const uint32_t *xy, uint32_t n, uint64_t *d2)
{
    ss__mindist_grid gr;
    uint64_t best = ~(uint64_t)0;
    if (!xy || !d2) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (n >= 2u) {
        if (ss__mindist_build(&gr, xy, n, 8u, ss__mindist_cell_u32, ss__mindist_copy_u32) != SS_OK)
            return SS_ERR_NOMEM;
        ss__mindist_search(&gr, 0, &best, ss__mindist_pairs_u32);
        ss__mindist_free(&gr);
    }
    *d2 = best;
    return SS_OK;
}

#ifndef STRATSAMP_NO_SAMPLER
/* >>sampler-bluenoise -------------------------------------------------------------------------
   The renderer sampler's kernels of the blue-noise family (see ss__smp_ops): every kind here is
   a batch kind, its patterns ss_generate's.
   ------------------------------------------------------------------------------------------- */
/* The most working memory ss__gen_bridson takes for n points (its first try's: the grid, the
   active list, the offsets' table), plus the arena's alignment; 0 past the grid's limit. It
   grows with n, so the renderer sampler's scratch for spp serves every smaller count. */
static size_t ss__bridson_scratch_size(uint32_t n)
{
    uint32_t d = ss__pdisk_target_radius(n, SS__PDISK_BRI_A, SS__PDISK_BRI_B, SS__PDISK_BRI_S);
    uint32_t g = d ? ss__pdisk_grid_dim(d) : 0u;
    uint64_t amax = n, b;
    if (!g) return 0;
    if (amax > (uint64_t)g * g) amax = (uint64_t)g * g;
    b = 8u * ((uint64_t)g + 1u) + 8u * (uint64_t)(g + 4u) * (g + 4u) + 8u * amax +
        (amax >= SS__PDISK_OFS_MIN ? 2048u * 8u : 0u) + 4u * 8u;
    return (uint64_t)(size_t)b == b ? (size_t)b : 0u;
}

/* Bridson's pattern in the renderer sampler: ss__gen_bridson's points, its memory from the
   scratch init took (ss__bridson_scratch_size(spp)) */
static int ss__smp_make_bridson(uint32_t seed, uint32_t n, void *xy, void *scratch)
{
    ss__arena a;
    a.at = (unsigned char *)scratch;
    a.left = ss__bridson_scratch_size(n);
    return ss__pdisk_gen_target(1, seed, n, xy, &a);
}

/* Poisson's pattern in the renderer sampler: ss__gen_poisson's points, its memory from the
   scratch init took; a set whose subdivision would outgrow it ends there (ss__pdisk_darts),
   short, and the sampler completes it */
#define SS__PDISK_ROOM 2048u
static size_t ss__poisson_scratch_size(uint32_t n)
{
    uint32_t d = ss__pdisk_target_radius(n, SS__PDISK_POI_A, SS__PDISK_POI_B, SS__PDISK_POI_S);
    uint32_t g = d ? ss__pdisk_grid_dim(d) : 0u;
    uint64_t cells = (uint64_t)g * g, b;
    if (!g) return 0;
    /* the grid, the work block, and for the levels that outgrow it 8 bytes a cell and
       SS__PDISK_ROOM more (a set that needs more, rare, ends early; an AVR's 8192 bytes hold
       it at a renderer's spp) */
    b = 8u * ((uint64_t)g + 1u) + 8u * (uint64_t)(g + 4u) * (g + 4u) +
        ((cells * SS__PDISK_WORK_A + 3u) & ~(uint64_t)3) + cells * SS__PDISK_WORK_B +
        8u * cells + SS__PDISK_ROOM + 32u * 8u;
    return (uint64_t)(size_t)b == b ? (size_t)b : 0u;
}

static int ss__smp_make_poisson(uint32_t seed, uint32_t n, void *xy, void *scratch)
{
    ss__arena a;
    a.at = (unsigned char *)scratch;
    a.left = ss__poisson_scratch_size(n);
    return ss__pdisk_gen_target(0, seed, n, xy, &a);
}

SS__SMP_BATCH_OPS(poisson, ss__smp_make_poisson, ss__poisson_scratch_size)
SS__SMP_BATCH_OPS(bridson, ss__smp_make_bridson, ss__bridson_scratch_size)
SS__SMP_BATCH_OPS(dartstrat, ss__smp_make_dartstrat, ss__dartstrat_scratch_size)
SS__SMP_BATCH_OPS(dartstrat_jittered, 0, 0)
#endif /* STRATSAMP_NO_SAMPLER */

#endif
#ifndef STRATSAMP_NO_ANALYSIS
/* >>analysis ----------------------------------------------------------------------------------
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
        SS__COPY(&u, xy + i, sizeof u);
        if (u > ((uint64_t)0x3ff00000u << 32) && u != ((uint64_t)0x80000000u << 32)) return SS_ERR_ARG;
    }
    return SS_OK;
}

/* SS_ERR_ARG when one of the m values is NaN or infinite (on the bits, as above). */
static int ss__check_finite(const double *v, size_t m)
{
    size_t i;
    for (i = 0; i < m; ++i) {
        uint64_t u;
        SS__COPY(&u, v + i, sizeof u);
        if (((u >> 52) & 0x7ffu) == 0x7ffu) return SS_ERR_ARG;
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
    if (a != r) STRATSAMP_MEMCPY(r, a, (size_t)m * sizeof *r);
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

/* the records' key and other coordinate swapped */
static void ss__swap_ka(ss__rec *r, uint32_t n)
{
    uint32_t i;
    for (i = 0; i < n; ++i) {
        double k = r[i].k;
        r[i].k = r[i].a;
        r[i].a = k;
    }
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
    ss__swap_ka(r, n);
    ss__sort_pairs(r, tmp, n, -1);
    ss__sorted_abs_terms(r, n, &ax, &cxy);
    /* |dx| |dy|: in x order, merge by y */
    ss__swap_ka(r, n);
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
    if ((unsigned)kind > (unsigned)SS_DISC_WRAPAROUND) return SS_ERR_ARG;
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
    if ((unsigned)kind > (unsigned)SS_DISC_WRAPAROUND) return SS_ERR_ARG;
    if (!out) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    if ((double)n * (double)(2u * sizeof(ss__rec)) > (double)((size_t)-1)) return SS_ERR_TOO_LARGE;
    rec = (ss__rec *)ss__alloc(2u * (uint64_t)n * sizeof *rec);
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

static uint32_t ss__mindist_cell_d(const void *src, uint32_t i, uint32_t g)
{
    const double *xy = (const double *)src;
    uint32_t cx = (uint32_t)(xy[2u * (size_t)i] * (double)g);
    uint32_t cy = (uint32_t)(xy[2u * (size_t)i + 1u] * (double)g);
    return (cy < g ? cy : g - 1u) * g + (cx < g ? cx : g - 1u); /* 1.0 is in the last cell */
}

static void ss__mindist_copy_d(void *dst, uint32_t k, const void *src, uint32_t i)
{
    ((double *)dst)[2u * (size_t)k] = ((const double *)src)[2u * (size_t)i];
    ((double *)dst)[2u * (size_t)k + 1u] = ((const double *)src)[2u * (size_t)i + 1u];
}

typedef struct ss__mindist_d {
    double best2;
    int torus;
} ss__mindist_d;

static int ss__mindist_pairs_d(void *ctx, const void *pts, uint32_t a0, uint32_t na, uint32_t b0,
                          uint32_t nb)
{
    ss__mindist_d *m = (ss__mindist_d *)ctx;
    const double *xy = (const double *)pts;
    double best2 = m->best2;
    uint32_t i, j;
    for (i = a0; i < a0 + na; ++i) {
        double xi = xy[2u * (size_t)i], yi = xy[2u * (size_t)i + 1u];
        for (j = b0 == a0 ? i + 1u : b0; j < b0 + nb; ++j) {
            double dx = fabs(xi - xy[2u * (size_t)j]), dy = fabs(yi - xy[2u * (size_t)j + 1u]);
            if (m->torus) {
                if (dx > 0.5) dx = 1.0 - dx;
                if (dy > 0.5) dy = 1.0 - dy;
            }
            if (dx * dx + dy * dy < best2) best2 = dx * dx + dy * dy;
        }
    }
    m->best2 = best2;
    return best2 == 0.0;
}

SSDEF int ss_min_distance(const double *xy, uint32_t n, int torus, double *out)
{
    ss__mindist_grid gr;
    ss__mindist_d m;
    int r;
    if (!out) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    if (n < 2) return SS_ERR_COUNT;
    if (ss__mindist_build(&gr, xy, n, 16u, ss__mindist_cell_d, ss__mindist_copy_d) != SS_OK) return SS_ERR_NOMEM;
    m.best2 = HUGE_VAL;
    m.torus = torus != 0;
    ss__mindist_search(&gr, m.torus, &m, ss__mindist_pairs_d);
    ss__mindist_free(&gr);
    *out = sqrt(m.best2);
    return SS_OK;
}

/* ----- spectrum ----- */

/* The checks of ss_periodogram and ss_periodogram_add, in their order */
static int ss__periodogram_args(const double *xy, uint32_t n, int r, const double *p)
{
    if (!p) return SS_ERR_NULL;
    if (r < 1) return SS_ERR_ARG;
    if (r > SS_PERIODOGRAM_MAX_R) return SS_ERR_TOO_LARGE;
    return ss__check_points(xy, n);
}

SSDEF int ss_periodogram_add(const double *xy, uint32_t n, int r, double *p)
{
    size_t w, i, rows, k;
    int fx, fy;
    double *acc, *ex, *ey;
    int res = ss__periodogram_args(xy, n, r, p);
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
    int res = ss__periodogram_args(xy, n, r, p);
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
    if (ss__check_finite(p, (2u * (size_t)r + 1u) * (2u * (size_t)r + 1u)) != SS_OK) return SS_ERR_ARG;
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
    if (ss__check_finite(p, (2u * (size_t)r + 1u) * (2u * (size_t)r + 1u)) != SS_OK) return SS_ERR_ARG;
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
    if ((unsigned)f >= (unsigned)SS_INT_COUNT) return NULL;
    return ss__integrand_names[f];
}

SSDEF int ss_integrand_reference(ss_integrand f, double *ref)
{
    double g;
    if ((unsigned)f >= (unsigned)SS_INT_COUNT) return SS_ERR_ARG;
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
    double xy[2];
    if ((unsigned)f >= (unsigned)SS_INT_COUNT) return SS_ERR_ARG;
    if (!value) return SS_ERR_NULL;
    xy[0] = x;
    xy[1] = y;
    if (ss__check_points(xy, 1) != SS_OK) return SS_ERR_ARG; /* in [0,1], not NaN */
    *value = ss__integrand(f, x, y);
    return SS_OK;
}

SSDEF int ss_integrate(ss_integrand f, const double *xy, uint32_t n, double *estimate)
{
    ss__ksum s;
    uint32_t i;
    int r;
    if ((unsigned)f >= (unsigned)SS_INT_COUNT) return SS_ERR_ARG;
    if (!estimate) return SS_ERR_NULL;
    r = ss__check_points(xy, n);
    if (r != SS_OK) return r;
    ss__kinit(&s);
    for (i = 0; i < n; ++i) ss__kadd(&s, ss__integrand(f, xy[2u * (size_t)i], xy[2u * (size_t)i + 1u]));
    *estimate = ss__kval(&s) / (double)n;
    return SS_OK;
}

#undef SS__PI
#endif

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_IMPLEMENTATION_DONE */
#endif /* STRATSAMP_IMPLEMENTATION */

/* >>licence -----------------------------------------------------------------------------------
   The licence
   ------------------------------------------------------------------------------------------- */

/*
------------------------------------------------------------------------------
This software is available under 2 licenses -- choose whichever you prefer.
------------------------------------------------------------------------------
ALTERNATIVE A - MIT License
Copyright (c) 2026 the stratsamp developers
Permission is hereby granted, free of charge, to any person obtaining a copy of
this software and associated documentation files (the "Software"), to deal in
the Software without restriction, including without limitation the rights to
use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies
of the Software, and to permit persons to whom the Software is furnished to do
so, subject to the following conditions:
The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.
THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
------------------------------------------------------------------------------
ALTERNATIVE B - Public Domain (www.unlicense.org)
This is free and unencumbered software released into the public domain.
Anyone is free to copy, modify, publish, use, compile, sell, or distribute this
software, either in source code form or as a compiled binary, for any purpose,
commercial or non-commercial, and by any means.
In jurisdictions that recognize copyright laws, the author or authors of this
software dedicate any and all copyright interest in the software to the public
domain. We make this dedication in perpetuity for the benefit of the public and
to the detriment of our heirs and successors. We intend this dedication to be an
overt inclusion of a government certification of the software in the
public domain.
------------------------------------------------------------------------------
*/
