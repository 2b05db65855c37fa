/* tests/api_null.h - the NULL sweep: every public function of stratsamp.h that takes a pointer
   is called with each of its pointers NULL in turn (the others valid), and must return
   SS_ERR_NULL (or its documented answer for NULL: -1, 0, NULL, a no-op) without a crash.
   Included by tests/test_api.c, which also checks that every such function the header
   declares is named in api_null_names (so a new one without the check fails the test), and
   by tests/fuzz_api.c, which runs the sweep once. NULL_CHECK(cond, fn, what) reports. */
#ifndef SS_API_NULL_H
#define SS_API_NULL_H

/* the functions the sweep calls, each with every pointer argument NULL */
static const char *const api_null_names[] = {
    "ss_generate", "ss_generate_d", "ss_generate_u32", "ss_strerror", "ss_kind_name",
    "ss_kind_from_name", "ss_sample_u32", "ss_pad_u32", "ss_random_at", "ss_random_u32",
    "ss_sampler_init", "ss_sampler_init_buffer", "ss_sampler_release", "ss_sampler_status",
    "ss_sampler_pixel_seed", "ss_sampler_pattern_seed", "ss_start_pixel_sample", "ss_get2u",
    "ss_get2f", "ss_get1f", "ss_get2d", "ss_get1d", "ss_get1u", "ss_sampler_reseed",
    "ss_sampler_parse",
    "ss_disk_concentric", "ss_hemisphere_cosine", "ss_hemisphere_uniform", "ss_sphere_uniform",
    "ss_triangle_uniform", "ss_disk_concentric_d", "ss_hemisphere_cosine_d",
    "ss_hemisphere_uniform_d", "ss_sphere_uniform_d", "ss_triangle_uniform_d",
    "ss_jittered_grid", "ss_jittered_u32", "ss_jittered_at", "ss_nrooks_u32", "ss_nrooks_at",
    "ss_mj_u32", "ss_cmj_u32", "ss_cmj_at",
    "ss_pj_u32", "ss_pj_at", "ss_pmj_u32", "ss_pmj_u32_scratch", "ss_pmj02_u32", "ss_pmj02_at",
    "ss_pmj02bn_u32", "ss_pmj02bn_u32_scratch",
    "ss_sobol_u32", "ss_sobol_at", "ss_sobol_shuffled_u32", "ss_sobol_shuffled_at",
    "ss_halton_u32", "ss_halton_at", "ss_hammersley_u32", "ss_hammersley_at",
    "ss_poisson_u32", "ss_bridson_u32", "ss_dartstrat_defaults", "ss_dartstrat_u32",
    "ss_dartstrat_bound", "ss_dartstrat_jittered_u32", "ss_min_distance_u32",
    "ss_discrepancy", "ss_discrepancy_exact", "ss_discrepancy_fast", "ss_min_distance",
    "ss_periodogram", "ss_periodogram_add", "ss_radial_power", "ss_spectral_stats",
    "ss_integrand_name", "ss_integrand_reference", "ss_integrand_eval", "ss_integrate",
    NULL};

