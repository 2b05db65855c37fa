/* tests/test_gl.c - stratsamp_gl.h on every headless context this machine has: OSMesa, EGL
   (desktop GL), EGL with a GLES context, and EGL's other routes (Mesa's surfaceless platform,
   a pbuffer surface, a context without config). On each: the GPU points against
   ss_generate_u32, bit for bit, on both paths, and the error paths; on the full ones also the
   GLSL renderer sampler against ss_sampler (test_sampler_glsl). A context that cannot be
   made is skipped with its reason ("skipped OSMesa: ..."), unless the environment variable
   SSGL_TEST_REQUIRE names it ("osmesa egl" in CI): then it fails. The Makefile leaves a
   platform out (TEST_GL_NO_OSMESA, TEST_GL_NO_EGL) where its headers or library are missing.
   SSGL_TEST_MAXN (environment) lowers the largest n, for valgrind runs, as STRESS_MAX_LOG2
   (tests/stress.sh) does to 2^STRESS_MAX_LOG2. */
#include <stdlib.h>
#include <string.h>

/* The header's test hook (SSGL_TEST_HOOK): the event named in hook_on fires; "break shader"
   once. */
static const char *hook_on;
static int test_hook(const char *event)
{
    if (!hook_on || strcmp(hook_on, event) != 0) return 0;
    if (strcmp(event, "break shader") == 0) hook_on = NULL;
    return 1;
}
#define SSGL_TEST_HOOK(ctx, event) ((void)(ctx), test_hook(event))

#define STRATSAMP_IMPLEMENTATION
#define STRATSAMP_GL_IMPLEMENTATION
#ifndef TEST_GL_NO_OSMESA
#define STRATSAMP_GL_OSMESA
#endif
#ifndef TEST_GL_NO_EGL
#define STRATSAMP_GL_EGL
#endif
#include "stratsamp_gl.h"
#include "check.h"

static uint32_t *gpu_buf, *cpu_buf;
static const char *cur = ""; /* the context under test, for the messages */
#define BIG ((1u << 21) + 12345u) /* more than 32768 work groups of 64: a 2D dispatch */

/* GPU (path) against CPU for kind / seed / n; one CHECK naming the first difference. */
static void compare(ssgl_context *gl, ss_kind kind, uint32_t seed, uint32_t n, int path)
{
    int rg, rc;
    size_t i, bad = (size_t)-1, m = 2u * (size_t)n;
    memset(gpu_buf, 0xa5, m * 4u);
    rg = ssgl_generate_u32(gl, kind, seed, n, gpu_buf, path);
    rc = ss_generate_u32(kind, seed, n, cpu_buf);
    CHECK(rg == (int)n && rc == (int)n,
          "%s: %s seed %u n %u path %d: returns gpu %d (%s: %s) cpu %d", cur, ss_kind_name(kind),
          seed, n, path, rg, ssgl_strerror(rg), ssgl_info_log(gl), rc);
    if (rg != (int)n || rc != (int)n) return;
    for (i = 0; i < m && bad == (size_t)-1; ++i)
        if (gpu_buf[i] != cpu_buf[i]) bad = i;
    CHECK(bad == (size_t)-1,
          "%s: %s seed %u n %u path %d: word %lu differs: gpu 0x%08x cpu 0x%08x", cur,
          ss_kind_name(kind), seed, n, path, (unsigned long)bad,
          bad == (size_t)-1 ? 0u : gpu_buf[bad], bad == (size_t)-1 ? 0u : cpu_buf[bad]);
}

/* An index range [first, first + count) against ss_sample_u32-free CPU access. */
static void compare_range(ssgl_context *gl, ss_kind kind, uint32_t seed, uint32_t first,
                          uint32_t count, int path)
{
    uint32_t i, bad = 0xffffffffu;
    int r = ssgl_run(gl, kind, seed, first, count, path);
    CHECK(r == (int)count, "range %s [%u, +%u) path %d: %d %s", ss_kind_name(kind), first,
          count, path, r, ssgl_info_log(gl));
    if (r != (int)count) return;
    r = ssgl_read_u32(gl, gpu_buf);
    CHECK(r == (int)count, "range read: %d", r);
    ss_generate_u32(kind, seed, first + count, cpu_buf);
    for (i = 0; i < 2u * count && bad == 0xffffffffu; ++i)
        if (gpu_buf[i] != cpu_buf[2u * first + i]) bad = i;
    CHECK(bad == 0xffffffffu, "%s: range %s [%u, +%u) path %d: word %u differs", cur,
          ss_kind_name(kind), first, count, path, bad);
}

