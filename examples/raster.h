/* raster.h - the tiny raster that bench and ssgen draw their pictures with: an RGB image,
   lines and boxes, a 5x7 font (upper case, digits, a little punctuation) and log or linear
   plot axes with series. Static functions, no allocation but the image's, no PNG writer (the
   program writes im.px with stb_image_write). Include it once, after <math.h>, <stdio.h>,
   <stdlib.h> and <string.h>. */
#ifndef SS_RASTER_H
#define SS_RASTER_H

typedef struct image {
    int w, h;
    unsigned char *px; /* RGB */
} image;

static int img_new(image *im, int w, int h)
{
    im->w = w;
    im->h = h;
    im->px = (unsigned char *)malloc((size_t)w * h * 3);
    if (!im->px) return 0;
    memset(im->px, 255, (size_t)w * h * 3);
    return 1;
}

static void img_set(image *im, int x, int y, unsigned rgb)
{
    unsigned char *p;
    if (x < 0 || y < 0 || x >= im->w || y >= im->h) return;
    p = im->px + 3 * ((size_t)y * im->w + x);
    p[0] = (unsigned char)(rgb >> 16);
    p[1] = (unsigned char)(rgb >> 8);
    p[2] = (unsigned char)rgb;
}

static void img_rect(image *im, int x0, int y0, int x1, int y1, unsigned rgb)
{
    int x, y;
    for (y = y0; y <= y1; ++y)
        for (x = x0; x <= x1; ++x) img_set(im, x, y, rgb);
}

static void img_line(image *im, double x0, double y0, double x1, double y1, unsigned rgb, int thick)
{
    double dx = x1 - x0, dy = y1 - y0, len = fabs(dx) > fabs(dy) ? fabs(dx) : fabs(dy);
    int i, steps = (int)ceil(len) + 1, a, b;
    for (i = 0; i <= steps; ++i) {
        double t = (double)i / steps;
        int x = (int)floor(x0 + t * dx + 0.5), y = (int)floor(y0 + t * dy + 0.5);
        for (a = 0; a < thick; ++a)
            for (b = 0; b < thick; ++b) img_set(im, x + a - thick / 2, y + b - thick / 2, rgb);
    }
}

