/* stratsamp_gl.h - v0.1 - stratsamp on the GPU: the progressive generator and the renderer
   sampler in GLSL - public domain or MIT
   (see the end of stratsamp.h)

   The GPU computes the same 32-bit fixed-point points as the CPU, bit for bit: PJ
   (progressive jittered), Owen-scrambled Sobol and PMJ02. It uses the integer hash of
   stratsamp.h, ported to GLSL step by step, so there is no table of random numbers to upload
   (the thesis's own limitation, its section 3.6) and no float arithmetic anywhere on the way
   to an output bit.

   Do this:
      #define STRATSAMP_IMPLEMENTATION        (in one file, for stratsamp.h)
      #define STRATSAMP_GL_IMPLEMENTATION     (in one file, for this header)
      #include "stratsamp_gl.h"               (includes stratsamp.h itself)

   IN A MINUTE

      // 1. You have a current GL context (GL 3.3 core / GLES 3.0 for the fragment path,
      //    GL 4.3 / GLES 3.1 for the compute path) and its proc-address loader:
      ssgl_context gl;
      int r = ssgl_init(&gl, SDL_GL_GetProcAddress);   // void *(*)(const char *)
      if (r < 0) { fprintf(stderr, "%s\n", ssgl_strerror(r)); ... }
      //    (glfwGetProcAddress and eglGetProcAddress return a function pointer: wrap them in
      //     a function that memcpy's it into a void *:
      //       static void *load(const char *name) {
      //           GLFWglproc f = glfwGetProcAddress(name); void *p;
      //           memcpy(&p, &f, sizeof p); return p; }
      //     and pass load; ISO C has no cast between the two pointer kinds)

      // 2. Read points back, exactly what ss_generate_u32 / ss_generate give:
      r = ssgl_generate(&gl, SS_PJ, seed, n, xy_float, 0);          // or ssgl_generate_u32
      if (r < 0) fprintf(stderr, "%s\n%s", ssgl_strerror(r), ssgl_info_log(&gl));

      // 3. ... or keep them on the GPU for your renderer:
      ssgl_output out;
      r = ssgl_run(&gl, SS_SOBOL, seed, 0, n, SSGL_COMPUTE);   // any index range [first, +count)
      r = ssgl_take(&gl, &out);        // out.buffer: SSBO of uvec2 (point first + j at j)
                                       // (SSGL_FRAGMENT: out.texture, RG32UI, point i at texel
                                       //  (i % out.width, i / out.width))
      ... glDeleteBuffers(1, &out.buffer) or ssgl_output_delete(&gl, &out) when done
      ssgl_release(&gl);               // deletes the header's GL objects (context current)

      // 4. ... or draw the samples in your own shaders, with ss_sampler's bits (THE GLSL
      //    RENDERER SAMPLER below): ssgl_sampler_glsl() after your #version line, then
      //    vec2 u = ss_sample2f_pmj02(spp, seed, flags, pixel, index, slot);
      //    (the kind fixed: the fast way; ss_sample2f(kind, ...) takes it as a value)

      // Headless (tests, servers, ssgen --gl): no window, no display server (HEADLESS below)
      r = ssgl_init_egl(&gl);                              // or ssgl_init_osmesa, _headless
      r = ssgl_generate_egl(SS_PJ, seed, n, xy_float);     // or in one call

   THE TWO PATHS (flags: SSGL_FRAGMENT, SSGL_COMPUTE, or 0 = compute when the context has it)
      fragment  The thesis's generator (Chapter 3: parallel progressive jittered sampling on the
                GPU), level by level: two RG32UI textures of a fixed width W (4096, or
                GL_MAX_TEXTURE_SIZE if smaller) attached to framebuffers, ping-ponged. Pass k
                draws one triangle, viewported and scissored to the texels [0, min(4^(k+1), n));
                each fragment is one point: the points of the new level 4^k <= i < 4^(k+1) read
                their parent i mod 4^k from the previous level's texture, the older ones are
                copied. 1 + ceil(log4 n) passes, about 4n/3 fragments. GL 3.3 core or GLES 3.0.
                PMJ02 the same way with levels of 2^k (point 2^k + j reads the points
                j ^ t_x[k] and j ^ t_y[k] of the previous level); Sobol is one pass (it has
                random access). n <= W * max texture height (2^26 on most GPUs).
      compute   Random access, one invocation per point: PJ's point i is rebuilt from the root
                through its parent chain (drop the top base-4 digit of i, repeatedly), O(log i)
                per point (PMJ02 likewise through its xor chain, Sobol in O(1)), so any
                range [first, first + count) is one dispatch into a shader
                storage buffer (split into several only where the range is larger than
                GL_MAX_SHADER_STORAGE_BLOCK_SIZE allows). GL 4.3 or GLES 3.1.

   HEADLESS
      The header makes its own context where the program has none. Define before the
      implementation include:
      STRATSAMP_GL_OSMESA  ssgl_init_osmesa, ssgl_generate_osmesa; link -lOSMesa. A core 4.5,
                           else core 3.3, context drawing into a 1x1 buffer inside the struct.
                           (Mesa removed OSMesa in its 25.x series; Debian 12 has it.)
      STRATSAMP_GL_EGL     ssgl_init_egl, ssgl_generate_egl; link -lEGL. A display from
                           EGL_EXT_platform_device (the GPUs first, then software devices such
                           as Mesa's llvmpipe), else from EGL_MESA_platform_surfaceless; on it
                           desktop GL 4.3 core (what NVIDIA's driver and llvmpipe give), else
                           GLES 3.1, else GL 3.3 core or GLES 3.0 (the fragment path only),
                           current without a surface (EGL_KHR_surfaceless_context) or on a 1x1
                           pbuffer. It binds the EGL API (eglBindAPI) on the calling thread.
                           The display stays initialised after ssgl_release (EGL shares one per
                           device in a process) unless EGL counts references to it
                           (EGL_KHR_display_reference).
      both                 also ssgl_init_headless: OSMesa, else EGL.
      STRATSAMP_GL_DLOPEN  with either: load libOSMesa (STRATSAMP_GL_OSMESA_LIBS, default
                           "libOSMesa.so.8", "libOSMesa.so") and libEGL (STRATSAMP_GL_EGL_LIBS,
                           "libEGL.so.1", "libEGL.so") with dlopen at the init call instead of
                           linking them: no GL header and no GL library to build (link -ldl on
                           glibc before 2.34), nothing GL mapped until then. POSIX only. The
                           library stays loaded until the process ends.
      Each init makes its context current on the calling thread (replacing the one there) and
      fills ctx->platform; ssgl_release destroys it. Without a context of the versions above
      it returns SSGL_ERR_VERSION with the GL_VERSION found in the log ("2.1 Mesa ..."); without
      library, display or context SSGL_ERR_NO_CONTEXT, the log saying which step failed.

   BIT IDENTITY
      u32 output is exactly ss_generate_u32(kind, seed, n) (tests/test_gl.c checks pj, sobol
      and pmj02 at n = 1, 16, 1000, 65536, 2^20 for three seeds on both paths, index ranges,
      and indices near 2^31 against ss_pj_at / ss_pmj02_at). Float output is made on the host by
      the CPU's rounding, (u >> 8) * 2^-24, so it equals ss_generate too. The GLSL below uses
      only 32-bit unsigned integer arithmetic, which GLSL defines modulo 2^32 like C.

   ERRORS
      Negative codes, distinct from the core's: SSGL_ERR_* below, plus the core's SS_ERR_NULL,
      SS_ERR_COUNT, SS_ERR_TOO_LARGE, SS_ERR_KIND, SS_ERR_ARG for bad arguments. ssgl_strerror
      names both. A shader compile or link failure keeps the GL info log in the context
      (ssgl_info_log). With SSGL_CPU_FALLBACK in flags, ssgl_generate and ssgl_generate_u32
      compute on the CPU instead when the GPU cannot (no context, old GL, unsupported kind, a
      GL failure) and set ctx->used_cpu; never otherwise.

   GL STATE
      Calls may change, and then leave: framebuffer 0, program 0, vertex array 0, texture 0 on
      unit 0 (GL_TEXTURE0 active), buffer 0 on GL_SHADER_STORAGE_BUFFER and
      GL_PIXEL_PACK_BUFFER, the header's buffer on shader storage binding point 0, the pack
      alignment 4 and row length 0, GL_SCISSOR_TEST, GL_DEPTH_TEST, GL_STENCIL_TEST,
      GL_CULL_FACE, GL_BLEND and GL_RASTERIZER_DISCARD disabled, and the viewport. Save what
      you need around them.
      The context struct holds the GL function pointers: no global state; one ssgl_context per
      GL context, used from the thread where that context is current. Do not copy or move an
      ssgl_context made by ssgl_init_osmesa (OSMesa draws into a buffer inside it).

   OPTIONS
      STRATSAMP_GL_OSMESA   ssgl_init_osmesa and ssgl_generate_osmesa (include <GL/osmesa.h>)
      STRATSAMP_GL_EGL      ssgl_init_egl and ssgl_generate_egl (include <EGL/egl.h>)
      STRATSAMP_GL_DLOPEN   load libOSMesa / libEGL at run time (HEADLESS above)
      STRATSAMP_GL_STATIC   every function static (unused ones draw no warning)
      SSGLDEF               linkage of the public functions
      SSGL_TEST_HOOK        for tests/test_gl.c only (see the implementation)
*/

#ifndef STRATSAMP_GL_H
#define STRATSAMP_GL_H

#include "stratsamp.h"
#include <stddef.h>
#include <stdint.h>

#ifndef SSGLDEF
#ifdef STRATSAMP_GL_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define SSGLDEF static __attribute__((unused)) /* a private copy need not use every function */
#else
#define SSGLDEF static
#endif
#else
#define SSGLDEF extern
#endif
#endif

#ifdef _WIN32
#define SSGL__APIENTRY __stdcall
#else
#define SSGL__APIENTRY
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Flags. */
enum {
    SSGL_AUTO = 0,        /* compute when the context has GL 4.3 / GLES 3.1, else fragment */
    SSGL_FRAGMENT = 1,    /* the level-by-level fragment path (GL 3.3 / GLES 3.0) */
    SSGL_COMPUTE = 2,     /* the random-access compute path (GL 4.3 / GLES 3.1) */
    SSGL_CPU_FALLBACK = 4 /* ssgl_generate*: compute on the CPU when the GPU cannot */
};

/* Error codes (the core's SS_ERR_* are -1 .. -8; these start at -101). */
typedef enum ssgl_result {
    SSGL_ERR_NO_CONTEXT = -101,  /* no current GL context (or no headless one was made) */
    SSGL_ERR_VERSION = -102,     /* GL too old: fragment needs 3.3 / ES 3.0, compute 4.3 / ES 3.1 */
    SSGL_ERR_LOAD = -103,        /* the loader gave no address for a GL function needed */
    SSGL_ERR_COMPILE = -104,     /* a shader did not compile: ssgl_info_log has the log */
    SSGL_ERR_LINK = -105,        /* a program did not link: ssgl_info_log has the log */
    SSGL_ERR_GL_NOMEM = -106,    /* GL_OUT_OF_MEMORY */
    SSGL_ERR_KIND = -107,        /* no GPU generator (pj, sobol, pmj02 have) or GLSL sampler */
    SSGL_ERR_FRAMEBUFFER = -108, /* the RG32UI framebuffer is not complete on this GPU */
    SSGL_ERR_GL = -109,          /* another GL error (ssgl_info_log names it) */
    SSGL_ERR_NO_RESULT = -110    /* ssgl_read / ssgl_take with no ssgl_run result to give */
} ssgl_result;

/* ssgl_sampler_budget's flags beside the sampler's (SS_SAMPLER_BLUE_NOISE): how the shader
   calls the gets. */
enum {
    SSGL_SPP_CONSTANT = 0x100, /* spp is a compile-time constant there (a literal, a const) */
    SSGL_KIND_FIXED = 0x200    /* the kind is fixed (ss_sample2u_<fn>, or the SS_<KIND> constant) */
};
/* ssgl_sampler_budget: the gets take no loop iteration; only the caller's own loops count */
#define SSGL_NO_LIMIT 0xffffffffu

/* ssgl_context.platform: the headless context the struct made and owns. */
enum { SSGL_OSMESA = 1, SSGL_EGL = 2 };

typedef void *(*ssgl_loadfn)(const char *name);

/* The GL entry points the header uses, as one list: X(return type, name without gl, args). */
#define SSGL__GL_FUNCS(X)                                                                    \
    X(const unsigned char *, GetString, (unsigned int name))                                 \
    X(unsigned int, GetError, (void))                                                        \
    X(void, GetIntegerv, (unsigned int pname, int *data))                                    \
    X(void, Enable, (unsigned int cap))                                                      \
    X(void, Disable, (unsigned int cap))                                                     \
    X(void, Viewport, (int x, int y, int w, int h))                                          \
    X(void, Scissor, (int x, int y, int w, int h))                                           \
    X(void, Finish, (void))                                                                  \
    X(void, PixelStorei, (unsigned int pname, int param))                                    \
    X(void, ReadPixels, (int x, int y, int w, int h, unsigned int f, unsigned int t, void *p)) \
    X(void, ReadBuffer, (unsigned int src))                                                  \
    X(void, DrawArrays, (unsigned int mode, int first, int count))                           \
    X(void, GenTextures, (int n, unsigned int *t))                                           \
    X(void, DeleteTextures, (int n, const unsigned int *t))                                  \
    X(void, BindTexture, (unsigned int target, unsigned int t))                              \
    X(void, ActiveTexture, (unsigned int unit))                                              \
    X(void, TexImage2D, (unsigned int target, int level, int ifmt, int w, int h, int border, \
                         unsigned int fmt, unsigned int type, const void *data))             \
    X(void, TexParameteri, (unsigned int target, unsigned int pname, int param))             \
    X(void, GenFramebuffers, (int n, unsigned int *f))                                       \
    X(void, DeleteFramebuffers, (int n, const unsigned int *f))                              \
    X(void, BindFramebuffer, (unsigned int target, unsigned int f))                          \
    X(void, FramebufferTexture2D, (unsigned int target, unsigned int att, unsigned int tt,   \
                                   unsigned int t, int level))                               \
    X(unsigned int, CheckFramebufferStatus, (unsigned int target))                           \
    X(void, GenVertexArrays, (int n, unsigned int *a))                                       \
    X(void, DeleteVertexArrays, (int n, const unsigned int *a))                              \
    X(void, BindVertexArray, (unsigned int a))                                               \
    X(unsigned int, CreateShader, (unsigned int type))                                       \
    X(void, ShaderSource, (unsigned int s, int n, const char *const *src, const int *len))   \
    X(void, CompileShader, (unsigned int s))                                                 \
    X(void, GetShaderiv, (unsigned int s, unsigned int pname, int *v))                       \
    X(void, GetShaderInfoLog, (unsigned int s, int size, int *len, char *log))               \
    X(void, DeleteShader, (unsigned int s))                                                  \
    X(unsigned int, CreateProgram, (void))                                                   \
    X(void, AttachShader, (unsigned int p, unsigned int s))                                  \
    X(void, LinkProgram, (unsigned int p))                                                   \
    X(void, GetProgramiv, (unsigned int p, unsigned int pname, int *v))                      \
    X(void, GetProgramInfoLog, (unsigned int p, int size, int *len, char *log))              \
    X(void, DeleteProgram, (unsigned int p))                                                 \
    X(void, UseProgram, (unsigned int p))                                                    \
    X(int, GetUniformLocation, (unsigned int p, const char *name))                           \
    X(void, Uniform1i, (int loc, int v))                                                     \
    X(void, Uniform1ui, (int loc, unsigned int v))                                           \
    X(void, GenBuffers, (int n, unsigned int *b))                                            \
    X(void, DeleteBuffers, (int n, const unsigned int *b))                                   \
    X(void, BindBuffer, (unsigned int target, unsigned int b))                               \
    X(void, BufferData, (unsigned int target, ptrdiff_t size, const void *d, unsigned int u)) \
    X(void *, MapBufferRange, (unsigned int target, ptrdiff_t off, ptrdiff_t len,            \
                               unsigned int access))                                         \
    X(unsigned char, UnmapBuffer, (unsigned int target))                                     \
    X(void, BindBufferRange, (unsigned int target, unsigned int index, unsigned int b,      \
                              ptrdiff_t off, ptrdiff_t size))                                \
    X(void, GetIntegeri_v, (unsigned int pname, unsigned int index, int *data))

/* Only the compute path needs these (GL 4.3 / GLES 3.1). */
#define SSGL__GL_FUNCS_COMPUTE(X)                                                            \
    X(void, DispatchCompute, (unsigned int gx, unsigned int gy, unsigned int gz))            \
    X(void, MemoryBarrier, (unsigned int bits))

/* The GL functions a context holds (ctx.gl), loaded through the caller's loader or by
   ssgl_init_osmesa / ssgl_init_egl: every one named in SSGL__GL_FUNCS and
   SSGL__GL_FUNCS_COMPUTE above, a member of the GL name less its "gl" (ctx.gl.DispatchCompute
   is glDispatchCompute), the same arguments with GL's types spelled as C's (unsigned int for
   GLuint and GLenum, int for GLint and GLsizei, ptrdiff_t for GLsizeiptr and GLintptr). A
   renderer may call GL through it and need no loader of its own. What it must bring itself:
   the GL constants (GL_SHADER_STORAGE_BUFFER = 0x90D2 and the like, from <GL/glext.h> or its
   own), and any function outside the list (image load/store, uniform buffers, queries,
   textures beyond 2D): load those with its loader, or ssgl_init's loader, once more. */
#define SSGL__MEMBER(ret, name, args) ret(SSGL__APIENTRY *name) args;
typedef struct ssgl_gl {
    SSGL__GL_FUNCS(SSGL__MEMBER)
    SSGL__GL_FUNCS_COMPUTE(SSGL__MEMBER)
} ssgl_gl;
#undef SSGL__MEMBER

#define SSGL__NPROG 7 /* {fragment, compute} x {pj, sobol, pmj02}, the GLSL sampler's */

/* Caller-owned; fill with ssgl_init, ssgl_init_osmesa, ssgl_init_egl or ssgl_init_headless.
   Fields are readable; the ones ending in a double underscore name are private. */
typedef struct ssgl_context {
    ssgl_gl gl;              /* the GL functions (ssgl_gl), loaded through the caller's loader */
    int major, minor, es;    /* context version; es = 1 for OpenGL ES */
    int has_fragment;        /* GL 3.3 / GLES 3.0 */
    int has_compute;         /* GL 4.3 / GLES 3.1 and its functions loaded */
    int max_texture;         /* GL_MAX_TEXTURE_SIZE */
    int max_ssbo;            /* GL_MAX_SHADER_STORAGE_BLOCK_SIZE (0 without compute) */
    int ssbo_align;          /* GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT */
    uint32_t width;          /* texture width W of the fragment path */
    int used_cpu;            /* 1 when the last ssgl_generate* fell back to the CPU */
    char log[2048];          /* the last error's explanation or GL info log */
    int platform;            /* SSGL_OSMESA or SSGL_EGL: the headless context ssgl_init_osmesa,
                                ssgl_init_egl or ssgl_init_headless made (and ssgl_release
                                destroys); 0 for the caller's context */
    /* private */
    unsigned int prog__[SSGL__NPROG];
    unsigned int vao__;
    unsigned int tex__[2], fbo__[2];
    uint32_t tex_rows__;
    unsigned int ssbo__;
    size_t ssbo_bytes__;
    int last_path__;         /* 0 none, SSGL_FRAGMENT, SSGL_COMPUTE */
    int last_tex__;          /* which texture holds the fragment result */
    uint32_t last_first__, last_count__;
    void *lib__;             /* libOSMesa or libEGL, loaded at run time (STRATSAMP_GL_DLOPEN) */
    void *plat__[3];         /* OSMesa: its context; EGL: display, context, surface */
    int plat_ref__;          /* 1: the EGL display counts references (terminate it on release) */
    unsigned char pbuf__[16];
} ssgl_context;

/* A result left on the GPU; the caller owns the object (delete it with ssgl_output_delete
   or glDeleteTextures / glDeleteBuffers). */
typedef struct ssgl_output {
    unsigned int texture;    /* fragment path: GL_RG32UI texture, width x height texels;
                                point i (0 <= i < first + count) at texel (i % width, i / width) */
    unsigned int buffer;     /* compute path: GL_SHADER_STORAGE_BUFFER of count uvec2,
                                point first + j at element j */
    uint32_t width, height;  /* texture size (0 for a buffer) */
    uint32_t first, count;   /* the index range asked for */
} ssgl_output;

/* Loads the GL functions through load (GL context current) and checks the version. Returns
   SS_OK, SSGL_ERR_NO_CONTEXT, SSGL_ERR_VERSION or SSGL_ERR_LOAD. */
SSGLDEF int ssgl_init(ssgl_context *ctx, ssgl_loadfn load);
/* Deletes the GL objects the context made (its GL context current), and the headless context
   if ssgl_init_osmesa / _egl / _headless made one. The struct may then be initialised again. */
SSGLDEF void ssgl_release(ssgl_context *ctx);

/* 1 when ssgl_run can make kind on path (SSGL_FRAGMENT or SSGL_COMPUTE; SSGL_AUTO: either). */
SSGLDEF int ssgl_supports(const ssgl_context *ctx, ss_kind kind, int path);

/* Computes points [first, first + count) of kind / seed on the GPU and keeps them there (the
   sequences have no n: point i is the same for every set size). flags: path (SSGL_FRAGMENT,
   SSGL_COMPUTE or 0). Returns count or a negative code; after a failure there is no result to
   read or take. */
