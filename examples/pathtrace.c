/* pathtrace - a small path tracer of the Cornell box that takes every random number from
   stratsamp, to compare the samplers where they matter: in a picture.

   usage: pathtrace [--sampler NAME] [--spp N] [--size W] [--out FILE.png] [--seed S] [--dof]
                    [--bounces B] [--compare | --compare-adaptive] [--ref-spp N]
                    [--blue-noise] [--bn-metric] [--frame-times FILE.csv] [--render-dir DIR]
                    [--quiet]

   Defaults: --sampler random, --spp 16, --size 256, --out pathtrace.png, --seed 1,
   --bounces 8, --ref-spp 1024, --render-dir build/render. A progress bar goes to stderr
   when stderr is a terminal (--quiet: none).

   THE SCENE
      The box is [0,1]^3 (y up, open at z = 1, where the camera looks in from z = 2.4 with a
      40 degree field of view): red left wall, green right wall, white floor, ceiling and back
      wall (albedo 0.75), a square area light of 0.6 x 0.6 just under the ceiling, a mirror
      sphere at the back left and a glass sphere (index 1.5) at the front right. Spheres and
      axis-aligned rectangles only. The light is large so that the caustics of the spheres
      (light reached through a mirror or glass bounce after a diffuse one, which no light
      sampling can find) stay tame: with a light of 0.24 x 0.24 their fireflies dominated the
      error at 16 spp and hid most of the samplers' differences. --dof gives the camera a
      thin lens (radius 0.05) focused on the glass sphere.

   THE INTEGRATOR
      Unidirectional path tracing with next-event estimation: at every diffuse vertex one
      shadow ray to a uniform point of the light; emission found by a path counts only when
      the previous vertex was the camera or a mirror / glass bounce, so no light path is
      counted twice. At most --bounces vertices (default and most MAX_BOUNCES = 8; 1 gives
      direct lighting only, as the thesis's path tracer figures use); Russian roulette from the
      4th vertex on.
      Pixel filter: box (the sample position is uniform within the pixel).

   WHERE THE RANDOM NUMBERS COME FROM
      stratsamp's renderer sampler (ss_sampler, stratsamp.h section 5): one per render,
      ss_start_pixel_sample(px, py, i) for sample i of a pixel, then one get per 2D slot, in
      this order:
         slot 0          pixel position (x, y) within the pixel
         slot 1          lens position (concentric disk), used only with --dof
         slot 2 + 4b     light sample (u, v on the light) at vertex b = 0, 1, ...
         slot 3 + 4b     BSDF sample (cosine-weighted hemisphere) at vertex b
         slot 4 + 4b     1D: glass reflect / refract choice at vertex b
         slot 5 + 4b     1D: Russian roulette at vertex b
      in double (ss_get2d, ss_get1d; the _d warps): the 1D slots have their own 1D strata.
      A slot is consumed whether or not its values are used, and a path that ends early reads
      no further slots, so which point a decision gets never depends on what the other
      samples of the pixel did: every slot's spp points are one pattern of the kind (its
      strata and nets), and two slots pair as independent ones would. The batch-only kinds
      (mj, pmj, Poisson, Bridson, dartstrat, dartstrat-jittered, pmj02bn) draw each pixel's
      slot from a pool of their patterns that the frame makes once (ss_sampler).
      --blue-noise, or a name with +bn (--sampler sobol+bn), sets SS_SAMPLER_BLUE_NOISE
      (screen-space blue-noise error, Sobol and PMJ02, any spp).

   --compare
      Renders a converged reference (--ref-spp samples per pixel, default 1024, with sobol
      when it is compiled in, else random, and a seed of its own; cached in RENDER_DIR, default
      build/render, as a float file named by scene, size, sampler, spp and a version tag, so
      later runs reuse it), then the scene with every sampler compiled in (or only --sampler),
      at --spp, and prints one line per sampler:
         NAME psnr=XX.XX ssim=0.XXXX rmse=X.XXXXXX time=X.XXXs
      psnr: 20 log10(1 / RMSE) over the R, G, B values of the tone-mapped images (clamp to
      [0,1], then gamma 1/2.2, the values written to the PNG before rounding to 8 bits);
      ssim: Wang et al. 2004 with an 11x11 Gaussian window (sigma 1.5, K1 0.01, K2 0.03) on the
      luminance of the tone-mapped images, averaged over the windows inside the image;
      rmse: over the linear (not tone-mapped, not clamped) R, G, B radiance; time: CPU seconds
      of the render. Writes RENDER_DIR/NAME.png, RENDER_DIR/reference.png and
      RENDER_DIR/compare.png (labelled tiles, reference first), RENDER_DIR/compare_crops.png
      (the same tiles cropped to the glass sphere and the floor, enlarged 2x to 4x by pixel
      repetition, so the noise of each sampler can be seen).
   --bn-metric
      What SS_SAMPLER_BLUE_NOISE does to this render: for every kind that takes the flag, at
      1 and 4 spp, with 1 and 8 bounces, over 3 seeds, the periodogram power of the linear
      luminance error (against the reference) below a quarter of Nyquist, with the flag over
      without (lower: the error moved to high screen frequencies). Prints
         bn_metric KIND spp=S bounces=B ratio=R
      and writes RENDER_DIR/bn_errors.png (the first kind's error images at 4 spp and one
      bounce, without and with the flag).
   --frame-times FILE.csv
      What each sampler costs a frame: every kind compiled in renders the scene at --spp and
      --size (the sampler's init included, one thread, CPU time), in 3 interleaved rounds, the
      best of each; prints
         frame KIND seconds=T ratio=R
      with R over random's frame, and writes FILE.csv (sampler,spp,size,seconds,ratio_random,
      target,met; the target: at most 1.2x random's for every kind but random, Poisson and
      Bridson, whose figure is reported). make bench runs it at 64 spp, 128 x 128.
   --compare-adaptive
      The same budget (--spp samples per pixel on average) spent uniformly and adaptively with
      a progressive sequence (pmj02, else sobol, else random; or --sampler): a first pass of
      spp/2 samples per pixel (rounded up to a power of two; fewer make the variance estimates
      too noisy to steer by), then rounds that double the sample count of the pixels with the
      largest estimated squared error per added sample (the variance of the mean of the
      pixel's samples, carried through the tone curve), each pixel continuing its own sequence
      so its sample count is a power of two and its samples a stratified prefix; a pixel whose
      estimated error is below half an 8-bit step stops. Prints
         uniform samples=S psnr=P
         adaptive samples=S psnr=P
      with S the samples taken (adaptive never more than uniform) and writes
      RENDER_DIR/uniform.png, RENDER_DIR/adaptive.png and RENDER_DIR/adaptive_spp.png.

   Bad arguments: exit status 2 and one line on stderr. Single-threaded, portable C99 (plus
   POSIX mkdir where available, to create RENDER_DIR). */
#if !defined(_WIN32) && !defined(_POSIX_C_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include "stb_image_write.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#if defined(_WIN32)
#include <direct.h>
#include <io.h>
#define PT_MKDIR(p) _mkdir(p)
#define PT_STDERR_IS_TTY() _isatty(_fileno(stderr))
#elif defined(__unix__) || defined(__APPLE__)
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>
#define PT_MKDIR(p) mkdir(p, 0777)
#define PT_STDERR_IS_TTY() isatty(fileno(stderr))
#else
#define PT_STDERR_IS_TTY() 0
#endif

#define PT_PI 3.14159265358979323846
#define MAX_BOUNCES 8
#define REF_VERSION 4 /* bump when the scene, the integrator or the sampling changes */

static const char *usage =
    "usage: pathtrace [--sampler NAME] [--spp N] [--size W] [--out FILE.png] [--seed S] [--dof]\n"
    "                 [--bounces B] [--compare | --compare-adaptive] [--ref-spp N]\n"
    "                 [--blue-noise] [--bn-metric] [--frame-times FILE.csv] [--render-dir DIR]\n"
    "                 [--quiet]\n";

