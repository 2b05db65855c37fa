/* glbench - the thesis's Table 2 (sampling time, CPU PJ against the GPU generator) for
   stratsamp_gl.h, on whatever GL context it gets.

   usage: glbench [--quick] [--kind pj|sobol|pmj02] [--egl] [--sampler | --no-sampler]

   Columns: n; CPU ms (ss_generate_u32, one thread); GPU fragment ms and GPU compute ms
   (ssgl_run bracketed by glFinish: the GPU work alone, buffers already allocated, no
   transfer); the same two with the readback into host memory (ssgl_read_u32) included.
   Each figure is the best of several runs (fewer at large n). The context: OSMesa (the
   default build, make glbench), or with --egl stratsamp_gl.h's headless EGL context on the
   real GPU (ssgl_init_egl; build with  cc -std=c99 -O2 -I. -DGLBENCH_EGL examples/glbench.c
   -lEGL -lOSMesa -lm , or as make glbench-egl does, for a machine without OSMesa or the EGL
   headers:  -DGLBENCH_EGL -DGLBENCH_NO_OSMESA -DSTRATSAMP_GL_DLOPEN ... -ldl -lm , which loads
   libEGL at run time: examples/gpu_table.sh). Any GL 4.3 context works: the table code below
   takes an initialised ssgl_context. The last
   column checks that both GPU paths give the CPU's bits at that n (seed 1); the exit status
   is 1 if any differs. Then the GLSL renderer sampler's table (sampler_table below; --sampler:
   that table alone, --no-sampler: without it). */
#if !defined(__unix__) && !defined(__unix) && !(defined(__APPLE__) && defined(__MACH__))
#error "examples/glbench.c needs POSIX (clock_gettime) and OSMesa or EGL: build it on Linux, macOS or Cygwin (ssgen, pathtrace and the tests also build for Windows)"
#endif
#define _POSIX_C_SOURCE 199309L
#define STRATSAMP_IMPLEMENTATION
#define STRATSAMP_GL_IMPLEMENTATION
#ifndef GLBENCH_NO_OSMESA
#define STRATSAMP_GL_OSMESA
#endif
#ifdef GLBENCH_EGL
#define STRATSAMP_GL_EGL
#endif
#include "stratsamp_gl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

/* Best time of reps runs of one GPU path; with_read includes the readback. Returns < 0 when
   the path fails (the code). */
static double time_gpu(ssgl_context *gl, ss_kind kind, uint32_t n, int path, int with_read,
                       int reps, uint32_t *xy, int *err)
{
    double best = 1e30;
    int k, r;
    *err = 0;
    r = ssgl_run(gl, kind, 1, 0, n, path); /* warm-up: compile, allocate */
    if (r > 0) r = ssgl_read_u32(gl, xy);
    if (r < 0) {
        *err = r;
        return -1.0;
    }
    for (k = 0; k < reps; ++k) {
        double t0, t1;
        ssgl_finish(gl);
        t0 = now_ms();
        r = ssgl_run(gl, kind, (uint32_t)k + 2u, 0, n, path);
        if (r > 0 && with_read) r = ssgl_read_u32(gl, xy);
        ssgl_finish(gl);
        t1 = now_ms();
        if (r < 0) {
            *err = r;
            return -1.0;
        }
        if (t1 - t0 < best) best = t1 - t0;
    }
    return best;
}

static double time_cpu(ss_kind kind, uint32_t n, int reps, uint32_t *xy)
{
    double best = 1e30;
    int k;
    for (k = 0; k < reps; ++k) {
        double t0 = now_ms(), t1;
        ss_generate_u32(kind, (uint32_t)k + 2u, n, xy);
        t1 = now_ms();
        if (t1 - t0 < best) best = t1 - t0;
    }
    return best;
}

static void cell(double ms, int err)
{
    if (err) printf(" %12s", "n/a");
    else printf(" %12.3f", ms);
}

/* ---- the GLSL renderer sampler (ssgl_sampler_glsl) ---------------------------------------- */