SSGLDEF int ssgl_run(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t first,
                     uint32_t count, int flags);
/* Reads the last run's 2 * count words (x0, y0, x1, ...) back: u32, or floats rounded as
   ss_generate does. Returns count or a negative code. */
SSGLDEF int ssgl_read_u32(ssgl_context *ctx, uint32_t *xy);
SSGLDEF int ssgl_read(ssgl_context *ctx, float *xy);
/* Hands the last run's texture or buffer to the caller (the context makes a new one next
   time). Returns SS_OK or SSGL_ERR_NO_RESULT. */
SSGLDEF int ssgl_take(ssgl_context *ctx, ssgl_output *out);
SSGLDEF void ssgl_output_delete(ssgl_context *ctx, ssgl_output *out);
/* glFinish, for timing. */
SSGLDEF void ssgl_finish(ssgl_context *ctx);

/* ssgl_run (0, n) then ssgl_read: exactly ss_generate_u32 / ss_generate (kind, seed, n).
   ctx may be NULL only with SSGL_CPU_FALLBACK. */
SSGLDEF int ssgl_generate_u32(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t n,
                              uint32_t *xy, int flags);
SSGLDEF int ssgl_generate(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t n,
                          float *xy, int flags);

SSGLDEF const char *ssgl_strerror(int code);
/* The last error's details: the GL info log of a failed compile or link, and so on. */
SSGLDEF const char *ssgl_info_log(const ssgl_context *ctx);

/* 1 when the header has a GPU generator for kind (pj, sobol, pmj02), whatever the context. */
SSGLDEF int ssgl_has_generator(ss_kind kind);

/* Headless contexts (see HEADLESS above). Each init makes its own GL context current on the
   calling thread and initialises ctx on it; ssgl_release destroys it. They return SS_OK,
   SSGL_ERR_NO_CONTEXT (no library, no display, no context: ssgl_info_log says which),
   SSGL_ERR_VERSION (the newest GL there is below 3.3 / GLES 3.0: the log names it) or an
   ssgl_init code. The one-call forms: a context, ssgl_generate with SSGL_AUTO, release. */
#ifdef STRATSAMP_GL_OSMESA
SSGLDEF int ssgl_init_osmesa(ssgl_context *ctx);
SSGLDEF int ssgl_generate_osmesa(ss_kind kind, uint32_t seed, uint32_t n, float *xy);
#endif
#ifdef STRATSAMP_GL_EGL
SSGLDEF int ssgl_init_egl(ssgl_context *ctx);
SSGLDEF int ssgl_generate_egl(ss_kind kind, uint32_t seed, uint32_t n, float *xy);
#endif
#if defined(STRATSAMP_GL_OSMESA) || defined(STRATSAMP_GL_EGL)
/* OSMesa if the build has it and it works, else EGL; on failure the log has both reasons. */
SSGLDEF int ssgl_init_headless(ssgl_context *ctx);
#endif

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_GL_H */

/* =============================================================================================
   THE GLSL RENDERER SAMPLER: stratsamp.h's ss_sampler inside your own shaders

   A GPU renderer draws its samples in its own shaders, per pixel, per sample, per dimension.
   ssgl_sampler_glsl() returns GLSL source (no #version line: put it after yours) declaring

       uvec2 ss_sample2u(uint kind, uint spp, uint seed, uint flags, uvec2 pixel, uint index,
                         uint slot);
       vec2  ss_sample2f(... the same ...);  // the top 24 bits of each word times 2^-24, < 1.0
       uint  ss_sample1u(... the same ...);  // the slot as one coordinate, as ss_get1u
       float ss_sample1f(... the same ...);  // its float, as ss_get1f
       ss_sample2u_<fn>(spp, seed, flags, pixel, index, slot), and _2f, _1u, _1f: the same
                                             // with the kind fixed (fn: SS_KIND_LIST's, the
                                             // kind's name for these: random, jittered,
                                             // nrooks, cmj, halton, hammersley, sobol, pj,
                                             // pmj02; ss_sample2f_sobol): the fast way (below)
       vec2 ss_disk_concentric(vec2 u); vec3 ss_hemisphere_cosine(vec2 u);
       vec3 ss_hemisphere_uniform(vec2 u); vec3 ss_sphere_uniform(vec2 u);
       vec2 ss_triangle_uniform(vec2 u);     // the warps, as stratsamp.h's float ones (within
                                             // 2e-6 of the CPU's values: GLSL's sqrt and
                                             // the GPU's rounding; tests/test_gl.c checks)

   with the CPU sampler's bits: ss_sample2u(kind, spp, seed, flags, pixel, index, slot) is what
   ss_get2u gives at its slot-th call (slot 0 the first) after ss_sampler_init(&s, kind, spp,
   seed, flags) and ss_start_pixel_sample(&s, pixel.x, pixel.y, index), for every kind with
   random access and both flag settings (0 and SS_SAMPLER_BLUE_NOISE), and ss_sample1u what
   ss_get1u gives at that call; the floats are the floats of ss_get2f / ss_get1f. The source
   defines every kind's constant SS_<KIND> (its ss_kind value, from SS_KIND_LIST) and
   SS_SAMPLER_BLUE_NOISE (1), functions named ssi_* (keep the
   names free), and sets the default precision of int and float to highp for the code after
   it (GLSL ES; desktop GLSL ignores precision). Every sample is computed from the arguments
   alone with 32-bit integer operations (the grid, the cell bounds on the 2^-24 grid, the
   divisors, the permutations' masks, Halton's placement: umulExtended and exact long
   division, no 64-bit integers, no float on the way to a bit): no table to bind, no texture,
   no buffer; any stage of GLSL 4.30 or GLSL ES 3.10 can call it, in any order of slots.
   Arguments ss_sampler_init refuses, and the kinds without random access, give uvec2(0) (as
   a failed CPU sampler does): check them on the host with ssgl_sampler_supported.

       // host: if (ssgl_sampler_supported(SS_PMJ02, spp, flags) != SS_OK) use the CPU sampler
       // shader, after the sampler source (ssgl_sampler_program puts it there for you):
       const uint SPP = 64u; // a constant: the gets keep no loop (Loops); a uniform works too
       for (uint i = 0u; i < SPP; ++i) {
           vec2 film = ss_sample2f_pmj02(SPP, u_seed, u_flags, pix, i, 0u);
           vec3 dir = ss_hemisphere_cosine(ss_sample2f_pmj02(SPP, u_seed, u_flags, pix, i, 1u));
           float pick = ss_sample1f_pmj02(SPP, u_seed, u_flags, pix, i, 2u);
           ...
       }

   The kind fixed at compile time (the _<fn> entry points, or ss_sample2f(SS_PMJ02, ...) with
   the constant) lets the compiler keep only that kind's code; a kind in a uniform keeps every
   kind's and pays for it (make bench's GPU table: both). Choose the shader per kind on the
   host when the kind is a user's choice.

   Loops: every other loop of the sampler has a fixed count the compiler unrolls (Halton's 15
   digits, PJ's 16, PMJ02's matrix product, the long divisions, the square root), and what
   depends on the data, the cycle walks of the slots' index orders and of the permutations
   (N-rooks, CMJ, the 1D strata) and jittered's grid search (the largest divisor of spp not
   above sqrt(spp)), is one loop a get (ss_sample2u or ss_sample1u call): once when every
   walk ends at its first step (at spp = 2^m; CMJ's 2D gets at 4^k, 2 and 8), else up to
   2^m - spp + 1 times and more (m = ceil(log2 spp); e.g. 65536 at spp = 65537), as on the
   CPU. Random with the kind fixed (ss_sample2u_random ...) has no loop at all. Mesa's
   llvmpipe (22.x) ends the loops of a shader invocation after 65535 iterations in all, yours
   included, and counts a loop its code passes even where no lane takes it: there an
   invocation whose gets plus its own loops' iterations exceed ssgl_sampler_budget(kind, spp,
   flags) may get other bits, with no error: at spp = 2^m about 65000, e.g. 1600 samples of
   16 slots, each slot a 2D and a 1D get, in a loop of two iterations a sample; at spp = 257,
   255 gets (CMJ's 241). The budget bounds the longest walk each get may take; most frames
   take fewer iterations, but no smaller figure is safe for every seed. llvmpipe runs a few
   invocations as one (8 with 256-bit vectors): their loops count as the one that iterates
   most. GPUs have no such limit.

   A whole frame in one invocation: make spp a compile-time constant (const uint SPP = 4096u;
   ss_sample2f_pmj02(SPP, ...)). Where every walk then ends at its first step the compiler
   drops the loop, and the gets count no iteration at all: with the kind fixed at spp = 2^m
   (CMJ's 2D gets at 4^k, 2 and 8), with the kind in a uniform at spp = 4^k, 2 and 8 (its
   code keeps CMJ's). So 4096 samples x 16 slots of every kind in one invocation give the
   CPU's bits on llvmpipe (tests/test_gl.c checks every kind, fixed and in a uniform, at
   spp 4096, and 2D and 1D gets of every kind fixed at 2048). ssgl_sampler_budget with
   SSGL_SPP_CONSTANT (and SSGL_KIND_FIXED) says which (SSGL_NO_LIMIT). Elsewhere split such
   a frame over several invocations or dispatches. A constant spp is faster too, the walks
   and the divisions by spp folded (examples/gpu_pathtrace.c compiles a program per spp;
   make bench's GPU table passes spp as a literal).

   Cost per 2D sample: what the CPU sampler does per slot without its caches: the pixel seed
   and the slot's keys (about 10 hashes), the slot's index order, then the kind: random,
   Sobol, PMJ02 (its digital form, as the CPU sampler's) and blue noise a few hashes; PJ 16
   digits of a few hashes; jittered, N-rooks, CMJ, Hammersley 5 to 10 32-bit divisions for
   the cell bounds, and jittered's grid the search of ss_jittered_grid (one step for squares
   and most counts, up to sqrt(spp) for primes); Halton about 25 hashes.
   examples/glbench.c measures it (make bench), examples/gpu_integrate.c uses it.

   ssgl_sampler_supported: SS_OK when ss_sampler_init accepts (kind, spp, flags) and the GLSL
     side has the kind; else the error ss_sampler_init gives (SS_ERR_KIND, SS_ERR_DISABLED,
     SS_ERR_COUNT, SS_ERR_TOO_LARGE, SS_ERR_ARG, SS_ERR_UNSUPPORTED), or SSGL_ERR_KIND for a
     kind without random access (mj, pmj, poisson, bridson, dartstrat and the other batch-only
     kinds: the CPU sampler makes their patterns whole and keeps them). Needs no context.
   ssgl_sampler_budget: how many gets (ss_sample2u, ss_sample1u and their forms) one shader
     invocation may take on an implementation that ends its loops after 65535 iterations
     (llvmpipe), counting each iteration of the caller's own loops as one get: 65471 / the
     most iterations a get's loop may take for (kind, spp, flags) (the walks' longest chain:
     2^m - spp + 1, for CMJ plus its columns' and bands', for jittered at least the grid
     search's steps; 64 left to the compiler), so 65471 at spp = 2^m, for random and for blue
     noise; 0 where ssgl_sampler_supported refuses. flags may add how the shader calls them:
     SSGL_KIND_FIXED (an entry point of the kind, or its constant; without it the figure holds
     for the kind in a uniform too), SSGL_SPP_CONSTANT (spp a compile-time constant). It is
     SSGL_NO_LIMIT where the gets then have no loop: random fixed; with SSGL_SPP_CONSTANT
     spp = 2^m fixed (CMJ: 4^k, 2, 8) and spp = 4^k, 2, 8 in a uniform; the caller's own
     loops still count, 65471 of them. Needs no context.
   ssgl_sampler_program: compiles and links a compute shader made of the context's version
     line (#version 430 core, or 310 es on GLES), your #extension lines (hoisted: GLSL wants
     them before any code, and the sampler is code), the sampler, a "#line 1" and your source
     (without a #version line; each hoisted #extension line left blank there, so the driver's
     messages give your own line numbers). Your source declares the rest: its local_size,
     its buffers and bindings, its uniforms, main. At most 16 #extension lines (SS_ERR_ARG past). SS_OK and *program (yours: glDeleteProgram it), or SSGL_ERR_VERSION
     without compute shaders, SSGL_ERR_COMPILE / SSGL_ERR_LINK with the driver's log in
     ssgl_info_log(ctx), SSGL_ERR_NO_CONTEXT before ssgl_init, SS_ERR_NULL.
   ssgl_sampler_eval: out[2j], out[2j + 1] = ss_sample2u(kind, spp, seed, flags, (query[4j],
     query[4j + 1]), query[4j + 2], query[4j + 3]) for j < count (pixel x, y, index, slot),
     by one compute dispatch (a few where a binding would be too large) and a readback: to
     check a GPU against the CPU sampler (tests/test_gl.c does). Returns count, or the error
     of ssgl_sampler_supported, of ssgl_sampler_program, SS_ERR_NULL, SS_ERR_COUNT (0),
     SS_ERR_TOO_LARGE (count > 2^26), a GL error. It leaves the GL state as ssgl_run does,
     shader storage binding points 0 and 1 empty.
   ============================================================================================ */
#ifndef STRATSAMP_GL_SAMPLER_H
#define STRATSAMP_GL_SAMPLER_H

