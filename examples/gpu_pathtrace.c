/* gpu_pathtrace - a small path tracer in one compute shader that takes its random numbers
   from the GLSL renderer sampler (stratsamp_gl.h, ssgl_sampler_glsl), against the same shader
   with a PCG hash generator: the picture each gives at a few spp (PSNR against a converged
   reference) and what each costs (frame time over PCG's). It complements gpu_integrate, which
   checks the sampler's bits on an integral; this one shows them at work in a render.

   usage: gpu_pathtrace [--kinds LIST] [--spp LIST] [--size W] [--ref-spp N] [--seed S]
                        [--repeat R] [--out DIR] [--osmesa | --egl]

   Defaults: --kinds sobol,pmj02,cmj,jittered, --spp 16,64, --size 128, --ref-spp 4096,
   --seed 1, --repeat 3, --out build/render/gpu (beside examples/pathtrace.c's pictures;
   build/gpu_pathtrace is the program itself). LIST: comma-separated, no spaces; every kind
   must be one the GLSL sampler serves at every spp of the list (ssgl_sampler_supported); pcg,
   the baseline, is always rendered and may be named too.

   THE SCENE
      The room is [0,1]^3 (y up, open at z = 1, the camera looking in from z = 2.4 with a 40
      degree field of view, as examples/pathtrace.c): red left wall, green right wall, white
      floor, ceiling and back wall (albedo 0.75), three diffuse spheres on the floor and a disk
      light of radius 0.15 just under the ceiling, facing down. Every surface is diffuse
      (Lambertian), so the whole image is light reflected diffusely, where the strata of the
      pixel, light and direction samples all count.

   THE INTEGRATOR
      Unidirectional path tracing with next-event estimation: at each of at most 4 path
      vertices one shadow ray to a uniform point of the disk light (ss_disk_concentric, so the
      light sample's strata map to strata of the disk); the light's emission counts only when
      the camera ray sees it (later hits are what next-event estimation already counted).
      Directions: cosine-weighted (ss_hemisphere_cosine). Russian roulette after the second
      and third vertices. Pixel filter: box.

   THE RANDOM NUMBERS
      Sample i of pixel (px, py) takes, as a renderer takes them from ss_sampler (every slot's
      spp points one pattern of the kind, each slot number always the same decision):
         slot 0           2D  position in the pixel
         slot 1 + 3b      2D  the light point at vertex b (b = 0 .. 3)
         slot 2 + 3b      2D  the direction of the bounce from vertex b (b < 3)
         slot 3 + 3b      1D  Russian roulette after vertex b (b = 1, 2)
      through ss_sample2f_<fn> and ss_sample1f_<fn> (fn: SS_KIND_LIST's), the kind and spp
      fixed at compile time (one program per kind and spp, the shader text made with
      snprintf, spp a const uint): the compiler keeps only that kind's code, and at spp a
      power of two (of four for CMJ) it drops the sampler's walks, loop and all (the manual
      of stratsamp_gl.h, "A whole frame in one invocation"). The baseline
      draws the same numbers, in the same order, from a PCG generator (the RXS-M-XS output of
      a 32-bit LCG: Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 2020) seeded
      per sample by hashing (seed, pixel, sample index), the usual stochastic GPU renderer.
      One invocation per pixel loops over its samples; a frame of more than 64 spp is a few
      dispatches of at most 64 samples each, added into the image: Mesa's llvmpipe ends a
      shader invocation's loops after 65535 iterations in all, and a GPU's watchdog ends long
      dispatches.

   THE FIGURES
      The reference: the PCG shader at --ref-spp samples with a seed of its own (computed on
      the GPU like the frames). Each kind at each spp, and PCG: one frame (seed --seed),
         psnr   20 log10(1 / RMSE) over the R, G, B values of the tone-mapped images (clamp to
                [0,1], gamma 1/2.2: examples/pathtrace.c's convention) against the reference;
         rmse   over the linear R, G, B radiance;
         frame  wall time of the frame's dispatches and a glFinish, the best of --repeat runs
                after a warm-up dispatch (the driver compiles on first use);
         ratio  frame time over PCG's at the same spp, measured in the same run.
      The reference's own noise lowers every PSNR a little (its error variance is about
      spp / ref_spp of a PCG frame's): keep --ref-spp well above the largest spp. Printed as
      a table and written to DIR/gpu_pathtrace.csv (kind, spp, psnr_db, rmse, frame_ms,
      time_ratio_pcg, size, ref_spp, renderer); where the build has stb_image_write
      (GPU_PATHTRACE_PNG), DIR/gpu_pathtrace.png: the reference, then PCG and each kind at the
      first spp, left to right.

   It runs headless: ssgl_init_headless (OSMesa if the build has it and it works, else EGL),
   or the one asked for; it calls GL only through the context's table (ctx.gl). Build it with
   -DSTRATSAMP_GL_OSMESA -lOSMesa and / or -DSTRATSAMP_GL_EGL -lEGL (the Makefile takes what
   links; OSMesa alone when neither is defined). Exit status 0, 1 when GL fails or a file
   cannot be written, 2 on bad arguments (one line on stderr, nothing on stdout). POSIX
   (clock_gettime, mkdir). */