/* Fake loaders for the error paths. */
static const unsigned char *SSGL__APIENTRY fake_version_21(unsigned int name)
{
    (void)name;
    return (const unsigned char *)"2.1 Mesa (fake)";
}
static const unsigned char *SSGL__APIENTRY fake_version_33(unsigned int name)
{
    (void)name;
    return (const unsigned char *)"3.3 (Core Profile) (fake)";
}
static const unsigned char *SSGL__APIENTRY fake_version_null(unsigned int name)
{
    (void)name;
    return NULL;
}
static void *as_ptr(const unsigned char *(SSGL__APIENTRY *f)(unsigned int))
{
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
/* glGetError that reports fake_code at its fake_at-th call (the GL errors a driver would give
   when it runs out of memory, say), else the real one's. */
static unsigned int(SSGL__APIENTRY *real_get_error)(void);
static int fake_calls, fake_at;
static unsigned int fake_code;
static unsigned int SSGL__APIENTRY fake_get_error(void)
{
    unsigned int e = real_get_error();
    if (++fake_calls == fake_at) return fake_code;
    return e;
}

static void *load_nothing(const char *name) { (void)name; return NULL; }
static void *load_old(const char *name)
{
    return strcmp(name, "glGetString") == 0 ? as_ptr(fake_version_21) : NULL;
}
static void *load_33_only_getstring(const char *name)
{
    return strcmp(name, "glGetString") == 0 ? as_ptr(fake_version_33) : NULL;
}
static void *load_null_version(const char *name)
{
    return strcmp(name, "glGetString") == 0 ? as_ptr(fake_version_null) : NULL;
}

/* The platform's own loader behind the caller's-loader API, and one that reports a GL without
   compute shaders (4.2, or GLES 3.0 on a GLES context) with the real functions otherwise:
   ssgl_init on the current context. */
static void *(*real_load)(const char *name);
static int fake_es;
static const unsigned char *SSGL__APIENTRY fake_version_old(unsigned int name)
{
    (void)name;
    return (const unsigned char *)(fake_es ? "OpenGL ES 3.0 (fake)" : "4.2 (Core Profile) (fake)");
}
static void *load_as_old(const char *name)
{
    return strcmp(name, "glGetString") == 0 ? as_ptr(fake_version_old) : real_load(name);
}
#ifndef TEST_GL_NO_OSMESA
static void *load_osmesa(const char *name)
{
    OSMESAproc f = OSMesaGetProcAddress(name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
#endif
#ifndef TEST_GL_NO_EGL
static void *load_egl(const char *name)
{
    __eglMustCastToProperFunctionPointerType f = eglGetProcAddress(name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}
#endif

typedef int (*init_fn)(ssgl_context *ctx);
typedef int (*one_call_fn)(ss_kind kind, uint32_t seed, uint32_t n, float *xy);

/* ssgl_generate_osmesa / _egl: the CPU's floats, and the argument errors before any context. */
static void test_one_call(const char *name, one_call_fn gen)
{
    static float fg[2 * 5000], fc[2 * 5000];
    int r = gen(SS_PMJ02, 12, 5000, fg);
    ss_generate(SS_PMJ02, 12, 5000, fc);
    CHECK(r == 5000 && memcmp(fg, fc, sizeof fg) == 0, "%s one call: pmj02 floats: %d", name, r);
    r = gen(SS_SOBOL, 12, 333, fg);
    ss_generate(SS_SOBOL, 12, 333, fc);
    CHECK(r == 333 && memcmp(fg, fc, 8u * 333u) == 0, "%s one call: sobol floats: %d", name, r);
    CHECK(gen(SS_HALTON, 1, 10, fg) == SSGL_ERR_KIND, "%s one call: halton", name);
    CHECK(gen((ss_kind)77, 1, 10, fg) == SS_ERR_KIND, "%s one call: not a kind", name);
    CHECK(gen(SS_PJ, 1, 0, fg) == SS_ERR_COUNT, "%s one call: n = 0", name);
    CHECK(gen(SS_PJ, 1, 10, NULL) == SS_ERR_NULL, "%s one call: xy NULL", name);
    CHECK(gen(SS_PJ, 1, 0x80000000u, fg) == SS_ERR_TOO_LARGE, "%s one call: n = 2^31", name);
}

static void test_errors(ssgl_context *gl, init_fn init)
{
    ssgl_context bad;
    ssgl_output out;
    uint32_t one[2];
    float f[2];
    int r, codes[] = {SSGL_ERR_NO_CONTEXT, SSGL_ERR_VERSION, SSGL_ERR_LOAD, SSGL_ERR_COMPILE,
                      SSGL_ERR_LINK, SSGL_ERR_GL_NOMEM, SSGL_ERR_KIND, SSGL_ERR_FRAMEBUFFER,
                      SSGL_ERR_GL, SSGL_ERR_NO_RESULT};
    size_t a, b;

    /* names: one per code, distinct, distinct from the core's */
    for (a = 0; a < sizeof codes / sizeof codes[0]; ++a) {
        CHECK(codes[a] < -100, "code %d is outside the core's range", codes[a]);
        CHECK(strcmp(ssgl_strerror(codes[a]), ss_strerror(codes[a])) != 0,
              "code %d has its own name", codes[a]);
        for (b = 0; b < a; ++b)
            CHECK(strcmp(ssgl_strerror(codes[a]), ssgl_strerror(codes[b])) != 0,
                  "codes %d and %d have different names", codes[a], codes[b]);
    }
    CHECK(strcmp(ssgl_strerror(SS_ERR_COUNT), ss_strerror(SS_ERR_COUNT)) == 0,
          "core codes keep the core's names");

    /* bad arguments */
    CHECK(ssgl_generate_u32(gl, SS_HALTON, 1, 4, one, 0) == SSGL_ERR_KIND,
          "halton has no GPU generator");
    CHECK(ssgl_generate_u32(gl, SS_POISSON, 1, 4, one, SSGL_FRAGMENT) == SSGL_ERR_KIND,
          "poisson has no GPU generator");
    CHECK(ssgl_generate_u32(gl, (ss_kind)99, 1, 4, one, 0) == SS_ERR_KIND, "not a kind");
    CHECK(ssgl_generate_u32(gl, (ss_kind)-1, 1, 4, one, 0) == SS_ERR_KIND, "not a kind (-1)");
    CHECK(ssgl_generate_u32(gl, SS_PJ, 1, 0, one, 0) == SS_ERR_COUNT, "n = 0");
    CHECK(ssgl_generate_u32(gl, SS_PJ, 1, 4, NULL, 0) == SS_ERR_NULL, "xy NULL");
    CHECK(ssgl_generate_u32(gl, SS_PJ, 1, 0x80000000u, one, 0) == SS_ERR_TOO_LARGE,
          "n = 2^31 is too large");
    CHECK(ssgl_run(gl, SS_PJ, 1, 0x7fffffffu, 2, SSGL_COMPUTE) == SS_ERR_TOO_LARGE,
          "first + count beyond 2^31 - 1");
    r = ssgl_run(gl, SS_PJ, 1, 0, gl->width * (uint32_t)gl->max_texture + 1u, SSGL_FRAGMENT);
    CHECK(r == SS_ERR_TOO_LARGE, "fragment path: one point more than W x max rows: %d", r);
    CHECK(ssgl_run(gl, SS_PJ, 1, 0, 4, SSGL_FRAGMENT | SSGL_COMPUTE) == SS_ERR_ARG,
          "both paths at once");
    /* a GL without compute shaders (GL 4.2 / GLES 3.0 as ssgl_init reads glGetString) */
    {
        ssgl_context old;
        fake_es = gl->es;
        r = ssgl_init(&old, load_as_old);
        CHECK(r == SS_OK && old.major == (fake_es ? 3 : 4) && old.minor == (fake_es ? 0 : 2) &&
                  !old.has_compute && old.has_fragment,
              "%s: a GL without compute: %d, %d.%d compute %d", cur, r, old.major, old.minor,
              old.has_compute);
        if (r == SS_OK) {
            r = ssgl_run(&old, SS_PJ, 1, 0, 4, SSGL_COMPUTE);
            CHECK(r == SSGL_ERR_VERSION &&
                      strstr(ssgl_info_log(&old), fake_es ? "3.0 ES" : "4.2") != NULL,
                  "%s: compute without compute shaders: %d '%s'", cur, r, ssgl_info_log(&old));
            CHECK(!ssgl_supports(&old, SS_SOBOL, SSGL_COMPUTE) &&
                      ssgl_supports(&old, SS_SOBOL, SSGL_FRAGMENT),
                  "without compute shaders: the fragment path only");
            r = ssgl_generate_u32(&old, SS_PMJ02, 4, 3000, gpu_buf, SSGL_AUTO);
            ss_generate_u32(SS_PMJ02, 4, 3000, cpu_buf);
            CHECK(r == 3000 && memcmp(gpu_buf, cpu_buf, 8u * 3000u) == 0,
                  "%s: without compute, SSGL_AUTO: the fragment path's points are the CPU's: %d",
                  cur, r);
        }
        ssgl_release(&old);
    }
    /* a context without compute shaders (has_compute cleared) */
    gl->has_compute = 0;
    CHECK(ssgl_run(gl, SS_PJ, 1, 0, 4, SSGL_COMPUTE) == SSGL_ERR_VERSION,
          "compute path on a context without compute");
    CHECK(!ssgl_supports(gl, SS_PJ, SSGL_COMPUTE) && ssgl_supports(gl, SS_PJ, SSGL_FRAGMENT),
          "supports follows has_compute");
    r = ssgl_generate_u32(gl, SS_PJ, 1, 16, gpu_buf, SSGL_AUTO);
    ss_generate_u32(SS_PJ, 1, 16, cpu_buf);
    CHECK(r == 16 && memcmp(gpu_buf, cpu_buf, 128) == 0, "auto takes the fragment path then");
    gl->has_compute = 1;
    CHECK(ssgl_read_u32(gl, gpu_buf) == 16, "read again the last result");
    CHECK(ssgl_run(gl, SS_PJ, 1, 0, 0, SSGL_COMPUTE) == SS_ERR_COUNT, "count 0");
    CHECK(ssgl_read_u32(gl, one) == SSGL_ERR_NO_RESULT, "read after a failed run");
    CHECK(ssgl_take(gl, &out) == SSGL_ERR_NO_RESULT, "take after a failed run");

    /* the CPU fallback, only when asked */
    r = ssgl_generate_u32(gl, SS_HALTON, 5, 300, gpu_buf, SSGL_CPU_FALLBACK);
    ss_generate_u32(SS_HALTON, 5, 300, cpu_buf);
    CHECK(r == 300 && gl->used_cpu == 1 && memcmp(gpu_buf, cpu_buf, 2400) == 0,
          "halton with SSGL_CPU_FALLBACK is the CPU's: %d used_cpu %d", r, gl->used_cpu);
    r = ssgl_generate_u32(gl, SS_PJ, 5, 300, gpu_buf, SSGL_CPU_FALLBACK);
    CHECK(r == 300 && gl->used_cpu == 0, "pj with SSGL_CPU_FALLBACK stays on the GPU");
    CHECK(ssgl_generate_u32(NULL, SS_PJ, 5, 4, one, 0) == SSGL_ERR_NO_CONTEXT,
          "no context, no fallback");
    CHECK(ssgl_generate(NULL, SS_PJ, 5, 1, f, SSGL_CPU_FALLBACK) == 1, "no context, fallback");
    ss_generate(SS_PJ, 5, 1, (float *)cpu_buf);
    CHECK(memcmp(f, cpu_buf, 8) == 0, "fallback floats are the CPU's");

    /* GL errors during a run: GL_OUT_OF_MEMORY and another one (a fake glGetError; the first
       call of a run drains what the caller left) */
    real_get_error = gl->gl.GetError;
    gl->gl.GetError = fake_get_error;
    fake_calls = 0, fake_at = 2, fake_code = 0x0505u;
    r = ssgl_generate_u32(gl, SS_PJ, 2, 64, gpu_buf, SSGL_COMPUTE);
    CHECK(r == SSGL_ERR_GL_NOMEM && strstr(ssgl_info_log(gl), "OUT_OF_MEMORY") != NULL,
          "GL_OUT_OF_MEMORY: %d '%s'", r, ssgl_info_log(gl));
    CHECK(ssgl_read_u32(gl, gpu_buf) == SSGL_ERR_NO_RESULT, "no result after GL_OUT_OF_MEMORY");
    fake_calls = 0, fake_at = 2, fake_code = 0x0502u;
    r = ssgl_generate_u32(gl, SS_PJ, 2, 64, gpu_buf, SSGL_FRAGMENT);
    CHECK(r == SSGL_ERR_GL && strstr(ssgl_info_log(gl), "0x0502") != NULL,
          "another GL error: %d '%s'", r, ssgl_info_log(gl));
    fake_calls = 0, fake_at = 2, fake_code = 0x0505u;
    r = ssgl_generate_u32(gl, SS_PJ, 2, 64, gpu_buf, SSGL_COMPUTE | SSGL_CPU_FALLBACK);
    ss_generate_u32(SS_PJ, 2, 64, cpu_buf);
    CHECK(r == 64 && gl->used_cpu == 1 && memcmp(gpu_buf, cpu_buf, 512) == 0,
          "GL_OUT_OF_MEMORY with SSGL_CPU_FALLBACK: the CPU's points (%d)", r);
    gl->gl.GetError = real_get_error;
    compare(gl, SS_PJ, 2, 64, SSGL_COMPUTE);

    /* contexts that cannot work */
    CHECK(ssgl_init(&bad, load_nothing) == SSGL_ERR_NO_CONTEXT, "loader without glGetString");
    ssgl_release(&bad);
    CHECK(ssgl_init(&bad, load_null_version) == SSGL_ERR_NO_CONTEXT, "GL_VERSION NULL");
    ssgl_release(&bad);
    r = ssgl_init(&bad, load_old);
    CHECK(r == SSGL_ERR_VERSION && strstr(ssgl_info_log(&bad), "2.1") != NULL,
          "GL 2.1 is too old: %d '%s'", r, ssgl_info_log(&bad));
    ssgl_release(&bad);
    CHECK(ssgl_init(&bad, load_33_only_getstring) == SSGL_ERR_LOAD, "missing GL functions");
    ssgl_release(&bad);
    CHECK(ssgl_init(&bad, NULL) == SS_ERR_NULL, "NULL loader");
    CHECK(ssgl_init(NULL, load_old) == SS_ERR_NULL, "NULL context");
    memset(&bad, 0, sizeof bad);
    CHECK(ssgl_run(&bad, SS_PJ, 1, 0, 4, 0) == SSGL_ERR_NO_CONTEXT, "uninitialised context");

    /* a shader that does not compile (test hook): the code, the driver's log, and the next
       call compiles the real source; a second context beside the first */
    {
        ssgl_context fresh;
        r = init(&fresh);
        CHECK(r == SS_OK && fresh.platform == gl->platform, "second context: %d", r);
        if (r == SS_OK) {
            hook_on = "break shader";
            r = ssgl_generate_u32(&fresh, SS_SOBOL, 1, 16, gpu_buf, SSGL_COMPUTE);
            CHECK(r == SSGL_ERR_COMPILE && strstr(ssgl_info_log(&fresh), "error") != NULL &&
                      hook_on == NULL,
                  "broken shader: %d, log '%s'", r, ssgl_info_log(&fresh));
            hook_on = "break shader";
            r = ssgl_generate_u32(&fresh, SS_PJ, 1, 16, gpu_buf, SSGL_FRAGMENT);
            CHECK(r == SSGL_ERR_COMPILE && strstr(ssgl_info_log(&fresh), "error") != NULL,
                  "broken fragment shader: %d, log '%s'", r, ssgl_info_log(&fresh));
            r = ssgl_generate_u32(&fresh, SS_SOBOL, 1, 16, gpu_buf, SSGL_COMPUTE);
            ss_generate_u32(SS_SOBOL, 1, 16, cpu_buf);
            CHECK(r == 16 && memcmp(gpu_buf, cpu_buf, 128) == 0, "then it works: %d", r);
            CHECK(ssgl_generate_u32(&fresh, SS_PJ, 1, 16, gpu_buf, SSGL_FRAGMENT) == 16,
                  "then the fragment path works");
            ssgl_release(&fresh);
        }
        /* the GLES shader versions (300 es, 310 es) and the RGBA_INTEGER readback of the ES
           path, on a desktop context that accepts ES shaders (ARB_ES3_1_compatibility) */
        r = gl->es ? -1 : init(&fresh);
        if (r == SS_OK) {
            uint32_t n = 5000;
            fresh.es = 1;
            fresh.minor = 1, fresh.major = 3;
            r = ssgl_generate_u32(&fresh, SS_PJ, 9, n, gpu_buf, SSGL_FRAGMENT);
            ss_generate_u32(SS_PJ, 9, n, cpu_buf);
            CHECK(r == (int)n && memcmp(gpu_buf, cpu_buf, 8u * n) == 0,
                  "GLES shaders, fragment + RGBA readback: %d %s", r, ssgl_info_log(&fresh));
            r = ssgl_generate_u32(&fresh, SS_PMJ02, 9, n, gpu_buf, SSGL_COMPUTE);
            ss_generate_u32(SS_PMJ02, 9, n, cpu_buf);
            CHECK(r == (int)n && memcmp(gpu_buf, cpu_buf, 8u * n) == 0,
                  "GLES compute shader: %d %s", r, ssgl_info_log(&fresh));
            ssgl_release(&fresh);
        }
    }
}

static void test_outputs(ssgl_context *gl)
{
    ssgl_output out;
    float fg[2000], fc[2000];
    int r;
    /* floats are the CPU's floats */
    r = ssgl_generate(gl, SS_PJ, 77, 1000, fg, SSGL_FRAGMENT);
    ss_generate(SS_PJ, 77, 1000, fc);
    CHECK(r == 1000 && memcmp(fg, fc, sizeof fg) == 0, "pj floats, fragment: %d", r);
    r = ssgl_generate(gl, SS_SOBOL, 77, 1000, fg, SSGL_COMPUTE);
    ss_generate(SS_SOBOL, 77, 1000, fc);
    CHECK(r == 1000 && memcmp(fg, fc, sizeof fg) == 0, "sobol floats, compute: %d", r);
    /* results left on the GPU */
    r = ssgl_run(gl, SS_PJ, 3, 0, 5000, SSGL_FRAGMENT);
    CHECK(r == 5000 && ssgl_take(gl, &out) == SS_OK && out.texture != 0 && out.buffer == 0 &&
              out.width == gl->width && out.height * out.width >= 5000u && out.count == 5000u,
          "fragment result as a texture: %d tex %u %ux%u", r, out.texture, out.width,
          out.height);
    CHECK(ssgl_read_u32(gl, gpu_buf) == SSGL_ERR_NO_RESULT, "taken: nothing left to read");
    ssgl_output_delete(gl, &out);
    CHECK(out.texture == 0, "output deleted");
    r = ssgl_run(gl, SS_SOBOL, 3, 10, 5000, SSGL_COMPUTE);
    CHECK(r == 5000 && ssgl_take(gl, &out) == SS_OK && out.buffer != 0 && out.texture == 0 &&
              out.first == 10u && out.count == 5000u,
          "compute result as a buffer: %d buf %u", r, out.buffer);
    ssgl_output_delete(gl, &out);
    /* the context works on after a take */
    compare(gl, SS_PJ, 3, 4097, SSGL_FRAGMENT);
    compare(gl, SS_SOBOL, 3, 4097, SSGL_COMPUTE);
}

/* ---- the GLSL renderer sampler (ssgl_sampler_glsl) ---------------------------------------- */

#define SMP_SLOTS 41u /* slots 0 .. 40 of every (pixel, index) */
static const char *smp_cur = ""; /* the context under test, for the messages */
static uint32_t *smp_q; /* queries: pixel x, y, index, slot */
static uint32_t smp_tuples, smp_configs;

/* The (pixel, index) pairs of one configuration: pixels near the origin, at the blue-noise
   wrap (8192 = 2^13 for spp 64), large and at the top of the range; indices in the first
   pattern, at its end, past it (the next rounds of a set, the sequences' later blocks), and
   near 2^32. few: a short list, for the large spp. */
static uint32_t smp_pairs(uint32_t spp, int few, uint32_t *pairs)
{
    static const uint32_t px[][2] = {{0, 0},       {1, 0},    {0, 1},         {5, 3},
                                     {8191, 8191}, {8192, 3}, {123457, 6543}, {~0u, ~1u}};
    uint32_t idx[16], n = 0, a, b, np = few ? 3u : 8u;
    idx[n++] = 0;
    idx[n++] = 1u % spp;
    idx[n++] = spp - 1u;
    idx[n++] = spp / 2u;
    idx[n++] = spp;
    idx[n++] = spp + 1u;
    idx[n++] = 2u * spp + 3u;
    idx[n++] = 7u * spp - 1u;
    idx[n++] = 0x7fffffffu;
    idx[n++] = 0x80000000u;
    idx[n++] = 0xfffffffeu;
    idx[n++] = 0xffffffffu;
    if (few) n = 8;
    for (a = 0, b = 0; a < np; ++a) {
        uint32_t c;
        for (c = 0; c < n; ++c) {
            pairs[3u * b] = px[a][0];
            pairs[3u * b + 1u] = px[a][1];
            pairs[3u * b + 2u] = idx[c];
            ++b;
        }
    }
    return b;
}

/* Slot d of sample i of pattern seed ps, as the sampler defines it: ss_sample_u32, except
   PMJ02's digital form (the index order of ss_pad_index through PMJ02's matrices, each axis
   Owen-scrambled as Sobol's). */
static void smp_definition(ss_kind kind, uint32_t ps, uint32_t spp, uint32_t i, uint32_t d,
                           uint32_t out[2])
{
    if (kind == SS_PMJ02) {
        uint32_t c = ss_pad_seed(ps, d), j = ss_pad_index(kind, ps, spp, i, d);
        out[0] = ss__reverse(ss__owen_rev(ss__pmj02_digital(j, 0u), ss__owen_seed(ss_key(c, 0u))));
        out[1] = ss__reverse(ss__owen_rev(ss__pmj02_digital(j, 1u), ss__owen_seed(ss_key(c, 1u))));
        return;
    }
    ss_sample_u32(kind, ps, spp, i, d, out);
}

/* The GLSL sampler against the CPU sampler for one configuration: every (pixel, index) pair,
   slots 0 .. 40 (the CPU: ss_start_pixel_sample, then 41 gets), and a few slots far away
   against the definition (smp_definition of ss_sampler_pixel_seed; without blue noise).
   Returns the number of words that differ (all of them when the sampler or the GPU fails). */
static uint32_t smp_compare(ssgl_context *gl, ss_kind kind, uint32_t spp, uint32_t seed,
                            unsigned flags, int few, int quiet)
{
    static const uint32_t far[] = {1000u, 0xfffffff7u, 0xffffffffu};
    uint32_t pairs[3u * 96u], np = smp_pairs(spp, few, pairs), n = 0, a, t, bad = 0, first = ~0u;
    ss_sampler s;
    int r = ss_sampler_init(&s, kind, spp, seed, flags);
    CHECK(r == SS_OK, "ss_sampler_init %s spp %u flags %u: %d", ss_kind_name(kind), spp, flags,
          r);
    if (r != SS_OK) return ~0u;
    for (a = 0; a < np; ++a) {
        ss_start_pixel_sample(&s, pairs[3u * a], pairs[3u * a + 1u], pairs[3u * a + 2u]);
        for (t = 0; t < SMP_SLOTS; ++t, ++n) {
            memcpy(smp_q + 4u * n, pairs + 3u * a, 12);
            smp_q[4u * n + 3u] = t;
            ss_get2u(&s, cpu_buf + 2u * n);
        }
        if (flags) continue;
        for (t = 0; t < sizeof far / sizeof far[0]; ++t, ++n) {
            uint32_t px = pairs[3u * a], py = pairs[3u * a + 1u], i = pairs[3u * a + 2u], rr = 0;
            if (!ss_kind_progressive(kind)) rr = i / spp, i -= rr * spp;
            memcpy(smp_q + 4u * n, pairs + 3u * a, 12);
            smp_q[4u * n + 3u] = far[t];
            smp_definition(kind, ss_sampler_pixel_seed(&s, px, py, rr), spp, i, far[t],
                           cpu_buf + 2u * n);
        }
    }
    ss_sampler_release(&s);
    memset(gpu_buf, 0xa5, 8u * (size_t)n);
    r = ssgl_sampler_eval(gl, kind, spp, seed, flags, smp_q, n, gpu_buf);
    CHECK(r == (int)n, "%s: ssgl_sampler_eval %s spp %u flags %u: %d %s %s", smp_cur,
          ss_kind_name(kind), spp, flags, r, ssgl_strerror(r), ssgl_info_log(gl));
    if (r != (int)n) return 2u * n;
    for (a = 0; a < 2u * n; ++a)
        if (gpu_buf[a] != cpu_buf[a]) {
            if (first == ~0u) first = a;
            ++bad;
        }
    if (!quiet)
        CHECK(bad == 0,
              "%s: GLSL sampler %s spp %u seed %u flags %u: %u of %u words differ, first: pixel "
              "(%u, %u) index %u slot %u: gpu %08x cpu %08x",
              smp_cur, ss_kind_name(kind), spp, seed, flags, bad, 2u * n,
              bad ? smp_q[4u * (first / 2u)] : 0u, bad ? smp_q[4u * (first / 2u) + 1u] : 0u,
              bad ? smp_q[4u * (first / 2u) + 2u] : 0u, bad ? smp_q[4u * (first / 2u) + 3u] : 0u,
              bad ? gpu_buf[first] : 0u, bad ? cpu_buf[first] : 0u);
    smp_tuples += n;
    ++smp_configs;
    return bad;
}

/* BIG queries in one evaluation: pixel (t & 1023, t >> 10), index t & 15, slot t % 5. */
static void smp_big(ssgl_context *gl)
{
    uint32_t *q = (uint32_t *)malloc(16u * (size_t)BIG), t, bad = 0;
    ss_sampler s;
    int r;
    if (!q) {
        CHECK(0, "out of memory");
        return;
    }
    ss_sampler_init(&s, SS_RANDOM, 16, 21u, 0);
    for (t = 0; t < BIG; ++t) {
        q[4u * t] = t & 1023u;
        q[4u * t + 1u] = t >> 10;
        q[4u * t + 2u] = t & 15u;
        q[4u * t + 3u] = t % 5u;
        ss_sample_u32(SS_RANDOM, ss_sampler_pixel_seed(&s, t & 1023u, t >> 10, 0), 16, t & 15u,
                      t % 5u, cpu_buf + 2u * t);
    }
    ss_sampler_release(&s);
    r = ssgl_sampler_eval(gl, SS_RANDOM, 16, 21u, 0, q, BIG, gpu_buf);
    for (t = 0; t < 2u * BIG && r == (int)BIG; ++t) bad += gpu_buf[t] != cpu_buf[t];
    CHECK(r == (int)BIG && bad == 0, "%s: %u queries at once (a 2D dispatch): %d, %u words differ",
          smp_cur, BIG, r, bad);
    smp_tuples += BIG;
    ++smp_configs;
    free(q);
}

/* The kinds the GLSL sampler has: every kind with random access (the header promises it, and
   smp_suite checks that ssgl_sampler_supported agrees), from the library's list; and the spp
   every one is checked at. */
static uint32_t smp_kinds(ss_kind out[SS_KIND_COUNT])
{
    uint32_t k, n = 0;
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k)
        if (ss_kind_random_access((ss_kind)k)) out[n++] = (ss_kind)k;
    return n;
}

/* 1 when the CPU sampler takes the blue-noise flag for kind at spp (it decides which kinds
   have the flag; the GLSL must follow) */
static int smp_bn(ss_kind kind, uint32_t spp)
{
    ss_sampler s;
    int r = ss_sampler_init(&s, kind, spp, 1u, SS_SAMPLER_BLUE_NOISE);
    if (r >= 0) ss_sampler_release(&s);
    return r >= 0;
}
/* 32 and 2048: 2^m with m odd (jittered's grid 2^ceil(m / 2) x 2^floor(m / 2) with no search,
   CMJ's mm and n2 not powers of two) */
static const uint32_t smp_spps[] = {1, 3, 16, 32, 64, 100, 256};

/* floatBitsToUint of ss_sample2f and ss_sample1f for the queries, through a program of the
   caller's kind (the host checks are bypassed: arguments the CPU refuses too) */
/* The query programs' shared text: the buffers (q: the queries, o: four words each), and
   main's opening, which takes query t = q[j] of the u_count */
#define SMP_CS_BUFFERS \
    "layout(local_size_x = 64) in;\n" \
    "layout(std430, binding = 0) readonly buffer q_ { uvec4 q[]; };\n" \
    "layout(std430, binding = 1) writeonly buffer o_ { uvec4 o[]; };\n"
#define SMP_CS_MAIN \
    "void main()\n" \
    "{\n" \
    "    uint j = gl_GlobalInvocationID.x;\n" \
    "    if (j >= u_count) return;\n" \
    "    uvec4 t = q[j];\n"

static const char smp_float_cs[] =
    SMP_CS_BUFFERS
    "uniform uint u_kind;\n"
    "uniform uint u_spp;\n"
    "uniform uint u_seed;\n"
    "uniform uint u_flags;\n"
    "uniform uint u_count;\n"
    SMP_CS_MAIN
    "    vec2 f = ss_sample2f(u_kind, u_spp, u_seed, u_flags, t.xy, t.z, t.w);\n"
    "    float g = ss_sample1f(u_kind, u_spp, u_seed, u_flags, t.xy, t.z, t.w);\n"
    "    uvec2 u = ss_sample2u(u_kind, u_spp, u_seed, u_flags, t.xy, t.z, t.w);\n"
    "    o[j] = uvec4(floatBitsToUint(f), floatBitsToUint(g), u.x ^ u.y);\n"
    "}\n";

/* A compute program's run over n queries (4 words each, smp_q) into out (ow words each):
   buffers 0 and 1, u_count n; the program in use and its other uniforms set by the caller. */
static int cs_run(ssgl_context *gl, unsigned int prog, uint32_t n, uint32_t ow, uint32_t *out)
{
    unsigned int b[2];
    void *p;
    gl->gl.GenBuffers(2, b);
    gl->gl.BindBuffer(0x90D2u, b[0]);
    gl->gl.BufferData(0x90D2u, (ptrdiff_t)(16u * n), smp_q, 0x88EAu);
    gl->gl.BindBuffer(0x90D2u, b[1]);
    gl->gl.BufferData(0x90D2u, (ptrdiff_t)(4u * ow * n), NULL, 0x88EAu);
    gl->gl.BindBufferRange(0x90D2u, 0, b[0], 0, (ptrdiff_t)(16u * n));
    gl->gl.BindBufferRange(0x90D2u, 1, b[1], 0, (ptrdiff_t)(4u * ow * n));
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_count"), n);
    gl->gl.DispatchCompute((n + 63u) / 64u, 1, 1);
    gl->gl.MemoryBarrier(0x200u);
    p = gl->gl.MapBufferRange(0x90D2u, 0, (ptrdiff_t)(4u * ow * n), 1u);
    if (p) memcpy(out, p, 4u * ow * (size_t)n);
    gl->gl.UnmapBuffer(0x90D2u);
    gl->gl.BindBuffer(0x90D2u, 0);
    gl->gl.DeleteBuffers(2, b);
    return p && gl->gl.GetError() == 0 ? SS_OK : -1;
}

/* Runs smp_float_cs over n queries (n a multiple of 64) into out (4 words each); the code. */
static int smp_float_run(ssgl_context *gl, unsigned int prog, uint32_t kind, uint32_t spp,
                         uint32_t seed, uint32_t flags, uint32_t n, uint32_t *out)
{
    int r;
    gl->gl.UseProgram(prog);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_kind"), kind);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_spp"), spp);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_seed"), seed);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_flags"), flags);
    r = cs_run(gl, prog, n, 4u, out);
    gl->gl.UseProgram(0);
    return r;
}