/* 2^22 (pixel, index, slot) tuples: 64 x 64 pixels x 64 spp x 16 slots, tuple t = slot t & 15
   of sample (t >> 4) & 63 of pixel ((t >> 10) & 63, t >> 16), one invocation each; each
   writes the xor of its two words (so that nothing is optimised away, and for the check). */
#define SB_LOG2 22u
static const char sb_shader[] =
    "layout(local_size_x = 64) in;\n"
    "layout(std430, binding = 0) writeonly buffer o_ { uint o[]; };\n"
    "uniform uint u_kind;\n"
    "uniform uint u_flags;\n"
    "void main()\n"
    "{\n"
    "    uint t = gl_GlobalInvocationID.y * 65536u + gl_GlobalInvocationID.x;\n"
    "    uvec2 u = ss_sample2u(u_kind, 64u, 7u, u_flags, uvec2((t >> 10) & 63u, t >> 16),\n"
    "                          (t >> 4) & 63u, t & 15u);\n"
    "    o[t] = u.x ^ u.y;\n"
    "}\n";

/* The same with the kind fixed at compile time: ss_sample2u_<fn>, %s the kind's fn */
static const char sb_shader_const[] =
    "layout(local_size_x = 64) in;\n"
    "layout(std430, binding = 0) writeonly buffer o_ { uint o[]; };\n"
    "uniform uint u_flags;\n"
    "void main()\n"
    "{\n"
    "    uint t = gl_GlobalInvocationID.y * 65536u + gl_GlobalInvocationID.x;\n"
    "    uvec2 u = ss_sample2u_%s(64u, 7u, u_flags, uvec2((t >> 10) & 63u, t >> 16),\n"
    "                          (t >> 4) & 63u, t & 15u);\n"
    "    o[t] = u.x ^ u.y;\n"
    "}\n";
#define SB_FN(kind, id, name, family, fn, access, order, out, limit) #fn,
static const char *const sb_fn[] = {SS_KIND_LIST(SB_FN)};

/* One dispatch of the 2^22 tuples bracketed by glFinish: milliseconds */
static double sb_dispatch(ssgl_context *gl)
{
    double t0;
    ssgl_finish(gl);
    t0 = now_ms();
    gl->gl.DispatchCompute(65536u / 64u, (1u << SB_LOG2) / 65536u, 1u);
    ssgl_finish(gl);
    return now_ms() - t0;
}

/* The CPU sampler through the same tuples in the same order (ss_get2u, one thread); seconds. */
static double sb_cpu(ss_kind kind, unsigned flags, uint32_t *ref)
{
    ss_sampler s;
    uint32_t t, u[2];
    double t0;
    if (ss_sampler_init(&s, kind, 64u, 7u, flags) != SS_OK) return -1.0;
    t0 = now_ms();
    for (t = 0; t < (1u << SB_LOG2); ++t) {
        if ((t & 15u) == 0) ss_start_pixel_sample(&s, (t >> 10) & 63u, t >> 16, (t >> 4) & 63u);
        ss_get2u(&s, u);
        ref[t] = u[0] ^ u[1];
    }
    t0 = now_ms() - t0;
    ss_sampler_release(&s);
    return t0 * 1e-3;
}

/* GLSL sampler throughput beside the CPU sampler's, per kind, in M 2D samples per second: the
   dispatch bracketed by glFinish (best of several), the CPU loop likewise; the GPU's words
   against the CPU's. Every kind the GLSL sampler takes (ssgl_sampler_supported), and with
   SS_SAMPLER_BLUE_NOISE where it takes the flag, the kind passed as a uniform (one program for
   all) and fixed at compile time (the kind's ss_sample2u_<fn>). Returns 1 if any differs. */