/* Runs the sweep; NULL_CHECK(cond, fn, what) is called for every promise. */
#define API_NULL_SWEEP(NULL_CHECK)                                                             \
    do {                                                                                       \
        uint32_t w_[64], o_[2];                                                                \
        float f_[64], v_[3];                                                                   \
        double d_[64], r_ = 0, r2_ = 0;                                                        \
        uint64_t q_ = 0;                                                                       \
        ss_kind k_;                                                                            \
        ss_sampler s_;                                                                         \
        static unsigned char sbuf_[1u << 16];                                                  \
        int i_;                                                                                \
        for (i_ = 0; i_ < 64; ++i_) d_[i_] = (double)i_ / 64.0;                               \
        NULL_CHECK(ss_generate(SS_SOBOL, 1u, 8u, NULL) == SS_ERR_NULL, "ss_generate", "xy");    \
        NULL_CHECK(ss_generate_d(SS_SOBOL, 1u, 8u, NULL) == SS_ERR_NULL, "ss_generate_d", "xy"); \
        NULL_CHECK(ss_generate_u32(SS_SOBOL, 1u, 8u, NULL) == SS_ERR_NULL, "ss_generate_u32", "xy"); \
        NULL_CHECK(ss_strerror(0) != NULL, "ss_strerror", "never NULL");                       \
        NULL_CHECK(ss_kind_name(SS_KIND_COUNT) == NULL, "ss_kind_name", "NULL for a non-kind"); \
        NULL_CHECK(ss_kind_from_name(NULL, &k_) == SS_ERR_NULL, "ss_kind_from_name", "name");  \
        NULL_CHECK(ss_kind_from_name("sobol", NULL) == SS_ERR_NULL, "ss_kind_from_name", "kind"); \
        NULL_CHECK(ss_sample_u32(SS_SOBOL, 1u, 8u, 0u, 0u, NULL) == SS_ERR_NULL, "ss_sample_u32", "out"); \
        NULL_CHECK(ss_pad_u32(SS_SOBOL, 1u, 8u, 1u, NULL) == SS_ERR_NULL, "ss_pad_u32", "xy");  \
        NULL_CHECK(ss_random_at(1u, 0u, NULL) == SS_ERR_NULL, "ss_random_at", "out");          \
        NULL_CHECK(ss_random_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_random_u32", "xy");         \
        NULL_CHECK(ss_sampler_init(NULL, SS_SOBOL, 4u, 1u, 0u) == SS_ERR_NULL, "ss_sampler_init", "s"); \
        NULL_CHECK(ss_sampler_init_buffer(NULL, SS_SOBOL, 4u, 1u, 0u, sbuf_, sizeof sbuf_) == SS_ERR_NULL, \
                   "ss_sampler_init_buffer", "s");                                             \
        NULL_CHECK(ss_sampler_init_buffer(&s_, SS_SOBOL, 4u, 1u, 0u, NULL, sizeof sbuf_) == SS_ERR_NULL, \
                   "ss_sampler_init_buffer", "buf");                                           \
        ss_sampler_release(&s_);                                                               \
        ss_sampler_release(NULL);                                                              \
        NULL_CHECK(1, "ss_sampler_release", "NULL: a no-op");                                  \
        NULL_CHECK(ss_sampler_status(NULL) == SS_ERR_NULL, "ss_sampler_status", "s");          \
        NULL_CHECK(ss_sampler_pixel_seed(NULL, 1u, 2u, 0u) == ss_sampler_pixel_seed(NULL, 1u, 2u, 0u), \
                   "ss_sampler_pixel_seed", "s NULL: no crash");                               \
        NULL_CHECK(ss_sampler_pattern_seed(NULL, 1u, 2u, 0u, 3u) ==                            \
                       ss_pad_seed(ss_sampler_pixel_seed(NULL, 1u, 2u, 0u), 3u),               \
                   "ss_sampler_pattern_seed", "s NULL: the padding's seed");                  \
        ss_start_pixel_sample(NULL, 1u, 2u, 3u);                                               \
        NULL_CHECK(1, "ss_start_pixel_sample", "s NULL: a no-op");                             \
        o_[0] = o_[1] = 7u;                                                                    \
        ss_get2u(NULL, o_);                                                                    \
        NULL_CHECK(o_[0] == 0u && o_[1] == 0u, "ss_get2u", "s NULL: zeros");                   \
        f_[0] = f_[1] = 7.0f;                                                                  \
        ss_get2f(NULL, f_);                                                                    \
        NULL_CHECK(f_[0] == 0.0f && f_[1] == 0.0f, "ss_get2f", "s NULL: zeros");               \
        NULL_CHECK(ss_get1f(NULL) == 0.0f, "ss_get1f", "s NULL: 0");                           \
        NULL_CHECK(ss_get1u(NULL) == 0u, "ss_get1u", "s NULL: 0");                             \
        NULL_CHECK(ss_get1d(NULL) == 0.0, "ss_get1d", "s NULL: 0");                            \
        d_[0] = d_[1] = 7.0;                                                                   \
        ss_get2d(NULL, d_);                                                                    \
        NULL_CHECK(d_[0] == 0.0 && d_[1] == 0.0, "ss_get2d", "s NULL: zeros");                 \
        NULL_CHECK(ss_sampler_reseed(NULL, 1u) == SS_ERR_NULL, "ss_sampler_reseed", "s");      \
        {                                                                                      \
            unsigned fl_ = 0;                                                                  \
            NULL_CHECK(ss_sampler_parse(NULL, &k_, &fl_) == SS_ERR_NULL &&                      \
                           ss_sampler_parse("sobol", NULL, &fl_) == SS_ERR_NULL &&              \
                           ss_sampler_parse("sobol", &k_, NULL) == SS_ERR_NULL,                 \
                       "ss_sampler_parse", "each pointer");                                    \
        }                                                                                      \
        if (ss_sampler_init(&s_, SS_SOBOL, 4u, 1u, 0u) == SS_OK) {                             \
            ss_start_pixel_sample(&s_, 0u, 0u, 0u);                                            \
            ss_get2u(&s_, NULL);                                                               \
            ss_get2f(&s_, NULL);                                                               \
            ss_get2u(&s_, o_);                                                                 \
            ss_sample_u32(SS_SOBOL, ss_sampler_pixel_seed(&s_, 0u, 0u, 0u), 4u, 0u, 2u, w_);    \
            NULL_CHECK(o_[0] == w_[0] && o_[1] == w_[1], "ss_get2u",                            \
                       "out NULL: the slot is skipped, nothing written");                      \
        }                                                                                      \
        ss_sampler_release(&s_);                                                               \
        v_[0] = 0.5f; v_[1] = 0.5f;                                                            \
        ss_disk_concentric(NULL, f_);                                                          \
        ss_disk_concentric(v_, NULL);                                                          \
        NULL_CHECK(1, "ss_disk_concentric", "NULL: a no-op");                                  \
        ss_hemisphere_cosine(NULL, f_);                                                        \
        ss_hemisphere_cosine(v_, NULL);                                                        \
        NULL_CHECK(1, "ss_hemisphere_cosine", "NULL: a no-op");                                \
        ss_hemisphere_uniform(NULL, f_);                                                       \
        ss_hemisphere_uniform(v_, NULL);                                                       \
        NULL_CHECK(1, "ss_hemisphere_uniform", "NULL: a no-op");                               \
        ss_sphere_uniform(NULL, f_);                                                           \
        ss_sphere_uniform(v_, NULL);                                                           \
        NULL_CHECK(1, "ss_sphere_uniform", "NULL: a no-op");                                   \
        ss_triangle_uniform(NULL, f_);                                                         \
        ss_triangle_uniform(v_, NULL);                                                         \
        NULL_CHECK(1, "ss_triangle_uniform", "NULL: a no-op");                                 \
        d_[0] = 0.5; d_[1] = 0.5;                                                              \
        ss_disk_concentric_d(NULL, d_ + 4);                                                    \
        ss_disk_concentric_d(d_, NULL);                                                        \
        ss_hemisphere_cosine_d(NULL, d_ + 4);                                                  \
        ss_hemisphere_cosine_d(d_, NULL);                                                      \
        ss_hemisphere_uniform_d(NULL, d_ + 4);                                                 \
        ss_hemisphere_uniform_d(d_, NULL);                                                     \
        ss_sphere_uniform_d(NULL, d_ + 4);                                                     \
        ss_sphere_uniform_d(d_, NULL);                                                         \
        ss_triangle_uniform_d(NULL, d_ + 4);                                                   \
        ss_triangle_uniform_d(d_, NULL);                                                       \
        NULL_CHECK(1, "ss_disk_concentric_d", "NULL: a no-op");                                \
        NULL_CHECK(1, "ss_hemisphere_cosine_d", "NULL: a no-op");                              \
        NULL_CHECK(1, "ss_hemisphere_uniform_d", "NULL: a no-op");                             \
        NULL_CHECK(1, "ss_sphere_uniform_d", "NULL: a no-op");                                 \
        NULL_CHECK(1, "ss_triangle_uniform_d", "NULL: a no-op");                               \
        API_NULL_STRATIFIED(NULL_CHECK);                                                       \
        API_NULL_PROGRESSIVE(NULL_CHECK);                                                      \
        API_NULL_QMC(NULL_CHECK);                                                              \
        API_NULL_BLUENOISE(NULL_CHECK);                                                        \
        API_NULL_ANALYSIS(NULL_CHECK);                                                         \
        (void)w_; (void)d_; (void)r_; (void)r2_; (void)q_; (void)sbuf_;                        \
    } while (0)

#define API_NULL_STRATIFIED(NULL_CHECK)                                                        \
    do {                                                                                       \
        uint32_t a_ = 0, b_ = 0;                                                               \
        NULL_CHECK(ss_jittered_grid(12u, NULL, &b_) == SS_ERR_NULL, "ss_jittered_grid", "nx"); \
        NULL_CHECK(ss_jittered_grid(12u, &a_, NULL) == SS_ERR_NULL, "ss_jittered_grid", "ny"); \
        NULL_CHECK(ss_jittered_u32(1u, 4u, 2u, NULL) == SS_ERR_NULL, "ss_jittered_u32", "xy"); \
        NULL_CHECK(ss_jittered_at(1u, 4u, 2u, 0u, NULL) == SS_ERR_NULL, "ss_jittered_at", "out"); \
        NULL_CHECK(ss_nrooks_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_nrooks_u32", "xy");         \
        NULL_CHECK(ss_nrooks_at(1u, 8u, 0u, NULL) == SS_ERR_NULL, "ss_nrooks_at", "out");      \
        NULL_CHECK(ss_mj_u32(1u, 4u, 2u, NULL) == SS_ERR_NULL, "ss_mj_u32", "xy");             \
        NULL_CHECK(ss_cmj_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_cmj_u32", "xy");               \
        NULL_CHECK(ss_cmj_at(1u, 8u, 0u, NULL) == SS_ERR_NULL, "ss_cmj_at", "out");            \
    } while (0)

#define API_NULL_PROGRESSIVE(NULL_CHECK)                                                       \
    do {                                                                                       \
        NULL_CHECK(ss_pj_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_pj_u32", "xy");                 \
        NULL_CHECK(ss_pj_at(1u, 0u, NULL) == SS_ERR_NULL, "ss_pj_at", "out");                  \
        NULL_CHECK(ss_pmj_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_pmj_u32", "xy");               \
        NULL_CHECK(ss_pmj_u32_scratch(1u, 8u, NULL, sbuf_, sizeof sbuf_) == SS_ERR_NULL,       \
                   "ss_pmj_u32_scratch", "xy");                                                \
        NULL_CHECK(ss_pmj_u32_scratch(1u, 8u, w_, NULL, sizeof sbuf_) == SS_ERR_NULL,          \
                   "ss_pmj_u32_scratch", "scratch");                                           \
        NULL_CHECK(ss_pmj02_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_pmj02_u32", "xy");           \
        NULL_CHECK(ss_pmj02_at(1u, 0u, NULL) == SS_ERR_NULL, "ss_pmj02_at", "out");            \
        NULL_CHECK(ss_pmj02bn_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_pmj02bn_u32", "xy");       \
        NULL_CHECK(ss_pmj02bn_u32_scratch(1u, 8u, NULL, sbuf_, sizeof sbuf_) == SS_ERR_NULL,   \
                   "ss_pmj02bn_u32_scratch", "xy");                                            \
        NULL_CHECK(ss_pmj02bn_u32_scratch(1u, 8u, w_, NULL, sizeof sbuf_) == SS_ERR_NULL,      \
                   "ss_pmj02bn_u32_scratch", "scratch");                                       \
    } while (0)

#define API_NULL_QMC(NULL_CHECK)                                                               \
    do {                                                                                       \
        NULL_CHECK(ss_sobol_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_sobol_u32", "xy");           \
        NULL_CHECK(ss_sobol_at(1u, 0u, NULL) == SS_ERR_NULL, "ss_sobol_at", "out");            \
        NULL_CHECK(ss_sobol_shuffled_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_sobol_shuffled_u32", "xy"); \
        NULL_CHECK(ss_sobol_shuffled_at(1u, 0u, NULL) == SS_ERR_NULL, "ss_sobol_shuffled_at", "out"); \
        NULL_CHECK(ss_halton_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_halton_u32", "xy");         \
        NULL_CHECK(ss_halton_at(1u, 0u, NULL) == SS_ERR_NULL, "ss_halton_at", "out");          \
        NULL_CHECK(ss_hammersley_u32(1u, 8u, NULL) == SS_ERR_NULL, "ss_hammersley_u32", "xy"); \
        NULL_CHECK(ss_hammersley_at(1u, 8u, 0u, NULL) == SS_ERR_NULL, "ss_hammersley_at", "out"); \
    } while (0)

#define API_NULL_BLUENOISE(NULL_CHECK)                                                         \
    do {                                                                                       \
        ss_dartstrat_params p_;                                                                \
        uint32_t L_ = 0;                                                                       \
        NULL_CHECK(ss_poisson_u32(1u, 0.2, 32u, NULL) == SS_ERR_NULL, "ss_poisson_u32", "xy"); \
        NULL_CHECK(ss_bridson_u32(1u, 0.2, 8u, 32u, NULL) == SS_ERR_NULL, "ss_bridson_u32", "xy"); \
        ss_dartstrat_defaults(NULL);                                                           \
        NULL_CHECK(1, "ss_dartstrat_defaults", "NULL: a no-op");                               \
        ss_dartstrat_defaults(&p_);                                                            \
        NULL_CHECK(ss_dartstrat_u32(1u, 8u, &p_, NULL, &L_) == SS_ERR_NULL, "ss_dartstrat_u32", "xy"); \
        NULL_CHECK(ss_dartstrat_u32(1u, 8u, NULL, w_, NULL) == 8, "ss_dartstrat_u32",          \
                   "p and lattice NULL: the defaults, no lattice written");                    \
        NULL_CHECK(ss_dartstrat_bound(NULL, 16u) == ss_dartstrat_bound(&p_, 16u), "ss_dartstrat_bound", \
                   "p NULL: the defaults");                                                    \
        NULL_CHECK(ss_dartstrat_jittered_u32(1u, 4u, 2u, NULL) == SS_ERR_NULL, "ss_dartstrat_jittered_u32", "xy"); \
        NULL_CHECK(ss_min_distance_u32(NULL, 8u, &q_) == SS_ERR_NULL, "ss_min_distance_u32", "xy"); \
        NULL_CHECK(ss_min_distance_u32(w_, 8u, NULL) == SS_ERR_NULL, "ss_min_distance_u32", "d2"); \
    } while (0)

#define API_NULL_ANALYSIS(NULL_CHECK)                                                          \
    do {                                                                                       \
        double f64a_[8], f64b_[8];                                                             \
        NULL_CHECK(ss_discrepancy(SS_DISC_CENTERED, NULL, 8u, &r_) == SS_ERR_NULL, "ss_discrepancy", "xy"); \
        NULL_CHECK(ss_discrepancy(SS_DISC_CENTERED, d_, 8u, NULL) == SS_ERR_NULL, "ss_discrepancy", "out"); \
        NULL_CHECK(ss_discrepancy_exact(SS_DISC_CENTERED, NULL, 8u, &r_) == SS_ERR_NULL, "ss_discrepancy_exact", "xy"); \
        NULL_CHECK(ss_discrepancy_exact(SS_DISC_CENTERED, d_, 8u, NULL) == SS_ERR_NULL, "ss_discrepancy_exact", "out"); \
        NULL_CHECK(ss_discrepancy_fast(SS_DISC_CENTERED, NULL, 8u, &r_) == SS_ERR_NULL, "ss_discrepancy_fast", "xy"); \
        NULL_CHECK(ss_discrepancy_fast(SS_DISC_CENTERED, d_, 8u, NULL) == SS_ERR_NULL, "ss_discrepancy_fast", "out"); \
        NULL_CHECK(ss_min_distance(NULL, 8u, 0, &r_) == SS_ERR_NULL, "ss_min_distance", "xy"); \
        NULL_CHECK(ss_min_distance(d_, 8u, 0, NULL) == SS_ERR_NULL, "ss_min_distance", "out"); \
        NULL_CHECK(ss_periodogram(NULL, 8u, 2, d_) == SS_ERR_NULL, "ss_periodogram", "xy");    \
        NULL_CHECK(ss_periodogram(d_, 8u, 2, NULL) == SS_ERR_NULL, "ss_periodogram", "p");     \
        NULL_CHECK(ss_periodogram_add(NULL, 8u, 2, d_) == SS_ERR_NULL, "ss_periodogram_add", "xy"); \
        NULL_CHECK(ss_periodogram_add(d_, 8u, 2, NULL) == SS_ERR_NULL, "ss_periodogram_add", "p"); \
        NULL_CHECK(ss_radial_power(NULL, 2, f64a_, f64b_) == SS_ERR_NULL, "ss_radial_power", "p"); \
        NULL_CHECK(ss_radial_power(d_, 2, NULL, f64b_) == SS_ERR_NULL, "ss_radial_power", "mean"); \
        NULL_CHECK(ss_radial_power(d_, 2, f64a_, NULL) == SS_OK, "ss_radial_power",            \
                   "anisotropy NULL: documented optional");                                    \
        NULL_CHECK(ss_spectral_stats(NULL, 2, 8u, &r_, &r2_) == SS_ERR_NULL, "ss_spectral_stats", "p"); \
        NULL_CHECK(ss_spectral_stats(d_, 2, 8u, NULL, &r2_) == SS_OK, "ss_spectral_stats",    \
                   "nu_eff NULL: documented optional");                                        \
        NULL_CHECK(ss_spectral_stats(d_, 2, 8u, &r_, NULL) == SS_OK, "ss_spectral_stats",      \
                   "oscillation NULL: documented optional");                                   \
        NULL_CHECK(ss_integrand_name(SS_INT_COUNT) == NULL, "ss_integrand_name", "NULL for a non-integrand"); \
        NULL_CHECK(ss_integrand_reference(SS_INT_DISC, NULL) == SS_ERR_NULL, "ss_integrand_reference", "ref"); \
        NULL_CHECK(ss_integrand_eval(SS_INT_DISC, 0.5, 0.5, NULL) == SS_ERR_NULL, "ss_integrand_eval", "value"); \
        NULL_CHECK(ss_integrate(SS_INT_DISC, NULL, 8u, &r_) == SS_ERR_NULL, "ss_integrate", "xy"); \
        NULL_CHECK(ss_integrate(SS_INT_DISC, d_, 8u, NULL) == SS_ERR_NULL, "ss_integrate", "estimate"); \
    } while (0)

#endif