#if !defined(__unix__) && !defined(__unix) && !(defined(__APPLE__) && defined(__MACH__))
#error "examples/gpu_pathtrace.c needs POSIX (clock_gettime, mkdir) and OSMesa or EGL"
#endif
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#if !defined(STRATSAMP_GL_OSMESA) && !defined(STRATSAMP_GL_EGL)
#define STRATSAMP_GL_OSMESA
#endif
#define STRATSAMP_IMPLEMENTATION
#define STRATSAMP_GL_IMPLEMENTATION
#include "stratsamp_gl.h"

#ifdef GPU_PATHTRACE_PNG
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include "stb_image_write.h"
#endif

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>

/* GL enum values the example uses (no GL header needed) */
#define GP_SSBO 0x90D2u          /* GL_SHADER_STORAGE_BUFFER */
#define GP_DYNAMIC_COPY 0x88EAu  /* GL_DYNAMIC_COPY */
#define GP_MAP_READ 0x0001u      /* GL_MAP_READ_BIT */
#define GP_SSBO_BARRIER 0x2000u  /* GL_SHADER_STORAGE_BARRIER_BIT: the next dispatch adds in */
#define GP_UPDATE_BARRIER 0x0200u /* GL_BUFFER_UPDATE_BARRIER_BIT: before mapping */
#define GP_RENDERER 0x1F01u      /* GL_RENDERER */

#define GP_CHUNK 64u      /* samples per pixel in one dispatch at most */
#define GP_MAX_KINDS 16   /* kinds in --kinds */
#define GP_MAX_SPP 8      /* entries in --spp */
#define GP_REF_SEED 0x52454630u /* xor'ed into --seed for the reference's seed */

static const char *const usage_line =
    "usage: gpu_pathtrace [--kinds LIST] [--spp LIST] [--size W] [--ref-spp N] [--seed S] "
    "[--repeat R] [--out DIR] [--osmesa | --egl]";

/* SS_KIND_LIST's fn column: the suffix of the kind's GLSL entry points */
#define GP_KIND_FN(kind, id, name, family, fn, access, order, out, limit) #fn,
static const char *const kind_fn[] = {SS_KIND_LIST(GP_KIND_FN)};
#undef GP_KIND_FN

/* The random numbers of the sampler kinds: the slot's point of the kind, fixed at compile time
   (%u: spp; %s: the fn name, twice). */
static const char prelude_sampler[] =
    "void rnd_start(uvec2 pix, uint i) {}\n"
    "const uint SPP = %uu; /* the frame's spp, a constant */\n"
    "vec2 rnd2(uvec2 pix, uint i, uint slot)\n"
    "{\n"
    "    return ss_sample2f_%s(SPP, u_seed, 0u, pix, i, slot);\n"
    "}\n"
    "float rnd1(uvec2 pix, uint i, uint slot)\n"
    "{\n"
    "    return ss_sample1f_%s(SPP, u_seed, 0u, pix, i, slot);\n"
    "}\n";

/* The baseline's: a PCG generator per sample, seeded by hashing (seed, pixel, index); the
   slot numbers are not needed, the numbers come in the order drawn. Floats as the sampler
   makes them: the top 24 bits times 2^-24. */
static const char prelude_pcg[] =
    "uint g_rng;\n"
    "uint pcg_hash(uint v)\n"
    "{\n"
    "    uint s = v * 747796405u + 2891336453u;\n"
    "    uint w = ((s >> ((s >> 28u) + 4u)) ^ s) * 277803737u;\n"
    "    return (w >> 22u) ^ w;\n"
    "}\n"
    "float pcg_next()\n"
    "{\n"
    "    g_rng = g_rng * 747796405u + 2891336453u;\n"
    "    uint w = ((g_rng >> ((g_rng >> 28u) + 4u)) ^ g_rng) * 277803737u;\n"
    "    return float(((w >> 22u) ^ w) >> 8u) * (1.0 / 16777216.0);\n"
    "}\n"
    "void rnd_start(uvec2 pix, uint i)\n"
    "{\n"
    "    g_rng = pcg_hash(u_seed ^ pcg_hash(pix.x ^ pcg_hash(pix.y ^ pcg_hash(i))));\n"
    "}\n"
    "vec2 rnd2(uvec2 pix, uint i, uint slot)\n"
    "{\n"
    "    float a = pcg_next();\n"
    "    return vec2(a, pcg_next());\n"
    "}\n"
    "float rnd1(uvec2 pix, uint i, uint slot) { return pcg_next(); }\n";

