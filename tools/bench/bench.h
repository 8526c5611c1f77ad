/* bench.h - what the benchmark's parts share: the default track, a sink the compiler cannot
 * drop, and alternated timing with medians (the machine is shared; ratios only). */
#ifndef COASTER_BENCH_H
#define COASTER_BENCH_H
#include "coaster.h"

extern coaster_track track;
extern volatile float sink;

/* Median seconds of one call of each of fa and fb, reps runs alternated in order. */
void bench_pair(void (*fa)(void), void (*fb)(void), int reps, double *ma, double *mb);
/* The peer section: libcoaster against SISL (peer.c). */
void bench_peer(void);
#endif
