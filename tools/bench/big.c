/* big.c - the library with tracks of other sizes (the Makefile builds it three times,
 * -DBIG_SEGMENTS=S -DBIG_STEPS=N: 32x1000, the default, 300x1000 and 300x10000 segments x steps;
 * left out, each is the library's default), for the size goals of `make bench`:
 *   big info                  the sizes and the bytes of the track's memory (coaster_track_bytes)
 *   big tick3 N | tick300 N   N physics ticks (callgrind --toggle-collect=coaster_ride_tick) on
 *                             the default track, or on it split into 300 segments (the same curve
 *                             and sections, each segment cut into 100 equal parts of t)
 *   big init N                N coaster_track_init (--toggle-collect=coaster_track_init)
 *   big build3|table3|build300|table300 N   N builds (coaster_track_build / _build_table)
 *   big stack                 the stack coaster_track_build uses, painted (a thread on our stack);
 *                             its working rows are in the track's memory since 0.4 */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coaster.h"
#include "load.h"

#ifndef BIG_SEGMENTS
#define BIG_SEGMENTS 32
#endif
#ifndef BIG_STEPS
#define BIG_STEPS COASTER_STEPS
#endif

static coaster_track track;
static coaster_ride ride;
volatile float sink;

static void load_default(void)
{
    bench_load_default(&track, BIG_SEGMENTS, BIG_STEPS);
}

/* The default track with each segment cut into `parts` equal parts of t (last first, so the
 * indices of the ones still to cut do not move). */
static void load_split(int parts)
{
    int s, k;
    coaster_status st;
    load_default();
    if (3 * parts > BIG_SEGMENTS) { fprintf(stderr, "big: %d segments do not fit\n", 3 * parts); exit(1); }
    for (s = 2; s >= 0; s--)
        for (k = 0; k < parts - 1; k++)
            if (coaster_track_split_segment(&track, s + k, 1.0f / (float)(parts - k), &st) != COASTER_OK) {
                fprintf(stderr, "big: split: %s\n", st.message);
                exit(1);
            }
}

static void build(int full)
{
    coaster_status st;
    if ((full ? coaster_track_build(&track, &st) : coaster_track_build_table(&track, &st)) != COASTER_OK) {
        fprintf(stderr, "big: build: %s\n", st.message);
        exit(1);
    }
}

static void ticks(long n)
{
    coaster_ride_desc d;
    coaster_valley v;
    long k;
    build(0); /* a ride needs the table only, and moves exactly as on the full build */
    memset(&d, 0, sizeof d);
    d.mode = COASTER_MODE_PHYSICS;
    if (coaster_ride_init(&ride, &track, &d, NULL) != COASTER_OK) exit(1);
    for (k = 0; k < n; k++) coaster_ride_tick(&ride, &track, NULL);
    coaster_ride_valley(&ride, &v);
    printf("segments %d length_m %.3f laps %lu speed %.4f rolled_back %d\n", track.count, coaster_track_length(&track),
           (unsigned long)coaster_ride_laps(&ride), coaster_ride_speed(&ride), v.rolled_back);
}

/* ---- the stack a build needs: run it on a thread whose stack we painted ---------------------- */
#define STACK_BYTES ((size_t)64 << 20)
#define PAINT 0xa5

static void *run_build(void *arg)
{
    if (arg) coaster_track_build(&track, NULL);
    return NULL;
}

/* Bytes of the painted stack a thread touched (the thread's own start-up included). */
static size_t touched(int do_build)
{
    static unsigned char *stk;
    pthread_attr_t a;
    pthread_t th;
    size_t i;
    if (!stk && posix_memalign((void **)&stk, 4096, STACK_BYTES) != 0) exit(1);
    memset(stk, PAINT, STACK_BYTES);
    pthread_attr_init(&a);
    if (pthread_attr_setstack(&a, stk, STACK_BYTES) != 0 || pthread_create(&th, &a, run_build, do_build ? stk : NULL) != 0) {
        fprintf(stderr, "big: no thread\n");
        exit(1);
    }
    pthread_join(th, NULL);
    pthread_attr_destroy(&a);
    for (i = 0; i < STACK_BYTES && stk[i] == PAINT; i++) continue;
    return STACK_BYTES - i;
}

static void stack(void)
{
    size_t idle = touched(0), b[2] = {0, 0};
    load_default();
    touched(1); /* once first: the dynamic linker's first binding of sqrtf and the like takes stack */
    load_default();
    b[0] = touched(1) - idle;
    if (BIG_SEGMENTS >= 300) {
        load_split(100);
        b[1] = touched(1) - idle;
    }
    printf("stack_bytes build3 %lu build300 %lu\n", (unsigned long)b[0], (unsigned long)b[1]);
}

int main(int argc, char **argv)
{
    const char *m = argc > 1 ? argv[1] : "";
    long n = argc > 2 ? atol(argv[2]) : 1, k;
    int full = m[0] == 'b', seg300 = strstr(m, "300") != NULL;
    if (strcmp(m, "info") == 0) {
        coaster_track_desc d;
        bench_track_init(&track, BIG_SEGMENTS, BIG_STEPS);
        d = coaster_track_sizes(&track);
        printf("sizes segments %d steps %d frame_keys %d track_bytes %lu (its memory; the header %lu)\n", d.segments, d.steps,
               d.frame_keys, (unsigned long)coaster_track_bytes(&d), (unsigned long)sizeof track);
    } else if (strcmp(m, "init") == 0) {
        for (k = 0; k < n; k++) bench_track_init(&track, BIG_SEGMENTS, BIG_STEPS);
    } else if (strcmp(m, "stack") == 0) {
        stack();
    } else if (strncmp(m, "tick", 4) == 0) {
        if (seg300) load_split(100); else load_default();
        ticks(n);
    } else if (strncmp(m, "build", 5) == 0 || strncmp(m, "table", 5) == 0) {
        if (seg300) load_split(100); else load_default();
        for (k = 0; k < n; k++) build(full);
        sink = coaster_track_length(&track);
    } else {
        fprintf(stderr, "usage: big info|tick3 N|tick300 N|init N|build3 N|table3 N|build300 N|table300 N|stack\n");
        return 2;
    }
    return 0;
}