/* The uniforms, before either prelude. */
static const char head[] =
    "layout(local_size_x = 8, local_size_y = 8) in;\n"
    "layout(std430, binding = 0) buffer image_ { vec4 image[]; };\n"
    "uniform uint u_spp;   /* the frame's samples per pixel: the sampler's pattern size */\n"
    "uniform uint u_first; /* the first sample index of this dispatch */\n"
    "uniform uint u_count; /* the samples of this dispatch */\n"
    "uniform uint u_seed;\n"
    "uniform uint u_width;\n"
    "uniform uint u_accum; /* 1: add to the image, 0: replace it */\n";

/* The scene (THE SCENE above), intersected
   without loops over its objects: llvmpipe counts every loop iteration of an invocation
   against one budget, so the only loops are the samples and the path vertices. */
static const char body_scene[] =
    "const float PI = 3.14159265358979;\n"
    "const vec3 CAM = vec3(0.5, 0.5, 2.4);\n"
    "const float TANHALF = 0.36397023426620234; /* tan(20 degrees) */\n"
    "const vec3 LIGHT_C = vec3(0.5, 0.998, 0.5);\n"
    "const float LIGHT_R = 0.15;\n"
    "const float LIGHT_AREA = PI * LIGHT_R * LIGHT_R;\n"
    "const vec3 LIGHT_LE = vec3(13.0, 11.5, 9.5);\n"
    "const vec3 WHITE = vec3(0.75), RED = vec3(0.75, 0.25, 0.25), GREEN = vec3(0.25, 0.75, 0.25);\n"
    "const float EPS = 1e-4;\n"
    "const uint VERTICES = 4u;\n"
    "struct hit_t { float t; vec3 n; vec3 albedo; bool light; };\n"
    "/* a wall of the room: axis a at coordinate c, normal n into the room */\n"
    "void wall(vec3 o, vec3 d, int a, float c, vec3 n, vec3 alb, inout hit_t h)\n"
    "{\n"
    "    if (d[a] == 0.0) return;\n"
    "    float s = (c - o[a]) / d[a];\n"
    "    if (!(s > EPS && s < h.t)) return;\n"
    "    vec3 p = o + s * d;\n"
    "    if (any(lessThan(p, vec3(-EPS))) || any(greaterThan(p, vec3(1.0 + EPS)))) return;\n"
    "    h.t = s; h.n = n; h.albedo = alb; h.light = false;\n"
    "}\n"
    "void sphere(vec3 o, vec3 d, vec3 c, float r, vec3 alb, inout hit_t h)\n"
    "{\n"
    "    vec3 oc = o - c;\n"
    "    float b = dot(oc, d), disc = b * b - (dot(oc, oc) - r * r);\n"
    "    if (disc < 0.0) return;\n"
    "    float sq = sqrt(disc), s = -b - sq;\n"
    "    if (!(s > EPS)) s = -b + sq;\n"
    "    if (!(s > EPS && s < h.t)) return;\n"
    "    h.t = s; h.n = (o + s * d - c) / r; h.albedo = alb; h.light = false;\n"
    "}\n"
    "/* the light, seen from below (rays going up) */\n"
    "void disk(vec3 o, vec3 d, inout hit_t h)\n"
    "{\n"
    "    if (!(d.y > 0.0)) return;\n"
    "    float s = (LIGHT_C.y - o.y) / d.y;\n"
    "    if (!(s > EPS && s < h.t)) return;\n"
    "    vec2 q = (o + s * d).xz - LIGHT_C.xz;\n"
    "    if (dot(q, q) >= LIGHT_R * LIGHT_R) return;\n"
    "    h.t = s; h.n = vec3(0.0, -1.0, 0.0); h.albedo = vec3(0.0); h.light = true;\n"
    "}\n"
    "bool trace(vec3 o, vec3 d, float tmax, out hit_t h)\n"
    "{\n"
    "    h.t = tmax; h.n = vec3(0.0); h.albedo = vec3(0.0); h.light = false;\n"
    "    wall(o, d, 0, 0.0, vec3(1.0, 0.0, 0.0), RED, h);\n"
    "    wall(o, d, 0, 1.0, vec3(-1.0, 0.0, 0.0), GREEN, h);\n"
    "    wall(o, d, 1, 0.0, vec3(0.0, 1.0, 0.0), WHITE, h);\n"
    "    wall(o, d, 1, 1.0, vec3(0.0, -1.0, 0.0), WHITE, h);\n"
    "    wall(o, d, 2, 0.0, vec3(0.0, 0.0, 1.0), WHITE, h);\n"
    "    sphere(o, d, vec3(0.3, 0.22, 0.35), 0.22, WHITE, h);\n"
    "    sphere(o, d, vec3(0.72, 0.15, 0.62), 0.15, vec3(0.3, 0.45, 0.75), h);\n"
    "    sphere(o, d, vec3(0.55, 0.07, 0.85), 0.07, vec3(0.8, 0.7, 0.3), h);\n"
    "    disk(o, d, h);\n"
    "    return h.t < tmax;\n"
    "}\n";

