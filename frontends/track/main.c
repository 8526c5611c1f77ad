/* coaster-track - a track's tool: a random track written out, a track described and ridden
 * once, its joints smoothed, and tracks to and from other tools (NoLimits 2 CSV, OBJ meshes).
 * Straight-line commands over one config (man/coaster-track.1). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "coaster.h"
#include "guard.h"
#include "info.h"
#include "nl2.h"
#include "obj.h"
#include "outfile.h"
#include "smooth.h"
#include "trackload.h"

#define EXIT_CHECK 3
/* The largest CSV read: NL2_MAX_ROWS rows of ~120 bytes. */
#define MAX_CSV_BYTES (1L << 25)

typedef enum command { CMD_RANDOM, CMD_INFO, CMD_SMOOTH, CMD_EXPORT, CMD_IMPORT, CMD_COUNT } command;
static const char *const command_names[CMD_COUNT] = {"random", "info", "smooth", "export", "import"};

static const char usage_text[] =
    "Usage: coaster-track COMMAND [OPTION]... [FILE]...\n"
    "A track's tool. TRACK below is track files in order (as --track takes them), or --random SEED;\n"
    "none: the default track. -o FILE writes there (default -, standard output), whole or not at all.\n"
    "\n"
    "  random SEED [-o FILE]              the track --random SEED rides, in the track format\n"
    "  info [TRACK] [--json FILE] [--check] [ride options]\n"
    "                                     length, bounds, segments, joints (file:line), sections, and\n"
    "                                     the ride once round: summary, statistics, ratings, verdict\n"
    "  smooth [--c1|--c2] [TRACK] [-o FILE]\n"
    "                                     C1 joints (mirrored handles; the default) or C2 (the handles\n"
    "                                     moved so curvature carries on, joint points kept); says what moved\n"
    "  export --nl2 [--step M] [TRACK] [-o OUT.csv]\n"
    "                                     NoLimits 2 track-spline CSV, a row every M metres (default 0.1)\n"
    "  export --obj [TRACK] [-o OUT.obj]  the rails, ties and supports as a Wavefront OBJ mesh\n"
    "  import --nl2 IN.csv [--tolerance M] [-o OUT.txt]\n"
    "                                     cubic segments fitted within M metres (default 0.01), roll as bank lines\n"
    "\n"
    "Options:\n"
    "  -o, --output FILE     where to write (default -); never one of the inputs\n"
    "  --random SEED         the random track of that seed instead of files\n"
    "  --json FILE           info: the summary as JSON, coaster-ride's keys and \"track\"\n"
    "  --check               info: exit 3 if the ride goes past the limits or the car cannot crest\n"
    "  --c1, --c2            smooth: the joints' continuity\n"
    "  --nl2, --obj          export, import: the format\n"
    "  --step M              export --nl2: metres between rows (0.01..100)\n"
    "  --tolerance M         import --nl2: the fit's largest distance from a row, metres (0.0001..10)\n"
    "  -q, --quiet           no line on stderr saying what was written\n"
    "  ride options (info):  --mode --speed --friction --drag --rate --bank --start-speed --min-speed --limits,\n"
    "                        as coaster-ride takes them (coaster-ride --help)\n"
    "  -h, --help, --version\n"
    "Exit 0, 1 on a write error, 2 on bad usage or input (one line, file:line: what), 3 info --check.\n";

typedef struct config {
    command cmd;
    cli_track_opts track;       /* the track: files, --random, the ride's desc, --bank, --limits */
    const char *out, *json;
    const char *positional[CLI_MAX_TRACKS];
    int npositional;
    int check, c2, c1, nl2, obj, quiet, set_step, set_tolerance;
    int out_given, bank_given;  /* -o, --bank given (--bank auto is the default's value too) */
    float step, tolerance;
} config;

enum { O_JSON = 2000, O_CHECK, O_C1, O_C2, O_NL2, O_OBJ, O_STEP, O_TOL, O_VERSION };

