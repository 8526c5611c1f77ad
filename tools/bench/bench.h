/* bench.h - what the benchmark's parts share: the default track, the random query lists, a sink
 * the compiler cannot drop, alternated timing with medians (the machine is shared: ratios only,
 * each a ratio of medians), the load check and the ratio lines. */
#ifndef COASTER_BENCH_H
#define COASTER_BENCH_H
#include "coaster.h"

#if defined(__GNUC__)
#define BENCH_NOINLINE __attribute__((noinline))
#else
#define BENCH_NOINLINE
#endif

#define CALLS 20000 /* queries in one timed loop (random lists) */

extern coaster_track track;
extern volatile float sink;
/* The same random queries for every side: (segment, sample), (segment, t), loop distances. */
extern int rseg[CALLS], ridx[CALLS];
extern float rt[CALLS], rdist[CALLS];

/* Median seconds of one call of each of fa and fb, reps runs alternated in order. */
void bench_pair(void (*fa)(void), void (*fb)(void), int reps, double *ma, double *mb);
/* One ratio line: `ratio NAME other/ours (what)`, the callgrind counts of both loops (from
 * BENCH_COUNTS, run first by tools/bench/run) and the load mark; per: calls in one loop.
 * Returns other / ours (ours' speed over the other side's). */
double bench_ratio(const char *name, const char *what, void (*ours)(void), const char *ours_fn, void (*other)(void),
                   const char *other_fn, double per);
/* The load mark every time line carries ("" when the load is within the cores). */
const char *bench_mark(void);
/* A goal line: `goal NAME met|missed VALUE (GOAL)`; at_least: VALUE >= GOAL is met. */
void bench_goal(const char *name, double value, double goal, int at_least, const char *fmt, int timed);
/* Position of segment s at t by de Casteljau in long double from the float control points. */
void bench_ld_point(int s, long double t, long double out[3]);

/* A timed loop, by the name callgrind toggles on; per: units (calls, samples) one run covers,
 * 0 for every sample of the track. */
typedef struct bench_loop { const char *name; void (*fn)(void); double per; } bench_loop;

/* An untimed line among the time lines. */
void bench_note(const char *text);
/* bench.c's loops the peer section times too. */
void eval_ours(void);
void table_ours(void);

/* The peer section (peer.c): SISL against the same queries. */
extern const bench_loop peer_loops[]; /* ends with a NULL name */
void peer_setup(void);
void peer_time(void);
int peer_accuracy(void); /* 1 if SISL and ours disagree beyond tolerance */
#endif