/* The integrator and main (a second string: C99 promises string literals of 4095 bytes). */
static const char body_path[] =
    "/* a direction about the unit normal n from the warp's direction about +z */\n"
    "vec3 about(vec3 n, vec3 l)\n"
    "{\n"
    "    vec3 t = normalize(cross(abs(n.x) > 0.5 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0),\n"
    "                             n));\n"
    "    return normalize(l.x * t + l.y * cross(n, t) + l.z * n);\n"
    "}\n"
    "vec3 radiance(uvec2 pix, uint i)\n"
    "{\n"
    "    rnd_start(pix, i);\n"
    "    vec2 film = (vec2(pix) + rnd2(pix, i, 0u)) / float(u_width);\n"
    "    vec3 o = CAM;\n"
    "    vec3 d = normalize(vec3((2.0 * film.x - 1.0) * TANHALF,\n"
    "                            (1.0 - 2.0 * film.y) * TANHALF, -1.0));\n"
    "    vec3 beta = vec3(1.0), L = vec3(0.0);\n"
    "    for (uint b = 0u; b < VERTICES; ++b) {\n"
    "        hit_t h;\n"
    "        if (!trace(o, d, 1e30, h)) break;\n"
    "        if (h.light) {\n"
    "            if (b == 0u) L += LIGHT_LE;\n"
    "            break;\n"
    "        }\n"
    "        vec3 p = o + h.t * d, n = dot(h.n, d) < 0.0 ? h.n : -h.n;\n"
    "        /* next-event estimation: a uniform point of the disk */\n"
    "        vec2 q = ss_disk_concentric(rnd2(pix, i, 1u + 3u * b));\n"
    "        vec3 wl = LIGHT_C + LIGHT_R * vec3(q.x, 0.0, q.y) - p;\n"
    "        float dist2 = dot(wl, wl), dist = sqrt(dist2);\n"
    "        wl /= dist;\n"
    "        float cs = dot(wl, n), cl = wl.y;\n"
    "        hit_t sh;\n"
    "        if (cs > 0.0 && cl > 0.0 && !trace(p + EPS * n, wl, dist * (1.0 - 1e-3), sh))\n"
    "            L += beta * h.albedo * LIGHT_LE * (cs * cl / dist2 * LIGHT_AREA / PI);\n"
    "        if (b + 1u == VERTICES) break;\n"
    "        /* the bounce: cosine-weighted, so the weight is the albedo */\n"
    "        d = about(n, ss_hemisphere_cosine(rnd2(pix, i, 2u + 3u * b)));\n"
    "        o = p + EPS * n;\n"
    "        beta *= h.albedo;\n"
    "        if (b >= 1u) { /* Russian roulette */\n"
    "            float keep = min(max(beta.x, max(beta.y, beta.z)), 0.95);\n"
    "            if (rnd1(pix, i, 3u + 3u * b) >= keep) break;\n"
    "            beta /= keep;\n"
    "        }\n"
    "    }\n"
    "    return L;\n"
    "}\n"
    "void main()\n"
    "{\n"
    "    uvec2 pix = gl_GlobalInvocationID.xy;\n"
    "    if (pix.x >= u_width || pix.y >= u_width) return;\n"
    "    vec3 sum = vec3(0.0);\n"
    "    for (uint k = 0u; k < u_count; ++k) sum += radiance(pix, u_first + k);\n"
    "    uint at = pix.y * u_width + pix.x;\n"
    "    if (u_accum != 0u) sum += image[at].rgb;\n"
    "    image[at] = vec4(sum, 0.0);\n"
    "}\n";

/* One shader: the kind's prelude at spp (NULL fn: PCG's, any spp) between the uniforms and the
   scene. */