static int sampler_table(ssgl_context *gl, int quick)
{
    ss_kind kinds[2 * SS_KIND_COUNT];
    unsigned flags[2 * SS_KIND_COUNT];
    size_t bytes = 4u << SB_LOG2, j, nk = 0;
    uint32_t *ref = (uint32_t *)malloc(bytes);
    unsigned int prog = 0, buf = 0;
    int r, differ = 0, reps = quick ? 2 : 4, k;
    if (!ref) {
        fprintf(stderr, "glbench: out of memory\n");
        return 1;
    }
    for (k = 0; k < (int)SS_KIND_COUNT; ++k) {
        if (ssgl_sampler_supported((ss_kind)k, 64u, 0) != SS_OK) continue;
        kinds[nk] = (ss_kind)k;
        flags[nk++] = 0;
        if (ssgl_sampler_supported((ss_kind)k, 64u, SS_SAMPLER_BLUE_NOISE) == SS_OK) {
            kinds[nk] = (ss_kind)k;
            flags[nk++] = SS_SAMPLER_BLUE_NOISE;
        }
    }
    if (quick && nk > 3u) nk = 3u;
    r = ssgl_sampler_program(gl, sb_shader, &prog);
    if (r < 0) {
        printf("GLSL sampler: %s (%s)\n", ssgl_strerror(r), ssgl_info_log(gl));
        free(ref);
        return 1;
    }
    gl->gl.GenBuffers(1, &buf);
    gl->gl.BindBuffer(0x90D2u /* GL_SHADER_STORAGE_BUFFER */, buf);
    gl->gl.BufferData(0x90D2u, (ptrdiff_t)bytes, NULL, 0x88EAu /* GL_DYNAMIC_COPY */);
    gl->gl.BindBufferRange(0x90D2u, 0, buf, 0, (ptrdiff_t)bytes);
    gl->gl.UseProgram(prog);
    printf("\nGLSL sampler on %s (GL %d.%d%s%s): 2^22 (pixel, index, slot) tuples a dispatch (64 "
           "x 64 pixels x 64 spp x 16 slots, spp a literal), one invocation each; CPU: "
           "ss_get2u, one thread, "
           "same tuples; M 2D samples/s, best of %d\n",
           (const char *)gl->gl.GetString(0x1F01 /* GL_RENDERER */), gl->major, gl->minor,
           gl->es ? " ES" : "",
           gl->platform == SSGL_EGL ? ", EGL" : gl->platform == SSGL_OSMESA ? ", OSMesa" : "",
           reps);
    printf("%-12s %12s %12s %12s %10s %10s  %s\n", "kind", "GPU ms", "GPU Ms/s", "const. ms",
           "uniform/c.", "CPU Ms/s", "GPU bits = CPU bits (uniform, constant)");
    for (j = 0; j < nk; ++j) {
        double best = 1e30, cbest = 1e30, kbest = 1e30, n = (double)(1u << SB_LOG2);
        void *p;
        int same, same_c = 0;
        unsigned int cprog = 0;
        char csrc[sizeof sb_shader_const + 32], name[48];
        snprintf(name, sizeof name, "%s%s", ss_kind_name(kinds[j]), flags[j] ? "+bn" : "");
        gl->gl.UseProgram(prog);
        gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_kind"), (unsigned int)kinds[j]);
        gl->gl.Uniform1ui(gl->gl.GetUniformLocation(prog, "u_flags"), flags[j]);
        for (k = 0; k <= reps; ++k) { /* the first: warm-up */
            double t = sb_dispatch(gl), c;
            if (k > 0 && t < best) best = t;
            c = sb_cpu(kinds[j], flags[j], ref); /* interleaved with the GPU runs */
            if (k > 0 && c >= 0 && c < cbest) cbest = c;
        }
        gl->gl.MemoryBarrier(0x200u /* GL_BUFFER_UPDATE_BARRIER_BIT */);
        p = gl->gl.MapBufferRange(0x90D2u, 0, (ptrdiff_t)bytes, 1u /* GL_MAP_READ_BIT */);
        same = p && memcmp(p, ref, bytes) == 0;
        if (p) gl->gl.UnmapBuffer(0x90D2u);
        /* the kind as a constant: its own program */
        snprintf(csrc, sizeof csrc, sb_shader_const, sb_fn[kinds[j]]);
        if (ssgl_sampler_program(gl, csrc, &cprog) == SS_OK) {
            gl->gl.UseProgram(cprog);
            gl->gl.Uniform1ui(gl->gl.GetUniformLocation(cprog, "u_flags"), flags[j]);
            for (k = 0; k <= reps; ++k) {
                double t = sb_dispatch(gl);
                if (k > 0 && t < kbest) kbest = t;
            }
            gl->gl.MemoryBarrier(0x200u);
            p = gl->gl.MapBufferRange(0x90D2u, 0, (ptrdiff_t)bytes, 1u);
            same_c = p && memcmp(p, ref, bytes) == 0;
            if (p) gl->gl.UnmapBuffer(0x90D2u);
            gl->gl.UseProgram(0);
            gl->gl.DeleteProgram(cprog);
        } else {
            printf("GLSL sampler, %s as a constant: %s\n", name, ssgl_info_log(gl));
        }
        if (!same || !same_c) differ = 1;
        printf("%-12s %12.2f %12.1f %12.2f %10.2f %10.1f  %s, %s\n", name, best, n / (best * 1e3), kbest,
               best / kbest, n / (cbest * 1e6), same ? "same" : "DIFFERENT", same_c ? "same" : "DIFFERENT");
        fflush(stdout);
    }
    gl->gl.UseProgram(0);
    gl->gl.BindBuffer(0x90D2u, 0);
    gl->gl.DeleteBuffers(1, &buf);
    gl->gl.DeleteProgram(prog);
    r = (int)gl->gl.GetError();
    if (r != 0) {
        printf("GLSL sampler: GL error 0x%04x\n", (unsigned)r);
        differ = 1;
    }
    free(ref);
    return differ;
}