/* ss_sample2f / ss_sample1f are ss_get2f / ss_get1f's floats, and arguments the CPU sampler
   refuses give 0 on both sides. */
static void smp_floats(ssgl_context *gl)
{
    unsigned int prog = 0;
    uint32_t *out = gpu_buf, a, k;
    int r = ssgl_sampler_program(gl, smp_float_cs, &prog);
    CHECK(r == SS_OK, "%s: the float program: %d %s", smp_cur, r, ssgl_info_log(gl));
    if (r != SS_OK) return;
    ss_kind kinds[2u * SS_KIND_COUNT];
    uint32_t nk = smp_kinds(kinds), nall = nk, nbn = 0;
    for (k = 0; k < nk; ++k) /* then the blue-noise kinds with the flag */
        if (smp_bn(kinds[k], 64u)) kinds[nall++] = kinds[k];
    nbn = nall - nk;
    CHECK(nk >= 9u && nbn >= 2u, "%s: %u kinds, %u with blue noise", smp_cur, nk, nbn);
    for (k = 0; k < nall; ++k) {
        ss_kind kind = kinds[k];
        unsigned flags = k < nk ? 0u : SS_SAMPLER_BLUE_NOISE;
        uint32_t spp = flags ? 64u : 100u, bad = 0, n = 0, pairs[3u * 96u];
        uint32_t np = smp_pairs(spp, 0, pairs);
        ss_sampler s;
        float fc[2], gc;
        ss_sampler_init(&s, kind, spp, 5u, flags);
        for (a = 0; a < np && n + SMP_SLOTS <= 4096u; ++a) {
            uint32_t t;
            ss_start_pixel_sample(&s, pairs[3u * a], pairs[3u * a + 1u], pairs[3u * a + 2u]);
            for (t = 0; t < SMP_SLOTS; ++t, ++n) {
                memcpy(smp_q + 4u * n, pairs + 3u * a, 12);
                smp_q[4u * n + 3u] = t;
            }
        }
        n &= ~63u;
        r = smp_float_run(gl, prog, (uint32_t)kind, spp, 5u, flags, n, out);
        CHECK(r == SS_OK, "%s: float dispatch", smp_cur);
        for (a = 0; a < n && r == SS_OK; ++a) {
            uint32_t w[3];
            if (a == 0 || smp_q[4u * a + 3u] == 0u)
                ss_start_pixel_sample(&s, smp_q[4u * a], smp_q[4u * a + 1u], smp_q[4u * a + 2u]);
            ss_get2f(&s, fc);
            memcpy(w, fc, 8);
            /* the same slot again for ss_get1f */
            ss_start_pixel_sample(&s, smp_q[4u * a], smp_q[4u * a + 1u], smp_q[4u * a + 2u]);
            {
                uint32_t t, u[2];
                for (t = 0; t < smp_q[4u * a + 3u]; ++t) ss_get2u(&s, u);
            }
            gc = ss_get1f(&s);
            memcpy(w + 2, &gc, 4);
            if (memcmp(w, out + 4u * a, 12) != 0) ++bad;
            if (fc[0] >= 1.0f || fc[1] >= 1.0f) ++bad;
        }
        CHECK(r == SS_OK && bad == 0, "%s: ss_sample2f / ss_sample1f of %s%s: %u of %u differ",
              smp_cur, ss_kind_name(kind), flags ? " (blue noise)" : "", bad, n);
        ss_sampler_release(&s);
    }
    /* what ss_sampler_init refuses gives 0, as the failed CPU sampler's gets do, and so do
       the kinds without random access (the CPU has them: ssgl_sampler_supported refuses) */
    {
        static const uint32_t bad_args[][3] = {
            {SS_KIND_COUNT, 16, 0}, {0xffffffffu, 16, 0},  {SS_SOBOL, 0, 0},
            {SS_PJ, 0x1000001u, 0}, {SS_SOBOL, 16, 2},      {SS_SOBOL, 12, 3},
            {SS_HALTON, 16, 1},     {SS_PMJ02, 16, 3},      {SS_MULTIJITTERED, 16, 0},
            {SS_PMJ, 16, 0},        {SS_POISSON, 16, 0},    {SS_BRIDSON, 16, 0},
            {SS_DARTSTRAT, 16, 0}};
        for (a = 0; a < 64u; ++a) {
            smp_q[4u * a] = a;
            smp_q[4u * a + 1u] = 3u * a;
            smp_q[4u * a + 2u] = a * 7u;
            smp_q[4u * a + 3u] = a % 5u;
        }
        for (k = 0; k < sizeof bad_args / sizeof bad_args[0]; ++k) {
            ss_sampler s;
            uint32_t u[2] = {1, 1}, nz = 0;
            int e = ss_sampler_init(&s, (ss_kind)bad_args[k][0], bad_args[k][1], 1,
                                    bad_args[k][2]);
            ss_start_pixel_sample(&s, 1, 2, 3);
            ss_get2u(&s, u);
            ss_sampler_release(&s);
            r = smp_float_run(gl, prog, bad_args[k][0], bad_args[k][1], 1u, bad_args[k][2], 64u,
                              out);
            for (a = 0; a < 64u * 4u; ++a) nz += out[a] != 0u;
            if (e == SS_OK && !ss_kind_random_access((ss_kind)bad_args[k][0]) &&
                ssgl_sampler_supported((ss_kind)bad_args[k][0], 16, 0) == SSGL_ERR_KIND)
                e = -1, u[0] = u[1] = 0; /* a batch-only kind */
            CHECK(e < 0 && u[0] == 0u && u[1] == 0u && r == SS_OK && nz == 0,
                  "%s: kind %u spp %u flags %u: CPU init %d gives (%u, %u), the GLSL %u nonzero "
                  "words",
                  smp_cur, bad_args[k][0], bad_args[k][1], bad_args[k][2], e, u[0], u[1], nz);
        }
    }
    gl->gl.DeleteProgram(prog);
}