#ifdef __cplusplus
extern "C" {
#endif

SSGLDEF const char *ssgl_sampler_glsl(void);
SSGLDEF int ssgl_sampler_supported(ss_kind kind, uint32_t spp, unsigned flags);
SSGLDEF uint32_t ssgl_sampler_budget(ss_kind kind, uint32_t spp, unsigned flags);
SSGLDEF int ssgl_sampler_program(ssgl_context *ctx, const char *source, unsigned int *program);
SSGLDEF int ssgl_sampler_eval(ssgl_context *ctx, ss_kind kind, uint32_t spp, uint32_t seed,
                              unsigned flags, const uint32_t *query, uint32_t count,
                              uint32_t *out);

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_GL_SAMPLER_H */

/* =============================================================================================
   Implementation
   =========================================================================================== */

#ifdef STRATSAMP_GL_IMPLEMENTATION
#ifndef STRATSAMP_GL_IMPLEMENTATION_DONE
#define STRATSAMP_GL_IMPLEMENTATION_DONE

#include <string.h>
#include <stdio.h>
#if defined(STRATSAMP_GL_OSMESA) || defined(STRATSAMP_GL_EGL)
/* the one-call forms allocate their context (it is larger than a small stack frame) */
#if !defined(STRATSAMP_MALLOC) && !defined(STRATSAMP_FREE)
#include <stdlib.h>
#define STRATSAMP_MALLOC(sz) malloc(sz)
#define STRATSAMP_FREE(p) free(p)
#endif
#ifdef STRATSAMP_GL_DLOPEN
#ifdef _WIN32
#error "STRATSAMP_GL_DLOPEN loads libOSMesa / libEGL with dlopen, which Windows does not have"
#endif
#include <dlfcn.h>
#else
#ifdef STRATSAMP_GL_OSMESA
#include <GL/osmesa.h>
#endif
#ifdef STRATSAMP_GL_EGL
#include <EGL/egl.h>
#endif
#endif
#endif

/* Test-only: tests/test_gl.c defines SSGL_TEST_HOOK(ctx, event) as an int expression, nonzero
   where it wants the branch named by the string event taken ("break shader": append a line
   that is not GLSL to the next shader compiled; "egl: no device", "egl: GLES only",
   "egl: pbuffer", "egl: no config": ssgl_init_egl skips the EGL devices, desktop GL, the
   surfaceless context, eglChooseConfig). Users leave it undefined. */
#ifndef SSGL_TEST_HOOK
#define SSGL_TEST_HOOK(ctx, event) 0
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* GL enum values (our own names, so that no GL header is needed and none conflicts). */
#define SSGL__VERSION 0x1F02u
#define SSGL__NO_ERROR 0u
#define SSGL__OUT_OF_MEMORY 0x0505u
#define SSGL__TEXTURE_2D 0x0DE1u
#define SSGL__TEXTURE0 0x84C0u
#define SSGL__RG32UI 0x823C
#define SSGL__RG_INTEGER 0x8228u
#define SSGL__RGBA_INTEGER 0x8D99u
#define SSGL__UNSIGNED_INT 0x1405u
#define SSGL__TEXTURE_MIN_FILTER 0x2801u
#define SSGL__TEXTURE_MAG_FILTER 0x2800u
#define SSGL__TEXTURE_MAX_LEVEL 0x813Du
#define SSGL__NEAREST 0x2600
#define SSGL__FRAMEBUFFER 0x8D40u
#define SSGL__READ_FRAMEBUFFER 0x8CA8u
#define SSGL__COLOR_ATTACHMENT0 0x8CE0u
#define SSGL__FRAMEBUFFER_COMPLETE 0x8CD5u
#define SSGL__VERTEX_SHADER 0x8B31u
#define SSGL__FRAGMENT_SHADER 0x8B30u
#define SSGL__COMPUTE_SHADER 0x91B9u
#define SSGL__COMPILE_STATUS 0x8B81u
#define SSGL__LINK_STATUS 0x8B82u
#define SSGL__TRIANGLES 0x0004u
#define SSGL__MAX_TEXTURE_SIZE 0x0D33u
#define SSGL__SHADER_STORAGE_BUFFER 0x90D2u
#define SSGL__MAX_SHADER_STORAGE_BLOCK_SIZE 0x90DEu
#define SSGL__SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT 0x90DFu
#define SSGL__MAX_COMPUTE_WORK_GROUP_COUNT 0x91BEu
#define SSGL__PIXEL_PACK_BUFFER 0x88EBu
#define SSGL__DYNAMIC_COPY 0x88EAu
#define SSGL__MAP_READ_BIT 0x0001u
#define SSGL__BUFFER_UPDATE_BARRIER_BIT 0x00000200u
#define SSGL__PACK_ALIGNMENT 0x0D05u
#define SSGL__PACK_ROW_LENGTH 0x0D02u
#define SSGL__PACK_SKIP_ROWS 0x0D03u
#define SSGL__PACK_SKIP_PIXELS 0x0D04u
#define SSGL__SCISSOR_TEST 0x0C11u
#define SSGL__DEPTH_TEST 0x0B71u
#define SSGL__STENCIL_TEST 0x0B90u
#define SSGL__CULL_FACE 0x0B44u
#define SSGL__BLEND 0x0BE2u
#define SSGL__RASTERIZER_DISCARD 0x8C89u

/* program index: 3 * (compute ? 1 : 0) + kind index (pj 0, sobol 1, pmj02 2) */
static int ssgl__kind_index(ss_kind kind)
{
    return kind == SS_PJ ? 0 : kind == SS_SOBOL ? 1 : kind == SS_PMJ02 ? 2 : -1;
}
#define SSGL__LOCAL_SIZE 64u
#define SSGL__MAX_WIDTH 4096u

/* A void * from the loader becomes a function pointer through memcpy (ISO C has no cast
   between the two; every platform with GL has them the same size, checked here). */
typedef char ssgl__fnptr_size_check[sizeof(void *) == sizeof(void (*)(void)) ? 1 : -1];

/* ---------------------------------------------------------------------------------------------
   GLSL. Each function mirrors the C function named beside it, step by step, with the same
   constants: uint arithmetic in GLSL wraps modulo 2^32 exactly as uint32_t does in C.
   (Split into strings under 4095 characters, the longest ISO C99 promises.)
   ------------------------------------------------------------------------------------------- */

static const char ssgl__glsl_common[] =
    /* stratsamp.h ss__hash: lowbias32 */
    "uint ss_hash(uint x)\n"
    "{\n"
    "    x ^= x >> 16;\n"
    "    x *= 0x7feb352du;\n"
    "    x ^= x >> 15;\n"
    "    x *= 0x846ca68bu;\n"
    "    x ^= x >> 16;\n"
    "    return x;\n"
    "}\n"
    /* ss__rand(key, i) = ss__hash((i ^ key) * ((key >> 1) | 1u)) */
    "uint ss_rand(uint key, uint i) { return ss_hash((i ^ key) * ((key >> 1) | 1u)); }\n"
    /* ss__reverse (GLSL ES 3.0 and GLSL 3.30 have no bitfieldReverse) */
    "uint ss_reverse(uint x)\n"
    "{\n"
    "    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);\n"
    "    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);\n"
    "    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);\n"
    "    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);\n"
    "    return (x >> 16) | (x << 16);\n"
    "}\n"
    /* ss__owen_rev, ss__owen_seed, ss__owen (Burley 2020 with Vegdahl's constants) */
    "uint ss_owen_rev(uint r, uint hseed)\n"
    "{\n"
    "    r ^= r * 0x3d20adeau;\n"
    "    r += hseed;\n"
    "    r *= (hseed >> 16) | 1u;\n"
    "    r ^= r * 0x05526c56u;\n"
    "    r ^= r * 0x53a22864u;\n"
    "    return r;\n"
    "}\n"
    "uint ss_owen_seed(uint seed) { return ss_hash(seed ^ 0x79c68e4au); }\n"
    "uint ss_owen(uint x, uint seed)\n"
    "{\n"
    "    return ss_reverse(ss_owen_rev(ss_reverse(x), ss_owen_seed(seed)));\n"
    "}\n"
    /* The stream keys ss__key(seed, 0 / 1 / 2), made on the host: x, y, PJ choice bits. */
    "uniform uint u_kx;\n"
    "uniform uint u_ky;\n"
    "uniform uint u_kc;\n";

static const char ssgl__glsl_pj[] =
    /* PJ (Christensen, Kensler, Kilpatrick 2018) as the progressive section of stratsamp.h makes it.
       Point 0: (rand(kx, 0), rand(ky, 0)). */
    "uvec2 pj_root() { return uvec2(ss_rand(u_kx, 0u), ss_rand(u_ky, 0u)); }\n"
    /* Point i = b * N + s (N = 4^k, b in 1..3, s < N) from its parent p = point s: in the
       parent's cell of the 2^k x 2^k grid, the subquadrant (hx, hy) is bit 31 - k of the
       parent; b = 1 takes the diagonal opposite one, b = 2 flips x or y by the choice bit
       c = rand(kc, N + s) >> 31, b = 3 the last free one. The new point keeps the top k
       bits, sets bit 31 - k to the subquadrant and fills the rest with rand(kx / ky, i). */
    "uvec2 pj_child(uvec2 p, uint k, uint b, uint s, uint i)\n"
    "{\n"
    "    uint sh = 31u - k;\n"
    "    uint hx = (p.x >> sh) & 1u, hy = (p.y >> sh) & 1u, nx, ny;\n"
    "    if (b == 1u) {\n"
    "        nx = 1u - hx; ny = 1u - hy;\n"
    "    } else {\n"
    "        uint c = ss_rand(u_kc, (1u << (2u * k)) + s) >> 31;\n"
    "        if ((b == 2u) == (c != 0u)) { nx = 1u - hx; ny = hy; }\n"
    "        else { nx = hx; ny = 1u - hy; }\n"
    "    }\n"
    "    uint m = (k == 0u) ? 0u : (0xffffffffu << (32u - k));\n"
    "    return uvec2((p.x & m) | (nx << sh) | (ss_rand(u_kx, i) >> (k + 1u)),\n"
    "                 (p.y & m) | (ny << sh) | (ss_rand(u_ky, i) >> (k + 1u)));\n"
    "}\n"
    /* Random access: the parent chain of i drops its top nonzero base-4 digit each time, so
       from the root up it adds the digits of i from the lowest: at digit k (value b != 0)
       the point is b * 4^k + (i mod 4^k), whose parent is i mod 4^k. */
    "uvec2 pj_at(uint i)\n"
    "{\n"
    "    uvec2 p = pj_root();\n"
    "    for (uint k = 0u; k < 16u && (i >> (2u * k)) != 0u; ++k) {\n"
    "        uint b = (i >> (2u * k)) & 3u;\n"
    "        if (b != 0u) {\n"
    "            uint s = i & ((1u << (2u * k)) - 1u);\n"
    "            p = pj_child(p, k, b, s, (b << (2u * k)) + s);\n"
    "        }\n"
    "    }\n"
    "    return p;\n"
    "}\n";

static const char ssgl__glsl_sobol[] =
    /* Sobol (0,2) with Owen scrambling, as the QMC section of stratsamp.h: d0(i) = reverse(i); d1(i) = xor
       of V[j] over the set bits j of i, V[0] = 2^31, V[j] = V[j-1] ^ (V[j-1] >> 1); then
       x = owen(d0, key(S, 0)), y = owen(d1, key(S, 1)). */
    "uvec2 sobol_at(uint i)\n"
    "{\n"
    "    uint d1 = 0u, v = 0x80000000u;\n"
    "    for (uint j = 0u; j < 32u; ++j) {\n"
    "        if (((i >> j) & 1u) != 0u) d1 ^= v;\n"
    "        v ^= v >> 1;\n"
    "    }\n"
    "    return uvec2(ss_owen(ss_reverse(i), u_kx), ss_owen(d1, u_ky));\n"
    "}\n";

static const char ssgl__glsl_pmj02[] =
    /* PMJ02 as the progressive section of stratsamp.h (Helmer, Christensen, Kensler 2021): t_x[k] then
       t_y[k], the same 64 words as ss__pmj02_xor. */
    "const uint pmj02_t[64] = uint[64](\n"
    "    0x0u, 0x0u, 0x2u, 0x6u, 0x6u, 0xeu,\n"
    "    0x36u, 0x4eu, 0x16u, 0x2eu, 0x276u, 0x6ceu,\n"
    "    0x716u, 0xc2eu, 0x3076u, 0x40ceu, 0x116u, 0x22eu,\n"
    "    0x20676u, 0x60eceu, 0x61716u, 0xe2c2eu, 0x367076u, 0x4ec0ceu,\n"
    "    0x170116u, 0x2c022eu, 0x2700676u, 0x6c00eceu, 0x7001716u, 0xc002c2eu,\n"
    "    0x30007076u, 0x4000c0ceu, 0x0u, 0x1u, 0x3u, 0x3u,\n"
    "    0x7u, 0x1bu, 0x27u, 0xbu, 0x17u, 0x13bu,\n"
    "    0x367u, 0x38bu, 0x617u, 0x183bu, 0x2067u, 0x8bu,\n"
    "    0x117u, 0x1033bu, 0x30767u, 0x30b8bu, 0x71617u, 0x1b383bu,\n"
    "    0x276067u, 0xb808bu, 0x160117u, 0x138033bu, 0x3600767u, 0x3800b8bu,\n"
    "    0x6001617u, 0x1800383bu, 0x20006067u, 0x808bu\n"
    ");\n"
    /* ss__log2_floor: floor(log2 x), x >= 1 (GLSL 3.30 / ES 3.00 have no findMSB) */
    "uint pmj02_log2(uint x)\n"
    "{\n"
    "    uint r = 0u;\n"
    "    if ((x >> 16) != 0u) { x >>= 16; r += 16u; }\n"
    "    if ((x >> 8) != 0u) { x >>= 8; r += 8u; }\n"
    "    if ((x >> 4) != 0u) { x >>= 4; r += 4u; }\n"
    "    if ((x >> 2) != 0u) { x >>= 2; r += 2u; }\n"
    "    if ((x >> 1) != 0u) r += 1u;\n"
    "    return r;\n"
    "}\n"
    /* ss__pmj02_coord without its stack: the chain i -> (i - 2^k) ^ t_a[k] -> ... -> 0 has
       strictly falling levels k. Walking down from the root, the step at j (level k) flips
       bit 31 - k and draws the bits below it anew, so each final bit is the random bit of
       the first chain element from i whose drawn range covers it, xor the flips, which no
       later step erases (they sit above every later drawn range). */
    "uint pmj02_coord(uint key, uint a, uint i)\n"
    "{\n"
    "    uint v = 0u, known = 0u, flips = 0u;\n"
    "    while (i != 0u) {\n"
    "        uint k = pmj02_log2(i), sh = 31u - k;\n"
    "        uint m = ((1u << sh) - 1u) & ~known;\n"
    "        if (k < 31u) v |= (ss_rand(key, i) >> (k + 1u)) & m;\n"
    "        known |= m;\n"
    "        flips |= 1u << sh;\n"
    "        i = (i - (1u << k)) ^ pmj02_t[32u * a + k];\n"
    "    }\n"
    "    return (v | (ss_rand(key, 0u) & ~known)) ^ flips;\n"
    "}\n"
    "uvec2 pmj02_at(uint i)\n"
    "{\n"
    "    return uvec2(pmj02_coord(u_kx, 0u, i), pmj02_coord(u_ky, 1u, i));\n"
    "}\n";

/* A triangle that covers the viewport; no vertex buffer. */
static const char ssgl__glsl_vs[] =
    "void main()\n"
    "{\n"
    "    vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);\n"
    "    gl_Position = vec4(p, 0.0, 1.0);\n"
    "}\n";

/* Fragment path, one fragment per point i = y * W + x. PJ pass k (N = 4^k): i < N copies
   point i of the previous texture, N <= i < 4N makes the child of point i mod N; the first
   pass (u_n = 0) writes point 0 alone. */
static const char ssgl__glsl_fs_pj[] =
    "uniform highp usampler2D u_prev;\n"
    "uniform uint u_w;\n"
    "uniform uint u_k;\n"
    "uniform uint u_n;\n"
    "layout(location = 0) out uvec2 o_p;\n"
    "uvec2 fetch(uint j) { return texelFetch(u_prev, ivec2(int(j % u_w), int(j / u_w)), 0).xy; }\n"
    "void main()\n"
    "{\n"
    "    uint i = uint(gl_FragCoord.y) * u_w + uint(gl_FragCoord.x);\n"
    "    if (i == 0u) o_p = pj_root();\n"
    "    else if (i < u_n) o_p = fetch(i);\n"
    "    else o_p = pj_child(fetch(i & (u_n - 1u)), u_k, i >> (2u * u_k), i & (u_n - 1u), i);\n"
    "}\n";

static const char ssgl__glsl_fs_sobol[] =
    "uniform uint u_w;\n"
    "layout(location = 0) out uvec2 o_p;\n"
    "void main()\n"
    "{\n"
    "    o_p = sobol_at(uint(gl_FragCoord.y) * u_w + uint(gl_FragCoord.x));\n"
    "}\n";

/* PMJ02 pass k (P = 2^k): i < P copies, P <= i < 2P takes x from point (i - P) ^ t_x[k] and
   y from point (i - P) ^ t_y[k] (both < P), flips bit 31 - k, keeps the bits above and draws
   the bits below: the batch loop of ss__gen_pmj02. The first pass (u_n = 0) writes point 0. */
static const char ssgl__glsl_fs_pmj02[] =
    "uniform highp usampler2D u_prev;\n"
    "uniform uint u_w;\n"
    "uniform uint u_k;\n"
    "uniform uint u_n;\n"
    "layout(location = 0) out uvec2 o_p;\n"
    "uvec2 fetch(uint j) { return texelFetch(u_prev, ivec2(int(j % u_w), int(j / u_w)), 0).xy; }\n"
    "void main()\n"
    "{\n"
    "    uint i = uint(gl_FragCoord.y) * u_w + uint(gl_FragCoord.x);\n"
    "    if (i == 0u) {\n"
    "        o_p = uvec2(ss_rand(u_kx, 0u), ss_rand(u_ky, 0u));\n"
    "    } else if (i < u_n) {\n"
    "        o_p = fetch(i);\n"
    "    } else {\n"
    "        uint j = i - u_n, sh = 31u - u_k, bit = 1u << sh, top = 0xffffffffu << sh;\n"
    "        uint px = fetch(j ^ pmj02_t[u_k]).x, py = fetch(j ^ pmj02_t[32u + u_k]).y;\n"
    "        o_p = uvec2(((px ^ bit) & top) | (ss_rand(u_kx, i) >> (u_k + 1u)),\n"
    "                    ((py ^ bit) & top) | (ss_rand(u_ky, i) >> (u_k + 1u)));\n"
    "    }\n"
    "}\n";

/* Compute path: invocation j makes point u_first + j into element j of the bound range. */
static const char ssgl__glsl_cs[] =
    "layout(local_size_x = 64) in;\n"
    "layout(std430, binding = 0) buffer ssgl_points { uvec2 pts[]; };\n"
    "uniform uint u_first;\n"
    "uniform uint u_count;\n"
    "uniform uint u_stride;\n"
    "void main()\n"
    "{\n"
    "    uint j = gl_GlobalInvocationID.y * u_stride + gl_GlobalInvocationID.x;\n"
    "    if (j < u_count) pts[j] = SSGL_POINT(u_first + j);\n"
    "}\n";

/* ---------------------------------------------------------------------------------------------
   Plumbing
   ------------------------------------------------------------------------------------------- */

static void ssgl__say(ssgl_context *ctx, const char *msg)
{
    size_t l = strlen(msg);
    if (l >= sizeof ctx->log) l = sizeof ctx->log - 1u;
    memcpy(ctx->log, msg, l);
    ctx->log[l] = 0;
}

/* Drains GL errors; returns the code for the worst one (0 when none). */
static int ssgl__gl_error(ssgl_context *ctx, const char *where)
{
    int r = 0, guard;
    for (guard = 0; guard < 32; ++guard) {
        unsigned int e = ctx->gl.GetError();
        if (e == SSGL__NO_ERROR) break;
        if (e == SSGL__OUT_OF_MEMORY) r = SSGL_ERR_GL_NOMEM;
        else if (r == 0) {
            r = SSGL_ERR_GL;
            snprintf(ctx->log, sizeof ctx->log, "GL error 0x%04x in %.200s", e, where);
        }
    }
    if (r == SSGL_ERR_GL_NOMEM)
        snprintf(ctx->log, sizeof ctx->log, "GL_OUT_OF_MEMORY in %.200s", where);
    return r;
}

/* The loader the implementation calls: a proc-address function and its argument (the caller's
   ssgl_loadfn, or the OSMesa / EGL functions of a headless context). */
typedef void *(*ssgl__loadfn)(void *user, const char *name);
typedef struct ssgl__user_loader {
    ssgl_loadfn fn;
} ssgl__user_loader;
static void *ssgl__call_user_loader(void *user, const char *name)
{
    return ((ssgl__user_loader *)user)->fn(name);
}

static int ssgl__load(ssgl_context *ctx, ssgl__loadfn load, void *user, int compute)
{
    void *p;
#define SSGL__LOAD(ret, name, args)                                                          \
    p = load(user, "gl" #name);                                                              \
    if (!p) {                                                                                \
        snprintf(ctx->log, sizeof ctx->log, "the loader has no gl%s", #name);               \
        return SSGL_ERR_LOAD;                                                                \
    }                                                                                        \
    memcpy(&ctx->gl.name, &p, sizeof p);
    if (!compute) {
        SSGL__GL_FUNCS(SSGL__LOAD)
    } else {
        SSGL__GL_FUNCS_COMPUTE(SSGL__LOAD)
    }
#undef SSGL__LOAD
    return SS_OK;
}

/* "4.5 (Core Profile) Mesa ..." or "OpenGL ES 3.2 ...". */
static void ssgl__parse_version(ssgl_context *ctx, const char *v)
{
    int major = 0, minor = 0;
    if (strncmp(v, "OpenGL ES", 9) == 0) {
        ctx->es = 1;
        v += 9;
        while (*v && (*v < '0' || *v > '9')) ++v;
    }
    while (*v >= '0' && *v <= '9') major = major * 10 + (*v++ - '0');
    if (*v == '.') ++v;
    while (*v >= '0' && *v <= '9') minor = minor * 10 + (*v++ - '0');
    ctx->major = major;
    ctx->minor = minor;
}

static int ssgl__at_least(const ssgl_context *ctx, int major, int minor, int es_major,
                          int es_minor)
{
    int M = ctx->es ? es_major : major, m = ctx->es ? es_minor : minor;
    return ctx->major > M || (ctx->major == M && ctx->minor >= m);
}

/* ssgl_init on a cleared struct, without clearing it (a headless init has filled in its
   context's fields). */
static int ssgl__init(ssgl_context *ctx, ssgl__loadfn load, void *user)
{
    void *p;
    const unsigned char *(SSGL__APIENTRY * getstring)(unsigned int);
    const char *version;
    int r;
    p = load(user, "glGetString");
    if (!p) {
        ssgl__say(ctx, "the loader has no glGetString: is a GL context current?");
        return SSGL_ERR_NO_CONTEXT;
    }
    memcpy(&getstring, &p, sizeof p);
    version = (const char *)getstring(SSGL__VERSION);
    if (!version) {
        ssgl__say(ctx, "glGetString(GL_VERSION) is NULL: no GL context is current");
        return SSGL_ERR_NO_CONTEXT;
    }
    ssgl__parse_version(ctx, version);
    ctx->has_fragment = ssgl__at_least(ctx, 3, 3, 3, 0);
    if (!ctx->has_fragment) {
        snprintf(ctx->log, sizeof ctx->log,
                 "GL_VERSION is \"%.100s\": stratsamp_gl needs GL 3.3 core or GLES 3.0", version);
        return SSGL_ERR_VERSION;
    }
    r = ssgl__load(ctx, load, user, 0);
    if (r < 0) return r;
    ctx->has_compute = ssgl__at_least(ctx, 4, 3, 3, 1) && ssgl__load(ctx, load, user, 1) == SS_OK;
    ctx->log[0] = 0;
    ssgl__gl_error(ctx, "ssgl_init (errors left by the caller)");
    ctx->max_texture = 0;
    ctx->gl.GetIntegerv(SSGL__MAX_TEXTURE_SIZE, &ctx->max_texture);
    if (ctx->max_texture <= 0) ctx->max_texture = 2048; /* GLES 3.0's minimum */
    ctx->width = (uint32_t)ctx->max_texture < SSGL__MAX_WIDTH ? (uint32_t)ctx->max_texture
                                                              : SSGL__MAX_WIDTH;
    if (ctx->has_compute) {
        ctx->gl.GetIntegerv(SSGL__MAX_SHADER_STORAGE_BLOCK_SIZE, &ctx->max_ssbo);
        ctx->gl.GetIntegerv(SSGL__SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &ctx->ssbo_align);
        if (ctx->max_ssbo < (1 << 16)) ctx->has_compute = 0;
        if (ctx->ssbo_align <= 0) ctx->ssbo_align = 256;
    }
    ctx->gl.GenVertexArrays(1, &ctx->vao__);
    r = ssgl__gl_error(ctx, "ssgl_init");
    if (r < 0) return r;
    ctx->log[0] = 0;
    return SS_OK;
}

SSGLDEF int ssgl_init(ssgl_context *ctx, ssgl_loadfn load)
{
    ssgl__user_loader user;
    if (!ctx) return SS_ERR_NULL;
    memset(ctx, 0, sizeof *ctx);
    if (!load) return SS_ERR_NULL;
    user.fn = load;
    return ssgl__init(ctx, ssgl__call_user_loader, &user);
}

static void ssgl__drop_textures(ssgl_context *ctx)
{
    int j;
    for (j = 0; j < 2; ++j) {
        if (ctx->fbo__[j]) ctx->gl.DeleteFramebuffers(1, &ctx->fbo__[j]);
        if (ctx->tex__[j]) ctx->gl.DeleteTextures(1, &ctx->tex__[j]);
        ctx->fbo__[j] = ctx->tex__[j] = 0;
    }
    ctx->tex_rows__ = 0;
}

static void ssgl__drop_buffer(ssgl_context *ctx)
{
    if (ctx->ssbo__) ctx->gl.DeleteBuffers(1, &ctx->ssbo__);
    ctx->ssbo__ = 0;
    ctx->ssbo_bytes__ = 0;
}

/* Deletes the GL objects the header made (its context current). */
static void ssgl__drop_gl(ssgl_context *ctx)
{
    int j;
    if (!ctx->gl.DeleteProgram) return;
    for (j = 0; j < SSGL__NPROG; ++j)
        if (ctx->prog__[j]) ctx->gl.DeleteProgram(ctx->prog__[j]);
    ssgl__drop_textures(ctx);
    ssgl__drop_buffer(ctx);
    if (ctx->vao__) ctx->gl.DeleteVertexArrays(1, &ctx->vao__);
    ctx->gl.GetError();
}

#if defined(STRATSAMP_GL_OSMESA) || defined(STRATSAMP_GL_EGL)
static void ssgl__drop_platform(ssgl_context *ctx);
#endif

SSGLDEF void ssgl_release(ssgl_context *ctx)
{
    if (!ctx) return;
    ssgl__drop_gl(ctx);
#if defined(STRATSAMP_GL_OSMESA) || defined(STRATSAMP_GL_EGL)
    ssgl__drop_platform(ctx);
#endif
    memset(ctx, 0, sizeof *ctx);
}

/* Compiles one shader from: version line, #define, common, kind, main. */
/* Terminates the info log the driver wrote (len characters), or says what failed when the
   driver gave none. */
static void ssgl__keep_log(ssgl_context *ctx, int len, const char *none)
{
    if (len <= 0 || len >= (int)sizeof ctx->log) len = 0;
    ctx->log[len] = 0;
    if (!len) ssgl__say(ctx, none);
}

#define SSGL__MAX_EXTENSIONS 16 /* a user's #extension lines ssgl_sampler_program hoists */
/* A shader of nsrc pieces, len[j] the bytes of piece j (-1: up to its NUL; len NULL: all) */
/* src and len have room for one piece more than nsrc (the test hook's) */
static int ssgl__shader_n(ssgl_context *ctx, unsigned int type, const char **src, int *len,
                          int nsrc, unsigned int *out)
{
    int ok = 0, j = nsrc;
    unsigned int s;
    if (SSGL_TEST_HOOK(ctx, "break shader")) {
        src[j] = "\nthis is not GLSL (ssgl test hook) +\n";
        len[j++] = -1;
    }
    s = ctx->gl.CreateShader(type);
    if (!s) {
        int r = ssgl__gl_error(ctx, "glCreateShader");
        return r < 0 ? r : SSGL_ERR_GL;
    }
    ctx->gl.ShaderSource(s, j, src, len);
    ctx->gl.CompileShader(s);
    ctx->gl.GetShaderiv(s, SSGL__COMPILE_STATUS, &ok);
    if (!ok) {
        int len = 0;
        ctx->gl.GetShaderInfoLog(s, (int)sizeof ctx->log, &len, ctx->log);
        ssgl__keep_log(ctx, len, "shader compile failed (the driver gave no log)");
        ctx->gl.DeleteShader(s);
        return SSGL_ERR_COMPILE;
    }
    *out = s;
    return SS_OK;
}

static int ssgl__shader(ssgl_context *ctx, unsigned int type, const char *const *src, int nsrc,
                        unsigned int *out)
{
    const char *parts[8];
    int lens[8], j;
    for (j = 0; j < nsrc && j < 7; ++j) {
        parts[j] = src[j];
        lens[j] = -1;
    }
    return ssgl__shader_n(ctx, type, parts, lens, j, out);
}

static int ssgl__link(ssgl_context *ctx, const unsigned int *sh, int nsh, unsigned int *out)
{
    int ok = 0, j;
    unsigned int p = ctx->gl.CreateProgram();
    if (!p) return SSGL_ERR_GL;
    for (j = 0; j < nsh; ++j) ctx->gl.AttachShader(p, sh[j]);
    ctx->gl.LinkProgram(p);
    for (j = 0; j < nsh; ++j) ctx->gl.DeleteShader(sh[j]); /* freed with the program */
    ctx->gl.GetProgramiv(p, SSGL__LINK_STATUS, &ok);
    if (!ok) {
        int len = 0;
        ctx->gl.GetProgramInfoLog(p, (int)sizeof ctx->log, &len, ctx->log);
        ssgl__keep_log(ctx, len, "program link failed (the driver gave no log)");
        ctx->gl.DeleteProgram(p);
        return SSGL_ERR_LINK;
    }
    *out = p;
    return SS_OK;
}

/* The program for (kind, path), compiled on first use. */
static int ssgl__program(ssgl_context *ctx, int which, unsigned int *out)
{
    static const char *const defs[3] = {"#define SSGL_POINT pj_at\n",
                                        "#define SSGL_POINT sobol_at\n",
                                        "#define SSGL_POINT pmj02_at\n"};
    static const char *const fs[3] = {ssgl__glsl_fs_pj, ssgl__glsl_fs_sobol,
                                      ssgl__glsl_fs_pmj02};
    const char *src[6], *kindsrc;
    unsigned int sh[2];
    int r, k = which % 3;
    if (ctx->prog__[which]) {
        *out = ctx->prog__[which];
        return SS_OK;
    }
    kindsrc = k == 0 ? ssgl__glsl_pj : k == 1 ? ssgl__glsl_sobol : ssgl__glsl_pmj02;
    if (which >= 3) {
        src[0] = ctx->es ? "#version 310 es\nprecision highp int;\n" : "#version 430 core\n";
        src[1] = defs[k];
        src[2] = ssgl__glsl_common;
        src[3] = kindsrc;
        src[4] = ssgl__glsl_cs;
        r = ssgl__shader(ctx, SSGL__COMPUTE_SHADER, src, 5, &sh[0]);
        if (r < 0) return r;
        r = ssgl__link(ctx, sh, 1, &ctx->prog__[which]);
    } else {
        src[0] = ctx->es ? "#version 300 es\n" : "#version 330 core\n";
        src[1] = ssgl__glsl_vs;
        r = ssgl__shader(ctx, SSGL__VERTEX_SHADER, src, 2, &sh[0]);
        if (r < 0) return r;
        src[0] = ctx->es ? "#version 300 es\nprecision highp float;\nprecision highp int;\n"
                         : "#version 330 core\n";
        src[1] = ssgl__glsl_common;
        src[2] = kindsrc;
        src[3] = fs[k];
        r = ssgl__shader(ctx, SSGL__FRAGMENT_SHADER, src, 4, &sh[1]);
        if (r < 0) {
            ctx->gl.DeleteShader(sh[0]);
            return r;
        }
        r = ssgl__link(ctx, sh, 2, &ctx->prog__[which]);
    }
    if (r < 0) return r;
    *out = ctx->prog__[which];
    return SS_OK;
}

SSGLDEF int ssgl_has_generator(ss_kind kind)
{
    return (uint32_t)kind < (uint32_t)SS_KIND_COUNT && ssgl__kind_index(kind) >= 0;
}

SSGLDEF int ssgl_supports(const ssgl_context *ctx, ss_kind kind, int path)
{
    if (!ctx || !ctx->has_fragment) return 0;
    if (ssgl__kind_index(kind) < 0) return 0;
    path &= SSGL_FRAGMENT | SSGL_COMPUTE;
    if (path == SSGL_COMPUTE) return ctx->has_compute;
    return 1;
}

static void ssgl__state(ssgl_context *ctx)
{
    ctx->gl.Disable(SSGL__DEPTH_TEST);
    ctx->gl.Disable(SSGL__STENCIL_TEST);
    ctx->gl.Disable(SSGL__CULL_FACE);
    ctx->gl.Disable(SSGL__BLEND);
    ctx->gl.Disable(SSGL__RASTERIZER_DISCARD);
}

/* The two W x rows RG32UI textures and their framebuffers (grow only). */
static int ssgl__textures(ssgl_context *ctx, uint32_t rows)
{
    int j, r;
    if (ctx->tex__[0] && ctx->tex__[1] && ctx->tex_rows__ >= rows) return SS_OK;
    ssgl__drop_textures(ctx);
    for (j = 0; j < 2; ++j) {
        unsigned int st;
        ctx->gl.GenTextures(1, &ctx->tex__[j]);
        ctx->gl.BindTexture(SSGL__TEXTURE_2D, ctx->tex__[j]);
        ctx->gl.TexImage2D(SSGL__TEXTURE_2D, 0, SSGL__RG32UI, (int)ctx->width, (int)rows, 0,
                           SSGL__RG_INTEGER, SSGL__UNSIGNED_INT, NULL);
        ctx->gl.TexParameteri(SSGL__TEXTURE_2D, SSGL__TEXTURE_MIN_FILTER, SSGL__NEAREST);
        ctx->gl.TexParameteri(SSGL__TEXTURE_2D, SSGL__TEXTURE_MAG_FILTER, SSGL__NEAREST);
        ctx->gl.TexParameteri(SSGL__TEXTURE_2D, SSGL__TEXTURE_MAX_LEVEL, 0);
        ctx->gl.BindTexture(SSGL__TEXTURE_2D, 0);
        r = ssgl__gl_error(ctx, "glTexImage2D (RG32UI)");
        if (r < 0) {
            ssgl__drop_textures(ctx);
            return r;
        }
        ctx->gl.GenFramebuffers(1, &ctx->fbo__[j]);
        ctx->gl.BindFramebuffer(SSGL__FRAMEBUFFER, ctx->fbo__[j]);
        ctx->gl.FramebufferTexture2D(SSGL__FRAMEBUFFER, SSGL__COLOR_ATTACHMENT0,
                                     SSGL__TEXTURE_2D, ctx->tex__[j], 0);
        st = ctx->gl.CheckFramebufferStatus(SSGL__FRAMEBUFFER);
        ctx->gl.BindFramebuffer(SSGL__FRAMEBUFFER, 0);
        r = ssgl__gl_error(ctx, "the RG32UI framebuffer");
        if (r == 0 && st != SSGL__FRAMEBUFFER_COMPLETE) {
            snprintf(ctx->log, sizeof ctx->log, "RG32UI framebuffer status 0x%04x", st);
            r = SSGL_ERR_FRAMEBUFFER;
        }
        if (r < 0) {
            ssgl__drop_textures(ctx);
            return r;
        }
    }
    ctx->tex_rows__ = rows;
    return SS_OK;
}

/* Draws texels [0, hi) of the texture dst (one triangle over the rows they span). */
static void ssgl__draw(ssgl_context *ctx, int dst, uint32_t hi)
{
    uint32_t w = hi < ctx->width ? hi : ctx->width, rows = (hi + ctx->width - 1u) / ctx->width;
    ctx->gl.BindFramebuffer(SSGL__FRAMEBUFFER, ctx->fbo__[dst]);
    ctx->gl.Viewport(0, 0, (int)w, (int)rows);
    ctx->gl.Scissor(0, 0, (int)w, (int)rows);
    ctx->gl.DrawArrays(SSGL__TRIANGLES, 0, 3);
}

static int ssgl__run_fragment(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t total)
{
    unsigned int prog;
    uint32_t rows = (total + ctx->width - 1u) / ctx->width;
    int r, src = 0, which = ssgl__kind_index(kind);
    if (rows > (uint32_t)ctx->max_texture) {
        snprintf(ctx->log, sizeof ctx->log, "%lu points need %lu texture rows; this GPU allows %d",
                 (unsigned long)total, (unsigned long)rows, ctx->max_texture);
        return SS_ERR_TOO_LARGE;
    }
    r = ssgl__program(ctx, which, &prog);
    if (r < 0) return r;
    r = ssgl__textures(ctx, rows);
    if (r < 0) return r;
    ssgl__state(ctx);
    ctx->gl.Enable(SSGL__SCISSOR_TEST);
    ctx->gl.UseProgram(prog);
    ctx->gl.BindVertexArray(ctx->vao__);
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_kx"), ss_key(seed, 0));
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_ky"), ss_key(seed, 1));
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_kc"), ss_key(seed, 2));
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_w"), ctx->width);
    if (kind == SS_SOBOL) {
        ssgl__draw(ctx, 0, total);
    } else if (kind == SS_PJ) {
        int lk = ctx->gl.GetUniformLocation(prog, "u_k");
        int ln = ctx->gl.GetUniformLocation(prog, "u_n");
        uint32_t k, n4;
        ctx->gl.Uniform1i(ctx->gl.GetUniformLocation(prog, "u_prev"), 0);
        ctx->gl.ActiveTexture(SSGL__TEXTURE0);
        /* pass 0: point 0 alone into texture 0 */
        ctx->gl.Uniform1ui(lk, 0u);
        ctx->gl.Uniform1ui(ln, 0u);
        ssgl__draw(ctx, 0, 1u);
        /* pass k: reads the points [0, 4^k) of texture src, writes [0, min(4^(k+1), total)) */
        for (k = 0, n4 = 1u; n4 < total; ++k, n4 <<= 2) {
            uint32_t hi = (total / 4u < n4) ? total : 4u * n4;
            ctx->gl.BindTexture(SSGL__TEXTURE_2D, ctx->tex__[src]);
            ctx->gl.Uniform1ui(lk, k);
            ctx->gl.Uniform1ui(ln, n4);
            ssgl__draw(ctx, 1 - src, hi);
            src = 1 - src;
            if (n4 > 0x3fffffffu) break;
        }
        ctx->gl.BindTexture(SSGL__TEXTURE_2D, 0);
    } else { /* PMJ02: pass k reads [0, 2^k), writes [0, min(2^(k+1), total)) */
        int lk = ctx->gl.GetUniformLocation(prog, "u_k");
        int ln = ctx->gl.GetUniformLocation(prog, "u_n");
        uint32_t k, p2;
        ctx->gl.Uniform1i(ctx->gl.GetUniformLocation(prog, "u_prev"), 0);
        ctx->gl.ActiveTexture(SSGL__TEXTURE0);
        ctx->gl.Uniform1ui(lk, 0u);
        ctx->gl.Uniform1ui(ln, 0u);
        ssgl__draw(ctx, 0, 1u);
        for (k = 0, p2 = 1u; k < 31u && p2 < total; ++k, p2 <<= 1) {
            uint32_t hi = (total / 2u < p2) ? total : 2u * p2;
            ctx->gl.BindTexture(SSGL__TEXTURE_2D, ctx->tex__[src]);
            ctx->gl.Uniform1ui(lk, k);
            ctx->gl.Uniform1ui(ln, p2);
            ssgl__draw(ctx, 1 - src, hi);
            src = 1 - src;
        }
        ctx->gl.BindTexture(SSGL__TEXTURE_2D, 0);
    }
    ctx->gl.Disable(SSGL__SCISSOR_TEST);
    ctx->gl.BindFramebuffer(SSGL__FRAMEBUFFER, 0);
    ctx->gl.BindVertexArray(0);
    ctx->gl.UseProgram(0);
    r = ssgl__gl_error(ctx, "the fragment passes");
    if (r < 0) return r;
    ctx->last_tex__ = src;
    return SS_OK;
}

static int ssgl__run_compute(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t first,
                             uint32_t count)
{
    unsigned int prog;
    int r, lf, lc, ls, which = 3 + ssgl__kind_index(kind);
    size_t bytes = 8u * (size_t)count;
    uint32_t chunk, done;
    if ((uint64_t)count * 8u > (uint64_t)((size_t)-1 >> 1)) return SS_ERR_TOO_LARGE;
    r = ssgl__program(ctx, which, &prog);
    if (r < 0) return r;
    if (!ctx->ssbo__ || ctx->ssbo_bytes__ < bytes) {
        ssgl__drop_buffer(ctx);
        ctx->gl.GenBuffers(1, &ctx->ssbo__);
        ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, ctx->ssbo__);
        ctx->gl.BufferData(SSGL__SHADER_STORAGE_BUFFER, (ptrdiff_t)bytes, NULL,
                           SSGL__DYNAMIC_COPY);
        ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, 0);
        r = ssgl__gl_error(ctx, "glBufferData (shader storage)");
        if (r < 0) {
            ssgl__drop_buffer(ctx);
            return r;
        }
        ctx->ssbo_bytes__ = bytes;
    }
    /* the largest range one binding may cover, a multiple of 1024 points (8 KiB, a multiple
       of every offset alignment GL allows) */
    chunk = ((uint32_t)ctx->max_ssbo / 8u) & ~1023u;
    if (chunk == 0) chunk = 1024u;
    ctx->gl.UseProgram(prog);
    lf = ctx->gl.GetUniformLocation(prog, "u_first");
    lc = ctx->gl.GetUniformLocation(prog, "u_count");
    ls = ctx->gl.GetUniformLocation(prog, "u_stride");
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_kx"), ss_key(seed, 0));
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_ky"), ss_key(seed, 1));
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_kc"), ss_key(seed, 2));
    for (done = 0; done < count;) {
        uint32_t len = count - done < chunk ? count - done : chunk;
        uint32_t groups = (len + SSGL__LOCAL_SIZE - 1u) / SSGL__LOCAL_SIZE;
        uint32_t gx = groups < 32768u ? groups : 32768u, gy = (groups + gx - 1u) / gx;
        ctx->gl.BindBufferRange(SSGL__SHADER_STORAGE_BUFFER, 0, ctx->ssbo__,
                                (ptrdiff_t)(8u * (size_t)done), (ptrdiff_t)(8u * (size_t)len));
        ctx->gl.Uniform1ui(lf, first + done);
        ctx->gl.Uniform1ui(lc, len);
        ctx->gl.Uniform1ui(ls, gx * SSGL__LOCAL_SIZE);
        ctx->gl.DispatchCompute(gx, gy, 1u);
        done += len;
    }
    ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, 0);
    ctx->gl.UseProgram(0);
    return ssgl__gl_error(ctx, "the compute dispatch");
}

