/* tests/firmware.c - one program for the host, Cortex-M (bare metal under qemu-system-arm,
   output through semihosting) and AVR (bare metal under simavr, output through UART0), run by
   tests/embedded.sh (make cross-test).

   For every kind the build has (0 <= k < SS_KIND_COUNT, ss_kind_available), every count of
   FW_NS and every seed of FW_SEEDS it prints the u32 output of ss_generate_u32 in hex (8 words
   a line) and a hash of the float output of ss_generate, and a hash of what the renderer
   sampler (ss_sampler, plain and blue-noise) gives for a few pixels; those lines must be the
   same on every target, byte for byte (the script compares them with the host's). Lines
   that start with '#' are measurements and differ by target:
     # mem KIND N heap=H stack=S   peak bytes of STRATSAMP_MALLOC held at once (H, requested
                                   sizes) and the deepest stack write below the caller's frame
                                   during the call (S, from a painted stack; '?' where the
                                   AVR's heap and stack shared bytes at different moments)
     # mem KIND SPP sampler heap=H stack=S   the same for the renderer sampler lines
     # time KIND N ticks=T         SysTick ticks of the call (Cortex-M only; with qemu -icount
                                   the script turns them into instructions)
     # static data=D bss=B        (AVR) the RAM the program itself takes
     # calib ticks=T insns=I      (Cortex-M) SysTick ticks of a loop of I instructions
     # family KIND FAMILY         (host) the kind's family, from SS_KIND_LIST
     # end OK|FAIL                 the last line
   FW_NS (default "64") and FW_SEEDS (default 1 and 0xffffffff) are brace lists, e.g.
   -DFW_NS='{64,1000}'; FW_MEM_NS the counts whose heap and stack are measured (default FW_NS);
   FW_TIME_N a count timed after the bit runs (Cortex-M, 0 = none); FW_SPP the renderer
   sampler's samples per pixel (default 16); FW_HEAP_CAP the largest block STRATSAMP_MALLOC
   hands out (a kind that needs more says SS_ERR_NOMEM, not a failure). */
#include <stdint.h>
#include <stddef.h>

#if defined(__AVR__)
#define FW_AVR 1
#include <avr/io.h>
#include <avr/interrupt.h>
#include <avr/sleep.h>
#include <stdlib.h>
#elif defined(__arm__) && defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'
#define FW_CM 1
#include <stdlib.h>
#else
#define FW_HOST 1
#include <stdio.h>
#include <stdlib.h>
#endif

#ifndef FW_NS
#define FW_NS {64}
#endif
#ifndef FW_SEEDS
#define FW_SEEDS {1u, 0xffffffffu}
#endif
#ifndef FW_MEM_NS
#define FW_MEM_NS FW_NS
#endif
#ifndef FW_TIME_N
#define FW_TIME_N 0
#endif
#ifndef FW_SPP
#define FW_SPP 16u
#endif

/* ---- the allocator the library gets: the platform's malloc, counting the bytes held ----- */
static size_t fw_held, fw_peak;
static uintptr_t fw_heap_top; /* the highest heap byte handed out (AVR stack measurement) */
typedef union fw_hdr {
    size_t size;
    uint64_t align_u64;
    double align_d;
    void *align_p;
} fw_hdr;

/* FW_HEAP_CAP: the largest block handed out (the AVR's counts and their host twin: a kind
   that needs more than the AVR's 8 KB then fails with SS_ERR_NOMEM on both, the same line) */
static void *fw_malloc(size_t size)
{
    fw_hdr *h;
    if (size > (size_t)-1 - sizeof(fw_hdr)) return NULL;
#ifdef FW_HEAP_CAP
    if (size > (size_t)FW_HEAP_CAP) return NULL;
#endif
    h = (fw_hdr *)malloc(sizeof(fw_hdr) + size);
    if (!h) return NULL;
    h->size = size;
    fw_held += size;
    if (fw_held > fw_peak) fw_peak = fw_held;
    if ((uintptr_t)(h + 1) + size > fw_heap_top) fw_heap_top = (uintptr_t)(h + 1) + size;
    return h + 1;
}

static void fw_free(void *p)
{
    fw_hdr *h = (fw_hdr *)p - 1;
    fw_held -= h->size;
    free(h);
}

