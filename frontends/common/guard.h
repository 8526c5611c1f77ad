/* guard.h - checks before the work starts, so a run fails at once rather than after
 * hours: every output can be created and is not one of the inputs, the ride's ticks are
 * bounded; and temporaries that a signal would strand are removed. */
#ifndef COASTER_GUARD_H
#define COASTER_GUARD_H
#include "cli.h"

/* The most ticks one run may do (about 3 minutes of CPU in physics mode). */
#define GUARD_MAX_TICKS 1000000000.0

/* Exit 1 if `path` (given by `flag`) cannot be created, 2 if it names a track input. */
void guard_output_or_die(const char *flag, const char *path, const cli_track_opts *o);
/* Exit 2 if two outputs name the same file. */
void guard_distinct_or_die(const char *flag_a, const char *a, const char *flag_b, const char *b);
/* Exit 2 if simulating `seconds` at `tick_seconds` a tick is more than GUARD_MAX_TICKS. */
void guard_ticks_or_die(const char *what, double seconds, double tick_seconds);
/* SIGHUP, SIGINT and SIGTERM are held (blocked, in this thread and every thread started
 * after, such as Mesa's) from now on and taken only at guard_signals_poll(), between
 * frames, when no output is half-written: then the temporaries go and the program dies
 * by the signal. Call before starting any thread. */
void guard_signals_hold(void);
void guard_signals_poll(void);
#endif