/* the kinds' names in the per-kind entry points (SS_KIND_LIST's fn column) */
#define KIND_FN(kind, id, name, family, fn, access, order, out, limit) #fn,
static const char *const kind_fn[] = {SS_KIND_LIST(KIND_FN)};

/* ---- issue 28: one invocation takes a pixel's whole frame ---------------------------------- */

/* A pixel's frame in one invocation, the usual way: a loop over the samples (two iterations a
   sample, 8 slots written out in each), every slot's ss_sample2u and ss_sample1u folded into
   one hash a pixel, LOOP_PIXELS pixels; with the kind a uniform (fn NULL) or fixed (fn). With
   cspp != 0, spp is that constant in the shader (const uint SPP), the work group
   LOOP_PIXELS_CONST pixels, and the loop takes one iteration a sample, its `slots` slots
   written out, their 2D gets only when one == 0: the same hash. */
#define LOOP_PIXELS 64u
#define LOOP_GETS 40u /* the gets a sample, counting each iteration of the loop as one: 2 x 16 + 8 */
#define LOOP_PIXELS_CONST 8u /* with spp a constant: a work group of 8 pixels (llvmpipe's lanes) */
static unsigned int loop_program(ssgl_context *gl, const char *fn, uint32_t cspp,
                                 uint32_t slots, int one)
{
    static char src[8192];
    char p2[96], p1[96];
    const char *spp = cspp ? "SPP" : "u_spp", *d = cspp ? "" : "d + ";
    unsigned int prog = 0;
    size_t o = 0;
    uint32_t k;
    int r;
    if (fn) {
        snprintf(p2, sizeof p2, "ss_sample2u_%s(%s, u_seed, u_flags, pix, i, ", fn, spp);
        snprintf(p1, sizeof p1, "ss_sample1u_%s(%s, u_seed, u_flags, pix, i, ", fn, spp);
    } else {
        snprintf(p2, sizeof p2, "ss_sample2u(u_kind, %s, u_seed, u_flags, pix, i, ", spp);
        snprintf(p1, sizeof p1, "ss_sample1u(u_kind, %s, u_seed, u_flags, pix, i, ", spp);
    }
    o += (size_t)snprintf(src + o, sizeof src - o,
                          "layout(local_size_x = %u) in;\n"
                          "layout(std430, binding = 1) writeonly buffer o_ { uint o[]; };\n"
                          "uniform uint u_kind;\n"
                          "uniform uint u_spp;\n"
                          "uniform uint u_seed;\n"
                          "uniform uint u_flags;\n"
                          "uniform uint u_samples;\n"
                          "const uint SPP = %uu;\n"
                          "void main()\n"
                          "{\n"
                          "    uint g = gl_GlobalInvocationID.x, h = 2166136261u;\n"
                          "    uvec2 pix = uvec2(g %% 8u + 3u, g / 8u + 5u), u;\n",
                          cspp ? LOOP_PIXELS_CONST : LOOP_PIXELS, (unsigned)cspp);
    if (cspp)
        o += (size_t)snprintf(src + o, sizeof src - o,
                              "    for (uint i = 0u; i < u_samples; ++i) {\n");
    else
        o += (size_t)snprintf(src + o, sizeof src - o,
                              "    for (uint t = 0u; t < 2u * u_samples; ++t) {\n"
                              "        uint i = t >> 1, d = (t & 1u) * 8u;\n");
    for (k = 0; k < (cspp ? slots : 8u); ++k) {
        o += (size_t)snprintf(src + o, sizeof src - o,
                              "        u = %s%s%uu);\n"
                              "        h = (((h ^ u.x) * 16777619u) ^ u.y) * 16777619u;\n",
                              p2, d, k);
        if (one)
            o += (size_t)snprintf(src + o, sizeof src - o,
                                  "        h = (h ^ %s%s%uu)) * 16777619u;\n", p1, d, k);
    }
    snprintf(src + o, sizeof src - o, "    }\n    o[g] = h;\n}\n");
    r = ssgl_sampler_program(gl, src, &prog);
    CHECK(r == SS_OK, "%s: the frame program (%s, spp %s): %d %s", smp_cur,
          fn ? fn : "kind uniform", cspp ? "constant" : "uniform", r, ssgl_info_log(gl));
    return r == SS_OK ? prog : 0u;
}

/* The number of pixels whose frame of `samples` samples differs from the CPU sampler's (all
   of them when the dispatch fails), `slots` slots a sample (their 1D gets too when one): the
   CPU's hashes into ref, or
   taken from it (have_ref); one work group of npix pixels (loop_program's: LOOP_PIXELS, or
   LOOP_PIXELS_CONST). */