static int build_program(ssgl_context *gl, const char *fn, uint32_t spp, unsigned int *prog)
{
    static char pre[2048];
    static char src[sizeof head + sizeof pre + sizeof body_scene + sizeof body_path];
    if (fn)
        snprintf(pre, sizeof pre, prelude_sampler, (unsigned)spp, fn, fn);
    else
        snprintf(pre, sizeof pre, "%s", prelude_pcg);
    snprintf(src, sizeof src, "%s%s%s%s", head, pre, body_scene, body_path);
    return ssgl_sampler_program(gl, src, prog);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* The image buffer: w * w vec4 (the RGB sums, a pad), on binding point 0. */
static int image_buffer(ssgl_context *gl, uint32_t w, unsigned int *buf)
{
    ptrdiff_t bytes = (ptrdiff_t)16 * w * w;
    gl->gl.GenBuffers(1, buf);
    gl->gl.BindBuffer(GP_SSBO, *buf);
    gl->gl.BufferData(GP_SSBO, bytes, NULL, GP_DYNAMIC_COPY);
    gl->gl.BindBufferRange(GP_SSBO, 0, *buf, 0, bytes);
    return gl->gl.GetError() == 0 ? SS_OK : SSGL_ERR_GL;
}

static void set_u(ssgl_context *gl, unsigned int prog, const char *name, uint32_t v)
{
    gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, name), v);
}

/* Renders spp samples a pixel of the program into the bound image buffer, GP_CHUNK samples a
   dispatch; groups: the work groups a side (the whole image, or 1 for the warm-up). Returns
   the wall time in seconds up to the end of a glFinish, or < 0 on a GL error. */
static double render(ssgl_context *gl, unsigned int prog, uint32_t spp, uint32_t seed,
                     uint32_t w, uint32_t groups)
{
    uint32_t first;
    double t0;
    gl->gl.UseProgram(prog);
    set_u(gl, prog, "u_spp", spp);
    set_u(gl, prog, "u_seed", seed);
    set_u(gl, prog, "u_width", w);
    t0 = now_s();
    for (first = 0; first < spp; first += GP_CHUNK) {
        set_u(gl, prog, "u_first", first);
        set_u(gl, prog, "u_count", spp - first < GP_CHUNK ? spp - first : GP_CHUNK);
        set_u(gl, prog, "u_accum", first > 0);
        gl->gl.DispatchCompute(groups, groups, 1u);
        gl->gl.MemoryBarrier(GP_SSBO_BARRIER | GP_UPDATE_BARRIER);
    }
    gl->gl.Finish();
    t0 = now_s() - t0;
    gl->gl.UseProgram(0);
    return gl->gl.GetError() == 0 ? t0 : -1.0;
}

/* The bound image buffer read back as w * w RGB radiance (the sums over spp samples). */
static int read_image(ssgl_context *gl, uint32_t w, uint32_t spp, float *rgb)
{
    size_t k, n = (size_t)w * w;
    const float *p = (const float *)gl->gl.MapBufferRange(GP_SSBO, 0, (ptrdiff_t)(16 * n),
                                                          GP_MAP_READ);
    if (!p) return SSGL_ERR_GL;
    for (k = 0; k < n; ++k) {
        rgb[3 * k] = p[4 * k] / (float)spp;
        rgb[3 * k + 1] = p[4 * k + 1] / (float)spp;
        rgb[3 * k + 2] = p[4 * k + 2] / (float)spp;
    }
    gl->gl.UnmapBuffer(GP_SSBO);
    return gl->gl.GetError() == 0 ? SS_OK : SSGL_ERR_GL;
}

/* examples/pathtrace.c's tone curve: clamp to [0,1], gamma 1/2.2 */
static double tonemap(double v)
{
    if (!(v > 0.0)) return 0.0;
    if (v >= 1.0) return 1.0;
    return pow(v, 1.0 / 2.2);
}

/* PSNR (tone-mapped) and RMSE (linear) of img against ref, n RGB pixels */
static void compare(const float *img, const float *ref, size_t n, double *psnr, double *rmse)
{
    double se = 0.0, sl = 0.0;
    size_t k;
    for (k = 0; k < 3 * n; ++k) {
        double e = tonemap(img[k]) - tonemap(ref[k]), l = (double)img[k] - ref[k];
        se += e * e;
        sl += l * l;
    }
    se /= 3.0 * (double)n;
    *psnr = se > 0.0 ? -10.0 * log10(se) : 999.0;
    *rmse = sqrt(sl / (3.0 * (double)n));
}

static void usage_exit(const char *msg)
{
    fprintf(stderr, "gpu_pathtrace: %s (%s)\n", msg, usage_line);
    exit(2);
}