/* ---------------------------------------------------------------------------------------------
   Vectors and the scene
   ------------------------------------------------------------------------------------------- */

typedef struct vec {
    double x, y, z;
} vec;

static vec v3(double x, double y, double z)
{
    vec v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}
static vec vadd(vec a, vec b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec vsub(vec a, vec b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec vmul(vec a, vec b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static vec vscale(vec a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static double vdot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec vcross(vec a, vec b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static vec vnorm(vec a) { return vscale(a, 1.0 / sqrt(vdot(a, a))); }
static double vmax(vec a) { return a.x > a.y ? (a.x > a.z ? a.x : a.z) : (a.y > a.z ? a.y : a.z); }

enum { MAT_DIFFUSE, MAT_MIRROR, MAT_GLASS, MAT_LIGHT };

/* A rectangle p + s u + t v, s, t in [0,1), u orthogonal to v; normal n = u x v / |u x v|. */
typedef struct quad {
    vec p, u, v, n;
    vec iu, iv; /* u / |u|^2 and v / |v|^2: the coordinates (s, t) of a point are dots */
    int mat;
    vec col;
} quad;

typedef struct sphere {
    vec c;
    double r;
    int mat;
    vec col;
} sphere;

typedef struct scene {
    quad q[6];
    int nq;
    sphere s[2];
    int ns;
    int light;   /* index of the light quad */
    vec le;      /* its emitted radiance (towards -y) */
    double area; /* its area */
    vec cam;
    double tanhalf, lens_r, focus;
    int bounces; /* the most path vertices, 1 .. MAX_BOUNCES */
} scene;

static quad mkquad(vec p, vec u, vec v, int mat, vec col)
{
    quad q;
    q.p = p;
    q.u = u;
    q.v = v;
    q.n = vnorm(vcross(u, v));
    q.iu = vscale(u, 1.0 / vdot(u, u));
    q.iv = vscale(v, 1.0 / vdot(v, v));
    q.mat = mat;
    q.col = col;
    return q;
}

static sphere mksphere(vec c, double r, int mat, vec col)
{
    sphere s;
    s.c = c;
    s.r = r;
    s.mat = mat;
    s.col = col;
    return s;
}

static void build_scene(scene *sc, int dof, int bounces)
{
    vec white = v3(0.75, 0.75, 0.75), red = v3(0.75, 0.25, 0.25), green = v3(0.25, 0.75, 0.25);
    vec one = v3(1, 1, 1);
    sc->nq = 0;
    sc->q[sc->nq++] = mkquad(v3(0, 0, 0), v3(0, 0, 1), v3(0, 1, 0), MAT_DIFFUSE, red); /* left */
    sc->q[sc->nq++] = mkquad(v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1), MAT_DIFFUSE, green);
    sc->q[sc->nq++] = mkquad(v3(0, 0, 0), v3(1, 0, 0), v3(0, 0, 1), MAT_DIFFUSE, white);
    sc->q[sc->nq++] = mkquad(v3(0, 1, 0), v3(0, 0, 1), v3(1, 0, 0), MAT_DIFFUSE, white);
    sc->q[sc->nq++] = mkquad(v3(0, 0, 0), v3(0, 1, 0), v3(1, 0, 0), MAT_DIFFUSE, white);
    /* the light: facing down (u x v = -y), just under the ceiling */
    sc->light = sc->nq;
    sc->q[sc->nq++] = mkquad(v3(0.2, 0.999, 0.2), v3(0.6, 0, 0), v3(0, 0, 0.6), MAT_LIGHT, one);
    sc->le = v3(2.7, 2.4, 2.0);
    sc->area = 0.6 * 0.6;
    sc->ns = 0;
    sc->s[sc->ns++] = mksphere(v3(0.28, 0.2, 0.36), 0.2, MAT_MIRROR, v3(0.95, 0.95, 0.95));
    sc->s[sc->ns++] = mksphere(v3(0.72, 0.2, 0.66), 0.2, MAT_GLASS, v3(0.98, 0.98, 0.98));
    sc->cam = v3(0.5, 0.5, 2.4);
    sc->tanhalf = tan(20.0 * PT_PI / 180.0);
    sc->lens_r = dof ? 0.05 : 0.0;
    sc->focus = 2.4 - 0.66; /* the glass sphere's depth */
    sc->bounces = bounces;
}

typedef struct hit {
    double t;
    vec p, n; /* geometric normal */
    int mat;
    vec col;
    int light;
} hit;

/* Nearest hit with t in (tmin, tmax); 0 when none. */
static int intersect(const scene *sc, vec o, vec d, double tmin, double tmax, hit *h)
{
    int i, found = 0;
    double best = tmax;
    for (i = 0; i < sc->nq; ++i) {
        const quad *q = &sc->q[i];
        double dn = vdot(d, q->n), t, a, b;
        vec w;
        if (dn == 0.0) continue;
        t = vdot(vsub(q->p, o), q->n) / dn;
        if (!(t > tmin && t < best)) continue;
        w = vsub(vadd(o, vscale(d, t)), q->p);
        a = vdot(w, q->iu);
        b = vdot(w, q->iv);
        if (a < 0.0 || a >= 1.0 || b < 0.0 || b >= 1.0) continue;
        best = t;
        found = 1;
        h->n = q->n;
        h->mat = q->mat;
        h->col = q->col;
        h->light = (i == sc->light);
    }
    for (i = 0; i < sc->ns; ++i) {
        const sphere *s = &sc->s[i];
        vec oc = vsub(o, s->c);
        double b = vdot(oc, d), c = vdot(oc, oc) - s->r * s->r, disc = b * b - c, sq, t;
        if (disc < 0.0) continue;
        sq = sqrt(disc);
        t = -b - sq;
        if (!(t > tmin)) t = -b + sq;
        if (!(t > tmin && t < best)) continue;
        best = t;
        found = 1;
        h->n = vscale(vsub(vadd(o, vscale(d, t)), s->c), 1.0 / s->r);
        h->mat = s->mat;
        h->col = s->col;
        h->light = 0;
    }
    if (found) {
        h->t = best;
        h->p = vadd(o, vscale(d, best));
    }
    return found;
}

/* ---------------------------------------------------------------------------------------------
   The samples of one pixel
   ------------------------------------------------------------------------------------------- */

static void die(const char *what, int code)
{
    fprintf(stderr, "pathtrace: %s: %s\n", what, ss_strerror(code));
    exit(1);
}

/* ---------------------------------------------------------------------------------------------
   Radiance
   ------------------------------------------------------------------------------------------- */

/* A cosine-weighted direction about the unit normal n from the 2D sample u (stratsamp's warp,
   about +z, turned into the frame of n). */
static vec cosine_dir(vec n, const double u[2])
{
    double l[3];
    vec t, b;
    ss_hemisphere_cosine_d(u, l);
    t = vnorm(vcross(fabs(n.x) > 0.5 ? v3(0, 1, 0) : v3(1, 0, 0), n));
    b = vcross(n, t);
    return vnorm(vadd(vadd(vscale(t, l[0]), vscale(b, l[1])), vscale(n, l[2])));
}

static vec reflect(vec d, vec n) { return vsub(d, vscale(n, 2.0 * vdot(d, n))); }

#define EPS 1e-7

/* Sample i of pixel (px, py). The slots: 0 the pixel position, 1 the lens (taken without
   --dof too, so the slots do not depend on it), then three a vertex, taken when the ray hit
   something: light sample, BSDF direction (2D), then the glass reflect / refract choice and
   Russian roulette (1D each: 1D strata of their own). A double renderer: double gets and
   warps throughout. */
static vec radiance(const scene *sc, ss_sampler *smp, uint32_t i, int px, int py, int w)
{
    double film[2], lens[2], lu[2], bu[2], pick, roulette;
    double sx, sy;
    vec o = sc->cam, d, L = v3(0, 0, 0), beta = v3(1, 1, 1);
    int b, specular = 1;
    hit h;

    ss_start_pixel_sample(smp, (uint32_t)px, (uint32_t)py, i);
    ss_get2d(smp, film);
    ss_get2d(smp, lens);
    sx = (2.0 * ((px + film[0]) / w) - 1.0) * sc->tanhalf;
    sy = (1.0 - 2.0 * ((py + film[1]) / w)) * sc->tanhalf;
    d = vnorm(v3(sx, sy, -1.0));
    if (sc->lens_r > 0.0) {
        vec focal = vadd(o, vscale(d, sc->focus / -d.z));
        double disk[2];
        ss_disk_concentric_d(lens, disk);
        o = vadd(o, v3(disk[0] * sc->lens_r, disk[1] * sc->lens_r, 0.0));
        d = vnorm(vsub(focal, o));
    }

    for (b = 0; b < sc->bounces; ++b) {
        vec n, p;
        int into;
        if (!intersect(sc, o, d, EPS, 1e30, &h)) break;
        ss_get2d(smp, lu);
        ss_get2d(smp, bu);
        pick = ss_get1d(smp);
        roulette = ss_get1d(smp);
        if (h.mat == MAT_LIGHT) {
            if (specular && vdot(d, h.n) < 0.0) L = vadd(L, vmul(beta, sc->le));
            break;
        }
        into = vdot(d, h.n) < 0.0;
        n = into ? h.n : vscale(h.n, -1.0); /* facing the incoming ray */
        p = h.p;
        if (h.mat == MAT_DIFFUSE) {
            /* next-event estimation: a uniform point of the light */
            const quad *lq = &sc->q[sc->light];
            vec lp, wl;
            double dist2, dist, cs, cl;
            hit sh;
            lp = vadd(lq->p, vadd(vscale(lq->u, lu[0]), vscale(lq->v, lu[1])));
            wl = vsub(lp, p);
            dist2 = vdot(wl, wl);
            dist = sqrt(dist2);
            wl = vscale(wl, 1.0 / dist);
            cs = vdot(wl, n);
            cl = -vdot(wl, lq->n);
            if (cs > 0.0 && cl > 0.0 &&
                !intersect(sc, vadd(p, vscale(n, EPS)), wl, EPS, dist * (1.0 - 1e-6), &sh)) {
                double g = cs * cl / dist2 * sc->area / PT_PI;
                L = vadd(L, vmul(beta, vscale(vmul(h.col, sc->le), g)));
            }
            d = cosine_dir(n, bu);
            o = vadd(p, vscale(n, EPS));
            beta = vmul(beta, h.col);
            specular = 0;
        } else if (h.mat == MAT_MIRROR) {
            d = reflect(d, n);
            o = vadd(p, vscale(n, EPS));
            beta = vmul(beta, h.col);
            specular = 1;
        } else { /* glass: Fresnel (Schlick) choice between reflection and refraction */
            double eta = into ? 1.0 / 1.5 : 1.5, c = -vdot(d, n);
            double k = 1.0 - eta * eta * (1.0 - c * c), f;
            if (k < 0.0) {
                f = 1.0;
            } else {
                double r0 = (1.0 - 1.5) / (1.0 + 1.5), ct = into ? c : sqrt(k), m;
                r0 *= r0;
                m = 1.0 - ct;
                f = r0 + (1.0 - r0) * m * m * m * m * m;
            }
            if (pick < f) {
                d = reflect(d, n);
                o = vadd(p, vscale(n, EPS));
            } else {
                d = vnorm(vadd(vscale(d, eta), vscale(n, eta * c - sqrt(k))));
                o = vsub(p, vscale(n, EPS));
            }
            beta = vmul(beta, h.col);
            specular = 1;
        }
        if (b >= 3) { /* Russian roulette */
            double q = vmax(beta);
            if (q > 0.95) q = 0.95;
            if (roulette >= q) break;
            beta = vscale(beta, 1.0 / q);
        }
    }
    return L;
}

/* ---------------------------------------------------------------------------------------------
   Progress, rendering
   ------------------------------------------------------------------------------------------- */

typedef struct progress {
    const char *label;
    int quiet, last;
} progress;

static void progress_show(progress *pg, double frac)
{
    int pct = (int)(frac * 100.0), k, fill = pct * 30 / 100;
    if (pg->quiet || fill == pg->last) return; /* redrawn 31 times at most */
    pg->last = fill;
    fprintf(stderr, "\r%-12s [", pg->label);
    for (k = 0; k < 30; ++k) fputc(k < fill ? '#' : '.', stderr);
    fprintf(stderr, "] %3d%%", pct);
    if (pct >= 100) fputc('\n', stderr);
    fflush(stderr);
}

/* The bar redraws itself with \r: only on a terminal (a log would get every frame). */
static void progress_start(progress *pg, const char *label, int quiet)
{
    pg->label = label;
    pg->quiet = quiet || !PT_STDERR_IS_TTY();
    pg->last = -1;
    progress_show(pg, 0.0);
}

typedef struct options {
    ss_kind kind;
    int kind_set;
    uint32_t spp, size, seed, ref_spp, bounces;
    const char *out, *dir;
    int dof, compare, adaptive, quiet, bn_metric;
    const char *frames; /* --frame-times: the CSV */
    unsigned flags; /* --blue-noise: SS_SAMPLER_BLUE_NOISE */
} options;

/* Renders w x w pixels with spp samples each into img (3 floats a pixel, linear radiance). */
static double render(const scene *sc, ss_kind kind, unsigned flags, uint32_t seed, uint32_t spp,
                     int w, float *img, const char *label, int quiet)
{
    ss_sampler smp;
    progress pg;
    int px, py, r;
    clock_t t0 = clock();
    if ((r = ss_sampler_init(&smp, kind, spp, seed, flags)) != SS_OK) die("ss_sampler_init", r);
    progress_start(&pg, label, quiet);
    for (py = 0; py < w; ++py) {
        for (px = 0; px < w; ++px) {
            uint32_t pix = (uint32_t)py * (uint32_t)w + (uint32_t)px, i;
            vec sum = v3(0, 0, 0);
            for (i = 0; i < spp; ++i) sum = vadd(sum, radiance(sc, &smp, i, px, py, w));
            img[3 * pix] = (float)(sum.x / spp);
            img[3 * pix + 1] = (float)(sum.y / spp);
            img[3 * pix + 2] = (float)(sum.z / spp);
        }
        progress_show(&pg, (double)(py + 1) / w);
    }
    if ((r = ss_sampler_status(&smp)) != SS_OK) die("ss_sampler", r);
    ss_sampler_release(&smp);
    return (double)(clock() - t0) / CLOCKS_PER_SEC;
}

/* ---------------------------------------------------------------------------------------------
   Images: tone mapping, metrics, PNG, labels
   ------------------------------------------------------------------------------------------- */

static double tonemap(double v)
{
    if (!(v > 0.0)) return 0.0;
    if (v >= 1.0) return 1.0;
    return pow(v, 1.0 / 2.2);
}

static void to_rgb8(const float *img, int npx, unsigned char *rgb)
{
    int k;
    for (k = 0; k < 3 * npx; ++k) rgb[k] = (unsigned char)(tonemap(img[k]) * 255.0 + 0.5);
}

static int write_png(const char *path, const float *img, int w)
{
    unsigned char *rgb = (unsigned char *)malloc((size_t)3 * w * w);
    int ok;
    if (!rgb) return 0;
    to_rgb8(img, w * w, rgb);
    ok = stbi_write_png(path, w, w, 3, rgb, 3 * w);
    free(rgb);
    if (!ok) fprintf(stderr, "pathtrace: cannot write %s\n", path);
    return ok;
}

static double psnr(const float *a, const float *ref, int npx)
{
    double se = 0.0;
    int k;
    for (k = 0; k < 3 * npx; ++k) {
        double e = tonemap(a[k]) - tonemap(ref[k]);
        se += e * e;
    }
    se /= 3.0 * npx;
    return se > 0.0 ? 10.0 * log10(1.0 / se) : 99.99;
}

static double rmse_linear(const float *a, const float *ref, int npx)
{
    double se = 0.0;
    int k;
    for (k = 0; k < 3 * npx; ++k) se += ((double)a[k] - ref[k]) * ((double)a[k] - ref[k]);
    return sqrt(se / (3.0 * npx));
}

static double lum_tm(const float *img, int k)
{
    return 0.2126 * tonemap(img[3 * k]) + 0.7152 * tonemap(img[3 * k + 1]) +
           0.0722 * tonemap(img[3 * k + 2]);
}

/* Mean SSIM over the 11 x 11 Gaussian windows (sigma 1.5) that lie inside the image. */
static double ssim(const float *a, const float *ref, int w)
{
    double g[11], gs = 0.0, c1 = 0.01 * 0.01, c2 = 0.03 * 0.03, total = 0.0;
    double *la = (double *)malloc(sizeof(double) * (size_t)w * w);
    double *lb = (double *)malloc(sizeof(double) * (size_t)w * w);
    int k, x, y, count = 0;
    if (!la || !lb || w < 11) {
        free(la);
        free(lb);
        return 0.0;
    }
    for (k = 0; k < 11; ++k) {
        g[k] = exp(-(k - 5) * (k - 5) / (2.0 * 1.5 * 1.5));
        gs += g[k];
    }
    for (k = 0; k < 11; ++k) g[k] /= gs;
    for (k = 0; k < w * w; ++k) {
        la[k] = lum_tm(a, k);
        lb[k] = lum_tm(ref, k);
    }
    for (y = 5; y + 5 < w; ++y)
        for (x = 5; x + 5 < w; ++x) {
            double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0, va, vb, cab;
            int i, j;
            for (j = 0; j < 11; ++j)
                for (i = 0; i < 11; ++i) {
                    double wt = g[i] * g[j];
                    int at = (y + j - 5) * w + x + i - 5;
                    double pa = la[at], pb = lb[at];
                    ma += wt * pa;
                    mb += wt * pb;
                    saa += wt * pa * pa;
                    sbb += wt * pb * pb;
                    sab += wt * pa * pb;
                }
            va = saa - ma * ma;
            vb = sbb - mb * mb;
            cab = sab - ma * mb;
            total += ((2 * ma * mb + c1) * (2 * cab + c2)) /
                     ((ma * ma + mb * mb + c1) * (va + vb + c2));
            ++count;
        }
    free(la);
    free(lb);
    return total / count;
}

/* A 5 x 7 font of the characters the labels use (lower case is drawn as upper case). */
typedef struct glyph {
    char c;
    const char *rows; /* 7 rows of 5, '#' = ink */
} glyph;

static const glyph font[] = {
    {'A', " ### #   ##   #######   ##   ##   #"}, {'B', "#### #   ##   ##### #   ##   ##### "},
    {'C', " ### #   ##    #    #    #   # ### "}, {'D', "#### #   ##   ##   ##   ##   ##### "},
    {'E', "######    #    #### #    #    #####"}, {'F', "######    #    #### #    #    #    "},
    {'G', " ### #   ##    # ####   ##   # ####"}, {'H', "#   ##   ##   #######   ##   ##   #"},
    {'I', " ###   #    #    #    #    #   ### "}, {'J', "  ###   #    #    #    # #  #  ##  "},
    {'K', "#   ##  # # #  ##   # #  #  # #   #"}, {'L', "#    #    #    #    #    #    #####"},
    {'M', "#   ### ### # ##   ##   ##   ##   #"}, {'N', "#   ###  ## # ##  ###   ##   ##   #"},
    {'O', " ### #   ##   ##   ##   ##   # ### "}, {'P', "#### #   ##   ##### #    #    #    "},
    {'Q', " ### #   ##   ##   ## # ##  #  ## #"}, {'R', "#### #   ##   ##### # #  #  # #   #"},
    {'S', " #####    #     ###     #    ##### "}, {'T', "#####  #    #    #    #    #    #  "},
    {'U', "#   ##   ##   ##   ##   ##   # ### "}, {'V', "#   ##   ##   ##   ##   # # #   #  "},
    {'W', "#   ##   ##   ## # ## # ## # # # # "}, {'X', "#   ##   # # #   #   # # #   ##   #"},
    {'Y', "#   ##   # # #   #    #    #    #  "}, {'Z', "#####    #   #   #   #   #    #####"},
    {'0', " ### #   ##  ### # ###  ##   # ### "}, {'1', "  #   ##    #    #    #    #   ### "},
    {'2', " ### #   #    #   #   #   #   #####"}, {'3', "#####   #   #   ###     ##   # ### "},
    {'4', "   #   ##  # # #  # #####   #    # "}, {'5', "######    ####     #    ##   # ### "},
    {'6', "  ##  #   #    #### #   ##   # ### "}, {'7', "#####    #   #   #   #    #    #   "},
    {'8', " ### #   ##   # ### #   ##   # ### "}, {'9', " ### #   ##   # ####    #   #  ##  "},
    {'.', "                         ##   ##   "}, {'=', "          #####     #####          "},
    {'-', "               ###                 "}, {':', "      ##   ##        ##   ##       "},
    {'/', "    #    #   #   #   #   #    #    "}, {'(', "   #   #   #    #    #     #     # "},
    {')', " #     #     #    #    #   #   #   "},
};

static const char *glyph_rows(char c)
{
    size_t k;
    if (c >= 'a' && c <= 'z') c = (char)(c - 'a' + 'A');
    for (k = 0; k < sizeof font / sizeof font[0]; ++k)
        if (font[k].c == c) return font[k].rows;
    return NULL; /* space and anything else: blank */
}

/* Draws text at (x0, y0) into an rgb canvas of width cw and height ch, scaled by s; clips. */
static void draw_text(unsigned char *rgb, int cw, int ch, int x0, int y0, int s, const char *text)
{
    int k, r, c, a, b;
    for (k = 0; text[k]; ++k) {
        const char *g = glyph_rows(text[k]);
        if (!g) continue;
        for (r = 0; r < 7; ++r)
            for (c = 0; c < 5; ++c) {
                if (g[r * 5 + c] != '#') continue;
                for (b = 0; b < s; ++b)
                    for (a = 0; a < s; ++a) {
                        int x = x0 + (k * 6 + c) * s + a, y = y0 + r * s + b;
                        if (x < 0 || y < 0 || x >= cw || y >= ch) continue;
                        rgb[3 * (y * cw + x)] = rgb[3 * (y * cw + x) + 1] =
                            rgb[3 * (y * cw + x) + 2] = 255;
                    }
            }
    }
}

/* Tiles (a label band over each image), up to `per_row` a row; reference first. Each tile is
   the square crop of side cs at (cx, cy) of its w x w image, enlarged `zoom` times by pixel
   repetition (nearest neighbour: the noise stays as rendered). */
static int write_tiles(const char *path, float *const *imgs, char (*labels)[48], int count, int w,
                       int cx, int cy, int cs, int zoom, int per_row)
{
    int tsz = cs * zoom, s = tsz >= 256 ? 2 : 1, band = 11 * s;
    int cols = count < per_row ? count : per_row;
    int rows = (count + cols - 1) / cols, gap = 2, tw = tsz + gap, th = tsz + band + gap;
    int cw = cols * tw + gap, ch = rows * th + gap, k, ok;
    unsigned char *rgb = (unsigned char *)calloc((size_t)3 * cw * ch, 1);
    unsigned char *tile = (unsigned char *)malloc((size_t)3 * w * w);
    if (!rgb || !tile) {
        free(rgb);
        free(tile);
        return 0;
    }
    memset(rgb, 40, (size_t)3 * cw * ch);
    for (k = 0; k < count; ++k) {
        int x0 = gap + (k % cols) * tw, y0 = gap + (k / cols) * th, x, y;
        to_rgb8(imgs[k], w * w, tile);
        for (y = 0; y < tsz; ++y)
            for (x = 0; x < tsz; ++x)
                memcpy(rgb + 3 * ((size_t)(y0 + band + y) * cw + x0 + x),
                       tile + (size_t)3 * ((size_t)(cy + y / zoom) * w + cx + x / zoom), 3);
        draw_text(rgb, cw, ch, x0 + 2 * s, y0 + 2 * s, s, labels[k]);
    }
    ok = stbi_write_png(path, cw, ch, 3, rgb, 3 * cw);
    if (!ok) fprintf(stderr, "pathtrace: cannot write %s\n", path);
    free(rgb);
    free(tile);
    return ok;
}

/* The whole images, up to 5 a row. */
static int write_compare(const char *path, float *const *imgs, char (*labels)[48], int count, int w)
{
    return write_tiles(path, imgs, labels, count, w, 0, 0, w, 1, 5);
}

/* A crop of each image, 3/8 of it a side, enlarged 4x (3x from 129 pixels up, 2x from 256 up:
   tiles of 144 pixels a side or more), where the noise of the samplers can be told apart: the glass sphere, its caustic
   and the floor's soft shadows (the lower right of the box). */
static int write_crops(const char *path, float *const *imgs, char (*labels)[48], int count, int w)
{
    int cs = (3 * w) / 8, zoom = w >= 256 ? 2 : w > 128 ? 3 : 4;
    if (cs < 8) return write_compare(path, imgs, labels, count, w);
    return write_tiles(path, imgs, labels, count, w, w / 2, w - cs - w / 16, cs, zoom, 6);
}

/* ---------------------------------------------------------------------------------------------
   The reference, cached as a float file
   ------------------------------------------------------------------------------------------- */

static void make_dir(const char *dir)
{
#ifdef PT_MKDIR
    /* creates each missing component of dir */
    char buf[1024];
    size_t k, len = strlen(dir);
    if (len >= sizeof buf) return;
    memcpy(buf, dir, len + 1);
    for (k = 1; k <= len; ++k)
        if (buf[k] == '/' || buf[k] == '\0') {
            char keep = buf[k];
            buf[k] = '\0';
            (void)PT_MKDIR(buf);
            buf[k] = keep;
        }
#else
    (void)dir;
#endif
}

static void join(char *out, size_t cap, const char *dir, const char *name)
{
    snprintf(out, cap, "%s/%s", dir, name);
}

#define REF_SEED 0x52454630u /* a seed no test render uses by default */

static ss_kind reference_kind(void)
{
    if (ss_kind_available(SS_SOBOL) && ss_kind_random_access(SS_SOBOL)) return SS_SOBOL;
    return SS_RANDOM;
}

/* Loads the cached reference or renders and caches it. */
static float *get_reference(const scene *sc, const options *op)
{
    char name[256], path[1200], head[256], want[256];
    int w = (int)op->size;
    size_t npx = (size_t)w * w;
    float *ref = (float *)malloc(sizeof(float) * 3 * npx);
    ss_kind rk = reference_kind();
    FILE *f;
    if (!ref) die("reference image", SS_ERR_NOMEM);
    snprintf(name, sizeof name, "ref_cornell%s_b%u_%d_%s%u_v%d.f32", op->dof ? "dof" : "",
             (unsigned)op->bounces, w, ss_kind_name(rk), (unsigned)op->ref_spp, REF_VERSION);
    join(path, sizeof path, op->dir, name);
    snprintf(want, sizeof want, "pathtrace reference v%d %s b%u %d %s %u\n", REF_VERSION,
             op->dof ? "dof" : "pinhole", (unsigned)op->bounces, w, ss_kind_name(rk),
             (unsigned)op->ref_spp);
    f = fopen(path, "rb");
    if (f) {
        size_t hl = strlen(want);
        if (fread(head, 1, hl, f) == hl && memcmp(head, want, hl) == 0 &&
            fread(ref, sizeof(float), 3 * npx, f) == 3 * npx) {
            fclose(f);
            if (!op->quiet) fprintf(stderr, "reference: %s (cached)\n", path);
            return ref;
        }
        fclose(f);
    }
    {
        double t = render(sc, rk, 0u, REF_SEED, op->ref_spp, w, ref, "reference", op->quiet);
        if (!op->quiet)
            fprintf(stderr, "reference: %s at %u spp in %.1fs -> %s\n", ss_kind_name(rk),
                    (unsigned)op->ref_spp, t, path);
    }
    make_dir(op->dir);
    f = fopen(path, "wb");
    if (!f || fwrite(want, 1, strlen(want), f) != strlen(want) ||
        fwrite(ref, sizeof(float), 3 * npx, f) != 3 * npx) {
        fprintf(stderr, "pathtrace: cannot write the reference cache %s\n", path);
    }
    if (f) fclose(f);
    return ref;
}

/* ---------------------------------------------------------------------------------------------
   --compare
   ------------------------------------------------------------------------------------------- */

/* The error of img against ref as a grey picture: |luminance difference| times gain. */
static float *error_image(const float *img, const float *ref, int npx, double gain)
{
    float *e = (float *)malloc(sizeof(float) * 3 * (size_t)npx);
    int k;
    if (!e) die("error image", SS_ERR_NOMEM);
    for (k = 0; k < npx; ++k) {
        double d = 0.2126 * (img[3 * k] - ref[3 * k]) + 0.7152 * (img[3 * k + 1] - ref[3 * k + 1]) +
                   0.0722 * (img[3 * k + 2] - ref[3 * k + 2]);
        e[3 * k] = e[3 * k + 1] = e[3 * k + 2] = (float)(fabs(d) * gain);
    }
    return e;
}

/* The kinds that take SS_SAMPLER_BLUE_NOISE at spp (the sampler says which), in ks */
static int bn_kinds(ss_kind *ks, uint32_t spp)
{
    int k, n = 0;
    for (k = 0; k < SS_KIND_COUNT; ++k) {
        ss_sampler probe;
        if (!ss_kind_available((ss_kind)k)) continue;
        if (ss_sampler_init(&probe, (ss_kind)k, spp, 1u, SS_SAMPLER_BLUE_NOISE) == SS_OK) ks[n++] = (ss_kind)k;
        ss_sampler_release(&probe);
    }
    return n;
}

/* The kinds with blue noise again with SS_SAMPLER_BLUE_NOISE (NAME+bn lines), and their error images
   beside those of the plain ones (RENDER_DIR/errors.png): the blue-noise error is fine grain. */
static int compare_blue_noise(const scene *sc, const options *op, float *const *imgs,
                              char (*labels)[48], int count)
{
    int w = (int)op->size, npx = w * w, a, ne = 0, ok = 1, k;
    float *errs[4];
    char elab[4][48], path[1200], name[64];
    ss_kind ks[SS_KIND_COUNT];
    int nk = bn_kinds(ks, op->spp);
    for (a = 0; a < nk; ++a) {
        float *img;
        double t, p;
        const char *kn = ss_kind_name(ks[a]);
        int plain = -1;
        if (!ss_kind_available(ks[a]) || (op->kind_set && ks[a] != op->kind)) continue;
        for (k = 1; k < count; ++k)
            if (strncmp(labels[k], kn, strlen(kn)) == 0 && labels[k][strlen(kn)] == ' ') plain = k;
        img = (float *)malloc(sizeof(float) * 3 * (size_t)npx);
        if (!img) die("image", SS_ERR_NOMEM);
        snprintf(name, sizeof name, "%s+bn", kn);
        t = render(sc, ks[a], SS_SAMPLER_BLUE_NOISE, op->seed, op->spp, w, img, name, op->quiet);
        p = psnr(img, imgs[0], npx);
        printf("%s psnr=%.2f ssim=%.4f rmse=%.6f time=%.3fs\n", name, p, ssim(img, imgs[0], w),
               rmse_linear(img, imgs[0], npx), t);
        fflush(stdout);
        snprintf(path, sizeof path, "%s/%s.png", op->dir, name);
        ok &= write_png(path, img, w);
        if (plain >= 0 && ne + 2 <= 4) {
            errs[ne] = error_image(imgs[plain], imgs[0], npx, 4.0);
            snprintf(elab[ne++], sizeof elab[0], "%s error", kn);
            errs[ne] = error_image(img, imgs[0], npx, 4.0);
            snprintf(elab[ne++], sizeof elab[0], "%s+bn error", kn);
        }
        free(img);
    }
    if (ne > 0) {
        join(path, sizeof path, op->dir, "errors.png");
        ok &= write_tiles(path, errs, elab, ne, w, 0, 0, w, w <= 128 ? 2 : 1, 4);
        for (k = 0; k < ne; ++k) free(errs[k]);
    }
    return ok;
}

/* The luminance error's periodogram power below a quarter of Nyquist: |F(u, v)|^2 over
   0 < u^2 + v^2 < (w/8)^2 of the w x w DFT of the error (rows, then columns, only the
   frequencies kept). */
static double low_power(const float *img, const float *ref, int w)
{
    int K = w / 8, x, y, u, v, nf = 2 * K + 1;
    double *re = (double *)calloc((size_t)w * nf, sizeof(double)), *im = (double *)calloc((size_t)w * nf, sizeof(double));
    double sum = 0;
    if (!re || !im) die("periodogram", SS_ERR_NOMEM);
    for (y = 0; y < w; ++y) /* row DFT at u = -K .. K */
        for (u = -K; u <= K; ++u) {
            double a = 0, b = 0;
            for (x = 0; x < w; ++x) {
                const float *p = img + 3 * (y * w + x), *q = ref + 3 * (y * w + x);
                double d = 0.2126 * (p[0] - q[0]) + 0.7152 * (p[1] - q[1]) + 0.0722 * (p[2] - q[2]);
                double t = -2.0 * PT_PI * u * x / w;
                a += d * cos(t);
                b += d * sin(t);
            }
            re[y * nf + u + K] = a;
            im[y * nf + u + K] = b;
        }
    for (u = -K; u <= K; ++u)
        for (v = -K; v <= K; ++v) {
            double a = 0, b = 0;
            if (u * u + v * v >= K * K || (u == 0 && v == 0)) continue;
            for (y = 0; y < w; ++y) {
                double t = -2.0 * PT_PI * v * y / w, c = cos(t), s = sin(t);
                double r0 = re[y * nf + u + K], i0 = im[y * nf + u + K];
                a += r0 * c - i0 * s;
                b += r0 * s + i0 * c;
            }
            sum += a * a + b * b;
        }
    free(re);
    free(im);
    return sum;
}

/* --bn-metric: what SS_SAMPLER_BLUE_NOISE does to this render's error. For each kind that
   takes the flag, 1 and 4 spp, 1 and 8 bounces, 3 seeds (op->seed on): the linear luminance
   error against the reference (op->ref_spp samples, a seed of its own), its power below a
   quarter of Nyquist, with the flag over without (summed over the seeds). Prints
       bn_metric KIND spp=S bounces=B ratio=R
   and writes RENDER_DIR/bn_errors.png: the error images of the first kind at 4 spp and one
   bounce, without and with the flag, side by side (the same gain). */
static int run_bn_metric(const options *op)
{
    static const uint32_t spps[2] = {1, 4}, bnc[2] = {1, 8};
    int w = (int)op->size, npx = w * w, a, b, k, ok = 1, nk;
    ss_kind ks[SS_KIND_COUNT];
    float *img = (float *)malloc(sizeof(float) * 3 * (size_t)npx), *errs[2] = {NULL, NULL};
    char elab[2][48], path[1200];
    if (!img) die("image", SS_ERR_NOMEM);
    nk = bn_kinds(ks, 4u);
    make_dir(op->dir);
    for (b = 0; b < 2; ++b) {
        scene sc;
        options o = *op;
        float *ref;
        o.bounces = bnc[b];
        build_scene(&sc, op->dof, (int)bnc[b]);
        ref = get_reference(&sc, &o);
        for (k = 0; k < nk; ++k)
            for (a = 0; a < 2; ++a) {
                double pl = 0, pb = 0;
                uint32_t sd;
                for (sd = 0; sd < 3u; ++sd) {
                    render(&sc, ks[k], 0u, op->seed + sd, spps[a], w, img, ss_kind_name(ks[k]), 1);
                    pl += low_power(img, ref, w);
                    if (k == 0 && a == 1 && b == 0 && sd == 0) errs[0] = error_image(img, ref, npx, 8.0);
                    render(&sc, ks[k], SS_SAMPLER_BLUE_NOISE, op->seed + sd, spps[a], w, img, ss_kind_name(ks[k]), 1);
                    pb += low_power(img, ref, w);
                    if (k == 0 && a == 1 && b == 0 && sd == 0) errs[1] = error_image(img, ref, npx, 8.0);
                }
                printf("bn_metric %s spp=%u bounces=%u ratio=%.3f\n", ss_kind_name(ks[k]), (unsigned)spps[a],
                       (unsigned)bnc[b], pl > 0 ? pb / pl : 0.0);
                fflush(stdout);
            }
        free(ref);
    }
    if (errs[0] && errs[1]) {
        snprintf(elab[0], sizeof elab[0], "%s error", ss_kind_name(ks[0]));
        snprintf(elab[1], sizeof elab[1], "%s+bn error", ss_kind_name(ks[0]));
        join(path, sizeof path, op->dir, "bn_errors.png");
        ok &= write_tiles(path, errs, elab, 2, w, 0, 0, w, w <= 128 ? 2 : 1, 4);
    }
    free(errs[0]);
    free(errs[1]);
    free(img);
    return ok ? 0 : 1;
}

static int run_compare(const scene *sc, const options *op)
{
    int w = (int)op->size, npx = w * w, k, count = 0, ok = 1;
    float *imgs[SS_KIND_COUNT + 1];
    char labels[SS_KIND_COUNT + 1][48];
    char path[1200], name[64];
    imgs[0] = get_reference(sc, op);
    snprintf(labels[0], sizeof labels[0], "reference %u", (unsigned)op->ref_spp);
    count = 1;
    make_dir(op->dir);
    join(path, sizeof path, op->dir, "reference.png");
    ok &= write_png(path, imgs[0], w);
    for (k = 0; k < SS_KIND_COUNT; ++k) {
        ss_kind kind = (ss_kind)k;
        double t, p;
        float *img;
        if (!ss_kind_available(kind) || (op->kind_set && kind != op->kind)) continue;
        img = (float *)malloc(sizeof(float) * 3 * (size_t)npx);
        if (!img) die("image", SS_ERR_NOMEM);
        t = render(sc, kind, op->flags, op->seed, op->spp, w, img, ss_kind_name(kind), op->quiet);
        p = psnr(img, imgs[0], npx);
        printf("%s psnr=%.2f ssim=%.4f rmse=%.6f time=%.3fs\n", ss_kind_name(kind), p,
               ssim(img, imgs[0], w), rmse_linear(img, imgs[0], npx), t);
        fflush(stdout);
        snprintf(name, sizeof name, "%s.png", ss_kind_name(kind));
        join(path, sizeof path, op->dir, name);
        ok &= write_png(path, img, w);
        snprintf(labels[count], sizeof labels[count], "%s %.2fdB", ss_kind_name(kind), p);
        imgs[count++] = img;
    }
    join(path, sizeof path, op->dir, "compare_crops.png");
    ok &= write_crops(path, imgs, labels, count, w);
    join(path, sizeof path, op->dir, "compare.png");
    ok &= write_compare(path, imgs, labels, count, w);
    ok &= compare_blue_noise(sc, op, imgs, labels, count);
    if (ok && !op->quiet)
        fprintf(stderr, "wrote %s (reference first, then each sampler at %u spp) and %s/NAME.png\n",
                path, (unsigned)op->spp, op->dir);
    for (k = 0; k < count; ++k) free(imgs[k]);
    return ok ? 0 : 1;
}

/* ---------------------------------------------------------------------------------------------
   --frame-times
   ------------------------------------------------------------------------------------------- */

static int run_frame_times(const scene *sc, const options *op)
{
    int w = (int)op->size, k, round, ok = 1;
    double best[SS_KIND_COUNT];
    float *img = (float *)malloc(sizeof(float) * 3 * (size_t)w * w);
    FILE *f;
    if (!img) die("image", SS_ERR_NOMEM);
    for (k = 0; k < SS_KIND_COUNT; ++k) best[k] = -1.0;
    for (round = 0; round < 3; ++round) /* interleaved: a slow stretch of the machine hits all */
        for (k = 0; k < SS_KIND_COUNT; ++k) {
            double t;
            if (!ss_kind_available((ss_kind)k)) continue;
            t = render(sc, (ss_kind)k, 0, op->seed, op->spp, w, img, ss_kind_name((ss_kind)k), 1);
            if (best[k] < 0.0 || t < best[k]) best[k] = t;
        }
    free(img);
    f = fopen(op->frames, "w");
    if (!f) {
        fprintf(stderr, "pathtrace: cannot write %s\n", op->frames);
        return 1;
    }
    fprintf(f, "sampler,spp,size,seconds,ratio_random,target,met\n");
    for (k = 0; k < SS_KIND_COUNT; ++k) {
        ss_kind kind = (ss_kind)k;
        double r = best[SS_RANDOM] > 0.0 ? best[k] / best[SS_RANDOM] : 0.0;
        int target = kind != SS_RANDOM && kind != SS_POISSON && kind != SS_BRIDSON;
        if (best[k] < 0.0) continue;
        printf("frame %s seconds=%.3f ratio=%.3f\n", ss_kind_name(kind), best[k], r);
        fprintf(f, "%s,%u,%u,%.4f,%.4f,%s,%d\n", ss_kind_name(kind), (unsigned)op->spp, (unsigned)op->size,
                best[k], r, target ? "<= 1.2x random" : "", target ? r <= 1.2 : -1);
    }
    ok = fclose(f) == 0;
    return ok ? 0 : 1;
}

/* ---------------------------------------------------------------------------------------------
   --compare-adaptive
   ------------------------------------------------------------------------------------------- */

typedef struct pixstat {
    double sum[3], sq[3]; /* sums of the samples and of their squares */
    uint32_t n;           /* samples taken: a power of two */
    int done;             /* estimated error below the threshold, or at the cap */
} pixstat;

/* Estimated squared error of the tone-mapped mean of a pixel (summed over R, G, B): the
   variance of the mean of each channel times the squared slope of the tone curve at it. */
static double est_err2(const pixstat *s)
{
    double e = 0.0;
    int c;
    for (c = 0; c < 3; ++c) {
        double m = s->sum[c] / s->n, var = s->sq[c] / s->n - m * m, slope;
        if (var < 0.0) var = 0.0;
        if (m >= 1.0)
            slope = 0.0;
        else
            slope = (1.0 / 2.2) * pow(m > 0.01 ? m : 0.01, 1.0 / 2.2 - 1.0);
        e += slope * slope * var / (s->n > 1 ? s->n - 1 : 1);
    }
    return e;
}

/* Takes samples [from, to) of pixel pix into its statistics. */
static void take(const scene *sc, ss_sampler *smp, int w, int pix, pixstat *st, uint32_t from,
                 uint32_t to)
{
    uint32_t i;
    for (i = from; i < to; ++i) {
        vec L = radiance(sc, smp, i, pix % w, pix / w, w);
        st->sum[0] += L.x;
        st->sum[1] += L.y;
        st->sum[2] += L.z;
        st->sq[0] += L.x * L.x;
        st->sq[1] += L.y * L.y;
        st->sq[2] += L.z * L.z;
    }
    st->n = to;
}

static int cmp_desc(const void *a, const void *b)
{
    double x = ((const double *)a)[0], y = ((const double *)b)[0];
    if (x != y) return x < y ? 1 : -1;
    return ((const double *)a)[1] < ((const double *)b)[1] ? -1 : 1; /* by pixel: stable */
}

static int run_adaptive(const scene *sc, const options *op)
{
    int w = (int)op->size, npx = w * w, k, ok = 1;
    ss_kind kind = op->kind;
    float *ref, *uni, *ada, *spp_img;
    pixstat *st;
    ss_sampler smp;
    double *order, thr2 = (0.5 / 255.0) * (0.5 / 255.0) * 3.0, p_uni, p_ada;
    uint64_t budget = (uint64_t)op->spp * npx, used = 0;
    uint32_t s0 = op->spp / 2, cap = 1, maxn = 0;
    char path[1200];
    progress pg;

    if (!op->kind_set) {
        kind = ss_kind_available(SS_PMJ02) ? SS_PMJ02
             : ss_kind_available(SS_SOBOL) ? SS_SOBOL : SS_RANDOM;
    }
    if (s0 < 1) s0 = 1;
    while (cap < s0) cap <<= 1;
    s0 = cap; /* the first pass: a power of two, at least spp / 2 */
    while (cap < 8u * op->spp) cap <<= 1; /* the most one pixel may get */
    if (!ss_kind_progressive(kind)) {
        fprintf(stderr, "pathtrace: --compare-adaptive needs a progressive sequence (one whose "
                        "first points do not depend on n, such as sobol), not %s\n",
                ss_kind_name(kind));
        return 2;
    }
    ref = get_reference(sc, op);
    uni = (float *)malloc(sizeof(float) * 3 * (size_t)npx);
    ada = (float *)malloc(sizeof(float) * 3 * (size_t)npx);
    spp_img = (float *)malloc(sizeof(float) * 3 * (size_t)npx);
    st = (pixstat *)calloc((size_t)npx, sizeof(pixstat));
    order = (double *)malloc(sizeof(double) * 2 * (size_t)npx);
    if (!uni || !ada || !spp_img || !st || !order) die("adaptive buffers", SS_ERR_NOMEM);

    render(sc, kind, op->flags, op->seed, op->spp, w, uni, "uniform", op->quiet);
    p_uni = psnr(uni, ref, npx);

    /* Every pixel continues its own sequence past the first pass (s0, the sampler's spp):
       sample i of a pixel is the same point whatever count it ends with, and each
       power-of-two prefix of s0 or more samples is a stratified prefix of the sequence. */
    if ((k = ss_sampler_init(&smp, kind, s0, op->seed, op->flags)) != SS_OK) die("ss_sampler_init", k);
    progress_start(&pg, "adaptive", op->quiet);
    for (k = 0; k < npx; ++k) {
        take(sc, &smp, w, k, &st[k], 0, s0);
        used += s0;
    }
    progress_show(&pg, (double)used / budget);
    for (;;) {
        uint64_t left = budget - used, round = left / 2, spent = 0;
        int cand = 0, j;
        for (k = 0; k < npx; ++k) {
            double e2;
            if (st[k].done) continue;
            if (st[k].n >= cap) {
                st[k].done = 1;
                continue;
            }
            e2 = est_err2(&st[k]);
            if (e2 < thr2) {
                st[k].done = 1;
                continue;
            }
            order[2 * cand] = e2 / st[k].n; /* error removed per added sample */
            order[2 * cand + 1] = k;
            ++cand;
        }
        if (cand == 0 || left == 0) break;
        qsort(order, (size_t)cand, 2 * sizeof(double), cmp_desc);
        if (round < (uint64_t)st[(int)order[1]].n) round = left; /* the last round */
        for (j = 0; j < cand; ++j) {
            int pix = (int)order[2 * j + 1];
            uint32_t n = st[pix].n;
            if (spent + n > round) continue;
            take(sc, &smp, w, pix, &st[pix], n, 2 * n);
            spent += n;
        }
        if (spent == 0) break;
        used += spent;
        progress_show(&pg, (double)used / budget);
    }
    progress_show(&pg, 1.0);
    ss_sampler_release(&smp);
    for (k = 0; k < npx; ++k) {
        int c;
        for (c = 0; c < 3; ++c) ada[3 * k + c] = (float)(st[k].sum[c] / st[k].n);
        if (st[k].n > maxn) maxn = st[k].n;
    }
    for (k = 0; k < npx; ++k) /* the sample counts, as a picture: log2 n / log2 max */
        spp_img[3 * k] = spp_img[3 * k + 1] = spp_img[3 * k + 2] =
            (float)pow(log((double)st[k].n + 1.0) / log((double)maxn + 1.0), 2.2);
    p_ada = psnr(ada, ref, npx);
    printf("uniform samples=%llu psnr=%.2f\n", (unsigned long long)budget, p_uni);
    printf("adaptive samples=%llu psnr=%.2f\n", (unsigned long long)used, p_ada);
    if (!op->quiet)
        fprintf(stderr, "adaptive: %s, first pass %u spp, cap %u spp, most used %u spp\n",
                ss_kind_name(kind), (unsigned)s0, (unsigned)cap, (unsigned)maxn);
    make_dir(op->dir);
    join(path, sizeof path, op->dir, "uniform.png");
    ok &= write_png(path, uni, w);
    join(path, sizeof path, op->dir, "adaptive.png");
    ok &= write_png(path, ada, w);
    join(path, sizeof path, op->dir, "adaptive_spp.png");
    ok &= write_png(path, spp_img, w);
    free(ref);
    free(uni);
    free(ada);
    free(spp_img);
    free(st);
    free(order);
    return ok ? 0 : 1;
}

/* ---------------------------------------------------------------------------------------------
   Command line
   ------------------------------------------------------------------------------------------- */

static int bad(const char *fmt, const char *arg)
{
    fputs("pathtrace: ", stderr);
    fprintf(stderr, fmt, arg);
    fputc('\n', stderr);
    return 2;
}

static int parse_u32(const char *s, uint32_t lo, uint32_t hi, uint32_t *out)
{
    char *end;
    unsigned long long v;
    if (!s || !*s || *s == '-' || *s == '+' || *s == ' ') return 0;
    errno = 0;
    v = strtoull(s, &end, 0);
    if (errno || *end || v < lo || v > hi) return 0;
    *out = (uint32_t)v;
    return 1;
}

int main(int argc, char **argv)
{
    options op;
    scene sc;
    int a;
    op.kind = SS_RANDOM;
    op.kind_set = 0;
    op.spp = 16;
    op.size = 256;
    op.seed = 1;
    op.ref_spp = 1024;
    op.bounces = MAX_BOUNCES;
    op.out = "pathtrace.png";
    op.dir = "build/render";
    op.dof = op.compare = op.adaptive = op.quiet = op.bn_metric = 0;
    op.frames = NULL;
    op.flags = 0;
    for (a = 1; a < argc; ++a) {
        const char *f = argv[a];
        const char *v = a + 1 < argc ? argv[a + 1] : NULL;
        if (strcmp(f, "--dof") == 0) op.dof = 1;
        else if (strcmp(f, "--blue-noise") == 0) op.flags |= SS_SAMPLER_BLUE_NOISE;
        else if (strcmp(f, "--compare") == 0) op.compare = 1;
        else if (strcmp(f, "--bn-metric") == 0) op.bn_metric = 1;
        else if (strcmp(f, "--compare-adaptive") == 0) op.adaptive = 1;
        else if (strcmp(f, "--quiet") == 0) op.quiet = 1;
        else if (strcmp(f, "--help") == 0 || strcmp(f, "-h") == 0) {
            fputs(usage, stdout);
            return 0;
        } else if (strcmp(f, "--sampler") == 0 || strcmp(f, "--spp") == 0 ||
                   strcmp(f, "--size") == 0 || strcmp(f, "--out") == 0 ||
                   strcmp(f, "--seed") == 0 || strcmp(f, "--ref-spp") == 0 ||
                   strcmp(f, "--bounces") == 0 || strcmp(f, "--frame-times") == 0 ||
                   strcmp(f, "--render-dir") == 0) {
            if (!v) return bad("%s needs a value", f);
            ++a;
            if (strcmp(f, "--sampler") == 0) {
                unsigned fl = 0;
                if (ss_sampler_parse(v, &op.kind, &fl) != SS_OK)
                    return bad("unknown sampler '%s' (a kind's name, then +bn for blue noise)", v);
                op.flags |= fl;
                if (!ss_kind_available(op.kind))
                    return bad("sampler '%s' is not compiled in", v);
                op.kind_set = 1;
            } else if (strcmp(f, "--spp") == 0) {
                if (!parse_u32(v, 1, 1u << 20, &op.spp))
                    return bad("--spp wants a count from 1 to 1048576, not '%s'", v);
            } else if (strcmp(f, "--size") == 0) {
                if (!parse_u32(v, 1, 4096, &op.size))
                    return bad("--size wants a width from 1 to 4096, not '%s'", v);
            } else if (strcmp(f, "--bounces") == 0) {
                if (!parse_u32(v, 1, MAX_BOUNCES, &op.bounces))
                    return bad("--bounces wants a count from 1 to 8, not '%s'", v);
            } else if (strcmp(f, "--ref-spp") == 0) {
                if (!parse_u32(v, 1, 1u << 20, &op.ref_spp))
                    return bad("--ref-spp wants a count from 1 to 1048576, not '%s'", v);
            } else if (strcmp(f, "--seed") == 0) {
                if (!parse_u32(v, 0, 0xffffffffu, &op.seed))
                    return bad("--seed wants a 32-bit unsigned number, not '%s'", v);
            } else if (strcmp(f, "--out") == 0) {
                if (!*v) return bad("%s needs a file name", f);
                op.out = v;
            } else if (strcmp(f, "--frame-times") == 0) {
                if (!*v) return bad("%s needs a file name", f);
                op.frames = v;
            } else {
                if (!*v || strlen(v) > 900) return bad("%s needs a directory name", f);
                op.dir = v;
            }
        } else {
            return bad("unknown argument '%s' (see --help)", f);
        }
    }
    if (op.compare + op.adaptive + op.bn_metric + (op.frames != NULL) > 1)
        return bad("%s", "--compare, --compare-adaptive, --bn-metric and --frame-times exclude each other");
    if (op.frames && (op.kind_set || op.flags))
        return bad("%s", "--frame-times renders every sampler without flags; drop --sampler and --blue-noise");
    if ((op.compare || op.adaptive) && op.size < 11)
        return bad("%s", "--compare needs --size 11 or more (the SSIM window)");
    if (op.adaptive && op.spp < 4)
        return bad("%s", "--compare-adaptive needs --spp 4 or more");
    if (op.adaptive && op.spp > (1u << 16))
        return bad("%s", "--compare-adaptive allows --spp up to 65536");
    if (op.flags) {
        ss_sampler probe;
        int r = ss_sampler_init(&probe, op.adaptive && !op.kind_set ? SS_PMJ02 : op.kind, op.spp, op.seed, op.flags);
        ss_sampler_release(&probe);
        if (op.compare) return bad("%s", "--compare renders sobol and pmj02 with blue noise already; drop --blue-noise");
        if (r != SS_OK)
            return bad("%s", "--blue-noise (or NAME+bn) needs --sampler sobol or pmj02");
    }
    if (op.bn_metric) return run_bn_metric(&op);
    build_scene(&sc, op.dof, (int)op.bounces);
    if (op.compare) return run_compare(&sc, &op);
    if (op.adaptive) return run_adaptive(&sc, &op);
    if (op.frames) return run_frame_times(&sc, &op);
    {
        int w = (int)op.size;
        float *img = (float *)malloc(sizeof(float) * 3 * (size_t)w * w);
        double t;
        if (!img) die("image", SS_ERR_NOMEM);
        t = render(&sc, op.kind, op.flags, op.seed, op.spp, w, img, ss_kind_name(op.kind), op.quiet);
        if (!write_png(op.out, img, w)) return 1;
        if (!op.quiet)
            fprintf(stderr, "%s: %dx%d, %u spp, %s, %.2fs\n", op.out, w, w, (unsigned)op.spp,
                    ss_kind_name(op.kind), t);
        free(img);
    }
    return 0;
}