static uint32_t loop_frame(ssgl_context *gl, unsigned int prog, ss_kind kind, uint32_t spp,
                           unsigned flags, uint32_t samples, uint32_t slots, int one,
                           uint32_t *ref, int have_ref, uint32_t npix)
{
    ss_sampler s2, s1;
    uint32_t g, i, d, v[16][2], w[16], bad = 0, *out = gpu_buf;
    unsigned int b;
    void *p;
    gl->gl.GenBuffers(1, &b);
    gl->gl.BindBuffer(0x90D2u, b);
    gl->gl.BufferData(0x90D2u, (ptrdiff_t)(4u * npix), NULL, 0x88EAu);
    gl->gl.BindBufferRange(0x90D2u, 1, b, 0, (ptrdiff_t)(4u * npix));
    gl->gl.UseProgram(prog);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_kind"), (unsigned int)kind);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_spp"), spp);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_seed"), 7u);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_flags"), flags);
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_samples"), samples);
    gl->gl.DispatchCompute(1, 1, 1);
    gl->gl.MemoryBarrier(0x200u);
    p = gl->gl.MapBufferRange(0x90D2u, 0, (ptrdiff_t)(4u * npix), 1u);
    if (p) memcpy(out, p, 4u * npix);
    gl->gl.UnmapBuffer(0x90D2u);
    gl->gl.UseProgram(0);
    gl->gl.BindBuffer(0x90D2u, 0);
    gl->gl.DeleteBuffers(1, &b);
    if (!p || gl->gl.GetError() != 0) return npix;
    if (have_ref) {
        for (g = 0; g < npix; ++g) bad += ref[g] != out[g];
        return bad;
    }
    ss_sampler_init(&s2, kind, spp, 7u, flags);
    ss_sampler_init(&s1, kind, spp, 7u, flags);
    for (g = 0; g < npix; ++g) {
        uint32_t h = 2166136261u;
        for (i = 0; i < samples; ++i) {
            ss_start_pixel_sample(&s2, g % 8u + 3u, g / 8u + 5u, i);
            ss_start_pixel_sample(&s1, g % 8u + 3u, g / 8u + 5u, i);
            for (d = 0; d < slots; ++d) ss_get2u(&s2, v[d]), w[d] = ss_get1u(&s1);
            for (d = 0; d < slots; ++d) {
                h = (((h ^ v[d][0]) * 16777619u) ^ v[d][1]) * 16777619u;
                if (one) h = (h ^ w[d]) * 16777619u;
            }
        }
        ref[g] = h;
        bad += h != out[g];
    }
    ss_sampler_release(&s2);
    ss_sampler_release(&s1);
    return bad;
}

/* Both sides of ssgl_sampler_budget, every kind, the kind a uniform and fixed: a frame of as
   many samples as the budget takes (LOOP_GETS gets each) gives the CPU's bits, at spp = 256
   (the budget 65471: the sampler's loop once a get) and at spp 3 and 257 (walks, a smaller
   budget); twice that many samples at spp = 256 takes more than 65535 loop iterations, so
   llvmpipe, which ends an invocation's loops there, gives other bits, except random with the
   kind fixed, which has no loop: 4096 samples x 16 slots of it give the CPU's bits. */
static void smp_loops(ssgl_context *gl)
{
    static const uint32_t spps[] = {256, 3, 257};
    ss_kind kinds[2u * SS_KIND_COUNT];
    uint32_t nk = smp_kinds(kinds), nall = nk, k, a, form, bad, ref[4][LOOP_PIXELS];
    const char *renderer = (const char *)gl->gl.GetString(0x1F01);
    int llvmpipe = renderer && strstr(renderer, "llvmpipe") != NULL;
    unsigned int uni = loop_program(gl, NULL, 0, 16, 1);
    for (k = 0; k < nk; ++k)
        if (smp_bn(kinds[k], 64u)) kinds[nall++] = kinds[k];
    CHECK(ssgl_sampler_budget(SS_SOBOL, 256, 0) == 65471u &&
              ssgl_sampler_budget(SS_RANDOM, 257, 0) == 65471u &&
              ssgl_sampler_budget(SS_SOBOL, 257, SS_SAMPLER_BLUE_NOISE) == 65471u &&
              ssgl_sampler_budget(SS_SOBOL, 257, 0) == 65471u / 256u &&
              ssgl_sampler_budget(SS_CMJ, 257, 0) == 65471u / (256u + 15u) &&
              ssgl_sampler_budget(SS_JITTERED, 65537, 0) == 65471u / 65536u &&
              ssgl_sampler_budget(SS_JITTERED, 16777213u, 0) == 65471u / 4095u &&
              ssgl_sampler_budget(SS_PMJ, 16, 0) == 0 && ssgl_sampler_budget(SS_SOBOL, 0, 0) == 0,
          "ssgl_sampler_budget's values: %u %u %u", ssgl_sampler_budget(SS_SOBOL, 256, 0),
          ssgl_sampler_budget(SS_CMJ, 257, 0), ssgl_sampler_budget(SS_JITTERED, 16777213u, 0));
    for (k = 0; k < nall; ++k) {
        ss_kind kind = kinds[k];
        unsigned flags = k < nk ? 0u : SS_SAMPLER_BLUE_NOISE;
        for (form = 0; form < 2u; ++form) {
            unsigned int prog = form ? loop_program(gl, kind_fn[kind], 0, 16, 1) : uni;
            const char *how = form ? "fixed" : "a uniform";
            if (!prog) continue;
            for (a = 0; a < sizeof spps / sizeof spps[0]; ++a) {
                uint32_t budget = ssgl_sampler_budget(kind, spps[a], flags);
                uint32_t samples = budget / LOOP_GETS;
                CHECK(samples > 0u, "%s: budget of %s spp %u: %u", smp_cur, ss_kind_name(kind),
                      spps[a], budget);
                bad = loop_frame(gl, prog, kind, spps[a], flags, samples, 16, 1, ref[a],
                                 form != 0 && uni != 0, LOOP_PIXELS);
                CHECK(bad == 0,
                      "%s: %s%s (kind %s) spp %u: a frame of %u samples (the budget, %u gets): "
                      "%u of %u pixels differ",
                      smp_cur, ss_kind_name(kind), flags ? "+bn" : "", how, spps[a], samples,
                      budget, bad, LOOP_PIXELS);
            }
            if (llvmpipe) {
                uint32_t past = 2u * (ssgl_sampler_budget(kind, 256, flags) / LOOP_GETS);
                int none = form && kind == SS_RANDOM;
                if (none) past = 4096u;
                bad = loop_frame(gl, prog, kind, 256, flags, past, 16, 1, ref[3], 0, LOOP_PIXELS);
                CHECK(none ? bad == 0 : bad == LOOP_PIXELS,
                      "%s: %s%s (kind %s) spp 256: a frame of %u samples: %u of %u pixels "
                      "differ (llvmpipe: %s)",
                      smp_cur, ss_kind_name(kind), flags ? "+bn" : "", how, past, bad,
                      LOOP_PIXELS, none ? "none, no loop" : "all, past the budget");
            }
            if (form) gl->gl.DeleteProgram(prog);
        }
    }
    if (uni) gl->gl.DeleteProgram(uni);
}

/* spp a compile-time constant: where ssgl_sampler_budget says SSGL_NO_LIMIT the gets have no
   loop, so a frame of more gets than llvmpipe's 65535 iterations gives the CPU's bits: 4096
   samples x 16 slots (2D gets) of every kind, fixed and in a uniform, at spp 4096 (4^6);
   8192 samples (indices past spp) x 4 slots, a 2D and a 1D get each, of every kind fixed at
   spp 2048 (2^11); both flags. CMJ's 2D gets at 2048 keep their walks: a frame at its budget
   gives the CPU's bits, the whole frame on llvmpipe does not. */
static int loops_done; /* smp_loops and smp_loops_const ran */
static void smp_loops_const(ssgl_context *gl)
{
    static const uint32_t spps[] = {4096, 2048}, slots[] = {16, 4}, samples[] = {4096, 8192};
    static const int ones[] = {0, 1};
    ss_kind kinds[SS_KIND_COUNT];
    uint32_t nk = smp_kinds(kinds), k, a, form, f, bad, ref[2][LOOP_PIXELS_CONST];
    const char *renderer = (const char *)gl->gl.GetString(0x1F01);
    int llvmpipe = renderer && strstr(renderer, "llvmpipe") != NULL;
    const unsigned both = SSGL_SPP_CONSTANT | SSGL_KIND_FIXED;
    unsigned int uni = loop_program(gl, NULL, spps[0], slots[0], ones[0]);
    CHECK(ssgl_sampler_budget(SS_SOBOL, 4096, SSGL_SPP_CONSTANT) == SSGL_NO_LIMIT &&
              ssgl_sampler_budget(SS_CMJ, 8, SSGL_SPP_CONSTANT) == SSGL_NO_LIMIT &&
              ssgl_sampler_budget(SS_CMJ, 1, SSGL_SPP_CONSTANT) == SSGL_NO_LIMIT &&
              ssgl_sampler_budget(SS_SOBOL, 2048, SSGL_SPP_CONSTANT) == 65471u &&
              ssgl_sampler_budget(SS_SOBOL, 2048, both) == SSGL_NO_LIMIT &&
              ssgl_sampler_budget(SS_JITTERED, 32, both) == SSGL_NO_LIMIT &&
              ssgl_sampler_budget(SS_CMJ, 2048, both) == 65471u / (1u + 19u) &&
              ssgl_sampler_budget(SS_CMJ, 32, both) == 65471u / (1u + 3u) &&
              ssgl_sampler_budget(SS_SOBOL, 257, both) == 65471u / 256u &&
              ssgl_sampler_budget(SS_PMJ02, 4096, both | SS_SAMPLER_BLUE_NOISE) == SSGL_NO_LIMIT &&
              ssgl_sampler_budget(SS_PMJ02, 12, both | SS_SAMPLER_BLUE_NOISE) == 65471u &&
              ssgl_sampler_budget(SS_RANDOM, 257, SSGL_KIND_FIXED) == SSGL_NO_LIMIT &&
              ssgl_sampler_budget(SS_RANDOM, 257, SSGL_SPP_CONSTANT) == 65471u &&
              ssgl_sampler_budget(SS_HALTON, 4096, both | SS_SAMPLER_BLUE_NOISE) == 0 &&
              ssgl_sampler_budget(SS_PMJ, 4096, both) == 0 &&
              ssgl_sampler_budget(SS_SOBOL, 4096, 0x400u) == 0,
          "ssgl_sampler_budget's values with spp a constant: %u %u %u",
          ssgl_sampler_budget(SS_SOBOL, 2048, SSGL_SPP_CONSTANT),
          ssgl_sampler_budget(SS_CMJ, 2048, both), ssgl_sampler_budget(SS_CMJ, 32, both));
    for (a = 0; a < sizeof spps / sizeof spps[0]; ++a)
        for (k = 0; k < nk; ++k) {
            ss_kind kind = kinds[k];
            for (form = a == 0 ? 0u : 1u; form < 2u; ++form) {
                unsigned int prog =
                    form ? loop_program(gl, kind_fn[kind], spps[a], slots[a], ones[a]) : uni;
                const char *how = form ? "fixed" : "a uniform";
                if (!prog) continue;
                for (f = 0; f < (smp_bn(kind, spps[a]) ? 2u : 1u); ++f) {
                    unsigned flags = f ? SS_SAMPLER_BLUE_NOISE : 0u;
                    uint32_t budget = ssgl_sampler_budget(
                        kind, spps[a], flags | SSGL_SPP_CONSTANT | (form ? SSGL_KIND_FIXED : 0u));
                    uint32_t most = budget / ((ones[a] ? 2u : 1u) * slots[a] + 1u); /* samples */
                    int free_ = budget == SSGL_NO_LIMIT;
                    CHECK(free_ || (kind == SS_CMJ && a == 1),
                          "%s: %s%s (kind %s) spp %u a constant: budget %u", smp_cur,
                          ss_kind_name(kind), f ? "+bn" : "", how, spps[a], budget);
                    if (!free_) {
                        bad = loop_frame(gl, prog, kind, spps[a], flags, most, slots[a], ones[a],
                                         ref[f], 0, LOOP_PIXELS_CONST);
                        CHECK(bad == 0,
                              "%s: %s (kind %s) spp %u a constant: a frame of %u samples (the "
                              "budget): %u of %u pixels differ",
                              smp_cur, ss_kind_name(kind), how, spps[a], most, bad,
                              LOOP_PIXELS_CONST);
                    }
                    if (free_ || llvmpipe) {
                        /* the uniform's frame (form 0) is the CPU's for the fixed one too */
                        bad = loop_frame(gl, prog, kind, spps[a], flags, samples[a], slots[a],
                                         ones[a], ref[f], a == 0 && form == 1 && uni != 0,
                                         LOOP_PIXELS_CONST);
                        CHECK(free_ ? bad == 0 : bad == LOOP_PIXELS_CONST,
                              "%s: %s%s (kind %s) spp %u a constant: a frame of %u samples x %u "
                              "slots (%s): %u of %u pixels differ (%s)",
                              smp_cur, ss_kind_name(kind), f ? "+bn" : "", how, spps[a],
                              samples[a], slots[a], ones[a] ? "2D and 1D" : "2D", bad,
                              LOOP_PIXELS_CONST,
                              free_ ? "none: no loop" : "llvmpipe: all, past the budget");
                    }
                }
                if (form) gl->gl.DeleteProgram(prog);
            }
        }
    if (uni) gl->gl.DeleteProgram(uni);
}