/* 5x7 font: each glyph is 7 rows of 5 bits (bit 4 = leftmost). Lower case prints as upper. */
static const char font_chars[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ .,-+^/()=:_%*<>'|";
static const unsigned char font_rows[][7] = {
    {14, 17, 19, 21, 25, 17, 14}, /* 0 */
    {4, 12, 4, 4, 4, 4, 14},      /* 1 */
    {14, 17, 1, 2, 4, 8, 31},     /* 2 */
    {31, 2, 4, 2, 1, 17, 14},     /* 3 */
    {2, 6, 10, 18, 31, 2, 2},     /* 4 */
    {31, 16, 30, 1, 1, 17, 14},   /* 5 */
    {6, 8, 16, 30, 17, 17, 14},   /* 6 */
    {31, 1, 2, 4, 8, 8, 8},       /* 7 */
    {14, 17, 17, 14, 17, 17, 14}, /* 8 */
    {14, 17, 17, 15, 1, 2, 12},   /* 9 */
    {14, 17, 17, 31, 17, 17, 17}, /* A */
    {30, 17, 17, 30, 17, 17, 30}, /* B */
    {14, 17, 16, 16, 16, 17, 14}, /* C */
    {28, 18, 17, 17, 17, 18, 28}, /* D */
    {31, 16, 16, 30, 16, 16, 31}, /* E */
    {31, 16, 16, 30, 16, 16, 16}, /* F */
    {14, 17, 16, 23, 17, 17, 15}, /* G */
    {17, 17, 17, 31, 17, 17, 17}, /* H */
    {14, 4, 4, 4, 4, 4, 14},      /* I */
    {7, 2, 2, 2, 2, 18, 12},      /* J */
    {17, 18, 20, 24, 20, 18, 17}, /* K */
    {16, 16, 16, 16, 16, 16, 31}, /* L */
    {17, 27, 21, 21, 17, 17, 17}, /* M */
    {17, 17, 25, 21, 19, 17, 17}, /* N */
    {14, 17, 17, 17, 17, 17, 14}, /* O */
    {30, 17, 17, 30, 16, 16, 16}, /* P */
    {14, 17, 17, 17, 21, 18, 13}, /* Q */
    {30, 17, 17, 30, 20, 18, 17}, /* R */
    {15, 16, 16, 14, 1, 1, 30},   /* S */
    {31, 4, 4, 4, 4, 4, 4},       /* T */
    {17, 17, 17, 17, 17, 17, 14}, /* U */
    {17, 17, 17, 17, 17, 10, 4},  /* V */
    {17, 17, 17, 21, 21, 21, 10}, /* W */
    {17, 17, 10, 4, 10, 17, 17},  /* X */
    {17, 17, 10, 4, 4, 4, 4},     /* Y */
    {31, 1, 2, 4, 8, 16, 31},     /* Z */
    {0, 0, 0, 0, 0, 0, 0},        /* space */
    {0, 0, 0, 0, 0, 12, 12},      /* . */
    {0, 0, 0, 0, 12, 4, 8},       /* , */
    {0, 0, 0, 31, 0, 0, 0},       /* - */
    {0, 4, 4, 31, 4, 4, 0},       /* + */
    {4, 10, 17, 0, 0, 0, 0},      /* ^ */
    {1, 1, 2, 4, 8, 16, 16},      /* / */
    {2, 4, 8, 8, 8, 4, 2},        /* ( */
    {8, 4, 2, 2, 2, 4, 8},        /* ) */
    {0, 0, 31, 0, 31, 0, 0},      /* = */
    {0, 12, 12, 0, 12, 12, 0},    /* : */
    {0, 0, 0, 0, 0, 0, 31},       /* _ */
    {24, 25, 2, 4, 8, 19, 3},     /* % */
    {0, 4, 21, 14, 21, 4, 0},     /* * */
    {2, 4, 8, 16, 8, 4, 2},       /* < */
    {8, 4, 2, 1, 2, 4, 8},        /* > */
    {4, 4, 8, 0, 0, 0, 0},        /* ' */
    {4, 4, 4, 4, 4, 4, 4},        /* | */
};

static int text_width(const char *s, int scale) { return (int)strlen(s) * 6 * scale; }

static void draw_text(image *im, int x, int y, const char *s, unsigned rgb, int scale)
{
    for (; *s; ++s, x += 6 * scale) {
        char c = *s;
        const char *f;
        int r, b, a, d;
        if (c >= 'a' && c <= 'z') c = (char)(c - 'a' + 'A');
        f = strchr(font_chars, c);
        if (!f || !c) continue;
        for (r = 0; r < 7; ++r)
            for (b = 0; b < 5; ++b)
                if (font_rows[f - font_chars][r] & (16 >> b))
                    for (a = 0; a < scale; ++a)
                        for (d = 0; d < scale; ++d) img_set(im, x + b * scale + a, y + r * scale + d, rgb);
    }
}

/* Vertical text, bottom to top (for y-axis labels). */
static void draw_text_up(image *im, int x, int y, const char *s, unsigned rgb)
{
    for (; *s; ++s, y -= 6) {
        char c = *s;
        const char *f;
        int r, b;
        if (c >= 'a' && c <= 'z') c = (char)(c - 'a' + 'A');
        f = strchr(font_chars, c);
        if (!f || !c) continue;
        for (r = 0; r < 7; ++r)
            for (b = 0; b < 5; ++b)
                if (font_rows[f - font_chars][r] & (16 >> b)) img_set(im, x + r, y - b, rgb);
    }
}

typedef struct series {
    const char *name;
    unsigned color;
    int n;
    const double *x, *y;
} series;

typedef struct axes {
    int x, y, w, h; /* plot area in pixels */
    double x0, x1, y0, y1;
    int logx, logy;
} axes;

static double ax_px(const axes *a, double v)
{
    double t = a->logx ? (log10(v) - a->x0) / (a->x1 - a->x0) : (v - a->x0) / (a->x1 - a->x0);
    return a->x + t * a->w;
}

static double ax_py(const axes *a, double v)
{
    double t = a->logy ? (log10(v) - a->y0) / (a->y1 - a->y0) : (v - a->y0) / (a->y1 - a->y0);
    return a->y + a->h - t * a->h;
}

static void tick_label(char *buf, size_t sz, double v, int islog)
{
    if (islog) {
        int k = (int)floor(v + 0.5);
        if (k >= 0 && k <= 4) snprintf(buf, sz, "%d", (int)floor(pow(10.0, k) + 0.5));
        else snprintf(buf, sz, "1E%d", k);
    } else {
        snprintf(buf, sz, "%g", fabs(v) < 1e-12 ? 0.0 : v);
    }
}

/* Frame, ticks, grid and labels; ranges in log10 units for log axes. */
static void draw_axes(image *im, const axes *a, const char *title, const char *xl, const char *yl)
{
    char buf[32];
    double v, step;
    int i;
    img_line(im, a->x, a->y + a->h, a->x + a->w, a->y + a->h, 0x000000, 1);
    img_line(im, a->x, a->y, a->x, a->y + a->h, 0x000000, 1);
    img_line(im, a->x + a->w, a->y, a->x + a->w, a->y + a->h, 0x000000, 1);
    img_line(im, a->x, a->y, a->x + a->w, a->y, 0x000000, 1);
    for (i = 0; i < 2; ++i) {
        int islog = i ? a->logy : a->logx;
        double lo = i ? a->y0 : a->x0, hi = i ? a->y1 : a->x1;
        if (islog) step = (hi - lo) > 8 ? 2.0 : 1.0;
        else {
            double raw = (hi - lo) / 5.0, m = pow(10.0, floor(log10(raw)));
            step = raw / m < 2 ? m : raw / m < 5 ? 2 * m : 5 * m;
        }
        for (v = ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
            double t = (v - lo) / (hi - lo);
            tick_label(buf, sizeof buf, v, islog);
            if (i == 0) {
                int px = (int)floor(a->x + t * a->w + 0.5);
                img_line(im, px, a->y + 1, px, a->y + a->h - 1, 0xe0e0e0, 1);
                img_line(im, px, a->y + a->h, px, a->y + a->h + 4, 0x000000, 1);
                draw_text(im, px - text_width(buf, 1) / 2, a->y + a->h + 7, buf, 0x000000, 1);
            } else {
                int py = (int)floor(a->y + a->h - t * a->h + 0.5);
                img_line(im, a->x + 1, py, a->x + a->w - 1, py, 0xe0e0e0, 1);
                img_line(im, a->x - 4, py, a->x, py, 0x000000, 1);
                draw_text(im, a->x - 6 - text_width(buf, 1), py - 3, buf, 0x000000, 1);
            }
        }
    }
    draw_text(im, a->x + a->w / 2 - text_width(title, 2) / 2, a->y - 20, title, 0x000000, 2);
    draw_text(im, a->x + a->w / 2 - text_width(xl, 1) / 2, a->y + a->h + 20, xl, 0x000000, 1);
    draw_text_up(im, a->x - 44, a->y + a->h / 2 + text_width(yl, 1) / 2, yl, 0x000000);
}

static void draw_series(image *im, const axes *a, const series *s)
{
    int i;
    for (i = 0; i + 1 < s->n; ++i) {
        if (!(s->y[i] > 0 && s->y[i + 1] > 0) && a->logy) continue;
        img_line(im, ax_px(a, s->x[i]), ax_py(a, s->y[i]), ax_px(a, s->x[i + 1]), ax_py(a, s->y[i + 1]),
                 s->color, 2);
    }
}

/* Decade-padded log ranges covering all series. */
static void fit_log_axes(axes *a, const series *s, int ns)
{
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    int i, j;
    for (i = 0; i < ns; ++i)
        for (j = 0; j < s[i].n; ++j) {
            if (s[i].x[j] > 0) {
                if (s[i].x[j] < xmin) xmin = s[i].x[j];
                if (s[i].x[j] > xmax) xmax = s[i].x[j];
            }
            if (s[i].y[j] > 0) {
                if (s[i].y[j] < ymin) ymin = s[i].y[j];
                if (s[i].y[j] > ymax) ymax = s[i].y[j];
            }
        }
    if (xmin > xmax) xmin = 1, xmax = 10;
    if (ymin > ymax) ymin = 1, ymax = 10;
    a->logx = a->logy = 1;
    a->x0 = floor(log10(xmin));
    a->x1 = ceil(log10(xmax));
    a->y0 = floor(log10(ymin));
    a->y1 = ceil(log10(ymax));
    if (a->x1 <= a->x0) a->x1 = a->x0 + 1;
    if (a->y1 <= a->y0) a->y1 = a->y0 + 1;
}

#endif /* SS_RASTER_H */