/* The table on an initialised context. */
static int table(ssgl_context *gl, ss_kind kind, int quick)
{
    static const uint32_t sizes[] = {16u, 64u, 256u, 1024u, 4096u, 16384u, 65536u, 262144u,
                                     1048576u, 4194304u};
    static const char *const names[] = {"16", "64", "256", "1024", "4096", "16K", "65.5K",
                                        "262K", "1M", "4.19M"};
    uint32_t *xy = (uint32_t *)malloc(8u * (size_t)4194304u);
    uint32_t *ref = (uint32_t *)malloc(8u * (size_t)4194304u);
    size_t j;
    int differ = 0;
    double t_all = now_ms();
    if (!xy || !ref) {
        fprintf(stderr, "glbench: out of memory\n");
        free(xy);
        free(ref);
        return 1;
    }
    printf("%s on %s (GL %d.%d%s%s), times in ms, best of several runs\n", ss_kind_name(kind),
           (const char *)gl->gl.GetString(0x1F01 /* GL_RENDERER */), gl->major, gl->minor,
           gl->es ? " ES" : "",
           gl->platform == SSGL_EGL ? ", EGL" : gl->platform == SSGL_OSMESA ? ", OSMesa" : "");
    printf("%8s %12s %12s %12s %12s %12s  %s\n", "n", "CPU", "GPU frag", "GPU compute",
           "frag+read", "comp+read", "GPU bits = CPU bits (frag, comp)");
    for (j = 0; j < sizeof sizes / sizeof sizes[0]; ++j) {
        uint32_t n = sizes[j];
        int reps = n <= 65536u ? (quick ? 5 : 20) : n <= 1048576u ? (quick ? 2 : 5)
                                                                 : (quick ? 1 : 3);
        int e1, e2, e3, e4;
        double c = time_cpu(kind, n, reps, xy);
        double f = time_gpu(gl, kind, n, SSGL_FRAGMENT, 0, reps, xy, &e1);
        double m = time_gpu(gl, kind, n, SSGL_COMPUTE, 0, reps, xy, &e2);
        double fr = time_gpu(gl, kind, n, SSGL_FRAGMENT, 1, reps, xy, &e3);
        double mr = time_gpu(gl, kind, n, SSGL_COMPUTE, 1, reps, xy, &e4);
        printf("%8s", names[j]);
        cell(c, 0);
        cell(f, e1);
        cell(m, e2);
        cell(fr, e3);
        cell(mr, e4);
        {
            int p, same[2];
            ss_generate_u32(kind, 1, n, ref);
            for (p = 0; p < 2; ++p) {
                int r = ssgl_run(gl, kind, 1, 0, n, p ? SSGL_COMPUTE : SSGL_FRAGMENT);
                if (r > 0) r = ssgl_read_u32(gl, xy);
                same[p] = r < 0 ? -1 : memcmp(xy, ref, 8u * (size_t)n) == 0;
                if (same[p] == 0) differ = 1;
            }
            printf("  %s, %s", same[0] < 0 ? "n/a" : same[0] ? "same" : "DIFFERENT",
                   same[1] < 0 ? "n/a" : same[1] ? "same" : "DIFFERENT");
        }
        printf("\n");
        fflush(stdout);
        if (e1 || e2) {
            int e = e1 ? e1 : e2;
            printf("   (%s: %s)\n", ssgl_strerror(e), ssgl_info_log(gl));
        }
    }
    printf("total %.1f s%s\n", (now_ms() - t_all) * 1e-3,
           differ ? "; GPU output DIFFERS from the CPU's" : "");
    free(xy);
    free(ref);
    return differ;
}

