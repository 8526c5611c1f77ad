/* coaster-prebuild - turn track files into a C source file holding the built track, so a
 * microcontroller keeps it in flash and rides it without building it (docs/embedded.md).
 *   coaster-prebuild [-n NAME] [-o OUT.c] [--bank auto|none] [--steps N] [--keys N] TRACK...
 * The track is sized at run time to what the files hold (since 0.4 the library takes its sizes
 * at run time: nothing to build the firmware with), and the C it writes holds exactly that track:
 * its segments, at the steps and frame keys asked for (default COASTER_STEPS, COASTER_FRAME_KEYS).
 * Exit 0, 1 on a write error (or no memory), 2 on a bad track or usage; killed by a signal, it
 * removes its temporary and dies by that signal (man/coaster-prebuild.1). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "cli.h"
#include "coaster.h"
#include "outfile.h"
#include "trackload.h"

/* The largest track file, as for the other programs (trackload.c's MAX_TRACK_FILE). */
#define MAX_TRACK_FILE (1 << 20)
#define DEFAULT_NAME "coaster_prebuilt_track"
#define USAGE "usage: coaster-prebuild [-n NAME] [-o OUT.c] [--bank auto|none] [--steps N] [--keys N] TRACK...\n"
#define FIRST_SEGMENTS 32 /* the track's first capacity; doubled while a file does not fit */

typedef struct config {
    const char *name, *out;
    coaster_bank bank;
    int steps, keys;
} config;

/* Where the C goes: written with write(2) in big pieces, the first error's errno kept. */
typedef struct sink {
    int fd, err;
    size_t n;
    char buf[1 << 16];
} sink;

static coaster_track track; /* its memory from malloc, grown to what the files hold */
static char text[MAX_TRACK_FILE + 1];
static sink out;

static const int caught[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGUSR1, SIGALRM};
#define NCAUGHT ((int)(sizeof caught / sizeof caught[0]))

static void print_or_die(const char *s)
{
    fputs(s, stdout);
    if (fflush(stdout) != 0 || ferror(stdout)) cli_die(EXIT_RUNTIME, "stdout: cannot write: %s", strerror(errno ? errno : EIO));
    exit(0);
}

static void help(void)
{
    print_or_die(USAGE
                 "Write the track that the files make, built, as C99 source: const coaster_track NAME = {...};\n"
                 "  -n, --name NAME       the constant's name (default " DEFAULT_NAME "); a C identifier that\n"
                 "                        is no C99 keyword, not main, not reserved (_X, __x, _x), not the\n"
                 "                        library's (coaster_..., COASTER_...) nor the headers' (..._t, NULL,\n"
                 "                        offsetof, INT..._MAX/_MIN/_C and the like)\n"
                 "  -o, --output FILE     where to write (default -, standard output); not a track file\n"
                 "  --bank auto|none      roll the upright track into its turns (default auto) or not\n"
                 "  --steps N             samples per segment in the tables (default 1000; 2..100000)\n"
                 "  --keys N              frame keys per segment (default 64; 2..4096)\n"
                 "  -h, --help, --version\n"
                 "Track files up to 1048576 bytes. Exit 0, 1 on a write error, 2 on a bad track or usage.\n");
}

static void version(void)
{
    char s[128];
    snprintf(s, sizeof s, "coaster-prebuild %s (libcoaster %s)\n", COASTER_VERSION, coaster_version());
    print_or_die(s);
}