SSGLDEF int ssgl_run(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t first,
                     uint32_t count, int flags)
{
    int path = flags & (SSGL_FRAGMENT | SSGL_COMPUTE), r;
    if (!ctx) return SS_ERR_NULL;
    ctx->last_path__ = 0; /* a failed run leaves no result */
    if ((uint32_t)kind >= (uint32_t)SS_KIND_COUNT) return SS_ERR_KIND; /* unsigned: short enums too */
    if (!ctx->has_fragment) {
        ssgl__say(ctx, "the context was not initialised (ssgl_init)");
        return SSGL_ERR_NO_CONTEXT;
    }
    if (ssgl__kind_index(kind) < 0) {
        snprintf(ctx->log, sizeof ctx->log,
                 "no GPU generator for '%.40s' (pj, sobol and pmj02 have one)", ss_kind_name(kind));
        return SSGL_ERR_KIND;
    }
    if (count == 0) return SS_ERR_COUNT;
    if (first > 0x7fffffffu || count > 0x7fffffffu - first) return SS_ERR_TOO_LARGE;
    if (path == (SSGL_FRAGMENT | SSGL_COMPUTE)) return SS_ERR_ARG;
    if (path == 0) path = ctx->has_compute ? SSGL_COMPUTE : SSGL_FRAGMENT;
    if (path == SSGL_COMPUTE && !ctx->has_compute) {
        snprintf(ctx->log, sizeof ctx->log, "GL %d.%d%s has no compute shaders (GL 4.3 / GLES 3.1)",
                 ctx->major, ctx->minor, ctx->es ? " ES" : "");
        return SSGL_ERR_VERSION;
    }
    ssgl__gl_error(ctx, "ssgl_run (errors left by the caller)");
    ctx->log[0] = 0;
    if (path == SSGL_COMPUTE) r = ssgl__run_compute(ctx, kind, seed, first, count);
    else r = ssgl__run_fragment(ctx, kind, seed, first + count);
    if (r < 0) return r;
    ctx->last_path__ = path;
    ctx->last_first__ = first;
    ctx->last_count__ = count;
    return (int)count;
}

/* Reads texels [first, first + count) of the result texture into 2 * count words at dst. */
static int ssgl__read_texture(ssgl_context *ctx, unsigned char *dst)
{
    uint32_t w = ctx->width, i = ctx->last_first__, end = i + ctx->last_count__;
    ctx->gl.BindBuffer(SSGL__PIXEL_PACK_BUFFER, 0);
    ctx->gl.BindFramebuffer(SSGL__READ_FRAMEBUFFER, ctx->fbo__[ctx->last_tex__]);
    ctx->gl.ReadBuffer(SSGL__COLOR_ATTACHMENT0);
    ctx->gl.PixelStorei(SSGL__PACK_ALIGNMENT, 4);
    ctx->gl.PixelStorei(SSGL__PACK_ROW_LENGTH, 0);
    ctx->gl.PixelStorei(SSGL__PACK_SKIP_ROWS, 0);
    ctx->gl.PixelStorei(SSGL__PACK_SKIP_PIXELS, 0);
    while (i < end) {
        uint32_t x = i % w, y = i / w, len, rows;
        if (x != 0 || end - i < w) { /* a partial row */
            len = (w - x < end - i) ? w - x : end - i;
            rows = 1;
        } else {                     /* whole rows */
            rows = (end - i) / w;
            len = w;
        }
        if (!ctx->es) {
            ctx->gl.ReadPixels((int)x, (int)y, (int)len, (int)rows, SSGL__RG_INTEGER,
                               SSGL__UNSIGNED_INT, dst);
        } else {
            /* GLES 3.0 promises only RGBA_INTEGER reads of integer buffers: row by row
               through a small scratch buffer */
            uint32_t row, c, t[4 * 32];
            for (row = 0; row < rows; ++row)
                for (c = 0; c < len; c += 32u) {
                    uint32_t m = len - c < 32u ? len - c : 32u, q;
                    ctx->gl.ReadPixels((int)(x + c), (int)(y + row), (int)m, 1,
                                       SSGL__RGBA_INTEGER, SSGL__UNSIGNED_INT, t);
                    for (q = 0; q < m; ++q)
                        memcpy(dst + 8u * ((size_t)row * len + c + q), t + 4u * q, 8u);
                }
        }
        dst += 8u * (size_t)len * rows;
        i += len * rows;
    }
    ctx->gl.BindFramebuffer(SSGL__READ_FRAMEBUFFER, 0);
    return ssgl__gl_error(ctx, "glReadPixels");
}

static int ssgl__read_buffer(ssgl_context *ctx, unsigned char *dst)
{
    size_t bytes = 8u * (size_t)ctx->last_count__;
    void *p;
    ctx->gl.MemoryBarrier(SSGL__BUFFER_UPDATE_BARRIER_BIT);
    ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, ctx->ssbo__);
    p = ctx->gl.MapBufferRange(SSGL__SHADER_STORAGE_BUFFER, 0, (ptrdiff_t)bytes,
                               SSGL__MAP_READ_BIT);
    if (p) {
        memcpy(dst, p, bytes);
        ctx->gl.UnmapBuffer(SSGL__SHADER_STORAGE_BUFFER);
    }
    ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, 0);
    if (!p) {
        int r = ssgl__gl_error(ctx, "glMapBufferRange");
        return r < 0 ? r : SSGL_ERR_GL;
    }
    return ssgl__gl_error(ctx, "glMapBufferRange");
}

static int ssgl__read(ssgl_context *ctx, void *xy)
{
    int r;
    if (!ctx) return SS_ERR_NULL;
    if (!xy) return SS_ERR_NULL;
    if (!ctx->last_path__) return SSGL_ERR_NO_RESULT;
    if (ctx->last_path__ == SSGL_FRAGMENT) r = ssgl__read_texture(ctx, (unsigned char *)xy);
    else r = ssgl__read_buffer(ctx, (unsigned char *)xy);
    return r < 0 ? r : (int)ctx->last_count__;
}

SSGLDEF int ssgl_read_u32(ssgl_context *ctx, uint32_t *xy) { return ssgl__read(ctx, xy); }

/* In place, word by word through memcpy (no access through a pointer of the wrong type). */
static void ssgl__to_float(float *xy, uint32_t n)
{
    size_t i, m = 2u * (size_t)n;
    for (i = 0; i < m; ++i) {
        uint32_t u;
        float f;
        memcpy(&u, xy + i, 4);
        f = ss_to_float(u);
        memcpy(xy + i, &f, 4);
    }
}

SSGLDEF int ssgl_read(ssgl_context *ctx, float *xy)
{
    int r = ssgl__read(ctx, xy);
    if (r > 0) ssgl__to_float(xy, (uint32_t)r);
    return r;
}

SSGLDEF int ssgl_take(ssgl_context *ctx, ssgl_output *out)
{
    if (!ctx || !out) return SS_ERR_NULL;
    memset(out, 0, sizeof *out);
    if (!ctx->last_path__) return SSGL_ERR_NO_RESULT;
    out->first = ctx->last_first__;
    out->count = ctx->last_count__;
    if (ctx->last_path__ == SSGL_FRAGMENT) {
        int j = ctx->last_tex__;
        out->texture = ctx->tex__[j];
        out->width = ctx->width;
        out->height = ctx->tex_rows__;
        ctx->tex__[j] = 0; /* the other texture and both framebuffers go too */
        ssgl__drop_textures(ctx);
    } else {
        out->buffer = ctx->ssbo__;
        ctx->ssbo__ = 0;
        ctx->ssbo_bytes__ = 0;
    }
    ctx->last_path__ = 0;
    return SS_OK;
}

