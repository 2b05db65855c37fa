/* tests/ubsan_probe.c - the renderer sampler and the generators at their edges, built by
   tests/test_ubsan.sh with -fsanitize=undefined -fno-sanitize-recover=all, so that an
   undefined operation (a shift by 32, an overflow of a signed int, a misaligned load) stops
   it even where the result is discarded and every output is right. Every kind of the header's
   list through ss_sampler at spp 1, 2, 3, 16, 17 (and 2^24, a power of two from 2^16 + 1 on),
   indices 0, 1, spp - 1, spp, 2 spp + 1, 2^31, 2^32 - 1, every slot 0 .. 40 through each get,
   both flag settings where init takes them; then ss_generate, ss_sample_u32 and ss_pad_u32 of
   every kind at small and odd counts. Prints "#result P F". */
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"

static const uint32_t spps[] = {1u, 2u, 3u, 16u, 17u, 65537u, 1u << 24};

/* every get of one sample: the 41 slots 0 .. 40, through each of the get functions in turn;
   returns the xor of the words (so that nothing is optimised away) */
static uint32_t walk(ss_sampler *s, uint32_t px, uint32_t py, uint32_t idx)
{
    uint32_t d, acc = 0, u[2];
    float f[2];
    ss_start_pixel_sample(s, px, py, idx);
    for (d = 0; d <= 40u; ++d) {
        switch (d % 3u) {
        case 0: ss_get2u(s, u); acc ^= u[0] ^ (u[1] << 1); break;
        case 1: ss_get2f(s, f); acc ^= (uint32_t)(f[0] * 16777216.0f) ^ (uint32_t)(f[1] * 4096.0f); break;
        default: acc ^= (uint32_t)(ss_get1f(s) * 16777216.0f); break;
        }
    }
    return acc;
}

int main(void)
{
    int k;
    uint32_t acc = 0;
    for (k = 0; k < (int)SS_KIND_COUNT; ++k) {
        ss_kind kind = (ss_kind)k;
        unsigned flags;
        size_t si;
        if (!ss_kind_available(kind)) continue;
        for (flags = 0; flags <= SS_SAMPLER_BLUE_NOISE; ++flags)
            for (si = 0; si < sizeof spps / sizeof spps[0]; ++si) {
                uint32_t spp = spps[si], ii, runs = 0;
                uint32_t idx[7];
                ss_sampler s;
                int r;
                /* the batch kinds make a whole pattern per pixel and slot: small spp only */
                if (!ss_kind_random_access(kind) && spp > 17u) continue;
                r = ss_sampler_init(&s, kind, spp, 0x5eedu + (uint32_t)k, flags);
                if (r != SS_OK) {
                    CHECK(r == SS_ERR_UNSUPPORTED || r == SS_ERR_ARG,
                          "%s spp %u flags %u: init gives %d", ss_kind_name(kind), spp, flags, r);
                    ss_sampler_release(&s);
                    continue;
                }
                idx[0] = 0u; idx[1] = 1u; idx[2] = spp - 1u; idx[3] = spp;
                idx[4] = 2u * spp + 1u; idx[5] = 0x80000000u; idx[6] = 0xffffffffu;
                for (ii = 0; ii < 7u; ++ii) {
                    /* the same pixel twice (the inline start), then another pixel, then
                       pixels at the ends of the coordinate range */
                    acc ^= walk(&s, 3u, 5u, idx[ii]);
                    acc ^= walk(&s, 3u, 5u, idx[ii]);
                    acc ^= walk(&s, 4u, 5u, idx[ii]);
                    acc ^= walk(&s, 0xffffffffu, 0u, idx[ii]);
                    acc ^= walk(&s, 0u, 0xffffffffu, idx[ii]);
                    ++runs;
                }
                /* a pixel's samples in order, past spp, as a renderer takes them */
                for (ii = 0; ii < 2u * spp + 2u && ii < 40u; ++ii) acc ^= walk(&s, 7u, 9u, ii);
                CHECK(ss_sampler_status(&s) == SS_OK, "%s spp %u flags %u: status %d after the gets",
                      ss_kind_name(kind), spp, flags, ss_sampler_status(&s));
                CHECK(runs == 7u, "%s spp %u: every index taken", ss_kind_name(kind), spp);
                ss_sampler_release(&s);
            }
    }
    /* the generators at small and odd counts, every padded dimension path */
    for (k = 0; k < (int)SS_KIND_COUNT; ++k) {
        static uint32_t xy[2u * 1100u];
        static const uint32_t ns[] = {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 15u, 16u, 17u, 31u, 63u, 64u, 65u, 255u, 256u, 257u, 1023u, 1024u, 1025u};
        ss_kind kind = (ss_kind)k;
        size_t ni;
        int bad = 0;
        if (!ss_kind_available(kind)) continue;
        for (ni = 0; ni < sizeof ns / sizeof ns[0]; ++ni) {
            uint32_t n = ns[ni], d, o[2];
            int r = ss_generate_u32(kind, 11u, n, xy);
            if (r <= 0 || (uint32_t)r > n) bad = 1;
            for (d = 0; d < 3u; ++d) {
                if (ss_pad_u32(kind, 11u, n, d * 7u, xy) < 0) bad = 1;
                if (ss_kind_random_access(kind)) {
                    if (ss_sample_u32(kind, 11u, n, n - 1u, d * 7u, o) != SS_OK) bad = 1;
                    acc ^= o[0];
                    if (ss_kind_progressive(kind) && ss_sample_u32(kind, 11u, n, 0xffffffffu, d, o) != SS_OK) bad = 1;
                }
            }
        }
        CHECK(!bad, "%s: ss_generate_u32, ss_pad_u32 and ss_sample_u32 at small counts", ss_kind_name(kind));
    }
    printf("(xor of the words %08x)\n", (unsigned)acc);
    return check_done("ubsan_probe");
}
