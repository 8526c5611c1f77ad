/* coaster-prebuild - turn track files into a C source file holding the built track, so a
 * microcontroller keeps it in flash and rides it without building it (README, Embedded).
 *   coaster-prebuild [-n NAME] [-o OUT.c] [--bank auto|none] TRACK...
 * Build it, and the firmware, with the firmware's capacities (CAPS=...): the output refuses to
 * compile with others. Exit 0, 1 on a write error, 2 on a bad track or usage. */
#define _POSIX_C_SOURCE 200809L
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "coaster.h"
#include "outfile.h"
#include "trackload.h"

typedef struct config {
    const char *name, *out;
    coaster_bank bank;
} config;

static coaster_track track;
static char text[1 << 16];

static void usage_or_die(const char *why)
{
    if (why) fprintf(stderr, "coaster-prebuild: %s (see --help)\n", why);
    else fprintf(stderr, "usage: coaster-prebuild [-n NAME] [-o OUT.c] [--bank auto|none] TRACK...\n");
    exit(2);
}

static int parse_args(int argc, char **argv, config *c)
{
    static const struct option opts[] = {{"name", required_argument, 0, 'n'}, {"output", required_argument, 0, 'o'},
                                         {"bank", required_argument, 0, 'b'}, {"help", no_argument, 0, 'h'}, {0, 0, 0, 0}};
    int ch;
    c->name = "coaster_prebuilt_track";
    c->out = "-";
    c->bank = COASTER_BANK_AUTO;
    while ((ch = getopt_long(argc, argv, "n:o:h", opts, NULL)) != -1) {
        if (ch == 'n') c->name = optarg;
        else if (ch == 'o') c->out = optarg;
        else if (ch == 'b' && strcmp(optarg, "auto") == 0) c->bank = COASTER_BANK_AUTO;
        else if (ch == 'b' && strcmp(optarg, "none") == 0) c->bank = COASTER_BANK_NONE;
        else if (ch == 'h') { printf("usage: coaster-prebuild [-n NAME] [-o OUT.c] [--bank auto|none] TRACK...\n"); exit(0); }
        else usage_or_die(ch == 'b' ? "--bank takes auto or none" : NULL);
    }
    if (optind >= argc) usage_or_die("no track files");
    return optind;
}

static void load_or_die(int n, char **files, coaster_bank bank)
{
    coaster_status st;
    char err[512];
    int i;
    coaster_track_init(&track);
    for (i = 0; i < n; i++) {
        size_t len;
        if (trackload_read(files[i], text, sizeof text, &len, err, sizeof err) != 0) {
            fprintf(stderr, "coaster-prebuild: %s\n", err);
            exit(2);
        }
        if (coaster_track_parse(&track, files[i], text, len, &st) != COASTER_OK) {
            fprintf(stderr, "coaster-prebuild: %s\n", st.message);
            exit(2);
        }
    }
    coaster_track_close(&track);
    coaster_track_set_bank(&track, bank, NULL);
    if (coaster_track_build(&track, &st) != COASTER_OK) {
        fprintf(stderr, "coaster-prebuild: %s\n", st.message);
        exit(2);
    }
}

static int write_file(void *ctx, const char *s, size_t n) { return fwrite(s, 1, n, (FILE *)ctx) == n; }

int main(int argc, char **argv)
{
    config c;
    outfile o;
    char err[4200];
    int first = parse_args(argc, argv, &c);
    coaster_result r;
    load_or_die(argc - first, argv + first, c.bank);
    if (outfile_open(&o, c.out, err, sizeof err) != 0) {
        fprintf(stderr, "coaster-prebuild: %s\n", err);
        return 1;
    }
    r = coaster_track_emit_c(&track, c.name, write_file, o.f);
    if (r == COASTER_EINVAL) {
        outfile_abort(&o);
        usage_or_die("the name must be a C identifier");
    }
    if (r != COASTER_OK || outfile_commit(&o, err, sizeof err) != 0) {
        if (r != COASTER_OK) outfile_abort(&o);
        fprintf(stderr, "coaster-prebuild: %s\n", r != COASTER_OK ? "write failed" : err);
        return 1;
    }
    return 0;
}