static uint32_t number(const char *s, const char *what, uint32_t lo, uint32_t hi)
{
    char *end;
    unsigned long v;
    if (!s || !*s || *s == '-' || *s == '+' || *s == ' ') usage_exit(what);
    v = strtoul(s, &end, 0);
    if (*end || v < lo || v > hi) usage_exit(what);
    return (uint32_t)v;
}

/* The next comma-separated item of *list into item (cap bytes); 0 at the end. An empty item
   or one too long is a usage error (what). */
static int next_item(const char **list, char *item, size_t cap, const char *what)
{
    const char *s = *list, *e;
    size_t len;
    if (!*s) return 0;
    e = strchr(s, ',');
    len = e ? (size_t)(e - s) : strlen(s);
    if (len == 0 || len >= cap || (e && !e[1])) usage_exit(what);
    memcpy(item, s, len);
    item[len] = '\0';
    *list = e ? e + 1 : s + len;
    return 1;
}

/* Creates each missing component of dir (as mkdir -p); 0 when dir is not a directory then. */
static int make_dir(const char *dir)
{
    static char buf[4096];
    size_t k, len = strlen(dir);
    struct stat st;
    if (len == 0 || len >= sizeof buf) return 0;
    memcpy(buf, dir, len + 1);
    for (k = 1; k <= len; ++k)
        if (buf[k] == '/' || buf[k] == '\0') {
            char keep = buf[k];
            buf[k] = '\0';
            (void)mkdir(buf, 0777);
            buf[k] = keep;
        }
    return stat(dir, &st) == 0 && S_ISDIR(st.st_mode);
}

/* A variant: a kind of the GLSL sampler, a program per spp, or PCG (pcg = 1), one program
   (prog[0], for every spp). */
typedef struct variant {
    const char *name;
    ss_kind kind;
    int pcg;
    unsigned int prog[GP_MAX_SPP];
} variant;

/* Results: per variant and spp. */
typedef struct result {
    double psnr, rmse, frame_s;
} result;

static variant vars[GP_MAX_KINDS + 1];
static result res[GP_MAX_KINDS + 1][GP_MAX_SPP];
static ssgl_context gl; /* static: the context holds its info log (larger than a small frame) */

static void fail_gl(const char *what, int r)
{
    fprintf(stderr, "gpu_pathtrace: %s: %s (%s)\n", what, ssgl_strerror(r), ssgl_info_log(&gl));
}