/* The host side's errors and checks. */
static void smp_errors(ssgl_context *gl)
{
    static const uint32_t spps[] = {0u, 1u, 3u, 16u, 100u, 0x1000000u, 0x1000001u};
    const char *src = ssgl_sampler_glsl();
    unsigned int prog = 1;
    uint32_t k, a, f, one[8] = {0};
    int r, e;
    CHECK(src && strstr(src, "#version") == NULL && strstr(src, "uvec2 ss_sample2u(") &&
              strstr(src, "vec2 ss_sample2f(") && strstr(src, "float ss_sample1f("),
          "ssgl_sampler_glsl: no #version line, the three functions");
    /* ssgl_sampler_supported is ss_sampler_init's verdict, and SSGL_ERR_KIND for the kinds
       without random access */
    for (k = 0; k <= (uint32_t)SS_KIND_COUNT + 1u; ++k)
        for (a = 0; a < sizeof spps / sizeof spps[0]; ++a)
            for (f = 0; f < 4u; ++f) {
                ss_kind kind = k <= (uint32_t)SS_KIND_COUNT ? (ss_kind)k : (ss_kind)-1;
                ss_sampler s;
                int want = ss_sampler_init(&s, kind, spps[a], 1, f), got;
                ss_sampler_release(&s);
                if (want == SS_OK && !ss_kind_random_access(kind)) want = SSGL_ERR_KIND;
                got = ssgl_sampler_supported(kind, spps[a], f);
                CHECK(got == want, "ssgl_sampler_supported(%d, %u, %u) = %d, not %d", (int)kind,
                      spps[a], f, got, want);
            }
    CHECK(ssgl_sampler_supported(SS_PMJ02, 64, SS_SAMPLER_BLUE_NOISE) == SS_OK &&
              ssgl_sampler_supported(SS_HALTON, 100, 0) == SS_OK &&
              ssgl_sampler_supported(SS_MULTIJITTERED, 16, 0) == SSGL_ERR_KIND &&
              ssgl_sampler_supported(SS_PMJ, 16, 0) == SSGL_ERR_KIND &&
              ssgl_sampler_supported(SS_POISSON, 16, 0) == SSGL_ERR_KIND &&
              ssgl_sampler_supported(SS_BRIDSON, 16, 0) == SSGL_ERR_KIND &&
              ssgl_sampler_supported(SS_DARTSTRAT, 16, 0) == SSGL_ERR_KIND &&
              ssgl_sampler_supported(SS_HALTON, 16, SS_SAMPLER_BLUE_NOISE) == SS_ERR_UNSUPPORTED &&
              ssgl_sampler_supported(SS_SOBOL, 12, SS_SAMPLER_BLUE_NOISE) == SS_OK &&
              ssgl_sampler_supported(SS_SOBOL, 16, 2) == SS_ERR_ARG &&
              ssgl_sampler_supported(SS_SOBOL, 0, 0) == SS_ERR_COUNT &&
              ssgl_sampler_supported((ss_kind)99, 16, 0) == SS_ERR_KIND,
          "ssgl_sampler_supported's codes");
    for (k = 0; k < (uint32_t)SS_KIND_COUNT; ++k) {
        r = ssgl_sampler_eval(gl, (ss_kind)k, 16, 1, 0, one, 2, one);
        e = ssgl_sampler_supported((ss_kind)k, 16, 0);
        CHECK(e == SS_OK ? r == 2 : r == e, "%s: eval %s: %d (supported %d)", smp_cur,
              ss_kind_name((ss_kind)k), r, e);
    }
    /* eval's arguments */
    CHECK(ssgl_sampler_eval(gl, SS_SOBOL, 16, 1, 0, one, 0, one) == SS_ERR_COUNT, "count 0");
    CHECK(ssgl_sampler_eval(gl, SS_SOBOL, 16, 1, 0, NULL, 1, one) == SS_ERR_NULL &&
              ssgl_sampler_eval(gl, SS_SOBOL, 16, 1, 0, one, 1, NULL) == SS_ERR_NULL &&
              ssgl_sampler_eval(NULL, SS_SOBOL, 16, 1, 0, one, 1, one) == SS_ERR_NULL,
          "eval: NULL");
    CHECK(ssgl_sampler_eval(gl, SS_SOBOL, 16, 1, 0, one, (1u << 26) + 1u, one) == SS_ERR_TOO_LARGE,
          "eval: count over 2^26");
    CHECK(ssgl_sampler_eval(gl, SS_SOBOL, 12, 1, SS_SAMPLER_BLUE_NOISE, one, 1, one) == 1,
          "eval: blue noise at an spp that is not a power of two");
    /* a shader that does not compile with the sampler: the code and the driver's log */
    r = ssgl_sampler_program(gl, "void main() { ss_sample2u(1u); }\n", &prog);
    CHECK(r == SSGL_ERR_COMPILE && prog == 0 && ssgl_info_log(gl)[0] != 0,
          "%s: a shader calling ss_sample2u wrongly: %d, log '%.200s'", smp_cur, r,
          ssgl_info_log(gl));
    r = ssgl_sampler_program(gl, "layout(local_size_x = 1) in;\nvoid main() { not glsl }\n", &prog);
    CHECK(r == SSGL_ERR_COMPILE && ssgl_info_log(gl)[0] != 0, "%s: not GLSL: %d", smp_cur, r);
    r = ssgl_sampler_program(gl, "void main() {}\n", NULL);
    CHECK(r == SS_ERR_NULL, "program: NULL");
    /* a context without compute shaders */
    gl->has_compute = 0;
    r = ssgl_sampler_program(gl, smp_float_cs, &prog);
    e = ssgl_sampler_eval(gl, SS_SOBOL, 16, 1, 0, one, 1, one);
    gl->has_compute = 1;
    CHECK(r == SSGL_ERR_VERSION && e == SSGL_ERR_VERSION &&
              strstr(ssgl_info_log(gl), "compute") != NULL,
          "no compute shaders: program %d, eval %d", r, e);
    {
        ssgl_context none;
        memset(&none, 0, sizeof none);
        CHECK(ssgl_sampler_program(&none, smp_float_cs, &prog) == SSGL_ERR_NO_CONTEXT,
              "program on an uninitialised context");
    }
    /* the context works on */
    CHECK(smp_compare(gl, SS_PMJ02, 16, 9, 0, 1, 0) == 0, "%s: after the errors", smp_cur);
}

/* The GLSL sampler on a context: every kind, several spp, both flags, against the CPU. es: the
   context's shaders are GLSL ES (a shorter list); big: also BIG queries in one evaluation. */
/* ---- issue 28: the per-kind entry points, the warps, the user's #extension and #line ------- */


/* The entry points with the kind fixed, ss_sample{2u,2f,1u,1f}_<fn> of every kind the GLSL
   sampler takes (SS_KIND_LIST's fn column), give the CPU sampler's bits: one program per
   kind, the four forms folded into four words per query. */
static void smp_entries(ssgl_context *gl)
{
    static char src[2048];
    ss_kind kinds[SS_KIND_COUNT];
    uint32_t nk = smp_kinds(kinds), k, a, n = 1024u, spp = 100u, *out = gpu_buf;
    for (a = 0; a < n; ++a) { /* pixels, indices past spp, slots 0 .. SMP_SLOTS - 1 */
        smp_q[4u * a] = a % 29u;
        smp_q[4u * a + 1u] = a / 29u;
        smp_q[4u * a + 2u] = (a * 7u) % 131u;
        smp_q[4u * a + 3u] = a % SMP_SLOTS;
    }
    CHECK(nk >= 9u, "%s: %u kinds with entry points", smp_cur, nk);
    for (k = 0; k < nk; ++k) {
        const char *fn = kind_fn[kinds[k]];
        unsigned int prog = 0;
        uint32_t bad = 0;
        ss_sampler s;
        int r;
        snprintf(src, sizeof src,
                 SMP_CS_BUFFERS
                 "uniform uint u_spp;\n"
                 "uniform uint u_seed;\n"
                 "uniform uint u_count;\n"
                 SMP_CS_MAIN
                 "    vec2 f = ss_sample2f_%s(u_spp, u_seed, 0u, t.xy, t.z, t.w);\n"
                 "    float g = ss_sample1f_%s(u_spp, u_seed, 0u, t.xy, t.z, t.w);\n"
                 "    uvec2 u = ss_sample2u_%s(u_spp, u_seed, 0u, t.xy, t.z, t.w);\n"
                 "    uint h = ss_sample1u_%s(u_spp, u_seed, 0u, t.xy, t.z, t.w);\n"
                 "    o[j] = uvec4(floatBitsToUint(f), floatBitsToUint(g), u.x ^ u.y ^ (h * 0x9e3779b9u));\n"
                 "}\n",
                 fn, fn, fn, fn);
        r = ssgl_sampler_program(gl, src, &prog);
        CHECK(r == SS_OK, "%s: the program of ss_sample*_%s: %d %s", smp_cur, fn, r, ssgl_info_log(gl));
        if (r != SS_OK) continue;
        gl->gl.UseProgram(prog);
        gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_spp"), spp);
        gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_seed"), 9u);
        r = cs_run(gl, prog, n, 4u, out);
        gl->gl.UseProgram(0);
        gl->gl.DeleteProgram(prog);
        CHECK(r == SS_OK, "%s: dispatch of ss_sample*_%s", smp_cur, fn);
        if (r != SS_OK) continue;
        CHECK(ss_sampler_init(&s, kinds[k], spp, 9u, 0) == SS_OK, "%s: CPU sampler", fn);
        for (a = 0; a < n; ++a) {
            uint32_t w[4], t, u[2], h;
            float f[2], g;
            ss_start_pixel_sample(&s, smp_q[4u * a], smp_q[4u * a + 1u], smp_q[4u * a + 2u]);
            for (t = 0; t < smp_q[4u * a + 3u]; ++t) ss_get2u(&s, NULL);
            ss_get2f(&s, f);
            ss_start_pixel_sample(&s, smp_q[4u * a], smp_q[4u * a + 1u], smp_q[4u * a + 2u]);
            for (t = 0; t < smp_q[4u * a + 3u]; ++t) ss_get2u(&s, NULL);
            ss_get2u(&s, u);
            ss_start_pixel_sample(&s, smp_q[4u * a], smp_q[4u * a + 1u], smp_q[4u * a + 2u]);
            for (t = 0; t < smp_q[4u * a + 3u]; ++t) ss_get2u(&s, NULL);
            h = ss_get1u(&s);
            g = (float)(h >> 8) * (1.0f / 16777216.0f);
            memcpy(w, f, 8);
            memcpy(w + 2, &g, 4);
            w[3] = u[0] ^ u[1] ^ (h * 0x9e3779b9u);
            if (memcmp(w, out + 4u * a, 16) != 0) ++bad;
        }
        ss_sampler_release(&s);
        CHECK(bad == 0, "%s: ss_sample2u/2f/1u/1f_%s = the CPU sampler's: %u of %u differ", smp_cur, fn,
              bad, n);
    }
}

