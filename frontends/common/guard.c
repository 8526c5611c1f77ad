/* guard.c - see guard.h. */
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "guard.h"
#include "outfile.h"
#include "trackload.h"

void guard_output_or_die(const char *flag, const char *path, const cli_track_opts *o)
{
    char err[4200];
    int i;
    if (!path) return;
    if (!o->random) {
        if (o->ntracks == 0) {
            for (i = 1; i <= 3; i++) {
                char name[32];
                snprintf(name, sizeof name, "track-%d.txt", i);
                if (outfile_same(path, trackload_data_path(name)))
                    cli_die(EXIT_USAGE, "%s %s: that is the default track's %s, an input", flag, path, name);
            }
        }
        for (i = 0; i < o->ntracks; i++)
            if (outfile_same(path, o->tracks[i])) cli_die(EXIT_USAGE, "%s %s: that is the track file %s, an input", flag, path, o->tracks[i]);
    }
    if (outfile_check(path, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s %s", flag, err);
}

void guard_distinct_or_die(const char *flag_a, const char *a, const char *flag_b, const char *b)
{
    if (a && b && outfile_same(a, b)) cli_die(EXIT_USAGE, "%s and %s name the same file (%s)", flag_a, flag_b, b);
}

void guard_ticks_or_die(const char *what, double seconds, double tick_seconds)
{
    double ticks = seconds / tick_seconds;
    if (ticks > GUARD_MAX_TICKS)
        cli_die(EXIT_USAGE, "%s: %.3g ticks (at %.6g s a tick) is more than the %.0e one run may do", what, ticks,
                tick_seconds, GUARD_MAX_TICKS);
}

static void held(sigset_t *s)
{
    sigemptyset(s);
    sigaddset(s, SIGHUP);
    sigaddset(s, SIGINT);
    sigaddset(s, SIGTERM);
}

void guard_signals_hold(void)
{
    sigset_t s;
    held(&s);
    sigprocmask(SIG_BLOCK, &s, NULL);
}

void guard_signals_poll(void)
{
    sigset_t s, pending;
    int i, sig;
    held(&s);
    if (sigpending(&pending) != 0) return;
    for (sig = 1; sig < 32; sig++) {
        if (!sigismember(&s, sig) || !sigismember(&pending, sig)) continue;
        for (i = 0; i < 4; i++)
            if (outfile_pending[i]) unlink((const char *)outfile_pending[i]);
        signal(sig, SIG_DFL);
        sigprocmask(SIG_UNBLOCK, &s, NULL); /* the pending signal now ends the program */
        raise(sig);
    }
}