static int parse_args(int argc, char **argv, config *c)
{
    enum { O_BANK = 1000, O_VERSION, O_STEPS, O_KEYS };
    static const struct option opts[] = {{"name", required_argument, 0, 'n'}, {"output", required_argument, 0, 'o'},
                                         {"bank", required_argument, 0, O_BANK}, {"steps", required_argument, 0, O_STEPS},
                                         {"keys", required_argument, 0, O_KEYS}, {"help", no_argument, 0, 'h'},
                                         {"version", no_argument, 0, O_VERSION}, {0, 0, 0, 0}};
    int ch;
    c->name = DEFAULT_NAME;
    c->out = "-";
    c->bank = COASTER_BANK_AUTO;
    c->steps = COASTER_STEPS;
    c->keys = COASTER_FRAME_KEYS;
    while ((ch = getopt_long(argc, argv, ":n:o:h", opts, NULL)) != -1) {
        if (ch == 'n') c->name = optarg;
        else if (ch == 'o') c->out = optarg;
        else if (ch == O_BANK && strcmp(optarg, "auto") == 0) c->bank = COASTER_BANK_AUTO;
        else if (ch == O_BANK && strcmp(optarg, "none") == 0) c->bank = COASTER_BANK_NONE;
        else if (ch == O_BANK) cli_die(EXIT_USAGE, "--bank: '%s' is not auto or none", optarg);
        else if (ch == O_STEPS) c->steps = (int)cli_long("--steps", optarg, 2, 100000);
        else if (ch == O_KEYS) c->keys = (int)cli_long("--keys", optarg, 2, 4096);
        else if (ch == 'h') help();
        else if (ch == O_VERSION) version();
        else cli_bad_option(ch, argv, opts);
    }
    if (optind >= argc) cli_die(EXIT_USAGE, "no track files (see --help)");
    return optind;
}

static int in_list(const char *s, const char *const *list)
{
    for (; *list; list++)
        if (strcmp(s, *list) == 0) return 1;
    return 0;
}

static int ends_with(const char *s, const char *end)
{
    size_t n = strlen(s), m = strlen(end);
    return n >= m && strcmp(s + n - m, end) == 0;
}

static int is_identifier(const char *s)
{
    size_t k;
    for (k = 0; s[k]; k++)
        if (!((s[k] >= 'a' && s[k] <= 'z') || (s[k] >= 'A' && s[k] <= 'Z') || s[k] == '_' || (k > 0 && s[k] >= '0' && s[k] <= '9')))
            return 0;
    return k > 0;
}

/* Why the identifier `s` cannot name the constant in a file that includes coaster.h (so stddef.h and
 * stdint.h), or NULL if it can. */
static const char *name_fault(const char *s)
{
    static const char *const keywords[] = {
        "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
        "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
        "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while", "_Bool",
        "_Complex", "_Imaginary", NULL};
    static const char *const macros[] = {"NULL", "offsetof", "SIZE_MAX", "PTRDIFF_MIN", "PTRDIFF_MAX", "SIG_ATOMIC_MIN",
                                         "SIG_ATOMIC_MAX", "WCHAR_MIN", "WCHAR_MAX", "WINT_MIN", "WINT_MAX", NULL};
    if (in_list(s, keywords)) return "a C99 keyword";
    if (strcmp(s, "main") == 0) return "main, the program's entry point";
    if (s[0] == '_') return "reserved: a name at file scope starting with _ is the implementation's (C99 7.1.3)";
    if ((strncmp(s, "coaster_", 8) == 0 || strncmp(s, "COASTER_", 8) == 0) && strcmp(s, DEFAULT_NAME) != 0)
        return "in the library's namespace (coaster_..., COASTER_...)";
    if (ends_with(s, "_t")) return "ends in _t, as the types of stddef.h and stdint.h do (coaster.h includes them)";
    if (in_list(s, macros) ||
        ((strncmp(s, "INT", 3) == 0 || strncmp(s, "UINT", 4) == 0) &&
         (ends_with(s, "_MAX") || ends_with(s, "_MIN") || ends_with(s, "_C"))))
        return "a macro of stddef.h or stdint.h (coaster.h includes them)";
    return NULL;
}

static void check_name_or_die(const char *s)
{
    const char *why;
    /* not echoed: such a name may hold a newline or worse */
    if (!is_identifier(s)) cli_die(EXIT_USAGE, "-n: the name must be a C identifier (letters, digits and _, not a digit first)");
    if ((why = name_fault(s)) != NULL) cli_die(EXIT_USAGE, "-n %s: cannot name the track: %s", s, why);
}