/* The GLSL warps give the CPU's float warps within 2e-6 (the manual's tolerance), on a grid
   of 64 x 64 points jittered in their cells and the corners, edges and centre exactly. */
static const char warp_cs[] =
    "layout(local_size_x = 64) in;\n"
    "layout(std430, binding = 0) readonly buffer q_ { uvec4 q[]; };\n"
    "layout(std430, binding = 1) writeonly buffer o_ { vec4 o[]; };\n"
    "uniform uint u_count;\n"
    "void main()\n"
    "{\n"
    "    uint j = gl_GlobalInvocationID.x;\n"
    "    if (j >= u_count) return;\n"
    "    vec2 u = uintBitsToFloat(q[j].xy);\n"
    "    vec2 d = ss_disk_concentric(u), t = ss_triangle_uniform(u);\n"
    "    vec3 c = ss_hemisphere_cosine(u), h = ss_hemisphere_uniform(u), s = ss_sphere_uniform(u);\n"
    "    o[4u * j] = vec4(d, t);\n"
    "    o[4u * j + 1u] = vec4(c, 0.0);\n"
    "    o[4u * j + 2u] = vec4(h, 0.0);\n"
    "    o[4u * j + 3u] = vec4(s, 0.0);\n"
    "}\n";
static void smp_warps(ssgl_context *gl)
{
    static const float edge[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f - 1.0f / 16777216.0f};
    uint32_t n = 4096u, a, bad = 0;
    unsigned int prog = 0;
    float worst = 0.0f, *out = (float *)gpu_buf;
    int r = ssgl_sampler_program(gl, warp_cs, &prog);
    CHECK(r == SS_OK, "%s: the warp program: %d %s", smp_cur, r, ssgl_info_log(gl));
    if (r != SS_OK) return;
    for (a = 0; a < n; ++a) {
        float u[2];
        if (a < 25u) {
            u[0] = edge[a % 5u];
            u[1] = edge[a / 5u];
        } else {
            u[0] = ((float)(a % 64u) + ss_to_float(ss_rand(11u, a))) / 64.0f;
            u[1] = ((float)(a / 64u) + ss_to_float(ss_rand(12u, a))) / 64.0f;
            if (u[0] >= 1.0f) u[0] = edge[4];
            if (u[1] >= 1.0f) u[1] = edge[4];
        }
        memcpy(smp_q + 4u * a, u, 8);
        smp_q[4u * a + 2u] = smp_q[4u * a + 3u] = 0u;
    }
    gl->gl.UseProgram(prog);
    r = cs_run(gl, prog, n, 16u, gpu_buf);
    gl->gl.UseProgram(0);
    gl->gl.DeleteProgram(prog);
    CHECK(r == SS_OK, "%s: the warp dispatch", smp_cur);
    if (r != SS_OK) return;
    for (a = 0; a < n; ++a) {
        float u[2], w[16] = {0}, e;
        int i;
        memcpy(u, smp_q + 4u * a, 8);
        ss_disk_concentric(u, w);
        ss_triangle_uniform(u, w + 2);
        ss_hemisphere_cosine(u, w + 4);
        ss_hemisphere_uniform(u, w + 8);
        ss_sphere_uniform(u, w + 12);
        for (i = 0; i < 16; ++i) {
            e = (float)fabs(w[i] - out[16u * a + (uint32_t)i]);
            if (!(e <= 2e-6f)) ++bad;
            if (e > worst) worst = e;
        }
    }
    CHECK(bad == 0, "%s: the GLSL warps within 2e-6 of the CPU's at %u points (worst %.2g, %u over)",
          smp_cur, n, (double)worst, bad);
}

/* ssgl_sampler_program hoists the user's #extension lines above the sampler and resets the
   line numbers: an #extension after code compiles, an error names the user's own line, and
   more than 16 #extension lines are refused. */
static void smp_source_lines(ssgl_context *gl)
{
    static char many[32 * 48 + 64];
    unsigned int prog = 0;
    const ssgl_gl *fns = &gl->gl; /* the public name of the function table */
    int r, k;
    size_t o = 0;
    r = ssgl_sampler_program(gl,
                             "layout(local_size_x = 1) in;\n"
                             "  #  extension GL_ARB_compute_shader : enable\n"
                             "#extension GL_ARB_shader_storage_buffer_object : enable\n"
                             "void main() { uvec2 u = ss_sample2u(SS_SOBOL, 4u, 1u, 0u, uvec2(0u), 0u, 0u); }\n",
                             &prog);
    CHECK(r == SS_OK && prog != 0, "%s: #extension lines after code compile (hoisted): %d %s", smp_cur, r,
          ssgl_info_log(gl));
    if (prog) fns->DeleteProgram(prog);
    prog = 0;
    r = ssgl_sampler_program(gl,
                             "layout(local_size_x = 1) in;\n"
                             "#extension GL_ARB_compute_shader : enable\n"
                             "void main()\n"
                             "{\n"
                             "    not_a_function();\n"
                             "}\n",
                             &prog);
    CHECK(r == SSGL_ERR_COMPILE && strstr(ssgl_info_log(gl), "0:5(") != NULL,
          "%s: a compile error names the user's line 5: %d %.80s", smp_cur, r, ssgl_info_log(gl));
    o += (size_t)snprintf(many + o, sizeof many - o, "layout(local_size_x = 1) in;\n");
    for (k = 0; k < 17; ++k) o += (size_t)snprintf(many + o, sizeof many - o, "#extension GL_ARB_compute_shader : enable\n");
    snprintf(many + o, sizeof many - o, "void main() {}\n");
    prog = 7;
    r = ssgl_sampler_program(gl, many, &prog);
    CHECK(r == SS_ERR_ARG && prog == 0 && strstr(ssgl_info_log(gl), "#extension") != NULL,
          "%s: 17 #extension lines: SS_ERR_ARG (%d, %s)", smp_cur, r, ssgl_info_log(gl));
    many[o - 42u] = '\0'; /* 16 of them: taken */
    strcat(many, "void main() {}\n");
    r = ssgl_sampler_program(gl, many, &prog);
    CHECK(r == SS_OK, "%s: 16 #extension lines compile: %d %s", smp_cur, r, ssgl_info_log(gl));
    if (r == SS_OK) fns->DeleteProgram(prog);
}

static void test_sampler_glsl(ssgl_context *gl, const char *name, int es, int big)
{
    static const uint32_t large[] = {97u, 1000u, 2048u, 65536u, 100000u, 1000003u, 0x1000000u,
                                     16777213u};
    static const uint32_t seeds[] = {1u, 0xdeadbeefu};
    uint32_t k, a, d, bad, nk;
    ss_kind kinds[SS_KIND_COUNT];
    smp_q = (uint32_t *)malloc(16u * 96u * 44u);
    if (!smp_q) {
        CHECK(0, "out of memory");
        return;
    }
    smp_tuples = smp_configs = 0;
    smp_cur = name;
    nk = smp_kinds(kinds);
    for (k = 0; k < nk; ++k) {
        ss_kind kind = kinds[k];
        CHECK(ssgl_sampler_supported(kind, 16, 0) == SS_OK, "%s is supported",
              ss_kind_name(kind));
        for (a = 0; a < sizeof smp_spps / sizeof smp_spps[0]; ++a)
            for (d = 0; d < (es ? 1u : 2u); ++d) {
                smp_compare(gl, kind, smp_spps[a], seeds[d], 0, 0, 0);
                if (smp_bn(kind, smp_spps[a]))
                    smp_compare(gl, kind, smp_spps[a], seeds[d], SS_SAMPLER_BLUE_NOISE, 0, 0);
            }
        if (es) continue;
        /* counts with other divisions, grids and bit lengths: from 100000 on the 8-bit steps
           of the long division, 2^24 the largest spp, the primes 97, 10^6 + 3 and 2^24 - 3
           jittered's n x 1 (no spp with a cycle walk llvmpipe could cut: see the header) */
        for (a = 0; a < sizeof large / sizeof large[0]; ++a) {
            smp_compare(gl, kind, large[a], 3u, 0, 1, 0);
            if (smp_bn(kind, large[a]))
                smp_compare(gl, kind, large[a], 3u, SS_SAMPLER_BLUE_NOISE, 1, 0);
        }
    }
    /* the comparison tells samplers apart: another seed, another kind, the other flag */
    bad = smp_compare(gl, SS_SOBOL, 64, 1u, 0, 1, 1);
    CHECK(bad == 0, "control: sobol as itself");
    {
        uint32_t n = 3u * 8u * (SMP_SLOTS + 3u), diff = 0;
        int r = ssgl_sampler_eval(gl, SS_SOBOL, 64, 2u, 0, smp_q, n, gpu_buf);
        for (a = 0; a < 2u * n; ++a) diff += gpu_buf[a] != cpu_buf[a];
        CHECK(r == (int)n && diff > 2u * n - n / 8u,
              "control: seed 2 differs from seed 1 in most words (%u of %u)", diff, 2u * n);
        r = ssgl_sampler_eval(gl, SS_SOBOL, 64, 1u, SS_SAMPLER_BLUE_NOISE, smp_q, n, gpu_buf);
        for (a = 0, diff = 0; a < 2u * n; ++a) diff += gpu_buf[a] != cpu_buf[a];
        CHECK(r == (int)n && diff > 2u * n - n / 8u, "control: blue noise differs (%u of %u)",
              diff, 2u * n);
        r = ssgl_sampler_eval(gl, SS_PMJ02, 64, 1u, 0, smp_q, n, gpu_buf);
        for (a = 0, diff = 0; a < 2u * n; ++a) diff += gpu_buf[a] != cpu_buf[a];
        CHECK(r == (int)n && diff > n, "control: pmj02 differs from sobol (%u of %u)", diff,
              2u * n);
    }
    if (!es) {
        /* several dispatches: bindings of 4096 queries */
        int keep = gl->max_ssbo;
        gl->max_ssbo = 1 << 16;
        CHECK(smp_compare(gl, SS_HALTON, 100, 4u, 0, 0, 0) == 0, "halton in bindings of 4096");
        gl->max_ssbo = keep;
        /* more than 32768 work groups of 64: a 2D dispatch (random: against the definition) */
        if (big) smp_big(gl);
        smp_floats(gl);
        /* the loop limits are the compiler's and the driver's, not the platform's: once, on
           the first context (llvmpipe's for both platforms here) */
        if (!loops_done) {
            smp_loops(gl);
            smp_loops_const(gl);
            loops_done = 1;
        }
        smp_entries(gl);
        smp_warps(gl);
        smp_source_lines(gl);
        smp_errors(gl);
    }
    printf("%s: GLSL sampler = CPU sampler: %u (pixel, index, slot) tuples in %u "
           "configurations\n", smp_cur, smp_tuples, smp_configs);
    free(smp_q);
    smp_q = NULL;
}

/* The GLSL sampler in GLSL ES 3.10 shaders on a desktop context that takes them
   (ARB_ES3_1_compatibility): a second context of the platform, made by init. */