int main(int argc, char **argv)
{
    const char *kinds_arg = "sobol,pmj02,cmj,jittered", *spp_arg = "16,64";
    const char *dir = "build/render/gpu", *list;
    static char item[64], path[4200], renderer[256];
    uint32_t spp[GP_MAX_SPP], nspp = 0, w = 128, ref_spp = 4096, seed = 1, repeat = 3;
    uint32_t nvar = 1, v, s, rep;
    float *ref = NULL, *img = NULL;
    unsigned char *tiles = NULL;
    unsigned int buf = 0;
    double t_start = now_s();
    FILE *csv;
    int i, r, platform = 0, status = 0;
    size_t npx;

    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--osmesa") == 0 || strcmp(a, "--egl") == 0) { /* no value */
            platform = a[2] == 'o' ? SSGL_OSMESA : SSGL_EGL;
#ifndef STRATSAMP_GL_OSMESA
            if (platform == SSGL_OSMESA) usage_exit("built without OSMesa");
#endif
#ifndef STRATSAMP_GL_EGL
            if (platform == SSGL_EGL) usage_exit("built without EGL");
#endif
            continue;
        }
        if (strcmp(a, "--kinds") && strcmp(a, "--spp") && strcmp(a, "--size") &&
            strcmp(a, "--ref-spp") && strcmp(a, "--seed") && strcmp(a, "--repeat") &&
            strcmp(a, "--out")) {
            fprintf(stderr, "gpu_pathtrace: unknown argument '%s' (%s)\n", a, usage_line);
            return 2;
        }
        if (!val) {
            fprintf(stderr, "gpu_pathtrace: %s takes a value (%s)\n", a, usage_line);
            return 2;
        }
        if (strcmp(a, "--kinds") == 0) {
            kinds_arg = val;
        } else if (strcmp(a, "--spp") == 0) {
            spp_arg = val;
        } else if (strcmp(a, "--size") == 0) {
            w = number(val, "--size takes 8 .. 1024", 8, 1024);
        } else if (strcmp(a, "--ref-spp") == 0) {
            ref_spp = number(val, "--ref-spp takes 16 .. 65536", 16, 65536);
        } else if (strcmp(a, "--seed") == 0) {
            seed = number(val, "--seed takes a 32-bit number", 0, 0xffffffffu);
        } else if (strcmp(a, "--repeat") == 0) {
            repeat = number(val, "--repeat takes 1 .. 100", 1, 100);
        } else { /* --out */
            if (!*val) usage_exit("--out takes a directory");
            dir = val;
        }
        ++i;
    }
    if (strlen(dir) > 4000) usage_exit("--out: the path is too long");
    list = spp_arg;
    if (!*list) usage_exit("--spp takes a list of 1 .. 4096");
    while (next_item(&list, item, sizeof item, "--spp takes a list of 1 .. 4096")) {
        if (nspp == GP_MAX_SPP) usage_exit("--spp takes at most 8 counts");
        spp[nspp] = number(item, "--spp takes a list of 1 .. 4096", 1, 4096);
        for (s = 0; s < nspp; ++s)
            if (spp[s] == spp[nspp]) usage_exit("--spp names a count twice");
        ++nspp;
    }
    /* the baseline first, then the kinds in the order given */
    vars[0].name = "pcg";
    vars[0].pcg = 1;
    list = kinds_arg;
    if (!*list) usage_exit("--kinds takes a list of kind names");
    while (next_item(&list, item, sizeof item, "--kinds takes a list of kind names")) {
        ss_kind kind;
        if (strcmp(item, "pcg") == 0) continue;
        if (ss_kind_from_name(item, &kind) != SS_OK) {
            fprintf(stderr, "gpu_pathtrace: unknown kind '%s' in --kinds (%s)\n", item, usage_line);
            return 2;
        }
        for (v = 1; v < nvar; ++v)
            if (vars[v].kind == kind) usage_exit("--kinds names a kind twice");
        if (nvar == GP_MAX_KINDS + 1) usage_exit("--kinds takes at most 16 kinds");
        for (s = 0; s < nspp; ++s) {
            r = ssgl_sampler_supported(kind, spp[s], 0);
            if (r < 0) {
                fprintf(stderr, "gpu_pathtrace: the GLSL sampler takes no %s at %u spp: %s%s\n",
                        ss_kind_name(kind), spp[s], ssgl_strerror(r),
                        r == SSGL_ERR_KIND ? " (no random access: ss_sampler on the CPU has it)"
                                           : "");
                return 2;
            }
        }
        vars[nvar].name = ss_kind_name(kind);
        vars[nvar].kind = kind;
        vars[nvar].pcg = 0;
        ++nvar;
    }

    if (!make_dir(dir)) {
        fprintf(stderr, "gpu_pathtrace: cannot create the directory %s\n", dir);
        return 1;
    }
    npx = (size_t)w * w;
    ref = (float *)malloc(sizeof(float) * 3 * npx);
    img = (float *)malloc(sizeof(float) * 3 * npx);
    tiles = (unsigned char *)malloc((size_t)3 * npx * (nvar + 1));
    if (!ref || !img || !tiles) {
        fprintf(stderr, "gpu_pathtrace: out of memory\n");
        free(ref), free(img), free(tiles);
        return 1;
    }

    r = SSGL_ERR_NO_CONTEXT;
#ifdef STRATSAMP_GL_OSMESA
    if (platform == SSGL_OSMESA) r = ssgl_init_osmesa(&gl);
#endif
#ifdef STRATSAMP_GL_EGL
    if (platform == SSGL_EGL) r = ssgl_init_egl(&gl);