/* Exit 2 if the output names one of the track files (the same file, through a link or not),
 * 1 if it cannot be created: before anything is read or written. */
static void check_output_or_die(const char *path, char **files, int n)
{
    char err[4200];
    int i;
    for (i = 0; i < n; i++)
        if (outfile_same(path, files[i])) cli_die(EXIT_USAGE, "-o %s: that is the track file %s, an input", path, files[i]);
    if (outfile_check(path, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "-o %s", err);
}

/* The track set up afresh in new memory holding `segments`, at the steps and keys asked for, the
 * old track's contents copied into it (when it had any); the old memory freed. Exit 1 if there is
 * no memory for it. */
static void size_track_or_die(const config *c, int segments, int copy)
{
    static void *mem; /* the track's: freed when it is replaced */
    coaster_track_desc d;
    coaster_track n;
    coaster_status st;
    size_t bytes;
    void *m;
    d.segments = segments, d.steps = c->steps, d.frame_keys = c->keys;
    bytes = coaster_track_bytes(&d);
    if (bytes == 0 || (m = malloc(bytes)) == NULL)
        cli_die(EXIT_RUNTIME, "no memory for a track of %d segments at %d steps and %d frame keys", segments, c->steps, c->keys);
    if (coaster_track_init(&n, m, bytes, &d, &st) != COASTER_OK || (copy && coaster_track_copy(&n, &track, &st) != COASTER_OK))
        cli_die(EXIT_RUNTIME, "the track of %d segments: %s", segments, st.message);
    track = n;
    free(mem);
    mem = m;
}

/* Parse every file into the track, growing it (twice the segments, the track copied) while one
 * does not fit, so the track holds what the files hold whatever their size; then close and build. */
static void load_or_die(int n, char **files, const config *c)
{
    coaster_status st;
    char err[4200];
    int *first = malloc((size_t)n * sizeof *first); /* cli_die below exits; the end frees it */
    int i, f = 0, cap = FIRST_SEGMENTS;
    if (!first) cli_die(EXIT_RUNTIME, "no memory for %d track files", n);
    size_track_or_die(c, cap, 0);
    for (i = 0; i < n; i++) {
        size_t len;
        coaster_result r;
        if (trackload_read(files[i], text, sizeof text, &len, err, sizeof err) != 0) cli_die(EXIT_USAGE, "%s", err);
        first[i] = track.count;
        /* on failure the track is as it was: grow it and parse the file again */
        while ((r = coaster_track_parse(&track, files[i], text, len, &st)) == COASTER_ECAPACITY && cap < COASTER_LIMIT_SEGMENTS) {
            cap = cap > COASTER_LIMIT_SEGMENTS / 2 ? COASTER_LIMIT_SEGMENTS : 2 * cap;
            size_track_or_die(c, cap, 1);
        }
        if (r != COASTER_OK) cli_die(EXIT_USAGE, "%s:%d: %s", files[i], st.line > 0 ? st.line : 1, st.message + st.what);
    }
    coaster_track_close(&track, NULL);
    coaster_track_set_bank(&track, c->bank, NULL, NULL);
    if (coaster_track_build(&track, &st) != COASTER_OK) {
        for (i = 0; i < n; i++) /* the file holding the segment the library points at */
            if (first[i] <= (st.segment < 0 ? 0 : st.segment)) f = i;
        cli_die(EXIT_USAGE, "%s:%d: %s", files[f], st.line > 0 ? st.line : 1, st.message + st.what);
    }
    free(first);
}

/* A caught signal: the temporary goes (unlink is async-signal-safe), the old output stays as
 * it was, and the program dies by the signal, as if it had not caught it. */
static void on_signal(int sig)
{
    int i;
    for (i = 0; i < 4; i++)
        if (outfile_pending[i]) unlink((const char *)outfile_pending[i]);
    signal(sig, SIG_DFL);
    raise(sig); /* held until the handler returns, then taken */
}

static void catch_signals(void)
{
    struct sigaction sa;
    int i;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < NCAUGHT; i++) sigaddset(&sa.sa_mask, caught[i]);
    for (i = 0; i < NCAUGHT; i++) {
        struct sigaction was;
        /* one ignored from the start (nohup, a background job) stays ignored */
        if (sigaction(caught[i], NULL, &was) == 0 && was.sa_handler == SIG_IGN) continue;
        sigaction(caught[i], &sa, NULL);
    }
    signal(SIGXFSZ, SIG_IGN); /* past ulimit -f, write() fails with EFBIG: an error, not a death */
}