SSGLDEF void ssgl_output_delete(ssgl_context *ctx, ssgl_output *out)
{
    if (!ctx || !out || !ctx->gl.DeleteTextures) return;
    if (out->texture) ctx->gl.DeleteTextures(1, &out->texture);
    if (out->buffer) ctx->gl.DeleteBuffers(1, &out->buffer);
    memset(out, 0, sizeof *out);
}

SSGLDEF void ssgl_finish(ssgl_context *ctx)
{
    if (ctx && ctx->gl.Finish) ctx->gl.Finish();
}

static int ssgl__generate(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t n, void *xy,
                          int flags)
{
    int r;
    if (!xy) return SS_ERR_NULL;
    if ((uint32_t)kind >= (uint32_t)SS_KIND_COUNT) return SS_ERR_KIND; /* unsigned: short enums too */
    if (n == 0) return SS_ERR_COUNT;
    if (n > 0x7fffffffu) return SS_ERR_TOO_LARGE;
    if (ctx) ctx->used_cpu = 0;
    if (!ctx) r = SSGL_ERR_NO_CONTEXT;
    else {
        r = ssgl_run(ctx, kind, seed, 0, n, flags);
        if (r > 0) r = ssgl__read(ctx, xy);
    }
    if (r <= -100 && (flags & SSGL_CPU_FALLBACK)) {
        if (ctx) ctx->used_cpu = 1;
        return ss_generate_u32(kind, seed, n, (uint32_t *)xy);
    }
    return r;
}

SSGLDEF int ssgl_generate_u32(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t n,
                              uint32_t *xy, int flags)
{
    return ssgl__generate(ctx, kind, seed, n, xy, flags);
}

SSGLDEF int ssgl_generate(ssgl_context *ctx, ss_kind kind, uint32_t seed, uint32_t n,
                          float *xy, int flags)
{
    int r = ssgl__generate(ctx, kind, seed, n, xy, flags);
    if (r > 0) ssgl__to_float(xy, (uint32_t)r);
    return r;
}

SSGLDEF const char *ssgl_strerror(int code)
{
    switch (code) {
    case SSGL_ERR_NO_CONTEXT:
        return "no GL context (none current, or no headless one could be made)";
    case SSGL_ERR_VERSION:
        return "the GL version is too low (fragment path: GL 3.3 or GLES 3.0; compute path: "
               "GL 4.3 or GLES 3.1)";
    case SSGL_ERR_LOAD: return "the GL loader lacks a function stratsamp_gl needs";
    case SSGL_ERR_COMPILE: return "a GLSL shader failed to compile (see ssgl_info_log)";
    case SSGL_ERR_LINK: return "a GLSL program failed to link (see ssgl_info_log)";
    case SSGL_ERR_GL_NOMEM: return "GL is out of memory (GL_OUT_OF_MEMORY)";
    case SSGL_ERR_KIND:
        return "this sampler has no GPU code (generators: pj, sobol, pmj02; the GLSL sampler: "
               "the kinds with random access)";
    case SSGL_ERR_FRAMEBUFFER: return "this GPU cannot render to an RG32UI framebuffer";
    case SSGL_ERR_GL: return "a GL call failed (see ssgl_info_log)";
    case SSGL_ERR_NO_RESULT: return "no ssgl_run result to read or take";
    default: return ss_strerror(code);
    }
}

SSGLDEF const char *ssgl_info_log(const ssgl_context *ctx)
{
    return ctx ? ctx->log : "";
}

/* ---------------------------------------------------------------------------------------------
   Headless contexts: OSMesa and EGL, linked, or loaded at run time (STRATSAMP_GL_DLOPEN). The
   code below calls both through tables of function pointers, filled either with the linked
   functions or by dlsym; the types are the real headers' when linked and their ABI
   equivalents otherwise, so that no GL header is needed for STRATSAMP_GL_DLOPEN.
   ------------------------------------------------------------------------------------------- */
#if defined(STRATSAMP_GL_OSMESA) || defined(STRATSAMP_GL_EGL)

/* Zeroes the struct but its log and, with keep_platform, the headless context's handles. */
static void ssgl__clear(ssgl_context *ctx, int keep_platform)
{
    void *lib = ctx->lib__, *plat[3];
    int ref = ctx->plat_ref__, platform = ctx->platform;
    size_t at = offsetof(ssgl_context, log), end = at + sizeof ctx->log;
    memcpy(plat, ctx->plat__, sizeof plat);
    memset(ctx, 0, at);
    memset((char *)ctx + end, 0, sizeof *ctx - end);
    if (keep_platform) {
        ctx->lib__ = lib;
        memcpy(ctx->plat__, plat, sizeof plat);
        ctx->plat_ref__ = ref;
        ctx->platform = platform;
    }
}

/* Puts prefix in front of the log (cut to fit). */
static void ssgl__log_prefix(ssgl_context *ctx, const char *prefix)
{
    size_t p = strlen(prefix), l = strlen(ctx->log), cap = sizeof ctx->log - 1u;
    if (p > cap) p = cap;
    if (l > cap - p) l = cap - p;
    memmove(ctx->log + p, ctx->log, l);
    memcpy(ctx->log, prefix, p);
    ctx->log[p + l] = 0;
}

/* The one-call forms: a context from init, ssgl_generate with SSGL_AUTO, release. */
static int ssgl__generate_headless(int (*init)(ssgl_context *), ss_kind kind, uint32_t seed,
                                   uint32_t n, float *xy)
{
    ssgl_context *ctx;
    int r;
    if (!xy) return SS_ERR_NULL;
    if ((uint32_t)kind >= (uint32_t)SS_KIND_COUNT) return SS_ERR_KIND; /* unsigned: short enums too */
    if (!ssgl_has_generator(kind)) return SSGL_ERR_KIND;
    if (n == 0) return SS_ERR_COUNT;
    if (n > 0x7fffffffu) return SS_ERR_TOO_LARGE;
    ctx = (ssgl_context *)STRATSAMP_MALLOC(sizeof *ctx);
    if (!ctx) return SS_ERR_NOMEM;
    r = init(ctx);
    if (r == SS_OK) r = ssgl_generate(ctx, kind, seed, n, xy, SSGL_AUTO);
    ssgl_release(ctx);
    STRATSAMP_FREE(ctx);
    return r;
}

#ifdef STRATSAMP_GL_DLOPEN
/* The first of names that dlopen loads, or NULL with the reason in the log. The library stays
   loaded until the process ends: unloading a GL driver while the process may still hold its
   objects is not safe, and loading it again only counts a reference. */
static void *ssgl__dlopen(ssgl_context *ctx, const char *const *names, size_t count)
{
    size_t j, at = 0;
    const char *why = NULL;
    for (j = 0; j < count; ++j) {
        void *lib = dlopen(names[j], RTLD_NOW | RTLD_LOCAL);
        if (lib) return lib;
        why = dlerror();
    }
    ctx->log[0] = 0;
    for (j = 0; j < count && at < 400u; ++j)
        at += (size_t)snprintf(ctx->log + at, sizeof ctx->log - at, "%s%.100s", j ? ", " : "",
                               names[j]);
    if (at < sizeof ctx->log)
        snprintf(ctx->log + at, sizeof ctx->log - at, ": none loads (%.300s)",
                 why ? why : "dlopen gave no reason");
    return NULL;
}

/* dlsym into the function pointer at fn. */
static int ssgl__dlsym(void *lib, const char *name, void *fn)
{
    void *p = dlsym(lib, name);
    if (p) memcpy(fn, &p, sizeof p);
    return p != NULL;
}
#endif

/* GL_VERSION of the current context through load, copied (cut) into out; "" when none. */
static void ssgl__version_of(ssgl__loadfn load, void *user, char *out, size_t size)
{
    const unsigned char *(SSGL__APIENTRY * getstring)(unsigned int);
    const char *v = NULL;
    void *p = load(user, "glGetString");
    if (p) {
        memcpy(&getstring, &p, sizeof p);
        v = (const char *)getstring(SSGL__VERSION);
    }
    snprintf(out, size, "%s", v ? v : "");
}
#endif

#ifdef STRATSAMP_GL_OSMESA
#ifndef STRATSAMP_GL_OSMESA_LIBS
#define STRATSAMP_GL_OSMESA_LIBS "libOSMesa.so.8", "libOSMesa.so"
#endif
#ifdef STRATSAMP_GL_DLOPEN
typedef void *ssgl__osm_context;
typedef void (*ssgl__osm_proc)(void);
typedef unsigned char ssgl__osm_bool;
typedef unsigned int ssgl__osm_enum;
typedef int ssgl__osm_sizei;
#define SSGL__OSMAPI SSGL__APIENTRY
#else
typedef OSMesaContext ssgl__osm_context;
typedef OSMESAproc ssgl__osm_proc;
typedef GLboolean ssgl__osm_bool;
typedef GLenum ssgl__osm_enum;
typedef GLsizei ssgl__osm_sizei;
#define SSGL__OSMAPI GLAPIENTRY
#endif
/* <GL/osmesa.h>'s values */
#define SSGL__OSMESA_FORMAT 0x22
#define SSGL__OSMESA_RGBA 0x1908 /* GL_RGBA */
#define SSGL__OSMESA_DEPTH_BITS 0x30
#define SSGL__OSMESA_PROFILE 0x33
#define SSGL__OSMESA_CORE_PROFILE 0x34
#define SSGL__OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define SSGL__OSMESA_CONTEXT_MINOR_VERSION 0x37
#define SSGL__UNSIGNED_BYTE 0x1401u

#define SSGL__OSMESA_FUNCS(X)                                                                \
    X(ssgl__osm_context, CreateContextAttribs, (const int *attr, ssgl__osm_context share))   \
    X(ssgl__osm_bool, MakeCurrent,                                                           \
      (ssgl__osm_context c, void *buf, ssgl__osm_enum type, ssgl__osm_sizei w,              \
       ssgl__osm_sizei h))                                                                   \
    X(ssgl__osm_proc, GetProcAddress, (const char *name))                                    \
    X(void, DestroyContext, (ssgl__osm_context c))

#define SSGL__MEMBER(ret, name, args) ret(SSGL__OSMAPI *name) args;
typedef struct ssgl__osmesa_api {
    SSGL__OSMESA_FUNCS(SSGL__MEMBER)
} ssgl__osmesa_api;
#undef SSGL__MEMBER

/* ssgl_release after a failed init: the log (its explanation) stays. */
static void ssgl__release_keep_log(ssgl_context *ctx)
{
    ssgl__drop_gl(ctx);
    ssgl__drop_platform(ctx);
    ssgl__clear(ctx, 0);
}