static command command_or_die(const char *name)
{
    int i;
    for (i = 0; i < CMD_COUNT; i++)
        if (strcmp(name, command_names[i]) == 0) return (command)i;
    cli_die(EXIT_USAGE, "'%s' is not a command: random, info, smooth, export or import (see --help)", name);
}

#ifdef __GNUC__
__attribute__((noreturn))
#endif
static void version(void)
{
    char v[128];
    snprintf(v, sizeof v, "coaster-track %s (libcoaster %s)\n", COASTER_VERSION, coaster_version());
    cli_print_exit(v);
}

/* An option given to a command it means nothing to: exit 2 rather than ignore it. */
static void only_for(const config *c, int ok, const char *flag, const char *where)
{
    if (!ok) cli_die(EXIT_USAGE, "%s is for %s, not %s", flag, where, command_names[c->cmd]);
}

static void check_options(const config *c)
{
    int ride_flags = c->track.desc.mode || c->track.desc.speed != 0 || c->track.desc.friction != 0 ||
                     c->track.desc.drag != 0 || c->track.desc.rate != 0 || c->track.desc.start_speed != 0 ||
                     c->track.desc.min_speed != 0 || c->track.limits;
    only_for(c, !c->json || c->cmd == CMD_INFO, "--json", "info");
    only_for(c, !c->check || c->cmd == CMD_INFO, "--check", "info");
    only_for(c, !ride_flags || c->cmd == CMD_INFO, "the ride's options (--mode, --speed, ...)", "info");
    only_for(c, !c->out_given || c->cmd != CMD_INFO, "-o", "random, smooth, export and import (info writes stdout and --json)");
    only_for(c, !c->quiet || c->cmd != CMD_INFO, "-q", "random, smooth, export and import");
    only_for(c, !c->bank_given || c->cmd == CMD_INFO || c->cmd == CMD_EXPORT, "--bank",
             "info and export (the track format holds no bank mode)");
    only_for(c, !c->track.ntracks || (c->cmd != CMD_RANDOM && c->cmd != CMD_IMPORT), "--track", "info, smooth and export");
    only_for(c, !(c->c1 || c->c2) || c->cmd == CMD_SMOOTH, "--c1/--c2", "smooth");
    only_for(c, !(c->nl2 || c->obj) || c->cmd == CMD_EXPORT || c->cmd == CMD_IMPORT, "--nl2/--obj", "export and import");
    only_for(c, !c->set_step || (c->cmd == CMD_EXPORT && c->nl2), "--step", "export --nl2");
    only_for(c, !c->set_tolerance || c->cmd == CMD_IMPORT, "--tolerance", "import --nl2");
    only_for(c, !c->track.random || (c->cmd != CMD_RANDOM && c->cmd != CMD_IMPORT), "--random", "info, smooth and export");
    only_for(c, !c->track.save_track, "--save-track", "coaster-ride, coaster-render and coaster-view");
    if (c->c1 && c->c2) cli_die(EXIT_USAGE, "--c1 and --c2 exclude each other");
    if (c->nl2 && c->obj) cli_die(EXIT_USAGE, "--nl2 and --obj exclude each other");
    if (c->cmd == CMD_EXPORT && !c->nl2 && !c->obj) cli_die(EXIT_USAGE, "export needs a format: --nl2 or --obj");
    if (c->cmd == CMD_IMPORT && !c->nl2) cli_die(EXIT_USAGE, "import needs a format: --nl2");
    if (c->cmd == CMD_IMPORT && c->npositional != 1) cli_die(EXIT_USAGE, "import --nl2 takes one CSV file");
    if (c->cmd == CMD_RANDOM && c->npositional != 1) cli_die(EXIT_USAGE, "random takes one SEED");
}

