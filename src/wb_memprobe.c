/* wb_memprobe.c -- dependent-load latency against working set (wb_memprobe.h). */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* madvise */
#include "wb_memprobe.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

void wb_random_cycle(size_t *next, size_t n, gsl_rng *rng)
{
    for (size_t i = 0; i < n; i++) next[i] = i;
    for (size_t i = n; i-- > 1;) {                 /* swap with a j < i, never i itself */
        size_t j = (size_t)gsl_rng_uniform_int(rng, (unsigned long)i);
        size_t t = next[i]; next[i] = next[j]; next[j] = t;
    }
}

typedef struct { size_t next; char pad[64 - sizeof(size_t)]; } line;

static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double wb_load_ns(size_t bytes, int chains, double loads, unsigned long seed)
{
    if (chains < 1 || chains > 16 || bytes / 64 < (size_t)chains || !(loads >= 1.0 && loads <= 1e12)) return NAN;
    size_t n = bytes / 64, huge = 2UL << 20, size = (n * sizeof(line) + huge - 1) / huge * huge;
    line *a = aligned_alloc(huge, size);
    size_t *cyc = malloc(n * sizeof *cyc);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!a || !cyc || !rng) { free(a); free(cyc); if (rng) gsl_rng_free(rng); return NAN; }
#ifdef MADV_HUGEPAGE
    madvise(a, size, MADV_HUGEPAGE);               /* a request; refused is fine */
#endif
    memset(a, 0, n * sizeof *a);
    gsl_rng_set(rng, seed);
    wb_random_cycle(cyc, n, rng);
    for (size_t i = 0; i < n; i++) a[i].next = cyc[i];
    size_t at[16];
    at[0] = 0;
    for (int c = 1; c < chains; c++)               /* starts spread along the one cycle */
        for (size_t k = 0, x = at[c - 1]; ; x = a[x].next)
            if (++k > n / (size_t)chains) { at[c] = x; break; }
    size_t steps = (size_t)ceil(loads / chains), warm = n / (size_t)chains;
    double t0 = 0.0;
    for (int pass = 0; pass < 2; pass++) {         /* pass 0 brings the array in, unmeasured */
        if (pass == 1) t0 = cpu_seconds();
        for (size_t k = pass ? steps : warm; k-- > 0;)
            for (int c = 0; c < chains; c++) at[c] = a[at[c]].next;
    }
    double ns = 1e9 * (cpu_seconds() - t0) / ((double)steps * chains);
    volatile size_t sink = 0;                      /* the walk's result is used, so it is not optimised away */
    for (int c = 0; c < chains; c++) sink = sink + at[c];
    free(a); free(cyc); gsl_rng_free(rng);
    return ns;
}
