/* wb_memprobe.h -- how long this machine's memory makes a program wait: the
 * time of a load whose address depends on the load before it, against the
 * size of the memory such loads wander through.  Chapter 6 sets it beside
 * the cost of a collision against N (Section @sec:ed-cost).  Support code: explains
 * no physics. */
#ifndef WB_MEMPROBE_H
#define WB_MEMPROBE_H

#include <gsl/gsl_rng.h>
#include <stddef.h>

/* next[0..n-1] a random permutation that is one cycle through all n
 * (Sattolo's algorithm: uniform over the (n-1)! such cycles). */
void wb_random_cycle(size_t *next, size_t n, gsl_rng *rng);

/* CPU nanoseconds per load of `chains` interleaved chains of dependent loads
 * (1 <= chains <= 16), each following one random cycle through the 64-byte
 * lines of an array of `bytes` (at least 64 per chain), `loads` loads in all
 * after one unmeasured pass; the array lies on 2 MB pages where the system
 * offers them, as the simulation's large arrays do.  One chain measures the
 * latency; several measure how much of it overlapping misses hide.  NaN for
 * arguments out of range or when memory is short. */
double wb_load_ns(size_t bytes, int chains, double loads, unsigned long seed);

#endif