static void option(config *c, int opt, char **argv, const struct option *opts)
{
    if (opt == CLI_OPT_BANK) c->bank_given = 1;
    if (cli_track_option(&c->track, opt, optarg)) return;
    switch (opt) {
    case 'o': c->out = optarg; c->out_given = 1; return;
    case 'q': c->quiet = 1; return;
    case O_JSON: c->json = optarg; return;
    case O_CHECK: c->check = 1; return;
    case O_C1: c->c1 = 1; return;
    case O_C2: c->c2 = 1; return;
    case O_NL2: c->nl2 = 1; return;
    case O_OBJ: c->obj = 1; return;
    case O_STEP: c->step = (float)cli_double("--step", optarg, 0.01, 100); c->set_step = 1; return;
    case O_TOL: c->tolerance = (float)cli_double("--tolerance", optarg, 0.0001, NL2_TOLERANCE_MAX); c->set_tolerance = 1; return;
    case 'h': cli_print_exit(usage_text);
    case O_VERSION: version();
    default: cli_bad_option(opt, argv, opts);
    }
}

static void parse_args(config *c, int argc, char **argv)
{
    static const struct option opts[] = {
        CLI_TRACK_LONGOPTS,
        {"output", required_argument, 0, 'o'}, {"json", required_argument, 0, O_JSON},
        {"check", no_argument, 0, O_CHECK},    {"c1", no_argument, 0, O_C1},
        {"c2", no_argument, 0, O_C2},          {"nl2", no_argument, 0, O_NL2},
        {"obj", no_argument, 0, O_OBJ},        {"step", required_argument, 0, O_STEP},
        {"tolerance", required_argument, 0, O_TOL}, {"quiet", no_argument, 0, 'q'},
        {"help", no_argument, 0, 'h'},         {"version", no_argument, 0, O_VERSION},
        {0, 0, 0, 0},
    };
    int opt;
    memset(c, 0, sizeof *c);
    c->out = "-";
    c->step = NL2_STEP_DEFAULT;
    c->tolerance = NL2_TOLERANCE_DEFAULT;
    if (argc < 2) cli_die(EXIT_USAGE, "no command: random, info, smooth, export or import (see --help)");
    if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) cli_print_exit(usage_text);
    if (strcmp(argv[1], "--version") == 0) version();
    c->cmd = command_or_die(argv[1]);
    opterr = 0;
    while ((opt = getopt_long(argc - 1, argv + 1, ":o:qh", opts, NULL)) != -1) option(c, opt, argv + 1, opts);
    for (; optind < argc - 1; optind++) {
        if (c->npositional >= CLI_MAX_TRACKS) cli_die(EXIT_USAGE, "at most %d files", CLI_MAX_TRACKS);
        c->positional[c->npositional++] = argv[1 + optind];
    }
    check_options(c);
    if (c->cmd != CMD_RANDOM && c->cmd != CMD_IMPORT) {
        int i;
        if (c->track.random && (c->npositional || c->track.ntracks)) cli_die(EXIT_USAGE, "--random and track files exclude each other");
        for (i = 0; i < c->npositional; i++) { /* after any --track FILE, in the order given */
            if (c->track.ntracks >= CLI_MAX_TRACKS) cli_die(EXIT_USAGE, "at most %d track files", CLI_MAX_TRACKS);
            c->track.tracks[c->track.ntracks++] = c->positional[i];
        }
    }
}

/* The track the options name, built and banked; exit 2 with file:line if it is bad. */
static void load_or_die(const config *c, coaster_track *t)
{
    char err[4200];
    int rc = trackload_load(t, &c->track, err, sizeof err);
    if (rc) cli_die(rc, "%s", err);
}

static void wrote(const config *c, const char *what)
{
    if (!c->quiet) fprintf(stderr, "coaster-track: wrote %s: %s\n", strcmp(c->out, "-") == 0 ? "stdout" : cli_shown(c->out), what);
}