static void test_sampler_es(init_fn init, const char *name)
{
    ssgl_context es;
    char label[96];
    int r = init(&es);
    CHECK(r == SS_OK, "%s: a second context: %d", name, r);
    if (r == SS_OK) {
        es.es = 1, es.major = 3, es.minor = 1;
        snprintf(label, sizeof label, "%s, GLSL ES shaders", name);
        test_sampler_glsl(&es, label, 1, 0);
    }
    ssgl_release(&es);
}

/* Every check on one context; init makes a second context of the same platform. */
static void suite(ssgl_context *gl, init_fn init, uint32_t maxn)
{
    static const uint32_t sizes[] = {1, 16, 1000, 65536, 1u << 20};
    static const uint32_t seeds[] = {0u, 1u, 0xdeadbeefu};
    static const ss_kind kinds[] = {SS_PJ, SS_SOBOL, SS_PMJ02};
    static const int paths[] = {SSGL_FRAGMENT, SSGL_COMPUTE};
    size_t a, b, c, d;
    int r;

    for (a = 0; a < sizeof kinds / sizeof kinds[0]; ++a)
        for (b = 0; b < sizeof paths / sizeof paths[0]; ++b) {
            CHECK(ssgl_supports(gl, kinds[a], paths[b]), "supports %s path %d",
                  ss_kind_name(kinds[a]), paths[b]);
            for (c = 0; c < sizeof sizes / sizeof sizes[0]; ++c)
                for (d = 0; d < sizeof seeds / sizeof seeds[0]; ++d) {
                    if (sizes[c] > maxn) continue;
                    compare(gl, kinds[a], seeds[d], sizes[c], paths[b]);
                }
        }
    /* sizes around the texture width and the level boundaries */
    compare(gl, SS_PJ, 42, 4095, SSGL_FRAGMENT);
    compare(gl, SS_PJ, 42, 4096, SSGL_FRAGMENT);
    compare(gl, SS_PJ, 42, 4097, SSGL_FRAGMENT);
    compare(gl, SS_PMJ02, 42, 8193, SSGL_FRAGMENT);
    compare(gl, SS_PJ, 42, 16385, SSGL_COMPUTE);
    compare(gl, SS_PJ, 42, 5, SSGL_AUTO);
    if (maxn >= BIG) compare(gl, SS_PJ, 42, BIG, SSGL_COMPUTE);
    /* a range larger than one shader storage binding allows: several dispatches */
    {
        int keep = gl->max_ssbo;
        gl->max_ssbo = 1 << 16; /* 8192 points a binding */
        compare(gl, SS_PMJ02, 8, 100000, SSGL_COMPUTE);
        compare_range(gl, SS_PJ, 8, 777, 20000, SSGL_COMPUTE);
        gl->max_ssbo = keep;
    }
    /* index ranges */
    compare_range(gl, SS_PJ, 11, 12345, 1000, SSGL_COMPUTE);
    compare_range(gl, SS_PJ, 11, 12345, 1000, SSGL_FRAGMENT);
    compare_range(gl, SS_PMJ02, 11, 4096, 4096, SSGL_COMPUTE);
    compare_range(gl, SS_SOBOL, 11, 5000, 3001, SSGL_FRAGMENT);
    compare_range(gl, SS_SOBOL, 11, 1u << 16, 999, SSGL_COMPUTE);
    /* high indices, random access alone: ss_pj_at etc. against the compute path */
    {
        uint32_t first = 0x7fff0000u, i, bad = 0;
        r = ssgl_run(gl, SS_PJ, 6, first, 4096, SSGL_COMPUTE);
        CHECK(r == 4096, "pj at 2^31 - 2^16: %d", r);
        if (r == 4096 && ssgl_read_u32(gl, gpu_buf) == 4096)
            for (i = 0; i < 4096; ++i) {
                uint32_t p[2], q[2];
                ss_pj_at(6, first + i, p);
                ss_pmj02_at(6, first + i, q);
                (void)q;
                if (p[0] != gpu_buf[2 * i] || p[1] != gpu_buf[2 * i + 1]) ++bad;
            }
        CHECK(bad == 0, "pj compute = ss_pj_at near 2^31: %u differ", bad);
        bad = 0;
        r = ssgl_run(gl, SS_PMJ02, 6, first, 4096, SSGL_COMPUTE);
        if (r == 4096 && ssgl_read_u32(gl, gpu_buf) == 4096)
            for (i = 0; i < 4096; ++i) {
                uint32_t q[2];
                ss_pmj02_at(6, first + i, q);
                if (q[0] != gpu_buf[2 * i] || q[1] != gpu_buf[2 * i + 1]) ++bad;
            }
        CHECK(r == 4096 && bad == 0, "pmj02 compute = ss_pmj02_at near 2^31: %d, %u differ", r,
              bad);
    }
    test_outputs(gl);
    test_sampler_glsl(gl, cur, gl->es, maxn >= (1u << 20)); /* (the default maxn) */
    test_errors(gl, init); /* (it leaves another context current) */
    if (!gl->es) test_sampler_es(init, cur);
}

/* The three kinds on both paths at a few sizes: a context made by another route. */
static void short_suite(ssgl_context *gl)
{
    static const ss_kind kinds[] = {SS_PJ, SS_SOBOL, SS_PMJ02};
    size_t a;
    for (a = 0; a < 3; ++a) {
        compare(gl, kinds[a], 7, 1000, SSGL_FRAGMENT);
        compare(gl, kinds[a], 7, 70000, SSGL_COMPUTE);
        compare_range(gl, kinds[a], 7, 4321, 999, SSGL_COMPUTE);
    }
}

/* Whether SSGL_TEST_REQUIRE names the platform (then a skip fails). */
static int required(const char *platform)
{
    const char *req = getenv("SSGL_TEST_REQUIRE");
    return req && strstr(req, platform) != NULL;
}

/* One context: made by init (with the test hook event on, NULL: none), the full suite or the
   short one, released. Returns 1 when it ran. A context that cannot be made is skipped unless
   SSGL_TEST_REQUIRE names the platform or must is set. last_mesa: the context was Mesa's. */
static int last_mesa;
static int on_context(const char *name, const char *platform, init_fn init, const char *event,
                      int full, uint32_t maxn, ssgl_context *out, int must)
{
    ssgl_context gl;
    int r;
    cur = name;
    hook_on = event;
    r = init(&gl);
    hook_on = NULL;
    last_mesa = 0;
    if (r == SSGL_ERR_NO_CONTEXT && !required(platform) && !must) {
        printf("skipped %s: %s\n", name, ssgl_info_log(&gl));
        return 0;
    }
    CHECK(r == SS_OK, "%s: %s %s", name, ssgl_strerror(r), ssgl_info_log(&gl));
    if (r != SS_OK) return 0;
    printf("%s: GL %d.%d%s on %s, width %u, max texture %d, compute %d, max SSBO %d\n", name,
           gl.major, gl.minor, gl.es ? " ES" : "", (const char *)gl.gl.GetString(0x1F01),
           gl.width, gl.max_texture, gl.has_compute, gl.max_ssbo);
    CHECK(gl.has_compute, "%s gives a context with compute shaders", name);
    last_mesa = strstr((const char *)gl.gl.GetString(0x1F02), "Mesa") != NULL;
    if (full) suite(&gl, init, maxn);
    else short_suite(&gl);
    if (out) *out = gl; /* the handles, to compare with another route's (not used after) */
    ssgl_release(&gl);
    return 1;
}

int main(void)
{
    uint32_t maxn = 1u << 20;
    const char *env = getenv("SSGL_TEST_MAXN");
    int ran = 0;

    if (env) maxn = (uint32_t)strtoul(env, NULL, 0);
    env = getenv("STRESS_MAX_LOG2");
    if (env && strtoul(env, NULL, 10) < 20u) maxn = (uint32_t)1 << strtoul(env, NULL, 10);
    gpu_buf = (uint32_t *)malloc(8u * (size_t)BIG + 64u);
    cpu_buf = (uint32_t *)malloc(8u * (size_t)BIG + 64u);
    if (!gpu_buf || !cpu_buf) {
        CHECK(0, "out of memory");
        return check_done("gl");
    }
#ifndef TEST_GL_NO_OSMESA
    {
        ssgl_context seen;
        real_load = load_osmesa;
        if (on_context("OSMesa", "osmesa", ssgl_init_osmesa, NULL, 1, maxn, &seen, 0)) {
            ++ran;
            CHECK(seen.platform == SSGL_OSMESA && !seen.es, "OSMesa: platform %d", seen.platform);
            test_one_call("OSMesa", ssgl_generate_osmesa);
        }
    }
#else
    printf("skipped OSMesa: built without it (no GL/osmesa.h or libOSMesa)\n");
    CHECK(!required("osmesa"), "OSMesa is required but this build has none");
#endif
#ifndef TEST_GL_NO_EGL
    {
        ssgl_context dev, other;
        real_load = load_egl;
        if (on_context("EGL", "egl", ssgl_init_egl, NULL, 1, maxn, &dev, 0)) {
            /* Mesa's EGL has every route below: there none may be skipped */
            int mesa = last_mesa;
            ++ran;
            test_one_call("EGL", ssgl_generate_egl);
            CHECK(dev.platform == SSGL_EGL && !dev.es && dev.major * 10 + dev.minor >= 43,
                  "EGL: desktop GL 4.3 or newer first: platform %d, %d.%d%s", dev.platform,
                  dev.major, dev.minor, dev.es ? " ES" : "");
            /* a real GLES 3.1+ context: the ES shaders and the RGBA_INTEGER readback (row by
               row: up to 2^16 points, which covers 16 texture rows, keeps it short) */
            if (on_context("EGL GLES", "egl", ssgl_init_egl, "egl: GLES only", 1,
                           maxn < 65536u ? maxn : 65536u, &other, mesa))
                CHECK(other.es && other.major * 10 + other.minor >= 31, "EGL GLES: %d.%d%s",
                      other.major, other.minor, other.es ? " ES" : "");
            /* Mesa's surfaceless platform: another display than the device's */
            if (on_context("EGL surfaceless", "egl", ssgl_init_egl, "egl: no device", 0, maxn,
                           &other, mesa))
                CHECK(other.plat__[0] != dev.plat__[0], "EGL surfaceless: its own display");
            /* a 1x1 pbuffer where the display had no surfaceless contexts */
            if (on_context("EGL pbuffer", "egl", ssgl_init_egl, "egl: pbuffer", 0, maxn, &other,
                           mesa))
                CHECK(other.plat__[2] != NULL && dev.plat__[2] == NULL,
                      "EGL pbuffer: a surface only on this route");
            /* no config (EGL_KHR_no_config_context) */
            on_context("EGL without config", "egl", ssgl_init_egl, "egl: no config", 0, maxn,
                       NULL, mesa);
        }
    }
#else
    printf("skipped EGL: built without it (no EGL/egl.h or libEGL)\n");
    CHECK(!required("egl"), "EGL is required but this build has none");
#endif
#if !defined(TEST_GL_NO_OSMESA) || !defined(TEST_GL_NO_EGL)
    /* the headless choice: OSMesa first where it works */
    {
        ssgl_context h;
        int r = ssgl_init_headless(&h);
        if (ran) {
            CHECK(r == SS_OK, "ssgl_init_headless: %d %s", r, ssgl_info_log(&h));
#ifndef TEST_GL_NO_OSMESA
            CHECK(h.platform == SSGL_OSMESA, "ssgl_init_headless takes OSMesa first");
#endif
        }
        if (r == SS_OK) compare(&h, SS_PJ, 3, 1000, SSGL_AUTO);
        ssgl_release(&h);
    }
#endif
    (void)ran;
    (void)maxn;
    (void)on_context; /* (unused where the build has neither platform) */
    free(gpu_buf);
    free(cpu_buf);
    return check_done("gl");
}