static int ssgl__osmesa_api_load(ssgl_context *ctx, ssgl__osmesa_api *api)
{
#ifdef STRATSAMP_GL_DLOPEN
    static const char *const names[] = {STRATSAMP_GL_OSMESA_LIBS};
    if (!ctx->lib__) ctx->lib__ = ssgl__dlopen(ctx, names, sizeof names / sizeof names[0]);
    if (!ctx->lib__) return SSGL_ERR_NO_CONTEXT;
#define SSGL__SYM(ret, name, args)                                                           \
    if (!ssgl__dlsym(ctx->lib__, "OSMesa" #name, &api->name)) {                              \
        ssgl__say(ctx, "libOSMesa has no OSMesa" #name " (Mesa 12 or newer has)");           \
        return SSGL_ERR_NO_CONTEXT;                                                          \
    }
    SSGL__OSMESA_FUNCS(SSGL__SYM)
#undef SSGL__SYM
#else
#define SSGL__LINKED(ret, name, args) api->name = OSMesa##name;
    (void)ctx;
    SSGL__OSMESA_FUNCS(SSGL__LINKED)
#undef SSGL__LINKED
#endif
    return SS_OK;
}

static void *ssgl__osmesa_load(void *user, const char *name)
{
    ssgl__osm_proc f = ((ssgl__osmesa_api *)user)->GetProcAddress(name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}

/* An RGBA context, core major.minor (0.0: OSMesa's default), or NULL. */
static ssgl__osm_context ssgl__osmesa_create(ssgl__osmesa_api *api, int major, int minor)
{
    int attr[12], k = 0;
    attr[k++] = SSGL__OSMESA_FORMAT;
    attr[k++] = SSGL__OSMESA_RGBA;
    attr[k++] = SSGL__OSMESA_DEPTH_BITS;
    attr[k++] = 0;
    if (major) {
        attr[k++] = SSGL__OSMESA_PROFILE;
        attr[k++] = SSGL__OSMESA_CORE_PROFILE;
        attr[k++] = SSGL__OSMESA_CONTEXT_MAJOR_VERSION;
        attr[k++] = major;
        attr[k++] = SSGL__OSMESA_CONTEXT_MINOR_VERSION;
        attr[k++] = minor;
    }
    attr[k] = 0;
    return api->CreateContextAttribs(attr, NULL);
}

/* No core 4.5 or 3.3 context: OSMesa's default one names the GL version there is. */
static int ssgl__osmesa_version(ssgl_context *ctx, ssgl__osmesa_api *api)
{
    char v[128];
    ssgl__osm_context om = ssgl__osmesa_create(api, 0, 0);
    v[0] = 0;
    if (om && api->MakeCurrent(om, ctx->pbuf__, SSGL__UNSIGNED_BYTE, 1, 1))
        ssgl__version_of(ssgl__osmesa_load, api, v, sizeof v);
    if (om) api->DestroyContext(om);
    if (!v[0]) {
        ssgl__say(ctx, "OSMesaCreateContextAttribs gave no context (core 4.5, core 3.3, default)");
        return SSGL_ERR_NO_CONTEXT;
    }
    snprintf(ctx->log, sizeof ctx->log,
             "OSMesa gives no core 4.5 or 3.3 context; its GL_VERSION is \"%s\" (stratsamp_gl "
             "needs GL 3.3 core or GLES 3.0)", v);
    return SSGL_ERR_VERSION;
}

SSGLDEF int ssgl_init_osmesa(ssgl_context *ctx)
{
    static const int versions[2][2] = {{4, 5}, {3, 3}};
    ssgl__osmesa_api api;
    ssgl__osm_context om = NULL;
    int v, r;
    if (!ctx) return SS_ERR_NULL;
    memset(ctx, 0, sizeof *ctx);
    r = ssgl__osmesa_api_load(ctx, &api);
    if (r < 0) return r;
    for (v = 0; v < 2 && !om; ++v) om = ssgl__osmesa_create(&api, versions[v][0], versions[v][1]);
    if (!om) return ssgl__osmesa_version(ctx, &api);
    ctx->platform = SSGL_OSMESA;
    ctx->plat__[0] = (void *)om;
    if (!api.MakeCurrent(om, ctx->pbuf__, SSGL__UNSIGNED_BYTE, 1, 1)) {
        ssgl__release_keep_log(ctx);
        ssgl__say(ctx, "OSMesaMakeCurrent failed");
        return SSGL_ERR_NO_CONTEXT;
    }
    r = ssgl__init(ctx, ssgl__osmesa_load, &api);
    if (r < 0) ssgl__release_keep_log(ctx);
    return r;
}

SSGLDEF int ssgl_generate_osmesa(ss_kind kind, uint32_t seed, uint32_t n, float *xy)
{
    return ssgl__generate_headless(ssgl_init_osmesa, kind, seed, n, xy);
}
#endif /* STRATSAMP_GL_OSMESA */

#ifdef STRATSAMP_GL_EGL
#ifndef STRATSAMP_GL_EGL_LIBS
#define STRATSAMP_GL_EGL_LIBS "libEGL.so.1", "libEGL.so"
#endif
#ifdef STRATSAMP_GL_DLOPEN
typedef void *ssgl__egl_display;
typedef void *ssgl__egl_context;
typedef void *ssgl__egl_config;
typedef void *ssgl__egl_surface;
typedef int32_t ssgl__egl_int;
typedef unsigned int ssgl__egl_bool;
typedef unsigned int ssgl__egl_enum;
typedef void (*ssgl__egl_proc)(void);
#define SSGL__EGLAPI SSGL__APIENTRY
#else
typedef EGLDisplay ssgl__egl_display;
typedef EGLContext ssgl__egl_context;
typedef EGLConfig ssgl__egl_config;
typedef EGLSurface ssgl__egl_surface;
typedef EGLint ssgl__egl_int;
typedef EGLBoolean ssgl__egl_bool;
typedef EGLenum ssgl__egl_enum;
typedef __eglMustCastToProperFunctionPointerType ssgl__egl_proc;
#define SSGL__EGLAPI EGLAPIENTRY
#endif
/* <EGL/egl.h> and <EGL/eglext.h>'s values */
#define SSGL__EGL_NONE 0x3038
#define SSGL__EGL_VENDOR 0x3053
#define SSGL__EGL_EXTENSIONS 0x3055
#define SSGL__EGL_OPENGL_API 0x30A2u
#define SSGL__EGL_OPENGL_ES_API 0x30A0u
#define SSGL__EGL_SURFACE_TYPE 0x3033
#define SSGL__EGL_PBUFFER_BIT 0x0001
#define SSGL__EGL_RENDERABLE_TYPE 0x3040
#define SSGL__EGL_OPENGL_BIT 0x0008
#define SSGL__EGL_OPENGL_ES2_BIT 0x0004
#define SSGL__EGL_OPENGL_ES3_BIT 0x0040
#define SSGL__EGL_WIDTH 0x3057
#define SSGL__EGL_HEIGHT 0x3056
#define SSGL__EGL_CONTEXT_MAJOR_VERSION 0x3098 /* = EGL_CONTEXT_CLIENT_VERSION */
#define SSGL__EGL_CONTEXT_MINOR_VERSION 0x30FB
#define SSGL__EGL_CONTEXT_OPENGL_PROFILE_MASK 0x30FD
#define SSGL__EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT 0x0001
#define SSGL__EGL_PLATFORM_DEVICE_EXT 0x313Fu
#define SSGL__EGL_PLATFORM_SURFACELESS_MESA 0x31DDu
#define SSGL__EGL_TRACK_REFERENCES_KHR 0x3352
#define SSGL__EGL_MAX_DEVICES 16

#define SSGL__EGL_FUNCS(X)                                                                   \
    X(ssgl__egl_int, GetError, (void))                                                       \
    X(const char *, QueryString, (ssgl__egl_display d, ssgl__egl_int name))                  \
    X(ssgl__egl_proc, GetProcAddress, (const char *name))                                    \
    X(ssgl__egl_bool, Initialize, (ssgl__egl_display d, ssgl__egl_int *major,               \
                                   ssgl__egl_int *minor))                                    \
    X(ssgl__egl_bool, Terminate, (ssgl__egl_display d))                                      \
    X(ssgl__egl_bool, BindAPI, (ssgl__egl_enum api))                                         \
    X(ssgl__egl_bool, ChooseConfig, (ssgl__egl_display d, const ssgl__egl_int *attr,        \
                                     ssgl__egl_config *configs, ssgl__egl_int size,          \
                                     ssgl__egl_int *count))                                  \
    X(ssgl__egl_context, CreateContext, (ssgl__egl_display d, ssgl__egl_config config,      \
                                         ssgl__egl_context share, const ssgl__egl_int *attr)) \
    X(ssgl__egl_bool, DestroyContext, (ssgl__egl_display d, ssgl__egl_context c))            \
    X(ssgl__egl_surface, CreatePbufferSurface, (ssgl__egl_display d, ssgl__egl_config config, \
                                                const ssgl__egl_int *attr))                  \
    X(ssgl__egl_bool, DestroySurface, (ssgl__egl_display d, ssgl__egl_surface s))            \
    X(ssgl__egl_bool, MakeCurrent, (ssgl__egl_display d, ssgl__egl_surface draw,            \
                                    ssgl__egl_surface read, ssgl__egl_context c))            \
    X(ssgl__egl_context, GetCurrentContext, (void))

#define SSGL__MEMBER(ret, name, args) ret(SSGL__EGLAPI *name) args;
typedef struct ssgl__egl_api {
    SSGL__EGL_FUNCS(SSGL__MEMBER)
    /* extensions, through eglGetProcAddress (NULL where EGL has none) */
    ssgl__egl_bool(SSGL__EGLAPI *QueryDevicesEXT)(ssgl__egl_int max, void **devices,
                                                   ssgl__egl_int *count);
    const char *(SSGL__EGLAPI *QueryDeviceStringEXT)(void *device, ssgl__egl_int name);
    ssgl__egl_display(SSGL__EGLAPI *GetPlatformDisplayEXT)(ssgl__egl_enum platform,
                                                            void *native,
                                                            const ssgl__egl_int *attr);
} ssgl__egl_api;
#undef SSGL__MEMBER

/* Whether the space-separated list (NULL: empty) has the word name. */
static int ssgl__has_word(const char *list, const char *name)
{
    size_t l = strlen(name);
    while (list && *list) {
        while (*list == ' ') ++list;
        if (strncmp(list, name, l) == 0 && (list[l] == ' ' || list[l] == 0)) return 1;
        while (*list && *list != ' ') ++list;
    }
    return 0;
}

static void ssgl__egl_ext(ssgl__egl_api *api, const char *name, void *fn)
{
    ssgl__egl_proc f = api->GetProcAddress(name);
    memcpy(fn, &f, sizeof f);
}

static int ssgl__egl_api_load(ssgl_context *ctx, ssgl__egl_api *api)
{
#ifdef STRATSAMP_GL_DLOPEN
    static const char *const names[] = {STRATSAMP_GL_EGL_LIBS};
    if (!ctx->lib__) ctx->lib__ = ssgl__dlopen(ctx, names, sizeof names / sizeof names[0]);
    if (!ctx->lib__) return SSGL_ERR_NO_CONTEXT;
#define SSGL__SYM(ret, name, args)                                                           \
    if (!ssgl__dlsym(ctx->lib__, "egl" #name, &api->name)) {                                 \
        ssgl__say(ctx, "libEGL has no egl" #name);                                           \
        return SSGL_ERR_NO_CONTEXT;                                                          \
    }
    SSGL__EGL_FUNCS(SSGL__SYM)
#undef SSGL__SYM
#else
#define SSGL__LINKED(ret, name, args) api->name = egl##name;
    (void)ctx;
    SSGL__EGL_FUNCS(SSGL__LINKED)
#undef SSGL__LINKED
#endif
    ssgl__egl_ext(api, "eglQueryDevicesEXT", &api->QueryDevicesEXT);
    ssgl__egl_ext(api, "eglQueryDeviceStringEXT", &api->QueryDeviceStringEXT);
    ssgl__egl_ext(api, "eglGetPlatformDisplayEXT", &api->GetPlatformDisplayEXT);
    return SS_OK;
}

static void *ssgl__egl_load(void *user, const char *name)
{
    ssgl__egl_proc f = ((ssgl__egl_api *)user)->GetProcAddress(name);
    void *p;
    memcpy(&p, &f, sizeof p);
    return p;
}

/* Makes a context current on the display in ctx->plat__[0]: GLES (es) or desktop GL core,
   major.minor (0: the API's default context), without a surface where the display can
   (EGL_KHR_surfaceless_context), else on a 1x1 pbuffer. Leaves its handles in ctx->plat__
   and returns 1; 0 when EGL gave none. */
static int ssgl__egl_make(ssgl_context *ctx, ssgl__egl_api *egl, int es, int major, int minor,
                          int surfaceless, int configless)
{
    ssgl__egl_display dpy = ctx->plat__[0];
    ssgl__egl_int cfg_attr[5], ctx_attr[7], pb_attr[5], count = 0, k = 0;
    ssgl__egl_config cfg = NULL;
    ssgl__egl_context c;
    ssgl__egl_surface s = NULL;
    if (!egl->BindAPI(es ? SSGL__EGL_OPENGL_ES_API : SSGL__EGL_OPENGL_API)) return 0;
    cfg_attr[0] = SSGL__EGL_RENDERABLE_TYPE;
    cfg_attr[1] = !es ? SSGL__EGL_OPENGL_BIT
                      : major >= 3 ? SSGL__EGL_OPENGL_ES3_BIT : SSGL__EGL_OPENGL_ES2_BIT;
    cfg_attr[2] = SSGL__EGL_SURFACE_TYPE;
    cfg_attr[3] = SSGL__EGL_PBUFFER_BIT;
    cfg_attr[4] = SSGL__EGL_NONE;
    if (SSGL_TEST_HOOK(ctx, "egl: no config") ||
        !egl->ChooseConfig(dpy, cfg_attr, &cfg, 1, &count) || count < 1) {
        if (!configless || !surfaceless) return 0;
        cfg = NULL; /* EGL_KHR_no_config_context */
    }
    if (major) {
        ctx_attr[k++] = SSGL__EGL_CONTEXT_MAJOR_VERSION;
        ctx_attr[k++] = major;
        ctx_attr[k++] = SSGL__EGL_CONTEXT_MINOR_VERSION;
        ctx_attr[k++] = minor;
        if (!es) {
            ctx_attr[k++] = SSGL__EGL_CONTEXT_OPENGL_PROFILE_MASK;
            ctx_attr[k++] = SSGL__EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT;
        }
    } else if (es) {
        ctx_attr[k++] = SSGL__EGL_CONTEXT_MAJOR_VERSION;
        ctx_attr[k++] = 2;
    }
    ctx_attr[k] = SSGL__EGL_NONE;
    c = egl->CreateContext(dpy, cfg, NULL, ctx_attr);
    if (!c) return 0;
    if (!surfaceless) {
        pb_attr[0] = SSGL__EGL_WIDTH;
        pb_attr[1] = 1;
        pb_attr[2] = SSGL__EGL_HEIGHT;
        pb_attr[3] = 1;
        pb_attr[4] = SSGL__EGL_NONE;
        s = egl->CreatePbufferSurface(dpy, cfg, pb_attr);
    }
    if ((!surfaceless && !s) || !egl->MakeCurrent(dpy, s, s, c)) {
        if (s) egl->DestroySurface(dpy, s);
        egl->DestroyContext(dpy, c);
        return 0;
    }
    ctx->plat__[1] = c;
    ctx->plat__[2] = s;
    return 1;
}

/* Destroys the context and surface in ctx->plat__ (not the display). */
static void ssgl__egl_unmake(ssgl_context *ctx, ssgl__egl_api *egl)
{
    ssgl__egl_display dpy = ctx->plat__[0];
    if (ctx->plat__[1] && egl->GetCurrentContext() == ctx->plat__[1])
        egl->MakeCurrent(dpy, NULL, NULL, NULL);
    if (ctx->plat__[2]) egl->DestroySurface(dpy, ctx->plat__[2]);
    if (ctx->plat__[1]) egl->DestroyContext(dpy, ctx->plat__[1]);
    ctx->plat__[1] = ctx->plat__[2] = NULL;
}

/* No context of the versions asked for: the default GL and GLES contexts name the versions
   there are. */
static int ssgl__egl_version(ssgl_context *ctx, ssgl__egl_api *egl, int surfaceless,
                             int configless)
{
    char v[2][128];
    int es;
    for (es = 0; es < 2; ++es) {
        v[es][0] = 0;
        if (ssgl__egl_make(ctx, egl, es, 0, 0, surfaceless, configless)) {
            ssgl__version_of(ssgl__egl_load, egl, v[es], sizeof v[es]);
            ssgl__egl_unmake(ctx, egl);
        }
    }
    if (!v[0][0] && !v[1][0]) {
        snprintf(ctx->log, sizeof ctx->log, "the display gives no context (EGL error 0x%04x)",
                 (unsigned)egl->GetError());
        return SSGL_ERR_NO_CONTEXT;
    }
    snprintf(ctx->log, sizeof ctx->log,
             "no GL 4.3 / 3.3 core or GLES 3.1 / 3.0 context; the display's GL_VERSION is "
             "\"%s\" for GL and \"%s\" for GLES (stratsamp_gl needs GL 3.3 core or GLES 3.0)",
             v[0][0] ? v[0] : "none", v[1][0] ? v[1] : "none");
    return SSGL_ERR_VERSION;
}

/* The contexts ssgl_init_egl asks for, best first, {GLES, major, minor}: GL 4.3 core and
   GLES 3.1 have compute shaders (llvmpipe and NVIDIA's driver give GL 4.3 core; GLES-only
   drivers 3.1), GL 3.3 core and GLES 3.0 the fragment path. */
static const int ssgl__egl_versions[4][3] = {{0, 4, 3}, {1, 3, 1}, {0, 3, 3}, {1, 3, 0}};

/* One display: initialise it, make the best context of ssgl__egl_versions current and
   ssgl__init on it. On failure the display is left (terminated only where EGL counts
   references) and ctx is cleared but its log. */
static int ssgl__egl_try_display(ssgl_context *ctx, ssgl__egl_api *egl, ssgl__egl_enum platform,
                                 void *native, const ssgl__egl_int *attr)
{
    ssgl__egl_display dpy = egl->GetPlatformDisplayEXT(platform, native, attr);
    const char *ext;
    int v, r = SSGL_ERR_NO_CONTEXT, made = 0, surfaceless, configless;
    if (!dpy || !egl->Initialize(dpy, NULL, NULL)) {
        snprintf(ctx->log, sizeof ctx->log, "eglInitialize failed (EGL error 0x%04x)",
                 (unsigned)egl->GetError());
        return SSGL_ERR_NO_CONTEXT;
    }
    ctx->plat__[0] = dpy;
    ext = egl->QueryString(dpy, SSGL__EGL_EXTENSIONS);
    surfaceless = ssgl__has_word(ext, "EGL_KHR_surfaceless_context") &&
                  !SSGL_TEST_HOOK(ctx, "egl: pbuffer");
    configless = ssgl__has_word(ext, "EGL_KHR_no_config_context") ||
                 ssgl__has_word(ext, "EGL_MESA_configless_context");
    for (v = 0; v < 4; ++v) {
        const int *t = ssgl__egl_versions[v];
        if (!t[0] && SSGL_TEST_HOOK(ctx, "egl: GLES only")) continue;
        if (!ssgl__egl_make(ctx, egl, t[0], t[1], t[2], surfaceless, configless)) continue;
        made = 1;
        r = ssgl__init(ctx, ssgl__egl_load, egl);
        if (r == SS_OK) {
            ctx->platform = SSGL_EGL;
            return SS_OK;
        }
        ssgl__drop_gl(ctx);
        ssgl__egl_unmake(ctx, egl);
        ssgl__clear(ctx, 1);
    }
    if (!made) r = ssgl__egl_version(ctx, egl, surfaceless, configless);
    if (ctx->plat_ref__) egl->Terminate(dpy);
    ctx->plat__[0] = NULL;
    return r;
}

SSGLDEF int ssgl_init_egl(ssgl_context *ctx)
{
    ssgl__egl_api egl;
    const char *cext;
    void *dev[SSGL__EGL_MAX_DEVICES];
    ssgl__egl_int ndev = 0, ref_attr[3];
    int r, j, pass, best = 0, tried = 0;
    char keep[400], where[48];
    if (!ctx) return SS_ERR_NULL;
    memset(ctx, 0, sizeof *ctx);
    r = ssgl__egl_api_load(ctx, &egl);
    if (r < 0) return r;
    cext = egl.QueryString(NULL, SSGL__EGL_EXTENSIONS); /* client extensions (EGL 1.5) */
    if (!egl.GetPlatformDisplayEXT || !ssgl__has_word(cext, "EGL_EXT_platform_base")) {
        ssgl__say(ctx, "EGL lacks EGL_EXT_platform_base: no headless display");
        return SSGL_ERR_NO_CONTEXT;
    }
    /* where EGL counts references to a display, ssgl_release can terminate its own */
    ctx->plat_ref__ = ssgl__has_word(cext, "EGL_KHR_display_reference");
    ref_attr[0] = ctx->plat_ref__ ? SSGL__EGL_TRACK_REFERENCES_KHR : SSGL__EGL_NONE;
    ref_attr[1] = 1;
    ref_attr[2] = SSGL__EGL_NONE;
    if (ssgl__has_word(cext, "EGL_EXT_platform_device") &&
        ssgl__has_word(cext, "EGL_EXT_device_enumeration") && egl.QueryDevicesEXT &&
        !SSGL_TEST_HOOK(ctx, "egl: no device")) {
        if (!egl.QueryDevicesEXT(SSGL__EGL_MAX_DEVICES, dev, &ndev) || ndev < 0) ndev = 0;
        if (ndev > SSGL__EGL_MAX_DEVICES) ndev = SSGL__EGL_MAX_DEVICES;
    }
    keep[0] = 0;
    /* the GPUs first, then software devices (Mesa's llvmpipe), then Mesa's surfaceless
       platform */
    for (pass = 0; pass < 3; ++pass)
        for (j = 0; j < (pass < 2 ? (int)ndev : 1); ++j) {
            if (pass < 2) {
                const char *dext = egl.QueryDeviceStringEXT
                                       ? egl.QueryDeviceStringEXT(dev[j], SSGL__EGL_EXTENSIONS)
                                       : NULL;
                if (ssgl__has_word(dext, "EGL_MESA_device_software") != (pass == 1)) continue;
                snprintf(where, sizeof where, "EGL device %d: ", j);
                r = ssgl__egl_try_display(ctx, &egl, SSGL__EGL_PLATFORM_DEVICE_EXT, dev[j],
                                          ref_attr);
            } else {
                if (!ssgl__has_word(cext, "EGL_MESA_platform_surfaceless")) continue;
                snprintf(where, sizeof where, "EGL surfaceless platform: ");
                r = ssgl__egl_try_display(ctx, &egl, SSGL__EGL_PLATFORM_SURFACELESS_MESA, NULL,
                                          ref_attr);
            }
            if (r == SS_OK) return SS_OK;
            ++tried;
            /* the first failure explains best, unless a later one found a context */
            if (!best || (best == SSGL_ERR_NO_CONTEXT && r != SSGL_ERR_NO_CONTEXT)) {
                best = r;
                snprintf(keep, sizeof keep, "%s%.340s", where, ctx->log);
            }
        }
    if (!tried) {
        ssgl__say(ctx, "EGL has neither a device (EGL_EXT_platform_device) nor Mesa's "
                       "surfaceless platform (EGL_MESA_platform_surfaceless)");
        return SSGL_ERR_NO_CONTEXT;
    }
    ssgl__say(ctx, keep);
    return best;
}

SSGLDEF int ssgl_generate_egl(ss_kind kind, uint32_t seed, uint32_t n, float *xy)
{
    return ssgl__generate_headless(ssgl_init_egl, kind, seed, n, xy);
}
#endif /* STRATSAMP_GL_EGL */

#if defined(STRATSAMP_GL_OSMESA) || defined(STRATSAMP_GL_EGL)
SSGLDEF int ssgl_init_headless(ssgl_context *ctx)
{
    int r = SSGL_ERR_NO_CONTEXT;
    if (!ctx) return SS_ERR_NULL;
#ifdef STRATSAMP_GL_OSMESA
    r = ssgl_init_osmesa(ctx);
    if (r == SS_OK) return r;
#ifdef STRATSAMP_GL_EGL
    {
        char first[420];
        int r0 = r;
        snprintf(first, sizeof first, "OSMesa: %.380s; EGL: ", ctx->log);
        r = ssgl_init_egl(ctx);
        if (r == SS_OK) return r;
        ssgl__log_prefix(ctx, first);
        if (r == SSGL_ERR_NO_CONTEXT) r = r0;
    }
#else
    ssgl__log_prefix(ctx, "OSMesa: ");
#endif
#else
    r = ssgl_init_egl(ctx);
    if (r == SS_OK) return r;
    ssgl__log_prefix(ctx, "EGL: ");
#endif
    return r;
}

static void ssgl__drop_platform(ssgl_context *ctx)
{
#ifdef STRATSAMP_GL_OSMESA
    if (ctx->platform == SSGL_OSMESA && ctx->plat__[0]) {
        ssgl__osmesa_api api;
        if (ssgl__osmesa_api_load(ctx, &api) == SS_OK)
            api.DestroyContext((ssgl__osm_context)ctx->plat__[0]);
    }
#endif
#ifdef STRATSAMP_GL_EGL
    if (ctx->platform == SSGL_EGL && ctx->plat__[0]) {
        ssgl__egl_api egl;
        if (ssgl__egl_api_load(ctx, &egl) == SS_OK) {
            ssgl__egl_unmake(ctx, &egl);
            if (ctx->plat_ref__) egl.Terminate(ctx->plat__[0]);
        }
    }
#endif
    ctx->platform = 0;
    ctx->plat__[0] = ctx->plat__[1] = ctx->plat__[2] = NULL;
}
#endif

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_GL_IMPLEMENTATION_DONE */
#endif /* STRATSAMP_GL_IMPLEMENTATION */

/* =============================================================================================
   The GLSL renderer sampler: implementation
   =========================================================================================== */
#ifdef STRATSAMP_GL_IMPLEMENTATION
#ifndef STRATSAMP_GL_SAMPLER_IMPLEMENTATION_DONE
#define STRATSAMP_GL_SAMPLER_IMPLEMENTATION_DONE

#ifdef __cplusplus
extern "C" {
#endif

/* The GLSL constants come from SS_KIND_LIST (every kind's name and id, and as bit masks the
   kinds with random access, whose GLSL is below, the sequences, and the sets the padding
   permutes), and the flag is stratsamp.h's (checked here; STRATSAMP_NO_SAMPLER, which removes
   the CPU sampler, leaves the GLSL one). */
#define SSGL__BLUE_NOISE 1u
typedef char ssgl__sampler_kinds_check[SS_KIND_COUNT <= 32 ? 1 : -1]; /* the masks' bits */
#define SSGL__KIND_CONST(kind, id, name, family, fn, access, order, out, limit) \
    "const uint SS_" #kind " = " #id "u;\n"
#define SSGL__BIT_AT(id) " | (1u << " #id "u)"
#define SSGL__BIT_BATCH(id)
#define SSGL__KIND_AT(kind, id, name, family, fn, access, order, out, limit) SSGL__BIT_##access(id)
#define SSGL__BIT_SEQ_SEQ(id) " | (1u << " #id "u)"
#define SSGL__BIT_SEQ_IID(id) " | (1u << " #id "u)"
#define SSGL__BIT_SEQ_SET(id)
#define SSGL__BIT_SEQ_SHUF(id)
/* PRE (PMJ) has no GPU generator, so no GLSL order: ss__owen_pre has no twin */
#define SSGL__BIT_SEQ_PRE(id)
#define SSGL__KIND_SEQ(kind, id, name, family, fn, access, order, out, limit) SSGL__BIT_SEQ_##order(id)
#define SSGL__BIT_SET_SET(id) " | (1u << " #id "u)"
#define SSGL__BIT_SET_SEQ(id)
#define SSGL__BIT_SET_IID(id)
#define SSGL__BIT_SET_SHUF(id)
#define SSGL__BIT_SET_PRE(id)
#define SSGL__KIND_SET(kind, id, name, family, fn, access, order, out, limit) SSGL__BIT_SET_##order(id)
#define SSGL__BIT_IID_IID(id) " | (1u << " #id "u)"
#define SSGL__BIT_IID_SEQ(id)
#define SSGL__BIT_IID_SET(id)
#define SSGL__BIT_IID_SHUF(id)
#define SSGL__BIT_IID_PRE(id)
#define SSGL__KIND_IID(kind, id, name, family, fn, access, order, out, limit) SSGL__BIT_IID_##order(id)
/* the per-kind entry points ss_sample2u_<fn> ... ss_sample1f_<fn> of the kinds with random access */
#define SSGL__ENTRY(kind, fn, type, form)                                                        \
    #type " ss_sample" #form "_" #fn "(uint spp, uint seed, uint flags, uvec2 pixel, uint index, "   \
          "uint slot)\n{\n    return ss_sample" #form "(SS_" #kind ", spp, seed, flags, pixel, "       \
          "index, slot);\n}\n"
#define SSGL__ENTRY_AT(kind, fn)                                                                 \
    SSGL__ENTRY(kind, fn, uvec2, 2u) SSGL__ENTRY(kind, fn, vec2, 2f) SSGL__ENTRY(kind, fn, uint, 1u) \
        SSGL__ENTRY(kind, fn, float, 1f)
#define SSGL__ENTRY_BATCH(kind, fn)
#define SSGL__KIND_ENTRY(kind, id, name, family, fn, access, order, out, limit) SSGL__ENTRY_##access(kind, fn)
#ifdef SS_SAMPLER_BLUE_NOISE
typedef char ssgl__sampler_flag_check[SS_SAMPLER_BLUE_NOISE == SSGL__BLUE_NOISE ? 1 : -1];
#endif
/* the context's program slot of ssgl_sampler_eval */
#define SSGL__SAMPLER_PROG 6
typedef char ssgl__sampler_prog_check[SSGL__NPROG > SSGL__SAMPLER_PROG ? 1 : -1];

/* The sampler in GLSL. Each function repeats the C function of stratsamp.h named beside it,
   step by step, with the same constants: GLSL's uint arithmetic wraps modulo 2^32 as
   uint32_t does, products of 64 bits are umulExtended, quotients of 64 bits exact long
   division in 32-bit steps. One string (ssgl_sampler_glsl returns it whole): longer than the
   4095 characters C99 promises for a literal, which every compiler stratsamp_gl.h is built
   with exceeds (each piece stays below it; MSVC's limit is 16380 a piece, 65535 in all). */
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Woverlength-strings"
#endif
static const char ssgl__sampler_src[] =
    "precision highp float;\n"
    "precision highp int;\n"
    /* The kinds (their ss_kind values, from SS_KIND_LIST) and the flag; the kinds with random
       access (which the GLSL has), the sequences, the sets the padding permutes */
    SS_KIND_LIST(SSGL__KIND_CONST)
    "const uint SS_SAMPLER_BLUE_NOISE = 1u;\n"
    "const uint SSI_RANDOM_ACCESS = 0u" SS_KIND_LIST(SSGL__KIND_AT) ";\n"
    "const uint SSI_SEQUENCES = 0u" SS_KIND_LIST(SSGL__KIND_SEQ) ";\n"
    "const uint SSI_SETS = 0u" SS_KIND_LIST(SSGL__KIND_SET) ";\n"
    "const uint SSI_IID = 0u" SS_KIND_LIST(SSGL__KIND_IID) ";\n"
    /* ss__hash (lowbias32), ss__key, ss__rand */
    "uint ssi_hash(uint x)\n"
    "{\n"
    "    x ^= x >> 16;\n"
    "    x *= 0x7feb352du;\n"
    "    x ^= x >> 15;\n"
    "    x *= 0x846ca68bu;\n"
    "    x ^= x >> 16;\n"
    "    return x;\n"
    "}\n"
    "uint ssi_key(uint seed, uint dim)\n"
    "{\n"
    "    return ssi_hash(ssi_hash(seed ^ 0xa511e9b3u) + 0x9e3779b9u * (dim + 1u));\n"
    "}\n"
    "uint ssi_rand(uint key, uint i) { return ssi_hash((i ^ key) * ((key >> 1) | 1u)); }\n"
    /* ss__owen_rev (Burley 2020, Vegdahl's constants) and ss__owen_seed; ssi_owen(v, h) is
       ss__reverse(ss__owen_rev(v, h)): the Owen scramble of the bit-reversed word v */
    "uint ssi_owen_rev(uint r, uint h)\n"
    "{\n"
    "    r ^= r * 0x3d20adeau;\n"
    "    r += h;\n"
    "    r *= (h >> 16) | 1u;\n"
    "    r ^= r * 0x05526c56u;\n"
    "    r ^= r * 0x53a22864u;\n"
    "    return r;\n"
    "}\n"
    "uint ssi_owen_seed(uint seed) { return ssi_hash(seed ^ 0x79c68e4au); }\n"
    "uint ssi_owen(uint v, uint h) { return bitfieldReverse(ssi_owen_rev(v, h)); }\n"
    /* ss__sobol_d1r: the second Sobol dimension, bit-reversed */
    "uint ssi_sobol_d1r(uint i)\n"
    "{\n"
    "    i ^= (i >> 1) & 0x55555555u;\n"
    "    i ^= (i >> 2) & 0x33333333u;\n"
    "    i ^= (i >> 4) & 0x0f0f0f0fu;\n"
    "    i ^= (i >> 8) & 0x00ff00ffu;\n"
    "    i ^= i >> 16;\n"
    "    return i;\n"
    "}\n"
    /* ss_pad_seed, and ss__owen_low (the Owen scramble of the low m bits of j, 1 <= m <= 31) */
    "uint ssi_pad_seed(uint seed, uint d)\n"
    "{\n"
    "    return d != 0u ? ssi_key(seed ^ 0x2545f491u, d) : seed;\n"
    "}\n"
    "uint ssi_owen_low(uint j, uint m, uint h)\n"
    "{\n"
    "    return ssi_owen(bitfieldReverse(j << (32u - m)), h) >> (32u - m);\n"
    "}\n"
    /* ss__pad_low: ss__owen_low, or with pre ss__owen_pre, its flips below j's leading one
       alone (a sequence's order at spp not a power of two: every power-of-two prefix maps
       onto itself) */
    "uint ssi_pad_low(uint j, uint m, uint h, bool pre)\n"
    "{\n"
    "    uint below = !pre ? 0xffffffffu : j > 1u ? (1u << uint(findMSB(j))) - 1u : 0u;\n"
    "    return j ^ ((ssi_owen_low(j, m, h) ^ j) & below);\n"
    "}\n"
    /* ss__pad_seq past the pattern (i >= n: no cycle walk); the walk for i < n is
       ssi_sample's stage 0 */
    "uint ssi_pad_seq_past(uint n, uint m, uint h, uint hh, uint i)\n"
    "{\n"
    "    uint mask = (1u << m) - 1u;\n"
    "    if (i <= mask) return i;\n"
    "    uint q = i >> m, k = uint(findMSB(q));\n"
    "    if (k != 0u) q = (1u << k) | ssi_owen_low(q ^ (1u << k), k, hh);\n"
    "    return m != 0u ? (q << m) | ssi_pad_low(i & mask, m, h, (n & (n - 1u)) != 0u) : q;\n"
    "}\n"
    /* ss__perm_round: one round of Kensler's hashed permutation, key p, mask w; ss__permute
       repeats it until the value is below the length l (the cycle walk: ssi_sample's loop),
       then adds the rotation p % l (ssi_perm_end) */
    "uint ssi_perm_round(uint i, uint w, uint p)\n"
    "{\n"
    "    i ^= p;\n"
    "    i *= 0xe170893du;\n"
    "    i ^= p >> 16;\n"
    "    i ^= (i & w) >> 4;\n"
    "    i ^= p >> 8;\n"
    "    i *= 0x0929eb3fu;\n"
    "    i ^= p >> 23;\n"
    "    i ^= (i & w) >> 1;\n"
    "    i *= 1u | (p >> 27);\n"
    "    i *= 0x6935fa69u;\n"
    "    i ^= (i & w) >> 11;\n"
    "    i *= 0x74dcb303u;\n"
    "    i ^= (i & w) >> 2;\n"
    "    i *= 0x9e501cc3u;\n"
    "    i ^= (i & w) >> 2;\n"
    "    i *= 0xc860a3dfu;\n"
    "    i &= w;\n"
    "    i ^= i >> 5;\n"
    "    return i;\n"
    "}\n"
    "uint ssi_perm_mask(uint l)\n"
    "{\n"
    "    return l > 1u ? 0xffffffffu >> (31u - uint(findMSB(l - 1u))) : 0u;\n"
    "}\n"
    "uint ssi_perm_end(uint i, uint l, uint p)\n"
    "{\n"
    "    i += p % l;\n"
    "    return i >= l ? i - l : i;\n"
    "}\n"
    /* floor(a 2^32 / m) for a < m <= 2^24 (every count here: spp <= 2^24, CMJ's m n2 <= 2^24,
       Halton's 3^15), by exact long division in four 8-bit steps (each remainder stays below
       m, so no step overflows; a fixed count: no loop is left); r: the remainder */
    "uint ssi_div32(uint a, uint m, out uint r)\n"
    "{\n"
    "    uint q = 0u, t, d;\n"
    "    for (uint s = 0u; s < 4u; ++s) {\n"
    "        t = a << 8;\n"
    "        d = t / m;\n"
    "        q = (q << 8) | d;\n"
    "        a = t - d * m;\n"
    "    }\n"
    "    r = a;\n"
    "    return q;\n"
    "}\n"
    /* ss__cell_point: a point of cell c of m <= 2^24 from the draw u, in [lo, hi): lo =
       ceil(c 2^24 / m) 2^8 (on the 2^-24 grid; c 2^24 / m is whole exactly when c 2^32 / m
       is, as m <= 2^24), hi = ceil((c + 1) 2^32 / m) (2^32, here 0, for the last cell): from
       c 2^32 = q m + rc and 2^32 = q1 m + r1, (c + 1) 2^32 = (q + q1) m + rc + r1 */
    "uint ssi_cell_point(uint c, uint m, uint u)\n"
    "{\n"
    "    if (m == 1u) return u;\n"
    "    uint rc, q = ssi_div32(c, m, rc), hi = 0u, ph, pl;\n"
    "    uint lo = ((q >> 8) + (rc != 0u ? 1u : 0u)) << 8;\n"
    "    if (c + 1u < m) {\n"
    "        uint q1 = 0xffffffffu / m, r1 = 0xffffffffu - q1 * m + 1u;\n"
    "        if (r1 == m) q1 += 1u, r1 = 0u;\n"
    "        uint sr = rc + r1;\n"
    "        if (sr >= m) q1 += 1u, sr -= m;\n"
    "        hi = q + q1 + (sr != 0u ? 1u : 0u);\n"
    "    }\n"
    "    umulExtended(u, hi - lo, ph, pl);\n"
    "    return lo + ph;\n"
    "}\n"
    /* ss__isqrt: floor(sqrt(n)), digit by digit from 2^30 (the CPU's first loop only skips
       the digits above n, which change nothing here: a fixed count of 16) */
    "uint ssi_isqrt(uint n)\n"
    "{\n"
    "    uint r = 0u, b = 0x40000000u;\n"
    "    for (uint k = 0u; k < 16u; ++k) {\n"
    "        if (n >= r + b) {\n"
    "            n -= r + b;\n"
    "            r = (r >> 1) + b;\n"
    "        } else {\n"
    "            r >>= 1;\n"
    "        }\n"
    "        b >>= 2;\n"
    "    }\n"
    "    return r;\n"
    "}\n"
    /* ss__perm3[3 * s + d], the 6 permutations of {0, 1, 2} in 2-bit fields */
    "uint ssi_perm3(uint s, uint d)\n"
    "{\n"
    "    uint w = s < 3u ? 0x21624u : 0x06489u;\n"
    "    return (w >> (6u * (s % 3u) + 2u * d)) & 3u;\n"
    "}\n"
    /* ss__halton_point: x the Owen-scrambled radical inverse of i, y its scrambled base-3
       digits (nested permutations for 7 digits, then 8 from one hash) placed in its cell of
       3^15 */
    "uvec2 ssi_halton(uint s, uint i)\n"
    "{\n"
    "    uint kn = ssi_key(s, 4u), w = ssi_rand(ssi_key(s, 5u), i % 2187u), sels = 0u, hi, lo;\n"
    "    for (uint j = 0u; j < 8u; ++j) {\n"
    "        umulExtended(w, 6u, hi, lo);\n"
    "        sels |= hi << (3u * j);\n"
    "        w = lo;\n"
    "    }\n"
    "    uint t = i, p = 0u, wt = 1u, dd = 0u;\n"
    "    for (uint k = 0u; k < 15u; ++k) {\n"
    "        uint d = t % 3u, sel;\n"
    "        t /= 3u;\n"
    "        if (k < 7u) umulExtended(ssi_rand(kn, p * 8u + k), 6u, sel, lo);\n"
    "        else sel = (sels >> (3u * (k - 7u))) & 7u;\n"
    "        dd = dd * 3u + ssi_perm3(sel, d);\n"
    "        p += d * wt;\n"
    "        wt *= 3u;\n"
    "    }\n"
    "    return uvec2(ssi_owen(i, ssi_owen_seed(ssi_key(s, 3u))),\n"
    "                 ssi_cell_point(dd, 14348907u, ssi_rand(ssi_key(s, 6u), i)));\n"
    "}\n"
    /* ss_hammersley_at */
    "uvec2 ssi_hammersley(uint s, uint n, uint i)\n"
    "{\n"
    "    return uvec2(ssi_cell_point(i, n, ssi_rand(ssi_key(s, 7u), i)),\n"
    "                 ssi_owen(i, ssi_owen_seed(ssi_key(s, 8u))));\n"
    "}\n"
    /* ss_sobol_at */
    "uvec2 ssi_sobol(uint s, uint i)\n"
    "{\n"
    "    return uvec2(ssi_owen(i, ssi_owen_seed(ssi_key(s, 0u))),\n"
    "                 ssi_owen(ssi_sobol_d1r(i), ssi_owen_seed(ssi_key(s, 1u))));\n"
    "}\n"
    /* ss__pj_point (Christensen, Kensler, Kilpatrick 2018): from the root up, the parent chain
       adds the base-4 digits of i from the lowest; digit k = b != 0 makes the point
       b 4^k + i mod 4^k (all 16 digits, in two fixed loops of 8 the compiler unrolls: the
       zero digits above i's change nothing) */
    "void ssi_pj_digits(uint kx, uint ky, uint kc, uint i, uint k0, inout uint x, inout uint y)\n"
    "{\n"
    "    for (uint e = 0u; e < 8u; ++e) {\n"
    "        uint k = k0 + e, b = (i >> (2u * k)) & 3u;\n"
    "        if (b != 0u) {\n"
    "            uint nn = 1u << (2u * k), sub = i & (nn - 1u), j = (b << (2u * k)) | sub;\n"
    "            uint sh = 31u - k;\n"
    "            uint fx = 1u << sh, fy = fx, top = 0xffffffffu << sh;\n"
    "            if (b != 1u) {\n"
    "                bool c = (ssi_rand(kc, nn + sub) >> 31) != 0u;\n"
    "                if ((b == 2u) == c) fy = 0u;\n"
    "                else fx = 0u;\n"
    "            }\n"
    "            x = ((x ^ fx) & top) | (ssi_rand(kx, j) >> (k + 1u));\n"
    "            y = ((y ^ fy) & top) | (ssi_rand(ky, j) >> (k + 1u));\n"
    "        }\n"
    "    }\n"
    "}\n"
    "uvec2 ssi_pj(uint s, uint i)\n"
    "{\n"
    "    uint kx = ssi_key(s, 0u), ky = ssi_key(s, 1u), kc = ssi_key(s, 2u);\n"
    "    uint x = ssi_rand(kx, 0u), y = ssi_rand(ky, 0u);\n"
    "    ssi_pj_digits(kx, ky, kc, i, 0u, x, y);\n"
    "    ssi_pj_digits(kx, ky, kc, i, 8u, x, y);\n"
    "    return uvec2(x, y);\n"
    "}\n"
    /* ss__pmj02_digital: the index through PMJ02's generator matrix of axis a, reversed */
    "uint ssi_pmj02_digital(uint g, uint a)\n"
    "{\n"
    "    uint col = 1u, acc = 0u;\n"
    "    for (uint c = 0u; c < 32u; ++c) {\n"
    "        if (((g >> c) & 1u) != 0u) acc ^= col;\n"
    "        col = (col << 1) ^ (((c & 1u) != a) ? col : 0u);\n"
    "    }\n"
    "    return acc;\n"
    "}\n"
    /* the low 16 bits of x in the even bits */
    "uint ssi_spread(uint x)\n"
    "{\n"
    "    x &= 0xffffu;\n"
    "    x = (x | (x << 8)) & 0x00ff00ffu;\n"
    "    x = (x | (x << 4)) & 0x0f0f0f0fu;\n"
    "    x = (x | (x << 2)) & 0x33333333u;\n"
    "    x = (x | (x << 1)) & 0x55555555u;\n"
    "    return x;\n"
    "}\n"
    /* SS_SAMPLER_BLUE_NOISE (ss__smp_bn_consts, ss__smp_bn_group): the pixel's Morton index
       above the sample's m bits, Owen-scrambled as a whole by the slot's key, through Sobol or
       PMJ02's digital form */
    "uvec2 ssi_blue_noise(uint kind, uint m, uint hs, uvec2 pixel, uint index, uint slot)\n"
    "{\n"
    "    uint kbits = m + ((32u - m) & ~1u), zb = kbits - m, mask = (1u << (zb / 2u)) - 1u;\n"
    "    uint q = index >> m, zm = zb < 32u ? (1u << zb) - 1u : 0xffffffffu;\n"
    "    uint v = (((ssi_spread(pixel.x & mask) | (ssi_spread(pixel.y & mask) << 1)) ^ q) & zm) << m;\n"
    "    uint c = ssi_hash(hs ^ 0x9b05688cu ^ (0x9e3779b9u * (zb < 32u ? q >> zb : 0u)));\n"
    "    c = ssi_pad_seed(c, slot + 1u);\n"
    "    v = bitfieldReverse((v | (index & ((1u << m) - 1u))) << (32u - kbits));\n"
    "    uint g = ssi_owen(v, ssi_owen_seed(ssi_key(c, 0x7fffffffu))) >> (32u - kbits);\n"
    "    uint hx = ssi_owen_seed(ssi_key(c, 0u)), hy = ssi_owen_seed(ssi_key(c, 1u));\n"
    "    if (kind == SS_PMJ02)\n"
    "        return uvec2(ssi_owen(ssi_pmj02_digital(g, 0u), hx),\n"
    "                     ssi_owen(ssi_pmj02_digital(g, 1u), hy));\n"
    "    return uvec2(ssi_owen(g, hx), ssi_owen(ssi_sobol_d1r(g), hy));\n"
    "}\n"
    /* what ss_sampler_init accepts, among the kinds above */
    "bool ssi_valid(uint kind, uint spp, uint flags)\n"
    "{\n"
    "    if (spp == 0u || spp > 0x1000000u || flags > 1u) return false;\n"
    "    if (flags != 0u) return kind == SS_SOBOL || kind == SS_PMJ02;\n"
    "    return kind < 32u && ((SSI_RANDOM_ACCESS >> kind) & 1u) != 0u;\n"
    "}\n"
    /* Slot `slot` of sample `index` of pixel `pixel`: ss_start_pixel_sample, then the slot-th
       get of ss_get2u, or with one, of ss_get1u (in .x; ss__sampler_get1: random and blue
       noise take their 2D x; a sequence at spp = 2^m the Owen-scrambled radical inverse of
       the index; else the round's interval pi(k) of spp, jittered).
       Every cycle walk and search of a get is one loop, each walk a step an iteration: stage
       0 the slot's index order (ss__pad_seq's walk for a sequence, ss__permute's for a set)
       or ss_get1u's permutation of the strata; beside it stage 1, N-rooks' two permutations
       (cx, cy), CMJ's first (t), jittered's grid search (ss__grid: ny from floor(sqrt n)
       down to a divisor of n); then stage 2, CMJ's other two, from t (their first step in
       the iteration t ends). At spp = 2^m every walk ends at its first step (CMJ's at 4^k,
       2 and 8; jittered's grid is then 2^ceil(m / 2) x 2^floor(m / 2), no search): the loop
       runs once, and where spp is a constant the compiler drops it (once). A kind known at
       compile time without any walk (random) has no loop; ssgl_sampler_budget bounds the
       iterations. */
    "uvec2 ssi_sample(uint kind, uint spp, uint seed, uint flags, uvec2 pixel, uint index,\n"
    "                 uint slot, bool one)\n"
    "{\n"
    "    uint hs = ssi_hash(seed ^ 0x6a09e667u);\n"
    "    uint m = spp > 1u ? uint(findMSB(spp - 1u)) + 1u : 0u;\n"
    "    if (flags != 0u) return ssi_blue_noise(kind, m, hs, pixel, index, slot);\n"
    "    bool iid = ((SSI_IID >> kind) & 1u) != 0u, seq = ((SSI_SEQUENCES >> kind) & 1u) != 0u;\n"
        /* every walk below ends at its first step where its length is a power of two: at
           spp = 2^m, for CMJ's 2D gets with m even or m <= 3 (then its mm and n2 are powers of
           two too). once depends on spp, the kind and the form alone: with spp a constant (a
           literal, a const) the compiler folds it, for any kind at spp = 4^k, and keeps no
           loop */
    "    bool p2 = (spp & (spp - 1u)) == 0u;\n"
    "    bool once = p2 && (one || kind != SS_CMJ || (m & 1u) == 0u || m <= 3u);\n"
    "    one = one && !iid;\n"
    "    bool prog = seq && p2;\n"
        /* the sets take round r = index / spp: another pixel seed (ss_get1u: all but the
           sequences at spp = 2^m) */
    "    uint r = (one ? prog : seq) ? 0u : index / spp, i = index - r * spp;\n"
    "    uint ps = ssi_hash(ssi_hash(hs ^ pixel.x) + ssi_hash(pixel.y ^ 0x510e527fu));\n"
    "    if (r != 0u) ps = ssi_hash(ps + 0x9e3779b9u * r);\n"
    "    uint c = ssi_pad_seed(ps, slot);\n"
    "    if (one && prog) return uvec2(ssi_owen(index, ssi_owen_seed(ssi_key(c, 0x30u))), 0u);\n"
        /* x0 walks below spp from i (stage 0): by ss__pad_low of m bits, key h0, for a
           sequence's 2D slots, else by ss__perm_round, key p0 (then j = x0 plus the rotation) */
    "    uint x0 = i, p0 = 0u, h0 = 0u, ws = ssi_perm_mask(spp);\n"
    "    bool owen0 = !one && seq, d0 = true;\n"
    "    if (one) {\n"
    "        p0 = ssi_key(c, 0x31u);\n"
    "        d0 = false;\n"
    "    } else if (slot != 0u && seq && !iid) {\n"
    "        h0 = ssi_owen_seed(ssi_key(c, 0x7fffffffu));\n"
    "        if (i >= spp) x0 = ssi_pad_seq_past(spp, m, h0, ssi_owen_seed(ssi_key(c, 0x7ffffffdu)), i);\n"
    "        else d0 = m == 0u;\n"
    "    } else if (slot != 0u && ((SSI_SETS >> kind) & 1u) != 0u && spp > 1u) {\n"
    "        p0 = ssi_key(c, 0x7ffffffeu);\n"
    "        d0 = false;\n"
    "    }\n"
    "    bool perm0 = !d0 && !owen0;\n"
        /* beside it (stage 1) xa (key pa) and xb (key pb) walk below spp from i (N-rooks and
           CMJ have no stage 0), ny down to a divisor of spp; after xa (stage 2) CMJ's xc
           below mm (key pc) and xd below n2 (key pd) */
    "    bool nrooks = !one && kind == SS_NROOKS, cmj = !one && kind == SS_CMJ;\n"
    "    bool da = !nrooks && !cmj, db = !nrooks, dg = true, dc = !cmj, dd = !cmj, s2 = !cmj;\n"
    "    uint xa = i, xb = i, xc = 0u, xd = 0u, ny = 1u, mm = 1u, n2 = 1u, t = 0u;\n"
    "    uint pa = ssi_key(c, cmj ? 66u : 34u), pb = ssi_key(c, 35u);\n"
    "    uint pc = ssi_key(c, 67u), pd = ssi_key(c, 68u);\n"
    "    if (!one && (kind == SS_JITTERED || cmj)) {\n"
    "        ny = mm = ssi_isqrt(spp);\n"
    "        n2 = (spp + mm - 1u) / mm;\n"
        /* at spp = 2^m the grid search ends at 2^floor(m / 2), the largest power of two not
           above sqrt(spp) */
    "        if (p2) ny = 1u << (m >> 1);\n"
    "        dg = kind != SS_JITTERED || spp % ny == 0u;\n"
    "    }\n"
    "    uint wc = ssi_perm_mask(mm), wd = ssi_perm_mask(n2);\n"
    "    if (!d0 || !da || !db || !dg || !dc) {\n"
    "        do {\n"
    "            if (!d0) {\n"
    "                x0 = owen0 ? ssi_pad_low(x0, m, h0, !p2) : ssi_perm_round(x0, ws, p0);\n"
    "                d0 = x0 < spp;\n"
    "            }\n"
    "            if (!da) {\n"
    "                xa = ssi_perm_round(xa, ws, pa);\n"
    "                da = xa < spp;\n"
    "            }\n"
    "            if (!db) {\n"
    "                xb = ssi_perm_round(xb, ws, pb);\n"
    "                db = xb < spp;\n"
    "            }\n"
    "            if (!dg) {\n"
    "                --ny;\n"
    "                dg = spp % ny == 0u;\n"
    "            }\n"
    "            if (!s2 && da) {\n"
    "                s2 = true;\n"
    "                t = ssi_perm_end(xa, spp, pa);\n"
    "                xd = t / mm;\n"
    "                xc = t - xd * mm;\n"
    "            }\n"
    "            if (s2 && !dc) {\n"
    "                xc = ssi_perm_round(xc, wc, pc);\n"
    "                dc = xc < mm;\n"
    "            }\n"
    "            if (s2 && !dd) {\n"
    "                xd = ssi_perm_round(xd, wd, pd);\n"
    "                dd = xd < n2;\n"
    "            }\n"
    "        } while (!once && (!d0 || !da || !db || !dg || !dc || !dd));\n"
    "    }\n"
    "    uint j = perm0 ? ssi_perm_end(x0, spp, p0) : x0;\n"
    "    if (one) return uvec2(ssi_cell_point(j, spp, ssi_rand(ssi_key(c, 0x32u), i)), 0u);\n"
    "    switch (kind) {\n"
    "    case SS_RANDOM: return uvec2(ssi_rand(ssi_key(c, 0u), j), ssi_rand(ssi_key(c, 1u), j));\n"
        /* ss__at_jittered: point j in cell (j % nx, j / nx) of the nx x ny grid */
    "    case SS_JITTERED: {\n"
    "        uint nx = spp / ny, cy = j / nx;\n"
    "        return uvec2(ssi_cell_point(j - cy * nx, nx, ssi_rand(ssi_key(c, 16u), j)),\n"
    "                     ssi_cell_point(cy, ny, ssi_rand(ssi_key(c, 17u), j)));\n"
    "    }\n"
        /* ss__at_nrooks */
    "    case SS_NROOKS:\n"
    "        return uvec2(ssi_cell_point(ssi_perm_end(xa, spp, pa), spp, ssi_rand(ssi_key(c, 32u), j)),\n"
    "                     ssi_cell_point(ssi_perm_end(xb, spp, pb), spp, ssi_rand(ssi_key(c, 33u), j)));\n"
        /* ss__at_cmj (Kensler 2013): mm columns, n2 bands */
    "    case SS_CMJ:\n"
    "        return uvec2(ssi_cell_point(ssi_perm_end(xc, mm, pc) * n2 + ssi_perm_end(xd, n2, pd),\n"
    "                                    mm * n2, ssi_rand(ssi_key(c, 64u), t)),\n"
    "                     ssi_cell_point(t, spp, ssi_rand(ssi_key(c, 65u), t)));\n"
    "    case SS_HALTON: return ssi_halton(c, j);\n"
    "    case SS_HAMMERSLEY: return ssi_hammersley(c, spp, j);\n"
    "    case SS_SOBOL: return ssi_sobol(c, j);\n"
    "    case SS_PJ: return ssi_pj(c, j);\n"
    "    default: break;\n"
    "    }\n"
    /* PMJ02: its digital form, as the CPU sampler */
    "    return uvec2(ssi_owen(ssi_pmj02_digital(j, 0u), ssi_owen_seed(ssi_key(c, 0u))),\n"
    "                 ssi_owen(ssi_pmj02_digital(j, 1u), ssi_owen_seed(ssi_key(c, 1u))));\n"
    "}\n"
    /* Arguments ss_sampler_init refuses give 0, as a failed sampler does. */
    "uvec2 ss_sample2u(uint kind, uint spp, uint seed, uint flags, uvec2 pixel, uint index,\n"
    "                  uint slot)\n"
    "{\n"
    "    if (!ssi_valid(kind, spp, flags)) return uvec2(0u);\n"
    "    return ssi_sample(kind, spp, seed, flags, pixel, index, slot, false);\n"
    "}\n"
    /* the same as floats: the top 24 bits times 2^-24 (never 1.0) */
    "vec2 ss_sample2f(uint kind, uint spp, uint seed, uint flags, uvec2 pixel, uint index,\n"
    "                 uint slot)\n"
    "{\n"
    "    uvec2 u = ss_sample2u(kind, spp, seed, flags, pixel, index, slot) >> 8u;\n"
    "    return vec2(u) * (1.0 / 16777216.0);\n"
    "}\n"
    "uint ss_sample1u(uint kind, uint spp, uint seed, uint flags, uvec2 pixel, uint index,\n"
    "                 uint slot)\n"
    "{\n"
    "    if (!ssi_valid(kind, spp, flags)) return 0u;\n"
    "    return ssi_sample(kind, spp, seed, flags, pixel, index, slot, true).x;\n"
    "}\n"
    "float ss_sample1f(uint kind, uint spp, uint seed, uint flags, uvec2 pixel, uint index,\n"
    "                  uint slot)\n"
    "{\n"
    "    return float(ss_sample1u(kind, spp, seed, flags, pixel, index, slot) >> 8u) *\n"
    "           (1.0 / 16777216.0);\n"
    "}\n"
    /* one entry point of each form per kind (from SS_KIND_LIST): the kind fixed at compile
       time, so that the compiler keeps only that kind's steps */
    SS_KIND_LIST(SSGL__KIND_ENTRY)
    /* the warps: stratsamp.h's float maps step by step (ss__cos_f, ss__sin_f; GLSL's sqrt) */
    "vec2 ssi_cos_sin_q(float t)\n"
    "{\n"
    "    float t2 = t * t;\n"
    "    return vec2(1.0 + t2 * (-0.5 + t2 * (1.0 / 24.0 + t2 * (-1.0 / 720.0 + t2 * (1.0 / 40320.0)))),\n"
    "                t + t * t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0 + t2 * (-1.0 / 5040.0 +\n"
    "                                                                 t2 * (1.0 / 362880.0)))));\n"
    "}\n"
    "vec2 ss_disk_concentric(vec2 u)\n"
    "{\n"
    "    float a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;\n"
    "    if (a == 0.0 && b == 0.0) return vec2(0.0);\n"
    "    if (a * a > b * b) return a * ssi_cos_sin_q(0.78539816339744831 * (b / a));\n"
    "    return b * ssi_cos_sin_q(0.78539816339744831 * (a / b)).yx;\n"
    "}\n"
    "vec3 ss_hemisphere_cosine(vec2 u)\n"
    "{\n"
    "    vec2 p = ss_disk_concentric(u);\n"
    "    return vec3(p, sqrt(max(1.0 - p.x * p.x - p.y * p.y, 0.0)));\n"
    "}\n"
    "vec2 ssi_cos_sin_turn(float u)\n"
    "{\n"
    "    float q = u * 4.0;\n"
    "    int k = int(q + 0.5);\n"
    "    vec2 cs = ssi_cos_sin_q((q - float(k)) * 1.5707963267948966);\n"
    "    if ((k & 1) != 0) cs = vec2(-cs.y, cs.x);\n"
    "    if ((k & 2) != 0) cs = -cs;\n"
    "    return cs;\n"
    "}\n"
    "vec3 ssi_dir_zt(float z, float t)\n"
    "{\n"
    "    return vec3(sqrt(max(1.0 - z * z, 0.0)) * ssi_cos_sin_turn(t), z);\n"
    "}\n"
    "vec3 ss_hemisphere_uniform(vec2 u) { return ssi_dir_zt(u.x, u.y); }\n"
    "vec3 ss_sphere_uniform(vec2 u) { return ssi_dir_zt(1.0 - 2.0 * u.x, u.y); }\n"
    "vec2 ss_triangle_uniform(vec2 u)\n"
    "{\n"
    "    vec2 b = u;\n"
    "    if (b.y > b.x) {\n"
    "        b.x *= 0.5;\n"
    "        b.y -= b.x;\n"
    "    } else {\n"
    "        b.y *= 0.5;\n"
    "        b.x -= b.y;\n"
    "    }\n"
    "    return b;\n"
    "}\n";
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic pop
#endif

/* ssgl_sampler_eval's shader: query j (pixel x, y, index, slot) into out[j]. */
static const char ssgl__sampler_eval_cs[] =
    "layout(local_size_x = 64) in;\n"
    "layout(std430, binding = 0) readonly buffer ssgl_q { uvec4 ssgl_query[]; };\n"
    "layout(std430, binding = 1) writeonly buffer ssgl_o { uvec2 ssgl_out[]; };\n"
    "uniform uint u_kind;\n"
    "uniform uint u_spp;\n"
    "uniform uint u_seed;\n"
    "uniform uint u_flags;\n"
    "uniform uint u_count;\n"
    "uniform uint u_stride;\n"
    "void main()\n"
    "{\n"
    "    uint j = gl_GlobalInvocationID.y * u_stride + gl_GlobalInvocationID.x;\n"
    "    if (j >= u_count) return;\n"
    "    uvec4 q = ssgl_query[j];\n"
    "    ssgl_out[j] = ss_sample2u(u_kind, u_spp, u_seed, u_flags, q.xy, q.z, q.w);\n"
    "}\n";

SSGLDEF const char *ssgl_sampler_glsl(void)
{
    return ssgl__sampler_src;
}

SSGLDEF int ssgl_sampler_supported(ss_kind kind, uint32_t spp, unsigned flags)
{
    /* ss_sampler_init's checks, in its order (tests/test_gl.c compares the two) */
    if ((uint32_t)kind >= (uint32_t)SS_KIND_COUNT) return SS_ERR_KIND;
    if (!ss_kind_available(kind)) return SS_ERR_DISABLED;
    if (spp == 0) return SS_ERR_COUNT;
    if (spp > 0x1000000u) return SS_ERR_TOO_LARGE;
    if (flags & ~SSGL__BLUE_NOISE) return SS_ERR_ARG;
    if ((flags & SSGL__BLUE_NOISE) && kind != SS_SOBOL && kind != SS_PMJ02) return SS_ERR_UNSUPPORTED;
    if (!ss_kind_random_access(kind)) return SSGL_ERR_KIND; /* the GLSL has every one of them */
    return SS_OK;
}

/* The most values below l in [0, 2^k) left out of a walk on [0, 2^k), 2^k the smallest power
   of two >= l (ssi_perm_mask + 1): the most extra steps of ss__permute's and ss__pad_seq's
   cycle walks (a walk never comes back to a value). */
static uint32_t ssgl__walk_extra(uint32_t l)
{
    uint32_t p = 1;
    while (p < l) p <<= 1;
    return p - l;
}

/* iterations left to what the compiler arranges around the caller's loops */
#define SSGL__LOOP_MARGIN 64u
SSGLDEF uint32_t ssgl_sampler_budget(ss_kind kind, uint32_t spp, unsigned flags)
{
    /* ssi_sample's loop: once a get (its first step of every walk), then one iteration a
       step of the longest chain: stage 0 or stage 1 (N-rooks, CMJ's t, jittered's grid
       search), CMJ's stage 2 after its t */
    uint32_t cost = 1, w, g, lg = 0;
    unsigned how = flags & (SSGL_SPP_CONSTANT | SSGL_KIND_FIXED);
    flags ^= how;
    if (ssgl_sampler_supported(kind, spp, flags) != SS_OK) return 0;
    while (lg < 32u && ((uint32_t)1 << lg) < spp) ++lg; /* ceil(log2 spp), ssi_sample's m */
    if ((how & SSGL_KIND_FIXED) && kind == SS_RANDOM) return SSGL_NO_LIMIT; /* no loop */
    /* spp constant: ssi_sample's once folds to true, for CMJ's 2D gets and for the kind in
       a uniform (CMJ's code kept) only at m even or m <= 3 */
    if ((how & SSGL_SPP_CONSTANT) && (spp & (spp - 1u)) == 0 &&
        (((how & SSGL_KIND_FIXED) && kind != SS_CMJ) || (lg & 1u) == 0 || lg <= 3u))
        return SSGL_NO_LIMIT;
    if (flags || kind == SS_RANDOM) return 65535u - SSGL__LOOP_MARGIN;
    w = ssgl__walk_extra(spp);
    cost += w;
    if (kind == SS_JITTERED || kind == SS_CMJ) {
        uint32_t m = 1, n2, ny;
        while ((uint64_t)(m + 1u) * (m + 1u) <= spp) ++m; /* floor(sqrt(spp)) */
        n2 = (spp + m - 1u) / m;
        ny = m;
        if (kind == SS_CMJ) {
            uint32_t a = ssgl__walk_extra(m), b = ssgl__walk_extra(n2);
            cost += a > b ? a : b;
        } else {
            while (spp % ny) --ny;
            g = m - ny;
            if (g > cost) cost = g;
        }
    }
    return (65535u - SSGL__LOOP_MARGIN) / cost;
}

/* SS_OK when ctx can run the sampler's compute programs. */
static int ssgl__sampler_ready(ssgl_context *ctx)
{
    if (!ctx->has_fragment) {
        ssgl__say(ctx, "the context was not initialised (ssgl_init)");
        return SSGL_ERR_NO_CONTEXT;
    }
    if (!ctx->has_compute) {
        snprintf(ctx->log, sizeof ctx->log,
                 "GL %d.%d%s has no compute shaders (the GLSL sampler's programs need GL 4.3 / "
                 "GLES 3.1)",
                 ctx->major, ctx->minor, ctx->es ? " ES" : "");
        return SSGL_ERR_VERSION;
    }
    return SS_OK;
}

/* The length of the line at p when it is a preprocessor #extension directive (blanks, '#',
   blanks, "extension", a blank), else 0; the line's end at *end (its newline or the NUL). */
static size_t ssgl__extension_line(const char *p, const char **end)
{
    const char *q = p;
    while (*q == ' ' || *q == '\t') ++q;
    *end = q;
    while (**end && **end != '\n') ++*end;
    if (*q != '#') return 0;
    ++q;
    while (*q == ' ' || *q == '\t') ++q;
    if (strncmp(q, "extension", 9) != 0 || (q[9] != ' ' && q[9] != '\t')) return 0;
    return (size_t)(*end - p);
}

SSGLDEF int ssgl_sampler_program(ssgl_context *ctx, const char *source, unsigned int *program)
{
    /* the pieces: the version, each hoisted line and a newline, the sampler, "#line 1", the
       source between the hoisted lines (each a newline there), and the test hook's */
    const char *src[3 * SSGL__MAX_EXTENSIONS + 5], *p, *end, *from;
    int len[3 * SSGL__MAX_EXTENSIONS + 5], n = 0, ne = 0;
    unsigned int sh;
    int r;
    size_t l;
    if (!ctx || !source || !program) return SS_ERR_NULL;
    *program = 0;
    if ((r = ssgl__sampler_ready(ctx)) < 0) return r;
    ssgl__gl_error(ctx, "ssgl_sampler_program (errors left by the caller)");
    ctx->log[0] = 0;
    src[n] = ctx->es ? "#version 310 es\n" : "#version 430 core\n";
    len[n++] = -1;
    for (p = source; *p; p = *end ? end + 1 : end) {
        if (!(l = ssgl__extension_line(p, &end))) continue;
        if (ne++ == SSGL__MAX_EXTENSIONS) {
            snprintf(ctx->log, sizeof ctx->log, "more than %d #extension lines", SSGL__MAX_EXTENSIONS);
            return SS_ERR_ARG;
        }
        src[n] = p;
        len[n++] = (int)l;
        src[n] = "\n";
        len[n++] = -1;
    }
    src[n] = ssgl__sampler_src;
    len[n++] = -1;
    src[n] = "#line 1\n";
    len[n++] = -1;
    for (from = p = source; *p; p = *end ? end + 1 : end) { /* the source less those lines */
        if (!(l = ssgl__extension_line(p, &end))) continue;
        src[n] = from;
        len[n++] = (int)(p - from);
        from = p + l;
    }
    src[n] = from;
    len[n++] = -1;
    r = ssgl__shader_n(ctx, SSGL__COMPUTE_SHADER, src, len, n, &sh);
    if (r < 0) return r;
    return ssgl__link(ctx, &sh, 1, program);
}

/* *buf: a shader storage buffer of `bytes` bytes from data (NULL: undefined); SS_OK or the GL
   error (then no buffer). */
static int ssgl__sampler_buffer(ssgl_context *ctx, size_t bytes, const void *data,
                                unsigned int *buf)
{
    int r;
    ctx->gl.GenBuffers(1, buf);
    ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, *buf);
    ctx->gl.BufferData(SSGL__SHADER_STORAGE_BUFFER, (ptrdiff_t)bytes, data, SSGL__DYNAMIC_COPY);
    ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, 0);
    r = ssgl__gl_error(ctx, "glBufferData (the GLSL sampler's queries)");
    if (r < 0) {
        ctx->gl.DeleteBuffers(1, buf);
        *buf = 0;
    }
    return r;
}

SSGLDEF int ssgl_sampler_eval(ssgl_context *ctx, ss_kind kind, uint32_t spp, uint32_t seed,
                              unsigned flags, const uint32_t *query, uint32_t count,
                              uint32_t *out)
{
    unsigned int prog, qbuf = 0, obuf = 0;
    uint32_t chunk, done;
    int r, lc, ls;
    void *p;
    if (!ctx || !query || !out) return SS_ERR_NULL;
    if (count == 0) return SS_ERR_COUNT;
    if (count > ((uint32_t)1 << 26)) return SS_ERR_TOO_LARGE;
    r = ssgl_sampler_supported(kind, spp, flags);
    if (r < 0) {
        snprintf(ctx->log, sizeof ctx->log, "the GLSL sampler takes no %.40s spp %lu flags %u",
                 ss_kind_name(kind) ? ss_kind_name(kind) : "(not a kind)", (unsigned long)spp,
                 flags);
        return r;
    }
    if ((r = ssgl__sampler_ready(ctx)) < 0) return r;
    prog = ctx->prog__[SSGL__SAMPLER_PROG];
    if (!prog) {
        r = ssgl_sampler_program(ctx, ssgl__sampler_eval_cs, &prog);
        if (r < 0) return r;
        ctx->prog__[SSGL__SAMPLER_PROG] = prog;
    }
    ssgl__gl_error(ctx, "ssgl_sampler_eval (errors left by the caller)");
    ctx->log[0] = 0;
    r = ssgl__sampler_buffer(ctx, 16u * (size_t)count, query, &qbuf);
    if (r == 0) r = ssgl__sampler_buffer(ctx, 8u * (size_t)count, NULL, &obuf);
    if (r < 0) {
        if (qbuf) ctx->gl.DeleteBuffers(1, &qbuf);
        return r;
    }
    /* the most queries one binding may cover, a multiple of 1024 (offsets of 16 KiB and 8 KiB,
       multiples of every offset alignment GL allows) */
    chunk = ((uint32_t)ctx->max_ssbo / 16u) & ~1023u;
    if (chunk == 0) chunk = 1024u;
    ctx->gl.UseProgram(prog);
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_kind"), (unsigned int)kind);
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_spp"), spp);
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_seed"), seed);
    ctx->gl.Uniform1ui(ctx->gl.GetUniformLocation(prog, "u_flags"), flags);
    lc = ctx->gl.GetUniformLocation(prog, "u_count");
    ls = ctx->gl.GetUniformLocation(prog, "u_stride");
    for (done = 0; done < count;) {
        uint32_t len = count - done < chunk ? count - done : chunk;
        uint32_t groups = (len + SSGL__LOCAL_SIZE - 1u) / SSGL__LOCAL_SIZE;
        uint32_t gx = groups < 32768u ? groups : 32768u, gy = (groups + gx - 1u) / gx;
        ctx->gl.BindBufferRange(SSGL__SHADER_STORAGE_BUFFER, 0, qbuf,
                                (ptrdiff_t)(16u * (size_t)done), (ptrdiff_t)(16u * (size_t)len));
        ctx->gl.BindBufferRange(SSGL__SHADER_STORAGE_BUFFER, 1, obuf,
                                (ptrdiff_t)(8u * (size_t)done), (ptrdiff_t)(8u * (size_t)len));
        ctx->gl.Uniform1ui(lc, len);
        ctx->gl.Uniform1ui(ls, gx * SSGL__LOCAL_SIZE);
        ctx->gl.DispatchCompute(gx, gy, 1u);
        done += len;
    }
    ctx->gl.UseProgram(0);
    ctx->gl.MemoryBarrier(SSGL__BUFFER_UPDATE_BARRIER_BIT);
    ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, obuf);
    p = ctx->gl.MapBufferRange(SSGL__SHADER_STORAGE_BUFFER, 0, (ptrdiff_t)(8u * (size_t)count),
                               SSGL__MAP_READ_BIT);
    if (p) {
        memcpy(out, p, 8u * (size_t)count);
        ctx->gl.UnmapBuffer(SSGL__SHADER_STORAGE_BUFFER);
    }
    ctx->gl.BindBuffer(SSGL__SHADER_STORAGE_BUFFER, 0);
    r = ssgl__gl_error(ctx, "the GLSL sampler's dispatch and readback");
    if (r == 0 && !p) {
        ssgl__say(ctx, "glMapBufferRange gave no pointer (the GLSL sampler's readback)");
        r = SSGL_ERR_GL;
    }
    /* deleting the buffers empties binding points 0 and 1 */
    ctx->gl.DeleteBuffers(1, &qbuf);
    ctx->gl.DeleteBuffers(1, &obuf);
    return r < 0 ? r : (int)count;
}

#ifdef __cplusplus
}
#endif

#endif /* STRATSAMP_GL_SAMPLER_IMPLEMENTATION_DONE */
#endif /* STRATSAMP_GL_IMPLEMENTATION */