static void save_or_die(const config *c, const coaster_track *t)
{
    char err[4200], what[160];
    if (trackload_save(t, c->out, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    snprintf(what, sizeof what, "%d segment%s, %.1f m", t->count, t->count == 1 ? "" : "s", coaster_track_length(t));
    wrote(c, what);
}

static int cmd_random(config *c, coaster_track *t)
{
    c->track.random = 1;
    c->track.seed = cli_u64("random", c->positional[0]);
    load_or_die(c, t);
    save_or_die(c, t);
    return 0;
}

static int cmd_smooth(const config *c, coaster_track *t)
{
    smooth_run(&c->track, c->c2, t);
    save_or_die(c, t);
    return 0;
}

static int cmd_export(const config *c, coaster_track *t)
{
    static outfile o;
    char err[4200], what[200];
    obj_counts n;
    int rc;
    load_or_die(c, t);
    if (outfile_open(&o, c->out, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    rc = c->nl2 ? nl2_export(t, c->step, &o, err, sizeof err) : obj_export(t, &o, &n, err, sizeof err);
    if (rc != 0) {
        outfile_abort(&o);
        cli_die(EXIT_RUNTIME, "%s", err);
    }
    if (outfile_commit(&o, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    if (c->nl2)
        snprintf(what, sizeof what, "NoLimits 2 CSV, a row every %.3g m of %.1f m", c->step, coaster_track_length(t));
    else
        snprintf(what, sizeof what, "%ld vertices, %ld normals, %ld faces", n.vertices, n.normals, n.faces);
    wrote(c, what);
    return 0;
}

static int cmd_import(const config *c, coaster_track *t)
{
    static char text[MAX_CSV_BYTES + 1];
    char err[4200];
    size_t len;
    nl2_fit_report rep;
    int rc;
    if (trackload_read(c->positional[0], text, sizeof text, &len, err, sizeof err) != 0) cli_die(EXIT_USAGE, "%s", err);
    memset(&rep, 0, sizeof rep);
    rc = nl2_import(c->positional[0], text, len, c->tolerance, t, &rep, err, sizeof err);
    if (rc) cli_die(rc, "%s", err);
    if (!c->quiet)
        fprintf(stderr, "coaster-track: %s: %d rows fitted by %d segments within %.4g m (largest distance %.4f m), "
                "roll within %.2f deg, largest kink %.2f deg\n", cli_shown(c->positional[0]), rep.rows, rep.segments,
                c->tolerance, rep.max_error, rep.max_roll_error, rep.max_kink);
    if (rep.repeated && !c->quiet)
        fprintf(stderr, "coaster-track: %s: the last row repeats the first: dropped (the loop closes by itself)\n",
                cli_shown(c->positional[0]));
    if (rep.net_turns)
        fprintf(stderr, "coaster-track: %s: warning: the rows roll %d full turn%s over the lap against the upright frame; "
                "bank lines cannot carry a net roll, so the last segment turns it back\n", cli_shown(c->positional[0]),
                rep.net_turns, rep.net_turns == 1 || rep.net_turns == -1 ? "" : "s");
    save_or_die(c, t);
    return 0;
}

/* Before anything is read or written: no output names an input, and each can be created. */
static void check_outputs_or_die(const config *c)
{
    if (c->cmd == CMD_IMPORT) guard_input("the CSV", c->positional[0]);
    if (c->cmd == CMD_INFO) {
        if (c->json) guard_output_or_die("--json", c->json, &c->track);
        return;
    }
    guard_output_or_die("-o", c->out, &c->track);
}

int main(int argc, char **argv)
{
    static config c;
    static coaster_track track;
    cli_prog = "coaster-track";
    guard_signals_start(0);
    parse_args(&c, argc, argv);
    check_outputs_or_die(&c);
    switch (c.cmd) {
    case CMD_RANDOM: return cmd_random(&c, &track);
    case CMD_INFO: return info_run(&c.track, c.json, c.check, &track) ? EXIT_CHECK : 0;
    case CMD_SMOOTH: return cmd_smooth(&c, &track);
    case CMD_EXPORT: return cmd_export(&c, &track);
    default: return cmd_import(&c, &track);
    }
}