#endif
    if (platform == 0) r = ssgl_init_headless(&gl);
    if (r == SS_OK && !gl.has_compute) r = SSGL_ERR_VERSION;
    for (v = 0; r == SS_OK && v < nvar; ++v)
        for (s = 0; r == SS_OK && s < (vars[v].pcg ? 1u : nspp); ++s)
            r = build_program(&gl, vars[v].pcg ? NULL : kind_fn[vars[v].kind], spp[s],
                              &vars[v].prog[s]);
    if (r == SS_OK) r = image_buffer(&gl, w, &buf);
    if (r < 0) {
        fail_gl("cannot make the GL context and programs", r);
        status = 1;
        goto done;
    }
    snprintf(renderer, sizeof renderer, "%s", (const char *)gl.gl.GetString(GP_RENDERER));
    printf("gpu_pathtrace: %u x %u pixels, %u path vertices, next-event estimation; reference: "
           "pcg at %u spp; on %s (GL %d.%d%s, %s)\n",
           w, w, 4u, ref_spp, renderer, gl.major, gl.minor, gl.es ? " ES" : "",
           gl.platform == SSGL_EGL ? "EGL" : "OSMesa");
    fflush(stdout);

    /* the reference */
    if (render(&gl, vars[0].prog[0], ref_spp, seed ^ GP_REF_SEED, w, (w + 7u) / 8u) < 0.0 ||
        read_image(&gl, w, ref_spp, ref) != SS_OK) {
        fail_gl("the reference", SSGL_ERR_GL);
        status = 1;
        goto done;
    }
    for (npx = 0; npx < 3 * (size_t)w * w; ++npx)
        tiles[(npx / (3u * w)) * 3u * w * (nvar + 1) + npx % (3u * w)] =
            (unsigned char)(tonemap(ref[npx]) * 255.0 + 0.5);
    npx = (size_t)w * w;

    /* every variant at every spp: a warm-up workgroup of each program, then the timed frames */
    for (v = 0; v < nvar; ++v) {
        for (s = 0; s < nspp; ++s) {
            unsigned int prog = vars[v].prog[vars[v].pcg ? 0u : s];
            double best = 1e30;
            size_t k;
            /* a new program's warm-up (PCG's one program: once) */
            if ((s == 0 || !vars[v].pcg) && render(&gl, prog, 1, seed, w, 1) < 0.0) {
                fail_gl(vars[v].name, SSGL_ERR_GL);
                status = 1;
                goto done;
            }
            for (rep = 0; rep < repeat; ++rep) {
                double t = render(&gl, prog, spp[s], seed, w, (w + 7u) / 8u);
                if (t < 0.0) {
                    fail_gl(vars[v].name, SSGL_ERR_GL);
                    status = 1;
                    goto done;
                }
                if (t < best) best = t;
            }
            if (read_image(&gl, w, spp[s], img) != SS_OK) {
                fail_gl(vars[v].name, SSGL_ERR_GL);
                status = 1;
                goto done;
            }
            res[v][s].frame_s = best;
            compare(img, ref, npx, &res[v][s].psnr, &res[v][s].rmse);
            if (s == 0)
                for (k = 0; k < 3 * npx; ++k)
                    tiles[(k / (3u * w)) * 3u * w * (nvar + 1) + (v + 1) * 3u * w + k % (3u * w)] =
                        (unsigned char)(tonemap(img[k]) * 255.0 + 0.5);
        }
    }

    printf("%-10s %6s %9s %10s %10s %9s\n", "kind", "spp", "PSNR dB", "RMSE", "frame ms",
           "/ pcg");
    snprintf(path, sizeof path, "%s/gpu_pathtrace.csv", dir);
    csv = fopen(path, "w");
    if (!csv) {
        fprintf(stderr, "gpu_pathtrace: cannot write %s\n", path);
        status = 1;
        goto done;
    }
    fprintf(csv, "kind,spp,psnr_db,rmse,frame_ms,time_ratio_pcg,size,ref_spp,renderer\n");
    for (s = 0; s < nspp; ++s)
        for (v = 0; v < nvar; ++v) {
            const result *x = &res[v][s];
            double ratio = x->frame_s / res[0][s].frame_s;
            printf("%-10s %6u %9.2f %10.6f %10.2f %9.2f\n", vars[v].name, spp[s], x->psnr,
                   x->rmse, 1e3 * x->frame_s, ratio);
            fprintf(csv, "%s,%u,%.3f,%.6f,%.3f,%.3f,%u,%u,\"%s\"\n", vars[v].name, spp[s],
                    x->psnr, x->rmse, 1e3 * x->frame_s, ratio, w, ref_spp, renderer);
        }
    if (fclose(csv) != 0) {
        fprintf(stderr, "gpu_pathtrace: cannot write %s\n", path);
        status = 1;
        goto done;
    }
    printf("wrote %s\n", path);
#ifdef GPU_PATHTRACE_PNG
    snprintf(path, sizeof path, "%s/gpu_pathtrace.png", dir);
    if (!stbi_write_png(path, (int)(w * (nvar + 1)), (int)w, 3, tiles,
                        (int)(3u * w * (nvar + 1)))) {
        fprintf(stderr, "gpu_pathtrace: cannot write %s\n", path);
        status = 1;
        goto done;
    }
    printf("wrote %s (the reference, then pcg", path);
    for (v = 1; v < nvar; ++v) printf(", %s", vars[v].name);
    printf(" at %u spp)\n", spp[0]);
#endif
    printf("total %.1f s\n", now_s() - t_start);

done:
    for (v = 0; v < nvar; ++v)
        for (s = 0; s < GP_MAX_SPP; ++s)
            if (vars[v].prog[s]) gl.gl.DeleteProgram(vars[v].prog[s]);
    if (buf) {
        gl.gl.BindBuffer(GP_SSBO, 0);
        gl.gl.DeleteBuffers(1, &buf);
    }
    ssgl_release(&gl);
    free(ref), free(img), free(tiles);
    return status;
}