/* what: 1 the generator's table, 2 the GLSL sampler's, 3 both */
static int tables(ssgl_context *gl, ss_kind kind, int quick, int what)
{
    int r = 0;
    if (what & 1) r |= table(gl, kind, quick);
    if (what & 2) r |= sampler_table(gl, quick);
    return r;
}

#ifdef GLBENCH_EGL
/* stratsamp_gl.h's headless EGL context: a GPU through EGL_EXT_platform_device, no window and
   no display server */
static int egl_table(ss_kind kind, int quick, int what)
{
    ssgl_context gl;
    int r = ssgl_init_egl(&gl);
    if (r < 0) {
        fprintf(stderr, "glbench: %s (%s)\n", ssgl_strerror(r), ssgl_info_log(&gl));
        return 1;
    }
    r = tables(&gl, kind, quick, what);
    ssgl_release(&gl);
    return r;
}
#endif

int main(int argc, char **argv)
{
    ss_kind kind = SS_PJ;
    int quick = 0, egl = 0, what = 3, i, r;
    ssgl_context gl;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--quick") == 0) quick = 1;
        else if (strcmp(argv[i], "--egl") == 0) egl = 1;
        else if (strcmp(argv[i], "--sampler") == 0) what = 2;
        else if (strcmp(argv[i], "--no-sampler") == 0) what = 1;
        else if (strcmp(argv[i], "--kind") == 0 && i + 1 < argc) {
            if (ss_kind_from_name(argv[++i], &kind) != SS_OK) {
                fprintf(stderr, "glbench: unknown sampler '%s'\n", argv[i]);
                return 2;
            }
        } else {
            fprintf(stderr, "usage: glbench [--quick] [--kind pj|sobol|pmj02] [--egl] "
                            "[--sampler | --no-sampler]\n");
            return 2;
        }
    }
    if (egl) {
#ifdef GLBENCH_EGL
        return egl_table(kind, quick, what);
#else
        fprintf(stderr, "glbench: built without EGL (see the top comment)\n");
        return 2;
#endif
    }
#ifdef GLBENCH_NO_OSMESA
    (void)gl;
    (void)r;
    fprintf(stderr, "glbench: built without OSMesa: use --egl\n");
    return 2;
#else
    r = ssgl_init_osmesa(&gl);
    if (r < 0) {
        fprintf(stderr, "glbench: %s (%s)\n", ssgl_strerror(r), ssgl_info_log(&gl));
        return 1;
    }
    r = tables(&gl, kind, quick, what);
    ssgl_release(&gl);
    return r;
#endif
}