#define STRATSAMP_MALLOC(sz) fw_malloc(sz)
#define STRATSAMP_FREE(p) fw_free(p)
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"

/* ---- output, exit, stack painting and time, per platform ------------------------------- */
#define FW_PAINT 0xa5u

#if FW_HOST
static void fw_puts(const char *s) { fputs(s, stdout); }
static void fw_exit(int ok) { fflush(stdout); exit(ok ? 0 : 1); }
static void fw_paint(void) {}
static size_t fw_stack_used(void) { return 0; }
static uint32_t fw_ticks(void) { return 0; }
static void fw_platform_init(void) {}
#endif

#if FW_CM
/* the linker script's symbols: the stack region and the heap between the bss and the stack */
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack, __stack_bottom, __heap_start;
int main(void);
void fw_reset(void);
void fw_fault(void);
void fw_systick(void);
static volatile uint32_t fw_wraps;

__attribute__((section(".vectors"), used)) void (*const fw_vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&_estack, fw_reset, fw_fault, fw_fault, fw_fault, fw_fault,
    fw_fault, 0, 0, 0, 0, fw_fault, fw_fault, 0, fw_fault, fw_systick};

static int fw_semi(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static void fw_puts(const char *s) { fw_semi(0x04, s); } /* SYS_WRITE0 */

static void fw_exit(int ok)
{
    /* SYS_EXIT: ADP_Stopped_ApplicationExit (exit status 0) or RunTimeErrorUnknown (1) */
    fw_semi(0x18, (const void *)(uintptr_t)(ok ? 0x20026u : 0x20023u));
    for (;;) {}
}

void fw_fault(void)
{
    fw_puts("# fault\n# end FAIL\n");
    fw_exit(0);
}

void fw_systick(void) { ++fw_wraps; }

#define FW_SYST ((volatile uint32_t *)0xe000e010u) /* CSR, RVR, CVR */
static void fw_platform_init(void)
{
    FW_SYST[1] = 0xffffffu;
    FW_SYST[2] = 0;
    FW_SYST[0] = 7u; /* processor clock, interrupt on wrap, enabled */
}

static uint32_t fw_ticks(void)
{
    uint32_t w, v;
    do {
        w = fw_wraps;
        v = FW_SYST[2];
    } while (w != fw_wraps);
    return (w << 24) + (0xffffffu - v);
}

/* SysTick ticks of a loop of FW_CALIB_INSNS instructions: with qemu's -icount the ratio turns
   ticks into instructions (the clock is the board's, not the instruction count) */
#define FW_CALIB_INSNS (3u * 65536u + 3u)
static uint32_t fw_calib(void)
{
    uint32_t t0 = fw_ticks();
    __asm__ volatile(".syntax unified\n\t"
                     "movs r3, #0\n\t"
                     "movs r2, #1\n\t"
                     "lsls r2, r2, #16\n"
                     "1:\n\t"
                     "adds r3, r3, #1\n\t"
                     "cmp r3, r2\n\t"
                     "bne 1b\n"
                     :
                     :
                     : "r2", "r3", "cc");
    return fw_ticks() - t0;
}

/* newlib's malloc takes its memory here: the heap ends where the stack region begins */
void *_sbrk(ptrdiff_t incr);
void *_sbrk(ptrdiff_t incr)
{
    static unsigned char *brk = 0;
    unsigned char *old;
    if (!brk) brk = (unsigned char *)&__heap_start;
    if (incr > (unsigned char *)&__stack_bottom - brk) return (void *)-1;
    old = brk;
    brk += incr;
    return old;
}

static unsigned char *fw_sp(void)
{
    unsigned char *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

static unsigned char *fw_mark;
static void fw_paint(void)
{
    unsigned char *p = (unsigned char *)&__stack_bottom;
    fw_mark = fw_sp() - 64;
    while (p < fw_mark) *p++ = FW_PAINT;
}

static size_t fw_stack_used(void)
{
    unsigned char *p = (unsigned char *)&__stack_bottom;
    while (p < fw_mark && *p == FW_PAINT) ++p;
    return (size_t)(fw_mark + 64 - p);
}

void fw_reset(void)
{
    uint32_t *s = &_sidata, *d = &_sdata;
    while (d < &_edata) *d++ = *s++;
    for (d = &_sbss; d < &_ebss; ++d) *d = 0;
#if defined(__ARM_FP)
    *(volatile uint32_t *)0xe000ed88u |= 0xfu << 20; /* CPACR: the FPU on */
    __asm__ volatile("dsb\n\tisb");
#endif
    fw_exit(main() == 0);
}
#endif

#if FW_AVR
extern char __data_start, __data_end, __bss_start, __bss_end, __heap_start;
extern char *__brkval;
static void fw_putc(char c)
{
    while (!(UCSR0A & (1 << UDRE0))) {}
    UDR0 = (uint8_t)c;
}
static void fw_puts(const char *s)
{
    while (*s) fw_putc(*s++);
}
static void fw_exit(int ok)
{
    (void)ok; /* the script reads the "# end" line */
    cli();
    sleep_cpu();
    for (;;) {}
}
static void fw_platform_init(void) { UCSR0B = (1 << TXEN0); }
static uint32_t fw_ticks(void) { return 0; }

static unsigned char *fw_lo, *fw_mark;
static void fw_paint(void)
{
    unsigned char here;
    unsigned char *p = (unsigned char *)(__brkval ? __brkval : &__heap_start);
    fw_lo = p;
    fw_mark = &here - 64;
    fw_heap_top = 0;
    while (p < fw_mark) *p++ = FW_PAINT;
}
/* the deepest stack write: the first changed byte above every heap byte handed out; when the
   byte at that top was changed too, the stack went below the heap's highest byte at some
   other moment (or met the heap): unknown, (size_t)-1 */
static size_t fw_stack_used(void)
{
    unsigned char *p = fw_lo;
    if ((uintptr_t)p < fw_heap_top) p = (unsigned char *)fw_heap_top;
    if (p < fw_mark && *p != FW_PAINT) return (size_t)-1;
    while (p < fw_mark && *p == FW_PAINT) ++p;
    return (size_t)(fw_mark + 64 - p);
}
#endif

/* ---- printing ------------------------------------------------------------------------- */
static char *fw_hex(char *o, uint32_t v)
{
    int i;
    for (i = 7; i >= 0; --i) *o++ = "0123456789abcdef"[(v >> (4 * i)) & 15u];
    return o;
}

static char *fw_dec(char *o, uint32_t v)
{
    char t[10];
    int k = 0;
    do {
        t[k++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v);
    while (k) *o++ = t[--k];
    return o;
}

static char *fw_str(char *o, const char *s)
{
    while (*s) *o++ = *s++;
    return o;
}

static const uint32_t fw_ns[] = FW_NS;
static const uint32_t fw_seeds[] = FW_SEEDS;
static const uint32_t fw_mem_ns[] = FW_MEM_NS;
#define FW_COUNT(a) (sizeof(a) / sizeof((a)[0]))

static uint32_t fw_max_n(void)
{
    uint32_t m = FW_TIME_N, i;
    for (i = 0; i < FW_COUNT(fw_ns); ++i) m = fw_ns[i] > m ? fw_ns[i] : m;
    for (i = 0; i < FW_COUNT(fw_mem_ns); ++i) m = fw_mem_ns[i] > m ? fw_mem_ns[i] : m;
    return m;
}

#ifndef FW_BUF_N
#define FW_BUF_N 1024
#endif
/* the output buffer, from malloc for each kind's runs and freed before its sampler runs (so
   that an 8 KB part has its room for those) */
typedef union fw_out {
    uint32_t u[2 * FW_BUF_N];
    float f[2 * FW_BUF_N];
} fw_out;
static fw_out *fw_o;
#define fw_buf (fw_o->u)
static char fw_line[96];

/* An error is a failure, but under FW_HEAP_CAP a kind may lack the memory (SS_ERR_NOMEM: its
   line says so on the target and on its host twin alike). */
#ifdef FW_HEAP_CAP
#define FW_FAILED(r) ((r) < 0 && (r) != SS_ERR_NOMEM)
#else
#define FW_FAILED(r) ((r) < 0)
#endif

static int fw_bits(ss_kind k, uint32_t n, uint32_t seed)
{
    int r = ss_generate_u32(k, seed, n, fw_buf), i, ok = 1;
    char *o = fw_line;
    uint32_t h = 0x9e3779b9u;
    o = fw_str(o, ss_kind_name(k));
    *o++ = ' ';
    o = fw_dec(o, n);
    *o++ = ' ';
    o = fw_hex(o, seed);
    o = fw_str(o, r < 0 ? " error -" : " count ");
    o = fw_dec(o, (uint32_t)(r < 0 ? -r : r));
    *o++ = '\n';
    *o = 0;
    fw_puts(fw_line);
    if (r < 0) return !FW_FAILED(r);
    for (i = 0; i < 2 * r; ++i) {
        o = fw_line + (i % 8) * 9;
        o = fw_hex(o, fw_buf[i]);
        *o++ = (i % 8 == 7 || i == 2 * r - 1) ? '\n' : ' ';
        if (*(o - 1) == '\n') {
            *o = 0;
            fw_puts(fw_line);
        }
    }
    /* the float output of the same call: a hash of its bit patterns */
    if (ss_generate(k, seed, n, fw_o->f) != r) ok = 0;
    for (i = 0; i < 2 * r; ++i) {
        union {
            float f;
            uint32_t u;
        } v;
        v.f = fw_o->f[i];
        h = ss_hash(h ^ v.u);
    }
    o = fw_str(fw_line, "float ");
    o = fw_hex(o, h);
    *o++ = '\n';
    *o = 0;
    fw_puts(fw_line);
    return ok;
}

#ifdef SS_SAMPLER_BLUE_NOISE
/* The renderer sampler of kind k (flags 0, or blue noise where the kind takes it): a hash of
   three slots (ss_get2u, ss_get2f, ss_get1f) of samples 0 .. spp + 1 of a few pixels; one
   line "sampler KIND plain|blue-noise init R status S hash H" (none for a kind without the
   blue-noise mode). */
static int fw_sampler(ss_kind k, unsigned flags)
{
    static const uint32_t px[3] = {0u, 3u, 1000u}, py[3] = {0u, 5u, 77u};
    ss_sampler smp;
    uint32_t h = 0x85ebca6bu, spp = FW_SPP, p, i, u[2];
    int r = ss_sampler_init(&smp, k, spp, 7u, flags), st;
    char *o;
    if (r == SS_OK) {
        for (p = 0; p < 3u; ++p)
            for (i = 0; i < spp + 2u; ++i) {
                union {
                    float f[2];
                    uint32_t u[2];
                } v;
                ss_start_pixel_sample(&smp, px[p], py[p], i);
                ss_get2u(&smp, u);
                h = ss_hash(ss_hash(h ^ u[0]) ^ u[1]);
                ss_get2f(&smp, v.f);
                h = ss_hash(ss_hash(h ^ v.u[0]) ^ v.u[1]);
                v.f[0] = ss_get1f(&smp);
                h = ss_hash(h ^ v.u[0]);
            }
    }
    st = ss_sampler_status(&smp);
    ss_sampler_release(&smp);
    if (flags && r == SS_ERR_UNSUPPORTED) return 1; /* the kind has no blue-noise mode */
    o = fw_str(fw_line, "sampler ");
    o = fw_str(o, ss_kind_name(k));
    o = fw_str(o, flags ? " blue-noise init " : " plain init ");
    o = fw_str(o, r < 0 ? "-" : "");
    o = fw_dec(o, (uint32_t)(r < 0 ? -r : r));
    o = fw_str(o, st < 0 ? " status -" : " status ");
    o = fw_dec(o, (uint32_t)(st < 0 ? -st : st));
    o = fw_str(o, " hash ");
    o = fw_hex(o, h);
    *o++ = '\n';
    *o = 0;
    fw_puts(fw_line);
    return r == SS_OK && st == SS_OK;
}
#endif

static void fw_report(const char *what, ss_kind k, uint32_t n, const char *a, uint32_t va,
                      const char *b, uint32_t vb)
{
    char *o = fw_str(fw_line, "# ");
    o = fw_str(o, what);
    *o++ = ' ';
    o = fw_str(o, ss_kind_name(k));
    *o++ = ' ';
    o = fw_dec(o, n);
    *o++ = ' ';
    o = fw_str(o, a);
    o = fw_dec(o, va);
    if (b) {
        *o++ = ' ';
        o = fw_str(o, b);
        if (vb == 0xffffffffu) *o++ = '?';
        else o = fw_dec(o, vb);
    }
    *o++ = '\n';
    *o = 0;
    fw_puts(fw_line);
}

int main(void)
{
    int k, ok = 1;
    uint32_t i, j;
    fw_platform_init();
#if FW_HOST && defined(SS_KIND_LIST)
    {
#define FW_FAMILY(kind, id, name, family, fn, access, order, out, limit) printf("# family %s %s\n", name, #family);
        SS_KIND_LIST(FW_FAMILY)
#undef FW_FAMILY
    }
#endif
#if FW_CM
    {
        char *o = fw_str(fw_line, "# calib ticks=");
        o = fw_dec(o, fw_calib());
        o = fw_str(o, " insns=");
        o = fw_dec(o, FW_CALIB_INSNS);
        *o++ = '\n';
        *o = 0;
        fw_puts(fw_line);
    }
#endif
#if FW_AVR
    {
        char *o = fw_str(fw_line, "# static data=");
        o = fw_dec(o, (uint32_t)(&__data_end - &__data_start));
        o = fw_str(o, " bss=");
        o = fw_dec(o, (uint32_t)(&__bss_end - &__bss_start));
        *o++ = '\n';
        *o = 0;
        fw_puts(fw_line);
    }
#endif
    if (fw_max_n() > FW_BUF_N) {
        fw_puts("# FW_BUF_N is too small\n# end FAIL\n");
        fw_exit(0);
        return 1;
    }
    for (k = 0; k < (int)SS_KIND_COUNT; ++k) {
        if (!ss_kind_available((ss_kind)k)) continue;
        fw_o = (fw_out *)malloc(sizeof *fw_o);
        if (!fw_o) {
            fw_puts("# no memory for the output buffer\n");
            ok = 0;
            break;
        }
        for (i = 0; i < FW_COUNT(fw_ns); ++i)
            for (j = 0; j < FW_COUNT(fw_seeds); ++j)
                if (!fw_bits((ss_kind)k, fw_ns[i], fw_seeds[j])) ok = 0;
        for (i = 0; i < FW_COUNT(fw_mem_ns); ++i) {
            size_t st;
            int r;
            fw_peak = fw_held = 0;
            fw_paint();
            r = ss_generate_u32((ss_kind)k, 1u, fw_mem_ns[i], fw_buf);
            st = fw_stack_used();
            if (FW_FAILED(r) || fw_held != 0) ok = 0;
            fw_report("mem", (ss_kind)k, fw_mem_ns[i], "heap=", (uint32_t)fw_peak, "stack=",
                      st == (size_t)-1 ? 0xffffffffu : (uint32_t)st);
        }
        if (FW_TIME_N) {
            uint32_t t0 = fw_ticks(), t1;
            ss_generate_u32((ss_kind)k, 1u, FW_TIME_N, fw_buf);
            t1 = fw_ticks();
            fw_report("time", (ss_kind)k, FW_TIME_N, "ticks=", t1 - t0, NULL, 0);
        }
        free(fw_o);
        fw_o = NULL;
#ifdef SS_SAMPLER_BLUE_NOISE
        {
            size_t st;
            fw_peak = fw_held = 0;
            fw_paint();
            if (!fw_sampler((ss_kind)k, 0u)) ok = 0;
            st = fw_stack_used();
            if (fw_held != 0) ok = 0;
            fw_report("mem", (ss_kind)k, FW_SPP, "sampler heap=", (uint32_t)fw_peak, "stack=",
                      st == (size_t)-1 ? 0xffffffffu : (uint32_t)st);
            if (!fw_sampler((ss_kind)k, SS_SAMPLER_BLUE_NOISE)) ok = 0;
        }
#endif
    }
    fw_puts(ok ? "# end OK\n" : "# end FAIL\n");
    fw_exit(ok);
    return ok ? 0 : 1;
}
