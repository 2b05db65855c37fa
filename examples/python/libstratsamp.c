/* examples/python/libstratsamp.c - build/libstratsamp.so, the library under
   examples/python/stratsamp.py (ctypes): all of stratsamp.h with external linkage (`make`
   compiles this file with -fPIC -shared), and one helper for the Python module's sequences.

   int ssp_range_d(kind, seed, first, n, double *xy)
       points first .. first + n - 1 of a progressive kind's sequence (ss_kind_progressive),
       as ss_generate_d gives them (point i is the same whether the sequence was generated from
       0 or from first): so Sampler.random(n) continues where the last call stopped. A kind
       with random access computes them alone (ss_sample_u32, dimension 0) once first is past
       64 n (a point alone costs 20 to 160 times one of a batch); otherwise first + n points
       are generated and the first `first` dropped. Returns n, or a negative ss_result
       (SS_ERR_ARG for a set kind, SS_ERR_TOO_LARGE past index 2^32 - 1, or past 2^31 - 1 for
       a kind without random access). */
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"

#include <stdlib.h>
#include <string.h>

int ssp_range_d(ss_kind kind, uint32_t seed, uint32_t first, uint32_t n, double *xy);

int ssp_range_d(ss_kind kind, uint32_t seed, uint32_t first, uint32_t n, double *xy)
{
    uint64_t end = (uint64_t)first + n;
    double *all;
    int r;
    if (!ss_kind_available(kind)) return ss_generate_d(kind, seed, n, xy); /* its error */
    if (!ss_kind_progressive(kind)) return SS_ERR_ARG;
    if (!xy) return SS_ERR_NULL;
    if (n == 0) return SS_ERR_COUNT;
    if (first == 0) return ss_generate_d(kind, seed, n, xy);
    if (end > 0x100000000u) return SS_ERR_TOO_LARGE;
    if (ss_kind_random_access(kind) && (end > 0x7fffffffu || first / 64u >= n)) {
        uint32_t i, out[2], cap = end > 0x7fffffffu ? 0x7fffffffu : (uint32_t)end;
        for (i = 0; i < n; ++i) {
            r = ss_sample_u32(kind, seed, cap, first + i, 0, out);
            if (r < 0) return r;
            xy[2u * (size_t)i] = ss_to_double(out[0]);
            xy[2u * (size_t)i + 1u] = ss_to_double(out[1]);
        }
        return (int)n;
    }
    if (end > 0x7fffffffu) return SS_ERR_TOO_LARGE;
    all = (double *)malloc(16u * (size_t)end);
    if (!all) return SS_ERR_NOMEM;
    r = ss_generate_d(kind, seed, (uint32_t)end, all);
    if (r >= 0) {
        memcpy(xy, all + 2u * (size_t)first, 16u * (size_t)n);
        r = (int)n;
    }
    free(all);
    return r;
}