/* Hold the caught signals (1) while the temporary is created and while it is put into place,
 * so none strands it or half-copies a hard-linked output; release them (0) after. */
static void hold_signals(int on)
{
    sigset_t s;
    int i;
    sigemptyset(&s);
    for (i = 0; i < NCAUGHT; i++) sigaddset(&s, caught[i]);
    sigprocmask(on ? SIG_BLOCK : SIG_UNBLOCK, &s, NULL);
}

static int flush_sink(sink *k)
{
    size_t done = 0;
    while (!k->err && done < k->n) {
        ssize_t w = write(k->fd, k->buf + done, k->n - done);
        if (w < 0 && errno != EINTR) k->err = errno;
        else if (w == 0) k->err = EIO;
        else if (w > 0) done += (size_t)w;
    }
    k->n = 0;
    return !k->err;
}

static int write_sink(void *ctx, const char *s, size_t n)
{
    sink *k = ctx;
    while (n > 0 && !k->err) {
        size_t m = sizeof k->buf - k->n < n ? sizeof k->buf - k->n : n;
        memcpy(k->buf + k->n, s, m);
        k->n += m;
        s += m;
        n -= m;
        if (k->n == sizeof k->buf) flush_sink(k);
    }
    return !k->err;
}

/* Open the output, write the C into it and put it into place; exit 1 on any error, naming
 * the file and saying why, with the old file (if any) as it was and no temporary left. */
static void write_or_die(const config *c)
{
    outfile o;
    struct stat st;
    char err[4200];
    const char *shown = strcmp(c->out, "-") == 0 ? "stdout" : c->out;
    /* a FIFO or device is written in place, no temporary: a signal may end its open at once */
    int hold = !(strcmp(c->out, "-") != 0 && stat(c->out, &st) == 0 && !S_ISREG(st.st_mode));
    coaster_result r;
    if (hold) hold_signals(1);
    if (outfile_open(&o, c->out, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    hold_signals(0);
    out.fd = fileno(o.f);
    r = coaster_track_emit_c(&track, c->name, write_sink, &out, NULL);
    if (r == COASTER_OK && flush_sink(&out) && o.tmp[0] && fsync(out.fd) != 0) out.err = errno;
    hold_signals(1); /* (the slow part, the fsync, was before: a signal there still keeps the old file) */
    if (r != COASTER_OK || out.err) {
        outfile_abort(&o);
        if (out.err) cli_die(EXIT_RUNTIME, "%s: cannot write: %s", shown, strerror(out.err));
        cli_die(EXIT_RUNTIME, "%s: not written: %s", shown, coaster_result_name(r));
    }
    if (outfile_commit(&o, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    hold_signals(0); /* a signal that came meanwhile ends the program now, the output whole */
}

int main(int argc, char **argv)
{
    config c;
    int first;
    cli_prog = "coaster-prebuild";
    catch_signals();
    first = parse_args(argc, argv, &c);
    check_name_or_die(c.name);
    check_output_or_die(c.out, argv + first, argc - first);
    load_or_die(argc - first, argv + first, &c);
    write_or_die(&c);
    return 0;
}
